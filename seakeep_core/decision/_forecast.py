"""Forecasts for weather windows: a time series of sea states, read from a file or built in memory.

A forecast is a batched sea state with one ``time`` (datetime64) per step. Files:

* a netCDF file of 2-D spectra — wavespectra style (``efth(time, freq, dir)`` [m²/Hz/deg], ``freq``
  [Hz], ``dir`` [deg, coming from]) or any format :func:`~seakeep_core.read_spectra` reads with a
  ``time`` dimension (WW3, ERA5);
* a CSV of parametric sea states, one row per step: ``time`` (ISO 8601) and, per wave system
  ``<name>_hs_m``, ``<name>_tp_s``, ``<name>_from_deg`` (true, coming from) and optional
  ``<name>_spreading_s`` (cos-2s exponent; long-crested when absent), e.g. ``sea_hs_m, sea_tp_s, …,
  swell_hs_m, …``. Each system is a JONSWAP spectrum (γ = 3.3, or ``<name>_gamma``).
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import xarray as xr

from ..conventions import direction_from_wave_from_deg
from ..errors import InputError

_SUFFIXES = ("hs_m", "tp_s", "from_deg")


def check_times(times, what: str = "forecast") -> np.ndarray:
    """Times as datetime64[s], strictly increasing and evenly spaced; the error names the first bad step."""
    try:
        t = np.asarray(times, dtype="datetime64[s]")
    except (TypeError, ValueError):
        raise InputError(f"{what}: times must be dates (datetime64 or ISO 8601 strings), got {times!r}") from None
    if t.ndim != 1 or t.size == 0 or np.isnat(t).any():
        raise InputError(f"{what}: times must be a non-empty 1-D series without missing values")
    if t.size == 1:
        return t
    step = np.diff(t).astype("timedelta64[s]").astype(float)
    bad = np.nonzero(step <= 0)[0]
    if bad.size:
        i = int(bad[0]) + 1
        raise InputError(f"{what}: times must increase; step {i} ({t[i]}) does not come after step {i - 1} "
                         f"({t[i - 1]})")
    nominal = step[0]
    gaps = np.nonzero(np.abs(step - nominal) > 1e-6 * nominal)[0]
    if gaps.size:
        i = int(gaps[0]) + 1
        raise InputError(f"{what}: times must be evenly spaced ({nominal / 3600:g} h from the first step); step {i} "
                         f"({t[i]}) follows step {i - 1} ({t[i - 1]}) after {step[i - 1] / 3600:g} h — a gap or an "
                         "irregular step; fill or split the forecast")
    return t


def read_forecast(path, *, omega=None, direction=None):
    """A forecast (batched SeaState with a ``time`` parameter) from a netCDF spectra file or a parametric CSV.

    Parameters
    ----------
    path : path-like
        The file (module doc for the layouts).
    omega, direction : array_like, optional
        Frequency [rad/s] and direction [rad] grids for parametric rows (defaults of
        ``SeaState.from_components``).
    """
    from ..waves import SeaState, read_spectra

    path = Path(path)
    if not path.is_file():
        raise InputError(f"forecast file {path} does not exist")
    if path.suffix.lower() == ".csv":
        return _read_csv(path, omega, direction)
    try:
        with xr.open_dataset(path) as ds:
            wavespectra = "efth" in ds and {"freq", "dir"} <= set(ds["efth"].dims)
            data = ds.load() if wavespectra else None
    except (OSError, ValueError) as exc:
        raise InputError(f"cannot open forecast file {path}: {exc}") from None
    if data is None:
        data = read_spectra(path)
    if "time" not in data["efth"].dims:
        raise InputError(f"forecast file {path}: the spectra have no 'time' dimension (dims {data['efth'].dims})")
    extra = [d for d in data["efth"].dims if d not in ("time", "freq", "dir") and data.sizes[d] > 1]
    if extra:
        raise InputError(f"forecast file {path}: one location expected, got dims {extra}; select one site first")
    data = data.isel({d: 0 for d in data["efth"].dims if d not in ("time", "freq", "dir")})
    check_times(data["time"].values, f"forecast file {path}")
    sea = SeaState.from_wavespectra(data)
    return sea if sea.is_batched else SeaState.batch([sea])


def _read_csv(path: Path, omega, direction):
    from ..factories import spectrum, spreading
    from ..waves import SeaState

    with path.open(newline="", encoding="utf-8") as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.lstrip().startswith("#"))]
    if not rows:
        raise InputError(f"forecast file {path} has no rows")
    columns = list(rows[0])
    if "time" not in columns:
        raise InputError(f"forecast file {path}: no 'time' column (columns {columns})")
    systems = sorted({c[: -len("_hs_m")] for c in columns if c.endswith("_hs_m")})
    if not systems:
        raise InputError(f"forecast file {path}: no wave system columns '<name>_hs_m' (columns {columns})")

    def column(name, required=True):
        if name not in columns:
            if required:
                raise InputError(f"forecast file {path}: column {name!r} is missing")
            return None
        try:
            return np.array([float(r[name]) for r in rows])
        except ValueError:
            bad = next(i for i, r in enumerate(rows) if not _is_number(r[name]))
            raise InputError(f"forecast file {path}: column {name!r}, step {bad} ({rows[bad]['time']}): "
                             f"{rows[bad][name]!r} is not a number") from None

    times = check_times([r["time"] for r in rows], f"forecast file {path}")
    components = []
    for name in systems:
        hs, tp, frm = (column(f"{name}_{s}") for s in _SUFFIXES)
        gamma = column(f"{name}_gamma", required=False)
        s = column(f"{name}_spreading_s", required=False)
        for key, values, low in (("hs_m", hs, 0.0), ("tp_s", tp, 0.0)):
            bad = np.nonzero(~(values > low))[0]
            if bad.size:
                raise InputError(f"forecast file {path}: column {name}_{key}, step {bad[0]} "
                                 f"({rows[bad[0]]['time']}): {values[bad[0]]!r} must be > 0")
        spread = None
        if s is not None:
            if np.ptp(s) > 0:
                raise InputError(f"forecast file {path}: {name}_spreading_s must be the same on every row")
            spread = spreading("cos2s", s=float(s[0]))
        spec = spectrum("jonswap", hs=hs, tp=tp, gamma=3.3 if gamma is None else gamma)
        components.append((spec, direction_from_wave_from_deg(frm), spread))
    sea = SeaState.from_components(components, omega=omega, direction=direction)
    sea = sea if sea.is_batched else SeaState.batch([sea])
    return SeaState(sea.omega, sea.direction, sea.variance, labels=[str(t) for t in times],
                    parameters={**sea.parameters, "time": times})


def _is_number(text) -> bool:
    try:
        float(text)
    except (TypeError, ValueError):
        return False
    return True
