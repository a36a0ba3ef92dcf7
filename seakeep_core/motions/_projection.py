"""Response moments of transfers that differ per (sea state, ship heading) cell, by sea-state projection.

The statistics kernel (:func:`seakeep_core.statistics.response_moments`) sums

    m_n = Σ_{ω, θ} |H(ω, θ − ψ, U)|² |ωe|^n v(ω, θ)

with H interpolated linearly in ω (complex) onto the sea state's frequencies and the product
|H|²|ωe|^n interpolated linearly and periodically in heading from the transfer's headings β_k. Both
interpolations are fixed weights, so the sum regroups exactly as

    m_n = Σ_{ω, k} |H(ω, β_k, U)|² |ωe(ω, β_k, U)|^n V_ψ(ω, β_k),   V_ψ(ω, β_k) = Σ_θ W[θ − ψ, k] v(ω, θ):

the sea state's variance projected once onto the transfer's headings for each ship heading ψ. When
the transfer itself depends on the cell (the RAO linearised in that cell's sea state, the stochastic
linearisation loops and the self-consistent limiting wave heights), each evaluation is then an
element-wise product over (cell, ω, k, U) instead of a kernel call per cell. Same weights as the
kernel (:mod:`seakeep_core.statistics._weights`), hence the same numbers to rounding.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ..conventions import encounter_frequency
from ..statistics._inputs import sea_state_arrays
from ..statistics._kernel import _check_energy_outside, _power_of
from ..statistics._weights import heading_weights, omega_weights


class SeaProjection:
    """A batch of sea states projected onto a transfer's (ω, heading) grid for given ship headings.

    Parameters
    ----------
    omega, heading, speed : ndarray
        The transfer's frequencies [rad/s], headings β_k [rad] (increasing in [0, 2π)) and speeds [m/s].
    sea_state : SeaState or duck-typed
        One sea state or a batch of ``n_b`` on one (ω, θ) grid [m² per cell].
    ship_heading : ndarray, shape (n_b, n_j) or (n_j,)
        Ship heading(s) ψ [rad] per sea state (the same for all when 1-D).
    g, water_depth : float
        Gravity [m/s²] and depth [m] for ωe.
    energy_tolerance : float
        Warn when more than this fraction of a sea state's variance lies outside the transfer's ω range.
    """

    def __init__(self, omega, heading, speed, sea_state, ship_heading, *, g, water_depth, orders=(0, 2),
                 energy_tolerance: float = 1e-3):
        self.orders = tuple(orders)
        w_sea, direction, variance, _ = sea_state_arrays(sea_state)
        lo, hi, t, inside = omega_weights(omega, w_sea)
        _check_energy_outside(variance, inside, omega, energy_tolerance)
        active = inside & (variance.sum(axis=(0, 2)) > 0)
        lo, hi, t, v = lo[active], hi[active], t[active], variance[:, active]  # v: (n_b, n_wa, n_d)
        psi = np.asarray(ship_heading, dtype=float)
        psi = np.broadcast_to(psi, (v.shape[0], psi.shape[-1]))
        k_lo, k_hi, k_t = heading_weights(heading, direction[None, None, :] - psi[..., None])  # (n_b, n_j, n_d)
        n_b, n_j, n_d = k_lo.shape
        weights = np.zeros((n_b, n_j, n_d, heading.size))
        b, j, d = np.indices((n_b, n_j, n_d))
        np.add.at(weights, (b, j, d, k_lo), 1.0 - k_t)
        np.add.at(weights, (b, j, d, k_hi), k_t)
        we = np.abs(encounter_frequency(w_sea[active][:, None, None], heading[None, :, None],
                                        np.asarray(speed, float)[None, None, :], water_depth, g))
        we_n = np.stack([_power_of(we, n) for n in orders], axis=-1)  # (ω_a, k, U, n)
        # long-crested with each ship heading on its own column (β_j = θ̄ − ψ_j): only k = j carries weight
        off = ~np.eye(heading.size, dtype=bool)
        self.diagonal = n_j == heading.size and not np.any(weights.any(axis=(0, 2))[off])
        if self.diagonal:
            k = np.arange(n_j)
            projected = np.einsum("bjd,bad->bja", weights[:, k, :, k].transpose(1, 0, 2), v)  # V[b, j, ω_a]
            x = np.einsum("bja,ajun->bjuna", projected, we_n).reshape(-1, t.size)
            shape = (n_b, n_j, we.shape[2], len(orders))
        else:
            projected = np.einsum("bjdk,bad->bjak", weights, v)  # V[b, j, ω_a, k] = Σ_θ W v
            x = np.einsum("bjak,akun->bjkuna", projected, we_n).reshape(-1, t.size)
            shape = (n_b, n_j, heading.size, we.shape[2], len(orders))
        # |(1−t)H_lo + t H_hi|² = (1−t)²|H_lo|² + t²|H_hi|² + 2t(1−t) Re(H_lo H̄_hi): gather the sea's
        # frequencies onto the transfer's nodes (|H|² terms) and node pairs (cross terms) once
        n_w, n_a = omega.size, t.size
        rows = np.arange(n_a)
        to_power = sp.csr_matrix(((1.0 - t) ** 2, (rows, lo)), shape=(n_a, n_w)) + \
            sp.csr_matrix((t**2, (rows, hi)), shape=(n_a, n_w))
        pair = t > 0
        to_cross = sp.csr_matrix((2.0 * t[pair] * (1.0 - t[pair]), (rows[pair], lo[pair])),
                                 shape=(n_a, max(n_w - 1, 1)))
        self.power_weights = self._gathered(x, to_power, shape)  # (b, [j,] ω, k, U, n): diagonal without j
        self.cross_weights = self._gathered(x, to_cross, shape)

    @staticmethod
    def _gathered(x, matrix, shape) -> np.ndarray:
        """(x @ matrix) as (b, j, ω, k, U, n) for x (b·j·k·U·n, ω_a) and a sparse (ω_a, ω) gather; with
        ``shape`` (b, k, U, n) (diagonal) as (b, ω, k, U, n)."""
        out = np.asarray((matrix.T @ x.T).T).reshape(*shape, matrix.shape[1])
        return np.ascontiguousarray(np.moveaxis(out, -1, 2 if len(shape) == 5 else 1))

    def moments(self, transfer: np.ndarray) -> np.ndarray:
        """Moments m_n [SI²·(rad/s)^n] of ``transfer[..., b, j, ω, k, U]`` in sea state b at ship heading j.

        ``transfer`` (on the transfer's own ω grid) broadcasts against (n_b, n_j) in its axes before
        (ω, k, U) (length 1 where it is the same for all sea states or ship headings). Returns
        ``[..., b, j, U, order]``.
        """
        if self.diagonal:  # weights (b, ω, k, U, n): the transfer's column k serves ship heading k
            if transfer.shape[-4] == 1:
                diag = transfer[..., 0, :, :, :]
            else:
                k = np.arange(transfer.shape[-2])
                diag = np.moveaxis(transfer[..., k, :, k, :], 0, -2)
            return self._contract(diag, "...bwku,bwkun->...bkun")
        lead = np.broadcast_shapes(transfer.shape[-5:-3], self.power_weights.shape[:2])
        if transfer.shape[-5:-3] != lead:
            transfer = np.broadcast_to(transfer, (*transfer.shape[:-5], *lead, *transfer.shape[-3:]))
        return self._contract(transfer, "...bjwku,bjwkun->...bjun")

    def _contract(self, transfer, subscripts) -> np.ndarray:
        re, im = transfer.real, transfer.imag
        m = np.einsum(subscripts, re * re + im * im, self.power_weights)
        if transfer.shape[-3] > 1:
            cross = re[..., :-1, :, :] * re[..., 1:, :, :] + im[..., :-1, :, :] * im[..., 1:, :, :]
            m = m + np.einsum(subscripts, cross, self.cross_weights)
        return np.maximum(m, 0.0)  # a sum of squares: clip rounding below zero
