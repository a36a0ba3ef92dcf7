"""Shared small routing case for the edge-model, optimise and re-check tests (cached, no fixtures file).

The shipped barge (linear roll damping 10 %) at 3, 5.5 and 8 kn; roll, pitch and vertical acceleration
at the jack-up; a moving synthetic storm in the ERA5 layout over the Western Approaches.
"""

from __future__ import annotations

import functools
import warnings
from pathlib import Path

import numpy as np

import seakeep_core as sk

ROOT = Path(__file__).resolve().parents[3]
SPEEDS_KN = (8.0, 5.5, 3.0)


@functools.cache
def barge_transfers():
    """Roll, pitch and vertical acceleration at the jack-up of the shipped barge at the routing speeds."""
    db = sk.open_hydrodb(ROOT / "examples/vessels/barge/barge.nc")
    lc = sk.LoadingCondition(mass=36.9e6, cog=(75.0, 0.0, 11.51), radii_of_gyration=(25.97, 42.12, 38.40),
                             gmt=13.71, gml=303.99, draft=6.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)  # zero-speed database: STF forward speed
        rao = sk.solve_motions(db, lc, damping=[sk.damping("linear", fraction={"roll": 0.10})],
                               speeds=np.asarray(SPEEDS_KN) * sk.conventions.KNOT)
    responses = [sk.response("motion", dof="roll", label="roll"), sk.response("motion", dof="pitch", label="pitch"),
                 sk.response("point_acceleration", point=(75.0, 0.0, 16.0), axis="z", label="acc_z@jackup")]
    return tuple(r.transfer(rao) for r in responses)


def pack():
    """RMS roll, MPE pitch and RMS vertical acceleration (safety margin 0.9 on the last)."""
    from seakeep_core.criteria._kinds import Mpe, Rms

    return [Rms(response="roll", allowable=np.deg2rad(2.0), id="roll_rms"),
            Mpe(response="pitch", allowable=np.deg2rad(4.0), id="pitch_mpe"),
            Rms(response="acc_z@jackup", allowable=0.35, id="acc_z_rms", safety_margin=0.9)]


@functools.cache
def synthetic_forecast():
    """The synthetic hindcast generator on a small Biscay grid, 4 days 3-hourly (canonical layout)."""
    from seakeep_core.metocean import canonicalise, synthetic_hindcast

    time = np.arange("2001-01-01", "2001-01-05", np.timedelta64(3, "h"), dtype="datetime64[s]")
    raw = synthetic_hindcast(np.arange(43.0, 52.01, 1.0), np.arange(-12.0, -0.99, 1.0), time, seed=3)
    return canonicalise(raw, source="synthetic")


STORM_CENTRE = (46.5, -8.0)
START, END = (45.0, -8.0), (48.0, -8.0)


@functools.cache
def storm(passing: bool = False):
    """A storm (8 m Hs at the centre, R = 120 km) on the meridian 8°W between START and END, 3 days 3-hourly.

    ``passing=False``: it stays there. ``passing=True``: it stays for 24 h, then runs west out of the way by +33 h.
    """
    from seakeep_core.metocean import canonicalise
    from seakeep_core.routing import storm_forecast

    time = np.arange("2001-01-01", "2001-01-04", np.timedelta64(3, "h"), dtype="datetime64[s]")
    track = [("2001-01-01", *STORM_CENTRE)]
    if passing:
        track += [("2001-01-02T00:00", *STORM_CENTRE), ("2001-01-02T09:00", STORM_CENTRE[0], -30.0)]
    raw = storm_forecast(np.arange(42.0, 51.01, 0.5), np.arange(-14.0, -1.99, 0.5), time, track=track, peak_hs=8.0,
                         radius_km=120.0, background_hs=1.0, swell_hs=0.8)
    return canonicalise(raw, source="synthetic storm")


def spread_swell_models():
    """Sea models with a spread swell (JONSWAP γ 5, cos-2s s = 25) so both partitions discretise on a 2-D grid."""
    from seakeep_core.factories import spreading
    from seakeep_core.voyage import SeaModel
    from seakeep_core.voyage._simulate import default_sea_models

    swell = SeaModel("jonswap", {"gamma": 5.0}, spreading("cos2s", s=25.0))
    return {**default_sea_models(), "swell": swell}


@functools.cache
def coarse_storm():
    """The passing storm of :func:`storm` on a 1° grid (every other cell) around the route, 3-hourly."""
    return storm(True).isel(lat=slice(2, 18, 2), lon=slice(4, 22, 2)).load()


def spectra_from_partitions(forecast, models):
    """The forecast's partitions as a 2-D record: 48 frequencies 0.03–0.6 Hz × 72 directions (partition_spectra)."""
    from seakeep_core.routing import partition_spectra

    return partition_spectra(forecast, models, freq=np.geomspace(0.03, 0.6, 48), n_dir=72)
