"""Angle and speed arguments of the public API: radians and m/s, or their ``_deg`` / ``_kn`` twins.

Inside seakeep angles are radians and speeds m/s (DESIGN.md §2). Every public function that takes an
angle ``x`` also takes ``x_deg`` (and a speed ``u`` also ``u_kn``); exactly one of each pair may be
given. An angle in radians beyond ±2π is refused as probably degrees, so
``short_term(..., ship_heading=[0, 90, 180])`` raises instead of computing at 90 rad.
"""

from __future__ import annotations

import numpy as np

from .conventions import knots_to_ms
from .errors import InputError

TWO_PI = 2.0 * np.pi
#: speeds closer than this [m/s] are the same speed
SPEED_TOLERANCE = 1e-6
#: slack [rad] on the ±2π limit for values computed in floating point (e.g. 2π itself)
_ANGLE_SLACK = 1e-9


def _shown(value) -> str:
    text = repr(np.asarray(value).tolist())
    return text if len(text) <= 80 else text[:77] + "..."


def _numeric(name: str, value) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number or a 1-D sequence of numbers, got {value!r}") from None
    if arr.ndim > 1:
        raise InputError(f"{name} must be a scalar or 1-D, got shape {arr.shape}")
    if arr.size == 0:
        raise InputError(f"{name} must not be empty")
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name} must be finite, got {_shown(value)}")
    return arr


def _pick(name: str, twin: str, value, value_twin, default):
    if value is not None and value_twin is not None:
        raise InputError(f"give either {name} or {twin}, not both (got {name}={_shown(value)}, "
                         f"{twin}={_shown(value_twin)})")
    if value is None and value_twin is None:
        if default is None:
            raise InputError(f"give {name} or {twin}")
        return None
    return value if value is not None else value_twin


def _scalar_or_array(arr: np.ndarray):
    return float(arr) if arr.ndim == 0 else arr


def angle_argument(name: str, value=None, value_deg=None, *, default=None):
    """An angle argument in radians from ``value`` [rad] or ``value_deg`` [deg] (exactly one).

    Parameters
    ----------
    name : str
        The argument's name in radians (``"ship_heading"``); its twin is ``name + "_deg"``.
    value : float or array_like, optional
        Angle(s) [rad]; any |value| > 2π is refused as probably degrees.
    value_deg : float or array_like, optional
        Angle(s) [deg].
    default : float or array_like, optional
        Returned [rad] when neither is given; ``None`` makes one of them required.

    Returns
    -------
    float or numpy.ndarray
        Radians; a scalar stays a float, a sequence becomes a 1-D array.

    Raises
    ------
    InputError
        Both given, neither given without a default, non-finite, more than 1-D, or radians beyond ±2π.
    """
    twin = f"{name}_deg"
    picked = _pick(name, twin, value, value_deg, default)
    if picked is None:
        return _scalar_or_array(np.asarray(default, dtype=float))
    if value_deg is not None:
        return _scalar_or_array(np.deg2rad(_numeric(twin, value_deg)))
    arr = _numeric(name, value)
    big = np.abs(arr) > TWO_PI + _ANGLE_SLACK
    if np.any(big):
        raise InputError(f"{name} is in radians, but {_shown(value)} has values beyond 2π "
                         f"(e.g. {float(arr[big].flat[0]):g}): degrees? pass {twin}={_shown(value)} "
                         f"or {name}=np.deg2rad(...)")
    return _scalar_or_array(arr)


def speed_argument(name: str, value=None, value_kn=None, *, default=None):
    """A speed argument in m/s from ``value`` [m/s] or ``value_kn`` [kn] (exactly one), each ≥ 0.

    Parameters are as for :func:`angle_argument`, the twin being ``name + "_kn"``.
    """
    twin = f"{name}_kn"
    picked = _pick(name, twin, value, value_kn, default)
    if picked is None:
        return _scalar_or_array(np.asarray(default, dtype=float))
    used = twin if value_kn is not None else name
    arr = _numeric(used, picked)
    if np.any(arr < 0):
        raise InputError(f"{used} must be >= 0 (forward speed; for astern headings use the heading), got "
                         f"{_shown(picked)}")
    return _scalar_or_array(knots_to_ms(arr) if value_kn is not None else arr)


def grid_argument(name: str, values, *, tolerance: float, unit: str, periodic: bool = False) -> np.ndarray:
    """A 1-D grid (headings, speeds) sorted increasingly; duplicates are refused, naming the argument.

    ``periodic`` wraps angles into [0, 2π) first (so −π/2 and 3π/2 are one heading). Callers document
    that their results come back in increasing order along this grid.
    """
    arr = np.atleast_1d(np.asarray(values, dtype=float))
    if periodic:
        arr = np.mod(arr, TWO_PI)
        arr[arr > TWO_PI - tolerance] = 0.0
    order = np.sort(arr)
    close = np.diff(order) <= tolerance
    if periodic and order.size > 1 and order[0] + TWO_PI - order[-1] <= tolerance:
        close = np.append(close, True)
    if np.any(close):
        raise InputError(f"{name} holds the same value twice ({_shown(values)} {unit}"
                         f"{', taken modulo 2π' if periodic else ''}); give each value once")
    return order
