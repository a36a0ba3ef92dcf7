"""Self-consistent limiting wave heights against brute-force bisection with full re-linearisation."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

import seakeep_core as sk
from seakeep_core.criteria import Mpe, Rms
from seakeep_core.statistics._inputs import GridSeaState
from seakeep_core.statistics._skp import unit_hs_sea_states

PERIODS = (6.0, 9.0, 13.0)


def _roll_db():
    """Constant coefficients; roll and sway excited in proportion to sin β, heave everywhere."""
    omega = np.linspace(0.2, 2.0, 40)
    heading = np.deg2rad(np.arange(0, 360, 30.0))
    force = np.zeros((omega.size, heading.size, 6), complex)
    force[..., 3] = 1e6 * np.round(np.sin(heading), 12)[None, :] * (1 + 0.2j * omega[:, None])
    force[..., 1] = 2e5 * np.round(np.sin(heading), 12)[None, :]
    force[..., 2] = 5e5
    diag = np.diag
    ds = sk.build_dataset(omega=omega, heading=heading,
                          added_mass=np.broadcast_to(diag([1e4, 1e4, 1e5, 4e6, 1e8, 1e8]), (omega.size, 6, 6)),
                          radiation_damping=np.broadcast_to(diag([1e3, 1e3, 1e5, 1e4, 1e7, 1e7]),
                                                            (omega.size, 6, 6)),
                          excitation=force, hydrostatic_stiffness=diag([0, 0, 1e6, 0, 0, 0]), rho=1025.0, g=9.81,
                          displacement_volume=1e5 / 1025, source={"engine": "test"})
    return sk.HydroDB(ds)


def _case():
    db = _roll_db()
    lc = sk.LoadingCondition(mass=1e5, cog=(0, 0, 0), inertia=np.diag([2e7, 1e8, 1e8]), gmt=3e7 / (9.81 * 1e5),
                             gml=100.0)
    damping = [sk.damping("quadratic", linear=2e5, quadratic=4e7)]
    responses = [sk.response("motion", dof="roll", label="roll"),
                 sk.response("point_acceleration", point=(0.0, 0.0, 6.0), axis="y", label="acc_y")]
    criteria = [Rms(response="roll", allowable=np.deg2rad(4.0), id="roll"),
                Mpe(response="acc_y", allowable=1.2, id="acc_y_mpe")]
    return db, lc, damping, responses, criteria


def _brute_force(db, lc, damping, responses, crit, period, psi, **restraints):
    """Bisection on utilisation(Hs) = 1, re-solving the motions with the damping linearised at every trial Hs."""
    unit, _ = unit_hs_sea_states([period], spectrum="issc", period_kind="tp", omega=db.omega)
    beta = np.mod(-psi, 2 * np.pi)
    response = next(r for r in responses if r.key == crit.response)

    def utilisation(hs):
        sea = GridSeaState(unit.omega, unit.direction, unit.variance[0] * hs**2)
        rao = sk.solve_motions(db, lc, damping=damping, headings=[beta], sea_state=sea, tolerance=1e-10,
                               refine=False, **restraints)
        m = sk.response_moments(response.transfer(rao), sea, ship_heading=psi, speed=0.0,
                                orders=crit.required_orders)
        return float(crit.utilisation({n: m.sel(order=n).values.ravel() for n in crit.required_orders})[0])

    return brentq(lambda h: utilisation(h) - 1.0, 0.05, 60.0, xtol=1e-8, rtol=1e-9)


def test_consistent_limits_equal_brute_force_bisection():
    """Source: brute force (scipy brentq on utilisation(Hs) − 1 with a full stochastic re-linearisation
    through solve_motions and the statistics kernel at every trial Hs). Per criterion, period and heading the
    self-consistent limits agree within 1e-3 relative (iteration tolerance 1e-6); zero responses (beam-on
    roll and sway vanish at β = 0) give no limit (inf), so the steepness limit governs."""
    db, lc, damping, responses, criteria = _case()
    psi = np.deg2rad([0.0, 90.0, 120.0])
    ds = sk.limiting_hs_consistent(criteria, responses, db, lc, damping=damping, periods=PERIODS,
                                   period_kind="tp", ship_headings=psi, speeds=[0.0], tolerance=1e-6,
                                   refine=False)  # the brute force solves on the database grid too
    assert ds.attrs["limiting_hs_method"] == "self-consistent"
    assert set(ds.data_vars) == {"limiting_hs", "governing", "criterion_limiting_hs"}
    for p, period in enumerate(PERIODS):
        assert np.all(np.isinf(ds["criterion_limiting_hs"].values[p, 0, 0, :2]))
        assert ds["governing"].values[p, 0, 0] == "steepness"
        for j in (1, 2):
            for c, crit in enumerate(criteria):
                expected = _brute_force(db, lc, damping, responses, crit, period, psi[j])
                got = ds["criterion_limiting_hs"].values[p, j, 0, c]
                assert got == pytest.approx(expected, rel=1e-3), (period, np.rad2deg(psi[j]), crit.key)


B1, B2 = 2e5, 4e7  # the quadratic roll damping of _case(): B_eq = B1 + √(8/π) σ_φ̇ B2 (Roberts & Spanos)


def _brute_force_spread(db, lc, damping, responses, crit, unit, psi):
    """Bisection on utilisation(Hs) = 1 in a short-crested sea, two independent steps at every trial Hs:
    solve_motions' stochastic linearisation in that sea gives σ_φ̇ of the column at β = −ψ, then the RAOs on all
    headings are re-solved with the closed-form equivalent damping B1 + √(8/π) σ_φ̇ B2 as a linear damping, and the
    statistics kernel integrates the spread sea at ship heading ψ."""
    headings = db.dataset["heading"].values
    j = int(np.argmin(np.abs(np.mod(-psi, 2 * np.pi) - headings)))
    response = next(r for r in responses if r.key == crit.response)

    def utilisation(hs):
        sea = GridSeaState(unit.omega, unit.direction, unit.variance[0] * hs**2)
        rao = sk.solve_motions(db, lc, damping=damping, headings=headings, sea_state=sea, tolerance=1e-10,
                               refine=False)
        b_eq = B1 + np.sqrt(8 / np.pi) * rao.info["roll_velocity_std"][j, 0] * B2
        fixed = sk.solve_motions(db, lc, damping=sk.damping("linear", absolute={"roll": b_eq}), headings=headings,
                                 refine=False)
        m = sk.response_moments(response.transfer(fixed), sea, ship_heading=psi, speed=0.0,
                                orders=crit.required_orders)
        return float(crit.utilisation({n: m.sel(order=n).values.ravel() for n in crit.required_orders})[0])

    return brentq(lambda h: utilisation(h) - 1.0, 0.05, 60.0, xtol=1e-8, rtol=1e-9)


def test_short_crested_limits_equal_brute_force_bisection():
    """Source: brute force (brentq on utilisation(Hs) − 1; at every trial Hs the stochastic linearisation of
    solve_motions in the spread sea, then a re-solve with the closed-form equivalent linear damping and the
    statistics kernel, _brute_force_spread). cos-2s spreading (s = 5) round 10° directions: per criterion, period
    and ship heading the self-consistent limits agree within 1e-6 relative (measured 2e-10; iteration tolerance
    1e-6 on the log-residual), and they differ from
    the long-crested limits (the spread sea reaches the roll-free headings)."""
    db, lc, damping, responses, criteria = _case()
    spreading = sk.spreading("cos2s", s=5)
    psi = np.deg2rad([60.0, 90.0])
    periods = (6.0, 13.0)
    ds = sk.limiting_hs_consistent(criteria, responses, db, lc, damping=damping, periods=periods,
                                   period_kind="tp", ship_headings=psi, spreading=spreading, tolerance=1e-6,
                                   refine=False)
    long = sk.limiting_hs_consistent(criteria, responses, db, lc, damping=damping, periods=periods,
                                     period_kind="tp", ship_headings=psi, tolerance=1e-6, refine=False)
    unit_seas = [unit_hs_sea_states([t], spectrum="issc", period_kind="tp", omega=db.omega, spreading=spreading)[0]
                 for t in periods]
    for p, unit in enumerate(unit_seas):
        for j in range(psi.size):
            for c, crit in enumerate(criteria):
                expected = _brute_force_spread(db, lc, damping, responses, crit, unit, psi[j])
                got = ds["criterion_limiting_hs"].values[p, j, 0, c]
                assert got == pytest.approx(expected, rel=1e-6), (periods[p], np.rad2deg(psi[j]), crit.key)
    assert not np.allclose(ds["criterion_limiting_hs"].values[..., :2], long["criterion_limiting_hs"].values[..., :2],
                           rtol=1e-2)


def test_restrained_limits_equal_brute_force_bisection():
    """Source: brute force as test_consistent_limits_equal_brute_force_bisection, with the restraints passed to
    solve_motions at every trial Hs: sway held, a roll spring and damper about a point 2 m above the reference
    point (so they couple sway and roll before sway is held). Agreement within 1e-6 relative (measured 2e-8); the
    restraints change the limits."""
    db, lc, damping, responses, criteria = _case()
    restraints = {"restrained": ("sway",), "external_stiffness": np.diag([0, 1e5, 0, 5e6, 0, 0]),
                  "external_damping": np.diag([0, 0, 0, 3e5, 0, 0]), "external_point": (0.0, 0.0, 2.0)}
    psi = np.deg2rad([90.0, 120.0])
    ds = sk.limiting_hs_consistent(criteria, responses, db, lc, damping=damping, periods=PERIODS[:2],
                                   period_kind="tp", ship_headings=psi, tolerance=1e-6, refine=False, **restraints)
    free = sk.limiting_hs_consistent(criteria, responses, db, lc, damping=damping, periods=PERIODS[:2],
                                     period_kind="tp", ship_headings=psi, tolerance=1e-6, refine=False)
    for p, period in enumerate(PERIODS[:2]):
        for j in range(psi.size):
            for c, crit in enumerate(criteria):
                expected = _brute_force(db, lc, damping, responses, crit, period, psi[j], **restraints)
                got = ds["criterion_limiting_hs"].values[p, j, 0, c]
                assert got == pytest.approx(expected, rel=1e-6), (period, np.rad2deg(psi[j]), crit.key)
    assert not np.allclose(ds["criterion_limiting_hs"].values, free["criterion_limiting_hs"].values, rtol=1e-2)


def test_linear_damping_reproduces_the_linear_shortcut():
    """Source: limiting_hs on unit-Hs moments of fixed RAOs (exact for linear damping). Without
    amplitude-dependent damping the self-consistent limits equal the shortcut's to 1e-9 relative."""
    db, lc, _, responses, criteria = _case()
    damping = [sk.damping("linear", fraction={"roll": 0.05})]
    psi = np.deg2rad([60.0, 90.0])
    ds = sk.limiting_hs_consistent(criteria, responses, db, lc, damping=damping, periods=PERIODS,
                                   period_kind="tp", ship_headings=psi, refine=False)
    rao = sk.solve_motions(db, lc, damping=damping, refine=False)
    m = sk.criteria.unit_hs_moments([r.transfer(rao) for r in responses], PERIODS, period_kind="tp",
                                    ship_heading=psi, speed=0.0)
    ref = sk.limiting_hs(criteria, m)
    np.testing.assert_allclose(ds["criterion_limiting_hs"].values, ref["criterion_limiting_hs"].values, rtol=1e-9)
    assert (ds["governing"].values == ref["governing"].values).all()


@pytest.mark.parametrize(("change", "match"), [
    ({"responses": []}, "responses must be Response"),
    ({"criteria": [Rms(response="pitch", allowable=0.1)]}, "names response 'pitch'"),
    ({"ship_headings": [0.0, 2 * np.pi]}, "ship_headings repeat"),
    ({"headings": [0.0, np.pi]}, "headings= is for short-crested seas"),
    ({"restrained": ("heel",)}, "heel"),
])
def test_bad_input_is_a_clear_error(change, match):
    """Bad input names the argument and the value (no raw traceback)."""
    db, lc, damping, responses, criteria = _case()
    kwargs = {"criteria": criteria, "responses": responses, "ship_headings": [np.pi / 2], **change}
    with pytest.raises(sk.InputError, match=match):
        sk.limiting_hs_consistent(kwargs["criteria"], kwargs["responses"], db, lc, damping=damping,
                                  periods=PERIODS, ship_headings=kwargs["ship_headings"],
                                  **{k: v for k, v in change.items() if k in ("headings", "restrained")})
