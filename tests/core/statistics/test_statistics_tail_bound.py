"""The response-variance bound for wave energy outside the transfer's frequencies (docs/statistics.md).

Source: analytic transfers known for every ω. The "true" missed variance is the moment of the transfer
extended to 12 rad/s minus the moment of the same transfer cut at ω_max = 3 rad/s (same kernel, same sea
state), so the check is a second computation. A transfer decaying as ω⁻² beyond the edge is bounded by
|H(ω_max)|² × the wave variance there: the bound is ≥ the true missed fraction and, for an ω⁻⁵ spectral tail,
at most ~2× it (∫ω⁻⁹ vs 3⁻⁴∫ω⁻⁵ → 2; tolerance 2.2×). A transfer tending to 1 (relative motion) keeps
the warning; one still rising at the edge is bounded by its peak (conservative).
"""

from __future__ import annotations

import re
import warnings

import numpy as np
import pytest
import xarray as xr

import seakeep_core as sk

HEADINGS = np.deg2rad([0.0, 90.0, 180.0, 270.0])


def _transfer(omega, values, label="r"):
    data = np.repeat(np.asarray(values, complex)[:, None], HEADINGS.size, axis=1)
    return xr.DataArray(data, dims=("omega", "heading"), coords={"omega": omega, "heading": HEADINGS},
                        attrs={"units": "m", "label": label})


def _heave(omega):
    r = omega / 0.9
    return 1.0 / np.sqrt((1 - r**2) ** 2 + (0.4 * r) ** 2)


SEA = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=2.5, tp=5.0), 0.0, None)])


def _m0(transfer):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        return float(sk.response_moments(transfer, SEA, ship_heading=0.0, orders=(0,)).squeeze())


def _warned(transfer, tolerance):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        sk.response_moments(transfer, SEA, ship_heading=0.0, orders=(0, 2), energy_tolerance=tolerance)
    return [str(w.message) for w in caught if issubclass(w.category, sk.SeakeepWarning)]


def test_bound_holds_and_is_within_two_of_the_true_missed_variance():
    """Decaying transfer cut at 3 rad/s: 'up to X %' ≥ the true missed fraction and ≤ 2.2× it."""
    cut, full = np.linspace(0.1, 3.0, 300), np.linspace(0.1, 12.0, 1200)
    m_cut, m_full = _m0(_transfer(cut, _heave(cut))), _m0(_transfer(full, _heave(full)))
    true = (m_full - m_cut) / m_full
    messages = _warned(_transfer(cut, _heave(cut)), tolerance=1e-9)
    shown = float(re.search(r"up to ([0-9.e+-]+) %", messages[0]).group(1)) / 100
    assert true <= shown * 1.0005  # the message rounds to 3 digits
    assert shown <= 2.2 * true


def test_no_warning_when_the_response_misses_little_although_the_waves_do():
    """The sea holds > 0.1 % of its wave variance above 3 rad/s, but the decaying response misses < 0.1 %."""
    cut = np.linspace(0.1, 3.0, 300)
    omega, _, variance, _ = sk.statistics._inputs.sea_state_arrays(SEA)
    wave_fraction = variance[:, omega > 3.0].sum() / variance.sum()
    assert wave_fraction > 1e-3
    assert _warned(_transfer(cut, _heave(cut)), tolerance=1e-3) == []


def test_a_transfer_tending_to_one_keeps_the_warning():
    """|H| → 1 beyond the grid (relative motion): the missed fraction is about the wave fraction; it warns."""
    cut = np.linspace(0.1, 3.0, 300)
    messages = _warned(_transfer(cut, 1.0 + 0.5 * np.exp(-cut), label="rel"), tolerance=1e-3)
    assert len(messages) == 1 and "'rel'" in messages[0]


@pytest.mark.parametrize("rise", [0.5, 2.0])
def test_a_transfer_rising_at_the_edge_is_bounded_by_its_peak(rise):
    """|H| rising at ω_max (an acceleration-like ω² growth): the bound uses the peak |H|², so the warning
    reports at least (peak²·wave variance outside)/(m0 + that)."""
    cut = np.linspace(0.1, 3.0, 300)
    values = 0.01 + rise * (cut / 3.0) ** 2
    messages = _warned(_transfer(cut, values), tolerance=1e-6)
    omega, _, variance, _ = sk.statistics._inputs.sea_state_arrays(SEA)
    outside = variance[:, omega > 3.0].sum()
    m0 = _m0(_transfer(cut, values))
    expected = values.max() ** 2 * outside / (m0 + values.max() ** 2 * outside)
    shown = float(re.search(r"up to ([0-9.e+-]+) %", messages[0]).group(1)) / 100
    assert shown == pytest.approx(expected, rel=2e-3)
