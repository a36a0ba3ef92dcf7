"""Unit-Hs response moments (from ``unit_hs_moments``) as plain arrays at requested wave periods."""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..errors import InputError

_DIMS = ("response", "period", "ship_heading", "speed", "order")


def check_moments(moments, orders) -> xr.DataArray:
    """Validate the DataArray of :func:`seakeep_core.criteria.unit_hs_moments` and return it ordered."""
    if not isinstance(moments, xr.DataArray):
        raise InputError(f"moments must be the DataArray returned by unit_hs_moments, got {type(moments).__name__}")
    missing = [d for d in _DIMS if d not in moments.dims]
    if missing:
        raise InputError(f"moments have dims {moments.dims}; expected {_DIMS} (from unit_hs_moments), "
                         f"missing {missing}")
    have = [float(o) for o in moments["order"].values]
    lacking = [n for n in orders if float(n) not in have]
    if lacking:
        raise InputError(f"moments lack order(s) {lacking}; compute unit_hs_moments(..., orders={tuple(orders)})")
    if moments.attrs.get("hs", 1.0) != 1.0:
        raise InputError(f"moments must be per unit significant wave height (hs=1), got hs={moments.attrs['hs']}")
    values = np.asarray(moments.values, dtype=float)
    if not np.all(np.isfinite(values)) or np.any(moments.sel(order=0).values < 0):
        raise InputError("moments must be finite and m0 >= 0")
    return moments.transpose(*_DIMS)


def moments_at(moments: xr.DataArray, periods: np.ndarray, orders, what: str) -> dict[float, np.ndarray]:
    """Unit-Hs moments of each order at ``periods`` [s], linear in period between the grid's periods.

    Returns ``{order: array (response, n_periods, ship_heading, speed)}``. A period outside the
    moments' grid raises :class:`InputError` naming the range (no extrapolation).
    """
    grid = np.asarray(moments["period"].values, dtype=float)
    periods = np.asarray(periods, dtype=float)
    tol = 1e-9 * max(1.0, float(grid[-1]))
    outside = (periods < grid[0] - tol) | (periods > grid[-1] + tol)
    if np.any(outside):
        raise InputError(f"{what} needs wave periods {periods[outside].min():.4g}–{periods[outside].max():.4g} s, "
                         f"outside the moments' period grid [{grid[0]:.4g}, {grid[-1]:.4g}] s; compute "
                         f"unit_hs_moments over periods covering {periods.min():.4g}–{periods.max():.4g} s")
    if grid.size == 1:
        idx, w = np.zeros(periods.size, dtype=int), np.zeros(periods.size)
        hi = idx
    else:
        hi = np.clip(np.searchsorted(grid, periods), 1, grid.size - 1)
        idx = hi - 1
        w = np.clip((periods - grid[idx]) / (grid[hi] - grid[idx]), 0.0, 1.0)
    out = {}
    for n in orders:
        m = np.asarray(moments.sel(order=n).values, dtype=float)  # (response, period, heading, speed)
        out[float(n)] = m[:, idx] * (1.0 - w)[None, :, None, None] + m[:, hi] * w[None, :, None, None]
    return out


def response_units(moments: xr.DataArray) -> list[str]:
    """Units of each response (the ``units`` coordinate of unit_hs_moments), '' where unknown."""
    if "units" in moments.coords:
        return [str(u) for u in moments["units"].values]
    return [""] * moments.sizes["response"]
