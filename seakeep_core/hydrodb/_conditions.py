"""Loading-condition axes of a hydro database: draft, trim and water depth (docs/hydrodb.md §2, §3).

A database may carry any of the leading dimensions ``draft`` [m], ``trim`` [m] and ``water_depth``
[m], in that order, before a variable's own dims; a single condition records them as scalar
attributes instead. Trim is the trim by the stern, draft aft − draft forward at the
perpendiculars [m]; the draft of a trimmed condition is the mean (midship) draft.

* :func:`at_conditions` selects or interpolates trim and water depth, linearly along a
  dimension, so computed nodes are reproduced exactly and the error between nodes is second order
  in the node spacing; a value outside the computed set raises :class:`HydroDBError` naming the
  nearest computed one (``extrapolate=True`` holds the end values instead).
* :func:`concat_conditions` assembles single-condition databases (several solver runs) into one
  with a draft × trim (× water depth) grid; :func:`seakeep_core.concat_drafts` is its draft-only case.
"""

from __future__ import annotations

import itertools
import warnings

import numpy as np
import xarray as xr

from ..errors import HydroDBError, InputError, SeakeepWarning
from ._hydrodb import HydroDB
from ._schema import CONDITION_COORDINATES, CONDITION_DIMS, HULL_ATTRIBUTES

#: A requested trim [m] must match a database's scalar ``trim`` attribute to within this.
TRIM_TOLERANCE = 1e-3
#: A requested water depth must match a scalar ``water_depth`` attribute to this relative tolerance.
DEPTH_RTOL = 1e-6


def _where(ds: xr.Dataset) -> str:
    return str(ds.attrs.get("source_file", "<in-memory hydro database>"))


def _target(dim: str, values) -> np.ndarray:
    arr = np.atleast_1d(np.asarray(values, dtype=float))
    finite = np.isfinite(arr) | ((dim == "water_depth") & (arr == np.inf))
    if arr.ndim != 1 or arr.size == 0 or not np.all(finite):
        raise InputError(f"{dim} must be a finite number or 1-D sequence [m], got {values!r}")
    if dim == "water_depth" and np.any(arr <= 0):
        raise InputError(f"water_depth must be > 0 m (inf: deep water), got {values!r}")
    return arr


def _nearest(grid: np.ndarray, value: float) -> float:
    return float(grid[np.argmin(np.abs(grid - value))])


def _blend(ds: xr.Dataset, dim: str, target: np.ndarray, extrapolate: bool) -> xr.Dataset:
    grid = ds[dim].values
    where = _where(ds)
    snap = 1e-9 * max(float(grid[-1] - grid[0]), 1.0)
    x = np.where(np.abs(target - grid[0]) <= snap, grid[0], np.where(np.abs(target - grid[-1]) <= snap, grid[-1],
                                                                     target))
    outside = (x < grid[0]) | (x > grid[-1])
    if np.any(outside) and not extrapolate:
        bad = float(target[outside][0])
        raise HydroDBError(f"{where}: {dim} = {bad:.6g} m requested, outside the computed {dim}s "
                           f"{', '.join(f'{g:.6g}' for g in grid)} m; the nearest computed {dim} is "
                           f"{_nearest(grid, bad):.6g} m (compute that condition, or pass extrapolate=True to "
                           f"hold the end values)")
    x = np.clip(x, grid[0], grid[-1])
    if grid.size == 1:
        i0 = np.zeros(x.size, dtype=int)
        i1, t = i0, np.zeros(x.size)
    else:
        i0 = np.clip(np.searchsorted(grid, x, side="right") - 1, 0, grid.size - 2)
        i1, t = i0 + 1, (x - grid[i0]) / (grid[i0 + 1] - grid[i0])
    return blend_along(ds, dim, i0, i1, t, target)


def blend_along(ds: xr.Dataset, dim: str, i0, i1, t, new_coord: np.ndarray) -> xr.Dataset:
    """Blend every variable that has ``dim`` linearly between indices ``i0`` and ``i1`` with weights ``t``;
    other variables and attributes are kept, and ``dim`` gets the coordinate ``new_coord``."""
    data_vars = {}
    for name, var in ds.data_vars.items():
        if dim not in var.dims:
            data_vars[name] = var
            continue
        axis = var.dims.index(dim)
        shape = [1] * var.ndim
        shape[axis] = -1
        w = t.reshape(shape)
        values = np.take(var.values, i0, axis=axis) * (1.0 - w) + np.take(var.values, i1, axis=axis) * w
        data_vars[name] = xr.Variable(var.dims, values, var.attrs)
    coords = {c: ds.coords[c].variable for c in ds.coords if dim not in ds.coords[c].dims}
    coords[dim] = xr.Variable(dim, new_coord, ds[dim].attrs)
    return xr.Dataset(data_vars, coords=coords, attrs=dict(ds.attrs))


def hull_variables_to_attributes(ds: xr.Dataset) -> xr.Dataset:
    """Hull-particular variables left without any condition dimension become attributes again."""
    for name in [n for n in ds.data_vars if n in HULL_ATTRIBUTES]:
        if not set(ds[name].dims) & set(CONDITION_DIMS):
            value = ds[name].values
            ds.attrs[name] = float(value) if value.ndim == 0 else value
            ds = ds.drop_vars(name)
    return ds


def _at(ds: xr.Dataset, dim: str, value, extrapolate: bool) -> xr.Dataset:
    target = _target(dim, value)
    where = _where(ds)
    if dim in ds.dims:
        if dim == "water_depth" and np.any(np.isinf(target)):
            raise HydroDBError(f"{where}: deep water requested from a database over finite water depths "
                               f"{ds[dim].values.tolist()} m; the nearest computed depth is "
                               f"{ds[dim].values.max():.6g} m")
        out = _blend(ds, dim, target, extrapolate)
        if np.ndim(value) == 0:
            out = out.isel({dim: 0}, drop=True)
            out.attrs[dim] = float(target[0])
            out = hull_variables_to_attributes(out)
        return out
    if dim in ds.attrs:
        have = float(ds.attrs[dim])
        if dim == "trim":
            off = np.abs(target - have) > TRIM_TOLERANCE
        else:
            off = ~((target == have) | (np.abs(target - have) <= DEPTH_RTOL * max(abs(have), 1.0)))
        if np.any(off):
            raise HydroDBError(f"{where}: {dim} = {float(target[off][0]):.6g} m requested, but this database was "
                               f"computed at {dim} {have:.6g} m only (the nearest); open a database for that "
                               f"condition or combine several with concat_conditions")
        return ds
    if np.any(target != 0.0):
        warnings.warn(f"{where}: the hydro database records no {dim}; assuming it applies to {dim} "
                      f"{target.tolist()} m", SeakeepWarning, stacklevel=4)
    return ds


def at_conditions(db: HydroDB, *, trim=None, water_depth=None, extrapolate: bool = False) -> HydroDB:
    """Select or interpolate a database at a trim [m] and/or water depth [m].

    Parameters
    ----------
    db : HydroDB
        The database.
    trim : float or array_like, optional
        Trim by the stern [m]: linear along a ``trim`` dimension (a scalar removes it and sets the
        ``trim`` attribute); checked against a scalar ``trim`` attribute (±1 mm).
    water_depth : float or array_like, optional
        Water depth [m], the same way (``inf`` only against a deep-water attribute).
    extrapolate : bool
        Hold the end values outside a computed range instead of raising.

    Raises
    ------
    HydroDBError
        A value outside the computed set, naming the nearest computed value.
    """
    ds = db.dataset
    for dim, value in (("trim", trim), ("water_depth", water_depth)):
        if value is not None:
            ds = _at(ds, dim, value, extrapolate)
    return HydroDB(ds)


def _condition_of(db: HydroDB, dim: str) -> float:
    ds = db.dataset
    if dim in ds.dims or dim not in ds.attrs:
        raise HydroDBError(f"{_where(ds)}: concat_conditions needs a scalar {dim!r} attribute on every database "
                           f"(one condition per solver run)")
    return float(ds.attrs[dim])


def concat_conditions(databases, dims=("draft", "trim")) -> HydroDB:
    """Assemble single-condition databases into one with leading condition dimensions.

    Parameters
    ----------
    databases : sequence of HydroDB
        One per combination of the ``dims`` values (a full grid, each combination once), each with
        scalar attributes for ``dims`` and identical ``omega`` [rad/s], ``heading`` [rad], ``speed``
        [m/s] axes, variables, ``rho``, ``g``, ``reference_point`` [m] (and ``water_depth`` unless it
        is one of ``dims``).
    dims : sequence of {"draft", "trim", "water_depth"}
        The condition axes to build, in any order (stored in the order draft, trim, water_depth).

    Returns
    -------
    HydroDB
        Variables with the condition dims leading; hull particulars that differ between
        conditions become variables over the condition dims, equal ones stay attributes.
    """
    dims = tuple(dims)
    if not dims or any(d not in CONDITION_DIMS for d in dims) or len(set(dims)) != len(dims):
        raise InputError(f"dims must be distinct names among {CONDITION_DIMS}, got {dims!r}")
    dims = tuple(d for d in CONDITION_DIMS if d in dims)
    dbs = list(databases)
    if len(dbs) < 2 or not all(isinstance(db, HydroDB) for db in dbs):
        raise InputError(f"concat_conditions needs at least two HydroDB, got {len(dbs)}")
    keys = [tuple(_condition_of(db, d) for d in dims) for db in dbs]
    if any(np.isinf(k).any() for k in keys):
        raise HydroDBError("concat_conditions: deep water (inf) cannot be a node of a water_depth axis; use the "
                           "finite depth that stands for it")
    axes = [np.unique([k[i] for k in keys]) for i in range(len(dims))]
    index = {k: n for n, k in enumerate(keys)}
    if len(index) != len(keys):
        dup = next(k for k in keys if keys.count(k) > 1)
        raise HydroDBError(f"concat_conditions: two databases share the condition "
                           f"{ {d: float(v) for d, v in zip(dims, dup, strict=True)} } (m)")
    missing = [c for c in itertools.product(*axes) if c not in index]
    if missing:
        raise HydroDBError(f"concat_conditions: the conditions do not form a full {' x '.join(dims)} grid; missing "
                           f"{ {d: float(v) for d, v in zip(dims, missing[0], strict=True)} } (m)"
                           + (f" and {len(missing) - 1} more" if len(missing) > 1 else ""))
    first = dbs[0].dataset
    shared = ("rho", "g", "reference_point") + (() if "water_depth" in dims else ("water_depth",))
    for db in dbs:
        ds = db.dataset
        for axis in ("omega", "heading", "speed"):
            if not np.array_equal(ds[axis].values, first[axis].values):
                raise HydroDBError(f"{_where(ds)}: its {axis} axis differs from that of {_where(first)}; "
                                   "interpolate both onto one grid first")
        if set(ds.data_vars) != set(first.data_vars):
            raise HydroDBError(f"{_where(ds)}: variables {sorted(ds.data_vars)} differ from "
                               f"{sorted(first.data_vars)} of {_where(first)}")
        for key in shared:
            if not np.array_equal(np.asarray(ds.attrs[key]), np.asarray(first.attrs[key])):
                raise HydroDBError(f"{_where(ds)}: attribute {key} = {ds.attrs[key]!r} differs from "
                                   f"{first.attrs[key]!r} of {_where(first)}")
    grid = np.empty([a.size for a in axes], dtype=object)
    for combo in itertools.product(*(range(a.size) for a in axes)):
        grid[combo] = dbs[index[tuple(a[i] for a, i in zip(axes, combo, strict=True))]].dataset.drop_attrs(deep=False)
    stacked = xr.combine_nested(grid.tolist(), concat_dim=list(dims), data_vars="all", coords="minimal",
                                join="exact", combine_attrs="override")
    for d, a in zip(dims, axes, strict=True):
        units, long_name = CONDITION_COORDINATES[d]
        stacked = stacked.assign_coords({d: (d, a, {"units": units, "long_name": long_name})})
    stacked = stacked.transpose(*dims, ...)
    attrs = {}
    for key, value in first.attrs.items():
        if key in dims:
            continue
        values = [db.dataset.attrs.get(key) for db in dbs]
        if all(np.array_equal(np.asarray(v), np.asarray(value)) for v in values):
            attrs[key] = value
        elif key in HULL_ATTRIBUTES:
            per = np.empty([a.size for a in axes] + list(np.shape(value)))
            for n, k in enumerate(keys):
                per[tuple(int(np.searchsorted(a, v)) for a, v in zip(axes, k, strict=True))] = np.asarray(values[n])
            extra = () if np.ndim(value) == 0 else (f"{key}_component",)
            stacked[key] = ((*dims, *extra), per, {"units": "m, m², m³ (SI)", "long_name": f"{key} per condition"})
        else:
            attrs[key] = "; ".join(str(v) for v in values)
    stacked.attrs = attrs
    return HydroDB(stacked)
