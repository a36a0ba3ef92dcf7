"""Frequency resolution of sweeps (issue 14 §5) on the shipped monohull near roll resonance.

Raising GMT from 0.9 to 2.0 m moves the roll resonance from ω ≈ 0.46 to 0.68 rad/s, out of the database's
dense band (0.36–0.45 rad/s, steps 0.005) into steps of 0.032 rad/s, wider than the half-power band
2ζωn ≈ 0.04 rad/s of 3 % critical damping. Measured (23 values, beam seas, JONSWAP Hs 3 m Tp 9 s): on the
database's grid P90 roll falls three times as GMT rises and errs up to 9.8 % against a 2901-point grid; on
the refined grid (one common grid for the sweep's values, planned from their refined grids) it rises
monotonically and stays within 0.41 % of it (0.58 % when each value refined its own grid).
"""

from __future__ import annotations

import numpy as np
import pytest

import seakeep_core as sk
from seakeep_core.tuning import TuningModel, sweep

GMTS = np.linspace(0.9, 2.0, 23)


@pytest.fixture(scope="module")
def monohull(repo_root):
    model = TuningModel.from_analysis(repo_root / "examples" / "monohull" / "analysis.toml")
    return model.evolve(damping=(sk.damping("linear", fraction={"roll": 0.03, "heave": 0.02, "pitch": 0.02}),),
                        speeds=[0.0], headings=np.deg2rad([0.0, 90.0, 180.0, 270.0]))


def _curve(model, values, **options):
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=3.0, tp=9.0, gamma=3.3), 0.0, None)])
    tuned = model.evolve(solve_options={**model.solve_options, **options})
    with pytest.warns(sk.SeakeepWarning) if not options.get("refine") and "omegas" not in options else _nothing():
        result = sweep(tuned, {"gmt": values}, sea, responses=["roll"], ship_headings_deg=[90.0])
    return result.statistic.squeeze().values


class _nothing:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


def test_refined_sweep_is_monotone_and_matches_a_fine_grid(monohull):
    """P90 (3 h, Rice) roll in beam seas against GMT: refined — strictly increasing, within 1 % of a 2901-point
    grid (brute force, at three GMT values); database grid — not monotone (a solve warns that the peak spans
    fewer than 4 steps), and more than 5 % off the fine grid somewhere."""
    refined = _curve(monohull, GMTS, refine=True)
    coarse = _curve(monohull, GMTS, refine=False)
    assert np.all(np.diff(refined) > 0)
    assert np.any(np.diff(coarse) < 0)
    picks = [9, 18, 22]
    fine = _curve(monohull, GMTS[picks], refine=False, omegas=np.linspace(0.1, 3.0, 2901))
    assert np.allclose(refined[picks], fine, rtol=0.01, atol=0)
    assert np.max(np.abs(coarse[picks] / fine - 1)) > 0.05


def test_prepared_database_changes_nothing(monohull):
    """TuningModel.solve prepares the database once (draft, 0–2π headings, forward speed) for all the models of a
    sweep; its RAOs equal solve_motions on the raw database (relative 1e-12) at 0 and 10 kn."""
    direct = sk.solve_motions(monohull.hydrodb, monohull.loading, damping=monohull.damping, speeds=[0.0, 5.144],
                              headings=monohull.headings, **monohull.solve_options)
    tuned = monohull.with_values({"kxx": 6.3})
    assert tuned.prepared([0.0, 5.144]) is monohull.prepared([0.0, 5.144])  # shared by the family
    via = monohull.solve(speeds=[0.0, 5.144])
    assert np.allclose(via.data.values, direct.data.values, rtol=1e-12, atol=1e-12 * np.abs(direct.data.values).max())
    alone = monohull.solve(speeds=[5.144])
    direct = sk.solve_motions(monohull.hydrodb, monohull.loading, damping=monohull.damping, speeds=[5.144],
                              headings=monohull.headings, **monohull.solve_options)
    assert np.allclose(alone.data.values, direct.data.values, rtol=1e-12, atol=1e-12 * np.abs(direct.data.values).max())
