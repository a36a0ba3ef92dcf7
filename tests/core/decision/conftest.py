"""Fixtures for the decision-layer tests: small analytic transfers over the full circle, a few speeds."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from seakeep_core import SeaState, spectrum, spreading
from seakeep_core.criteria import Mpe, Rms, Significant

OMEGA = np.linspace(0.1, 3.0, 59)
HEADING = np.deg2rad(np.arange(0.0, 360.0, 15.0))
SPEED = np.array([0.0, 2.5, 5.0])


def _transfer(values, label, units):
    return xr.DataArray(values, dims=("omega", "heading", "speed"),
                        coords={"omega": OMEGA, "heading": HEADING, "speed": SPEED},
                        attrs={"g": 9.81, "water_depth": np.inf, "label": label, "units": units})


@pytest.fixture(scope="session")
def transfers():
    """Three analytic transfers: a heave-like acceleration, a roll resonance and a bow relative motion."""
    w, b, u = OMEGA[:, None, None], HEADING[None, :, None], SPEED[None, None, :]
    acc = w**2 * np.exp(-((w - 0.7) / 0.4) ** 2) * (1.0 + 0.4 * np.cos(b)) * (1.0 + 0.05 * u) + 0j
    roll = 0.08 * np.sin(b) / (1.0 - (w / 0.5) ** 2 + 0.2j * w / 0.5) * np.exp(-0.1 * u)
    rel = (1.0 + 0.6 * np.cos(b - np.pi)) * (1.0 + 0.5j * w) * (1.0 + 0.02 * u) + 0 * w
    return [_transfer(acc, "acc", "m/s2"), _transfer(roll, "roll", "rad"), _transfer(rel, "rel", "m")]


@pytest.fixture(scope="session")
def criteria():
    """One criterion per response, of three kinds."""
    return [Rms(response="acc", allowable=0.6, id="acc_rms", response_units="m/s2"),
            Significant(response="roll", allowable=np.deg2rad(6.0), id="roll_sig", response_units="rad"),
            Mpe(response="rel", allowable=6.0, id="rel_mpe", response_units="m")]


@pytest.fixture(scope="session")
def sea_swell():
    """A wind sea from the north-east plus a swell from the west (cos-2s spreading each)."""
    return SeaState.from_components([
        (spectrum("jonswap", hs=2.5, tp=7.0), np.deg2rad(225.0), spreading("cos2s", s=8)),
        (spectrum("jonswap", hs=2.0, tp=12.0, gamma=5.0), 0.0, spreading("cos2s", s=20))],
        omega=OMEGA[1:], direction=np.deg2rad(np.arange(0.0, 360.0, 10.0)))
