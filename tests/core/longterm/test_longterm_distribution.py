"""Full long-term integration: closed forms, brute-force Monte Carlo, weights and bad input."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import k1

from seakeep_core.criteria import ScatterDiagram
from seakeep_core.errors import InputError
from seakeep_core.longterm import YEAR, long_term
from seakeep_core.statistics._distributions import rice_survival

OMEGA0 = 0.8  # response zero-crossing frequency [rad/s] in the synthetic moments (Tz = 2π/0.8 s)


def _one_column(hs_edges, probability, period=8.0):
    return ScatterDiagram.from_array(np.asarray(probability)[:, None], hs_edges, [period - 0.5, period + 0.5],
                                     period_kind="tz", name="one column")


def test_single_cell_is_rayleigh_with_closed_form_extreme(moments_factory):
    """One sea state: Q(x) = exp(−x²/(2m0)) and x_n = √(2 m0 ln(T/Tz)) exactly (Rayleigh; to 1e-9)."""
    c2 = 0.3**2
    scatter = _one_column([3.0, 5.0], [1.0])  # Hs = 4 m
    mom = moments_factory(c2, c2 * OMEGA0**2, periods=[7.0, 9.0])
    dist = long_term(mom, scatter)
    m0 = c2 * 16.0
    x = np.array([0.5, 2.0, 4.0])
    q = dist.exceedance_probability(x).values.ravel()
    np.testing.assert_allclose(q, np.exp(-x**2 / (2 * m0)), rtol=1e-12)
    tz = 2 * np.pi / OMEGA0
    for years in (1.0, 25.0):
        expected = np.sqrt(2 * m0 * np.log(years * YEAR / tz))
        assert float(dist.extreme(years).values.ravel()[0]) == pytest.approx(expected, rel=1e-9)


def test_rice_single_cell_matches_cartwright_longuet_higgins(moments_factory):
    """Rice method, one sea state: Q = CLH survival with ε from m0, m2, m4; rate 1/Tc (to 1e-12)."""
    m0, m2, m4 = 1.0, 0.64, 0.64**2 / 0.75  # ε² = 1 − m2²/(m0 m4) = 0.25
    scatter = _one_column([0.5, 1.5], [1.0])  # Hs = 1 m
    dist = long_term(moments_factory(m0, m2, m4, periods=[7.0, 9.0]), scatter, method="rice")
    x = np.array([-0.5, 1.0, 3.0])
    np.testing.assert_allclose(dist.exceedance_probability(x).values.ravel() * float(dist.cycle_rate.values.ravel()[0]),
                               rice_survival(x, 0.5) * np.sqrt(m4 / m2) / (2 * np.pi), rtol=1e-12)


def test_rayleigh_hs_closed_form(moments_factory):
    """Rayleigh-distributed Hs (Weibull shape 2, scale α) and Rayleigh maxima with σ = c·Hs, constant Tz:
    Q(x) = 2√(aλ) K1(2√(aλ)), a = x²/(2c²), λ = 1/α² (∫ e^{−a/v} λe^{−λv} dv, Gradshteyn 3.471.9).
    The scatter diagram bins Hs in 0.01 m classes (midpoint rule): agreement to 2e-4 relative down to Q = 1e-8,
    and the 1e-8 level to 5e-4."""
    alpha, c = 2.5, 0.2
    edges = np.arange(0.0, 10 * alpha, 0.01)
    cdf = -np.expm1(-(edges / alpha) ** 2)
    scatter = _one_column(edges, np.diff(cdf) / cdf[-1])
    dist = long_term(moments_factory(c**2, c**2 * OMEGA0**2, periods=[7.0, 9.0]), scatter)

    def closed(x):
        z = 2 * np.sqrt(x**2 / (2 * c**2) / alpha**2)
        return z * k1(z)

    x = np.linspace(0.2, 8.0, 14)
    q = dist.exceedance_probability(x).values.ravel()
    assert closed(x[-1]) < 1e-8
    np.testing.assert_allclose(q, closed(x), rtol=2e-4)
    tz = 2 * np.pi / OMEGA0
    x8 = brentq(lambda v: np.log(closed(v)) - np.log(1e-8), 0.5, 10.0)
    # an exposure holding 1e8 cycles: the level with one expected exceedance has Q = 1e-8
    assert float(dist.extreme(1e8 * tz / YEAR).values.ravel()[0]) == pytest.approx(x8, rel=5e-4)


def _monte_carlo_case(moments_factory):
    periods = np.array([5.0, 8.0, 11.0])
    p = np.array([[0.30, 0.15, 0.02], [0.10, 0.20, 0.08], [0.00, 0.05, 0.10]])
    scatter = ScatterDiagram.from_array(p, [0.0, 2.0, 4.0, 6.0], [3.5, 6.5, 9.5, 12.5], period_kind="tz", name="mc")
    m0 = (0.05 * periods)[None, :, None, None]           # unit-Hs variance grows with period
    m2 = m0 * (2 * np.pi / (0.9 * periods))[None, :, None, None] ** 2   # response Tz = 0.9 T
    m4 = m2**2 / m0 / (1 - 0.4**2)                       # ε = 0.4
    return scatter, moments_factory(m0, m2, m4, periods=periods)


@pytest.mark.parametrize("method", ["rayleigh", "rice"])
def test_monte_carlo_of_sea_states_and_maxima(moments_factory, method):
    """Brute force: draw 3-h sea states from the scatter diagram, N = 10 800 s·rate maxima in each (Rayleigh
    amplitudes, or CLH maxima ε ξ + √(1−ε²) R, Cartwright & Longuet-Higgins 1956), count exceedances.
    Per-cycle probabilities at Q ≈ 1e-2…1e-4 within 4 binomial standard errors; the level with one expected
    exceedance per 1/200 of the simulated time is exceeded 200 ± 4√200 times."""
    rng = np.random.default_rng(7)
    scatter, mom = _monte_carlo_case(moments_factory)
    dist = long_term(mom, scatter, method=method)
    p = scatter.probability.ravel()
    cells = rng.choice(p.size, size=3000, p=p / p.sum())
    hs = scatter.hs_centres[cells // 3]
    t = scatter.period_centres[cells % 3]
    m0 = hs**2 * 0.05 * t
    m2 = m0 * (2 * np.pi / (0.9 * t)) ** 2
    if method == "rayleigh":
        rate = np.sqrt(m2 / m0) / (2 * np.pi)
    else:
        rate = np.sqrt(m2 / m0 / (1 - 0.16)) / (2 * np.pi)
    n = np.round(10800.0 * rate).astype(int)
    sigma = np.repeat(np.sqrt(m0), n)
    r = np.sqrt(-2 * np.log(rng.uniform(size=sigma.size)))
    maxima = sigma * (r if method == "rayleigh" else 0.4 * rng.standard_normal(sigma.size) + np.sqrt(0.84) * r)
    levels = np.quantile(maxima, [0.99, 0.999, 0.9999])
    q = dist.exceedance_probability(levels).values.ravel()
    observed = np.array([(maxima > x).mean() for x in levels])
    se = np.sqrt(q * (1 - q) / maxima.size)
    assert np.all(np.abs(observed - q) < 4 * se)
    simulated = 3000 * 10800.0 / YEAR
    x200 = float(dist.extreme(simulated / 200).values.ravel()[0])
    count = int((maxima > x200).sum())
    assert abs(count - 200) < 4 * np.sqrt(200)


def test_heading_and_speed_weights_combine_rates(moments_factory):
    """Mission profile: ν(x) = Σ_u p(u) Σ_h p(h|u) ν_hu(x) (time-weighted rates; consistent with
    operability's weights); checked against the per-heading/speed distribution to 1e-12."""
    scatter, _ = _monte_carlo_case(moments_factory)
    periods = np.array([5.0, 8.0, 11.0])
    m0 = np.array([1.0, 2.0])[None, None, :, None] * np.array([1.0, 1.5])[None, None, None, :] * periods[None, :, None,
                                                                                                          None]
    mom = moments_factory(0.01 * m0, 0.01 * m0 * 0.5, periods=periods, headings=[np.pi, np.pi / 2], speeds=[0.0, 5.0])
    per = long_term(mom, scatter)
    hw, sw = np.array([[0.25, 0.75], [0.6, 0.4]]), np.array([0.3, 0.7])
    mission = long_term(mom, scatter, heading_weights=hw, speed_weights=sw)
    assert mission.extreme(10.0).dims == ("response",)
    x = np.array([0.5, 1.5])
    rates = per.exceedance_rate(x).values[0]  # (heading, speed, level)
    expected = np.einsum("uh,u,hul->l", hw, sw, rates)
    np.testing.assert_allclose(mission.exceedance_rate(x).values[0], expected, rtol=1e-12)
    only_heading = long_term(mom, scatter, heading_weights=hw)
    assert only_heading.extreme(1.0).dims == ("response", "speed")


def test_bad_input_is_named(moments_factory):
    """Bad exposures, methods, period kinds, weights and period ranges raise InputError naming the value."""
    scatter, mom = _monte_carlo_case(moments_factory)
    dist = long_term(mom, scatter)
    for years in (0.0, -1.0, np.nan):
        with pytest.raises(InputError, match="years"):
            dist.extreme(years)
    with pytest.raises(InputError, match="method"):
        long_term(mom, scatter, method="gumbel")
    with pytest.raises(InputError, match="period_kind='tz'"):
        long_term(mom.assign_attrs(period_kind="tp"), scatter)
    with pytest.raises(InputError, match="outside the moments' period grid"):
        long_term(mom.isel(period=[0, 1]), scatter)
    with pytest.raises(InputError, match="sum to 1"):
        long_term(mom, scatter, heading_weights=[0.5])
    with pytest.raises(InputError, match="order"):
        long_term(mom.sel(order=[0, 2]), scatter, method="rice")
    with pytest.raises(InputError, match="fewer than one"):
        dist.extreme(1e-9)


def test_unexcited_response_has_zero_extreme(moments_factory):
    """A response the sea does not excite (m0 = 0, e.g. roll in head seas) has n-year value 0 and zero cycle
    rate, next to an excited one that keeps its closed form (exact)."""
    scatter = _one_column([3.0, 5.0], [1.0])
    m0 = np.array([0.0, 0.09])[:, None, None, None]
    dist = long_term(moments_factory(m0, m0 * OMEGA0**2, periods=[7.0, 9.0], responses=("roll", "heave")), scatter)
    x = dist.extreme(20.0).values.ravel()
    assert x[0] == 0.0
    assert x[1] == pytest.approx(np.sqrt(2 * 0.09 * 16 * np.log(20 * YEAR * OMEGA0 / (2 * np.pi))), rel=1e-9)
