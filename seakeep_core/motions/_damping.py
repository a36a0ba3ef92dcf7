"""Contract for damping models: additional damping on top of potential-flow radiation damping."""

from __future__ import annotations

from typing import Any, ClassVar

import attrs
import numpy as np

from ..components import Component
from ..errors import InputError, PluginError


@attrs.frozen(eq=False)
class DampingContext:
    """What a damping model may use, all SI. Arrays broadcast over ``(n_omega, n_heading, n_speed)``.

    Attributes
    ----------
    omega : ndarray, shape (n_omega, n_heading, n_speed)
        Absolute value of the encounter frequency |ωe| [rad/s] at which the motion oscillates.
    speed : ndarray, shape (n_speed,)
        Forward speeds U [m/s].
    loading : LoadingCondition
        Mass, COG, radii of gyration, GM and hull particulars.
    hydrodb : HydroDB
        The database used (hull particulars in its attributes: lpp, beam, draft, …).
    mass : ndarray, shape (6, 6)
        Rigid-body mass matrix about the reference point [kg, kg·m, kg·m²].
    added_mass, radiation_damping : ndarray, shape (n_omega, n_heading, n_speed, 6, 6)
        Potential-flow coefficients at |ωe| [SI].
    stiffness : ndarray, shape (6, 6)
        Restoring matrix for the loading condition [N/m, N, N·m/rad].
    roll_amplitude : ndarray or None
        Roll amplitude [rad] broadcastable to (n_omega, n_heading, n_speed) for harmonic motion.
    roll_velocity_std : ndarray or None
        Standard deviation of roll velocity σ_φ̇ [rad/s], broadcastable to (1, n_heading, n_speed),
        set during stochastic linearisation in an irregular sea state.
    roll_std : ndarray or None
        Standard deviation of roll σ_φ [rad], same shape as ``roll_velocity_std``.
    """

    omega: np.ndarray
    speed: np.ndarray
    loading: Any
    hydrodb: Any
    mass: np.ndarray
    added_mass: np.ndarray
    radiation_damping: np.ndarray
    stiffness: np.ndarray
    roll_amplitude: np.ndarray | None = None
    roll_velocity_std: np.ndarray | None = None
    roll_std: np.ndarray | None = None


@attrs.frozen(kw_only=True)
class DampingModel(Component):
    """Additional damping B_add [N·s/m, N·m·s/rad] for the equations of motion.

    Subclasses implement ``_damping(context) -> ndarray`` broadcastable to
    ``(n_omega, n_heading, n_speed, 6, 6)``. Models whose damping depends on the roll amplitude
    set ``amplitude_dependent = True``; :func:`seakeep_core.solve_motions` then iterates them
    (stochastic linearisation when a sea state is given).
    """

    kind: ClassVar[str] = "damping"
    amplitude_dependent: ClassVar[bool] = False

    def damping(self, context: DampingContext) -> np.ndarray:
        """Additional damping matrix, shape (n_omega, n_heading, n_speed, 6, 6) [SI]."""
        shape = (*context.omega.shape, 6, 6)
        raw = np.asarray(self._damping(context), dtype=float)
        try:
            out = np.broadcast_to(raw, shape)
        except ValueError as exc:
            raise PluginError(f"damping model {self.name!r} returned an array that does not broadcast to "
                              f"{shape}: {exc}") from None
        if not np.all(np.isfinite(out)):
            raise PluginError(f"damping model {self.name!r} returned non-finite damping")
        return out

    def sea_state_damping(self, context: DampingContext):
        """The damping as a function of sea-state roll statistics on ``context``'s grid (repeated evaluation).

        Stochastic linearisation and self-consistent limiting wave heights evaluate an amplitude-dependent
        model at many roll statistics on one grid. Returns ``(dofs, evaluate)``: ``dofs`` the indices (0–5)
        of the DOFs whose rows and columns the damping occupies, and ``evaluate(roll_velocity_std,
        roll_std)`` → the block ``B[dofs, dofs]`` [SI] of shape ``(*batch, n_omega, n_heading, n_speed,
        len(dofs), len(dofs))`` for statistics σ_φ̇ [rad/s], σ_φ [rad] of shape ``(*batch, 1 or n_omega,
        1 or n_heading, n_speed)``. This default calls :meth:`damping` once per batch item; models with a
        closed form in the statistics (Ikeda) override it to prepare the σ-independent part once.
        """
        probe = self.damping(attrs.evolve(context, roll_velocity_std=np.full((1, 1, context.speed.size), 0.05),
                                          roll_std=np.full((1, 1, context.speed.size), 0.05)))
        dofs = tuple(int(i) for i in np.flatnonzero(np.any(probe != 0, axis=(0, 1, 2, 3))
                                                   | np.any(probe != 0, axis=(0, 1, 2, 4))))
        dofs = dofs or (3,)
        index = np.ix_(dofs, dofs)
        outside = np.ones((6, 6), dtype=bool)
        outside[index] = False

        def evaluate(roll_velocity_std, roll_std):
            sd, s = np.broadcast_arrays(np.asarray(roll_velocity_std, float), np.asarray(roll_std, float))
            batch = sd.shape[:-3]
            blocks = []
            for a, b in zip(sd.reshape(-1, *sd.shape[-3:]), s.reshape(-1, *s.shape[-3:]), strict=True):
                full = self.damping(attrs.evolve(context, roll_velocity_std=a, roll_std=b))
                if np.any(full[..., outside] != 0):
                    raise PluginError(f"damping model {self.name!r} acts on other degrees of freedom at some roll "
                                      f"statistics than at others (first seen: {list(dofs)})")
                blocks.append(full[(..., *index)])
            return np.stack(blocks).reshape(*batch, *blocks[0].shape)

        return dofs, evaluate

    def _damping(self, context: DampingContext) -> np.ndarray:  # pragma: no cover - contract
        raise NotImplementedError


def check_fraction(name: str, value: float) -> float:
    """Validate a damping fraction of critical (≥ 0, < 10)."""
    x = float(value)
    if not np.isfinite(x) or x < 0:
        raise InputError(f"{name} must be a fraction of critical damping >= 0, got {value!r}")
    return x
