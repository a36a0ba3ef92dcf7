"""Resonances resolved by the solve grid: refinement around natural frequencies and the thin-peak warning."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import xarray as xr

import seakeep_core as sk
from seakeep_core.conventions import encounter_frequency
from seakeep_core.motions._resonance import STEPS_PER_BANDWIDTH, resonances

I44, A44, C44, F44 = 2.0e7, 4.0e6, 3.0e7, 1.0e6
B44 = 2 * 0.01 * np.sqrt(C44 * (I44 + A44))  # 1 % of critical: half-power bandwidth 0.022 rad/s


def _db(omega, b44=B44):
    """Roll-only analytic case: constant A, B, F, so any grid's database is exact at every frequency.

    ``b44``: the roll radiation damping [N·m·s/rad] (default 1 % of critical)."""
    heading = np.deg2rad(np.arange(0, 360, 45.0))
    force = np.zeros((omega.size, heading.size, 6), complex)
    force[..., 3] = F44 * np.round(np.sin(heading), 12)[None, :]
    force[..., 2] = 1e5
    ds = sk.build_dataset(omega=omega, heading=heading,
                          added_mass=np.broadcast_to(np.diag([1e4, 1e4, 1e5, A44, 1e8, 1e8]), (omega.size, 6, 6)),
                          radiation_damping=np.broadcast_to(np.diag([1e3, 1e3, 1e5, b44, 1e7, 1e7]),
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


B_CRITICAL = 2 * np.sqrt(C44 * (I44 + A44))
WN = np.sqrt(C44 / (I44 + A44))


def _steps_at_resonance(omega, zeta):
    """Steps of ``omega`` per half-power band Δω = 2ζωn of the oscillator (zero speed: dωe/dω = 1), at ωn."""
    i = int(np.clip(np.searchsorted(omega, WN), 1, omega.size - 1))
    return 2 * zeta * WN / (omega[i] - omega[i - 1])


def test_large_viscous_damping_plans_fewer_points_and_still_resolves_the_band():
    """Source: the 1-DOF oscillator with constant coefficients, whose half-power bandwidth is exactly
    Δω = 2ζωn, ζ = (B44 + B_visc) / (2√(C44 (I44 + A44))). With radiation at 0.01 % of critical and a viscous
    ``linear`` damping of 5 % the planned grid spans the band with ≥ STEPS_PER_BANDWIDTH (4) steps, and adds at most
    a third of the points the radiation-only plan adds (measured: 9 against 50); its roll RMS in a long-crested
    beam sea at the resonance agrees with a 4001-point grid within 0.5 %."""
    lc = _loading()
    thin = 1e-4 * B_CRITICAL
    viscous = sk.damping("linear", fraction={"roll": 0.05})
    planned = sk.solve_motions(_db(COARSE, thin), lc, damping=viscous)
    radiation_only = sk.solve_motions(_db(COARSE, thin), lc)
    zeta = 1e-4 + 0.05
    assert _steps_at_resonance(COARSE, zeta) < STEPS_PER_BANDWIDTH  # the database's grid alone is too coarse
    assert _steps_at_resonance(planned.omega, zeta) >= STEPS_PER_BANDWIDTH
    assert _steps_at_resonance(radiation_only.omega, 1e-4) >= STEPS_PER_BANDWIDTH
    added, added_radiation = planned.omega.size - COARSE.size, radiation_only.omega.size - COARSE.size
    assert 0 < added <= added_radiation / 3
    fine = sk.solve_motions(_db(np.linspace(0.2, 2.0, 4001), thin), lc, damping=viscous, refine=False)
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=2.0, tp=2 * np.pi / WN), np.pi / 2, None)],
                                      omega=np.linspace(0.2, 2.0, 4001))
    assert _roll_std(planned, sea) == pytest.approx(_roll_std(fine, sea), rel=5e-3)


def _beam_sea():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)  # 92 % of the JONSWAP's variance in 0.2–2 rad/s
        return sk.SeaState.from_components([(sk.spectrum("jonswap", hs=2.0, tp=2 * np.pi / WN), np.pi / 2, None)],
                                           omega=np.linspace(0.2, 2.0, 4001))


def test_second_pass_plans_with_the_linearised_damping():
    """Source: the 1-DOF oscillator, with quadratic roll damping B2 φ̇|φ̇| (B1 = 0) stochastically linearised in a
    beam sea: B_eq = √(8/π) σ_φ̇ B2 (Roberts & Spanos 1990). The grid solved on is planned with the damping
    linearised on the database's grid: its half-power band with the damping the solve returns (ζ ≈ 0.044 at the
    resonance, 2 steps of the database's grid) spans ≥ 4 steps (measured 7.9), it has fewer points than the plan
    with B1 = 0, the least damping of any sea state, which is radiation only (47 against 55), the solve does not
    warn, and the linearised roll std agrees with the linearisation on a 4001-point grid within 0.5 % (measured
    0.23 %)."""
    lc = _loading()
    quadratic = sk.damping("quadratic", quadratic=1e7)
    sea = _beam_sea()
    with warnings.catch_warnings():
        warnings.simplefilter("error", sk.SeakeepWarning)
        rao = sk.solve_motions(_db(COARSE), lc, damping=quadratic, sea_state=sea)
    beam = int(np.argmin(np.abs(rao.heading - np.pi / 2)))
    b_eq = np.interp(WN, rao.omega, rao.damping.values[:, beam, 0, 3, 3])
    zeta = (B44 + b_eq) / B_CRITICAL
    assert zeta > 0.03 and _steps_at_resonance(COARSE, zeta) < STEPS_PER_BANDWIDTH
    assert _steps_at_resonance(rao.omega, zeta) >= STEPS_PER_BANDWIDTH
    assert rao.omega.size < sk.solve_motions(_db(COARSE), lc).omega.size
    fine = sk.solve_motions(_db(np.linspace(0.2, 2.0, 4001)), lc, damping=quadratic, sea_state=sea, refine=False)
    assert rao.info["roll_std"][beam, 0] == pytest.approx(fine.info["roll_std"][beam, 0], rel=5e-3)


def test_thin_peak_warning_judges_with_the_linearised_damping():
    """On the database's grid (refine=False, 0.05 rad/s steps) the radiation-only band (ζ = 0.01, Δω = 0.022 rad/s)
    spans 0.45 steps: the solve warns. With quadratic damping linearised in the beam sea to ζ ≈ 0.5 (B2 = 1e9) the
    band the solve actually has spans ≈ 22 steps: no warning; with B2 = 1e6 (ζ ≈ 0.015, 0.67 steps) it still warns — the
    warning uses the damping returned in ``rao.damping``, not the radiation damping alone."""
    lc, sea = _loading(), _beam_sea()
    with pytest.warns(sk.SeakeepWarning, match="half-power bandwidth"):
        sk.solve_motions(_db(COARSE), lc, refine=False)
    with warnings.catch_warnings():
        warnings.simplefilter("error", sk.SeakeepWarning)
        sk.solve_motions(_db(COARSE), lc, damping=sk.damping("quadratic", quadratic=1e9), sea_state=sea,
                         refine=False)
    with pytest.warns(sk.SeakeepWarning, match="roll resonance .* half-power bandwidth"):
        sk.solve_motions(_db(COARSE), lc, damping=sk.damping("quadratic", quadratic=1e6), sea_state=sea,
                         refine=False)
