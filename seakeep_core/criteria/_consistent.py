"""Self-consistent limiting wave heights: the RAO linearised in the very sea state at the limit.

:func:`~seakeep_core.criteria.limiting_hs` scales one set of RAOs to every Hs — exact for linear
damping, but with amplitude-dependent (Ikeda) roll damping the RAO itself depends on Hs. Here, per
criterion c, period T, ship heading ψ and speed U, the limit H solves

    H = h_c(H),   h_c(H) = the linear limit of c with the roll damping linearised in the sea (H, T)

(utilisation H / h_c(H) = 1); utilisation rises with H, so the root is unique. It is solved in the cell's
roll-velocity standard deviation σ instead of H: given σ the damping is known, the RAO follows by the
low-rank update of one factorised solve, and so do both the wave height H(σ) = σ / s(σ) that produces σ
(s: σ_φ̇ per unit Hs with that damping — the stochastic linearisation's fixed point, explicit) and the
criterion's linear limit h_c(σ). The root of log h_c(σ) = log H(σ) is found by safeguarded secant steps
from the limit without amplitude-dependent damping (:mod:`seakeep_core.motions._roots`, which also holds the
linearisation's Illinois iteration) on all cells at once, each evaluation element-wise. Responses enter
through their transfer, affine in the motions, identified once by probing each response with unit motions.

Long-crested seas (as SKP's tables, the default): each ship heading sees one relative wave heading,
β = wave_direction − ψ, which is a column of the solve. Short-crested seas (``spreading=``): the RAOs are
solved on a heading grid round the circle and each cell's damping acts on every heading its spread sea
reaches, as in :func:`~seakeep_core.solve_motions` with a sea state.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import attrs
import numpy as np
import xarray as xr

from .._suggest import did_you_mean
from ..errors import InputError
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
    """Per (criterion, period, ship heading, speed) cell, as functions of the cell's roll-velocity std σ_φ̇:
    the wave height H(σ) = σ / s(σ) that produces σ with the damping linearised at σ (s: σ_φ̇ per unit Hs),
    and the linear limit h_c(σ) of the criterion with that damping.

    Transfers are affine in the low-rank update y of the varying DOFs (ξ = ξ0 − G y, :mod:`._lowrank`), so
    T = A − L y with A, L identified once; an evaluation is element-wise over (cell, ω, heading).
    Long-crested (``diagonal``): ship heading j sees only the solve's column j. Short-crested: the damping of
    cell j acts on every heading, and the cells are evaluated one criterion at a time to bound the memory.
    """

    def __init__(self, crits, resp_index, t0, lin, lowrank, projection, fixed_xi, diagonal):
        self.crits, self.lowrank, self.projection, self.diagonal = crits, lowrank, projection, diagonal
        self.orders = projection.orders
        if lowrank is None:
            self.a = (t0 + np.einsum("rwhsd,whsd->rwhs", lin, fixed_xi))[resp_index]
            self.l = None
        else:
            self.a = (t0 + np.einsum("rwhsd,whsd->rwhs", lin, lowrank.xi0))[resp_index]  # (c, w, h, s)
            self.l = np.einsum("rwhsd,whsdn->rwhsn", lin, lowrank.g)[resp_index]  # (c, w, h, s, n)
            self.roll_xi0, self.roll_g = lowrank.xi0[..., _ROLL], lowrank.g[..., _ROLL, :]  # roll = ξ0 − G y
        self.ratio = None  # σ_φ / σ_φ̇ per cell from the last evaluation
        self.limit = None  # h_c(σ) [m] per cell from the last evaluation

    def _stats(self, values):
        """Cell statistics (c, p, j, s) shaped to broadcast against the solve grid (w, h, s)."""
        return values[:, :, None] if self.diagonal else values[:, :, :, None, None]

    def _moments(self, transfer):
        """Unit-Hs moments (…, p, j, s, n) of transfers (…, p, w, h, s) long-crested, (…, p, j, w, h, s) spread."""
        return self.projection.moments(transfer[:, :, None] if self.diagonal else transfer)

    def _criterion(self, c, sigma, ratio):
        """(h_c [m], s(σ) per unit Hs [rad/s/m], σ_φ/σ_φ̇ [s]) for criterion c's cells (p, j, s)."""
        crit = self.crits[c]
        if self.lowrank is None:  # linear damping: the transfer does not depend on σ
            lead = sigma.shape[1:2] if self.diagonal else sigma.shape[1:3]
            m = self._moments(np.broadcast_to(self.a[c], (*lead, *self.a.shape[1:]))[None])[0]
            h = crit.limiting_hs({n: m[..., i] for i, n in enumerate(self.orders)})
            return h, np.zeros(sigma.shape[1:]), np.ones(sigma.shape[1:])
        sd = self._stats(sigma[c][None])[0]
        y = self.lowrank.update(self.lowrank.damping(sd, sd * self._stats(ratio[c][None])[0]))  # (p, [j], w, h, s, n)
        transfer = self.a[c] - np.einsum("...n,...n->...", self.l[c], y)
        m = self._moments(transfer[None])[0]
        h = crit.limiting_hs({n: m[..., i] for i, n in enumerate(self.orders)})
        roll = self.roll_xi0 - np.einsum("...n,...n->...", self.roll_g, y)
        r = self._moments(roll[None])[0]
        m0 = np.maximum(r[..., self.orders.index(0)], 0.0)
        m2 = np.maximum(r[..., self.orders.index(2)], 0.0)
        rate = np.sqrt(m2)
        return h, rate, np.where(rate > 0, np.sqrt(m0) / np.where(rate > 0, rate, 1.0), 1.0)

    def evaluate(self, sigma: np.ndarray):
        """h_c(σ) [m], s(σ) [rad/s per m of Hs] and σ_φ/σ_φ̇ for roll-velocity stds ``sigma`` (c, p, j, s)."""
        ratio = np.ones(sigma.shape) if self.ratio is None else self.ratio
        parts = [self._criterion(c, sigma, ratio) for c in range(len(self.crits))]
        h, rate, self.ratio = (np.stack(v) for v in zip(*parts, strict=True))
        self.limit = h
        return h, rate


_EPS = 1e-9  # rad/s: the roll-velocity std at which the varying damping is (nearly) absent


def _solve_heights(cells: _Cells, shape, *, tolerance: float, max_iterations: int, progress) -> np.ndarray:
    """The consistent H per cell: the root in x = log σ of f(x) = log h_c(σ) − log H(σ), H(σ) = σ / s(σ).

    Given σ the damping is known, so H(σ) is explicit (no inner iteration) and each evaluation is one
    element-wise update. f decreases from +∞ (σ → 0: H → 0) with slope −1 where the damping does not vary, and
    exactly −1 for a criterion on roll itself (h_c s is then constant). So the root is approached by secant
    steps kept in the bracket found so far (:func:`~seakeep_core.motions._roots.secant_root`) from the limit
    without amplitude-dependent damping, the first of slope −1 (x ← x + f(x): the fixed point
    σ ← h_c(σ) s(σ), the cell's roll at its current limit).
    """
    from ..motions._roots import secant_root

    x_e = np.full(shape, np.log(_EPS))
    h_e, rate_e = cells.evaluate(np.exp(x_e))
    fixed = (cells.lowrank is None) | (rate_e <= 0) | ~np.isfinite(h_e)  # no varying damping, no roll, no limit
    if np.all(fixed):
        return h_e

    def f(x):
        h, rate = cells.evaluate(np.exp(x))
        with np.errstate(divide="ignore"):
            return np.where(fixed, 0.0, np.log(h) - x + np.log(np.where(rate > 0, rate, 1.0)))

    ones = np.where(fixed, 1.0, 0.0)
    f_e = np.log(h_e + ones) - x_e + np.log(rate_e + ones)
    x0 = np.where(fixed, x_e, np.log(np.where(fixed, 1.0, h_e * rate_e)))  # σ at h_e without varying damping
    secant_root(f, x_e, np.where(fixed, 1.0, f_e), x0, fixed, converged=lambda x, fx: np.abs(fx) <= tolerance,
                max_iterations=max_iterations, max_step=3.0, progress=progress,
                error=f"self-consistent limiting wave heights did not converge in {max_iterations} iterations "
                      f"(relative tolerance {tolerance})")
    return np.where(fixed, h_e, cells.limit)  # the last evaluation was at the roots


def limiting_hs_consistent(criteria, responses, hydrodb, loading, *, damping, periods=SKP_PERIODS,
                           spectrum="issc", period_kind: str = "tp", ship_headings=np.pi, speeds=(0.0,),
                           wave_direction: float = 0.0, omegas=None, speed_method: str = "stf",
                           steepness: float | None = 0.1, steepness_tp_ratio: float | None = None, g: float = 9.81,
                           tolerance: float = 1e-4, max_iterations: int = 60, refine: bool = True,
                           energy_tolerance: float = 1e-2, spreading=None, direction=None, headings=None,
                           restrained=(), external_stiffness=None, external_damping=None, external_point=None,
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
        :func:`solve_motions`, through the same ``prepare_system``), planned with the least damping of any sea
        state: the amplitude-dependent models at σ_φ̇ → 0, which every cell's limiting sea only widens
        (docs/motions.md); the unit-Hs spectra are integrated on the same grid.
    steepness, steepness_tp_ratio, g
        Wave-steepness limit as in :func:`limiting_hs`.
    tolerance : float
        Tolerance on |log h_c(σ) − log H(σ)| (about the relative mismatch of H and h(H)).
    max_iterations : int
        Evaluations of the root finder at most (each one element-wise update of all cells).
    spreading : Spreading, optional
        Directional spreading of the seas (``seakeep_core.spreading("cos2s", s=10)``); ``None``: long-crested.
    direction : array_like, optional
        Relative directions θ − ``wave_direction`` [rad] of the spread seas' direction grid (default 10° steps
        round the circle, as :func:`unit_hs_moments`).
    headings : array_like, optional
        Wave headings [rad] of the RAOs in short-crested seas (default the database's, mirrored to 0–2π);
        long-crested seas solve on β = ``wave_direction`` − ψ and refuse this argument.
    restrained, external_stiffness, external_damping, external_point
        Restraints of the solve: held DOFs and external 6×6 springs and dampers, as for
        :func:`seakeep_core.solve_motions`.
    energy_tolerance : float
        Warn when the RAOs' frequency grid holds less than 1 − this fraction of a spectrum's variance (as
        :func:`unit_hs_moments`).
    progress : callable, optional
        ``progress(done, total)`` before each evaluation of the root finder.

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
    if spreading is None and headings is not None:
        raise InputError("headings= is for short-crested seas (spreading=); long-crested seas solve on "
                         "wave_direction − ship_headings")
    diagonal = spreading is None  # long-crested: ship heading j sees the solve's column j only
    restraints = {"restrained": restrained, "external_stiffness": external_stiffness,
                  "external_damping": external_damping, "external_point": external_point}
    system, _, varying, b_fixed = prepare_system(hydrodb, loading, damping=damping, speeds=speeds,
                                                 headings=beta[order] if diagonal else headings, omegas=omegas,
                                                 speed_method=speed_method, restraints=restraints, refine=refine)
    sea, periods = unit_hs_sea_states(periods, spectrum=spectrum, period_kind=period_kind, omega=system.omega,
                                      spreading=spreading, direction=direction,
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
                   projection.diagonal)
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
