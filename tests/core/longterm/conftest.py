"""Fixtures for long-term statistics: hand-built unit-Hs moment tables and small scatter diagrams."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr


def make_moments(m0, m2, m4=None, *, periods, responses=("r",), headings=(np.pi,), speeds=(0.0,),
                 period_kind="tz", units=None) -> xr.DataArray:
    """unit_hs_moments-shaped DataArray; m0, m2, m4 broadcast to (response, period, ship_heading, speed)."""
    shape = (len(responses), len(periods), len(headings), len(speeds))
    m4 = np.zeros(shape) if m4 is None else m4
    values = np.stack([np.broadcast_to(np.asarray(m, float), shape) for m in (m0, m2, m4)], axis=-1)
    return xr.DataArray(
        values, dims=("response", "period", "ship_heading", "speed", "order"),
        coords={"response": list(responses), "period": ("period", np.asarray(periods, float),
                                                        {"period_kind": period_kind}),
                "ship_heading": list(headings), "speed": list(speeds), "order": [0, 2, 4],
                "units": ("response", list(units or ["m"] * len(responses)))},
        attrs={"period_kind": period_kind, "hs": 1.0, "spectrum": "synthetic"})


@pytest.fixture
def moments_factory():
    return make_moments
