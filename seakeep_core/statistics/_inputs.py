"""Check and normalise the inputs of the moment kernel: transfer functions, sea states, speeds."""

from __future__ import annotations

from collections.abc import Sequence

import attrs
import numpy as np
import xarray as xr

from .._arguments import SPEED_TOLERANCE
from ..conventions import KNOT
from ..errors import InputError

_TRANSFER_DIMS = ("omega", "heading", "speed", "response")


@attrs.frozen(eq=False)
class Transfer:
    """A transfer function as plain arrays, ordered (response, omega, heading, speed)."""

    values: np.ndarray  # real or complex (n_r, n_w, n_h, n_u), a view where possible; n_u = 1 without speed
    omega: np.ndarray
    heading: np.ndarray
    speed: np.ndarray | None  # None: speed independent
    responses: list | None  # None: the input had no response dim
    g: float
    water_depth: float
    attrs: dict
    power: np.ndarray | None = None  # |H|² on the transfer's own grid, cached by prepare_transfer

    def raise_non_finite(self) -> None:
        """Raise InputError naming the first non-finite value (called when a check has found one)."""
        bad = ~np.isfinite(self.values)
        if not bad.any():
            raise InputError(f"the moments of transfer {self.attrs.get('label', '')!r} overflow (|H|² too large)")
        r, w, h, u = (int(i[0]) for i in np.nonzero(bad))
        where = [f"omega={self.omega[w]:.6g} rad/s", f"heading={np.rad2deg(self.heading[h]):.6g}°"]
        if self.speed is not None:
            where.append(f"speed={self.speed[u]:.6g} m/s")
        if self.responses is not None:
            where.insert(0, f"response={self.responses[r]!r}")
        raise InputError(f"transfer {self.attrs.get('label', '')!r} has {int(bad.sum())} non-finite value(s), "
                         f"first at {', '.join(where)}: {self.values[r, w, h, u]}")


@attrs.frozen(eq=False)
class GridSeaState:
    """Minimal sea state on a grid (what the kernel duck-types): variance per (ω, θ) cell [m²]."""

    omega: np.ndarray
    direction: np.ndarray
    variance: np.ndarray
    parameters: dict | None = None


def _deg(values) -> str:
    shown = ", ".join(f"{v:.4g}°" for v in np.rad2deg(np.asarray(values))[:8])
    return shown + (", …" if np.size(values) > 8 else "")


def transfer_arrays(transfer, g: float | None = None, water_depth: float | None = None, *,
                    check_finite: bool = True) -> Transfer:
    """Validate a transfer DataArray (or a sequence of them, stacked on ``response``).

    ``check_finite=False`` leaves the finiteness check to the caller (the kernel checks |H|² block by
    block, which saves a pass over the data) and :meth:`Transfer.raise_non_finite` names the culprit.
    """
    if isinstance(transfer, Sequence) and not isinstance(transfer, str | xr.DataArray):
        if not transfer or not all(isinstance(t, xr.DataArray) for t in transfer):
            raise InputError("transfer: expected an xarray.DataArray or a non-empty list of them")
        labels = [t.attrs.get("label", f"response_{i}") for i, t in enumerate(transfer)]
        if len(set(labels)) != len(labels):
            raise InputError(f"transfer: duplicate response labels {labels}")
        transfer = xr.concat(transfer, dim="response", combine_attrs="drop_conflicts").assign_coords(
            response=labels)
    if not isinstance(transfer, xr.DataArray):
        raise InputError(f"transfer: expected an xarray.DataArray, got {type(transfer).__name__}")
    extra = [d for d in transfer.dims if d not in _TRANSFER_DIMS]
    missing = [d for d in ("omega", "heading") if d not in transfer.dims]
    if extra or missing:
        raise InputError(f"transfer has dims {transfer.dims}; expected omega, heading[, speed][, response]"
                         + (f" (unexpected {extra})" if extra else "") + (f" (missing {missing})" if missing else ""))
    if not (np.issubdtype(transfer.dtype, np.number) or transfer.dtype == bool):
        raise InputError(f"transfer: values must be numeric, got dtype {transfer.dtype}")
    omega = np.asarray(transfer["omega"].values, dtype=float)
    heading = np.asarray(transfer["heading"].values, dtype=float)
    if omega.size < 1 or not np.all(np.isfinite(omega)) or np.any(omega < 0) or np.any(np.diff(omega) <= 0):
        raise InputError(f"transfer omega must be finite, >= 0 rad/s and strictly increasing, got {omega}")
    if (heading.size < 1 or not np.all(np.isfinite(heading)) or np.any(heading < 0)
            or np.any(heading >= 2 * np.pi) or np.any(np.diff(heading) <= 0)):
        hint = (" (these look like degrees: convert the coordinate with np.deg2rad)"
                if heading.size and np.nanmax(np.abs(heading)) > 2 * np.pi else "")
        raise InputError("transfer heading must be strictly increasing in [0, 2π) rad, got "
                         f"{_deg(heading)}{hint}")
    has_speed = "speed" in transfer.dims
    has_resp = "response" in transfer.dims
    order = [d for d in ("response", "omega", "heading", "speed") if d in transfer.dims]
    values = np.asarray(transfer.transpose(*order).values)
    if not np.issubdtype(values.dtype, np.complexfloating):
        values = values.astype(float, copy=False)
    if not has_resp:
        values = values[None]
    if not has_speed:
        values = values[..., None]
    speed = None
    if has_speed:
        speed = np.asarray(transfer["speed"].values, dtype=float)
        if not np.all(np.isfinite(speed)) or np.any(np.diff(np.sort(speed)) <= SPEED_TOLERANCE):
            raise InputError(f"transfer speeds must be finite and distinct, got {speed} m/s")
    attrs_ = {k: v for k, v in transfer.attrs.items() if np.ndim(v) == 0}
    g = float(g if g is not None else transfer.attrs.get("g", 9.81))
    depth = float(water_depth if water_depth is not None else transfer.attrs.get("water_depth", np.inf))
    if not (g > 0 and depth > 0):
        raise InputError(f"gravity and water depth must be > 0, got g={g} m/s², water_depth={depth} m")
    responses = list(transfer["response"].values) if has_resp and "response" in transfer.coords else (
        list(range(values.shape[0])) if has_resp else None)
    out = Transfer(values, omega, heading, speed, responses, g, depth, attrs_)
    if check_finite and not np.all(np.isfinite(values)):
        out.raise_non_finite()
    return out


def prepare_transfer(transfer, g: float | None = None, water_depth: float | None = None) -> Transfer:
    """Validate a transfer once and cache |H|² for repeated :func:`response_moments` calls.

    For onboard use (polar diagrams, weather windows) the RAOs are fixed while sea states change: pass
    the result instead of the DataArray and the kernel skips the validation and the |H|² pass whenever
    the sea state's frequencies lie on the transfer's grid. Takes what ``response_moments`` takes.
    """
    if isinstance(transfer, Transfer):
        return transfer
    tr = transfer_arrays(transfer, g, water_depth)
    h = tr.values
    power = h.real * h.real + h.imag * h.imag if np.iscomplexobj(h) else h * h
    return attrs.evolve(tr, power=power)


def sea_state_arrays(sea_state):
    """Validate a duck-typed sea state; return (omega, direction, variance[n_ss, n_w, n_d], batched)."""
    try:
        omega = np.asarray(sea_state.omega, dtype=float)
        direction = np.asarray(sea_state.direction, dtype=float)
        variance = np.asarray(sea_state.variance, dtype=float)
    except AttributeError as exc:
        raise InputError(f"sea_state must have omega, direction and variance ({exc})") from None
    omega, direction = np.atleast_1d(omega), np.atleast_1d(direction)
    if omega.ndim != 1 or not np.all(np.isfinite(omega)) or np.any(omega < 0):
        raise InputError(f"sea-state omega must be a 1-D array of finite frequencies >= 0 rad/s, got {omega}")
    if direction.ndim != 1 or not np.all(np.isfinite(direction)):
        raise InputError(f"sea-state direction must be a 1-D array of finite angles [rad], got {direction}")
    batched = variance.ndim == 3
    if variance.ndim == 2:
        variance = variance[None]
    if variance.shape[1:] != (omega.size, direction.size) or variance.ndim != 3:
        raise InputError(f"sea-state variance has shape {np.shape(sea_state.variance)}; expected "
                         f"({omega.size}, {direction.size}) or (n_sea_states, {omega.size}, {direction.size})")
    bad = ~np.isfinite(variance) | (variance < 0)
    if bad.any():
        s, w, d = (int(i[0]) for i in np.nonzero(bad))
        raise InputError(f"sea-state variance must be finite and >= 0 m²; got {variance[s, w, d]} at "
                         f"omega={omega[w]:.6g} rad/s, direction={np.rad2deg(direction[d]):.6g}°"
                         + (f", sea state {s}" if batched else ""))
    return omega, np.mod(direction, 2 * np.pi), variance, batched


def speed_index(transfer: Transfer, speed) -> tuple[np.ndarray, np.ndarray]:
    """Requested speeds [m/s] (1-D) and their index on the transfer's speed axis (exact selection)."""
    speeds = np.atleast_1d(np.asarray(speed, dtype=float))
    if speeds.ndim != 1 or not np.all(np.isfinite(speeds)):
        raise InputError(f"speed must be a finite scalar or 1-D array [m/s], got {speed!r}")
    if transfer.speed is None:
        return speeds, np.zeros(speeds.size, dtype=int)
    diff = np.abs(speeds[:, None] - transfer.speed[None, :])
    index = np.argmin(diff, axis=1)
    missing = speeds[diff[np.arange(speeds.size), index] > SPEED_TOLERANCE]
    if missing.size:
        raise InputError(
            f"speed(s) {', '.join(f'{u:.6g} m/s ({u / KNOT:.4g} kn)' for u in missing)} not in the "
            f"transfer's speeds {np.round(transfer.speed, 6).tolist()} m/s; speeds are selected exactly, "
            "not interpolated: compute the RAO at the speed you need")
    return speeds, index


def angles(value, what: str) -> np.ndarray:
    """A finite scalar or 1-D array of angles [rad]."""
    out = np.atleast_1d(np.asarray(value, dtype=float))
    if out.ndim != 1 or not np.all(np.isfinite(out)):
        raise InputError(f"{what} must be a finite scalar or 1-D array [rad], got {value!r}")
    return out

