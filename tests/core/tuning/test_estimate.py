"""Joint estimate (Laplace posterior, Fisher identifiability) on forward models with known answers.

Sources: the closed-form posterior of a linear-Gaussian model (e.g. Tarantola 2005, *Inverse Problem
Theory*, eq. 3.37–3.38); noise-free recovery; frequentist coverage of Bayesian intervals when the truth
is drawn from the prior; a product of two parameters (only the product identifiable).
"""

from __future__ import annotations

import numpy as np
import pytest

from seakeep_core.errors import InputError
from seakeep_core.tuning._estimate import Prior, estimate_function

OMEGA = np.linspace(0.05, 2.5, 300)
TP = np.array([6.0, 8.0, 10.0, 12.0, 14.0, 16.0])


def _waves(tp):
    """Pierson–Moskowitz-shaped wave spectra (Hs 2 m) per peak period, (n_tp, n_ω) [m²s/rad]."""
    wp = 2 * np.pi / np.asarray(tp)[:, None]
    return 5 / 16 * 4.0 * wp**4 / OMEGA**5 * np.exp(-1.25 * (wp / OMEGA) ** 4)


WAVES = _waves(TP)
D_OMEGA = np.gradient(OMEGA)


def oscillator(thetas):
    """RMS roll-like response [rad] of 1-DOF oscillators (ωn = θ0 [rad/s], ζ = θ1 [-]) in 6 sea states."""
    wn, zeta = thetas[:, 0:1], thetas[:, 1:2]
    h2 = 1.0 / ((1 - (OMEGA / wn) ** 2) ** 2 + (2 * zeta * OMEGA / wn) ** 2) * 0.01  # (k, ω)
    return np.sqrt((h2 * D_OMEGA) @ WAVES.T)


def test_linear_gaussian_posterior_is_exact():
    """Linear model y = Aθ + b with Gaussian priors: MAP and covariance equal the closed form to 1e-8."""
    rng = np.random.default_rng(1)
    a = rng.normal(size=(7, 3))
    b = rng.normal(size=7)
    sigma = rng.uniform(0.1, 0.3, size=7)
    y = a @ [1.0, -2.0, 0.5] + b + sigma * rng.normal(size=7)
    mu, s = np.array([0.5, -1.0, 0.0]), np.array([1.0, 2.0, 0.5])
    priors = [Prior(n, m, sd) for n, m, sd in zip(("a", "b", "c"), mu, s, strict=True)]
    post = estimate_function(lambda t: t @ a.T + b, y, sigma, priors)
    w = np.diag(1 / sigma**2)
    cov = np.linalg.inv(a.T @ w @ a + np.diag(1 / s**2))
    mean = cov @ (a.T @ w @ (y - b) + mu / s**2)
    np.testing.assert_allclose(post.value, mean, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(post.covariance, cov, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(post.lower, mean - 1.959963984540054 * np.sqrt(np.diag(cov)), rtol=1e-8)
    assert post.identifiability.rank == 3
    # Gauss–Newton gives the same optimum
    gn = estimate_function(lambda t: t @ a.T + b, y, sigma, priors, method="gn")
    np.testing.assert_allclose(gn.value, mean, rtol=1e-8, atol=1e-10)


def test_lognormal_prior_is_gaussian_in_log_space():
    """y = A ln θ: linear in z = ln θ, so the posterior of z is the closed form (1e-8); intervals exp(ẑ ± 1.96 s)."""
    a = np.array([[1.0, 0.3], [0.2, 1.0], [0.5, 0.5]])
    sigma = np.array([0.05, 0.08, 0.1])
    y = a @ np.log([0.05, 2.0]) + np.array([0.02, -0.03, 0.01])
    priors = [Prior("damping_roll", 0.03, 0.7), Prior("kxx", 1.5, 0.4, kind="lognormal")]
    assert priors[0].kind == "lognormal"
    post = estimate_function(lambda t: np.log(t) @ a.T, y, sigma, priors)
    mu, s = np.log([0.03, 1.5]), np.array([0.7, 0.4])
    cov = np.linalg.inv(a.T @ np.diag(1 / sigma**2) @ a + np.diag(1 / s**2))
    z = cov @ (a.T @ (y / sigma**2) + mu / s**2)
    np.testing.assert_allclose(np.log(post.value), z, rtol=1e-8)
    np.testing.assert_allclose(post.working_covariance, cov, rtol=1e-8)
    np.testing.assert_allclose(post.upper, np.exp(z + 1.959963984540054 * np.sqrt(np.diag(cov))), rtol=1e-8)
    np.testing.assert_allclose(post.covariance, cov * np.outer(np.exp(z), np.exp(z)), rtol=1e-8)


def test_noise_free_data_recover_the_truth():
    """Noise-free RMS of the oscillator at (ωn 0.55, ζ 0.07), weak priors off the truth: recovered to 1e-4."""
    truth = np.array([0.55, 0.07])
    y = oscillator(truth[None])[0]
    priors = [Prior("wn", 0.7, 0.3), Prior("damping_roll", 0.03, 1.0)]
    post = estimate_function(oscillator, y, 1e-4 * y, priors)
    np.testing.assert_allclose(post.value, truth, rtol=1e-4)
    assert post.identifiability.verdict == {"wn": "identified", "damping_roll": "identified"}
    assert np.all(post.lower < truth) and np.all(truth < post.upper)


def test_coverage_of_95_percent_intervals():
    """200 noisy repetitions, truth drawn from the prior: 95 % intervals cover it in 0.92–0.98 of 400 cases.

    Binomial: n = 400, p = 0.95 gives a standard deviation of 1.1 %; 0.92–0.98 is ±2.75σ.
    """
    rng = np.random.default_rng(20261221)
    priors = [Prior("wn", 0.6, 0.05), Prior("damping_roll", 0.06, 0.4)]
    hits = []
    for _ in range(200):
        truth = np.array([rng.normal(0.6, 0.05), np.exp(rng.normal(np.log(0.06), 0.4))])
        clean = oscillator(truth[None])[0]
        sigma = 0.05 * clean
        post = estimate_function(oscillator, clean + sigma * rng.normal(size=clean.size), sigma, priors)
        hits.append((post.lower <= truth) & (truth <= post.upper))
    rate = np.mean(hits)
    assert 0.92 <= rate <= 0.98, rate


def test_fisher_flags_a_product_pair():
    """ωn² = a·b (only the product enters): a and b 'not identifiable', ρ < −0.9, one uninformative direction
    along (a, b), the damping identified; with a fine difference step (1e-4 of the prior std, so that the
    Jacobian columns of a and b are proportional to rounding) the Fisher rank is 2 of 3, condition > 1e8."""
    def forward(t):
        return oscillator(np.column_stack([np.sqrt(t[:, 0] * t[:, 1]), t[:, 2]]))

    y = forward(np.array([[0.6, 0.6, 0.07]]))[0]
    priors = [Prior("a", 0.5, 0.5), Prior("b", 0.7, 0.5), Prior("damping_roll", 0.05, 0.5)]
    post = estimate_function(forward, y, 0.01 * y, priors)
    report = post.identifiability
    fine = estimate_function(forward, y, 0.01 * y, priors, step=1e-4).identifiability
    assert fine.rank == 2 and fine.condition > 1e8
    assert report.verdict["a"] == report.verdict["b"] == "not identifiable"
    assert report.verdict["damping_roll"] == "identified"
    (pair,) = report.correlated
    assert pair[:2] == ("a", "b") and pair[2] < -0.9
    (direction,) = report.null_directions
    assert set(direction) == {"a", "b"}
    assert post.value[0] * post.value[1] == pytest.approx(0.36, rel=1e-3)


def test_mcmc_agrees_with_laplace_on_a_linear_model():
    """emcee on the linear-Gaussian case: sample mean within 0.15 σ and std within 10 % of the exact posterior
    (Monte Carlo standard error of the mean ≈ 0.05 σ for 3000 steps × 16 walkers, autocorrelation ~30 steps)."""
    pytest.importorskip("emcee")
    a = np.array([[1.0, 0.5], [0.3, 1.0], [1.0, -1.0]])
    y = np.array([1.0, 0.5, 0.2])
    priors = [Prior("a", 0.0, 1.0), Prior("b", 0.0, 1.0)]
    post = estimate_function(lambda t: t @ a.T, y, 0.3, priors, mcmc=True, mcmc_steps=3000, seed=3)
    assert post.samples.shape[1] == 2
    np.testing.assert_allclose(post.samples.mean(axis=0), post.value, atol=0.15 * post.std.min())
    np.testing.assert_allclose(post.samples.std(axis=0), post.std, rtol=0.10)


def test_posterior_dataset_names_units():
    """to_dataset carries the estimate, interval, verdict, correlation and the measurements."""
    y = oscillator(np.array([[0.55, 0.07]]))[0]
    post = estimate_function(oscillator, y, 0.02 * y, [Prior("wn", 0.6, 0.1), Prior("damping_roll", 0.05, 0.5)],
                             units=("rad/s", "1"))
    ds = post.to_dataset()
    assert list(ds.parameter.values) == ["wn", "damping_roll"]
    assert list(ds.units.values) == ["rad/s", "1"]
    assert ds.correlation.shape == (2, 2)
    assert post["wn"]["lower"] < 0.55 < post["wn"]["upper"]


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"name": "gmt", "mean": 1.0, "std": 0.0}, "std must be > 0"),
    ({"name": "gmt", "mean": 1.0, "std": -1.0}, "std must be > 0"),
    ({"name": "gmt", "mean": float("nan"), "std": 1.0}, "mean must be a finite"),
    ({"name": "xcg", "mean": 1.0, "std": 0.3, "kind": "lognormal"}, "can be zero or negative"),
    ({"name": "damping_roll", "mean": 0.0, "std": 0.3}, "median .* must be > 0"),
    ({"name": "gmt", "mean": 1.0, "std": 0.3, "kind": "uniform"}, "kind must be"),
])
def test_bad_priors_are_named(kwargs, match):
    """Non-positive std, non-finite mean, log-normal on a signed parameter, unknown kind → InputError."""
    with pytest.raises(InputError, match=match):
        Prior(**kwargs)


def test_bad_measurements_are_named():
    """Empty, non-finite and zero-std measurements, duplicate priors → InputError naming them."""
    priors = [Prior("wn", 0.6, 0.1), Prior("damping_roll", 0.05, 0.5)]
    with pytest.raises(InputError, match="no measurements"):
        estimate_function(oscillator, [], [], priors)
    with pytest.raises(InputError, match="measurement 2 is not finite"):
        estimate_function(oscillator, [1, 1, np.nan, 1, 1, 1], 0.1, priors)
    with pytest.raises(InputError, match="measurement 0: std"):
        estimate_function(oscillator, np.ones(6), [0.0, 1, 1, 1, 1, 1], priors)
    with pytest.raises(InputError, match="more than once"):
        estimate_function(oscillator, np.ones(6), 0.1, [*priors, Prior("wn", 0.5, 0.1)])
    with pytest.raises(InputError, match="returned shape"):
        estimate_function(oscillator, np.ones(5), 0.1, priors)
