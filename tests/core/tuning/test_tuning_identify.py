"""One-parameter identification (issue 14 §3, seed 002 Tables 6–8) on noise-free synthetic measurements."""

from __future__ import annotations

import numpy as np
import pytest
from tuning_cases import oscillator_model, roll_sea

import seakeep_core as sk
from seakeep_core.tuning import Measurement, identify, predict, sweep


def _synthetic(truth, specs):
    """Measurements whose values are ``predict`` of the true model (noise-free)."""
    ms = [Measurement("roll", sea, value=1.0, ship_heading_deg=heading, statistic=stat, name=name, condition=cond)
          for name, sea, heading, stat, cond in specs]
    values = predict(truth, ms)
    return [Measurement(m.response, m.sea_state, value=v, ship_heading=m.ship_heading, statistic=m.statistic,
                        name=m.name, condition=m.condition) for m, v in zip(ms, values, strict=True)]


SS1, SS2 = roll_sea(3.0, 8.0), roll_sea(2.0, 11.0)
TWO_SEAS = [("ss1", SS1, 90.0, "p90_max", ""), ("ss2", SS2, 90.0, "p90_max", "")]


@pytest.mark.parametrize(("name", "true", "bounds"), [("gmt", 1.7, (1.2, 2.0)), ("kxx", 3.6, (3.0, 4.4)),
                                                      ("damping_roll", 0.08, (0.0, 0.2))])
def test_recovers_the_true_value(name, true, bounds):
    """Noise-free measurements made by predict at a known value: identify returns that value to Brent's tolerance
    (1e-10 × range, asserted to 1e-8 relative) for every measurement, one root each."""
    model = oscillator_model()
    ms = _synthetic(model.with_values({name: true}), [*TWO_SEAS, ("ss1 rms", SS1, 60.0, "rms", "")])
    result = identify(model, ms, {name: bounds}, n_scan=9)
    t = result.table
    assert (t["n_roots"].values == 1).all() and (t["status"].values == "unique").all()
    assert np.allclose(t["roots"].values[0, :, 0], true, rtol=1e-8, atol=0)
    assert float(t["spread"].values[0]) < 1e-8 * true


def test_two_sea_states_exclude_kxx_but_not_damping():
    """Seed 002 Table 6: the truth is a GMT change; with one response in two sea states GMT agrees (spread at
    root tolerance), kxx does not (measured spread 0.12 m ≫ 1e-3 × range) and the sea-state-dependent damping
    cannot be tested (one measurement per sea state) so it stays a candidate. With one measurement only,
    nothing is excluded (seed 002 Table 5)."""
    model = oscillator_model()
    ms = _synthetic(model.with_values({"gmt": 1.7}), TWO_SEAS)
    ranges = {"gmt": (1.2, 2.0), "kxx": (3.0, 5.0), "damping_roll": (0.0, 0.2)}
    result = identify(model, ms, ranges, n_scan=5)
    assert result.verdict("gmt") == "consistent" and result.verdict("kxx") == "inconsistent"
    assert result.verdict("damping_roll") == "untested"
    assert result.candidates() == ["gmt", "damping_roll"]
    assert float(result.table["value"].sel(parameter="gmt")) == pytest.approx(1.7, rel=1e-8)
    assert float(result.table["spread"].sel(parameter="kxx")) > 0.05
    alone = identify(model, ms[:1], ranges, n_scan=5)
    assert alone.candidates() == ["gmt", "kxx", "damping_roll"]
    assert "kxx [m] (loading): inconsistent" in result.summary()


def test_no_solution_and_multiple_roots_are_results():
    """A target out of reach gives 'no solution in range' (verdict 'no solution'), never an error; a target below
    the peak of P90 roll against kxx (resonance crosses the spectral peak) gives two roots, each reproducing it."""
    model = oscillator_model()
    curve = sweep(model, {"kxx": np.linspace(3.0, 6.0, 9)}, SS1, responses=["roll"], ship_headings_deg=[90.0])
    peak = float(curve.statistic.max())
    ms = [Measurement("roll", SS1, value=0.97 * peak, ship_heading_deg=90.0, name="below peak"),
          Measurement("roll", SS1, value=2 * peak, ship_heading_deg=90.0, name="out of reach")]
    result = identify(model, ms, {"kxx": (3.0, 6.0)}, n_scan=9)
    t = result.table
    assert list(t["status"].values[0]) == ["multiple roots", "no solution in range"]
    roots = t["roots"].values[0, 0]
    assert np.isfinite(roots).sum() == 2
    for r in roots:
        assert predict(model.with_values({"kxx": r}), ms[:1])[0] == pytest.approx(0.97 * peak, rel=1e-9)
    assert result.verdict("kxx") == "no solution"


def test_loading_parameter_may_differ_between_conditions(tmp_path):
    """A 'loading' parameter must agree within a loading condition, not across: GMT 1.7 m in one condition and
    1.4 m in another is consistent (value NaN, one chosen value per measurement); the CSV has a row per
    parameter × measurement."""
    model = oscillator_model()
    full = _synthetic(model.with_values({"gmt": 1.7}), [(n + " full", s, h, st, "full") for n, s, h, st, _ in TWO_SEAS])
    ballast = _synthetic(model.with_values({"gmt": 1.4}), [(n + " ballast", s, h, st, "ballast")
                                                           for n, s, h, st, _ in TWO_SEAS])
    result = identify({"full": model, "ballast": model}, full + ballast, {"gmt": (1.2, 2.0)}, n_scan=9)
    assert result.verdict("gmt") == "consistent" and int(result.table["groups"].values[0]) == 2
    assert np.allclose(result.table["chosen"].values[0], [1.7, 1.7, 1.4, 1.4], rtol=1e-8)
    assert np.isnan(result.table["value"].values[0])
    rows = result.to_csv(tmp_path / "identify.csv").read_text().splitlines()
    assert rows[0].startswith("parameter,category,units,measurement") and len(rows) == 5


def test_identify_bad_input():
    """Issue 14 bad input: a range with a GMT ≤ 0 (named), empty measurement sets, undefined responses, unknown
    conditions and parameters, bad ranges → InputError before any solve."""
    model = oscillator_model()
    ms = [Measurement("roll", SS1, value=0.1, ship_heading_deg=90.0)]
    with pytest.raises(sk.InputError, match=r"'gmt' = -0.5 m: .*GMT = -0.5 m"):
        identify(model, ms, {"gmt": (-0.5, 2.0)})
    with pytest.raises(sk.InputError, match="no measurements given"):
        identify(model, [], {"gmt": (1.0, 2.0)})
    with pytest.raises(sk.InputError, match="no response 'vel_z@tip'"):
        identify(model, [Measurement("vel_z@tip", SS1, value=0.1)], {"gmt": (1.0, 2.0)})
    with pytest.raises(sk.InputError, match="loading condition 'full'"):
        identify(model, [Measurement("roll", SS1, value=0.1, condition="full")], {"gmt": (1.0, 2.0)})
    with pytest.raises(sk.InputError, match="low < high"):
        identify(model, ms, {"gmt": (2.0, 1.0)})
    with pytest.raises(sk.InputError, match="unknown tuning parameter 'gm'"):
        identify(model, ms, {"gm": (1.0, 2.0)})
    with pytest.raises(sk.InputError, match="needs parameters"):
        identify(model, ms, {})
    with pytest.raises(sk.InputError, match="non-empty"):
        identify({}, ms, {"gmt": (1.0, 2.0)})
