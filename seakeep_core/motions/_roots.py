"""One vectorised bracketed root finder (Illinois, the modified regula falsi) for element-wise problems.

Used by the stochastic linearisation (σ_φ̇ = F(σ_φ̇) per heading column and speed, :mod:`._linearise`) and
by the self-consistent limiting wave heights (one root in log σ_φ̇ per criterion, period, heading and
speed, :mod:`seakeep_core.criteria._consistent`): every iteration evaluates all unconverged elements at
once. Illinois keeps a bracket, so it cannot diverge, and halves the stale end's function value when the
same end is replaced twice in a row, which gives superlinear convergence (order ≈ 1.44).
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
