"""Weather windows: when a forecast lets an operation run, and at which true courses and speeds.

Every forecast step is one sea state of a batch; the moments of every response at every (course, speed,
step) come from one call of the statistics kernel. A cell is *acceptable* at a step when every
criterion is met there (utilisation ≤ 1) and it lies inside the operation's heading/speed range. Step i
stands for the interval [t_i, t_i + Δt) of an evenly spaced forecast. The operation fits where it has
``duration`` of consecutive acceptable steps: at *some* acceptable cell per step (the ship may change
course and speed between steps), or with ``same_cell=True`` at one and the same cell throughout (e.g.
a lift at a fixed heading).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..conventions import course_deg_true, ms_to_knots
from ..errors import InputError
from ._forecast import check_times, read_forecast
from ._inputs import criteria_of, headings_of, internal_headings, speeds_of, transfer_of
from ._polar import check_amber, status_of, utilisations


def _forecast(forecast, times):
    from ..waves import SeaState

    if isinstance(forecast, str) or hasattr(forecast, "__fspath__"):
        forecast = read_forecast(forecast)
    elif isinstance(forecast, xr.Dataset | xr.DataArray):
        forecast = SeaState.from_wavespectra(forecast)
    if not all(hasattr(forecast, a) for a in ("omega", "direction", "variance")):
        raise InputError(f"forecast must be a batched SeaState, a wavespectra Dataset or a file, got "
                         f"{type(forecast).__name__}")
    n = np.shape(forecast.variance)[0] if np.ndim(forecast.variance) == 3 else 1
    if times is None:
        times = (getattr(forecast, "parameters", None) or {}).get("time")
        if times is None:
            raise InputError("forecast: give times=... (one per sea state) or a sea state with a 'time' parameter")
    times = check_times(np.atleast_1d(times))
    if times.size != n:
        raise InputError(f"forecast: {times.size} times for {n} sea states")
    return forecast, times


def _range_mask(values, bounds, what: str, periodic: bool) -> np.ndarray:
    if bounds is None:
        return np.ones(values.shape, dtype=bool)
    try:
        lo, hi = (float(b) for b in bounds)
    except (TypeError, ValueError):
        raise InputError(f"{what} must be a (low, high) pair, got {bounds!r}") from None
    if not (np.isfinite(lo) and np.isfinite(hi)):
        raise InputError(f"{what} must be finite, got {bounds!r}")
    if periodic:  # clockwise from lo to hi
        span = np.mod(hi - lo, 2 * np.pi)
        return np.mod(values - lo, 2 * np.pi) <= span + 1e-12
    if hi < lo:
        raise InputError(f"{what} must have low <= high, got {bounds!r}")
    return (values >= lo - 1e-9) & (values <= hi + 1e-9)


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """(first, last + 1) of each run of True along the first axis of a 1-D array."""
    padded = np.concatenate([[False], flags, [False]]).astype(int)
    edges = np.diff(padded)
    return list(zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0], strict=True))


def _long_runs(flags: np.ndarray, needed: int) -> np.ndarray:
    """Steps inside runs of at least ``needed`` consecutive True along axis 0 (any trailing shape)."""
    flat = flags.reshape(flags.shape[0], -1)
    out = np.zeros_like(flat)
    for k in np.nonzero(flat.any(axis=0))[0]:  # cells acceptable at some step (few); runs are cheap
        for a, b in _runs(flat[:, k]):
            if b - a >= needed:
                out[a:b, k] = True
    return out.reshape(flags.shape)


def weather_windows(transfers, pack, forecast, *, duration: float, speeds, ship_headings=None, times=None,
                    amber_from: float = 0.75, heading_range=None, speed_range=None, same_cell: bool = False,
                    energy_tolerance: float = 1e-3, progress=None) -> xr.Dataset:
    """Acceptable true courses and speeds per forecast step, and where an operation of ``duration`` fits.

    Parameters
    ----------
    transfers, pack
        As for :func:`polar` (prepared transfer or DataArrays; criteria pack).
    forecast : SeaState, wavespectra-style Dataset or path
        The forecast: a batch of sea states with a ``time`` parameter, or a file read by :func:`read_forecast`.
    duration : float
        How long the operation needs [s], > 0.
    speeds : array_like
        Ship speeds [m/s], among the transfers' speeds.
    ship_headings : array_like, optional
        True courses [rad, clockwise from North]; default every 5°.
    times : array_like of datetime64, optional
        One time per sea state when the forecast does not carry them.
    amber_from : float
        Utilisation [-] from which a cell is amber.
    heading_range : (float, float), optional
        Allowed true courses [rad], clockwise from the first to the second (e.g. a fixed course sector).
    speed_range : (float, float), optional
        Allowed speeds [m/s].
    same_cell : bool
        Require one and the same (course, speed) to stay acceptable for the whole ``duration``.
    energy_tolerance : float
        As for :func:`polar`.
    progress : callable, optional
        ``progress(step, done, total)`` before and after the kernel call.

    Returns
    -------
    xarray.Dataset
        Dims (``time``, ``ship_heading``, ``speed``, ``criterion``): ``utilisation`` [-], ``status``,
        ``acceptable`` (bool, range applied), ``per_criterion`` [-]; over ``(ship_heading, speed)``
        ``allowed``; over ``time``: ``workable`` (some acceptable cell), ``fits`` (inside a window),
        ``best_utilisation``, ``best_course_deg``, ``best_speed_kn``, ``criterion_best`` (time,
        criterion: the lowest utilisation of each criterion over the allowed cells). attrs
        ``duration_s``, ``step_s``, ``same_cell``. :func:`windows_table` lists the windows.
    """
    progress = progress or (lambda step, done, total: None)
    if not (np.isfinite(duration) and duration > 0):
        raise InputError(f"duration must be a finite time > 0 s, got {duration!r}")
    tr = transfer_of(transfers)
    criteria, index, provenance = criteria_of(pack, tr)
    sea, t = _forecast(forecast, times)
    amber = check_amber(amber_from)
    courses = headings_of(ship_headings)
    u = speeds_of(speeds, tr)
    psi = internal_headings(courses, "north", 0.0)
    if np.ndim(sea.variance) == 2:
        from ..waves import SeaState

        sea = SeaState.batch([sea])
    progress("sea-state moments", 0, 2)
    per = np.moveaxis(utilisations(tr, criteria, index, sea, psi, u, energy_tolerance), -1, 0)  # (t, c, ψ, U)
    progress("windows", 1, 2)
    allowed = (_range_mask(courses, heading_range, "heading_range", True)[:, None]
               & _range_mask(u, speed_range, "speed_range", False)[None, :])
    if not allowed.any():
        raise InputError("heading_range and speed_range leave no (course, speed) cell of the grid")
    util = per.max(axis=1)
    acceptable = (util <= 1.0) & allowed[None]
    step = float(np.diff(t)[0] / np.timedelta64(1, "s")) if t.size > 1 else float(duration)
    needed = int(np.ceil(duration / step - 1e-9))
    workable = acceptable.any(axis=(1, 2))
    fits = _long_runs(acceptable, needed).any(axis=(1, 2)) if same_cell else _long_runs(workable, needed)
    masked = np.where(allowed[None], util, np.inf)
    best = masked.reshape(t.size, -1).argmin(axis=1)
    i_best, j_best = np.unravel_index(best, allowed.shape)
    crit_best = np.where(allowed[None, None], per, np.inf).reshape(t.size, len(criteria), -1).min(axis=2)
    cell, keys = ("ship_heading", "speed"), [c.key for c in criteria]
    ds = xr.Dataset(
        {"utilisation": (("time", *cell), util, {"units": "1", "long_name": "maximum normalised response"}),
         "status": (("time", *cell), status_of(util, amber), {"flag_values": np.array([0, 1, 2], np.int8),
                                                               "flag_meanings": "green amber red"}),
         "acceptable": (("time", *cell), acceptable, {"long_name": "every criterion met, inside the range"}),
         "per_criterion": (("time", "criterion", *cell), per, {"units": "1"}),
         "allowed": (cell, allowed, {"long_name": "inside heading_range and speed_range"}),
         "workable": ("time", workable, {"long_name": "some acceptable (course, speed) at this step"}),
         "fits": ("time", fits, {"long_name": "step inside a window where the operation fits"}),
         "best_utilisation": ("time", masked.reshape(t.size, -1).min(axis=1), {"units": "1"}),
         "best_course_deg": ("time", course_deg_true(psi)[i_best], {"units": "degree"}),
         "best_speed_kn": ("time", ms_to_knots(u)[j_best], {"units": "knot"}),
         "criterion_best": (("time", "criterion"), crit_best, {"units": "1", "long_name":
                            "lowest utilisation of each criterion over the allowed cells"})},
        coords={"time": ("time", t), "ship_heading": ("ship_heading", courses, {"units": "rad",
                "long_name": "true course, clockwise from North"}),
                "heading_deg": ("ship_heading", np.rad2deg(courses), {"units": "degree"}),
                "speed": ("speed", u, {"units": "m/s"}), "speed_kn": ("speed", ms_to_knots(u), {"units": "knot"}),
                "criterion": ("criterion", np.asarray(keys, dtype=str))},
        attrs={**provenance, "duration_s": float(duration), "step_s": step, "same_cell": int(same_cell),
               "amber_from": amber, "reference": "north"})
    progress("done", 2, 2)
    return ds


def windows_table(ds: xr.Dataset) -> list[dict]:
    """The windows of a :func:`weather_windows` result: one dict per run of ``fits`` steps.

    Keys: ``start`` and ``end`` (ISO 8601; the end is the last step + Δt), ``length_h`` [h], ``latest_start``
    (the last start time that still leaves ``duration``), ``best_utilisation`` (the worst step's best cell) [-].
    """
    t = ds["time"].values.astype("datetime64[s]")
    step = np.timedelta64(round(ds.attrs["step_s"]), "s")
    need = np.timedelta64(round(ds.attrs["duration_s"]), "s")
    out = []
    for a, b in _runs(ds["fits"].values):
        end = t[b - 1] + step
        out.append({"start": str(t[a]), "end": str(end), "length_h": float((end - t[a]) / np.timedelta64(1, "h")),
                    "latest_start": str(end - need),
                    "best_utilisation": float(ds["best_utilisation"].values[a:b].max())})
    return out
