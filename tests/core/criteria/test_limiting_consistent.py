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


def _brute_force(db, lc, damping, responses, crit, period, psi):
    """Bisection on utilisation(Hs) = 1, re-solving the motions with the damping linearised at every trial Hs."""
    unit, _ = unit_hs_sea_states([period], spectrum="issc", period_kind="tp", omega=db.omega)
    beta = np.mod(-psi, 2 * np.pi)
    response = next(r for r in responses if r.key == crit.response)

    def utilisation(hs):
        sea = GridSeaState(unit.omega, unit.direction, unit.variance[0] * hs**2)
        rao = sk.solve_motions(db, lc, damping=damping, headings=[beta], sea_state=sea, tolerance=1e-10,
                               refine=False)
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
])
def test_bad_input_is_a_clear_error(change, match):
    """Bad input names the argument and the value (no raw traceback)."""
    db, lc, damping, responses, criteria = _case()
    kwargs = {"criteria": criteria, "responses": responses, "ship_headings": [np.pi / 2], **change}
    with pytest.raises(sk.InputError, match=match):
        sk.limiting_hs_consistent(kwargs["criteria"], kwargs["responses"], db, lc, damping=damping,
                                  periods=PERIODS, ship_headings=kwargs["ship_headings"])
