"""Joint estimate of several model parameters from noisy measurements, with uncertainty (issue 14 §4).

The posterior of the parameters θ given measurements y_i ± σ_i and independent priors is approximated
around its mode (the maximum a-posteriori estimate, MAP) by a Gaussian — the Laplace approximation —
in a *working space* u: u = θ for a Gaussian prior, u = ln θ for a log-normal prior (additional
damping, radii, mass: parameters that must stay positive). The MAP minimises

    Φ(u) = Σ_i ((y_i − f_i(θ(u)))/σ_i)² + Σ_j ((u_j − μ_j)/s_j)²

by Levenberg–Marquardt (``method="lm"``, Marquardt's diagonal scaling) or plain Gauss–Newton with
step halving (``method="gn"``). The Jacobian of f in u is a central finite difference with the step
h_j = ``step`` · s_j (``step`` = 0.05 of the prior standard deviation by default, small enough for the
O(h²) truncation error; every solve uses one frequency grid planned before the first, so the forward
model is smooth in θ and no grid jitter reaches the derivatives; the 2p perturbed parameter sets of one
Jacobian are evaluated as one batch, one stacked solve when every parameter enters only M or B). At the
optimum the posterior covariance in u is (JᵀWJ + diag(1/s²))⁻¹ (W = diag(1/σ²); the second-derivative
term of the residuals is neglected, exact for a linear model). Intervals are computed in u and transformed
back, so those of log-normal parameters are asymmetric in θ (exp(ẑ ± 1.96 s_z)): the point value of such a parameter is
exp(ẑ), the posterior *median* of the log-normal approximation. Covariances in θ follow from the delta
method (diag(θ) Σ_z diag(θ)); correlations are those of u.

The identifiability report uses the Fisher information of the data alone, F = JᵀWJ, scaled by the
prior standard deviations (F̃ = S F S, S = diag(s)), so that an eigenvalue of F̃ compares the
information the data carry along a direction with that of the prior (1: equal). See
:class:`Identifiability`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import attrs
import numpy as np
import xarray as xr

from ..errors import ConvergenceError, InputError

#: two-sided 95 % quantile of the standard normal distribution
Z95 = 1.959963984540054
#: parameters that are signed or may be zero: a log-normal prior is refused for them
SIGNED = frozenset({"xcg", "ycg", "zcg", "gmt", "gml", "speed"})
#: eigenvalues of the prior-scaled Fisher information below this fraction of the largest count as zero
RANK_RTOL = 1e-8
#: |posterior correlation| above which a pair of parameters is reported as correlated
CORRELATED = 0.9


@attrs.frozen
class Prior:
    """Prior of one parameter.

    Parameters
    ----------
    name : str
        The parameter (e.g. ``"gmt"``, ``"damping_roll"``).
    mean : float
        ``kind="normal"``: the prior mean [SI]; ``"lognormal"``: the prior *median* [SI], > 0.
    std : float
        ``"normal"``: the standard deviation [SI]; ``"lognormal"``: the standard deviation of ln θ [-]
        (0.5 ≈ a factor 1.65 either side at one sigma). Finite and > 0.
    kind : {"normal", "lognormal"}
        Default: ``"lognormal"`` for additional damping (names starting ``damping_``), else ``"normal"``.
    """

    name: str
    mean: float
    std: float
    kind: str = attrs.field(default=attrs.Factory(
        lambda self: "lognormal" if str(self.name).startswith("damping") else "normal", takes_self=True))

    def __attrs_post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise InputError(f"prior: name must be a parameter name, got {self.name!r}")
        if self.kind not in ("normal", "lognormal"):
            raise InputError(f"prior of {self.name!r}: kind must be 'normal' or 'lognormal', got {self.kind!r}")
        for key in ("mean", "std"):
            value = getattr(self, key)
            if not isinstance(value, int | float | np.floating | np.integer) or not np.isfinite(value):
                raise InputError(f"prior of {self.name!r}: {key} must be a finite number, got {value!r}")
        if self.std <= 0:
            raise InputError(f"prior of {self.name!r}: std must be > 0, got {self.std!r}")
        if self.kind == "lognormal":
            if self.name in SIGNED:
                raise InputError(f"prior of {self.name!r}: a log-normal prior needs a parameter that is always "
                                 f"> 0, and {self.name} can be zero or negative; use kind='normal'")
            if self.mean <= 0:
                raise InputError(f"prior of {self.name!r}: a log-normal prior's median (mean=) must be > 0, "
                                 f"got {self.mean!r}")

    @property
    def log(self) -> bool:
        """True when the parameter is estimated in log space."""
        return self.kind == "lognormal"

    @property
    def centre(self) -> float:
        """Prior mean in working space (θ, or ln θ for a log-normal prior)."""
        return float(np.log(self.mean)) if self.log else float(self.mean)


def _priors(priors) -> tuple[Prior, ...]:
    if isinstance(priors, Prior):
        priors = [priors]
    if isinstance(priors, Mapping):
        priors = [p if isinstance(p, Prior) else Prior(name, **p) for name, p in priors.items()]
    out = tuple(priors or ())
    if not out:
        raise InputError("no priors given; estimate needs at least one parameter with a Prior(name, mean, std)")
    for p in out:
        if not isinstance(p, Prior):
            raise InputError(f"priors must be seakeep_core.tuning.Prior objects, got {type(p).__name__}")
    names = [p.name for p in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"priors: parameter(s) {', '.join(dup)} given more than once")
    return out


def _observations(observed, std) -> tuple[np.ndarray, np.ndarray]:
    y = np.asarray(observed, dtype=float).ravel()
    sigma = np.broadcast_to(np.asarray(std, dtype=float), y.shape).astype(float) if np.ndim(std) == 0 else \
        np.asarray(std, dtype=float).ravel()
    if y.size == 0:
        raise InputError("no measurements given; the estimate needs at least one measured value")
    if sigma.shape != y.shape:
        raise InputError(f"measurement std has {sigma.size} values for {y.size} measurements")
    bad = np.flatnonzero(~np.isfinite(y))
    if bad.size:
        raise InputError(f"measurement {bad[0]} is not finite ({y[bad[0]]!r}); every measured value must be finite")
    bad = np.flatnonzero(~(np.isfinite(sigma) & (sigma > 0)))
    if bad.size:
        raise InputError(f"measurement {bad[0]}: std must be finite and > 0, got {sigma[bad[0]]!r}")
    return y, sigma


@attrs.frozen(eq=False)
class Identifiability:
    """What the data determine, from the Fisher information of the measurements alone.

    Attributes
    ----------
    names : tuple of str
    fisher : ndarray (p, p)
        Prior-scaled Fisher information F̃ = S JᵀWJ S [-] (S = diag of prior std in working space).
    eigenvalues, eigenvectors : ndarray
        Of F̃, ascending; column k of ``eigenvectors`` is the direction of ``eigenvalues[k]``.
    rank : int
        Number of eigenvalues above ``RANK_RTOL`` × the largest (the data determine this many combinations).
    condition : float
        Largest / smallest eigenvalue (inf when the smallest is ≤ 0).
    null_directions : tuple of dict
        The eigenvectors whose eigenvalue is < 1 (the data carry less information than the prior
        along them), each as {parameter: component} with components > 0.1 in magnitude.
    correlated : tuple of (str, str, float)
        Posterior correlation of pairs with |ρ| > 0.9.
    verdict : dict
        Per parameter: ``"identified"`` when the data shrink its std below half the prior's (linearised,
        ``shrinkage`` < 0.5); else ``"not identifiable"`` when at least a quarter of its prior variance lies
        in directions of eigenvalue < 1 (Σ_k v_jk² ≥ 0.25: the data fix it only in a combination with
        others — see ``correlated`` — or not at all); else ``"weakly identified"``.
    shrinkage : dict
        Per parameter posterior std / prior std in working space [-].
    """

    names: tuple
    fisher: np.ndarray
    eigenvalues: np.ndarray
    eigenvectors: np.ndarray
    rank: int
    condition: float
    null_directions: tuple
    correlated: tuple
    verdict: dict
    shrinkage: dict


def identifiability(names, jacobian, sigma, prior_std, correlation) -> Identifiability:
    """The :class:`Identifiability` report from the Jacobian df/du (n × p), noise σ (n) and prior std (p)."""
    names = tuple(names)
    scaled = jacobian / sigma[:, None] * prior_std[None, :]
    fisher = scaled.T @ scaled
    values, vectors = np.linalg.eigh(fisher)
    top = max(values[-1], 0.0)
    rank = int(np.sum(values > RANK_RTOL * top)) if top > 0 else 0
    condition = float(values[-1] / values[0]) if values[0] > 0 else float("inf")
    weak = values < 1.0
    null = tuple({n: float(v) for n, v in zip(names, vectors[:, k], strict=True) if abs(v) > 0.1}
                 for k in np.flatnonzero(weak))
    null_weight = np.sum(vectors[:, weak] ** 2, axis=1)
    shrink = np.sqrt(np.diag(np.linalg.inv(fisher + np.eye(len(names)))))  # posterior/prior std (linearised)
    correlated = tuple((names[i], names[j], float(correlation[i, j])) for i in range(len(names))
                       for j in range(i + 1, len(names)) if abs(correlation[i, j]) > CORRELATED)
    verdict = {}
    for j, n in enumerate(names):
        if shrink[j] < 0.5:
            verdict[n] = "identified"
        elif null_weight[j] >= 0.25:
            verdict[n] = "not identifiable"
        else:
            verdict[n] = "weakly identified"
    return Identifiability(names, fisher, values, vectors, rank, condition, null, correlated, verdict,
                           {n: float(s) for n, s in zip(names, shrink, strict=True)})


@attrs.frozen(eq=False)
class Posterior:
    """Laplace approximation of the posterior of the parameters (see the module docstring).

    Attributes
    ----------
    priors : tuple of Prior
    value : ndarray (p,)
        The estimate [SI]: the MAP for normal priors, exp(MAP of ln θ) — the posterior median — for
        log-normal ones.
    std : ndarray (p,)
        Posterior standard deviation in θ [SI] (delta method for log-normal parameters).
    lower, upper : ndarray (p,)
        Marginal 95 % interval [SI] (computed in working space, transformed back).
    covariance : ndarray (p, p)
        Posterior covariance in θ [SI²] (delta method); ``working_covariance`` the one in u.
    correlation : ndarray (p, p)
        Posterior correlation (in u) [-].
    predicted, observed, sigma : ndarray (n,)
        Model values at the estimate, the measured values and their std [SI].
    cost : float
        Φ at the estimate (data + prior terms) [-]; ``chi2`` the data part alone.
    iterations : int
    identifiability : Identifiability
    samples : ndarray or None
        MCMC samples of θ (n_samples × p) [SI] when ``mcmc=True``.
    units : tuple of str
    """

    priors: tuple
    value: np.ndarray
    std: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    covariance: np.ndarray
    working_covariance: np.ndarray
    correlation: np.ndarray
    predicted: np.ndarray
    observed: np.ndarray
    sigma: np.ndarray
    cost: float
    chi2: float
    iterations: int
    identifiability: Identifiability
    samples: np.ndarray | None = None
    units: tuple = ()
    labels: tuple = ()

    @property
    def names(self) -> tuple:
        """Parameter names in the order of the arrays."""
        return tuple(p.name for p in self.priors)

    def __getitem__(self, name: str) -> dict:
        """Estimate, std, 95 % interval and verdict of parameter ``name`` [SI]."""
        if name not in self.names:
            raise InputError(f"no parameter {name!r} in the posterior; estimated: {', '.join(self.names)}")
        j = self.names.index(name)
        return {"value": float(self.value[j]), "std": float(self.std[j]), "lower": float(self.lower[j]),
                "upper": float(self.upper[j]), "verdict": self.identifiability.verdict[name]}

    def to_dataset(self) -> xr.Dataset:
        """The posterior as an xarray Dataset (dims ``parameter``, ``parameter_2``, ``measurement``)."""
        units = list(self.units) if self.units else [""] * len(self.names)
        coords = {"parameter": list(self.names), "parameter_2": list(self.names)}
        p = ("parameter",)
        ds = xr.Dataset({
            "value": (p, self.value, {"long_name": "estimate (MAP; posterior median for log-normal priors)"}),
            "std": (p, self.std, {"long_name": "posterior standard deviation (Laplace)"}),
            "lower_95": (p, self.lower, {"long_name": "lower end of the marginal 95 % interval"}),
            "upper_95": (p, self.upper, {"long_name": "upper end of the marginal 95 % interval"}),
            "prior_mean": (p, [q.mean for q in self.priors],
                           {"long_name": "prior mean (median for log-normal priors)"}),
            "prior_kind": (p, [q.kind for q in self.priors]),
            "units": (p, units),
            "verdict": (p, [self.identifiability.verdict[n] for n in self.names]),
            "shrinkage": (p, [self.identifiability.shrinkage[n] for n in self.names],
                          {"units": "1", "long_name": "posterior std / prior std (working space)"}),
            "correlation": (("parameter", "parameter_2"), self.correlation,
                            {"units": "1", "long_name": "posterior correlation (working space)"}),
            "fisher_eigenvalue": (("eigen",), self.identifiability.eigenvalues,
                                  {"units": "1", "long_name": "eigenvalue of the prior-scaled Fisher information"}),
            "observed": (("measurement",), self.observed, {"long_name": "measured value (SI)"}),
            "predicted": (("measurement",), self.predicted, {"long_name": "model value at the estimate (SI)"}),
            "sigma": (("measurement",), self.sigma, {"long_name": "measurement standard deviation (SI)"}),
        }, coords=coords)
        if self.labels:
            ds = ds.assign_coords(measurement=list(self.labels))
        return ds.assign_attrs(cost=self.cost, chi2=self.chi2, iterations=self.iterations,
                               fisher_rank=self.identifiability.rank,
                               fisher_condition=self.identifiability.condition)


def _working(priors):
    centre = np.array([p.centre for p in priors])
    scale = np.array([p.std for p in priors])
    log = np.array([p.log for p in priors])
    return centre, scale, log


def _theta(u, log):
    return np.where(log, np.exp(np.where(log, u, 0.0)), u)


def _evaluate(forward, thetas, n) -> np.ndarray:
    out = np.asarray(forward(np.atleast_2d(thetas)), dtype=float)
    if out.shape != (np.atleast_2d(thetas).shape[0], n):
        raise InputError(f"the forward model returned shape {out.shape}, expected "
                         f"({np.atleast_2d(thetas).shape[0]}, {n}) for the measurements")
    return out


def _jacobian(forward, u, log, h, n):
    """Central-difference df/du (n × p): the 2p perturbed sets in one batch."""
    p = u.size
    perturbed = np.repeat(u[None, :], 2 * p, axis=0)
    perturbed[np.arange(p), np.arange(p)] += h
    perturbed[p + np.arange(p), np.arange(p)] -= h
    f = _evaluate(forward, _theta(perturbed, log), n)
    return ((f[:p] - f[p:]) / (2 * h[:, None])).T


def estimate_function(forward: Callable, observed, std, priors, *, method: str = "lm", step: float = 0.05,
                      max_iterations: int = 100, tolerance: float = 1e-10, initial=None, mcmc: bool = False,
                      mcmc_steps: int = 3000, mcmc_walkers: int | None = None, seed: int | None = 0,
                      units: Sequence[str] = (), labels: Sequence[str] = (), progress=None) -> Posterior:
    """Joint estimate for a forward model given as a function (the numerical core of :func:`estimate`).

    Parameters
    ----------
    forward : callable
        ``forward(thetas)`` with ``thetas`` (k × p) parameter sets [SI] in the order of ``priors``,
        returning the predicted values (k × n) [SI] of the n measurements.
    observed, std : array_like (n,)
        Measured values and their standard deviations [SI].
    priors : sequence of Prior (or mapping name → dict(mean, std, kind))
    method : {"lm", "gn"}
        Levenberg–Marquardt (default) or Gauss–Newton with step halving.
    step : float
        Finite-difference step as a fraction of each prior std in working space [-].
    max_iterations, tolerance
        Stop when Φ decreases by less than ``tolerance`` × (1 + Φ) and the step is below
        ``tolerance``\\ ^½ prior std; :class:`ConvergenceError` after ``max_iterations``.
    initial : array_like (p,), optional
        Starting values [SI] (default the prior means/medians).
    mcmc : bool
        Also sample the exact posterior with ``emcee`` (affine-invariant ensemble) from the Laplace
        approximation: ``mcmc_steps`` steps of ``mcmc_walkers`` walkers (default max(4p, 16)), the first
        third discarded; the samples land in :attr:`Posterior.samples`.
    progress : callable, optional
        ``progress(step, done, total)`` once per iteration.
    """
    priors = _priors(priors)
    y, sigma = _observations(observed, std)
    if method not in ("lm", "gn"):
        raise InputError(f"method must be 'lm' (Levenberg–Marquardt) or 'gn' (Gauss–Newton), got {method!r}")
    if not (np.isfinite(step) and 0 < step < 1):
        raise InputError(f"step must be a fraction of the prior std in (0, 1), got {step!r}")
    centre, scale, log = _working(priors)
    n = y.size
    h = step * scale
    if initial is None:
        u = centre.copy()
    else:
        initial = np.asarray(initial, dtype=float)
        if initial.shape != centre.shape or not np.all(np.isfinite(initial)) or np.any(initial[log] <= 0):
            raise InputError(f"initial must be {centre.size} finite values (> 0 for log-normal priors), "
                             f"got {initial!r}")
        u = np.where(log, np.log(np.where(log, initial, 1.0)), initial)

    def residuals(u_, f_):
        return np.concatenate([(y - f_) / sigma, (u_ - centre) / scale])

    f = _evaluate(forward, _theta(u, log), n)[0]
    r = residuals(u, f)
    cost = float(r @ r)
    lam = 1e-3 if method == "lm" else 0.0
    iterations = 0
    converged = False
    while iterations < max_iterations:
        iterations += 1
        jac = _jacobian(forward, u, log, h, n)
        full = np.vstack([-jac / sigma[:, None], np.diag(1.0 / scale)])
        normal = full.T @ full
        gradient = full.T @ r
        accepted = False
        shrink = 1.0
        for _ in range(40):
            if method == "lm":
                delta = np.linalg.solve(normal + lam * np.diag(np.diag(normal)), -gradient)
            else:
                delta = shrink * np.linalg.solve(normal, -gradient)
            trial = u + delta
            try:
                f_trial = _evaluate(forward, _theta(trial, log), n)[0]
                ok = bool(np.all(np.isfinite(f_trial)))
            except InputError:  # the trial left the parameters' physical range: a shorter step
                ok = False
            if ok:
                r_trial = residuals(trial, f_trial)
                cost_trial = float(r_trial @ r_trial)
                if cost_trial < cost:
                    accepted = True
                    break
            lam = lam * 10 if method == "lm" else lam
            shrink *= 0.5
        if not accepted:
            converged = True  # no downhill step left: at the minimum to rounding
            break
        decrease = cost - cost_trial
        u, f, r, cost = trial, f_trial, r_trial, cost_trial
        lam = lam / 10 if method == "lm" else lam
        if progress is not None:
            progress("estimate", iterations, max_iterations)
        if decrease <= tolerance * (1 + cost) and np.all(np.abs(delta) <= np.sqrt(tolerance) * scale):
            converged = True
            break
    if not converged:
        raise ConvergenceError(f"the estimate did not converge in {max_iterations} iterations (Φ = {cost:.6g}); "
                               "raise max_iterations or check the priors and measurements")
    jac = _jacobian(forward, u, log, h, n)
    data = jac / sigma[:, None]
    precision = data.T @ data + np.diag(1.0 / scale**2)
    cov_u = np.linalg.inv(precision)
    cov_u = 0.5 * (cov_u + cov_u.T)
    std_u = np.sqrt(np.diag(cov_u))
    correlation = cov_u / np.outer(std_u, std_u)
    theta = _theta(u, log)
    derivative = np.where(log, theta, 1.0)
    covariance = cov_u * np.outer(derivative, derivative)
    lower = _theta(u - Z95 * std_u, log)
    upper = _theta(u + Z95 * std_u, log)
    report = identifiability([p.name for p in priors], jac, sigma, scale, correlation)
    samples = None
    if mcmc:
        samples = _sample(forward, y, sigma, centre, scale, log, u, cov_u, mcmc_steps, mcmc_walkers, seed)
    return Posterior(priors, theta, np.sqrt(np.diag(covariance)), lower, upper, covariance, cov_u, correlation,
                     f, y, sigma, cost, float(np.sum(((y - f) / sigma) ** 2)), iterations, report, samples,
                     tuple(units), tuple(labels))


def _sample(forward, y, sigma, centre, scale, log, u, cov_u, steps, walkers, seed):
    """emcee samples of θ (log posterior in working space; a log-normal prior is Gaussian in ln θ)."""
    try:
        import emcee
    except ImportError:  # pragma: no cover - emcee is in the 'tuning' extra
        raise InputError("mcmc=True needs the emcee package: pip install 'seakeep[tuning]'") from None
    p = u.size
    walkers = max(4 * p, 16) if walkers is None else int(walkers)
    if walkers < 2 * p or steps < 30:
        raise InputError(f"mcmc needs at least {2 * p} walkers and 30 steps, got {walkers} and {steps}")
    rng = np.random.default_rng(seed)

    def log_probability(us):
        out = np.full(us.shape[0], -np.inf)
        try:
            f = np.asarray(forward(_theta(us, log)), dtype=float)
        except InputError:
            return out
        chi = np.sum(((y[None, :] - f) / sigma[None, :]) ** 2, axis=1) + \
            np.sum(((us - centre[None, :]) / scale[None, :]) ** 2, axis=1)
        return np.where(np.isfinite(chi), -0.5 * chi, -np.inf)

    start = rng.multivariate_normal(u, cov_u, size=walkers)
    sampler = emcee.EnsembleSampler(walkers, p, log_probability, vectorize=True)
    sampler.random_state = np.random.RandomState(None if seed is None else int(seed)).get_state()
    sampler.run_mcmc(start, int(steps), progress=False)
    chain = sampler.get_chain(discard=int(steps) // 3, flat=True)
    return _theta(chain, log)


def estimate(model, measurements, priors, *, method: str = "lm", mcmc: bool = False, executor=None,
             progress=None, **options) -> Posterior:
    """Joint estimate of several parameters of ``model`` from ``measurements`` (Laplace posterior).

    Parameters
    ----------
    model : TuningModel
        The model at its base values; the parameters named by ``priors`` are replaced (SI).
    measurements : sequence of Measurement
        Measured statistics; a measurement without ``std`` gets the sampling noise of its record
        (:func:`~seakeep_core.tuning._noise.measurement_noise`, evaluated once at the prior means).
    priors : sequence of Prior, or mapping name → dict(mean=, std=, kind=)
        One per estimated parameter (names of :data:`~seakeep_core.tuning.PARAMETERS`).
    method, mcmc, options
        As :func:`estimate_function` (``step``, ``max_iterations``, ``tolerance``, ``initial``,
        ``mcmc_steps``, ``mcmc_walkers``, ``seed``).
    executor : concurrent.futures.Executor, optional
        Evaluates the perturbed parameter sets of a Jacobian in parallel (results identical).
    progress : callable, optional
        ``progress(step, done, total)`` per iteration.

    Every solve uses ONE frequency grid, planned before the first from the refined grids at the prior means
    and at ±2 prior standard deviations of each parameter (in its working space, one at a time; values the
    model cannot take are left out) (:mod:`._grid`), so that the forward model is smooth in θ across the
    iterations and the finite differences. When every estimated parameter is
    :attr:`~seakeep_core.tuning.Parameter.stackable` and no executor is given, the parameter sets of a
    Jacobian are solved in one stacked solve.
    """
    from ._noise import measurement_noise
    from ._parameters import parameter
    from ._predict import check_measurements, predict

    measurements = check_measurements(model, measurements)
    priors = _priors(priors)
    units = tuple(parameter(p.name).units for p in priors)
    names = [p.name for p in priors]
    model = _planned(model, priors, measurements)
    start = model.with_values({p.name: p.mean for p in priors})
    std = np.array([np.nan if m.std is None else m.std for m in measurements])
    missing = np.flatnonzero(np.isnan(std))
    if missing.size:
        std[missing] = measurement_noise(start, [measurements[i] for i in missing])

    def one(theta):
        return predict(model.with_values(dict(zip(names, (float(t) for t in theta), strict=True))), measurements)

    stackable = all(parameter(n).stackable for n in names) and model.solve_options.get("omegas") is not None

    def forward(thetas):
        if stackable and executor is None and len(thetas) > 1:
            from ._stack import predict_many

            return predict_many([model.with_values(dict(zip(names, (float(t) for t in theta), strict=True)))
                                 for theta in thetas], measurements)
        mapped = map(one, thetas) if executor is None or len(thetas) == 1 else executor.map(one, thetas)
        return np.stack(list(mapped))

    return estimate_function(forward, [m.value for m in measurements], std, priors, method=method, mcmc=mcmc,
                             units=units, labels=tuple(m.name for m in measurements), progress=progress,
                             **options)


def _planned(model, priors, measurements):
    """``model`` on one ω grid planned at the prior means and ±2 prior std of each parameter (see estimate)."""
    from ._grid import common_grid, with_grid

    centre, scale, log = _working(priors)
    names = [p.name for p in priors]
    points = [centre]
    for j in range(len(priors)):
        for sign in (-2.0, 2.0):
            u = centre.copy()
            u[j] += sign * scale[j]
            points.append(u)
    planning = []
    for u in points:
        try:
            planning.append(model.with_values(dict(zip(names, _theta(u, log).tolist(), strict=True))))
        except InputError:  # a value the model cannot take (GMT <= 0, ...): not planned for
            continue
    speeds = sorted({m.speed for m in measurements})
    return with_grid(model, common_grid(planning, speeds)) if planning else model
