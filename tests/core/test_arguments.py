"""Angle and speed arguments at the API's entry points: radians or ``_deg``, m/s or ``_kn``, checked where they enter.

References: the unit definitions (1 kn = 1852/3600 m/s exactly; 180° = π rad); the twins must give results
identical to the converted SI call (exact equality, same arithmetic path).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import seakeep_core as sk
from seakeep_core._arguments import angle_argument, grid_argument, speed_argument
from seakeep_core.conventions import KNOT

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture(scope="module")
def monohull_db():
    return sk.open_hydrodb(EXAMPLES / "vessels" / "monohull" / "monohull.nc")


@pytest.fixture(scope="module")
def monohull_loading():
    """The loading condition of examples/monohull/analysis.toml."""
    return sk.LoadingCondition(mass=7.94e6, cog=(58.18, 0.0, 6.53), radii_of_gyration=(6.1, 30.0, 30.0), gmt=0.71,
                               draft=6.514)


@pytest.fixture(scope="module")
def setup():
    motions = sk.testing.synthetic_motions(speeds=(0.0, 5.0 * KNOT))
    transfer = sk.response("motion", dof="roll", label="roll").transfer(motions)
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=3.0, tp=9.0), 0.0, None)])
    return transfer, sea


def test_degrees_passed_as_radians_are_refused_with_a_hint(setup):
    """ship_heading=[0, 90, 180] is degrees: refused, naming the argument, its twin and np.deg2rad."""
    transfer, sea = setup
    for call in (sk.short_term, sk.response_moments):
        with pytest.raises(sk.InputError, match=r"ship_heading is in radians.*90.*ship_heading_deg=.*np\.deg2rad"):
            call(transfer, sea, ship_heading=[0, 90, 180])


def test_twins_equal_the_converted_si_call(setup):
    """short_term(ship_heading_deg=…, speed_kn=…) is identical to the radian / m/s call (exact)."""
    transfer, sea = setup
    a = sk.short_term(transfer, sea, ship_heading_deg=[0.0, 90.0, 180.0], speed_kn=[0.0, 5.0])
    b = sk.short_term(transfer, sea, ship_heading=np.deg2rad([0.0, 90.0, 180.0]), speed=[0.0, 5.0 * KNOT])
    np.testing.assert_array_equal(a.m0.values, b.m0.values)
    m = sk.response_moments(transfer, sea, ship_heading_deg=90.0, speed_kn=5.0)
    np.testing.assert_array_equal(m.values, sk.response_moments(transfer, sea, ship_heading=np.pi / 2,
                                                                speed=5.0 * KNOT).values)
    g1 = sk.rms_per_unit_hs(transfer, [8.0, 10.0], heading_deg=180.0, speed_kn=5.0)
    g2 = sk.rms_per_unit_hs(transfer, [8.0, 10.0], heading=np.pi, speed=5.0 * KNOT)
    np.testing.assert_array_equal(g1.values, g2.values)


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"ship_heading": 0.0, "ship_heading_deg": 0.0}, "either ship_heading or ship_heading_deg, not both"),
    ({"speed": 0.0, "speed_kn": 0.0}, "either speed or speed_kn, not both"),
    ({"speed": [-1.0]}, "speed must be >= 0"),
    ({"speed_kn": [float("nan")]}, "speed_kn must be finite"),
    ({"ship_heading_deg": [[0.0]]}, "ship_heading_deg must be a scalar or 1-D"),
])
def test_pairs_and_values_are_checked_at_the_entry(setup, kwargs, match):
    transfer, sea = setup
    with pytest.raises(sk.InputError, match=match):
        sk.short_term(transfer, sea, **kwargs)


def test_unit_hs_moments_takes_twins():
    """unit_hs_moments: degrees/knots twins give the SI result exactly; degrees as radians are refused."""
    from seakeep_core.criteria import unit_hs_moments

    motions = sk.testing.synthetic_motions(speeds=(0.0,))
    transfer = sk.response("motion", dof="pitch", label="pitch").transfer(motions)
    a = unit_hs_moments(transfer, [6.0, 9.0], ship_heading_deg=[150.0, 180.0], wave_direction_deg=10.0)
    b = unit_hs_moments(transfer, [6.0, 9.0], ship_heading=np.deg2rad([150.0, 180.0]), wave_direction=np.deg2rad(10))
    np.testing.assert_array_equal(a.values, b.values)
    with pytest.raises(sk.InputError, match="wave_direction is in radians"):
        unit_hs_moments(transfer, [6.0], wave_direction=180.0)


def test_solve_motions_sorts_headings_and_speeds_and_refuses_repeats(monohull_db, monohull_loading):
    """headings=[5.5, 4.7, 3.9] (decreasing) are sorted at the entry; the RAOs equal the increasing call
    column by column (exact); repeated headings (also modulo 2π) and speeds are refused naming the argument."""
    kw = {"omegas": [0.5, 0.8]}
    down = sk.solve_motions(monohull_db, monohull_loading, headings=[5.5, 4.7, 3.9], speeds_kn=[10.0, 0.0], **kw)
    up = sk.solve_motions(monohull_db, monohull_loading, headings=[3.9, 4.7, 5.5], speeds=[0.0, 10.0 * KNOT], **kw)
    np.testing.assert_array_equal(down.heading, [3.9, 4.7, 5.5])
    np.testing.assert_array_equal(down.data.values, up.data.values)
    deg = sk.solve_motions(monohull_db, monohull_loading, headings_deg=[180.0, 90.0], **kw)
    np.testing.assert_allclose(deg.heading, np.deg2rad([90.0, 180.0]), rtol=0, atol=1e-15)
    for kwargs, match in (({"headings": [0.0, 2 * np.pi]}, "headings holds the same value twice"),
                          ({"headings_deg": [90.0, 90.0]}, "headings_deg holds the same value twice"),
                          ({"speeds_kn": [5.0, 5.0]}, "speeds_kn holds the same value twice"),
                          ({"headings": [0, 90, 180]}, "headings is in radians.*headings_deg"),
                          ({"headings": [0.0], "headings_deg": [0.0]}, "not both"),
                          ({"speeds": [0.0, float("nan")]}, "speeds must be finite"),
                          ({"speeds_kn": [-3.0]}, "speeds_kn must be >= 0"),
                          ({"roll_amplitude": 10.0}, "roll_amplitude is in radians")):
        with pytest.raises(sk.InputError, match=match):
            sk.solve_motions(monohull_db, monohull_loading, **kw, **kwargs)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-2 * np.pi, 2 * np.pi), min_size=1, max_size=8))
def test_grid_argument_wraps_sorts_or_refuses(values):
    """Invariant: the periodic grid is the input wrapped into [0, 2π) and sorted, or the input held two angles
    equal modulo 2π (within the 1e-9 rad tolerance) and was refused."""
    wrapped = np.sort(np.mod(values, 2 * np.pi))
    wrapped[wrapped > 2 * np.pi - 1e-9] = 0.0
    wrapped = np.sort(wrapped)
    gaps = np.append(np.diff(wrapped), wrapped[0] + 2 * np.pi - wrapped[-1])
    repeated = len(values) > 1 and np.min(gaps) <= 1e-9
    if repeated:
        with pytest.raises(sk.InputError, match="same value twice"):
            grid_argument("headings", values, tolerance=1e-9, unit="rad", periodic=True)
    else:
        out = grid_argument("headings", values, tolerance=1e-9, unit="rad", periodic=True)
        np.testing.assert_array_equal(out, wrapped)
        assert np.all(np.diff(out) > 0) and out.min() >= 0 and out.max() < 2 * np.pi


def test_helpers_keep_scalars_scalar():
    """A scalar stays a float (short_term drops the dim), a list becomes an array; defaults apply."""
    assert angle_argument("x", None, 90.0) == pytest.approx(np.pi / 2, rel=1e-15)
    assert isinstance(angle_argument("x", 1.0), float)
    assert angle_argument("x", default=np.pi) == np.pi
    np.testing.assert_array_equal(speed_argument("u", None, [0.0, 1.0]), [0.0, KNOT])
    with pytest.raises(sk.InputError, match="give x or x_deg"):
        angle_argument("x")


def test_decreasing_headings_reach_the_linearisation_sorted(monohull_db, monohull_loading):
    """The issue's case: solve_motions(headings=[5.5, 4.7, 3.9]) with Ikeda damping linearised in a long-crested
    sea used to fail inside the linearisation ("strictly increasing"); now it runs, headings returned sorted."""
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=4.0, tp=10.0), 0.0, None)])
    ikeda = sk.damping("ikeda", bk_length=30.0, bk_breadth=0.27, cm=0.966)
    rao = sk.solve_motions(monohull_db, monohull_loading, damping=[ikeda], headings=[5.5, 4.7, 3.9], sea_state=sea,
                           omegas=[0.4, 0.5, 0.6])
    np.testing.assert_array_equal(rao.heading, [3.9, 4.7, 5.5])
    assert rao.info["iterations"] >= 1


def test_sea_state_mean_direction_in_degrees_is_refused():
    """A component's mean direction of 180 (degrees typed as radians) is refused with the np.deg2rad hint."""
    with pytest.raises(sk.InputError, match=r"component 0: mean_direction is in radians.*np\.deg2rad"):
        sk.SeaState.from_components([(sk.spectrum("jonswap", hs=2.0, tp=8.0), 180.0, None)])
