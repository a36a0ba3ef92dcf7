"""JSON answers of the API: the polar grid and the weather windows in edge units (deg, kn)."""

from __future__ import annotations

import numpy as np

import seakeep_core as sk

GRID_DIMS = ("ship_heading", "speed")


def _finite_or_none(values) -> list:
    """Nested lists with NaN/inf as ``None`` (JSON has no NaN)."""
    arr = np.asarray(values, float)
    out = arr.astype(object)
    out[~np.isfinite(arr)] = None
    return out.tolist()


def zone_names(ds) -> list[str]:
    """The IMO zone variables of a polar Dataset: boolean variables on the (heading, speed) grid."""
    return [str(name) for name, var in ds.data_vars.items()
            if var.dtype == bool and set(var.dims) == set(GRID_DIMS)]


def polar_payload(ds, request) -> dict:
    """The polar Dataset and the sea state it was computed in, as a JSON-ready dict.

    Grids are lists over ``ship_heading_deg`` (outer) and ``speed_kn`` (inner).
    """
    grid = ds.transpose(*GRID_DIMS, ...)
    out = {
        "ship_heading_deg": np.round(np.rad2deg(grid["ship_heading"].values), 9).tolist(),
        "speed_kn": np.round(sk.conventions.ms_to_knots(grid["speed"].values), 9).tolist(),
        "reference": str(ds.attrs.get("reference", "north")),
        "utilisation": _finite_or_none(grid["utilisation"].values),
        "governing": grid["governing"].values.astype(str).tolist(),
        "status": grid["status"].values.astype(int).tolist(),
        "status_names": ["green", "amber", "red"],
        "zones": {name: grid[name].values.astype(bool).tolist() for name in zone_names(ds)},
        "sea_state": request.description,
        "hs_m": float(ds.attrs["hs"]),
        "worst": _finite_or_none(np.nanmax(grid["utilisation"].values)),
    }
    if request.course is not None and request.speed is not None:
        out["marker"] = {"course_deg": request.description.get("course_deg"),
                         "speed_kn": request.description.get("speed_kn")}
    return out
