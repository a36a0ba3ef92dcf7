"""Measurement noise of a short-term statistic estimated from a record of finite length.

A measured statistic (RMS, significant amplitude, P90 of the 3-hour maximum) is computed from the
spectral moments m0, m2, m4 of a record of length T. Those moments are the mean squares of the
response x and of its derivatives ẋ, ẍ over the record. For a zero-mean stationary Gaussian process
the covariance of two such time averages follows from Isserlis' theorem,
Cov(x(t)², y(s)²) = 2 R_xy(s − t)², so that for T much longer than the correlation time

    Cov(m̂_j, m̂_k) ≈ (2/T) ∫ R_jk(τ)² dτ = (2π/T) ∫₀^∞ ω^(j+k) S(ω)² dω        (j, k ∈ {0, 2, 4}),

with S the one-sided response spectrum in rad/s (encounter frequency; ∫₀^∞ S dω = m0) and R_jk the
cross-correlation of the j/2-th and k/2-th derivatives (Parseval). For j = k = 0 this is the classical
result Var(σ̂²)/σ⁴ = 2π ∫S² dω / (T m0²) = 1/(B_e T), B_e = (∫G df)²/∫G² df the statistical bandwidth
of the one-sided spectrum G(f) in Hz (Bendat & Piersol, *Random Data*, 4th ed. 2010, §8.2.2 and
eq. 8.52: normalised random error 1/√(B T) of a mean-square estimate, 1/(2√(B T)) of an RMS
estimate). ``tests/core/tuning/test_noise.py`` checks the covariance by Monte Carlo simulation of a
Gaussian process.

The statistic g(m0, m2, m4) then has, by the delta method, Var(ĝ) ≈ ∇gᵀ C ∇g (gradient by central
differences on the moments). For g = c√m0 (RMS, significant amplitude) this is the relative
standard deviation ½ √(Var(m̂0))/m0. The statistic is read as the value computed *from the record's
moments*, as onboard monitoring does, not as an observed maximum (an observed 3-hour maximum
scatters far more: its spread is the whole distribution the P90 is taken from).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..errors import InputError
from ..statistics import Statistics

#: Moment orders whose estimates the noise model covers.
ORDERS = (0, 2, 4)


def _statistic_p90_max(m0: float, m2: float, m4: float, duration: float) -> float:
    return float(Statistics(m0, 0.0, m2, m4, duration=duration).maximum_quantile(0.9, method="rice"))


#: Statistics g(m0, m2, m4, duration) [response units] the noise model propagates to.
#: ``p90_max``: the level the largest maximum in ``duration`` stays below with probability 0.9
#: (Rice distribution of maxima with the bandwidth ε, N = duration/Tc maxima).
STATISTICS: dict[str, Callable[[float, float, float, float], float]] = {
    "rms": lambda m0, m2, m4, duration: float(np.sqrt(m0)),
    "significant": lambda m0, m2, m4, duration: float(2.0 * np.sqrt(m0)),
    "p90_max": _statistic_p90_max,
}


def _spectrum(omega, spectrum) -> tuple[np.ndarray, np.ndarray]:
    omega = np.asarray(omega, dtype=float)
    spectrum = np.asarray(spectrum, dtype=float)
    if omega.ndim != 1 or omega.shape != spectrum.shape or omega.size < 3:
        raise InputError(f"omega and spectrum must be 1-D arrays of the same length ≥ 3, got shapes "
                         f"{omega.shape} and {spectrum.shape}")
    if not (np.all(np.isfinite(omega)) and np.all(np.isfinite(spectrum))):
        raise InputError("omega and spectrum must be finite")
    if np.any(np.diff(omega) <= 0) or omega[0] < 0:
        raise InputError("omega [rad/s] must be ≥ 0 and strictly increasing")
    if np.any(spectrum < 0) or not np.any(spectrum > 0):
        raise InputError("spectrum [u²·s/rad] must be ≥ 0 and not all zero")
    return omega, spectrum


def _record(record_duration: float) -> float:
    record_duration = float(record_duration)
    if not (np.isfinite(record_duration) and record_duration > 0):
        raise InputError(f"record_duration must be a finite number of seconds > 0, got {record_duration!r}")
    return record_duration


def spectral_moments(omega, spectrum) -> np.ndarray:
    """Moments m0, m2, m4 [u², u²(rad/s)², u²(rad/s)⁴] of a one-sided spectrum S(ω) [u²·s/rad] (trapezoid)."""
    omega, spectrum = _spectrum(omega, spectrum)
    return np.array([np.trapezoid(omega**n * spectrum, omega) for n in ORDERS])


def moment_covariance(omega, spectrum, record_duration: float) -> np.ndarray:
    """Covariance (3 × 3) of the estimates of m0, m2, m4 from a record of ``record_duration`` [s].

    ``Cov(m̂_j, m̂_k) = (2π/T) ∫ ω^(j+k) S(ω)² dω`` (module docstring): ``omega`` [rad/s] the
    encounter frequencies, ``spectrum`` the one-sided response spectrum S(ω) [u²·s/rad] on them.
    """
    omega, spectrum = _spectrum(omega, spectrum)
    record_duration = _record(record_duration)
    orders = np.add.outer(ORDERS, ORDERS)
    integrals = np.trapezoid(omega[None, None, :] ** orders[..., None] * spectrum**2, omega, axis=-1)
    return 2.0 * np.pi * integrals / record_duration


def statistic_std(statistic: str, moments, covariance, *, duration: float = 10800.0,
                  step: float = 1e-4) -> float:
    """Standard deviation [u] of ``statistic`` computed from moments with ``covariance`` (delta method).

    ``moments`` = (m0, m2, m4), ``covariance`` their 3 × 3 covariance (:func:`moment_covariance`),
    ``duration`` [s] the exposure of extreme statistics (``p90_max``). The gradient is a central
    difference with the relative step ``step`` on each moment (exact to O(step²)).
    """
    if statistic not in STATISTICS:
        raise InputError(f"statistic {statistic!r} has no noise model; expected one of {sorted(STATISTICS)}")
    moments = np.asarray(moments, dtype=float)
    covariance = np.asarray(covariance, dtype=float)
    if moments.shape != (3,) or not np.all(np.isfinite(moments)) or moments[0] <= 0:
        raise InputError(f"moments must be finite (m0, m2, m4) with m0 > 0, got {moments}")
    if covariance.shape != (3, 3) or not np.all(np.isfinite(covariance)):
        raise InputError(f"covariance must be a finite 3 × 3 matrix, got shape {covariance.shape}")
    g = STATISTICS[statistic]
    gradient = np.zeros(3)
    for i in range(3):
        h = step * moments[i]
        if h == 0:
            continue
        up, down = moments.copy(), moments.copy()
        up[i] += h
        down[i] -= h
        gradient[i] = (g(*up, duration) - g(*down, duration)) / (2 * h)
    return float(np.sqrt(max(gradient @ covariance @ gradient, 0.0)))


def record_noise(omega, spectrum, statistic: str, record_duration: float, *,
                 duration: float | None = None) -> tuple[float, float]:
    """(value, standard deviation) [u] of ``statistic`` estimated from a record of ``record_duration`` [s].

    ``omega`` [rad/s], ``spectrum`` [u²·s/rad] the one-sided encounter-frequency response spectrum;
    ``duration`` [s] the exposure of extreme statistics (default: the record length).
    """
    record_duration = _record(record_duration)
    duration = record_duration if duration is None else float(duration)
    moments = spectral_moments(omega, spectrum)
    covariance = moment_covariance(omega, spectrum, record_duration)
    if statistic not in STATISTICS:
        raise InputError(f"statistic {statistic!r} has no noise model; expected one of {sorted(STATISTICS)}")
    value = STATISTICS[statistic](*moments, duration)
    return value, statistic_std(statistic, moments, covariance, duration=duration)
