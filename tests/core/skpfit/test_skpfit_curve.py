"""SKP curve fitting (seed 001 Appendix 1, Table 6.1, eq. 7.1): the stated forms, a known RAO, bad input."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from seakeep_core import short_term, spectrum
from seakeep_core.errors import InputError
from seakeep_core.skpfit import fit_skp, fit_skp_curve, skp_transfer, table_end_values, wave_frequencies
from seakeep_core.skpfit._frequency import encounter
from seakeep_core.waves import SeaState

L, G = 120.0, 9.81
SCALE = np.sqrt(L / G)


def heave_rao(omega_e, wn=0.9, zeta=0.4):
    """|z/A| of a 1-DOF oscillator driven by the wave elevation: 1 at low, → 0 at high frequency."""
    r = omega_e / wn
    return 1.0 / np.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2)


def _points(n=20, imax=9, seed=0):
    rng = np.random.default_rng(seed)
    x = np.sort(rng.uniform(0.2, 6.0, n - 2))
    x = np.concatenate([[0.1], x, [8.0]])
    y = np.exp(-((x - x[imax - 1]) ** 2)) + 0.05 * rng.standard_normal(n)
    y[0], y[-1] = 0.3, 0.0
    y[imax - 1] = 2.0
    return x, y


def test_sections_follow_appendix_1():
    """Seed 001 App. 1: n1 = ⌊2/3 i_max⌋ (≥ 5); i3 with ≥ 40 % of the points in i3…N; the quintic over
    n1−1 … i3+2; matching zones at least 20 % of the flanks x(i_max) − x1 and xN − x(i_max) (exact)."""
    x, y = _points(n=20, imax=9)
    c = fit_skp_curve(x, y)
    assert (c.imax, c.n1, c.i3) == (9, 6, 13)
    (a1, b1), (a2, b2) = c.zones
    assert b1 - a1 == pytest.approx(max(0.2 * (x[8] - x[0]), x[5] - x[4]))
    assert b2 - a2 >= 0.2 * (x[-1] - x[8]) - 1e-12 or b2 == x[-1]
    x2, y2 = _points(n=20, imax=4)
    assert fit_skp_curve(x2, y2).n1 == 5  # at least the first five points


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(11, 40))
def test_end_conditions_and_continuity(seed, n):
    """Invariants of the stated forms: value and zero slope at both ends (the end cubics), end values held
    outside [x1, xN], negative values clipped to 0, and a continuous curve (linear matching), for any points."""
    x, y = _points(n=n, imax=max(2, int(0.3 * n)), seed=seed)
    c = fit_skp_curve(x, y)
    h = 1e-6
    assert c.raw(x[0]) == pytest.approx(y[0]) and c.raw(x[-1]) == pytest.approx(y[-1], abs=1e-12)
    assert abs(c.raw(x[0] + h) - y[0]) / h < 1e-3 and abs(c.raw(x[-1] - h) - y[-1]) / h < 1e-3
    assert c.raw(x[0] - 1.0) == y[0] and c.raw(x[-1] + 1.0) == y[-1]
    grid = np.linspace(x[0], x[-1], 20001)
    assert np.all(c(grid) >= 0)
    steps = np.abs(np.diff(c.raw(grid)))
    slope = np.max(np.abs(np.gradient(c.raw(grid), grid)))
    assert np.max(steps) <= 2 * slope * (grid[1] - grid[0]) + 1e-9


def test_goodness_of_fit_is_eq_7_1():
    """σ = (Σ (y_i − y_ci)²/N)^½ over the input points (seed 001 eq. 7.1), recomputed by hand (1e-14)."""
    x, y = _points()
    c = fit_skp_curve(x, y)
    assert c.goodness_of_fit == pytest.approx(np.sqrt(np.sum((y - c.raw(x)) ** 2) / x.size), rel=1e-14)


def test_known_rao_is_reproduced_and_usable_by_short_term():
    """Synthetic points (18, head seas at 5 m/s, against ωe) from a 1-DOF heave RAO with peak 1.25 (ζ = 0.4),
    Table 6.1 end values (1 at x = 0.35, 0 at x = 14): fit within 0.05 everywhere in the measured range, σ < 0.02,
    and the RMS heave in a JONSWAP sea from the fitted amplitude transfer within 1.5 % of the exact RAO's."""
    speed, beta = 5.0, np.pi
    we = np.linspace(0.15, 2.6, 18)
    fit = fit_skp(we, heave_rao(we), form="heave", length=L, heading=beta, speed=speed, end_x=(0.1 * SCALE,
                                                                                                4.0 * SCALE))
    assert fit.goodness_of_fit < 0.02
    fine = np.linspace(we[0], we[-1], 500)
    assert np.max(np.abs(fit.curve(fine * SCALE) - heave_rao(fine))) < 0.05
    omega = np.linspace(0.05, 4.0, 400)
    tr = skp_transfer([fit], omega, label="heave")
    assert tr.dtype.kind == "f" and tr.attrs["units"] == "m"
    exact = tr.copy(data=heave_rao(np.abs(encounter(omega, beta, speed)))[:, None, None])
    sea = SeaState.from_components([(spectrum("jonswap", hs=3.0, tp=9.0), 0.0, None)])
    a = short_term(tr, sea, ship_heading=np.pi, speed=speed)
    b = short_term(exact, sea, ship_heading=np.pi, speed=speed)
    assert a.rms == pytest.approx(b.rms, rel=0.015)


def test_table_6_1_end_values():
    """Seed 001 Table 6.1: heave 1 → 0, pitch |cos μ| → 0, roll |sin μ| → 0, accelerations 1 → 0 (exact)."""
    beta = np.deg2rad(150.0)
    assert table_end_values("heave", beta) == (1.0, 0.0)
    assert table_end_values("pitch", beta) == pytest.approx((abs(np.cos(beta)), 0.0))
    assert table_end_values("roll", beta) == pytest.approx((0.5, 0.0))
    assert table_end_values("acceleration", beta) == (1.0, 0.0)


def test_pitch_form_scales_by_wave_number():
    """Pitch is fitted as θ/(kA) (Table 6.1) with k = ω²/g of the wave frequency (deep water, ω the one root in
    head seas): the stored points are amplitude/k and the transfer is the curve × k (both to 1e-12)."""
    beta, speed = np.pi, 4.0
    we = np.linspace(0.2, 2.4, 20)
    omega = wave_frequencies(we, beta, speed)[:, 0]
    k = omega**2 / G
    theta_over_ka = heave_rao(we, wn=0.8, zeta=0.45)
    fit = fit_skp(we, theta_over_ka * k, form="pitch", length=L, heading=beta, speed=speed,
                  end_x=(0.05 * SCALE, 4.0 * SCALE))
    np.testing.assert_allclose(fit.curve.y[1:-1], theta_over_ka, rtol=1e-12)
    np.testing.assert_allclose(fit.amplitude(omega), fit.curve(we * SCALE) * k, rtol=1e-12)


@settings(max_examples=60, deadline=None)
@given(omega=st.floats(0.05, 4.0), speed=st.one_of(st.just(0.0), st.floats(0.01, 12.0)),
       heading_deg=st.floats(0.0, 180.0))
def test_encounter_inversion_roots(omega, speed, heading_deg):
    """Every root of wave_frequencies maps back to the same |ωe| (deep water), the true ω is among them, there is
    one root outside following seas and one or three in following seas (DESIGN.md §2: up to 3 ω per ωe).
    Speeds are 0 or ≥ 0.01 m/s: at a creeping speed (6e-8 m/s) the following-sea roots lie near g/(U cos β)
    ~ 1e8 rad/s, where ωe = ω − ω²U cos β/g cancels to ~1e-7 relative in floating point (rtol 1e-7)."""
    beta = np.deg2rad(heading_deg)
    we = abs(encounter(omega, beta, speed))
    roots = wave_frequencies(we, beta, speed)
    found = roots[np.isfinite(roots)]
    assert np.any(np.isclose(found, omega, rtol=1e-7, atol=1e-9))
    np.testing.assert_allclose(np.abs(encounter(found, beta, speed)), we, rtol=1e-7, atol=1e-9)
    assert found.size in ((1, 3) if speed * np.cos(beta) > 1e-9 else (1,))


def test_following_seas_need_a_branch_for_pitch():
    """Following seas with encounter-frequency input: the pitch form needs k(ω), ambiguous → InputError naming
    ``branch``; with branch='low' or wave-frequency input the fit works."""
    beta, speed = np.deg2rad(20.0), 6.0
    omega = np.linspace(0.2, 0.75, 16)  # below g/(2U cos β) = 0.87 rad/s: the 'low' branch
    we = encounter(omega, beta, speed)
    amp = 0.6 * omega**2 / G * heave_rao(we, wn=0.4, zeta=0.5)
    with pytest.raises(InputError, match="branch"):
        fit_skp(we, amp, form="pitch", length=L, heading=beta, speed=speed)
    a = fit_skp(we, amp, form="pitch", length=L, heading=beta, speed=speed, branch="low")
    b = fit_skp(omega, amp, form="pitch", length=L, heading=beta, speed=speed, frequency_kind="wave")
    np.testing.assert_allclose(a.curve.y, b.curve.y, rtol=1e-9)


def test_bad_input():
    """Too few points, non-increasing x, the peak in the third section, unknown forms → InputError."""
    x, y = _points(n=11)
    with pytest.raises(InputError, match="at least 11"):
        fit_skp_curve(x[:10], y[:10])
    with pytest.raises(InputError, match="strictly increasing"):
        fit_skp_curve(x[::-1], y)
    y_late = y.copy()
    y_late[8] = 10.0
    with pytest.raises(InputError, match="third section"):
        fit_skp_curve(x, y_late)
    with pytest.raises(InputError, match="unknown SKP form"):
        fit_skp(x, y, form="heaving", length=L, heading=np.pi)
    with pytest.raises(InputError, match="end_x"):
        fit_skp(np.linspace(0.2, 2, 12), np.ones(12), form="heave", length=L, heading=np.pi, end_x=(5.0, 6.0))


def test_transfer_feeds_criteria_and_limiting_hs():
    """The amplitude transfer goes through unit_hs_moments and limiting_hs like any response: an RMS criterion's
    limiting Hs is allowable / RMS-per-unit-Hs (linear scaling in Hs, exact to 1e-12) and the units are checked."""
    from seakeep_core.criteria import Rms, limiting_hs, unit_hs_moments

    we = np.linspace(0.15, 2.6, 18)
    fits = [fit_skp(we, heave_rao(we), form="heave", length=L, heading=beta, speed=4.0,
                    end_x=(0.1 * SCALE, 4.0 * SCALE)) for beta in (np.pi / 2, np.pi)]
    tr = skp_transfer(fits, np.linspace(0.05, 4.0, 300), label="heave")
    periods = np.array([6.0, 8.0, 10.0, 12.0])
    moments = unit_hs_moments(tr, periods, ship_heading=np.pi, speed=4.0)
    crit = Rms(response="heave", allowable=0.5, response_units="m")
    out = limiting_hs([crit], moments, steepness=None)
    rms_unit = np.sqrt(moments.sel(order=0, response="heave").values.ravel())
    np.testing.assert_allclose(out["limiting_hs"].values.ravel(), 0.5 / rms_unit, rtol=1e-12)
