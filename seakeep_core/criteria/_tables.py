"""Writing limiting-Hs and operability results as CSV (long format) or netCDF tables."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import xarray as xr

from .._columns import UNITLESS, column, report_units
from ..conventions import KNOT
from ..errors import InputError


def _clean_attrs(attrs: dict) -> dict:
    out = {}
    for key, value in attrs.items():
        if isinstance(value, (str, int, float, np.integer, np.floating)) and not isinstance(value, bool):
            out[key] = value
        elif isinstance(value, np.ndarray) and value.dtype.kind in "if":
            out[key] = value
        else:
            out[key] = str(value)
    return out


def write_table(result: xr.Dataset, path, *, variables: list[str] | None = None) -> Path:
    """Write a result of :func:`limiting_hs` or :func:`operability`.

    Parameters
    ----------
    result : xarray.Dataset
        The table to write.
    path : str or pathlib.Path
        ``.csv``: one row per combination of the coordinates (variables broadcast against each
        other), each column named with its unit (``tz_s``, ``ship_heading_deg``, ``speed_kn``,
        ``limiting_hs_m``, ``operability_pct``; angles in degrees, speeds in knots); ``.nc``: netCDF
        (classic 64-bit format through scipy, as the rest of seakeep) in SI with ``units`` attributes.
    variables : list of str, optional
        Data variables to write (default: all).

    Returns
    -------
    pathlib.Path
        The file written.
    """
    path = Path(path)
    names = list(result.data_vars) if variables is None else list(variables)
    unknown = [n for n in names if n not in result.data_vars]
    if unknown:
        raise InputError(f"write_table: no variable(s) {unknown}; available: {list(result.data_vars)}")
    ds = result[names]
    if path.suffix == ".nc":
        out = ds.copy()
        out.attrs = _clean_attrs(ds.attrs)
        for name in (*out.data_vars, *out.coords):
            out[name].attrs = _clean_attrs(out[name].attrs)
        out.to_netcdf(path, engine="scipy", format="NETCDF3_64BIT")
        return path
    if path.suffix != ".csv":
        raise InputError(f"write_table: {path.name!r} must end in .csv or .nc")
    arrays = xr.broadcast(*(ds[n] for n in names))
    dims = arrays[0].dims
    arrays = [a.transpose(*dims) for a in arrays]
    grids = np.meshgrid(*(ds[d].values for d in dims), indexing="ij")
    shown = [_shown(ds, name) for name in (*dims, *names)]
    with path.open("w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow([header for header, _ in shown])
        columns = [*(g.ravel() for g in grids), *(a.values.ravel() for a in arrays)]
        columns = [c if c.dtype.kind in "OUS" else scale * np.asarray(c, float)
                   for c, (_, scale) in zip(columns, shown, strict=True)]
        for row in zip(*columns, strict=True):
            writer.writerow([v if isinstance(v, str) else f"{v:.10g}" for v in row])
    return path


#: SI units of seakeep's coordinates, for results whose coordinates lost their attributes
_COORDINATE_UNITS = {"ship_heading": "rad", "heading": "rad", "speed": "m/s", "omega": "rad/s"}


def _shown(ds: xr.Dataset, name: str) -> tuple[str, float]:
    """Column header with its unit, and the scale from the SI value: ship headings in deg, speeds in kn."""
    units = str(ds[name].attrs.get("units", _COORDINATE_UNITS.get(name, "")))
    if name == "period":
        kind = ds["period"].attrs.get("period_kind") or ds.attrs.get("period_kind") or "period"
        return f"{'tp' if kind == 'modal' else kind}_s", 1.0
    if name == "speed" and units in ("m/s", ""):
        return "speed_kn", 1.0 / KNOT
    if name in UNITLESS or ds[name].dtype.kind in "OUS":
        return name, 1.0
    scale, unit = report_units(units)
    return column(name, unit), scale
