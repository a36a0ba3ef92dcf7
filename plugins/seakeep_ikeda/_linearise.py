r"""Equivalent linearisation of Ikeda's amplitude-dependent roll damping (ikeda.md §6).

Ikeda's components are *harmonic* equivalent values B_h(φa, ω): the linear damping that dissipates
the same energy per cycle as the real moment at roll amplitude φa and frequency ω. For a moment
D(φ̇) = B1 φ̇ + B2 |φ̇|φ̇ + B3 φ̇³, equal dissipation per cycle (harmonic balance,
∮ D φ̇ dt = B_h ∮ φ̇² dt with φ̇ = ωφa cos ωt) gives

    B_h(φa) = B1 + (8/3π) ω φa B2 + (3/4) ω² φa² B3.

In an irregular sea the roll velocity is a zero-mean Gaussian process with standard deviation
σ = σ_φ̇. Statistical linearisation (Caughey; Roberts & Spanos 1990) chooses B_eq to minimise the
mean-square error E[(D(φ̇) − B_eq φ̇)²], so B_eq = E[φ̇ D(φ̇)]/E[φ̇²]. With E[φ̇²] = σ²,
E[|φ̇|³] = 2√(2/π) σ³ = √(8/π) σ³ and E[φ̇⁴] = 3σ⁴:

    B_eq = B1 + √(8/π) σ_φ̇ B2 + 3 σ_φ̇² B3                                 (stochastic).

Term by term this is the harmonic value at an equivalent amplitude: φa* = 3√(π/8)·σ_φ̇/ω ≈ 1.880
σ_φ̇/ω for the quadratic part and 2σ_φ̇/ω for the cubic part, so ωφa* is the same at every
frequency and B2, B3 are constants (ikeda.md §6).

The rule used (the decomposition method of ikeda.md §6): at every ω, fit
B_h(φa) = c0 + c1 φa + c2 φa² by least squares over reference amplitudes (default 2.5°, 5°, 10°,
15°, 20°, the range of the simplified method's figures) and return

    B_eq = c0 + c1 · 3√(π/8) σ_φ̇/ω + c2 · (2σ_φ̇/ω)²,

i.e. B1 = c0, B2 = c1/((8/3π)ω), B3 = c2/((3/4)ω²). The fit is exact for the frictional, wave and
lift terms of the simplified method (B1 only) and for the eddy terms (B2 only) and for Ikeda's
bilge-keel normal force (B1 + B2); the simplified bilge-keel regression is reproduced within 6 % over
2.5–20° across the method's validity range, with c1, c2 ≥ 0. Outside that range c1 and c2 are
limited to ≥ 0 so that the damping never decreases with the motion (the stochastic fixed point stays
unique). Only the polynomial, never the regression itself, is extrapolated to large φa*.

When only σ_φ (roll angle) is known the narrow-band relation σ_φ̇ = ω σ_φ is used.
"""

from __future__ import annotations

import numpy as np

#: Quadratic part: φa* = EQUIVALENT_AMPLITUDE_FACTOR · σ_φ̇/ω  (= 3√(π/8) ≈ 1.880).
EQUIVALENT_AMPLITUDE_FACTOR = 3.0 * np.sqrt(np.pi / 8.0)
#: Cubic part: φa* = CUBIC_AMPLITUDE_FACTOR · σ_φ̇/ω.
CUBIC_AMPLITUDE_FACTOR = 2.0
#: Default reference amplitudes of the fit [deg].
FIT_AMPLITUDES_DEG = (2.5, 5.0, 10.0, 15.0, 20.0)


def fit_amplitude_polynomial(values, amplitudes):
    """Least-squares B_h(φa) ≈ c0 + c1 φa + c2 φa² through harmonic values at several amplitudes.

    Parameters
    ----------
    values : ndarray, shape (n_amplitudes, ...)
        Harmonic equivalent damping at each amplitude [N·m·s/rad].
    amplitudes : ndarray, shape (n_amplitudes,)
        Roll amplitudes φa [rad]: three or more distinct values (two give a line, c2 = 0).

    Returns
    -------
    c0, c1, c2 : ndarray, shape (...)
        c0 [N·m·s/rad], c1 ≥ 0 [N·m·s/rad²], c2 ≥ 0 [N·m·s/rad³]; B2 = c1/((8/3π)ω) and
        B3 = c2/((3/4)ω²).
    """
    phi = np.asarray(amplitudes, dtype=float)
    degree = 2 if np.unique(phi).size >= 3 else 1
    design = np.vander(phi, degree + 1, increasing=True)
    coefficients = np.tensordot(np.linalg.pinv(design), np.asarray(values, dtype=float), axes=(1, 0))
    c0, c1 = coefficients[0], np.maximum(coefficients[1], 0.0)
    c2 = np.maximum(coefficients[2], 0.0) if degree == 2 else np.zeros_like(c0)
    return c0, c1, c2


def equivalent_amplitudes(omega, *, roll_velocity_std=None, roll_std=None):
    """Equivalent amplitudes [rad] of the quadratic and cubic parts, (3√(π/8)·σ_φ̇/ω, 2σ_φ̇/ω).

    σ_φ̇ [rad/s] is ``roll_velocity_std``; when only ``roll_std`` σ_φ [rad] is given, σ_φ̇/ω = σ_φ
    (narrow band). ω [rad/s] > 0.
    """
    if roll_velocity_std is not None:
        ratio = np.asarray(roll_velocity_std, dtype=float) / np.asarray(omega)
    else:
        ratio = np.broadcast_to(np.asarray(roll_std, dtype=float), np.shape(omega))
    return EQUIVALENT_AMPLITUDE_FACTOR * ratio, CUBIC_AMPLITUDE_FACTOR * ratio


def stochastic_damping(harmonic, omega, *, roll_velocity_std=None, roll_std=None, fit_amplitudes=None):
    """Equivalent linear damping in a Gaussian sea state from a harmonic damping function.

    Parameters
    ----------
    harmonic : callable
        ``harmonic(phi)`` → harmonic equivalent damping [N·m·s/rad] for roll amplitudes ``phi``
        [rad] of shape (n, 1, …, 1), broadcasting against ``omega``.
    omega : ndarray
        Frequencies ω [rad/s] (> 0) at which the damping is wanted.
    roll_velocity_std, roll_std : array_like, optional
        σ_φ̇ [rad/s] or σ_φ [rad], broadcastable to ``omega``; σ_φ̇ takes precedence.
    fit_amplitudes : array_like, optional
        Reference amplitudes of the fit [rad]; default :data:`FIT_AMPLITUDES_DEG` in radians.

    Returns
    -------
    ndarray
        B1 + √(8/π)·σ_φ̇·B2 + 3σ_φ̇²·B3 [N·m·s/rad] (≥ 0), shape of ``omega`` broadcast with the
        standard deviations.
    """
    return stochastic_damping_function(harmonic, omega, fit_amplitudes)(roll_velocity_std, roll_std)


def stochastic_damping_function(harmonic, omega, fit_amplitudes=None):
    """:func:`stochastic_damping` with the amplitude fit done once: returns ``f(roll_velocity_std, roll_std)``.

    The statistics may carry leading batch axes in front of ``omega``'s shape (one σ per sea state).
    """
    if fit_amplitudes is None:
        fit_amplitudes = np.deg2rad(FIT_AMPLITUDES_DEG)
    phi = np.asarray(fit_amplitudes, dtype=float)
    values = harmonic(phi.reshape((-1,) + (1,) * np.ndim(omega)))
    c0, c1, c2 = fit_amplitude_polynomial(np.broadcast_to(values, (phi.size, *np.shape(values)[1:])), phi)

    # B_eq = c0 + c1·(3√(π/8) σ_φ̇/ω) + c2·(2σ_φ̇/ω)² = c0 + σ_φ̇ (k1 + σ_φ̇ k2)
    k1 = c1 * (EQUIVALENT_AMPLITUDE_FACTOR / np.asarray(omega))
    k2 = c2 * (CUBIC_AMPLITUDE_FACTOR / np.asarray(omega)) ** 2

    def evaluate(roll_velocity_std=None, roll_std=None):
        if roll_velocity_std is None:
            roll_velocity_std = np.asarray(roll_std, dtype=float) * np.asarray(omega)
        sd = np.asarray(roll_velocity_std, dtype=float)
        return np.maximum(c0 + sd * (k1 + sd * k2), 0.0)

    return evaluate
