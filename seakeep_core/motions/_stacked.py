"""Several loading conditions / damping sets that differ only in M and B, solved in one stacked linear solve.

Values of a parameter that enters only the mass matrix (radii of gyration, a horizontal COG shift) or only the
additional damping (a fraction of critical, an absolute damping, the bilge keel of an Ikeda model) leave the
database, the frequency grid, the restoring and the excitation unchanged. Their equations of motion

    (C − ωe²(M_k + A) + iωe(B + B_add,k)) ξ_k = F,    k = 1 … K

are stacked on a leading axis and solved by one broadcast :func:`numpy.linalg.solve`. Amplitude-dependent
damping (Ikeda) is linearised for all K at once: the factorisation with the fixed damping (Woodbury,
:mod:`._lowrank`) is one stacked solve, and the σ_φ̇ fixed point of :func:`._linearise.solve_fixed_point`
iterates over the (K, heading, speed) array (each evaluation forms the roll moments value by value: element-wise
work that stacking would only make larger in memory); an element stops moving when it meets the same relative
tolerance as the single solve, so each value converges exactly as it would alone (values converge at
different iterations; the converged ones are evaluated at their root again, which leaves them unchanged).

Each value keeps its own damping models and loading (its own fraction-of-critical damping B = 2ζ√((M + A)C),
its own Ikeda inputs), its checks and its thin-peak warning; the result is a list of :class:`MotionRAO`
equal, to rounding, to :func:`~seakeep_core.solve_motions` of each value on the same ``omegas``.
"""

from __future__ import annotations

import copy

import numpy as np

from ..errors import ConvergenceError, InputError
from ._solve import DEFAULT_CHECKS, _as_models


def _view(system, loading, mass):
    """``system`` with another loading condition and mass matrix (the same arrays otherwise, not copied)."""
    out = copy.copy(system)
    out.loading, out.mass = loading, mass
    return out


def _solve_stack(system, impedances, rhs) -> np.ndarray:
    """Z_k⁻¹ · rhs for the stack Z (K, w, h, s, 6, 6): one solve (K moved behind the speed axis, so that an
    error names ω, heading and speed)."""
    z = np.moveaxis(impedances, 0, 3)  # (w, h, s, K, 6, 6)
    b = np.broadcast_to(rhs[..., None, :, :], (*z.shape[:4], *rhs.shape[-2:]))
    return np.moveaxis(system.solve_many(z, b), 3, 0)


def solve_stacked(hydrodb, loadings, dampings, *, omegas, speeds=(0.0,), headings=None, sea_state=None,
                  roll_amplitude=None, speed_method: str = "stf", tolerance: float = 1e-4,
                  max_iterations: int = 50, checks=DEFAULT_CHECKS, restrained=(), external_stiffness=None,
                  external_damping=None, external_point=None, warn: bool = True) -> list:
    """Motion RAOs of K models that share the database, grid and restoring, in one stacked solve.

    Parameters
    ----------
    hydrodb : HydroDB
        The database (as :func:`~seakeep_core.solve_motions`).
    loadings : sequence of LoadingCondition
        One per model; they must give the same restoring matrix (else :class:`InputError`: solve them
        one by one).
    dampings : sequence of (sequence of DampingModel)
        One damping set per model (the same length as ``loadings``).
    omegas : array_like
        The common frequency grid [rad/s] (no per-model refinement: see
        :func:`seakeep_core.tuning.common_grid`).
    speeds, headings, sea_state, roll_amplitude, speed_method, tolerance, max_iterations, checks, restrained,
    external_stiffness, external_damping, external_point
        As :func:`~seakeep_core.solve_motions` (in SI; ``checks`` enforced on every loading).
    warn : bool
        Emit each model's thin-peak :class:`SeakeepWarning` as its own solve would.

    Returns
    -------
    list of MotionRAO
        In the order of ``loadings``; ``info["iterations"]`` of a linearised solve is the stack's count.
    """
    from .._arguments import SPEED_TOLERANCE, grid_argument
    from ._linearise import _sea_state_name
    from ._resonance import warn_thin_peaks
    from ._solve import _damping_array, prepare_system

    # the same normalisation as solve_motions: sorted speeds, headings wrapped into [0, 2π) and sorted
    speeds = grid_argument("speeds", np.atleast_1d(np.asarray(speeds, dtype=float)), tolerance=SPEED_TOLERANCE,
                           unit="m/s")
    if headings is not None:
        headings = grid_argument("headings", np.atleast_1d(np.asarray(headings, dtype=float)), tolerance=1e-9,
                                 unit="rad", periodic=True)
    loadings, dampings = list(loadings), [_as_models(d) for d in dampings]
    if not loadings or len(loadings) != len(dampings):
        raise InputError(f"solve_stacked needs as many damping sets as loadings (> 0), got {len(loadings)} "
                         f"loadings and {len(dampings)} damping sets")
    restraints = {"restrained": restrained, "external_stiffness": external_stiffness,
                  "external_damping": external_damping, "external_point": external_point}
    system, *_ = prepare_system(hydrodb, loadings[0], damping=dampings[0], speeds=speeds, headings=headings,
                                omegas=omegas, speed_method=speed_method, restraints=restraints, refine=False,
                                checks=checks)
    db = system.db
    views, fixed, varying = [], [], []
    for k, (loading, models) in enumerate(zip(loadings, dampings, strict=True)):
        if k and checks is not None:
            checks.enforce(loading, db, held=system.restraints.held_names)
        view = _view(system, loading, loading.mass_matrix(db.reference_point, db.rho))
        if k and not np.array_equal(view._stiffness(loading, db), system.stiffness):
            raise InputError(f"solve_stacked: loading {k} ({loading.name}) changes the restoring matrix; models "
                             "that differ in stiffness are solved one by one")
        ctx = view.context()
        fixed.append(sum((m.damping(ctx) for m in models if not m.amplitude_dependent), np.zeros((1, 1, 1, 6, 6))))
        varying.append([m for m in models if m.amplitude_dependent])
        views.append(view)
    shape = (len(views), *system.omega_e.shape, 6, 6)
    names = [[m.name for m in models] for models in dampings]

    def impedances(dampings_k):
        return np.stack([np.broadcast_to(v.impedance(b), shape[1:]) for v, b in zip(views, dampings_k, strict=True)])

    if not any(varying):
        xi = _solve_stack(system, impedances(fixed), system.excitation[..., None])[..., 0]
        raos = [v.to_rao(x, damping=_damping_array(v, b) if ms else None, info={"damping_models": n})
                for v, x, b, n, ms in zip(views, xi, fixed, names, dampings, strict=True)]
        totals = fixed
    elif not all(varying):
        raise InputError("solve_stacked: either every model or none has amplitude-dependent damping")
    elif sea_state is None:
        if roll_amplitude is None or not roll_amplitude > 0:
            raise InputError("amplitude-dependent damping needs sea_state= or roll_amplitude= > 0 [rad]")
        totals = [b + sum(m.damping(v.context(roll_amplitude=np.asarray(float(roll_amplitude)))) for m in ms)
                  for v, b, ms in zip(views, fixed, varying, strict=True)]
        xi = _solve_stack(system, impedances(totals), system.excitation[..., None])[..., 0]
        raos = [v.to_rao(x, damping=_damping_array(v, b), info={"damping_models": n,
                                                               "roll_amplitude": float(roll_amplitude)})
                for v, x, b, n in zip(views, xi, totals, names, strict=True)]
    else:
        sigma, roll_std, iterations = _linearise_stacked(system, views, fixed, varying, sea_state, tolerance,
                                                         max_iterations, _sea_state_name)
        totals = []
        for k, (v, b, ms) in enumerate(zip(views, fixed, varying, strict=True)):
            ctx = v.context(roll_velocity_std=sigma[k][None], roll_std=roll_std[k][None])
            totals.append(b + sum(m.damping(ctx) for m in ms))
        xi = _solve_stack(system, impedances(totals), system.excitation[..., None])[..., 0]
        raos = [v.to_rao(x, damping=_damping_array(v, b),
                         info={"damping_models": n, "iterations": iterations, "roll_std": roll_std[k],
                               "roll_velocity_std": sigma[k], "sea_state": _sea_state_name(sea_state)})
                for k, (v, x, b, n) in enumerate(zip(views, xi, totals, names, strict=True))]
    if warn:
        for v, b, rao in zip(views, totals, raos, strict=True):
            warn_thin_peaks(v, b, rao.data.values, stacklevel=4)
    return raos


def _linearise_stacked(system, views, fixed, varying, sea_state, tolerance, max_iterations, sea_name):
    """σ_φ̇ (K, n_h, n_s), σ_φ (K, n_h, n_s) and the iteration count of the stacked stochastic linearisation."""
    from ._linearise import _ROLL, _mean_direction, solve_fixed_point
    from ._lowrank import LowRankSystem
    from ._projection import SeaProjection

    lowranks = [LowRankSystem(v, None, ms, solve=False) for v, ms in zip(views, varying, strict=True)]
    dofs = {lr.dofs for lr in lowranks}
    if len(dofs) != 1:
        raise InputError(f"solve_stacked: the amplitude-dependent damping acts on different DOFs per model {dofs}")
    z0 = np.stack([np.broadcast_to(v.impedance(b), (*system.omega_e.shape, 6, 6))
                   for v, b in zip(views, fixed, strict=True)])
    solution = _solve_stack(system, z0, lowranks[0].right_hand_sides())
    for lr, sol in zip(lowranks, solution, strict=True):
        lr.attach(sol)
    psi = _mean_direction(sea_state) - system.heading
    projection = SeaProjection(system.omega, system.heading, system.speed, sea_state, psi, g=system.db.g,
                               water_depth=system.db.water_depth)
    shape = (len(views), system.heading.size, system.speed.size)
    ratio = np.ones(shape)  # σ_φ / σ_φ̇ of the last evaluation, per value

    def evaluate(sigma_dot):
        m = np.empty((*shape, 2))
        for k, lr in enumerate(lowranks):  # value by value: a (K, n_j, ω, β, U) roll array would not fit in cache
            sd = sigma_dot[k][:, None, None, :]
            roll = lr.response(sd, sd * ratio[k][:, None, None, :], dofs=[_ROLL])[..., 0]
            m[k] = projection.moments(roll[None])[0]  # (n_j, n_s, 2)
        sd = np.sqrt(np.maximum(m[..., 1], 0.0))
        ratio[...] = np.where(sd > 0, np.sqrt(np.maximum(m[..., 0], 0.0)) / np.where(sd > 0, sd, 1.0), 1.0)
        return sd

    sigma, iterations, converged = solve_fixed_point(evaluate, shape, tolerance=tolerance,
                                                     max_iterations=max_iterations)
    if not np.all(converged):
        k, j, s = np.argwhere(~converged)[0]
        raise ConvergenceError(
            f"stochastic linearisation of roll damping did not converge in {max_iterations} iterations for model "
            f"{k} ({views[k].loading.name}) in sea state {sea_name(sea_state)} at heading "
            f"{np.rad2deg(system.heading[j]):.1f} deg, speed {system.speed[s]:.3g} m/s (relative tolerance "
            f"{tolerance}); raise max_iterations or check the damping model")
    return sigma, sigma * ratio, int(iterations)
