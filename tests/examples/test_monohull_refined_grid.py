"""The shipped monohull's refined frequency grid against a 3000-point uniform grid (the reference).

The refinement plans the solve grid with the damping the solve uses (docs/motions.md): the reference solves the
same equations on 3000 uniform frequencies over the database's range (0.1–3 rad/s, 0.97e-3 rad/s steps, ≥ 20 steps
per half-power band of every roll peak), where no peak is under-resolved.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import seakeep_core as sk
from seakeep_core.analysis import load_analysis
from seakeep_core.analysis._criteria import _tp_ratio
from seakeep_core.criteria import SKP_PERIODS, limiting_hs_consistent

REFERENCE = np.linspace(0.1, 3.0, 3000)


@pytest.fixture(scope="module")
def example(repo_root):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)  # zero-speed database: forward speed approximated
        return load_analysis(repo_root / "examples" / "monohull" / "analysis.toml")


def _roll_std(a, **grid):
    """Linearised roll std [rad] (heading, speed) in the design sea, and the thin-peak warnings of the solve."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", sk.SeakeepWarning)
        warnings.simplefilter("ignore", sk.ForwardSpeedWarning)
        rao = sk.solve_motions(a.hydrodb, a.loading, damping=a.damping, sea_state=a.sea_states["design"],
                               speeds=a.speeds[:2], headings=np.deg2rad(np.arange(0.0, 360.0, 22.5)),
                               speed_method=a.speed_method, **grid)
    return rao.info["roll_std"], [str(w.message) for w in caught if "half-power" in str(w.message)]


def test_design_sea_roll_std_agrees_with_a_3000_point_grid(example):
    """Source: the same stochastic linearisation on 3000 uniform frequencies. The linearised roll std in the
    design sea (short-crested, 16 headings, 0 and 10 kn) on the refined grid agrees within 0.53 % at every
    heading and speed where roll is more than 1 % of its largest (0.53 %: the previous radiation-only plan's
    worst on the full example). Measured here: 0.21 % (median 0.14 %) on 174 frequencies; the previous plan
    0.70 % on 199, the database's grid 2.1 % on 95 (which warns of thin peaks; the refined solve does not)."""
    reference, _ = _roll_std(example, omegas=REFERENCE, refine=False)
    refined, thin = _roll_std(example)
    database, thin_database = _roll_std(example, refine=False)
    rolls = reference > 0.01 * reference.max()
    error = np.abs(refined[rolls] / reference[rolls] - 1).max()
    assert error <= 5.3e-3
    assert error < np.abs(database[rolls] / reference[rolls] - 1).max()
    assert not thin and thin_database


def test_limiting_hs_agrees_with_a_3000_point_grid(example):
    """Source: the self-consistent limiting Hs (each cell's RAO linearised in its own limiting sea) on 3000
    uniform frequencies, SKP periods, ship headings 45°, 90°, 135°, 180°, 0 and 10 kn, the example's criteria.
    The governing limiting Hs on the refined grid (planned with the least damping of any sea state, the
    amplitude-dependent models at σ_φ̇ → 0) agrees within 1 % in every cell (measured 0.27 %; the previous
    radiation-only plan 1.9 %, the database's grid 5.9 %), and per criterion the median error is below 0.1 %
    (measured 0.044 %; previous plan 0.050 %)."""
    a = example

    def limits(**grid):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", sk.ForwardSpeedWarning)
            return limiting_hs_consistent(a.criteria, a.responses, a.hydrodb, a.loading, damping=a.damping,
                                          periods=SKP_PERIODS, spectrum="issc", period_kind="tz",
                                          ship_headings=np.deg2rad([45.0, 90.0, 135.0, 180.0]), speeds=a.speeds[:2],
                                          speed_method=a.speed_method, steepness_tp_ratio=_tp_ratio("issc", "tz"),
                                          energy_tolerance=0.08, **grid)

    reference, refined = limits(omegas=REFERENCE, refine=False), limits()
    governing = refined["limiting_hs"].values / reference["limiting_hs"].values - 1
    assert np.abs(governing).max() <= 1e-2
    per = reference["criterion_limiting_hs"].values
    finite = np.isfinite(per) & (per > 0)
    assert np.median(np.abs(refined["criterion_limiting_hs"].values[finite] / per[finite] - 1)) <= 1e-3
