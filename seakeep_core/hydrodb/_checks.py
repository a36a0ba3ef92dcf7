"""Range checks of a hydro database's attributes, coordinates and values (used by ``HydroDB.validate``).

Every number a database carries is checked finite and within a documented range
(``docs/hydrodb.md`` §2, "Ranges"), so that a corrupt file fails here naming the file and the
variable instead of giving NaN motions later. The ranges are wide — they reject corruption, not
unusual ships:

==============================  ==========================================================
``rho``                         900–1100 kg/m³ (fresh water to dense brine)
``g``                           9.7–9.9 m/s² (anywhere on the Earth's surface)
``water_depth``                 > 0 m, ``inf`` for deep water
``reference_point``, points     3 finite numbers, each within ±1e5 m
``lpp``, ``beam``, ``draft``    > 0 and ≤ 1e4 m
``waterplane_area``             > 0 and ≤ 1e8 m²
``displacement_volume``         > 0 and ≤ 1e12 m³
``omega`` / ``heading``         finite, ≥ 0 rad/s / within [0, 2π) rad, strictly increasing
``speed``                       finite, 0–100 m/s, strictly increasing
every array value               finite and of magnitude ≤ :data:`MAX_MAGNITUDE` (SI)
==============================  ==========================================================
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..conventions import DOFS
from ..errors import HydroDBError

#: Largest magnitude accepted for any coefficient in SI (~10⁶ × the yaw inertia of the largest ship
#: about a reference point at its stern, ~2·10¹³ kg·m²); larger values are corrupt and would overflow.
MAX_MAGNITUDE = 1e20
#: attribute → (lowest, highest, unit); the bounds are inclusive.
SCALAR_RANGES = {
    "rho": (900.0, 1100.0, "kg/m³"), "g": (9.7, 9.9, "m/s²"),
    "lpp": (0.0, 1e4, "m"), "beam": (0.0, 1e4, "m"), "draft": (0.0, 1e4, "m"),
    "waterplane_area": (0.0, 1e8, "m²"), "displacement_volume": (0.0, 1e12, "m³"),
}
#: Attributes that are points or vectors [m] in ship axes.
POINT_ATTRIBUTES = {"reference_point": 3, "center_of_buoyancy": 3, "hydrostatics_cog": 3,
                    "center_of_flotation": 2}
MAX_COORDINATE = 1e5  # [m]
MAX_SPEED = 100.0  # [m/s]


def _quote(value, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[:limit] + "…"


def _float(where: str, name: str, value) -> float:
    try:
        x = float(np.asarray(value).reshape(()))
    except (TypeError, ValueError):
        raise HydroDBError(f"{where}: attribute {name!r} must be a number, got {_quote(value)}") from None
    if np.isnan(x):
        raise HydroDBError(f"{where}: attribute {name!r} is NaN")
    return x


def check_attributes(ds: xr.Dataset, where: str) -> None:
    """``rho``, ``g``, ``water_depth``, the reference point and the hull particulars (module table).

    A database over several depths has a ``water_depth`` dimension (checked with the condition axes) instead of
    the attribute."""
    depth_axis = "water_depth" in ds.dims
    for name in ("rho", "g", "reference_point") + (() if depth_axis else ("water_depth",)):
        if name not in ds.attrs:
            raise HydroDBError(f"{where}: hydro database has no attribute {name!r}")
    for name, (lo, hi, unit) in SCALAR_RANGES.items():
        if name not in ds.attrs:
            continue
        x = _float(where, name, ds.attrs[name])
        if not (lo < x <= hi if lo == 0 else lo <= x <= hi):
            bounds = f"> 0 and ≤ {hi:g}" if lo == 0 else f"within {lo:g}–{hi:g}"
            raise HydroDBError(f"{where}: attribute {name!r} = {x:.6g} {unit}; expected {bounds} {unit}")
    depth = np.inf if depth_axis else _float(where, "water_depth", ds.attrs["water_depth"])
    if not depth > 0:
        raise HydroDBError(f"{where}: attribute 'water_depth' = {depth:.6g} m; expected > 0 m (inf for deep "
                           f"water)")
    for name, size in POINT_ATTRIBUTES.items():
        if name not in ds.attrs:
            continue
        try:
            point = np.asarray(ds.attrs[name], dtype=float).ravel()
        except (TypeError, ValueError):
            point = np.array([np.nan])
        if point.size != size or not np.all(np.abs(point) <= MAX_COORDINATE):
            raise HydroDBError(f"{where}: attribute {name!r} = {_quote(ds.attrs[name])}; expected {size} "
                               f"finite numbers within ±{MAX_COORDINATE:g} m")


def _axis(ds: xr.Dataset, where: str, name: str) -> np.ndarray:
    if name not in ds.coords:
        raise HydroDBError(f"{where}: hydro database has no coordinate {name!r}")
    values = ds[name].values
    if not np.issubdtype(values.dtype, np.number) or values.ndim != 1:
        raise HydroDBError(f"{where}: coordinate {name!r} must be a 1-D numeric axis, got dtype {values.dtype} "
                           f"and shape {values.shape}")
    if values.size == 0:
        raise HydroDBError(f"{where}: coordinate {name!r} is empty")
    if not np.all(np.isfinite(values)):
        raise HydroDBError(f"{where}: coordinate {name!r} holds a non-finite value "
                           f"({_quote(values[~np.isfinite(values)][0])})")
    if np.any(np.diff(values) <= 0):
        raise HydroDBError(f"{where}: coordinate {name!r} must be strictly increasing, got "
                           f"{_quote(values.tolist(), 120)}")
    return values


def check_coordinates(ds: xr.Dataset, where: str) -> None:
    """Axes finite, non-empty and increasing within their ranges; the DOF labels surge…yaw."""
    omega = _axis(ds, where, "omega")
    if omega[0] < 0:
        raise HydroDBError(f"{where}: coordinate 'omega' must be >= 0 rad/s, got {omega[0]:.6g}")
    heading = _axis(ds, where, "heading")
    if heading[0] < 0 or heading[-1] >= 2 * np.pi + 1e-9:
        raise HydroDBError(f"{where}: coordinate 'heading' must lie within [0, 2π) rad, got "
                           f"{_quote(np.rad2deg(heading).round(3).tolist(), 120)} deg")
    speed = _axis(ds, where, "speed")
    if speed[0] < 0 or speed[-1] > MAX_SPEED:
        raise HydroDBError(f"{where}: coordinate 'speed' must lie within 0–{MAX_SPEED:g} m/s, got "
                           f"{_quote(speed.tolist(), 120)}")
    for name in ("influenced_dof", "radiating_dof"):
        labels = [str(v) for v in ds[name].values] if name in ds.coords else None
        if labels != list(DOFS):
            raise HydroDBError(f"{where}: coordinate {name!r} must be {list(DOFS)}, got "
                               f"{_quote(labels, 120)}")


def check_values(where: str, name: str, var: xr.DataArray) -> None:
    """A numeric variable: finite, |value| ≤ :data:`MAX_MAGNITUDE`; the first bad entry is named."""
    values = var.values
    if not (np.issubdtype(values.dtype, np.number) or values.dtype == bool):
        raise HydroDBError(f"{where}: variable {name!r} must be numeric, got dtype {values.dtype}")
    magnitude = np.abs(values)
    bad = ~(magnitude <= MAX_MAGNITUDE)  # NaN compares false: caught here too
    if np.any(bad):
        first = np.argwhere(bad)[0]
        index = {d: var[d].values[i].item() for d, i in zip(var.dims, first, strict=True) if d in var.coords}
        value = values[tuple(first)]
        kind = "a non-finite value" if not np.isfinite(value) else f"a value of magnitude {abs(value):.3g}"
        raise HydroDBError(f"{where}: variable {name!r} has {kind} at {_quote(index, 160)} (expected finite, "
                           f"|value| ≤ {MAX_MAGNITUDE:g} in SI)")
