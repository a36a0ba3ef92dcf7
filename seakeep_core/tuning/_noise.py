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
from ._statistic import check_statistic, evaluate

#: Moment orders whose estimates the noise model covers.
ORDERS = (0, 2, 4)


def _statistic(name: str) -> Callable[[float, float, float, float], float]:
    """g(m0, m2, m4, duration) for one of :data:`~seakeep_core.tuning.STATISTICS` (response units)."""
    check_statistic(name)
    return lambda m0, m2, m4, duration: float(evaluate(name, Statistics(m0, 0.0, m2, m4, duration=duration),
                                                         duration))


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
    """Standard deviation [u] of ``statistic`` (delta method) from moments with ``covariance``.

    ``statistic`` is a name of :data:`~seakeep_core.tuning.STATISTICS`; ``moments`` = (m0, m2, m4),
    ``covariance`` their 3 × 3 covariance (:func:`moment_covariance`), ``duration`` [s] the exposure of
    extreme statistics (``p90_max``). The gradient is a central difference
    with the relative step ``step`` on each moment (exact to O(step²)).
    """
    g = _statistic(statistic)
    moments = np.asarray(moments, dtype=float)
    covariance = np.asarray(covariance, dtype=float)
    if moments.shape != (3,) or not np.all(np.isfinite(moments)) or moments[0] <= 0:
        raise InputError(f"moments must be finite (m0, m2, m4) with m0 > 0, got {moments}")
    if covariance.shape != (3, 3) or not np.all(np.isfinite(covariance)):
        raise InputError(f"covariance must be a finite 3 × 3 matrix, got shape {covariance.shape}")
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
    value = _statistic(statistic)(*moments, duration)
    return value, statistic_std(statistic, moments, covariance, duration=duration)


def encounter_noise_integrals(transfer, sea_state, *, ship_heading: float, speed: float) -> tuple:
    """(m0, m2, m4) and the integrals ∫ ωe^(j+k) S_e(ωe)² dωe (3 × 3) of one response in one sea state.

    The response variance of each wave-frequency row of the sea state (all directions) comes from the
    moment kernel (one batched call, a sea state per row); the row's energy sits at the encounter
    frequency ωe_i = √(m2_i/m0_i) over the width |dωe/dω| Δω_i, with |dωe/dω| kept ≥ 0.2 where
    following seas fold the encounter axis (there S_e is singular). At zero speed in any sea, and in
    long-crested head to beam seas, this is the spectrum itself; in short-crested seas at speed it
    ignores the spread of ωe within a row (∫S_e² is overestimated, the noise conservative).
    """
    from ..statistics import moment_array
    from ..statistics._inputs import GridSeaState, sea_state_arrays

    omega, direction, variance, _ = sea_state_arrays(sea_state)
    if variance.shape[0] != 1:
        raise InputError("the noise model takes one sea state at a time, got a batch of "
                         f"{variance.shape[0]}")
    rows = np.flatnonzero(variance[0].sum(axis=1) > 0)
    width = np.gradient(omega)[rows] if omega.size > 1 else np.ones(1)
    batch = np.zeros((rows.size, omega.size, direction.size))
    batch[np.arange(rows.size), rows, :] = variance[0, rows, :]
    m = moment_array(transfer, GridSeaState(omega, direction, batch), ship_heading=ship_heading, speed=speed,
                     orders=ORDERS, energy_tolerance=1.0)[0]
    m = m.reshape(-1, len(ORDERS), rows.size)[0]  # (order, row)
    moments = m.sum(axis=1)
    active = m[0] > 0
    if not active.any():
        raise InputError("the response has no variance in this sea state; its statistics carry no information")
    m, width, w = m[:, active], width[active], omega[rows][active]
    we = np.sqrt(m[1] / m[0])
    slope = np.maximum(np.abs(np.gradient(we, w)) if we.size > 1 else np.ones(1), 0.2)
    density = m[0] ** 2 / (slope * width)  # Σ S_e² dωe per row
    orders = np.add.outer(ORDERS, ORDERS)
    integrals = np.sum(density[None, None, :] * we[None, None, :] ** orders[..., None], axis=-1)
    return moments, integrals


def measurement_noise(model, measurements) -> np.ndarray:
    """Standard deviation [SI] of each measurement's statistic from its record of ``duration`` (the model's).

    The model (e.g. at the prior means) gives each response's encounter spectrum in its sea state
    (:func:`encounter_noise_integrals`); the moments' covariance (2π/T)∫ωe^(j+k)S_e² dωe with T the
    measurement's ``duration`` goes through the statistic by the delta method (:func:`statistic_std`).
    One solve per linearisation sea state, as :func:`~seakeep_core.tuning.predict`.
    """
    from ._predict import check_measurements, measured_transfers

    measurements = check_measurements(model, measurements)
    out = np.empty(len(measurements))
    for i, m, transfer, speed in measured_transfers(model, measurements):
        try:
            moments, integrals = encounter_noise_integrals(transfer, m.sea_state, ship_heading=m.ship_heading,
                                                           speed=speed)
        except InputError as exc:
            raise InputError(f"measurement {i} ({m.name}): {exc}") from None
        covariance = 2.0 * np.pi * integrals / m.duration
        out[i] = statistic_std(m.statistic, moments, covariance, duration=m.duration)
    return out
