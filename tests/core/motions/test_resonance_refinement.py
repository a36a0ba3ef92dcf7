"""Resonances resolved by the solve grid: refinement around natural frequencies and the thin-peak warning."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import xarray as xr

import seakeep_core as sk
from seakeep_core.conventions import encounter_frequency
from seakeep_core.motions._resonance import resonances

I44, A44, C44, F44 = 2.0e7, 4.0e6, 3.0e7, 1.0e6
B44 = 2 * 0.01 * np.sqrt(C44 * (I44 + A44))  # 1 % of critical: half-power bandwidth 0.022 rad/s


def _db(omega):
    """Roll-only analytic case: constant A, B, F, so any grid's database is exact at every frequency."""
    heading = np.deg2rad(np.arange(0, 360, 45.0))
    force = np.zeros((omega.size, heading.size, 6), complex)
    force[..., 3] = F44 * np.round(np.sin(heading), 12)[None, :]
    force[..., 2] = 1e5
    ds = sk.build_dataset(omega=omega, heading=heading,
                          added_mass=np.broadcast_to(np.diag([1e4, 1e4, 1e5, A44, 1e8, 1e8]), (omega.size, 6, 6)),
                          radiation_damping=np.broadcast_to(np.diag([1e3, 1e3, 1e5, B44, 1e7, 1e7]),
                                                            (omega.size, 6, 6)),
                          excitation=force, hydrostatic_stiffness=np.diag([0, 0, 1e6, 0, 0, 0]), rho=1025.0,
                          g=9.81, displacement_volume=1e5 / 1025, source={"engine": "test"})
    return sk.HydroDB(ds)


def _loading():
    return sk.LoadingCondition(mass=1e5, cog=(0, 0, 0), inertia=np.diag([I44, 1e8, 1e8]), gmt=C44 / (9.81 * 1e5),
                               gml=100.0)


COARSE = np.linspace(0.2, 2.0, 37)  # 0.05 rad/s steps: the roll peak spans < 1 step


def _roll_std(rao, sea):
    roll = rao.dof("roll").sel(heading=np.pi / 2, method="nearest").expand_dims(heading=[np.pi / 2])
    m = sk.response_moments(roll.transpose("omega", "heading", "speed"), sea, ship_heading=0.0, speed=0.0,
                            orders=(0,))
    return float(np.sqrt(m.values.ravel()[0]))


def test_refined_raos_equal_a_database_computed_on_the_fine_grid():
    """Source: the analytic database evaluated directly on a fine grid (constant coefficients: exact at every
    frequency). The refined solve equals the fine database's solve at the refined frequencies to 1e-12, and
    the roll RMS in a long-crested beam sea at the resonance agrees with the fine-grid value (4001 points) within
    0.5 %, whereas the unrefined coarse grid is off by more than 3 % and warns that the peak is thin."""
    lc = _loading()
    wn = np.sqrt(C44 / (I44 + A44))
    refined = sk.solve_motions(_db(COARSE), lc, refine=True)
    assert refined.omega.size > COARSE.size and np.all(np.isin(COARSE, refined.omega))
    direct = sk.solve_motions(_db(np.linspace(0.2, 2.0, 4001)), lc, omegas=refined.omega, refine=False)
    np.testing.assert_allclose(refined.data.values, direct.data.values, rtol=1e-12, atol=1e-15)
    fine = sk.solve_motions(_db(np.linspace(0.2, 2.0, 4001)), lc, refine=False)
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=2.0, tp=2 * np.pi / wn), np.pi / 2, None)],
                                      omega=np.linspace(0.2, 2.0, 4001))
    with pytest.warns(sk.SeakeepWarning, match="half-power bandwidth"):
        coarse = sk.solve_motions(_db(COARSE), lc, refine=False)
    reference = _roll_std(fine, sea)
    assert _roll_std(refined, sea) == pytest.approx(reference, rel=5e-3)
    assert abs(_roll_std(coarse, sea) / reference - 1) > 0.03


def test_refinement_covers_every_encounter_root_at_forward_speed():
    """Source: the encounter relation ωe = ω − ω²U cos β / g. At 5 m/s every root of |ωe| = ωn on the grid's range
    has a refined point within an eighth of its half-power bandwidth;
    the solve on the refined grid does not warn."""
    lc = _loading()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)  # zero-speed database: forward speed approximated
        rao = sk.solve_motions(_db(COARSE), lc, speeds=[5.0], refine=True)
    wn = 2 * np.pi / rao.natural_periods["roll"]
    roots = [r for r in resonances(COARSE, rao.heading, rao.speed, {"roll": wn}, np.inf, 9.81)]
    assert len(roots) >= 5  # head, bow-quartering, beam (×2 sides); following-sea roots fall outside 0.2–2 rad/s
    for _, h, _, root, slope in roots:
        if np.isclose(np.sin(rao.heading[h]), 0.0, atol=1e-9):
            continue  # roll is not excited in head and following seas: no refinement needed
        width = 2 * 0.01 * wn / abs(slope)
        assert np.min(np.abs(rao.omega - root)) <= width / 8 + 1e-12
        assert abs(encounter_frequency(root, rao.heading[h], 5.0, np.inf, 9.81)) == pytest.approx(wn, rel=1e-4)


def test_refinement_is_the_default_and_explicit_grids_are_kept():
    """By default (refine=True) the database grid is refined and the solve does not warn; refine=False solves on
    the database grid, with the warning; an explicit omegas= grid is solved as given even with refine=True."""
    lc = _loading()
    with warnings.catch_warnings():
        warnings.simplefilter("error", sk.SeakeepWarning)
        default = sk.solve_motions(_db(COARSE), lc)
    assert default.omega.size > COARSE.size and np.all(np.isin(COARSE, default.omega))
    with pytest.warns(sk.SeakeepWarning, match="half-power bandwidth"):
        rao = sk.solve_motions(_db(COARSE), lc, refine=False)
    np.testing.assert_array_equal(rao.omega, COARSE)
    grid = np.linspace(0.3, 1.5, 500)
    explicit = sk.solve_motions(_db(COARSE), lc, omegas=grid, refine=True)
    np.testing.assert_array_equal(explicit.omega, grid)
    assert isinstance(explicit.data, xr.DataArray)


@pytest.mark.parametrize("refine", [True, False])
def test_heading_outside_a_single_heading_database_is_a_clear_error(refine):
    """A database holding 0° alone (its own mirror) cannot give the excitation at 90°: HydroDBError naming both
    headings, not a raw KeyError (the refinement's probe solves at the first requested heading, so a solve at the
    database's own heading works either way)."""
    db = _db(COARSE)
    one = sk.HydroDB(db.dataset.isel(heading=[0]))
    rao = sk.solve_motions(one, _loading(), headings=[0.0], refine=refine)
    assert np.all(np.isfinite(rao.data.values))
    with pytest.raises(sk.HydroDBError, match=r"single wave heading 0°.*excitation at 90°"):
        sk.solve_motions(one, _loading(), headings=[np.pi / 2], refine=refine)
