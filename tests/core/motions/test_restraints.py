"""Restrained degrees of freedom and external springs/dampers in solve_motions.

The systems are synthetic (constant coefficients, a 44 s roll period), so the plausibility checks of a
real ship are off (``checks=None``) except where a test says otherwise.
"""

from __future__ import annotations

import numpy as np
import pytest

import seakeep_core as sk
from seakeep_core.conventions import DOFS
from seakeep_core.motions._loading import skew

OMEGA = np.linspace(0.3, 2.0, 18)
HEADING = np.deg2rad(np.arange(0, 360, 45.0))


def _coupled_db():
    """Constant coefficients with sway–roll and surge–pitch couplings, every DOF excited."""
    a = np.diag([1e4, 2e4, 1e5, 4e6, 1e8, 1e8])
    a[1, 3] = a[3, 1] = 3e4
    a[0, 4] = a[4, 0] = -2e4
    b = np.diag([1e3, 2e3, 1e5, 2e5, 1e7, 1e7])
    force = np.zeros((OMEGA.size, HEADING.size, 6), complex)
    force[:] = np.array([1e4, 3e4j, 5e5, 1e6, 2e6 + 1e5j, 4e5])
    force *= (1 + 0.1 * np.cos(HEADING))[None, :, None]
    ds = sk.build_dataset(omega=OMEGA, heading=HEADING, added_mass=np.broadcast_to(a, (OMEGA.size, 6, 6)),
                          radiation_damping=np.broadcast_to(b, (OMEGA.size, 6, 6)), excitation=force,
                          hydrostatic_stiffness=np.diag([0, 0, 1e6, 0, 0, 0]), rho=1025.0, g=9.81,
                          displacement_volume=1e5 / 1025, source={"engine": "test"})
    return sk.HydroDB(ds)


def _loading(gmt=0.5):
    return sk.LoadingCondition(mass=1e5, cog=(0.0, 0.0, 1.0), inertia=np.diag([2e7, 1e8, 1e8]), gmt=gmt, gml=100.0)


def test_held_dofs_are_zero_and_the_rest_is_the_reduced_system():
    """Source: the reduced system solved by hand (numpy: rows and columns of the held DOFs deleted from
    Z = C − ω²(M + A) + iω(B + B_add)). Held surge and yaw are zero exactly; the other DOFs agree to 1e-10."""
    db, lc = _coupled_db(), _loading()
    damping = sk.damping("linear", fraction={"roll": 0.05})
    rao = sk.solve_motions(db, lc, damping=damping, restrained=("surge", "yaw"), headings=HEADING, refine=False,
                           checks=None)
    assert np.all(rao.data.sel(dof=["surge", "yaw"]).values == 0)
    free = [1, 2, 3, 4]
    full = sk.solve_motions(db, lc, damping=damping, headings=HEADING, refine=False, checks=None)
    m = lc.mass_matrix(db.reference_point, db.rho)
    c = lc.restoring_matrix(db)
    a, b = db.dataset["added_mass"].values[0], db.dataset["radiation_damping"].values[0]
    b_add = full.damping.values[0, 0, 0]
    f = db.dataset["excitation"].transpose("omega", "heading", ..., "influenced_dof").values.reshape(
        OMEGA.size, HEADING.size, 6)
    for i, w in enumerate(OMEGA):
        z = c - w**2 * (m + a[i]) + 1j * w * (b[i] + b_add)
        z_r = z[np.ix_(free, free)]
        expected = np.linalg.solve(z_r[None], f[i][:, free, None])[..., 0]
        np.testing.assert_allclose(rao.data.values[i, :, 0][:, free], expected, rtol=1e-10)
    assert rao.info["restrained"] == ("surge", "yaw")


def test_stiff_spring_converges_to_the_held_case():
    """Source: the held case. A surge spring k about the reference point gives surge → 0 as 1/k and the other
    DOFs → the held solution: at k = 1e13 N/m within 1e-5 relative of the largest RAO, and closer than at 1e10."""
    db, lc = _coupled_db(), _loading()
    held = sk.solve_motions(db, lc, restrained=("surge",), checks=None).data.values
    errors = []
    for k in (1e10, 1e13):
        spring = np.zeros((6, 6))
        spring[0, 0] = k
        sprung = sk.solve_motions(db, lc, external_stiffness=spring, checks=None).data.values
        errors.append(np.abs(sprung - held).max() / np.abs(held).max())
    assert errors[1] < 1e-5
    assert errors[1] < errors[0]


def test_matrices_about_a_point_are_transformed_to_the_reference_point():
    """Source: hand statics — a sway spring k and a sway damper c at height h above the reference point act on
    sway and roll as K22 = k, K24 = K42 = −k h, K44 = k h² (u_y = η2 − h η4); solving with those matrices about
    the reference point gives the same RAOs to 1e-12."""
    db, lc = _coupled_db(), _loading()
    k, c, h = 5e6, 2e5, 7.0
    at_point = np.zeros((6, 6))
    at_point[1, 1] = 1.0
    about_ref = np.zeros((6, 6))
    about_ref[1, 1], about_ref[1, 3], about_ref[3, 1], about_ref[3, 3] = 1.0, -h, -h, h * h
    point = db.reference_point + np.array([0.0, 0.0, h])
    one = sk.solve_motions(db, lc, external_stiffness=k * at_point, external_damping=c * at_point,
                           external_point=point, checks=None).data.values
    two = sk.solve_motions(db, lc, external_stiffness=k * about_ref, external_damping=c * about_ref,
                           checks=None).data.values
    np.testing.assert_allclose(one, two, rtol=1e-12, atol=1e-15)
    t = np.eye(6)
    t[:3, 3:] = -skew(point - db.reference_point)
    np.testing.assert_allclose(t.T @ at_point @ t, about_ref, atol=1e-12)


def test_restrained_roll_admits_a_negative_gm():
    """A tank model held in roll may have GMT ≤ 0: solving with roll held works (roll RAO zero); free roll with
    the same GMT is refused naming GMT, and a roll spring too weak to stabilise it is refused naming roll."""
    db, lc = _coupled_db(), _loading(gmt=-0.2)
    rao = sk.solve_motions(db, lc, restrained=["roll"], checks=None)
    assert np.all(rao.dof("roll").values == 0)
    # the roll-period plausibility check is skipped for a held roll (its GMT ≤ 0 has no period)
    roll_only = sk.PhysicalChecks(displacement_tolerance=None, heave_period=None, pitch_period=None,
                                  block_coefficient=None)
    held = sk.solve_motions(db, lc, restrained=["roll"], checks=roll_only)
    np.testing.assert_array_equal(held.data.values, rao.data.values)
    assert np.isnan(rao.natural_periods["roll"])
    with pytest.raises(sk.InputError, match="GMT"):
        sk.solve_motions(db, lc, checks=None)
    weak = np.zeros((6, 6))
    weak[3, 3] = 1e3
    with pytest.raises(sk.InputError, match="roll stiffness"):
        sk.solve_motions(db, lc, external_stiffness=weak, checks=None)


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"restrained": ("surg",)}, r"unknown degree of freedom 'surg'.*did you mean 'surge'"),
    ({"restrained": DOFS}, "all six"),
    ({"external_stiffness": np.eye(3)}, "external_stiffness must be a finite 6×6"),
    ({"external_damping": np.full((6, 6), np.nan)}, "external_damping must be a finite 6×6"),
    ({"external_stiffness": np.eye(6), "external_point": (1.0, 2.0)}, "external_point"),
])
def test_bad_restraints_are_clear_errors(kwargs, match):
    """Bad restraint arguments name the argument, the value and what is expected."""
    with pytest.raises(sk.InputError, match=match):
        sk.solve_motions(_coupled_db(), _loading(), **kwargs, checks=None)
