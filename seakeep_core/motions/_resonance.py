"""Resonances resolved by the solve grid: refine ω around each natural frequency, warn when a peak is thin.

A database's frequency grid (60 points, 0.03 rad/s steps) under-resolves a lightly damped roll peak, whose
half-power bandwidth is Δωe = 2ζωn with ζ = B ωn / (2C) (B radiation plus additional damping, C the
stiffness). For every DOF with a natural frequency ωn and every heading and speed, the wave frequencies
where |ωe(ω)| = ωn (at forward speed in following seas up to three) are the resonances; around each one
that the grid resolves with fewer than :data:`STEPS_PER_BANDWIDTH` steps, points are added with graded
spacing, from Δω/8 at the peak (Δω = Δωe / |dωe/dω|) growing by :data:`GROWTH` out to max(3Δω, two grid
steps). A, B and the excitation are interpolated onto the new points as for any solve grid. The estimate
uses only the damping known before the solve (radiation and fixed models); amplitude-dependent damping
widens the peak, so the refinement errs on the fine side. After the solve, :func:`warn_thin_peaks` checks
every resonance with the damping actually used.
"""

from __future__ import annotations

import warnings

import numpy as np

from ..conventions import DOFS, encounter_frequency
from ..errors import SeakeepWarning

#: a peak is resolved when its half-power bandwidth spans at least this many grid steps
STEPS_PER_BANDWIDTH = 4
#: growth factor of the graded spacing away from a peak
GROWTH = 1.3
#: at most this many points are added (× the grid size)
MAX_ADDED = 2
#: a resonance whose DOF responds (is excited) below this fraction of its largest value is ignored
NEGLIGIBLE = 1e-2
#: a thin peak whose RAO stays below this fraction of the DOF's largest amplitude at that speed over all headings
#: (1 % of its power) is not warned about: resolving it changes the DOF's variance by less than that peak holds
MINOR_PEAK = 0.1
_OSCILLATING = ("heave", "roll", "pitch")
#: at most this many points of the fine grid on which the encounter roots are located
FINE_POINTS = 4000


def resonances(omega, heading, speed, natural_omega: dict, depth: float, g: float):
    """Wave frequencies [rad/s] with |ωe| = ωn: a list of (dof index, heading index, speed index, ω, dωe/dω)."""
    fine = np.linspace(omega[0], omega[-1], min(40 * omega.size, FINE_POINTS))
    we = encounter_frequency(fine[:, None, None], heading[None, :, None], speed[None, None, :], depth, g)
    out = []
    for name, wn in natural_omega.items():
        if not np.isfinite(wn):
            continue
        f = np.abs(we) - wn
        w_idx, h_idx, s_idx = np.nonzero(np.sign(f[:-1]) * np.sign(f[1:]) <= 0)
        for i, h, s in zip(w_idx, h_idx, s_idx, strict=True):
            f0, f1 = f[i, h, s], f[i + 1, h, s]
            if f0 == f1:
                continue
            t = f0 / (f0 - f1)
            root = fine[i] + t * (fine[i + 1] - fine[i])
            slope = (we[i + 1, h, s] - we[i, h, s]) / (fine[i + 1] - fine[i])  # dωe/dω across the root
            out.append((DOFS.index(name), int(h), int(s), float(root), float(slope)))
    return out


def _bandwidth(damping_ii: float, stiffness_ii: float, wn: float, slope: float) -> float:
    """Half-power bandwidth in wave frequency [rad/s]: 2ζωn / |dωe/dω| with ζ = B ωn / (2C)."""
    zeta = damping_ii * wn / (2.0 * stiffness_ii)
    return 2.0 * zeta * wn / max(abs(slope), 1e-3)


def _local_step(omega: np.ndarray, w: float) -> float:
    i = int(np.clip(np.searchsorted(omega, w), 1, omega.size - 1))
    return float(omega[i] - omega[i - 1])


def _significant(values: np.ndarray) -> np.ndarray:
    """(w, h, s, 6) amplitudes → (h, s, 6) mask of DOFs that respond somewhere at that heading and speed."""
    peak = np.abs(values).max(axis=0)
    return peak > NEGLIGIBLE * np.maximum(peak.max(axis=(0, 1), keepdims=True), 1e-300)


def refined_grid(omega, heading, speed, natural_omega, damping_at, stiffness, depth, g,
                 excited=None) -> np.ndarray:
    """The grid ``omega`` with graded points added around every under-resolved resonance.

    ``damping_at(dof, w)`` gives the known damping B_ii [SI] at |ωe| = w (radiation plus fixed models);
    ``excited`` (n_h, n_s, 6) masks the DOFs excited at each heading and speed (default all).
    """
    added, spacing = [], []
    for dof, h, s, root, slope in resonances(omega, heading, speed, natural_omega, depth, g):
        if excited is not None and not excited[h, s, dof]:
            continue
        wn = natural_omega[DOFS[dof]]
        width = _bandwidth(damping_at(dof, wn), stiffness[dof, dof], wn, slope)
        step = _local_step(omega, root)
        if width >= STEPS_PER_BANDWIDTH * step or width <= 1e-9 * wn:  # resolved, or undamped (no finite peak)
            continue
        h0 = width / 8.0
        reach = max(3.0 * width, 2.0 * step)
        k = np.arange(0, int(np.ceil(np.log(reach * (GROWTH - 1) / h0 + 1) / np.log(GROWTH))) + 1)
        d = h0 * (GROWTH**k - 1) / (GROWTH - 1)
        added.append(np.concatenate([root - d[1:], [root], root + d[1:]]))
        local = h0 * GROWTH ** k  # spacing of the graded points around them
        spacing.append(np.concatenate([local[1:], [h0], local[1:]]))
    if not added:
        return omega
    x, h = np.concatenate(added), np.concatenate(spacing)
    inside = (x > omega[0]) & (x < omega[-1])
    order = np.argsort(x[inside])
    x, h = x[inside][order], h[inside][order]
    factor = 0.5
    keep = _thin(x, factor * h)
    while keep.size > MAX_ADDED * omega.size:  # too many resonances: coarsen every cluster alike
        factor *= 1.5
        keep = _thin(x, factor * h)
    x, h = x[keep], h[keep]
    gap = np.min(np.abs(x[:, None] - omega[None, :]), axis=1)
    return np.union1d(omega, x[gap >= 0.5 * factor * h])


def _thin(x: np.ndarray, tol: np.ndarray) -> np.ndarray:
    """Indices of sorted ``x`` without points closer to the previously kept one than the smaller of their ``tol``."""
    out, last, prev = [], 0.0, -np.inf
    for i, (v, t) in enumerate(zip(x.tolist(), tol.tolist(), strict=True)):
        if v - prev >= min(t, last) or not out:
            out.append(i)
            prev, last = v, t
    return np.asarray(out, dtype=int)


def warn_thin_peaks(system, additional_damping, xi, stacklevel: int = 4) -> None:
    """SeakeepWarning when a resonance's half-power bandwidth spans fewer than 4 steps of the solve grid.

    Uses the radiation damping and the additional damping actually used at the grid node nearest to each
    resonance, and the system's stiffness; DOFs that do not respond at that heading and speed (roll in head
    seas) are skipped, and so are minor peaks: where the RAO around the resonance (within a bandwidth or a grid
    step of it) stays below :data:`MINOR_PEAK` of the DOF's largest amplitude at that speed over all headings
    (e.g. the roll peak of the overtaking encounter root in waves of λ/L ≈ 0.08, 2 % of the beam-sea peak).
    ``xi`` (w, h, s, 6) are the RAOs solved.
    """
    from ._solve import natural_periods

    periods = natural_periods(system.loading, system.db_speed, stiffness=system.stiffness,
                              held=system.restraints.held)
    natural = {k: 2 * np.pi / v for k, v in periods.items() if k in _OSCILLATING and np.isfinite(v)}
    b_add = np.broadcast_to(additional_damping, (*system.omega_e.shape, 6, 6))
    worst = None
    responds = _significant(xi)
    largest = np.abs(xi).max(axis=(0, 1))  # (s, 6): each DOF's largest amplitude at each speed
    for dof, h, s, root, slope in resonances(system.omega, system.heading, system.speed, natural,
                                             system.db.water_depth, system.db.g):
        if not responds[h, s, dof]:
            continue
        i = int(np.argmin(np.abs(system.omega - root)))
        b = system.radiation_damping[i, h, s, dof, dof] + b_add[i, h, s, dof, dof] + \
            system.restraints.damping[dof, dof]
        wn = natural[DOFS[dof]]
        width = _bandwidth(b, system.stiffness[dof, dof], wn, slope)
        step = _local_step(system.omega, root)
        steps = width / step
        near = np.abs(system.omega - root) <= max(width, step)
        if np.abs(xi[near, h, s, dof]).max(initial=0.0) < MINOR_PEAK * largest[s, dof]:
            continue
        if steps < STEPS_PER_BANDWIDTH and (worst is None or steps < worst[0]):
            worst = (steps, DOFS[dof], root, system.heading[h], system.speed[s], width)
    if worst is not None:
        steps, name, root, beta, u, width = worst
        warnings.warn(f"the {name} resonance at ω = {root:.4g} rad/s (heading {np.rad2deg(beta):.4g}°, speed "
                      f"{u:.4g} m/s) has a half-power bandwidth of {width:.3g} rad/s, only {steps:.2g} steps of the "
                      f"solve grid (fewer than {STEPS_PER_BANDWIDTH}); the peak and its statistics are "
                      "under-resolved: solve with refine=True (the default; its point budget may be spent on other "
                      "peaks) or pass omegas= with finer steps around this frequency", SeakeepWarning,
                      stacklevel=stacklevel)
