"""Vectorised bracketed root finders for element-wise problems of decreasing functions.

Every iteration evaluates all elements at once (the converged ones at their root again, so state the
caller keeps from the last evaluation belongs to the returned roots).

- :func:`illinois` (the modified regula falsi) from a bracket: it cannot diverge, and halves the stale
  end's function value when the same end is replaced twice in a row (order ≈ 1.44). The stochastic
  linearisation (σ_φ̇ = F(σ_φ̇) per heading column and speed, :mod:`._linearise`) starts from [ε, F(ε)].
- :func:`secant_root` from one far point where f > 0 and a first guess: secant steps (order ≈ 1.62) kept
  inside the bracket found so far, where a step would leave it, the Illinois step of that bracket. The
  self-consistent limiting wave heights (one root in log σ_φ̇ per criterion, period, heading and speed,
  :mod:`seakeep_core.criteria._consistent`) start close to the root, where the secant is faster.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np


def illinois(evaluate: Callable[[np.ndarray], np.ndarray], a: np.ndarray, f_a: np.ndarray, b: np.ndarray,
             f_b: np.ndarray, done: np.ndarray, *, converged: Callable[[np.ndarray, np.ndarray], np.ndarray],
             max_iterations: int, progress: Callable[[int, int], None] | None = None):
    """Roots of f element-wise from brackets with f(a) > 0 ≥ f(b).

    Parameters
    ----------
    evaluate : callable
        ``evaluate(x)`` → f(x) for all elements (those already converged are evaluated at their root
        again, so state the caller keeps from the last evaluation belongs to the returned x).
    a, f_a, b, f_b : ndarray
        Bracket ends and their function values (where not ``done``).
    done : ndarray of bool
        Elements needing no iteration; their x is ``b``.
    converged : callable
        ``converged(x, f)`` → mask of elements whose f(x) is small enough.
    max_iterations : int
        Evaluations at most.
    progress : callable, optional
        ``progress(iteration, max_iterations)`` before each iteration.

    Returns
    -------
    (x, iterations, done)
        The roots (the last iterate where not converged), the iteration count at which all converged
        (``max_iterations`` if not) and the convergence mask.
    """
    a, f_a, b, f_b = (np.array(v, dtype=float) for v in (a, f_a, b, f_b))
    done = np.array(done, dtype=bool)
    last = np.zeros(a.shape)  # +1: a was replaced last step, −1: b was replaced
    x = b.copy()
    for iteration in range(1, max_iterations + 1):
        if progress is not None:
            progress(iteration - 1, max_iterations)
        if np.all(done):
            return x, iteration, done
        x = np.where(done, x, (a * f_b - b * f_a) / np.where(f_b != f_a, f_b - f_a, 1.0))
        f_x = evaluate(x)
        done = done | converged(x, f_x)
        positive = f_x > 0
        f_b = np.where(positive & (last == 1), 0.5 * f_b, f_b)
        f_a = np.where(~positive & (last == -1), 0.5 * f_a, f_a)
        a, f_a = np.where(positive, x, a), np.where(positive, f_x, f_a)
        b, f_b = np.where(positive, b, x), np.where(positive, f_b, f_x)
        last = np.where(positive, 1, -1)
    return x, max_iterations, done


def secant_root(evaluate: Callable[[np.ndarray], np.ndarray], a: np.ndarray, f_a: np.ndarray, x: np.ndarray,
                done: np.ndarray, *, converged: Callable[[np.ndarray, np.ndarray], np.ndarray], max_iterations: int,
                max_step: float = np.inf, progress: Callable[[int, int], None] | None = None, error: str = ""):
    """Roots of a decreasing f element-wise from a point ``a`` with f(a) = ``f_a`` > 0 and a first guess ``x``.

    The first step has slope −1 (x ← x + f(x)), later ones the secant of the last two iterates (if it is
    not negative, slope −1 again), at most ``max_step`` long; a step that would leave the bracket found so
    far is replaced by the bracket's Illinois step. ``done`` elements are not iterated (their x stays).
    Raises :class:`~seakeep_core.errors.ConvergenceError` with ``error`` when not converged in
    ``max_iterations`` evaluations. Returns ``(x, iterations)``.
    """
    from ..errors import ConvergenceError

    lo, f_lo = np.array(a, dtype=float), np.array(f_a, dtype=float)
    hi, f_hi = np.full(lo.shape, np.inf), np.full(lo.shape, -np.inf)
    done = np.array(done, dtype=bool)
    x_prev, f_prev, last = x, np.zeros(lo.shape), np.zeros(lo.shape)
    for iteration in range(1, max_iterations + 1):
        if progress is not None:
            progress(iteration - 1, max_iterations)
        fx = evaluate(x)
        done = done | converged(x, fx)
        if np.all(done):
            return x, iteration
        up, down = ~done & (fx > 0), ~done & (fx <= 0)
        f_hi = np.where(up & (last == 1) & np.isfinite(hi), 0.5 * f_hi, f_hi)  # Illinois: halve the stale end
        f_lo = np.where(down & (last == -1), 0.5 * f_lo, f_lo)
        lo, f_lo = np.where(up, x, lo), np.where(up, fx, f_lo)
        hi, f_hi = np.where(down, x, hi), np.where(down, fx, f_hi)
        last = np.where(up, 1, np.where(down, -1, last))
        with np.errstate(divide="ignore", invalid="ignore"):
            slope = (fx - f_prev) / (x - x_prev)
            falsi = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        slope = np.where(np.isfinite(slope) & (slope < 0), slope, -1.0)
        step = x - np.clip(fx / slope, -max_step, max_step)
        inside = (step > lo) & (step < hi)
        x_prev, f_prev = x, fx
        x = np.where(done, x, np.where(inside | ~np.isfinite(hi), step, falsi))
    raise ConvergenceError(error or f"no convergence in {max_iterations} iterations")
