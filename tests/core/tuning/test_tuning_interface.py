"""Tuning parameters, model, measurements and predict (issue 14 §1): values, categories, bad input."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from tuning_cases import GMT, KXX, MASS, analytic_roll_m0, oscillator_model, roll_sea

import seakeep_core as sk
from seakeep_core.tuning import CATEGORIES, PARAMETERS, STATISTICS, Measurement, parameter, predict


def test_every_parameter_is_documented():
    """Each documented parameter has a category of seed 002's split, an SI unit, a description and a step > 0,
    and docs/tuning.md lists every name with its category (the table is the documentation)."""
    from pathlib import Path

    doc = (Path(__file__).parents[3] / "docs" / "tuning.md").read_text(encoding="utf-8")
    for name, p in PARAMETERS.items():
        assert p.category in CATEGORIES and p.units and p.description and p.step > 0
        assert f"| `{name}` | {p.category} | {p.units} |" in doc


def test_unknown_parameter_suggests_the_name():
    with pytest.raises(sk.InputError, match=r"unknown tuning parameter 'gtm'.*did you mean 'gmt'"):
        parameter("gtm")


def test_values_read_and_apply(oscillator):
    """Base values are the loading's (exact); apply returns a new model and leaves the base unchanged; a zcg
    shift moves a given GMT by −Δz (KM fixed); damping_roll edits the linear model's fraction."""
    assert oscillator.value("kxx") == KXX and oscillator.value("gmt") == GMT and oscillator.value("mass") == MASS
    assert oscillator.value("damping_roll") == 0.05 and oscillator.value("damping_heave") == 0.0
    changed = oscillator.with_values({"kxx": 15.0, "zcg": 0.2, "damping_roll": 0.08})
    assert changed.value("kxx") == 15.0 and oscillator.value("kxx") == KXX
    assert changed.value("gmt") == pytest.approx(GMT - 0.2, abs=1e-12)
    assert changed.value("damping_roll") == pytest.approx(0.08, abs=1e-15)
    assert changed.loading.mass_matrix((0, 0, 0), 1025.0)[0, 4] == pytest.approx(MASS * 0.2)
    heavier = oscillator.with_values({"mass": 1.1 * MASS})
    assert heavier.loading.inertia_about_cog(1025.0)[0, 0] == pytest.approx(1.1 * MASS * KXX**2)
    assert heavier.solve_options["checks"] is None  # stays off when it was off


@pytest.mark.parametrize(("values", "match"), [
    ({"kxx": -1.0}, r"'kxx' = -1 m: a radius of gyration must be > 0"),
    ({"mass": 0.0}, r"'mass' = 0 kg: the mass must be > 0"),
    ({"gmt": -0.3}, r"'gmt' = -0.3 m: .*GMT = -0.3 m"),
    ({"zcg": 2.0}, r"'zcg' = 2 m: .*GMT = -0.5 m"),
    ({"damping_roll": 1.2}, r"'damping_roll' = 1.2 1: .*\[0, 1\)"),
    ({"kxx": float("nan")}, r"'kxx': value must be finite"),
    ({"bk_breadth": 0.3}, r"'bk_breadth' = 0.3 m: the model has no Ikeda damping"),
    ({"water_depth": 50.0}, r"'water_depth' = 50 m: the hydro database holds one water depth"),
])
def test_bad_values_name_parameter_and_value(oscillator, values, match):
    """Issue 14 bad input: a value making the model unsolvable is refused naming the parameter and value."""
    with pytest.raises(sk.InputError, match=match):
        oscillator.with_values(values)


def test_negative_gm_allowed_when_roll_is_held(oscillator):
    held = oscillator.evolve(solve_options={**oscillator.solve_options,
                                            "restrained": ("surge", "sway", "heave", "roll", "pitch", "yaw")})
    assert held.with_values({"gmt": -0.3}).value("gmt") == -0.3


def test_singular_inertia_tensor_is_refused(oscillator):
    lc = sk.LoadingCondition(mass=MASS, cog=(0, 0, 0), inertia=np.diag([MASS * KXX**2, 4e7, 4e7]), gmt=GMT, gml=100.0)
    model = oscillator.evolve(loading=lc)
    assert model.value("kxx") == pytest.approx(KXX)
    with pytest.raises(sk.InputError, match="'kxx' = 0 m"):
        model.with_values({"kxx": 0.0})
    assert model.with_values({"kxx": 12.0}).loading.inertia[0, 0] == pytest.approx(MASS * 144.0)


def test_predict_matches_closed_form_and_direct_path(oscillator):
    """Roll RMS of the 1-DOF oscillator: √(Σ|H|²·variance) with H = F/(C − ω²I + iωB) on the sea's quadrature
    (RAO grid = sea grid, so no interpolation): relative 1e-9. Significant = 2 RMS (exact)."""
    sea = roll_sea()
    ms = [Measurement("roll", sea, value=0.1, statistic="rms", ship_heading_deg=90.0),
          Measurement("roll", sea, value=0.1, statistic="significant", ship_heading_deg=90.0)]
    got = predict(oscillator, ms)
    expected = np.sqrt(analytic_roll_m0(sea))
    assert got[0] == pytest.approx(expected, rel=1e-9)
    assert got[1] == pytest.approx(2 * expected, rel=1e-12)
    stiffer = predict(oscillator.with_values({"gmt": 2.0}), ms[:1])[0]
    assert stiffer == pytest.approx(np.sqrt(analytic_roll_m0(sea, gmt=2.0)), rel=1e-9)


def test_predict_batched_equals_one_by_one():
    """Several sea states, headings, speeds and statistics in one call equal each measurement predicted alone
    (the batching groups solves and transfers only): relative 1e-12."""
    model = oscillator_model()
    seas = [roll_sea(3.0, 8.0), roll_sea(2.0, 11.0)]
    ms = [Measurement("roll", s, value=0.1, statistic=st, ship_heading_deg=h)
          for s in seas for st in ("p90_max", "mpe") for h in (60.0, 90.0)]
    together = predict(model, ms)
    alone = np.array([predict(model, [m])[0] for m in ms])
    assert np.allclose(together, alone, rtol=1e-12, atol=0)
    assert set(STATISTICS) >= {"p90_max", "significant", "rms"}


def test_measurement_bad_input(oscillator):
    """Non-finite or negative values, degrees given as radians, unknown responses and empty sets → InputError."""
    sea = roll_sea()
    with pytest.raises(sk.InputError, match="value must be finite"):
        Measurement("roll", sea, value=float("inf"))
    with pytest.raises(sk.InputError, match="value must be >= 0"):
        Measurement("roll", sea, value=-1.0)
    with pytest.raises(sk.InputError, match="std must be > 0"):
        Measurement("roll", sea, value=1.0, std=0.0)
    with pytest.raises(sk.InputError, match="ship_heading"):
        Measurement("roll", sea, value=1.0, ship_heading=90.0)
    with pytest.raises(sk.InputError, match="unknown statistic 'p90'"):
        Measurement("roll", sea, value=1.0, statistic="p90")
    with pytest.raises(sk.InputError, match="no measurements given"):
        predict(oscillator, [])
    with pytest.raises(sk.InputError, match=r"measurement 0 \(acc_z@tip\): no response 'acc_z@tip'"):
        predict(oscillator, [Measurement("acc_z@tip", sea, value=1.0)])
    m = Measurement("roll", sea, value=1.0, ship_heading_deg=450.0)
    assert m.ship_heading == pytest.approx(np.pi / 2)


def test_derived_gm_follows_kg_and_not_the_mass():
    """With GM derived from the database ('hydrostatics_gravity' = 'excluded': KM = z_ref + C44/(ρg∇_db)), a zcg
    shift of +0.1 m lowers GMT by 0.1 m exactly, a 10 % heavier ship keeps GMT (KM from the database's ∇) and its
    roll restoring ρg∇·GMT grows by 10 %."""
    from tuning_cases import MASS, RHO, oscillator_db

    db = oscillator_db(roll_sea().omega)
    ds = db.dataset.copy()
    ds["hydrostatic_stiffness"].values[3, 3] = RHO * 9.81 * (MASS / RHO) * GMT  # KM = GMT with KG = 0
    ds.attrs["hydrostatics_gravity"] = "excluded"
    model = oscillator_model().evolve(hydrodb=sk.HydroDB(ds), loading=sk.LoadingCondition(
        mass=MASS, cog=(0, 0, 0), radii_of_gyration=(KXX, 10.0, 10.0), gml=100.0))
    assert model.value("gmt") == pytest.approx(GMT, rel=1e-12)
    assert model.with_values({"zcg": 0.1}).value("gmt") == pytest.approx(GMT - 0.1, rel=1e-12)
    heavier = model.with_values({"mass": 1.1 * MASS})
    assert heavier.value("gmt") == pytest.approx(GMT, rel=1e-12)
    c44 = heavier.loading.restoring_matrix(heavier.hydrostatics(), unchecked=("pitch",))[3, 3]
    assert c44 == pytest.approx(1.1 * RHO * 9.81 * (MASS / RHO) * GMT, rel=1e-12)


_SHARED = []


@settings(max_examples=25, deadline=None)
@given(name=st.sampled_from(["kxx", "kyy", "kzz", "gmt", "gml", "xcg", "ycg", "damping_roll", "damping_pitch"]),
       fraction=st.floats(0.05, 0.95))
def test_apply_then_value_round_trips(name, fraction):
    """Invariant: for any valid value, ``with_values({p: v}).value(p) == v`` (to 1e-12) and the base model is
    unchanged (immutability)."""
    _SHARED[:] = _SHARED or [oscillator_model()]  # models are immutable: one serves every example
    model = _SHARED[0]
    low, high = {"gmt": (0.1, 5.0), "gml": (10.0, 200.0), "xcg": (-5.0, 5.0), "ycg": (-2.0, 2.0),
                 "damping_roll": (0.0, 0.9), "damping_pitch": (0.0, 0.9)}.get(name, (1.0, 20.0))
    value = low + fraction * (high - low)
    before = model.value(name)
    assert model.with_values({name: value}).value(name) == pytest.approx(value, rel=1e-12, abs=1e-12)
    assert model.value(name) == before
