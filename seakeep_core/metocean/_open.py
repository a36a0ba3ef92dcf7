"""Open a hindcast or forecast file as one canonical, lazily loaded sea-state dataset.

Whatever the provider, the result has dims ``time`` and either (``lat``, ``lon``) for a grid or
``station`` for point output, coordinates ``lat``/``lon`` in degrees (longitudes in [−180, 180)), and
canonical variables (:mod:`._aliases`) in SI units: heights [m], periods [s], directions as
propagation directions θ [rad] counter-clockwise from East (conventions.direction_from_wave_from_deg),
spreads [rad]. Each variable records where it came from in ``attrs["source_variable"]``.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path

import numpy as np
import xarray as xr

from ..conventions import direction_from_wave_from_deg
from ..errors import InputError
from ._aliases import BUILTIN_ALIASES, Alias, canonical_names, split

_TIME_NAMES = ("time", "valid_time")
_LAT_NAMES = ("lat", "latitude", "nav_lat")
_LON_NAMES = ("lon", "longitude", "nav_lon")
_UNITS = {"hs": "m", "tp": "s", "t01": "s", "t02": "s", "tm10": "s", "dir": "rad", "spread": "rad"}
_LONG = {"hs": "significant wave height Hm0", "tp": "peak period", "t01": "mean period Tm01",
         "t02": "zero-crossing period Tm02", "tm10": "energy period Tm-1,0",
         "dir": "mean propagation direction (counter-clockwise from East)", "spread": "directional spread"}
_PART_LONG = {"": "total sea", "wind": "wind sea", "swell": "total swell", "swell1": "primary swell",
              "swell2": "secondary swell", "swell3": "tertiary swell"}
_HEIGHT_UNITS = {"m", "meter", "meters", "metre", "metres"}
_PERIOD_UNITS = {"s", "sec", "second", "seconds"}
_FREQUENCY_UNITS = {"hz", "s-1", "s**-1", "1/s", "s^-1"}
_DEGREE_UNITS = {"degree", "degrees", "deg", "degree true", "degrees true", "degree_true", "degrees_true",
                 "degree_north", "°"}


def _aliases(extra) -> tuple[Alias, ...]:
    """User aliases first (they win), then the built-in table."""
    if extra is None:
        return BUILTIN_ALIASES
    known = set(canonical_names())
    rows = []
    for name, spec in dict(extra).items():
        spec = {"canonical": spec} if isinstance(spec, str) else dict(spec)
        if spec.get("canonical") not in known:
            raise InputError(f"alias {name!r}: canonical name {spec.get('canonical')!r} is not one of "
                             f"{sorted(known)}")
        try:
            rows.append(Alias(str(name), **spec))
        except TypeError as exc:
            raise InputError(f"alias {name!r}: {exc}; keys are canonical, frequency, direction") from None
    return (*rows, *BUILTIN_ALIASES)


def _rename_dims(ds: xr.Dataset, source: str) -> xr.Dataset:
    def first(names):
        return next((n for n in names if n in ds.variables), None)

    time = first(_TIME_NAMES)
    if time is None:
        raise InputError(f"{source}: no time coordinate (looked for {', '.join(_TIME_NAMES)})")
    lat, lon = first(_LAT_NAMES), first(_LON_NAMES)
    if lat is None or lon is None:
        raise InputError(f"{source}: no latitude/longitude (looked for {_LAT_NAMES} and {_LON_NAMES})")
    drop = [n for n in ("time", "step", "number", "surface") if n != time and n in ds.variables and time ==
            "valid_time"]
    ds = ds.drop_vars(drop).rename({k: v for k, v in ((time, "time"), (lat, "lat"), (lon, "lon")) if k != v})
    if ds["lat"].ndim != 1 or ds["lon"].ndim != 1:
        raise InputError(f"{source}: curvilinear grids (2-D lat/lon) are not supported; regrid first")
    return ds


def _check_time(ds: xr.Dataset, source: str) -> None:
    t = ds["time"].values
    if not np.issubdtype(t.dtype, np.datetime64):
        raise InputError(f"{source}: time must be date-times (CF-decoded), got dtype {t.dtype}")
    if t.size < 1:
        raise InputError(f"{source}: the time axis is empty")
    step = np.diff(t)
    if np.any(step <= np.timedelta64(0, "s")):
        i = int(np.flatnonzero(step <= np.timedelta64(0, "s"))[0])
        what = "a duplicate" if step[i] == np.timedelta64(0, "s") else "not increasing"
        raise InputError(f"{source}: time step {i + 1} ({t[i + 1]}) is {what} after {t[i]}; times must be "
                         f"sorted and unique")


def _unit(var: xr.DataArray) -> str:
    return str(var.attrs.get("units", "")).strip().lower()


def _convert(var: xr.DataArray, alias: Alias, source: str) -> xr.DataArray:
    quantity, part = split(alias.canonical)
    units = _unit(var)
    where = f"{source}: variable {alias.name!r} ({alias.canonical})"
    if quantity == "hs":
        if units not in _HEIGHT_UNITS:
            raise InputError(f"{where} has units {units!r}; expected metres ('m')")
        out = var
    elif quantity in ("tp", "t01", "t02", "tm10"):
        if alias.frequency or units in _FREQUENCY_UNITS:
            if units not in _FREQUENCY_UNITS:
                raise InputError(f"{where} is a frequency with units {units!r}; expected 'Hz' or 's-1'")
            out = 1.0 / var.where(var > 0)
        elif units in _PERIOD_UNITS:
            out = var
        else:
            raise InputError(f"{where} has units {units!r}; expected seconds ('s')")
    else:  # dir, spread
        if units not in _DEGREE_UNITS and units not in ("rad", "radian", "radians"):
            raise InputError(f"{where} has units {units!r}; expected degrees or radians")
        degrees = var if units in _DEGREE_UNITS else np.rad2deg(var)
        if quantity == "spread":
            out = np.deg2rad(degrees)
        else:
            standard = str(var.attrs.get("standard_name", ""))
            convention = "to" if "to_direction" in standard else "from" if "from_direction" in standard \
                else alias.direction or "from"
            coming_from = degrees if convention == "from" else degrees + 180.0
            out = xr.apply_ufunc(direction_from_wave_from_deg, coming_from, dask="allowed")
    out = out.astype("float32") if var.dtype == np.float32 else out
    out.attrs = {"units": _UNITS[quantity], "long_name": f"{_LONG[quantity]}, {_PART_LONG[part]}",
                 "source_variable": alias.name}
    return out


def canonicalise(ds: xr.Dataset, *, aliases: Mapping | None = None, source: str = "dataset") -> xr.Dataset:
    """Rename, convert and check a provider's dataset into the canonical layout (module docstring).

    Parameters
    ----------
    ds : xarray.Dataset
        The provider's dataset (CF-decoded; lazy arrays stay lazy).
    aliases : mapping, optional
        Extra ``{file_name: canonical}`` or ``{file_name: {"canonical": …, "frequency": bool,
        "direction": "from" | "to"}}`` entries, tried before the built-in table.
    source : str
        Name used in error messages (the file path).
    """
    if "station" in ds.dims and ("lat" not in ds.dims and "latitude" not in ds.dims):
        ds = ds.rename({n: m for n, m in (("latitude", "lat"), ("longitude", "lon")) if n in ds.variables})
        point_output = True
    else:
        point_output = False
    if not point_output:
        ds = _rename_dims(ds, source)
    else:
        ds = ds.rename({"valid_time": "time"}) if "valid_time" in ds.variables else ds
    _check_time(ds, source)
    table = _aliases(aliases)
    out, tried = {}, {}
    for alias in table:
        tried.setdefault(alias.canonical, []).append(alias.name)
        if alias.canonical in out or alias.name not in ds.data_vars:
            continue
        out[alias.canonical] = _convert(ds[alias.name], alias, source)
    if "hs" not in out and not any(k.startswith("hs_") for k in out):
        raise InputError(f"{source}: no significant wave height found; tried {', '.join(tried['hs'])} "
                         f"(add an alias for your file's name)")
    for name in list(out):
        quantity, part = split(name)
        if quantity == "hs" and not any(f"{p}{'_' + part if part else ''}" in out for p in ("tp", "t01", "t02",
                                                                                            "tm10")):
            key = f"tp{'_' + part if part else ''}"
            raise InputError(f"{source}: {name} has no period; tried {', '.join(tried.get(key, []))} and the "
                             f"mean periods (add an alias)")
    result = xr.Dataset(out, attrs={"source": source, "direction_convention":
                                    "propagation, radians counter-clockwise from East"})
    lon = result["lon"].values
    if np.any(lon >= 180.0) or np.any(lon < -180.0):
        result = result.assign_coords(lon=(lon + 180.0) % 360.0 - 180.0)
        if "station" not in result.dims:
            result = result.sortby("lon")
    if "station" not in result.dims and result["lat"].size > 1 and result["lat"].values[0] > result["lat"].values[-1]:
        result = result.sortby("lat")
    return result


def open_metocean(path, *, aliases: Mapping | None = None, chunks: Mapping | str | None = "auto",
                  variables: Iterable[str] | None = None) -> xr.Dataset:
    """Open an ERA5, CMEMS or WAVEWATCH III netCDF file (or a seakeep synthetic hindcast) canonically.

    Parameters
    ----------
    path : str or Path
        The netCDF file.
    aliases : mapping, optional
        Extra name aliases (see :func:`canonicalise`).
    chunks : mapping or "auto" or None
        dask chunks for lazy opening (``None``: numpy, loaded on access).
    variables : iterable of str, optional
        Keep only these canonical variables.

    Returns
    -------
    xarray.Dataset
        Canonical dataset (module docstring), lazy when ``chunks`` is given.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such met-ocean file")
    try:
        raw = xr.open_dataset(path, chunks=chunks)
    except ValueError as exc:
        if chunks is not None and "dask" in str(exc).lower():
            raw = xr.open_dataset(path)
        else:
            raise InputError(f"{path}: not a readable netCDF file ({str(exc)[:200]})") from None
    except OSError as exc:
        raise InputError(f"{path}: not a readable netCDF file ({str(exc)[:200]})") from None
    ds = canonicalise(raw, aliases=aliases, source=str(path))
    if variables is not None:
        wanted = list(variables)
        missing = [v for v in wanted if v not in ds]
        if missing:
            raise InputError(f"{path}: variables {missing} not found; the file gives {sorted(ds.data_vars)}")
        ds = ds[wanted]
    return ds
