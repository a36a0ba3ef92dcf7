"""The sea states a ship meets along a track: nearest grid cell in space, linear in time.

Extraction is two-stage, as measured fastest for long records (decision-layer notes §2.5): the full time
series of the few cells the track crosses are loaded once, then every (departure, sample) time is
indexed in numpy. Directions are interpolated as unit vectors, so 350° and 10° average to 0°.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
import xarray as xr

from ..errors import InputError
from ._aliases import split


def _nearest(axis: np.ndarray, values: np.ndarray, name: str, *, periodic: bool = False) -> np.ndarray:
    """Index of the nearest axis node for each value; values beyond half a cell outside → error."""
    if axis.size == 1:
        half = np.inf if periodic else 0.5
        dist = np.abs(values - axis[0])
        bad = dist > half
        index = np.zeros(values.shape, dtype=int)
    else:
        step = np.diff(axis)
        lo, hi = axis[0] - step[0] / 2, axis[-1] + step[-1] / 2
        covers_circle = periodic and hi - lo >= 360.0 - 1e-9
        v = values
        if covers_circle:
            v = (values - lo) % 360.0 + lo
        bad = (v < lo) | (v > hi)
        index = np.clip(np.searchsorted(axis, v), 1, axis.size - 1)
        index = np.where(np.abs(v - axis[index - 1]) <= np.abs(v - axis[index]), index - 1, index)
    if np.any(bad):
        i = int(np.flatnonzero(bad.ravel())[0])
        raise InputError(f"the track leaves the hindcast's grid: sample {i} at {name} {values.ravel()[i]:.4g}° "
                         f"is outside {axis[0]:.4g}…{axis[-1]:.4g}°")
    return index


def _time_weights(grid: np.ndarray, times: np.ndarray, max_gap: np.timedelta64 | None):
    """Lower index and weight of linear interpolation in time; out-of-record times and gaps → error."""
    t = times.astype("datetime64[s]").astype(np.int64)
    g = grid.astype("datetime64[s]").astype(np.int64)
    outside = (t < g[0]) | (t > g[-1])
    if np.any(outside):
        first = times.ravel()[int(np.flatnonzero(outside.ravel())[0])]
        raise InputError(f"the hindcast does not cover time {first}: its record runs {grid[0]} … {grid[-1]}")
    if g.size == 1:
        return np.zeros(t.shape, dtype=int), np.zeros(t.shape)
    i = np.clip(np.searchsorted(g, t, side="right") - 1, 0, g.size - 2)
    span = g[i + 1] - g[i]
    if max_gap is not None:
        gap = (span > max_gap.astype("timedelta64[s]").astype(np.int64)).ravel()
        if np.any(gap):
            first = int(np.flatnonzero(gap)[0])
            k = int(i.ravel()[first])
            raise InputError(f"the hindcast has a gap of {np.timedelta64(int(span.ravel()[first]), 's')} between "
                             f"{grid[k]} and {grid[k + 1]}, which the track needs (max_gap {max_gap})")
    return i, (t - g[i]) / span


def track_arrays(lat, lon, times) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Track positions [deg] as 1-D float arrays of one length n and times (..., n) as datetime64[s] (else error)."""
    lat = np.atleast_1d(np.asarray(lat, dtype=float))
    lon = np.atleast_1d(np.asarray(lon, dtype=float))
    times = np.asarray(times, dtype="datetime64[s]")
    if lat.shape != lon.shape or lat.ndim != 1 or times.shape[-1:] != lat.shape:
        raise InputError(f"lat and lon must be 1-D of one length n and times shaped (..., n); got {lat.shape}, "
                         f"{lon.shape}, {times.shape}")
    return lat, lon, times


def along_track(ds: xr.Dataset, lat, lon, times, *, variables: Iterable[str] | None = None,
                max_gap: np.timedelta64 | str | None = "auto") -> xr.Dataset:
    """Sea-state parameters at track positions and times.

    Parameters
    ----------
    ds : xarray.Dataset
        A canonical met-ocean dataset (:func:`open_metocean`) on a (``time``, ``lat``, ``lon``) grid;
        lazy arrays are fine.
    lat, lon : array_like, shape (n,)
        Track positions [deg].
    times : array_like of datetime64, shape (..., n)
        When the ship is at each position; leading dims (e.g. one row per departure) are kept.
    variables : iterable of str, optional
        Canonical variables to extract (default all).
    max_gap : timedelta64, "auto" or None
        Largest step of the record the interpolation may bridge; "auto": 1.5 × the median step.

    Returns
    -------
    xarray.Dataset
        The variables with dims (``departure``…, ``sample``) of ``times`` (``dim_0``… for extra leading
        dims), units and long names kept; coordinates ``lat``, ``lon`` per sample.
    """
    if "station" in ds.dims or "lat" not in ds.dims or "lon" not in ds.dims:
        raise InputError("along_track needs a gridded dataset with dims (time, lat, lon); point (station) "
                         "output cannot be followed along a track")
    lat, lon, times = track_arrays(lat, lon, times)
    names = list(ds.data_vars) if variables is None else list(variables)
    missing = [v for v in names if v not in ds.data_vars]
    if missing:
        raise InputError(f"the hindcast has no {missing}; it gives {sorted(ds.data_vars)}")
    grid_time = ds["time"].values
    if max_gap == "auto":
        max_gap = (np.median(np.diff(grid_time)) * 1.5) if grid_time.size > 1 else None
    iy = _nearest(ds["lat"].values.astype(float), lat, "latitude")
    ix = _nearest(ds["lon"].values.astype(float), lon, "longitude", periodic=True)
    cells, inverse = np.unique(np.column_stack([iy, ix]), axis=0, return_inverse=True)
    inverse = inverse.ravel()
    series = ds[names].isel(lat=xr.DataArray(cells[:, 0], dims="cell"),
                            lon=xr.DataArray(cells[:, 1], dims="cell")).transpose("time", "cell").load()
    i0, w = _time_weights(grid_time, times, max_gap)
    column = np.broadcast_to(inverse, times.shape)
    dims = (*[f"dim_{k}" for k in range(times.ndim - 1)], "sample")
    out = {}
    for name in names:
        values = np.asarray(series[name].values, dtype=float)
        a, b = values[i0, column], values[i0 + 1 if grid_time.size > 1 else i0, column]
        if split(name)[0] == "dir":
            c = (1 - w) * np.cos(a) + w * np.cos(b)
            s = (1 - w) * np.sin(a) + w * np.sin(b)
            v = np.mod(np.arctan2(s, c), 2 * np.pi)
        else:
            v = (1 - w) * a + w * b
        bad = ~np.isfinite(v)
        if np.any(bad):
            k = np.unravel_index(int(np.flatnonzero(bad.ravel())[0]), v.shape)
            raise InputError(f"the hindcast has no valid {name} (land or missing) at sample {k[-1]} "
                             f"({lat[k[-1]]:.3f}°, {lon[k[-1]]:.3f}°) at {times[k]}")
        out[name] = xr.DataArray(v, dims=dims, attrs=dict(ds[name].attrs))
    return xr.Dataset(out, coords={"lat": ("sample", lat), "lon": ("sample", lon)})
