"""Stochastic linearisation of amplitude-dependent damping in an irregular sea state.

For every RAO heading column β_j (taken as the mean relative wave direction) and speed, the
equivalent linear damping depends on the roll-velocity standard deviation σ_φ̇, which depends
on the damping: σ_φ̇ = F(σ_φ̇). In a short-crested sea the spread energy reaches every heading,
so column j's σ_φ̇ is evaluated with its damping on all headings. F is monotonically decreasing
(more response → more damping → less response), so the fixed point is unique and bracketed by
[ε, F(ε)]. It is found for all columns at once by a vectorised Illinois (regula falsi) iteration;
each step is element-wise: a low-rank update of one factorised solve (:mod:`._lowrank`) and the
sea state projected once onto the RAO headings (:mod:`._projection`). The converged RAOs come from
one direct solve with each column's damping at its own statistics.
"""

from __future__ import annotations

import numpy as np

from ..conventions import DOFS
from ..errors import ConvergenceError, InputError

_EPS = 1e-9  # rad/s: lower end of the σ_φ̇ bracket
#: relative half-width of the bracket around a starting guess of σ_φ̇
WARM = 0.05
_ROLL = DOFS.index("roll")


def _mean_direction(sea_state) -> float:
    var = np.asarray(sea_state.variance, dtype=float)
    if var.ndim != 2:
        raise InputError("stochastic linearisation needs a single (not batched) sea state")
    weights = var.sum(axis=0)
    d = np.asarray(sea_state.direction, dtype=float)
    return float(np.arctan2((weights * np.sin(d)).sum(), (weights * np.cos(d)).sum()))


def _sea_state_name(sea_state) -> str:
    params = getattr(sea_state, "parameters", None) or {}
    text = ", ".join(f"{k}={np.asarray(v).ravel()[0]:.4g}" for k, v in params.items() if np.size(v))
    return text or f"Hs={4 * np.sqrt(np.sum(sea_state.variance)):.4g} m"


class _Linearisation:
    """σ_φ̇ → σ_φ̇ map of one sea state: column j's damping at its σ_φ̇ on every heading the spread sea reaches.

    The RAO for column j's damping is a low-rank update of one factorised solve (:mod:`._lowrank`) and
    its roll moments at ship heading ψ_j come from the sea state projected once onto the RAO headings
    (:mod:`._projection`), so an evaluation is element-wise over (column, ω, heading, speed).
    """

    def __init__(self, system, fixed_damping, models, sea_state):
        from ._lowrank import LowRankSystem
        from ._projection import SeaProjection

        self.system = system
        psi = _mean_direction(sea_state) - system.heading  # ship heading that puts column j at β_j
        self.projection = SeaProjection(system.omega, system.heading, system.speed, sea_state, psi,
                                        g=system.db.g, water_depth=system.db.water_depth)
        self.lowrank = LowRankSystem(system, fixed_damping, models)
        self.ratio = np.ones((system.heading.size, system.speed.size))  # σ_φ / σ_φ̇ from the last evaluation

    def evaluate(self, sigma_dot: np.ndarray) -> np.ndarray:
        """σ_φ̇ (n_h, n_s) resulting from damping linearised at ``sigma_dot`` (n_h, n_s)."""
        sd = sigma_dot[:, None, None, :]
        roll = self.lowrank.response(sd, sd * self.ratio[:, None, None, :], dofs=[_ROLL])[..., 0]
        m = self.projection.moments(roll[None])[0]  # (n_j, n_s, 2)
        sd = np.sqrt(np.maximum(m[..., 1], 0.0))
        self.ratio = np.where(sd > 0, np.sqrt(np.maximum(m[..., 0], 0.0)) / np.where(sd > 0, sd, 1.0), 1.0)
        return sd


def solve_fixed_point(evaluate, shape, *, tolerance: float, max_iterations: int, start=None):
    """x = F(x) with F ≥ 0 decreasing, element-wise, by the shared Illinois iteration (:mod:`._roots`).

    Returns ``(x, iterations, converged)``. With f(x) = F(x) − x the bracket is a = ε (f > 0 unless
    there is no response at all) and b = F(ε) (f ≤ 0 because F(F(ε)) ≤ F(ε)). With ``start`` (a guess of x,
    e.g. the root on a coarser grid) the bracket is first tried ±:data:`WARM` around it (two evaluations, as the
    cold bracket), and the cold one used if it does not bracket every element.
    """
    from ._roots import illinois

    if start is not None:
        a = np.maximum(np.asarray(start, float) * (1 - WARM), _EPS)
        f_a = evaluate(a) - a
        zero = f_a <= 0
        b = np.maximum(np.asarray(start, float) * (1 + WARM), 2 * _EPS)
        f_b = evaluate(b) - b
        if not np.all(zero | (f_b <= 0)) or not np.all(~zero | (a <= _EPS)):
            return solve_fixed_point(evaluate, shape, tolerance=tolerance, max_iterations=max_iterations)
    else:
        a = np.full(shape, _EPS)
        f_a = evaluate(a) - a
        zero = f_a <= 0  # no response at all (e.g. roll in head seas): the root is F(ε) ≈ 0
        b = np.maximum(f_a + a, 2 * _EPS)
        f_b = np.minimum(evaluate(b) - b, 0.0)
    x, iterations, done = illinois(lambda x: evaluate(x) - x, a, f_a, b, f_b, zero | (f_b == 0),
                                   converged=lambda x, f: np.abs(f) <= tolerance * x, max_iterations=max_iterations)
    return np.where(zero, 0.0, x), iterations, done


def least_damping(system, models, roll_amplitude: float | None = None) -> np.ndarray | float:
    """The least damping [SI] amplitude-dependent ``models`` give on ``system``'s grid in any sea state.

    The stochastic linearisation's contract is damping that never decreases with the motion (its fixed point
    is unique because of it; Ikeda's B_eq = B1 + √(8/π)σ_φ̇ B2 + 3σ_φ̇² B3 has B2, B3 ≥ 0), so the least is
    the value at σ_φ̇ = σ_φ = ε (:data:`_EPS`, the lower end of the linearisation's bracket): e.g. Ikeda's
    friction, lift and wave parts, without the eddy and bilge-keel parts that grow with the roll. With a
    ``roll_amplitude`` [rad] > 0 the damping at that amplitude, which the solve will use. Broadcastable to
    (n_w, n_h, n_s, 6, 6); 0 without models.
    """
    if not models:
        return 0.0
    if roll_amplitude is not None and roll_amplitude > 0:
        ctx = system.context(roll_amplitude=np.asarray(float(roll_amplitude)))
    else:
        eps = np.full((1, 1, system.speed.size), _EPS)
        ctx = system.context(roll_velocity_std=eps, roll_std=eps)
    return sum(m.damping(ctx) for m in models)


def linearise(system, *, fixed_damping, models, sea_state, roll_amplitude, tolerance, max_iterations, all_models,
              start=None):
    """Solve with amplitude-dependent damping: at a fixed roll amplitude, or stochastically in a sea state.

    ``start`` (n_h, n_s): a guess of σ_φ̇ [rad/s] per column (the linearisation on a coarser grid).
    """
    names = [m.name for m in all_models]
    if sea_state is None:
        if roll_amplitude is None:
            raise InputError(f"damping model(s) {', '.join(m.name for m in models)} depend on the roll "
                             "amplitude: give sea_state= (stochastic linearisation) or roll_amplitude= [rad]")
        if not roll_amplitude > 0:
            raise InputError(f"roll_amplitude must be > 0 rad, got {roll_amplitude!r}")
        ctx = system.context(roll_amplitude=np.asarray(float(roll_amplitude)))
        b = fixed_damping + sum(m.damping(ctx) for m in models)
        from ._solve import _damping_array

        return system.to_rao(system.solve(b), damping=_damping_array(system, b),
                             info={"damping_models": names, "roll_amplitude": float(roll_amplitude)})
    lin = _Linearisation(system, fixed_damping, models, sea_state)
    shape = (system.heading.size, system.speed.size)
    sigma, iterations, converged = solve_fixed_point(lin.evaluate, shape, tolerance=tolerance,
                                                     max_iterations=max_iterations, start=start)
    if not np.all(converged):
        j, s = np.argwhere(~converged)[0]
        raise ConvergenceError(
            f"stochastic linearisation of roll damping did not converge in {max_iterations} iterations for sea "
            f"state {_sea_state_name(sea_state)} at heading {np.rad2deg(system.heading[j]):.1f} deg, speed "
            f"{system.speed[s]:.3g} m/s (relative tolerance {tolerance}); raise max_iterations or check the "
            "damping model")
    roll_std = sigma * lin.ratio  # σ_φ/σ_φ̇ of the last evaluation, which was at the converged point
    # each column at its own statistics: one solve of the whole grid, with the models' own damping()
    ctx = system.context(roll_velocity_std=sigma[None], roll_std=roll_std[None])
    b = fixed_damping + sum(model.damping(ctx) for model in models)
    xi = system.solve(b)
    from ._solve import _damping_array

    info = {"damping_models": names, "iterations": int(iterations), "sea_state": _sea_state_name(sea_state),
            "roll_std": roll_std, "roll_velocity_std": sigma}
    return system.to_rao(xi, damping=_damping_array(system, b), info=info)
