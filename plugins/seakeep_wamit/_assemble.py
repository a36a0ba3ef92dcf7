"""Turn parsed WAMIT tables into arrays for one body, and scale them to SI (formats.md §4.2–4.4).

WAMIT's normalisation with the length scale L = ULEN (WAMIT manual ch. 4):
A = Ā ρ L^k, B = B̄ ρ ω L^k with k = 3 (i, j ≤ 3), 4 (mixed), 5 (i, j ≥ 4);
X = X̄ ρ g L^m with m = 2 (i ≤ 3), 3 (i ≥ 4); C = C̄ ρ g L^k with k = 2 + [i ≥ 4] + [j ≥ 4];
motion RAO ξ = ξ̄ / L^n with n = 0 (i ≤ 3), 1 (i ≥ 4).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seakeep_core import HydroDBError

from ._numeric import Table, check_unique, first_column_omega

_ROT = np.arange(6) >= 3
#: exponents of L, indexed by 0-based DOF
K_AB = 3 + _ROT[:, None].astype(int) + _ROT[None, :]
K_C = 2 + _ROT[:, None].astype(int) + _ROT[None, :]
K_F = 2 + _ROT.astype(int)
K_RAO = _ROT.astype(int)


@dataclass(frozen=True)
class Scale:
    """Dimensional constants and the meaning of the first column."""

    rho: float
    g: float
    ulen: float
    water_depth: float
    iperout: int

    def omega(self, table: Table) -> np.ndarray:
        """Frequency [rad/s] of each row of ``table``."""
        return first_column_omega(table, self.iperout, self.g, self.ulen, self.water_depth)


@dataclass(frozen=True)
class Radiation:
    """Dimensional radiation coefficients of one body, ``[ω, influenced, radiating]``."""

    omega: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    added_mass_zero: np.ndarray | None
    added_mass_inf: np.ndarray | None


#: Largest number of bodies accepted (a corrupt mode index must not size the arrays).
MAX_BODIES = 1000


def n_bodies(table: Table, columns: tuple[int, ...]) -> int:
    """Number of bodies implied by the largest mode index (I = 6(b−1) + k, at most ``6 MAX_BODIES``)."""
    largest = max(int(table.integers(c, "mode index", maximum=6 * MAX_BODIES).max()) for c in columns)
    return (largest + 5) // 6


def _modes(table: Table, columns: tuple[int, ...], body: int) -> tuple[Table, list[np.ndarray]]:
    """Rows whose mode indices all belong to ``body`` (1-based) and their 0-based DOF indices."""
    idx = [table.integers(c, "mode index", maximum=6 * MAX_BODIES) for c in columns]
    low = 6 * (body - 1)
    keep = np.logical_and.reduce([(i > low) & (i <= low + 6) for i in idx])
    return table.select(keep), [i[keep] - low - 1 for i in idx]


def radiation(table: Table, scale: Scale, body: int, transposed: bool) -> Radiation:
    """Added mass and damping from a ``.1`` table; omitted elements are zero.

    With ``transposed`` the file's I is the radiating and J the influenced DOF (Capytaine's
    exporter, formats.md §4.7); otherwise WAMIT's A_IJ = force in I due to motion in J.
    """
    t, (i, j) = _modes(table, (1, 2), body)
    if not len(t.lines):
        raise HydroDBError(f"{table.path}: no rows for body {body}")
    if transposed:
        i, j = j, i
    w = scale.omega(t)
    finite = np.isfinite(w) & (w > 0)
    short = np.flatnonzero(finite & (t.ncols < 5))
    if short.size:
        raise HydroDBError(f"{t.where(short[0])}: a finite period needs 5 columns (PER I J A B), got 4")
    grid = np.unique(w[finite])
    if not grid.size:
        raise HydroDBError(f"{table.path}: no finite periods (only the ω = 0 / ∞ limits)")
    p = np.searchsorted(grid, w[finite])
    fin = t.select(finite)
    check_unique((p * 6 + i[finite]) * 6 + j[finite], fin, "PER I J entry")
    factor = scale.rho * scale.ulen ** K_AB
    added, damping = np.zeros((grid.size, 6, 6)), np.zeros((grid.size, 6, 6))
    added[p, i[finite], j[finite]] = fin.values[:, 3]
    damping[p, i[finite], j[finite]] = fin.values[:, 4]
    limits = []
    for mask in (w == 0, np.isinf(w)):
        if not mask.any():
            limits.append(None)
            continue
        check_unique(i[mask] * 6 + j[mask], t.select(mask), "PER I J entry")
        m = np.zeros((6, 6))
        m[i[mask], j[mask]] = t.values[mask, 3]
        limits.append(m * factor)
    return Radiation(grid, added * factor, damping * factor * grid[:, None, None], *limits)


def wave_table(table: Table, scale: Scale, body: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """ω grid [rad/s], BETA grid [deg] and the complex non-dimensional values (ω, β, DOF).

    Rows at the ω = 0 / ∞ limits are ignored; every (period, heading) pair must be present and
    Mod must agree with |Re + i Im| (a check against corrupt lines).
    """
    t, (i,) = _modes(table, (2,), body)
    w = scale.omega(t) if len(t.lines) else np.empty(0)
    keep = np.isfinite(w) & (w > 0)
    t, i, w = t.select(keep), i[keep], w[keep]
    if not len(t.lines):
        raise HydroDBError(f"{table.path}: no rows at finite periods for body {body}")
    beta = t.values[:, 1]
    grid_w, p = np.unique(w, return_inverse=True)
    grid_b, q = np.unique(beta, return_inverse=True)
    check_unique((p * grid_b.size + q) * 6 + i, t, "PER BETA I entry")
    present = np.zeros((grid_w.size, grid_b.size), bool)
    present[p, q] = True
    if not present.all():
        a, b = np.argwhere(~present)[0]
        raise HydroDBError(f"{table.path}: no rows for ω = {grid_w[a]:.6g} rad/s (period "
                           f"{2 * np.pi / grid_w[a]:.6g} s) at BETA = {grid_b[b]:g} deg; expected a row "
                           f"for every period × heading")
    mod, value = t.values[:, 3], t.values[:, 5] + 1j * t.values[:, 6]
    off = np.abs(np.abs(value) - mod) > 1e-4 * np.maximum(mod, np.abs(value)) + 1e-7 * np.max(mod)
    if off.any():
        row = int(np.flatnonzero(off)[0])
        raise HydroDBError(f"{t.where(row)}: Mod = {mod[row]:.7g} does not match |Re + i Im| = "
                           f"{abs(value[row]):.7g}; the line is corrupt")
    out = np.zeros((grid_w.size, grid_b.size, 6), complex)
    out[p, q, i] = value
    return grid_w, grid_b, out


def hydrostatics(table: Table, body: int) -> np.ndarray:
    """Non-dimensional restoring matrix C̄ (6, 6) of ``body`` from a ``.hst`` table."""
    t, (i, j) = _modes(table, (0, 1), body)
    check_unique(i * 6 + j, t, "I J entry")
    c = np.zeros((6, 6))
    c[i, j] = t.values[:, 2]
    return c
