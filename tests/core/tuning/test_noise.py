"""Noise model of a statistic from a finite record: Monte Carlo simulation of a Gaussian process.

Source of the formula: Isserlis' theorem + Parseval (Bendat & Piersol, Random Data, 4th ed., §8.2.2);
checked here against brute force, independent of the derivation.
"""

from __future__ import annotations

import numpy as np
import pytest

from seakeep_core.errors import InputError
from seakeep_core.tuning._noise import moment_covariance, record_noise, spectral_moments, statistic_std

RECORD = 1200.0      # s, one record (20 min)
DT = 0.25            # s
PERIODS = 8          # records per simulated realisation (one long periodic process cut in windows)


def _oscillator_spectrum(omega):
    """Roll-like response: JONSWAP-shaped wave spectrum (Tp 9 s) through a 1-DOF oscillator (ωn 0.6, ζ 0.08)."""
    wp = 2 * np.pi / 9.0
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        waves = np.where(omega > 0, 5 / 16 * 4.0**2 * wp**4 / omega**5 * np.exp(-1.25 * (wp / omega) ** 4), 0.0)
    h2 = 1.0 / ((1 - (omega / 0.6) ** 2) ** 2 + (2 * 0.08 * omega / 0.6) ** 2)
    return np.nan_to_num(waves) * h2 * 1e-2


def _simulate(n_realisations: int, seed: int):
    """Records of x, ẋ, ẍ (mean squares) cut from periodic Gaussian processes with random complex amplitudes."""
    rng = np.random.default_rng(seed)
    n = int(PERIODS * RECORD / DT)
    omega = 2 * np.pi * np.fft.rfftfreq(n, DT)
    d_omega = omega[1]
    spectrum = _oscillator_spectrum(omega)
    per_record = int(RECORD / DT)
    out = []
    for _ in range(n_realisations):
        # x(t) = Re Σ c_k e^{iω_k t}, E|c_k|² = 2 S_k Δω → E x² = Σ S_k Δω (Gaussian: c_k complex normal)
        c = (rng.standard_normal(omega.size) + 1j * rng.standard_normal(omega.size)) * np.sqrt(spectrum * d_omega)
        series = [np.fft.irfft(c * (1j * omega) ** k, n) * (n / 2) for k in (0, 1, 2)]  # irfft: 2 Re Σ/n
        windows = [s[: PERIODS * per_record].reshape(PERIODS, per_record) for s in series]
        out.append(np.stack([np.mean(w**2, axis=1) for w in windows], axis=1))
    return omega, spectrum, np.concatenate(out)


@pytest.fixture(scope="module")
def simulated():
    return _simulate(250, seed=20261221)


def test_moment_covariance_matches_monte_carlo(simulated):
    """Cov(m̂0, m̂2, m̂4) = (2π/T)∫ω^(j+k)S² dω against 2000 simulated 20-min records.

    Tolerance: 10 % on variances and on the covariance/variance products (sampling error of a variance
    from 2000 records is ≈ √(2/2000) = 3 %), 3 % on the means (unbiased moment estimates).
    """
    omega, spectrum, moments = simulated
    predicted = moment_covariance(omega, spectrum, RECORD)
    measured = np.cov(moments, rowvar=False)
    np.testing.assert_allclose(moments.mean(axis=0), spectral_moments(omega, spectrum), rtol=0.03)
    np.testing.assert_allclose(np.diag(measured), np.diag(predicted), rtol=0.10)
    corr_predicted = predicted / np.sqrt(np.outer(np.diag(predicted), np.diag(predicted)))
    corr_measured = measured / np.sqrt(np.outer(np.diag(measured), np.diag(measured)))
    np.testing.assert_allclose(corr_measured, corr_predicted, atol=0.05)


@pytest.mark.parametrize("statistic", ["rms", "significant", "p90_max"])
def test_statistic_std_matches_monte_carlo(simulated, statistic):
    """Delta-method std of RMS, significant amplitude and P90 3-h maximum vs the spread over 2000 records (10 %)."""
    from seakeep_core.tuning._noise import _statistic

    omega, spectrum, moments = simulated
    value, std = record_noise(omega, spectrum, statistic, RECORD, duration=10800.0)
    sample = np.array([_statistic(statistic)(*m, 10800.0) for m in moments])
    assert sample.mean() == pytest.approx(value, rel=0.02)
    assert sample.std(ddof=1) == pytest.approx(std, rel=0.10)


def test_band_limited_white_noise_closed_form():
    """Ideal band-limited white noise of bandwidth B [Hz]: Var(m̂0)/m0² = 1/(B T) (Bendat & Piersol eq. 8.52), 1e-6."""
    omega = np.linspace(1.0, 1.0 + 2 * np.pi * 0.05, 2001)  # B = 0.05 Hz
    spectrum = np.full_like(omega, 3.0)
    m0 = spectral_moments(omega, spectrum)[0]
    variance = moment_covariance(omega, spectrum, 600.0)[0, 0]
    assert variance / m0**2 == pytest.approx(1 / (0.05 * 600.0), rel=1e-6)
    # RMS: relative error half that of the mean square (delta method, B & P: 1/(2√(BT)))
    _, std = record_noise(omega, spectrum, "rms", 600.0)
    assert std / np.sqrt(m0) == pytest.approx(0.5 / np.sqrt(0.05 * 600.0), rel=1e-6)


def test_bad_input_is_named():
    """Unknown statistic, non-positive record, mismatched arrays → InputError naming the argument."""
    omega = np.linspace(0.1, 2, 50)
    with pytest.raises(InputError, match="unknown statistic 'p50'"):
        record_noise(omega, np.ones(50), "p50", 600.0)
    with pytest.raises(InputError, match="record_duration"):
        moment_covariance(omega, np.ones(50), 0.0)
    with pytest.raises(InputError, match="same length"):
        spectral_moments(omega, np.ones(49))
    with pytest.raises(InputError, match="m0 > 0"):
        statistic_std("rms", [0.0, 1.0, 1.0], np.eye(3))
