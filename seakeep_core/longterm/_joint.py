"""Joint Hs–period model for environmental contours (DNV-RP-C205 §3.6.4, Appendix C).

    F_Hs(h) = 1 − exp(−((h − γ)/α)^β)                      3-parameter Weibull marginal of Hs
    ln T | Hs = h  ~  Normal(μ(h), σ(h)²)                   conditional log-normal period
    μ(h) = a0 + a1 h^a2,    σ(h) = b0 + b1 exp(b2 h)

Fitted to a scatter diagram: the Weibull by maximum likelihood on the binned Hs marginal (each class
contributes p_i ln(F(upper) − F(lower))); for each Hs class the mean and variance of ln T over its
period classes (class centres, plus the within-class variance Δ²/12 of ln T taken uniform in the
class), then μ(h) and σ(h) by weighted least squares (weights the class probabilities).
"""

from __future__ import annotations

import attrs
import numpy as np
from scipy.optimize import curve_fit, minimize
from scipy.special import ndtr, ndtri

from ..criteria import ScatterDiagram
from ..errors import ConvergenceError, InputError
from ._distribution import YEAR

#: Hs classes with less probability than this are left out of the conditional fit
MIN_CLASS_PROBABILITY = 1e-4


def _mu(h, a0, a1, a2):
    return a0 + a1 * np.power(h, a2)


def _sigma(h, b0, b1, b2):
    return b0 + b1 * np.exp(b2 * h)


@attrs.frozen
class JointHsPeriod:
    """3-parameter Weibull Hs and conditional log-normal period (DNV-RP-C205 eq. 3.6.4 form).

    Attributes
    ----------
    alpha, beta, gamma : float
        Weibull scale [m], shape [-] and location [m] of Hs.
    a : tuple of float
        (a0, a1, a2) of μ(h) = a0 + a1 h^a2, the mean of ln T [ln s], h in m.
    b : tuple of float
        (b0, b1, b2) of σ(h) = b0 + b1 exp(b2 h), the standard deviation of ln T [-].
    period_kind : {"tz", "tp", "t1"}
        Which period T is.
    """

    alpha: float
    beta: float
    gamma: float
    a: tuple
    b: tuple
    period_kind: str = "tz"

    def __attrs_post_init__(self):
        if not (self.alpha > 0 and self.beta > 0 and self.gamma >= 0):
            raise InputError(f"Weibull parameters need alpha > 0, beta > 0, gamma >= 0; got alpha={self.alpha}, "
                             f"beta={self.beta}, gamma={self.gamma}")

    def hs_cdf(self, h) -> np.ndarray:
        """F_Hs(h) [-]."""
        z = np.maximum(np.asarray(h, dtype=float) - self.gamma, 0.0) / self.alpha
        return -np.expm1(-(z**self.beta))

    def hs_ppf(self, p) -> np.ndarray:
        """Hs [m] with F_Hs = p."""
        return self.gamma + self.alpha * (-np.log1p(-np.asarray(p, dtype=float))) ** (1.0 / self.beta)

    def log_period_mean(self, h) -> np.ndarray:
        """μ(h): mean of ln T given Hs = h [m]."""
        return _mu(np.asarray(h, dtype=float), *self.a)

    def log_period_std(self, h) -> np.ndarray:
        """σ(h) > 0: standard deviation of ln T given Hs = h [m] (floored at 1e-3)."""
        return np.maximum(_sigma(np.asarray(h, dtype=float), *self.b), 1e-3)

    def sample(self, n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """``n`` independent sea states (Hs [m], T [s]) drawn from the model."""
        h = self.hs_ppf(rng.uniform(size=n))
        return h, np.exp(self.log_period_mean(h) + self.log_period_std(h) * rng.standard_normal(n))

    def contour(self, years: float, *, sea_state_duration: float = 10800.0, n_points: int = 72):
        """IFORM environmental contour for a return period (Winterstein et al. 1993).

        The reliability index is β_r = Φ⁻¹(1 − 1/N), N = years / sea-state duration the number of
        independent sea states; the circle u = β_r (cos θ, sin θ) maps to Hs = F_Hs⁻¹(Φ(u1)),
        T = exp(μ(Hs) + σ(Hs) u2) (Rosenblatt transform).

        Returns
        -------
        (hs, period) : tuple of ndarray, shape (n_points,)
            Contour points [m] and [s].
        """
        if not (np.isfinite(sea_state_duration) and sea_state_duration > 0):
            raise InputError(f"sea_state_duration must be > 0 s, got {sea_state_duration!r}")
        if int(n_points) < 8:
            raise InputError(f"n_points must be >= 8, got {n_points!r}")
        n_states = float(years) * YEAR / sea_state_duration
        if not n_states > 1:
            raise InputError(f"the return period ({years!r} years) must exceed one sea state of "
                             f"{sea_state_duration:g} s")
        radius = float(ndtri(1.0 - 1.0 / n_states))
        theta = np.linspace(0.0, 2 * np.pi, int(n_points), endpoint=False)
        u1, u2 = radius * np.cos(theta), radius * np.sin(theta)
        hs = self.hs_ppf(ndtr(u1))
        return hs, np.exp(self.log_period_mean(hs) + self.log_period_std(hs) * u2)


def _weibull_nll(params, lower, upper, p) -> float:
    alpha, beta, gamma = params
    if alpha <= 0 or beta <= 0 or gamma < 0 or gamma >= upper[0]:
        return np.inf
    f = lambda h: -np.expm1(-((np.maximum(h - gamma, 0.0) / alpha) ** beta))  # noqa: E731
    cell = np.maximum(f(upper) - f(lower), 1e-300)
    return float(-np.sum(p * np.log(cell)))


def fit_joint_hs_period(scatter: ScatterDiagram) -> JointHsPeriod:
    """Fit :class:`JointHsPeriod` to a scatter diagram (see the module docstring for the method).

    Raises :class:`InputError` when fewer than 4 Hs classes carry probability (the six parameters of
    μ and σ and the three of the Weibull need several classes).
    """
    if not isinstance(scatter, ScatterDiagram):
        raise InputError(f"scatter must be a ScatterDiagram, got {type(scatter).__name__}")
    p = scatter.probability / scatter.total
    marginal = p.sum(axis=1)
    used = marginal > MIN_CLASS_PROBABILITY
    if used.sum() < 4:
        raise InputError(f"scatter diagram {scatter.name!r} has {int(used.sum())} Hs classes with probability "
                         f"> {MIN_CLASS_PROBABILITY:g}; the joint Hs-period fit needs at least 4")
    first = int(np.argmax(marginal > 0))
    lower, upper = scatter.hs_edges[first:-1], scatter.hs_edges[first + 1:]
    pm = marginal[first:]
    mean = float(np.sum(pm * 0.5 * (lower + upper)))
    start = [mean, 1.5, 0.5 * lower[0]]
    best = minimize(_weibull_nll, start, args=(lower, upper, pm), method="Nelder-Mead",
                    options={"xatol": 1e-8, "fatol": 1e-12, "maxiter": 4000, "maxfev": 8000})
    alpha, beta, gamma = (float(v) for v in best.x)
    # conditional log-normal period
    log_t = np.log(scatter.period_centres)
    width = np.log(scatter.period_edges[1:] / np.maximum(scatter.period_edges[:-1], 1e-9))
    within = np.where(np.isfinite(width), width**2 / 12.0, 0.0)
    rows = np.nonzero(used)[0]
    cond = p[rows] / marginal[rows, None]
    m = cond @ log_t
    v = cond @ (log_t**2 + within) - m**2
    h = scatter.hs_centres[rows]
    weight = 1.0 / np.sqrt(marginal[rows])
    try:
        a, _ = curve_fit(_mu, h, m, p0=[0.7, 1.3, 0.13], sigma=weight, bounds=([-5, 0, 0], [5, 10, 3]),
                         maxfev=20000)
        b, _ = curve_fit(_sigma, h, np.sqrt(np.maximum(v, 1e-8)), p0=[0.1, 0.1, -0.2], sigma=weight,
                         bounds=([0, -2, -10], [2, 2, 2]), maxfev=20000)
    except (RuntimeError, ValueError) as exc:
        raise ConvergenceError(f"scatter diagram {scatter.name!r}: the conditional log-normal period model "
                               f"(mu(h), sigma(h)) could not be fitted: {exc}") from None
    if not best.success or not np.all(np.isfinite(best.x)):
        raise ConvergenceError(f"scatter diagram {scatter.name!r}: the Weibull fit of Hs did not converge "
                               f"({best.message})")
    return JointHsPeriod(alpha, beta, gamma, tuple(float(x) for x in a), tuple(float(x) for x in b),
                         period_kind=scatter.period_kind)
