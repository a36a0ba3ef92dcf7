"""Encounter frequency ↔ absolute wave frequency in deep water, with the following-seas ambiguity.

ωe = ω − a ω², a = U cos β / g (deep water, k = ω²/g; β = 0 following seas). Given a measured
|ωe| = w:

* a = 0 (zero speed or beam seas): ω = w;
* a < 0 (head and bow seas): ω = (1 − √(1 − 4 a w)) / (2a), one root;
* a > 0 (following and quartering seas): up to three roots, ω₁ < 1/(2a) < ω₂ < 1/a < ω₃, with
  ω₁, ω₂ = (1 ∓ √(1 − 4 a w)) / (2a) where ωe = +w (real only for w ≤ 1/(4a)) and
  ω₃ = (1 + √(1 + 4 a w)) / (2a) where ωe = −w (waves overtaken by the ship).
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError


def wave_frequencies(omega_e, heading, speed, g: float = 9.81) -> np.ndarray:
    """All absolute wave frequencies ω [rad/s] with encounter frequency ±``omega_e``.

    Parameters
    ----------
    omega_e : array_like
        Encounter frequency magnitude |ωe| [rad/s], >= 0.
    heading : float
        Wave heading β [rad] (0 following, π head seas).
    speed : float
        Ship speed U [m/s], >= 0.
    g : float
        Gravity [m/s²].

    Returns
    -------
    ndarray, shape (*omega_e.shape, 3)
        The roots in increasing order, NaN where fewer than three exist (one root outside following
        seas; one or three in following seas).
    """
    w = np.asarray(omega_e, dtype=float)
    if not np.all(np.isfinite(w) & (w >= 0)):
        raise InputError(f"encounter frequencies must be finite and >= 0 rad/s, got {w[~(np.isfinite(w) & (w >= 0))]}")
    if not (np.isfinite(speed) and speed >= 0):
        raise InputError(f"speed must be finite and >= 0 m/s, got {speed!r}")
    a = float(speed) * np.cos(float(heading)) / g
    out = np.full((*w.shape, 3), np.nan)
    if abs(a) < 1e-12:
        out[..., 0] = w
        return out
    if a < 0:
        out[..., 0] = (1.0 - np.sqrt(1.0 - 4 * a * w)) / (2 * a)
        return out
    disc = 1.0 - 4 * a * w
    root = np.sqrt(np.where(disc >= 0, disc, np.nan))
    out[..., 0] = (1.0 - root) / (2 * a)
    out[..., 1] = (1.0 + root) / (2 * a)
    out[..., 2] = (1.0 + np.sqrt(1.0 + 4 * a * w)) / (2 * a)
    return np.sort(out, axis=-1)


def encounter(omega, heading, speed, g: float = 9.81) -> np.ndarray:
    """ωe = ω − ω² U cos β / g [rad/s] (deep water; negative when the ship overtakes the waves)."""
    omega = np.asarray(omega, dtype=float)
    return omega - omega**2 * float(speed) * np.cos(float(heading)) / g
