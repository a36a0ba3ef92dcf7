"""Restraints of the equations of motion: held degrees of freedom and external springs and dampers.

Model tests hold surge (often roll, sway, yaw); moored and jacked vessels have springs. A held DOF
is removed from the system (its RAO is zero and the other DOFs are the reduced system's solution);
external 6×6 stiffness K_P and damping B_P given about a point P act about the reference point R as

    K_R = Tᵀ K_P T,  B_R = Tᵀ B_P T,   T = [[I, −[r]×], [0, I]],  r = P − R,

since the motion at P is u_P = ξ_t + θ × r = T ξ and the work-conjugate load at R is Tᵀ f_P.
"""

from __future__ import annotations

import attrs
import numpy as np

from .._suggest import did_you_mean
from ..conventions import DOFS
from ..errors import InputError


@attrs.frozen(eq=False)
class Restraints:
    """Held DOFs (indices 0–5) and external stiffness [N/m, N, N·m/rad] and damping [N·s/m, …] about R."""

    held: tuple[int, ...] = ()
    stiffness: np.ndarray = attrs.field(factory=lambda: np.zeros((6, 6)))
    damping: np.ndarray = attrs.field(factory=lambda: np.zeros((6, 6)))

    @property
    def free(self) -> np.ndarray:
        """Indices of the DOFs that move."""
        return np.array([i for i in range(6) if i not in self.held], dtype=int)

    @property
    def held_names(self) -> tuple[str, ...]:
        """Names of the held DOFs."""
        return tuple(DOFS[i] for i in self.held)


def _matrix(name: str, value) -> np.ndarray:
    if value is None:
        return np.zeros((6, 6))
    m = np.asarray(value, dtype=float) if np.ndim(value) else None
    if m is None or m.shape != (6, 6) or not np.all(np.isfinite(m)):
        raise InputError(f"{name} must be a finite 6×6 matrix [SI, DOFs {', '.join(DOFS)}], got "
                         f"{np.shape(value)} {value!r}"[:300])
    return m


def point_transform(point, reference_point) -> np.ndarray:
    """T (6×6) with u_P = T ξ_R for the motion of point P [m] from the motions about R [m]."""
    from ._loading import skew

    t = np.eye(6)
    t[:3, 3:] = -skew(np.asarray(point, float) - np.asarray(reference_point, float))
    return t


def make_restraints(restrained=(), external_stiffness=None, external_damping=None, external_point=None, *,
                    reference_point) -> Restraints:
    """Check the restraint arguments of :func:`solve_motions` and express them about the reference point."""
    names = (restrained,) if isinstance(restrained, str) else tuple(restrained or ())
    held = []
    for name in names:
        if name not in DOFS:
            raise InputError(f"restrained: unknown degree of freedom {name!r}; expected some of "
                             f"{', '.join(DOFS)}{did_you_mean(str(name), DOFS)}")
        held.append(DOFS.index(name))
    if len(set(held)) == 6:
        raise InputError("restrained: all six degrees of freedom are held; nothing is left to solve")
    k = _matrix("external_stiffness", external_stiffness)
    b = _matrix("external_damping", external_damping)
    point = reference_point if external_point is None else np.asarray(external_point, dtype=float)
    if np.shape(point) != (3,) or not np.all(np.isfinite(point)):
        raise InputError(f"external_point must be (x, y, z) [m], got {external_point!r}")
    t = point_transform(point, reference_point)
    return Restraints(held=tuple(sorted(set(held))), stiffness=t.T @ k @ t, damping=t.T @ b @ t)
