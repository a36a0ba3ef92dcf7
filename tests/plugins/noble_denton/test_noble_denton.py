"""The noble_denton plugin: default motion criteria, design accelerations, design sea states.

References: shared/reference/data/noble_denton_0030nd_default_motion_criteria.csv (pack values equal
it exactly); reference/criteria.md §2.2 (ckunte/m-one combination Fv = cos θ + (L/g) θ̈ + h cos θ,
Fh = sin θ + (L/g) θ̈ + h sin θ with θ̈ = θ (2π/T)²) and §6 (20°, 10 s → 0.138 rad/s²; 12.5°, 10 s →
0.086 rad/s², [CODE/VERIFIED]); §2.3 (√(13 Hs) ≤ Tp ≤ √(30 Hs); MPE = σ √(2 ln(t/Tz))).
"""

from __future__ import annotations

import csv

import numpy as np
import pytest
import xarray as xr
from seakeep_noble_denton import (
    CASES,
    design_accelerations,
    design_accelerations_from_pack,
    design_mpe,
    design_peak_period_range,
    select_case,
)

import seakeep_core
from seakeep_core import InputError

G = 9.80665


@pytest.fixture(scope="module")
def table(data_dir):
    path = data_dir / "reference" / "noble_denton_0030nd_default_motion_criteria.csv"
    with path.open(encoding="utf-8") as fh:
        return list(csv.DictReader(line for line in fh if not line.startswith("#")))


def test_pack_values_equal_the_table(table):
    pack = seakeep_core.plugins.get("criteria_pack", "noble-denton")
    specs = {s["id"]: s for s in pack.specs}
    assert [row["case"] for row in table] == list(CASES)
    for row in table:
        case = row["case"]
        assert specs["roll"]["allowable"]["values"][case] == float(row["roll_single_amplitude_deg"])
        assert specs["pitch"]["allowable"]["values"][case] == float(row["pitch_single_amplitude_deg"])
        heave = float(row["heave_acceleration_single_amplitude_g"])
        assert specs["heave_acceleration"]["allowable"]["values"][case] == heave
        assert pack.parameters_spec["full_cycle_period"]["values"][case] == float(row["full_cycle_period_s"])
        cfg = seakeep_core.criteria_pack("noble-denton", case=case)
        assert cfg["roll"].allowable == pytest.approx(np.deg2rad(float(row["roll_single_amplitude_deg"])), rel=1e-15)
        assert cfg["heave_acceleration"].allowable == pytest.approx(0.2 * G, rel=1e-15)
        assert cfg["roll"].duration == 10800.0 and cfg["roll"].name == "mpe"
        assert cfg.parameter("full_cycle_period") == 10.0
    with pytest.raises(InputError, match="needs option\\(s\\): 'case'"):
        _ = pack.criteria
    with pytest.raises(InputError, match="did you mean 'small_barge'"):
        pack.configure(case="small_barges")


def test_select_case_needs_an_explicit_rule():
    assert select_case(60.0, 20.0, vessel_type="barge", small_rule="or") == "small_barge"
    assert select_case(60.0, 30.0, vessel_type="barge", small_rule="or") == "small_barge"
    assert select_case(91.4, 27.4, vessel_type="barge", small_rule="and") == "large_barge_or_medium_vessel"
    assert select_case(180.0, 32.0, vessel_type="vessel", small_rule="or") == "large_vessel"
    assert select_case(60.0, 12.0, vessel_type="vessel", small_rule="and") == "small_vessel"
    with pytest.raises(InputError, match="no 0030/ND size class"):
        select_case(60.0, 30.0, vessel_type="barge", small_rule="and")
    with pytest.raises(TypeError):
        select_case(60.0, 20.0, vessel_type="barge")  # the unverified rule has no default


def test_angular_accelerations():
    """θ (2π/T)²: 20°, 10 s → 0.138 rad/s²; 12.5°, 10 s → 0.086 rad/s² (criteria.md §6), to 5e-4."""
    ds = design_accelerations((0, 0, 0), (0, 0, 0), roll_amplitude=np.deg2rad(20.0),
                              pitch_amplitude=np.deg2rad(12.5), period=10.0, heave_acceleration=0.2 * G)
    np.testing.assert_allclose(ds["angular_acceleration"].values, [0.138, 0.086], atol=5e-4)


def test_design_accelerations_against_the_ckunte_combination():
    """Cargo 12 m forward, 9 m to starboard, 6 m above the centre; large barge (20°, 12.5°, 10 s, 0.2 g).
    Hand calculation (criteria.md §2.2) in units of g, heave in phase with the motion:
    roll  Fh = (1 + h) sin r + Lz θ̈r/g,  Fv = (1 + h) cos r + |Ly| θ̈r/g  (worst side);
    pitch Fl = (1 + h) sin p + Lz θ̈p/g,  Fv = (1 + h) cos p + Lx θ̈p/g; 1e-12."""
    pack = seakeep_core.criteria_pack("noble-denton", case="large_barge_or_medium_vessel")
    ds = design_accelerations_from_pack(pack, point=(62.0, -9.0, 16.0), centre=(50.0, 0.0, 10.0))
    r, p, h = np.deg2rad(20.0), np.deg2rad(12.5), 0.2
    ar, ap = r * (2 * np.pi / 10) ** 2 / G, p * (2 * np.pi / 10) ** 2 / G
    f = ds["specific_force_g"]
    assert float(abs(f.sel(load_case="roll+ heave+", component="y"))) == pytest.approx((1 + h) * np.sin(r) + 6 * ar)
    assert float(f.sel(load_case="roll+ heave+", component="z")) == pytest.approx((1 + h) * np.cos(r) + 9 * ar)
    assert float(abs(f.sel(load_case="pitch+ heave+", component="x"))) == pytest.approx((1 + h) * np.sin(p) + 6 * ap)
    assert float(f.sel(load_case="pitch+ heave+", component="z")) == pytest.approx((1 + h) * np.cos(p) + 12 * ap)
    # heave against the motion, and the envelope is the largest magnitude of all eight cases
    assert float(f.sel(load_case="roll+ heave-", component="z")) == pytest.approx((1 - h) * np.cos(r) + 9 * ar)
    np.testing.assert_allclose(ds["envelope"].values / G, np.abs(f.values).max(axis=0))
    # roll and pitch are never combined: no transverse load in pitch cases, no longitudinal in roll cases
    assert np.all(f.sel(load_case=[c for c in f["load_case"].values if c.startswith("pitch")], component="y") == 0)
    assert np.all(f.sel(load_case=[c for c in f["load_case"].values if c.startswith("roll")], component="x") == 0)


def test_static_case_is_gravity():
    ds = design_accelerations((5, 3, 2), (0, 0, 0), roll_amplitude=0.0, pitch_amplitude=0.0, period=10.0,
                              heave_acceleration=0.0)
    np.testing.assert_allclose(ds["specific_force"].values, np.tile([0.0, 0.0, G], (8, 1)), atol=1e-12)
    with pytest.raises(TypeError):
        design_accelerations((5, 3, 2), roll_amplitude=0.1, pitch_amplitude=0.1, period=10.0,
                             heave_acceleration=1.0)  # no default centre of rotation


def test_design_peak_period_range():
    lo, hi = design_peak_period_range(4.0)
    assert (lo, hi) == pytest.approx((np.sqrt(52.0), np.sqrt(120.0)))
    assert (lo, hi) == pytest.approx((7.2111, 10.9545), abs=1e-4)
    with pytest.raises(InputError):
        design_peak_period_range(-1.0)


def test_design_mpe_hand_calculation():
    """m0(Tp) = 0.01 Tp, m2 = m0 (2π/Tp)²: Tz = Tp, MPE = Hs √m0 √(2 ln(10800/Tp)); maximum over
    √(13·5) … √(30·5) s at the upper end (increasing); factor 1.0 (no unverified factor applied)."""
    tp = np.arange(4.0, 20.5, 0.5)
    m0 = 0.01 * tp
    moments = xr.DataArray(np.stack([m0, m0 * (2 * np.pi / tp) ** 2], axis=-1), dims=("period", "order"),
                           coords={"period": tp, "order": [0, 2]})
    out = design_mpe(moments, 5.0, factor=1.0)
    top = np.sqrt(150.0)
    m0_top = np.interp(top, tp, m0)
    m2_top = np.interp(top, tp, m0 * (2 * np.pi / tp) ** 2)
    tz = 2 * np.pi * np.sqrt(m0_top / m2_top)
    assert float(out["design_value"]) == pytest.approx(5.0 * np.sqrt(m0_top) * np.sqrt(2 * np.log(10800 / tz)),
                                                       rel=1e-12)
    assert float(out["design_tp"]) == pytest.approx(top)
    assert float(out["tp"][0]) == pytest.approx(np.sqrt(65.0))
    with pytest.raises(TypeError):
        design_mpe(moments, 5.0)  # factor has no default
    with pytest.raises(InputError, match="does not cover the design Tp range"):
        design_mpe(moments, 20.0, factor=1.0)
