"""Resonances resolved by the solve grid: refine ω around each natural frequency, warn when a peak is thin.

A database's frequency grid (95 points, 0.03 rad/s steps for the shipped monohull) under-resolves a lightly
damped roll peak, whose half-power bandwidth is Δωe = 2ζωn with ζ = B ωn / (2C) (B the total damping, C the
stiffness). For every DOF with a natural frequency ωn and every heading and speed, the wave frequencies where
|ωe(ω)| = ωn (at forward speed in following seas up to three) are the resonances, each with its bandwidth in wave
frequency Δω = Δωe / |dωe/dω| from the damping at that root, heading and speed (:func:`resonance_widths`).
Those that matter (:func:`major_resonances`: the DOF responds there and the peak is not minor) and that the grid
resolves with fewer than :data:`PLAN_MARGIN` × :data:`STEPS_PER_BANDWIDTH` steps get points inside the grid's
intervals, spaced Δω / 5 across the band and graded back to the grid's step (:func:`refined_grid`). A, B and the
excitation are interpolated onto the new points as for any solve grid.

The damping planned with (docs/motions.md): by :func:`~._solve.prepare_system` (every solve, the self-consistent
limits) the radiation, external and fixed models plus the amplitude-dependent models at their least, σ_φ̇ → 0
(their damping never decreases with the motion, so every sea state's peaks are at least that wide); by
:func:`~._solve.solve_motions` in a sea state, a second plan with the damping linearised in it on the database's
grid. After the solve, :func:`warn_thin_peaks` checks every resonance with the damping actually used, by the same
widths and the same test of what matters.
"""

from __future__ import annotations

import warnings

import numpy as np

from ..conventions import DOFS, encounter_frequency
from ..errors import SeakeepWarning

#: a peak is resolved when its half-power bandwidth spans at least this many grid steps
STEPS_PER_BANDWIDTH = 4
#: the refinement refines a peak resolved with fewer than PLAN_MARGIN × STEPS_PER_BANDWIDTH steps, and judges peaks
#: minor below MINOR_PEAK / PLAN_MARGIN: the damping and RAOs it plans with are estimates of those solved
PLAN_MARGIN = 1.25
#: relative tolerance of the stochastic linearisation on the database's grid that the second plan is made with
PLAN_TOLERANCE = 1e-2
#: growth factor of the graded spacing away from a peak (the spacing grows by GROWTH − 1 per unit distance)
GROWTH = 1.3
#: at most this many points are added (× the grid size)
MAX_ADDED = 2
#: a resonance whose DOF responds below this fraction of its largest value is ignored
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


def resonance_widths(omega, heading, speed, natural_omega: dict, damping, stiffness, depth: float, g: float,
                     damping_omega=None):
    """Every resonance with its half-power bandwidth: a list of (dof index, heading index, speed index, ω, Δω).

    ``damping`` (n_w, n_h, n_s, 6) is the total diagonal damping B_ii [SI] (radiation, additional, external)
    on the wave frequencies ``damping_omega`` [rad/s] (default ``omega``), interpolated linearly in ω at each
    root; Δω [rad/s] = 2ζωn / |dωe/dω| with ζ = B_ii ωn / (2 C_ii) (:func:`resonances` on ``omega``'s range).
    """
    grid = omega if damping_omega is None else damping_omega
    out = []
    for dof, h, s, root, slope in resonances(omega, heading, speed, natural_omega, depth, g):
        b = float(np.interp(root, grid, damping[:, h, s, dof]))
        out.append((dof, h, s, root, _bandwidth(b, stiffness[dof, dof], natural_omega[DOFS[dof]], slope)))
    return out


def system_widths(system, additional_damping, omega=None) -> list:
    """:func:`resonance_widths` of a :class:`~._solve.MotionSystem` with ``additional_damping`` [SI].

    The natural frequencies of heave, roll and pitch (external springs included, held DOFs excluded), and the
    damping of the system's radiation and restraints plus ``additional_damping`` (broadcastable to
    (n_w, n_h, n_s, 6, 6) on ``system.omega``) at each root; the roots on ``omega``'s range (default the
    system's grid).
    """
    from ._solve import natural_periods

    periods = natural_periods(system.loading, system.db_speed, stiffness=system.stiffness,
                              held=system.restraints.held)
    natural = {k: 2 * np.pi / v for k, v in periods.items() if k in _OSCILLATING and np.isfinite(v)}
    if not natural:
        return []
    total = system.radiation_damping + additional_damping + system.restraints.damping
    diagonal = np.diagonal(np.broadcast_to(total, system.radiation_damping.shape), axis1=-2, axis2=-1)
    return resonance_widths(system.omega if omega is None else omega, system.heading, system.speed, natural,
                            diagonal, system.stiffness, system.db.water_depth, system.db.g,
                            damping_omega=system.omega)


def major_resonances(widths, omega, xi, minor: float = MINOR_PEAK, left_on=None) -> list:
    """The resonances of ``widths`` (:func:`resonance_widths`) whose peak may matter in the RAOs ``xi`` on ``omega``.

    ``xi`` (n_w, n_h, n_s, 6) are RAOs solved on ``omega`` [rad/s]. A resonance is left out when its DOF does not
    respond at that heading and speed (below :data:`NEGLIGIBLE` of its largest value: roll in head seas) or when
    its peak is minor: below ``minor`` of the DOF's largest amplitude at that speed over all headings.
    The peak is bounded from the grid by the largest |ξ| within max(Δω, δ) of the root (δ the local step) times
    √(1 + (δ/Δω)²), the factor by which a grid point δ/2 from the top of a resonance peak of half-power bandwidth
    Δω (|ξ|² ∝ 1/((ω − ω0)² + (Δω/2)²)) can lie below it; so a thin peak between coarse grid points is not
    taken for a minor one. With ``left_on`` (a grid [rad/s] the resonance would be left on if not refined) the
    bound is multiplied by the same factor for that grid's step: the peak is minor only if the test would also
    find it minor on a solve on ``left_on`` (what the refinement plans with: the thin-peak warning after the solve
    must agree).
    """
    responds = _significant(xi)
    largest = np.abs(xi).max(axis=(0, 1))  # (s, 6): each DOF's largest amplitude at each speed
    out = []
    for dof, h, s, root, width in widths:
        if not responds[h, s, dof]:
            continue
        step = _local_step(omega, root)
        near = np.abs(omega - root) <= max(width, step)
        top = np.abs(xi[near, h, s, dof]).max(initial=0.0)
        if width <= 0:
            out.append((dof, h, s, root, width))
            continue
        bound = top * np.sqrt(1.0 + (step / width) ** 2)
        if left_on is not None:
            bound *= np.sqrt(1.0 + (_local_step(left_on, root) / width) ** 2)
        if bound >= minor * largest[s, dof]:
            out.append((dof, h, s, root, width))
    return out


def refined_grid(omega, widths) -> np.ndarray:
    """The grid ``omega`` with points added inside its intervals around every under-resolved resonance.

    ``widths`` are the resonances with their half-power bandwidths Δω (:func:`resonance_widths`), from the
    damping the grid is planned with (those that matter: :func:`major_resonances`). A resonance whose band
    spans fewer than :data:`PLAN_MARGIN` × :data:`STEPS_PER_BANDWIDTH` steps of ``omega`` asks for a local
    spacing of Δω / (PLAN_MARGIN × STEPS_PER_BANDWIDTH) across its band, growing by :data:`GROWTH` − 1 per
    unit distance beyond it (geometric grading back to the grid's step); where several ask, the finest wins.
    Each interval of ``omega`` is split into n equal parts of the integral of 1/spacing (equidistribution:
    no part is longer than the spacing asked for in it), so the grid's own points are kept and overlapping
    resonances (48 headings × 3 speeds of encounter roots) share their points. Beyond :data:`MAX_ADDED` × the
    grid size the spacing asked for is widened alike everywhere until the points fit.
    """
    roots, bands = [], []
    for _, _, _, root, width in widths:
        if width >= PLAN_MARGIN * STEPS_PER_BANDWIDTH * _local_step(omega, root) or width <= 1e-9 * root:
            continue  # resolved, or undamped (no finite peak)
        roots.append(root)
        bands.append(width)
    if not roots:
        return omega
    key = np.unique(np.round(np.column_stack([roots, bands]), 12), axis=0)  # port and starboard roots coincide
    roots, bands = key[:, 0], key[:, 1]
    h0 = bands / (PLAN_MARGIN * STEPS_PER_BANDWIDTH)
    # where the required spacing varies: the bands and their graded flanks (out to the grid's step), and the grid
    k = np.arange(0, 40)
    flank = (bands / 2)[:, None] + h0[:, None] * (GROWTH ** k[None, :] - 1) / (GROWTH - 1)
    inner = roots[:, None] + bands[:, None] * np.linspace(-0.5, 0.5, 9)[None, :]
    uniform = (omega[:-1, None] + np.diff(omega)[:, None] * np.linspace(0.0, 1.0, 9)[None, :]).ravel()
    x = np.concatenate([uniform, inner.ravel(), (roots[:, None] - flank).ravel(), (roots[:, None] + flank).ravel()])
    x = np.unique(x[(x >= omega[0]) & (x <= omega[-1])])
    spacing = np.full(x.size, np.inf)
    for r, b, h in zip(roots, bands, h0, strict=True):
        np.minimum(spacing, h + (GROWTH - 1) * np.maximum(np.abs(x - r) - b / 2, 0.0), out=spacing)
    density = 1.0 / spacing
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (density[1:] + density[:-1]) * np.diff(x))])
    ends = np.interp(omega, x, cum)
    parts = np.diff(ends)  # ∫ 1/spacing over each interval of the grid
    factor = 1.0
    while True:
        n = np.maximum(np.ceil(parts / factor - 1e-9), 1).astype(int)
        if (n - 1).sum() <= MAX_ADDED * omega.size:
            break
        factor *= 1.25
    i = np.repeat(np.arange(n.size), n - 1)
    j = np.concatenate([np.arange(1, m) for m in n]) if i.size else np.zeros(0)
    targets = ends[i] + (ends[i + 1] - ends[i]) * j / n[i]
    return np.union1d(omega, np.interp(targets, cum, x))


def warn_thin_peaks(system, additional_damping, xi, stacklevel: int = 4) -> None:
    """SeakeepWarning when a resonance's half-power bandwidth spans fewer than 4 steps of the solve grid.

    The bandwidths are those the refinement plans with (:func:`resonance_widths`), from the damping actually
    used: ``system``'s radiation and external damping plus ``additional_damping`` (fixed and linearised models),
    interpolated at each resonance, and the system's stiffness. Resonances that do not matter are skipped as by
    :func:`major_resonances`: DOFs that do not respond at that heading and speed (roll in head seas), and minor
    peaks, below :data:`MINOR_PEAK` of the DOF's largest amplitude at that speed over all headings (e.g. the
    roll peak of the overtaking encounter root in waves of λ/L ≈ 0.08, 2 % of the beam-sea peak).
    ``xi`` (w, h, s, 6) are the RAOs solved.
    """
    worst = None
    for dof, h, s, root, width in major_resonances(system_widths(system, additional_damping), system.omega, xi):
        steps = width / _local_step(system.omega, root)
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
