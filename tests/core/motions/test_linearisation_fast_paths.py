"""The element-wise linearisation paths (low-rank update, sea-state projection) against direct solves."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

import seakeep_core as sk
from seakeep_core.motions._lowrank import LowRankSystem
from seakeep_core.motions._projection import SeaProjection
from seakeep_core.motions._solve import MotionSystem


def _roll_db(make_db):
    """A constant-coefficient database with roll, sway and heave excitation varying with heading."""
    omega = np.linspace(0.2, 2.0, 40)
    heading = np.deg2rad(np.arange(0, 360, 30.0))
    force = np.zeros((omega.size, heading.size, 6), complex)
    force[..., 3] = 1e6 * np.sin(heading)[None, :] * (1 + 0.2j * omega[:, None])
    force[..., 1] = 2e5 * np.sin(heading)[None, :]
    force[..., 2] = 5e5
    ds = sk.build_dataset(omega=omega, heading=heading,
                          added_mass=np.broadcast_to(np.diag([1e4, 1e4, 1e5, 4e6, 1e8, 1e8]), (omega.size, 6, 6)),
                          radiation_damping=np.broadcast_to(np.diag([1e3, 1e3, 1e5, 1e4, 1e7, 1e7]),
                                                            (omega.size, 6, 6)),
                          excitation=force, hydrostatic_stiffness=np.diag([0, 0, 1e6, 0, 0, 0]), rho=1025.0,
                          g=9.81, displacement_volume=1e5 / 1025, source={"engine": "test"})
    return sk.HydroDB(ds)


def _loading():
    return sk.LoadingCondition(mass=1e5, cog=(0, 0, 0), inertia=np.diag([2e7, 1e8, 1e8]), gmt=3e7 / (9.81 * 1e5),
                               gml=100.0)


def test_projection_equals_the_statistics_kernel(make_db):
    """Source: the kernel :func:`response_moments` (same interpolation weights, regrouped). A complex
    transfer on a coarse grid in a short-crested sea on a different, finer ω grid with a speed: the
    projected moments equal the kernel's to 1e-10 relative."""
    rng = np.random.default_rng(3)
    omega = np.linspace(0.3, 2.0, 25)
    heading = np.deg2rad(np.arange(0, 360, 20.0))
    speed = np.array([0.0, 4.0])
    h = rng.normal(size=(omega.size, heading.size, 2)) + 1j * rng.normal(size=(omega.size, heading.size, 2))
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=3.0, tp=8.0), 0.4, sk.spreading("cos2s", s=6))],
                                      omega=np.linspace(0.2, 2.4, 91))
    psi = np.deg2rad([0.0, 35.0, 190.0])
    proj = SeaProjection(omega, heading, speed, sea, psi, g=9.81, water_depth=np.inf, orders=(0, 2, 4))
    mine = proj.moments(h[None, None])[0]  # (j, U, n)
    transfer = xr.DataArray(h, dims=("omega", "heading", "speed"),
                            coords={"omega": omega, "heading": heading, "speed": speed})
    with pytest.warns(sk.SeakeepWarning):  # energy above 2 rad/s is outside the transfer
        ref = sk.response_moments(transfer, sea, ship_heading=psi, speed=speed, orders=(0, 2, 4),
                                  energy_tolerance=0.0)
    np.testing.assert_allclose(mine, ref.transpose("ship_heading", "speed", "order").values, rtol=1e-10)


def test_low_rank_update_equals_a_direct_solve(make_db):
    """Source: a direct 6×6 solve with the same total damping. The Woodbury update of the factorised
    fixed-damping system gives the RAOs of every DOF to 1e-10 relative, for a batch of statistics."""
    db = _roll_db(make_db)
    system = MotionSystem(db, _loading(), db.omega, db.dataset["heading"].values, np.array([0.0]))
    model = sk.damping("quadratic", linear=1e6, quadratic=5e7)
    fixed = sk.damping("linear", fraction={"heave": 0.05}).damping(system.context())
    low = LowRankSystem(system, fixed, [model])
    sd = np.array([0.01, 0.05, 0.2])[:, None, None, None]
    xi = low.response(sd, sd)
    for i in range(sd.shape[0]):
        b = fixed + model.damping(system.context(roll_velocity_std=sd[i], roll_std=sd[i]))
        direct = system.solve(b)
        np.testing.assert_allclose(xi[i], direct, rtol=1e-10, atol=1e-10 * np.abs(direct).max())


@pytest.mark.parametrize("spreading", [None, ("cos2s", 4)])
def test_converged_statistics_are_a_fixed_point_of_the_direct_path(make_db, spreading):
    """Source: brute force — for each heading column j, the RAO re-solved directly on the whole grid with the
    damping at the converged σ_φ̇(j), and its roll moments from the statistics kernel at the ship heading
    that puts the mean wave direction at β_j, give back σ_φ̇(j) within 1e-6 relative (tolerance 1e-9)."""
    db = _roll_db(make_db)
    lc = _loading()
    model = sk.damping("quadratic", linear=1e6, quadratic=5e7)
    spread = None if spreading is None else sk.spreading(spreading[0], s=spreading[1])
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=4.0, tp=7.0), 0.0, spread)],
                                      omega=np.linspace(0.2, 2.0, 73))
    rao = sk.solve_motions(db, lc, damping=model, sea_state=sea, tolerance=1e-9)
    sigma = rao.info["roll_velocity_std"]
    system = MotionSystem(db, lc, rao.omega, rao.heading, rao.speed)
    for j in (1, 3, 5):
        sd = np.full((1, 1, 1), sigma[j, 0])
        xi = system.solve(model.damping(system.context(roll_velocity_std=sd, roll_std=sd)))
        roll = xr.DataArray(xi[..., 3], dims=("omega", "heading", "speed"),
                            coords={"omega": rao.omega, "heading": rao.heading, "speed": rao.speed})
        m2 = sk.response_moments(roll, sea, ship_heading=-rao.heading[j], speed=0.0, orders=(2,))
        assert float(np.sqrt(m2.values.ravel()[0])) == pytest.approx(sigma[j, 0], rel=1e-6)
        # the returned column j is the direct solve at its own statistics
        np.testing.assert_allclose(rao.data.values[:, j], xi[:, j], rtol=1e-6, atol=1e-9 * np.abs(xi).max())


def test_ikeda_sea_state_damping_equals_its_damping(repo_root):
    """Source: the model's own ``damping()`` (stochastic linearisation per call). Ikeda's
    ``sea_state_damping`` (amplitude polynomial fitted once) gives the same B44 for a batch of statistics to
    1e-12 relative, and acts on roll only."""
    import warnings

    from seakeep_core.analysis import load_analysis

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        a = load_analysis(repo_root / "examples" / "monohull" / "analysis.toml")
        db = a.hydrodb.interp(draft=a.loading.draft)
        system = MotionSystem(db, a.loading, db.omega[db.omega > 0], np.deg2rad([45.0, 90.0]), np.array([0.0]))
    ikeda = next(m for m in a.damping if m.amplitude_dependent)
    dofs, evaluate = ikeda.sea_state_damping(system.context())
    assert dofs == (3,)
    sd = np.array([0.005, 0.02, 0.08])[:, None, None, None]
    block = evaluate(sd, sd / 0.4)
    for i in range(sd.shape[0]):
        direct = ikeda.damping(system.context(roll_velocity_std=sd[i], roll_std=sd[i] / 0.4))
        np.testing.assert_allclose(block[i, ..., 0, 0], direct[..., 3, 3], rtol=1e-12)
