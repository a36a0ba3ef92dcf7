"""Tuning test cases: a 1-DOF roll oscillator as a tuning model: constant coefficients, every other DOF held.

Roll obeys (C44 − ω²(J + A44) + iω B44) φ = F44 with C44 = ρg∇·GMT, so its RAO, moments and their
derivatives have closed forms that the tuning tests compare with.
"""

from __future__ import annotations

import numpy as np

import seakeep_core as sk
from seakeep_core.tuning import TuningModel

RHO, G = 1025.0, 9.81
MASS, KXX, A44, F44, GMT = 1.0e6, 4.0, 2.0e6, 1.0e6, 1.5
HELD = ("surge", "sway", "heave", "pitch", "yaw")


def oscillator_db(omega):
    omega = np.asarray(omega, float)
    heading = np.deg2rad([0.0, 90.0, 180.0, 270.0])
    a = np.diag([1e4, 1e4, 1e4, A44, 1e6, 1e6])
    f = np.zeros((omega.size, heading.size, 6), complex)
    f[..., 3] = F44
    ds = sk.build_dataset(omega=omega, heading=heading, added_mass=np.broadcast_to(a, (omega.size, 6, 6)),
                          radiation_damping=np.zeros((omega.size, 6, 6)), excitation=f,
                          hydrostatic_stiffness=np.diag([0, 0, 1e6, 0, 0, 0]), rho=RHO, g=G,
                          displacement_volume=MASS / RHO, source={"engine": "test"})
    return sk.HydroDB(ds)


def roll_sea(hs=3.0, tp=8.0):
    return sk.SeaState.from_components([(sk.spectrum("jonswap", hs=hs, tp=tp), 0.0, None)],
                                       omega=np.linspace(0.2, 3.2, 301))


def oscillator_model(zeta=0.05, omegas=None):
    """The roll oscillator with ``zeta`` of critical roll damping, solved on ``omegas`` (default the sea's grid)."""
    sea = roll_sea()
    omega = sea.omega if omegas is None else omegas
    lc = sk.LoadingCondition(mass=MASS, cog=(0, 0, 0), radii_of_gyration=(KXX, 10.0, 10.0), gmt=GMT, gml=100.0)
    return TuningModel(hydrodb=oscillator_db(omega), loading=lc,
                       damping=(sk.damping("linear", fraction={"roll": zeta}),),
                       solve_options={"restrained": HELD, "checks": None, "omegas": omega, "refine": False})


def analytic_roll_m0(sea, *, kxx=KXX, gmt=GMT, zeta=0.05):
    """m0 = Σ |φ/ζa|²(ω) · variance(ω) over the sea's quadrature cells (long-crested)."""
    w = sea.omega
    inertia = MASS * kxx**2 + A44
    c44 = RHO * G * (MASS / RHO) * gmt
    b = zeta * 2 * np.sqrt(inertia * c44)
    h2 = F44**2 / ((c44 - w**2 * inertia) ** 2 + (w * b) ** 2)
    return float(np.sum(h2 * sea.variance.sum(axis=-1)))
