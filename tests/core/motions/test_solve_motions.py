"""solve_motions against closed-form single-degree-of-freedom solutions."""

from __future__ import annotations

import numpy as np
import pytest

import seakeep_core as sk

M, A33, B33, C33, F3 = 1.0e5, 2.0e4, 3.0e4, 1.5e6, 2.0e5


def _heave_db(make_db):
    return make_db(added=[1e4, 1e4, A33, 1e5, 1e6, 1e6], damping=[0, 0, B33, 0, 0, 0],
                   stiffness=[0, 0, C33, 0, 0, 0], force=[0, 0, F3, 0, 0, 0], displacement_volume=M / 1025.0)


#: the synthetic systems are not ships (heave period 1.8 s): no plausibility checks
NO_CHECKS = {"checks": None}


def _lc(**kw):
    return sk.LoadingCondition(**{"mass": M, "cog": (0, 0, 0), "radii_of_gyration": (3, 8, 8), "gmt": 2.0,
                                  "gml": 50.0, **kw})


def test_heave_rao_equals_mass_spring_damper(make_db):
    """ξ3 = F3 / (−ω²(m + A33) + iωB33 + C33): closed-form forced mass–spring–damper (e.g. Newland 1989 §2);
    relative tolerance 1e-12."""
    db = _heave_db(make_db)
    rao = sk.solve_motions(db, _lc(), **NO_CHECKS)
    w = rao.omega[:, None]
    expected = F3 / (-w**2 * (M + A33) + 1j * w * B33 + C33)
    assert np.allclose(rao.dof("heave").values[..., 0], expected, rtol=1e-12, atol=0)
    assert rao.data.dims == ("omega", "heading", "speed", "dof")
    assert rao.data.dtype == complex


def test_natural_periods_match_sqrt_mass_over_stiffness(make_db):
    """Tn = 2π √((m + A)/C) with frequency-independent A (exact to 1e-9)."""
    rao = sk.solve_motions(_heave_db(make_db), _lc(), **NO_CHECKS)
    assert rao.natural_periods["heave"] == pytest.approx(2 * np.pi * np.sqrt((M + A33) / C33), rel=1e-9)


@pytest.mark.parametrize("zeta", [0.02, 0.05, 0.1])
def test_roll_peak_height_follows_damping_ratio(make_db, zeta):
    """At ω = ωn the roll response is F44 / (ωn B) with B = 2ζ√((I + A44) C44): the peak height is inversely
    proportional to the damping ratio (SDOF theory); relative tolerance 1e-9 at the exact ωn."""
    i44, a44 = M * 3.0**2, 4.0e5
    c44 = 1025 * 9.81 * (M / 1025) * 2.0
    wn = np.sqrt(c44 / (i44 + a44))
    db = make_db(omega=np.sort(np.append(np.linspace(0.2, 3, 40), wn)), added=[1e4, 1e4, A33, a44, 1e6, 1e6],
                 stiffness=[0, 0, C33, 0, 0, 0], force=[0, 0, 0, 1e6, 0, 0], displacement_volume=M / 1025.0)
    rao = sk.solve_motions(db, _lc(), damping=sk.damping("linear", fraction={"roll": zeta}), omegas=[wn],
                           **NO_CHECKS)
    b = 2 * zeta * np.sqrt((i44 + a44) * c44)
    assert abs(rao.dof("roll").values[0, 0, 0]) == pytest.approx(1e6 / (wn * b), rel=1e-9)


def test_headings_expand_and_speeds_broadcast(make_db):
    """A 0–180° database is expanded to 0–360° by symmetry for the default headings."""
    db = make_db(heading=np.deg2rad(np.arange(0, 181, 30.0)), stiffness=[0, 0, C33, 0, 0, 0],
                 force=[0, 0, F3, 0, 0, 0], displacement_volume=M / 1025.0)
    rao = sk.solve_motions(db, _lc())
    assert np.rad2deg(rao.heading).max() > 180


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"speeds": [-1.0]}, "speeds must be >= 0"),
    ({"omegas": [0.0, 1.0]}, "omegas must be > 0"),
    ({"damping": ["linear"]}, "damping must be DampingModel"),
])
def test_bad_solver_arguments(make_db, kwargs, match):
    with pytest.raises(sk.InputError, match=match):
        sk.solve_motions(_heave_db(make_db), _lc(), **kwargs)


def test_negative_damping_fraction_is_refused():
    with pytest.raises(sk.InputError, match="fraction\\['roll'\\] must be finite and >= 0"):
        sk.damping("linear", fraction={"roll": -0.01})
