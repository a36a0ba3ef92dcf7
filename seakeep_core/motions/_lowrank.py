"""The equations of motion re-solved for many amplitude-dependent dampings by a low-rank update.

Amplitude-dependent damping (Ikeda's roll damping) occupies a few DOFs D (roll: one). With Z0 the
impedance with the fixed damping only, G = Z0⁻¹ E_D and ξ0 = Z0⁻¹ F (one batched solve), the
Woodbury identity gives the RAO for any varying damping ΔB on D exactly:

    (Z0 + iωe E_D ΔB E_Dᵀ)⁻¹ F = ξ0 − G y,   (I + iωe ΔB G_DD) y = iωe ΔB ξ0_D,

a |D| × |D| system per cell (a division for roll alone). Each evaluation of a stochastic
linearisation, or of a trial wave height, is then element-wise instead of a 6 × 6 solve of the
whole grid per sea state.
"""

from __future__ import annotations

import numpy as np

from ..errors import PluginError


class LowRankSystem:
    """A :class:`MotionSystem` with its fixed damping factorised, for repeated varying damping.

    Parameters
    ----------
    system : MotionSystem
        The assembled equations of motion.
    fixed_damping : ndarray
        Additional damping that does not depend on the motion, broadcastable to (n_w, n_h, n_s, 6, 6).
    models : sequence of DampingModel
        The amplitude-dependent models (their :meth:`~DampingModel.sea_state_damping`).
    solve : bool
        Factorise now (default). ``False`` leaves it to the caller: :meth:`right_hand_sides` solved with
        the impedance of the fixed damping, passed to :meth:`attach` (several systems solved in one stacked
        solve, :mod:`._stacked`); ``fixed_damping`` is then not used.
    """

    def __init__(self, system, fixed_damping, models, *, solve: bool = True):
        self.system = system
        ctx = system.context()
        self.terms = [(m.name, *m.sea_state_damping(ctx)) for m in models]
        self.dofs = tuple(sorted(set().union(*(d for _, d, _ in self.terms))))
        if solve:
            self.attach(system.solve_many(system.impedance(fixed_damping), self.right_hand_sides()))

    def right_hand_sides(self) -> np.ndarray:
        """[F, e_d for d in D] (w, h, s, 6, 1 + |D|): the excitation and unit loads on the varying DOFs."""
        system = self.system
        rhs = np.zeros((*system.omega_e.shape, 6, 1 + len(self.dofs)), dtype=complex)
        rhs[..., 0] = system.excitation
        for i, dof in enumerate(self.dofs):
            rhs[..., dof, 1 + i] = 1.0
        return rhs

    def attach(self, sol: np.ndarray) -> None:
        """Take Z0⁻¹ · :meth:`right_hand_sides` (w, h, s, 6, 1 + |D|), solved by the caller or by ``__init__``."""
        system, n = self.system, len(self.dofs)
        self.xi0, self.g = sol[..., 0], sol[..., 1:]  # (w, h, s, 6), (w, h, s, 6, n)
        self.g_dd = self.g[..., self.dofs, :]  # (w, h, s, n, n)
        self.iwe = 1j * system.omega_e
        self.iwe_g = self.iwe * self.g_dd[..., 0, 0] if n == 1 else None
        self.xi0_d = np.ascontiguousarray(self.xi0[..., self.dofs[0]]) if n == 1 else None

    def damping(self, roll_velocity_std, roll_std) -> np.ndarray:
        """Varying damping block on D [SI], shape (*batch, n_w, n_h, n_s, |D|, |D|)."""
        total = 0.0
        shape = self.system.omega_e.shape
        for name, dofs, evaluate in self.terms:
            block = np.asarray(evaluate(roll_velocity_std, roll_std), dtype=float)
            if block.shape[-2:] != (len(dofs), len(dofs)) or not np.all(np.isfinite(block)):
                raise PluginError(f"damping model {name!r}: sea_state_damping returned a block of shape "
                                  f"{block.shape} (expected (..., {len(dofs)}, {len(dofs)})) or non-finite values")
            try:
                np.broadcast_shapes(block.shape[-5:-2], shape)
            except ValueError:
                raise PluginError(f"damping model {name!r}: sea_state_damping returned shape {block.shape}, "
                                  f"which does not broadcast to the grid {shape}") from None
            if dofs == self.dofs:
                total = total + block
            else:
                where = [self.dofs.index(d) for d in dofs]
                full = np.zeros((*block.shape[:-2], len(self.dofs), len(self.dofs)))
                full[(..., *np.ix_(where, where))] = block
                total = total + full
        return total

    def update(self, b):
        """y of the Woodbury update for the damping block ``b`` (*batch, w, h, s, n, n)."""
        iwe = self.iwe[..., None, None]
        xi_d = self.xi0[..., self.dofs]
        if len(self.dofs) == 1:
            c = iwe[..., 0, 0] * b[..., 0, 0]
            return (c * xi_d[..., 0] / (1.0 + c * self.g_dd[..., 0, 0]))[..., None]
        lhs = np.eye(len(self.dofs)) + iwe * b @ self.g_dd
        return np.linalg.solve(lhs, (iwe * b @ xi_d[..., None]))[..., 0]

    def response(self, roll_velocity_std, roll_std, dofs=None) -> np.ndarray:
        """RAOs ξ [m/m, rad/m] with the damping at the given statistics: (*batch, w, h, s, len(dofs)).

        ``dofs`` (indices, default all six) selects the DOFs computed.
        """
        dofs = list(range(6)) if dofs is None else list(dofs)
        b = self.damping(roll_velocity_std, roll_std)
        if self.iwe_g is not None and dofs == list(self.dofs):  # ξ_D = ξ0_D / (1 + iωe b G_DD)
            return (self.xi0_d / (1.0 + self.iwe_g * b[..., 0, 0]))[..., None]
        y = self.update(b)
        return self.xi0[..., dofs] - np.einsum("...ij,...j->...i", self.g[..., dofs, :], y)
