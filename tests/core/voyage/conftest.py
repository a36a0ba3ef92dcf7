"""A small voyage case: the shipped barge (linear damping) on a short route through a small synthetic hindcast."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import seakeep_core as sk
from seakeep_core.metocean import canonicalise, synthetic_hindcast
from seakeep_core.voyage import Route

ROOT = Path(__file__).resolve().parents[3]
SPEED = 8.0 * sk.conventions.KNOT


def _barge_transfers(omega_max=None):
    db = sk.open_hydrodb(ROOT / "examples/vessels/barge/barge.nc")
    lc = sk.LoadingCondition(mass=36.9e6, cog=(75.0, 0.0, 11.51), radii_of_gyration=(25.97, 42.12, 38.40),
                             gmt=13.71, gml=303.99, draft=6.0)
    import warnings

    omegas = None if omega_max is None else db.omega[db.omega <= omega_max + 1e-9]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)  # zero-speed database: STF forward speed
        rao = sk.solve_motions(db, lc, damping=[sk.damping("linear", fraction={"roll": 0.10})],
                               speeds=[0.0, SPEED], omegas=omegas)
    responses = [sk.response("motion", dof="roll", label="roll"), sk.response("motion", dof="pitch", label="pitch"),
                 sk.response("point_acceleration", point=(75.0, 0.0, 16.0), axis="z", label="acc_z@jackup")]
    return [r.transfer(rao) for r in responses]


@pytest.fixture(scope="session")
def barge_transfers():
    """Roll, pitch and vertical acceleration at the jack-up of the shipped barge at 0 and 8 kn (ω to 3 rad/s)."""
    return _barge_transfers()


@pytest.fixture(scope="session")
def short_transfers():
    """The same transfers cut at 1.6 rad/s (where the barge database ended before): wave energy lies beyond."""
    return _barge_transfers(1.6)


@pytest.fixture(scope="session")
def small_pack():
    """RMS roll, MPE pitch and RMS vertical acceleration, low enough that some voyages fail."""
    from seakeep_core.criteria._kinds import Mpe, Rms

    return [Rms(response="roll", allowable=np.deg2rad(1.35), id="roll_rms"),
            Mpe(response="pitch", allowable=np.deg2rad(3.0), id="pitch_mpe"),
            Rms(response="acc_z@jackup", allowable=0.25, id="acc_z_rms", safety_margin=0.9)]


@pytest.fixture(scope="session")
def hindcast():
    """Synthetic hindcast, 8 × 9 cells of 1°, 40 days 3-hourly (canonical layout)."""
    time = np.arange("2001-01-01", "2001-02-10", np.timedelta64(3, "h"), dtype="datetime64[s]")
    raw = synthetic_hindcast(np.arange(50.0, 58.0, 1.0), np.arange(-6.0, 3.0, 1.0), time, seed=7)
    return canonicalise(raw, source="synthetic")


@pytest.fixture(scope="session")
def route():
    """North Sea to the Channel approaches at 8 kn: two legs, about 1.6 days."""
    return Route([(57.0, 1.0), (54.0, -1.0), (51.0, -4.5)], speed_kn=8.0, name="test route")
