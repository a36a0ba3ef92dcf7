"""Self-consistent limiting wave heights: the RAO linearised in the very sea state at the limit.

:func:`~seakeep_core.criteria.limiting_hs` scales one set of RAOs to every Hs — exact for linear
damping, but with amplitude-dependent (Ikeda) roll damping the RAO itself depends on Hs. Here, per
criterion c, period T, ship heading ψ and speed U, the limit H solves

    H = h_c(H),   h_c(H) = the linear limit of c with the roll damping linearised in the sea (H, T)

(utilisation H / h_c(H) = 1). Utilisation rises with H, so the root is unique; it is bracketed by
expanding from the one-linearisation value and found by a vectorised Illinois iteration on all
cells at once. Each h_c(H) evaluation holds the inner stochastic linearisation (σ_φ̇ = F(σ_φ̇) in
that sea state), element-wise through the low-rank update of one factorised solve and the unit-Hs
sea states projected once onto the RAO headings. Responses enter through their transfer, affine in
the motions, identified once by probing each response with unit motions.

The seas are long-crested (as SKP's tables): each ship heading sees one relative wave heading,
β = wave_direction − ψ, which is a column of the solve.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import attrs
import numpy as np
import xarray as xr

from .._suggest import did_you_mean
from ..errors import ConvergenceError, InputError
from ._limiting import SKP_PERIODS, STEEPNESS, _check_units, as_criteria, steepness_limit

_ROLL = 3


def _responses(responses) -> dict:
    from ..responses import Response

    items = (responses,) if isinstance(responses, Response) else tuple(responses or ())
    if not items or not all(isinstance(r, Response) for r in items):
        raise InputError(f"responses must be Response objects (seakeep_core.response(...)), got {responses!r}")
    out = {r.key: r for r in items}
    if len(out) != len(items):
        raise InputError(f"response labels must be unique, got {[r.key for r in items]}")
    return out


def _affine_maps(responses: Sequence, template) -> tuple[np.ndarray, np.ndarray]:
    """Transfers as T = T0 + Σ_d L_d ξ_d (the response contract: linear in the motions), by probing with unit
    motions: (T0 (n_r, w, h, s), L (n_r, w, h, s, 6))."""
    shape = template.data.shape

    def transfer(response, xi):
        return response.transfer(attrs.evolve(template, data=template.data.copy(data=xi))).values

    t0, lin = [], []
    for r in responses:
        base = transfer(r, np.zeros(shape, complex))
        cols = []
        for d in range(6):
            unit = np.zeros(shape, complex)
            unit[..., d] = 1.0
            cols.append(transfer(r, unit) - base)
        t0.append(base)
        lin.append(np.stack(cols, axis=-1))
    return np.stack(t0), np.stack(lin)


class _Cells:
    """h_c(H) for all (criterion, period, heading, speed) cells: inner linearisation, then the linear limits."""

    def __init__(self, crits, resp_index, t0, lin, lowrank, projection, fixed_xi, tolerance, max_iterations):
        self.crits, self.lowrank, self.projection, self.fixed_xi = crits, lowrank, projection, fixed_xi
        self.t0 = t0[resp_index]  # (c, w, k, s)
        self.lin = lin[resp_index]  # (c, w, k, s, 6)
        self.tolerance, self.max_iterations = tolerance, max_iterations
        self.orders = projection.orders

    def _roll_std(self, hs, sd, ratio):
        roll = self.lowrank.response(sd[:, :, None], (sd * ratio)[:, :, None], dofs=[_ROLL])[..., 0]
        m = self.projection.moments(roll[:, :, None])  # (c, p, k, s, n)
        m0 = np.maximum(m[..., self.orders.index(0)], 0.0) * hs**2
        m2 = np.maximum(m[..., self.orders.index(2)], 0.0) * hs**2
        out = np.sqrt(m2)
        return out, np.where(out > 0, np.sqrt(m0) / np.where(out > 0, out, 1.0), 1.0)

    def limits(self, hs: np.ndarray) -> np.ndarray:
        """h_c(H) [m] for trial heights ``hs`` (c, p, k, s)."""
        from ..motions._linearise import solve_fixed_point

        if self.lowrank is None:
            xi = np.broadcast_to(self.fixed_xi, (*hs.shape[:2], *self.fixed_xi.shape))
        else:
            state = {"ratio": np.ones(hs.shape)}

            def evaluate(sd):
                out, state["ratio"] = self._roll_std(hs, sd, state["ratio"])
                return out

            sd, _, ok = solve_fixed_point(evaluate, hs.shape, tolerance=self.tolerance * 1e-2,
                                                   max_iterations=self.max_iterations)
            if not np.all(ok):
                raise ConvergenceError(f"stochastic linearisation did not converge in {self.max_iterations} "
                                       "iterations while computing self-consistent limiting wave heights")
            xi = self.lowrank.response(sd[:, :, None], (sd * state["ratio"])[:, :, None])  # (c, p, w, k, s, 6)
        transfer = self.t0[:, None] + np.einsum("cwksd,cpwksd->cpwks", self.lin, xi)
        m = self.projection.moments(transfer[:, :, None])  # (c, p, k, s, n)
        return np.stack([crit.limiting_hs({n: m[c, ..., i] for i, n in enumerate(self.orders)})
                         for c, crit in enumerate(self.crits)])


def _solve_heights(cells: _Cells, shape, *, tolerance: float, max_iterations: int, progress) -> np.ndarray:
    """H = h(H) per cell: bracket by expansion from the one-linearisation value, then Illinois."""
    total = max_iterations
    x = cells.limits(np.ones(shape))  # the limit linearised at Hs = 1 m: a first estimate
    never = ~np.isfinite(x)  # the response is zero: no limit at any Hs
    x = np.where(never, 1.0, x)
    fx = cells.limits(x) - x
    lo, flo = np.where(fx >= 0, x, np.nan), np.where(fx >= 0, fx, np.nan)  # f(lo) ≥ 0 ≥ f(hi)
    hi, fhi = np.where(fx <= 0, x, np.nan), np.where(fx <= 0, fx, np.nan)
    trial = x
    for _ in range(60):
        miss_hi, miss_lo = np.isnan(hi) & ~never, np.isnan(lo) & ~never
        if not (miss_hi.any() or miss_lo.any()):
            break
        trial = np.where(miss_hi, trial * 1.25, np.where(miss_lo, trial / 1.25, trial))
        ft = cells.limits(trial) - trial
        for miss in (miss_hi, miss_lo):
            lo, flo = np.where(miss & (ft >= 0), trial, lo), np.where(miss & (ft >= 0), ft, flo)
            hi, fhi = np.where(miss & (ft <= 0), trial, hi), np.where(miss & (ft <= 0), ft, fhi)
    lo, flo, hi, fhi = (np.where(never, 1.0, v) for v in (lo, flo, hi, fhi))
    done = never | (np.abs(flo) <= tolerance * lo) | (np.abs(fhi) <= tolerance * hi)
    x = np.where(np.abs(flo) <= np.abs(fhi), lo, hi)
    last = np.zeros(shape)
    for iteration in range(max_iterations):
        if progress is not None:
            progress(iteration, total)
        if np.all(done):
            break
        step = np.where(flo != fhi, (lo * fhi - hi * flo) / np.where(flo != fhi, fhi - flo, 1.0), lo)
        x = np.where(done, x, step)
        fx = cells.limits(x) - x
        done = done | (np.abs(fx) <= tolerance * x)
        up = fx > 0
        fhi = np.where(up & (last == 1), 0.5 * fhi, fhi)
        flo = np.where(~up & (last == -1), 0.5 * flo, flo)
        lo, flo = np.where(up, x, lo), np.where(up, fx, flo)
        hi, fhi = np.where(up, hi, x), np.where(up, fhi, fx)
        last = np.where(up, 1, -1)
    if not np.all(done):
        raise ConvergenceError(f"self-consistent limiting wave heights did not converge in {max_iterations} "
                               f"iterations (relative tolerance {tolerance})")
    return np.where(never, np.inf, x)


def limiting_hs_consistent(criteria, responses, hydrodb, loading, *, damping, periods=SKP_PERIODS,
                           spectrum="issc", period_kind: str = "tp", ship_headings=np.pi, speeds=(0.0,),
                           wave_direction: float = 0.0, omegas=None, speed_method: str = "stf",
                           steepness: float | None = 0.1, steepness_tp_ratio: float | None = None, g: float = 9.81,
                           tolerance: float = 1e-4, max_iterations: int = 60, refine: bool = True,
                           energy_tolerance: float = 1e-2,
                           progress: Callable[[int, int], None] | None = None) -> xr.Dataset:
    """Limiting significant wave heights with the RAO stochastically linearised in each limiting sea state.

    Parameters
    ----------
    criteria : CriteriaPack, Criterion or list of Criterion
        What must be satisfied.
    responses : sequence of Response
        The responses the criteria name (``seakeep_core.response(...)``), by label.
    hydrodb, loading, damping
        As for :func:`seakeep_core.solve_motions`; ``damping`` may hold amplitude-dependent models.
    periods : array_like
        Spectral periods [s], increasing (default :data:`SKP_PERIODS`).
    spectrum : str
        Registered spectrum built as ``spectrum(name, hs=…, <period_kind>=T)``.
    period_kind : {"tp", "tz", "t1"}
        The spectrum parameter the periods are.
    ship_headings : float or array_like
        Ship headings ψ [rad]; each sees the long-crested sea at β = ``wave_direction`` − ψ.
    speeds : array_like
        Ship speeds [m/s].
    wave_direction : float
        Propagation direction of the waves [rad].
    omegas, speed_method, refine
        Frequency grid [rad/s], forward-speed method and refinement around resonances of the solve (as
        :func:`solve_motions`); the unit-Hs spectra are integrated on the same grid.
    steepness, steepness_tp_ratio, g
        Wave-steepness limit as in :func:`limiting_hs`.
    tolerance : float
        Relative tolerance on H − h(H).
    max_iterations : int
        Iterations of the outer (wave height) iteration.
    energy_tolerance : float
        Warn when the RAOs' frequency grid holds less than 1 − this fraction of a spectrum's variance (as
        :func:`unit_hs_moments`).
    progress : callable, optional
        ``progress(done, total)`` after each outer iteration.

    Returns
    -------
    xarray.Dataset
        As :func:`limiting_hs`: ``limiting_hs`` [m], ``governing`` and ``criterion_limiting_hs`` [m] over
        ``(period, ship_heading, speed[, criterion])``; ``attrs["limiting_hs_method"] =
        "self-consistent"``.
    """
    from ..motions._lowrank import LowRankSystem
    from ..motions._projection import SeaProjection
    from ..motions._solve import prepare_system
    from ..statistics._inputs import angles
    from ..statistics._skp import unit_hs_sea_states

    crits, attrs_ = as_criteria(criteria)
    keys = [c.key for c in crits]
    if len(set(keys)) != len(keys):
        raise InputError(f"criteria ids must be unique; repeated: {sorted({k for k in keys if keys.count(k) > 1})}")
    by_label = _responses(responses)
    labels = list(by_label)
    for crit in crits:
        if crit.response not in by_label:
            raise InputError(f"criterion {crit.key!r} names response {crit.response!r}, which is not among the "
                             f"responses {labels}{did_you_mean(crit.response, labels)}")
        _check_units(crit, by_label[crit.response].units or None)
    if period_kind not in ("tp", "tz", "t1"):
        raise InputError(f"period_kind must be 'tp', 'tz' or 't1', got {period_kind!r}")
    if not (tolerance > 0 and int(max_iterations) >= 1):
        raise InputError(f"tolerance must be > 0 and max_iterations >= 1, got {tolerance!r}, {max_iterations!r}")
    psi = angles(ship_headings, "ship_headings")
    beta = np.mod(float(wave_direction) - psi, 2 * np.pi)
    order = np.argsort(beta)
    if np.any(np.diff(beta[order]) < 1e-9):
        raise InputError(f"ship_headings repeat (modulo 360°): {np.rad2deg(psi).tolist()} deg")
    system, _, varying, b_fixed = prepare_system(hydrodb, loading, damping=damping, speeds=speeds,
                                                 headings=beta[order], omegas=omegas, speed_method=speed_method,
                                                 refine=refine)
    sea, periods = unit_hs_sea_states(periods, spectrum=spectrum, period_kind=period_kind, omega=system.omega,
                                      wave_direction=float(wave_direction), energy_tolerance=energy_tolerance)
    if np.any(np.diff(periods) <= 0):
        raise InputError(f"periods must be increasing, got {periods.tolist()}")
    orders = tuple(sorted({0, 2} | {int(n) for c in crits for n in c.required_orders}))
    projection = SeaProjection(system.omega, system.heading, system.speed, sea, psi[order], g=system.db.g,
                               water_depth=system.db.water_depth, orders=orders)
    template = system.to_rao(np.zeros((*system.omega_e.shape, 6), complex))
    used = sorted({c.response for c in crits})
    t0, lin = _affine_maps([by_label[k] for k in used], template)
    lowrank = LowRankSystem(system, b_fixed, varying) if varying else None
    fixed_xi = system.solve(b_fixed) if lowrank is None else None
    cells = _Cells(crits, [used.index(c.response) for c in crits], t0, lin, lowrank, projection, fixed_xi,
                   tolerance, max_iterations)
    shape = (len(crits), periods.size, psi.size, system.speed.size)
    heights = _solve_heights(cells, shape, tolerance=tolerance, max_iterations=int(max_iterations),
                             progress=progress)
    heights = np.moveaxis(heights[:, :, np.argsort(order)], 0, -1)  # (p, ψ, s, c) in the caller's order
    return _dataset(heights, keys, periods, psi, system.speed, period_kind, steepness, steepness_tp_ratio, g,
                    {**attrs_, "limiting_hs_method": "self-consistent",
                     "damping_models": ", ".join(m.name for m in varying) or "none"})


def _dataset(heights, keys, periods, psi, speeds, kind, steepness, tp_ratio, g, attrs_) -> xr.Dataset:
    keys = list(keys)
    if steepness is not None:
        if not steepness > 0:
            raise InputError(f"steepness must be > 0 (e.g. 0.1) or None, got {steepness!r}")
        ratio = tp_ratio if tp_ratio is not None else (1.0 if kind == "tp" else None)
        if ratio is None:
            raise InputError(f"the period grid is {kind!r}: give steepness_tp_ratio = Tp/{kind} of the spectra "
                             "for the steepness limit, or steepness=None")
        steep = np.broadcast_to(steepness_limit(periods, steepness, ratio, g)[:, None, None, None],
                                (*heights.shape[:3], 1))
        heights = np.concatenate([heights, steep], axis=-1)
        keys.append(STEEPNESS)
    lowest = heights.min(axis=-1)
    governing = np.where(np.isfinite(lowest), np.asarray(keys)[np.argmin(heights, axis=-1)], "none")
    dims = ("period", "ship_heading", "speed")
    coords = {"period": ("period", periods, {"units": "s", "period_kind": kind}),
              "ship_heading": ("ship_heading", psi, {"units": "rad", "long_name": "ship heading"}),
              "speed": ("speed", np.asarray(speeds, float), {"units": "m/s", "long_name": "ship speed"}),
              "criterion": ("criterion", np.asarray(keys, dtype=str))}
    long = "limiting significant wave height (RAO linearised in each limiting sea state)"
    return xr.Dataset(
        {"limiting_hs": (dims, lowest, {"units": "m", "long_name": long}),
         "governing": (dims, governing.astype(str), {"long_name": "governing criterion"}),
         "criterion_limiting_hs": ((*dims, "criterion"), heights,
                                   {"units": "m", "long_name": long + " per criterion"})},
        coords=coords, attrs={**attrs_, "period_kind": kind,
                              "steepness": "none" if steepness is None else float(steepness)})
