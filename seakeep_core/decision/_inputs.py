"""Normalise the inputs of the decision layer: transfers, criteria, sea states and the heading frame.

Heading frames. ``reference="north"``: a polar angle is the ship's true course C [rad, clockwise
from North], the internal heading is ψ = π/2 − C. ``reference="waves"``: a polar angle α [rad] is the
course measured clockwise from the course *into* the reference waves (α = 0 head seas, π following
seas; IMO MSC.1/Circ.1228's angle of encounter), i.e. C = D + α with D the direction the reference
waves come from [rad true]. The "waves" polar is therefore the "north" polar rotated by D.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np
import xarray as xr

from .._suggest import did_you_mean
from ..conventions import KNOT, wave_from_deg_true
from ..criteria._limiting import as_criteria
from ..errors import InputError
from ..statistics import prepare_transfer
from ..statistics._inputs import Transfer

REFERENCES = ("waves", "north")
#: default polar heading step [rad] (5°)
HEADING_STEP = np.deg2rad(5.0)


def polar_grid(service_speed: float, *, heading_step: float = HEADING_STEP, speed_step: float = KNOT):
    """The default polar grid: headings every ``heading_step`` over 360° and speeds 0 … service speed.

    Parameters
    ----------
    service_speed : float
        Highest speed [m/s], > 0.
    heading_step : float
        Heading step [rad] (default 5°); 2π must be a whole number of steps.
    speed_step : float
        Largest speed step [m/s] (default 1 kn); the speeds are evenly spaced from 0.

    Returns
    -------
    headings, speeds : ndarray
        Polar headings [rad] in [0, 2π) and speeds [m/s] (compute the RAOs at these speeds).
    """
    if not (np.isfinite(service_speed) and service_speed > 0):
        raise InputError(f"service_speed must be a finite speed > 0 m/s, got {service_speed!r}")
    n_h = 2 * np.pi / heading_step
    if not (heading_step > 0 and abs(n_h - round(n_h)) < 1e-6):
        raise InputError(f"heading_step must divide 360° evenly, got {np.rad2deg(heading_step):.6g}°")
    if not speed_step > 0:
        raise InputError(f"speed_step must be > 0 m/s, got {speed_step!r}")
    n_u = int(np.ceil(service_speed / speed_step - 1e-9)) + 1
    return np.arange(round(n_h)) * heading_step, np.linspace(0.0, service_speed, n_u)


def transfer_of(transfers) -> Transfer:
    """One prepared transfer with a ``response`` axis from a prepared transfer, a DataArray, a list or a
    mapping label → DataArray (the mapping's keys become the labels)."""
    if isinstance(transfers, Mapping):
        transfers = [t.assign_attrs(label=str(k)) for k, t in transfers.items()]
    if isinstance(transfers, xr.DataArray) and "response" not in transfers.dims:
        transfers = [transfers]
    tr = prepare_transfer(transfers)
    if tr.responses is None:
        raise InputError("transfers: the prepared transfer has no response labels; prepare a list of "
                         "labelled DataArrays (attrs['label']) or a mapping label -> DataArray")
    return tr


def units_of(transfers, tr: Transfer) -> dict[str, str]:
    """Declared units of each response label (from the DataArrays' ``units`` attributes) where known."""
    if isinstance(transfers, Mapping):
        return {str(k): str(t.attrs.get("units", "")) for k, t in transfers.items()}
    if isinstance(transfers, list | tuple):
        return {str(t.attrs.get("label", i)): str(t.attrs.get("units", "")) for i, t in enumerate(transfers)}
    units = tr.attrs.get("units")
    return dict.fromkeys(map(str, tr.responses), str(units)) if units else {}


def criteria_of(pack, tr: Transfer):
    """The criteria in use, each with the index of its response in ``tr``; names every missing response."""
    criteria, provenance = as_criteria(pack)
    labels = [str(r) for r in tr.responses]
    missing = sorted({c.response for c in criteria if c.response not in labels})
    if missing:
        hints = "".join(did_you_mean(m, labels) for m in missing[:1])
        raise InputError(f"criteria name response(s) {missing} that the transfers do not hold{hints}; "
                         f"transfers: {labels}. Add those responses or exclude the criteria "
                         f"(pack.configure(exclude=[...]))")
    keys = [c.key for c in criteria]
    dupes = sorted({k for k in keys if keys.count(k) > 1})
    if dupes:
        raise InputError(f"criteria ids must be unique; repeated: {dupes}")
    return criteria, [labels.index(c.response) for c in criteria], provenance


def sea_state_of(sea_state):
    """A sea state from a SeaState (or duck type), a wavespectra-style Dataset, or a spectra file path."""
    from ..waves import SeaState, read_spectra

    if isinstance(sea_state, str | Path):
        sea_state = read_spectra(sea_state)
    if isinstance(sea_state, xr.Dataset | xr.DataArray):
        sea_state = SeaState.from_wavespectra(sea_state)
    if not all(hasattr(sea_state, a) for a in ("omega", "direction", "variance")):
        raise InputError(f"sea_state must be a SeaState, a wavespectra-style Dataset or a spectra file, got "
                         f"{type(sea_state).__name__}")
    return sea_state


def headings_of(ship_headings) -> np.ndarray:
    """Polar headings [rad] (default every 5° over 360°), finite, 1-D and distinct modulo 2π."""
    if ship_headings is None:
        return np.arange(72) * HEADING_STEP
    out = np.atleast_1d(np.asarray(ship_headings, dtype=float))
    if out.ndim != 1 or out.size == 0 or not np.all(np.isfinite(out)):
        raise InputError(f"ship_headings must be a non-empty 1-D array of finite angles [rad], got {ship_headings!r}")
    wrapped = np.sort(np.mod(out, 2 * np.pi))
    if out.size > 1 and np.any(np.diff(np.append(wrapped, wrapped[0] + 2 * np.pi)) < 1e-9):
        raise InputError(f"ship_headings repeat a heading (modulo 360°): {np.rad2deg(out).round(6).tolist()} deg")
    return out


def speeds_of(speeds, tr: Transfer) -> np.ndarray:
    """Polar speeds [m/s]: finite, >= 0, each one of the transfer's (named in m/s and kn when missing)."""
    out = np.atleast_1d(np.asarray(speeds, dtype=float))
    if out.ndim != 1 or out.size == 0 or not np.all(np.isfinite(out)) or np.any(out < 0):
        raise InputError(f"speeds must be a non-empty 1-D array of finite speeds >= 0 m/s, got {speeds!r}")
    if tr.speed is not None:
        far = np.min(np.abs(out[:, None] - tr.speed[None, :]), axis=1) > 1e-6
        if far.any():
            raise InputError(
                f"speeds {', '.join(f'{u:.6g} m/s ({u / KNOT:.4g} kn)' for u in out[far])} are not in the "
                f"transfers' speeds [{', '.join(f'{u / KNOT:.4g}' for u in tr.speed)}] kn; speeds are selected "
                "exactly: compute the RAOs at every polar speed (decision.polar_grid gives the default grid)")
    return out


def dominant_direction(sea_state) -> float:
    """Propagation direction θ [rad] of the dominant waves: the mean direction of the component with the
    largest Hs for a parametric sea state (``SeaState.from_components`` parameters), else the direction
    carrying the most wave variance (the peak direction of a measured spectrum)."""
    p = getattr(sea_state, "parameters", None) or {}
    if "direction" in p and np.ndim(p["direction"]) == 0:
        return float(p["direction"])
    n = 0
    while f"direction_{n}" in p and f"hs_{n}" in p and np.ndim(p[f"hs_{n}"]) == 0:
        n += 1
    if n:
        return float(p[f"direction_{int(np.argmax([p[f'hs_{i}'] for i in range(n)]))}"])
    v = np.asarray(sea_state.variance, dtype=float)
    per_direction = v.reshape(-1, *v.shape[-2:]).sum(axis=(0, 1))
    if not per_direction.any():
        raise InputError("the sea state holds no wave energy")
    return float(np.asarray(sea_state.direction, dtype=float)[int(np.argmax(per_direction))])


def internal_headings(angles: np.ndarray, reference: str, wave_from: float) -> np.ndarray:
    """Internal ship headings ψ [rad, CCW from east] of polar angles in ``reference`` (module doc)."""
    if reference not in REFERENCES:
        raise InputError(f"reference must be one of {REFERENCES}, got {reference!r}")
    course = angles + (wave_from if reference == "waves" else 0.0)
    return np.mod(np.pi / 2 - course, 2 * np.pi)


def wave_from_of(wave_from, sea_state) -> float:
    """The reference wave coming-from direction [rad true]: given, or that of the dominant waves."""
    if wave_from is None:
        return float(np.deg2rad(wave_from_deg_true(dominant_direction(sea_state))))
    if not np.isfinite(wave_from):
        raise InputError(f"wave_from must be a finite angle [rad true], got {wave_from!r}")
    return float(np.mod(wave_from, 2 * np.pi))
