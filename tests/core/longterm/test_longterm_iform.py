"""Joint Hs–Tz model fit (DNV-RP-C205 form), IFORM contours and the contour extreme."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.special import ndtr, ndtri

from seakeep_core.criteria import ScatterDiagram
from seakeep_core.errors import InputError
from seakeep_core.longterm import YEAR, JointHsPeriod, fit_joint_hs_period, iform_extreme, long_term

#: synthetic truth of the size DNV-RP-C205 App. C reports for the North Atlantic (used only as a plausible model)
TRUTH = JointHsPeriod(alpha=3.041, beta=1.484, gamma=0.661, a=(0.70, 1.27, 0.131), b=(0.1334, 0.0264, -0.1906))


def _discretise(model: JointHsPeriod, dh=0.25, dt=0.25) -> ScatterDiagram:
    """Cell probabilities of the model: exact Hs-class probability × conditional log-normal at the class centre."""
    hs_edges = np.arange(0.0, 20.0 + dh, dh)
    t_edges = np.arange(1.0, 20.0 + dt, dt)
    p_h = np.diff(model.hs_cdf(hs_edges))
    h = 0.5 * (hs_edges[1:] + hs_edges[:-1])
    z = (np.log(t_edges)[None, :] - model.log_period_mean(h)[:, None]) / model.log_period_std(h)[:, None]
    cond = np.diff(ndtr(z), axis=1)
    return ScatterDiagram.from_array(p_h[:, None] * cond, hs_edges, t_edges, period_kind="tz", normalise=True,
                                     name="synthetic")


def test_fit_recovers_the_generating_model():
    """A fine scatter diagram (0.25 m × 0.25 s) generated from a known model: the binned-MLE Weibull and the
    conditional moments recover it (Weibull quantiles to 1 %, μ(h) to 0.01, σ(h) to 0.01 over 1-12 m)."""
    fit = fit_joint_hs_period(_discretise(TRUTH))
    p = np.array([0.5, 0.9, 0.99, 0.9999])
    np.testing.assert_allclose(fit.hs_ppf(p), TRUTH.hs_ppf(p), rtol=1e-2)
    h = np.linspace(1.0, 12.0, 12)
    np.testing.assert_allclose(fit.log_period_mean(h), TRUTH.log_period_mean(h), atol=1e-2)
    np.testing.assert_allclose(fit.log_period_std(h), TRUTH.log_period_std(h), atol=1e-2)


def test_iacs_fit_reproduces_the_marginal():
    """IACS Rec. 34 North Atlantic: the fitted Weibull CDF matches the tabulated Hs marginal at the class edges
    within 0.02 (a 3-parameter Weibull is the DNV-RP-C205 model of that table)."""
    area = ScatterDiagram.builtin("iacs-rec34-north-atlantic")
    fit = fit_joint_hs_period(area)
    tabulated = np.cumsum(area.probability.sum(axis=1)) / area.total
    assert np.max(np.abs(fit.hs_cdf(area.hs_edges[1:]) - tabulated)) < 0.02


def test_contour_lies_on_the_reliability_circle():
    """Rosenblatt transform of every contour point is at radius β = Φ⁻¹(1 − 1/N), N 3-h sea states in 100 years
    (Winterstein et al. 1993), to 1e-9."""
    hs, tz = TRUTH.contour(100.0, n_points=36)
    u1 = ndtri(TRUTH.hs_cdf(hs))
    u2 = (np.log(tz) - TRUTH.log_period_mean(hs)) / TRUTH.log_period_std(hs)
    radius = ndtri(1 - 10800.0 / (100 * YEAR))
    np.testing.assert_allclose(np.hypot(u1, u2), radius, rtol=1e-9)


def test_iform_extreme_closed_form(moments_factory):
    """A response whose unit-Hs moments do not depend on Tz is largest at the contour's top Hs,
    F⁻¹(Φ(β)), and equals √(−2 m0 ln(1 − p^{1/N})) there, N = 3 h / Tz_response (closed form, to 1e-9)."""
    periods = np.linspace(1.0, 30.0, 30)
    m0, omega0 = 0.04, 0.9
    mom = moments_factory(m0, m0 * omega0**2, periods=periods)
    out = iform_extreme(mom, TRUTH, years=50.0, p=0.9, n_points=72)
    radius = ndtri(1 - 10800.0 / (50 * YEAR))
    hs_top = float(TRUTH.hs_ppf(ndtr(radius)))
    assert float(out["design_hs"].values.ravel()[0]) == pytest.approx(hs_top, rel=1e-9)
    n = 10800.0 * omega0 / (2 * np.pi)
    expected = np.sqrt(-2 * m0 * hs_top**2 * np.log(1 - 0.9 ** (1 / n)))
    assert float(out["extreme"].values.ravel()[0]) == pytest.approx(expected, rel=1e-9)


def test_iform_is_close_to_the_full_long_term(moments_factory):
    """Second method: on a scatter diagram generated from the model, the IFORM 25-year value (p = 0.9) lies
    within 6 % of the full long-term integration's (measured +3.4 %; p = 0.5 gives -8 %), as DNV-RP-C205 §3.7.3
    expects of IFORM with a 85-95 % fractile."""
    periods = np.linspace(1.0, 20.0, 77)
    m0 = 0.02 * periods**1.5
    mom = moments_factory(m0[None, :, None, None], (m0 * (2 * np.pi / periods) ** 2)[None, :, None, None],
                          periods=periods)
    area = _discretise(TRUTH, dh=0.5, dt=0.5)
    full = float(long_term(mom, area).extreme(25.0).values.ravel()[0])
    contour = float(iform_extreme(mom, fit_joint_hs_period(area), years=25.0, p=0.9)["extreme"].values.ravel()[0])
    assert abs(contour / full - 1) < 0.06


def test_bad_input(moments_factory):
    """Non-positive return periods, bad fractiles, too sparse scatter diagrams, periods off the grid → InputError."""
    mom = moments_factory(0.04, 0.03, periods=np.linspace(2.0, 30.0, 15))
    with pytest.raises(InputError, match="years"):
        iform_extreme(mom, TRUTH, years=0.0)
    with pytest.raises(InputError, match="fractile"):
        iform_extreme(mom, TRUTH, years=10.0, p=1.0)
    with pytest.raises(InputError, match="outside the moments' period grid"):
        iform_extreme(moments_factory(0.04, 0.03, periods=[8.0, 9.0]), TRUTH, years=10.0)
    sparse = ScatterDiagram.from_array([[0.5, 0.5]], [0.0, 1.0], [5.0, 6.0, 7.0])
    with pytest.raises(InputError, match="at least 4"):
        fit_joint_hs_period(sparse)
    with pytest.raises(InputError, match="alpha"):
        JointHsPeriod(alpha=-1.0, beta=1.0, gamma=0.0, a=(0, 0, 0), b=(0, 0, 0))
