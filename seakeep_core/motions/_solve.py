"""Equations of motion in the frequency domain, solved for all ω × headings × speeds at once."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr

from .._validation import finite_array
from ..conventions import DOFS, encounter_frequency
from ..errors import HydroDBError, InputError
from ._coefficients import database_at_speeds, excitation_on_grid, radiation_at_encounter
from ._damping import DampingContext, DampingModel
from ._loading import LoadingCondition
from ._rao import MotionRAO

#: Encounter frequencies below this [rad/s] are clipped (keeping the sign) to keep the system regular.
MIN_ENCOUNTER_OMEGA = 1e-3


def _default_headings(db) -> np.ndarray:
    h = db.dataset["heading"].values
    if h.max() <= np.pi + 1e-9:
        h = db.expand_headings().dataset["heading"].values
    return h


def natural_periods(loading, db, speed_index: int = 0) -> dict[str, float]:
    """Undamped uncoupled natural periods [s] of heave, roll and pitch, about the centre of gravity.

    The added mass is transferred from the reference point R to the COG G (A_G = Tᵀ A_R T with
    T = [[I, −[r]×], [0, I]], r = R − G), so that the rotational inertias do not carry the parallel-axis
    terms of the reference point; ωn solves C_ii = ωn² (M_ii + A_ii(ωn)) with A interpolated in ω.
    """
    from ._loading import skew

    ds = db.dataset
    omega_db = ds["omega"].values
    transfer = np.eye(6)
    transfer[:3, 3:] = -skew(db.reference_point - loading.cog)
    a = transfer.T @ ds["added_mass"].values[speed_index] @ transfer
    mass = loading.mass_matrix(loading.cog, db.rho)
    stiffness = loading.restoring_matrix(db)
    out = {}
    for name in ("heave", "roll", "pitch"):
        i = DOFS.index(name)
        if stiffness[i, i] <= 0:
            out[name] = float("nan")
            continue
        wn = np.sqrt(stiffness[i, i] / (mass[i, i] + a[len(omega_db) // 2, i, i]))
        for _ in range(100):
            new = np.sqrt(stiffness[i, i] / (mass[i, i] + np.interp(wn, omega_db, a[:, i, i])))
            if abs(new - wn) < 1e-10 * wn:
                break
            wn = new
        out[name] = float(2 * np.pi / wn)
    return out


class MotionSystem:
    """The assembled equations of motion on one (ω, β, U) grid; solved repeatedly by damping loops.

    Build with :meth:`assemble`; :meth:`solve` takes the additional damping and returns RAOs.
    """

    def __init__(self, db, loading, omega, heading, speed, speed_method="stf"):
        self.db = db
        self.loading = loading
        self.omega, self.heading, self.speed = omega, heading, speed
        dbs = database_at_speeds(db, speed, speed_method)
        self.db_speed = dbs
        rho, g, depth = db.rho, db.g, db.water_depth
        we = encounter_frequency(omega[:, None, None], heading[None, :, None], speed[None, None, :], depth, g)
        self.omega_e = np.where(np.abs(we) < MIN_ENCOUNTER_OMEGA, np.copysign(MIN_ENCOUNTER_OMEGA, we), we)
        self.mass = loading.mass_matrix(db.reference_point, rho)
        self.stiffness = loading.restoring_matrix(db)
        self.added_mass, self.radiation_damping, self.report = radiation_at_encounter(dbs, np.abs(self.omega_e))
        self.excitation = excitation_on_grid(dbs, omega, heading, speed)
        if np.linalg.matrix_rank(self.mass) < 6 or np.any(np.linalg.eigvalsh(self.mass) <= 0):
            raise InputError(f"{loading.name}: the 6×6 mass matrix is not positive definite; check mass, "
                             "radii of gyration and inertia")

    def context(self, **amplitudes) -> DampingContext:
        """A damping context on this grid (optionally with roll amplitude / sea-state statistics)."""
        return DampingContext(omega=np.abs(self.omega_e), speed=self.speed, loading=self.loading,
                              hydrodb=self.db_speed, mass=self.mass, added_mass=self.added_mass,
                              radiation_damping=self.radiation_damping, stiffness=self.stiffness, **amplitudes)

    def solve(self, additional_damping: np.ndarray | float = 0.0) -> np.ndarray:
        """RAOs ξ (n_w, n_h, n_s, 6) for additional damping broadcastable to (n_w, n_h, n_s, 6, 6)."""
        we = self.omega_e[..., None, None]
        z = np.empty(self.added_mass.shape, dtype=complex)
        z.real = self.stiffness - we**2 * (self.mass + self.added_mass)
        z.imag = we * (self.radiation_damping + additional_damping)
        try:
            with np.errstate(all="ignore"):
                xi = np.linalg.solve(z, self.excitation[..., None])[..., 0]
        except np.linalg.LinAlgError:
            raise InputError("the equations of motion are singular for some frequency; check the mass, "
                             "stiffness and damping") from None
        bad = ~np.isfinite(xi)
        if np.any(bad):
            k, h, s = np.argwhere(bad)[0][:3]
            raise InputError(f"the equations of motion give non-finite motions at omega = {self.omega[k]:.4g} "
                             f"rad/s, heading = {np.rad2deg(self.heading[h]):.4g} deg, speed = "
                             f"{self.speed[s]:.4g} m/s; check the mass, stiffness and damping for "
                             f"non-finite or overflowing values")
        return xi

    def to_rao(self, xi: np.ndarray, *, damping=None, info=None) -> MotionRAO:
        """Wrap solver output as a :class:`MotionRAO`."""
        ds = self.db.dataset
        rao = MotionRAO.from_array(xi, omega=self.omega, heading=self.heading, speed=self.speed,
                                   reference_point=self.db.reference_point, g=self.db.g,
                                   water_depth=self.db.water_depth, rho=self.db.rho,
                                   natural_periods=natural_periods(self.loading, self.db_speed),
                                   damping=damping, info=dict(info or {}))
        for key in ("lpp", "beam", "draft", "displacement_volume"):
            if key in ds.attrs:
                rao.data.attrs[key] = ds.attrs[key]
        rao.info.update(self.report, loading=self.loading,
                        gmt_gml=self.loading.metacentric_heights(self.db))
        return rao


def _as_models(damping) -> tuple[DampingModel, ...]:
    if isinstance(damping, DampingModel):
        return (damping,)
    models = tuple(damping or ())
    for m in models:
        if not isinstance(m, DampingModel):
            raise InputError(f"damping must be DampingModel instances (e.g. seakeep_core.damping('linear', "
                             f"...)), got {m!r}")
    return models


def solve_motions(hydrodb, loading: LoadingCondition, *, damping: Sequence[DampingModel] | DampingModel = (),
                  speeds=(0.0,), headings=None, omegas=None, sea_state=None, roll_amplitude=None,
                  speed_method: str = "stf", tolerance: float = 1e-4, max_iterations: int = 50) -> MotionRAO:
    """Motion RAOs from (−ωe²(M + A(ωe)) + iωe(B(ωe) + B_add) + C) ξ = F(ω, β, U).

    Parameters
    ----------
    hydrodb : HydroDB
        Hydrodynamic database (zero speed or with a speed axis).
    loading : LoadingCondition
        Mass, COG, inertia and stability.
    damping : DampingModel or sequence of them
        Additional damping (e.g. ``damping("linear", fraction={"roll": 0.05})``, Ikeda).
    speeds : sequence of float
        Forward speeds U [m/s].
    headings : sequence of float, optional
        Wave headings β [rad]; default the database's, expanded to 0–2π by symmetry.
    omegas : sequence of float, optional
        Absolute wave frequencies ω [rad/s]; default the database's (ω > 0).
    sea_state : SeaState, optional
        For amplitude-dependent damping: stochastic linearisation in this sea state, each RAO
        heading column treated as the mean relative wave direction (see :mod:`._linearise`).
    roll_amplitude : float, optional
        For amplitude-dependent damping without a sea state: linearise at this roll amplitude [rad].
    speed_method : {"stf", "encounter"}
        Forward-speed approximation for zero-speed databases.
    tolerance, max_iterations
        Convergence control of the stochastic-linearisation loop (relative change of σ_φ̇).

    Returns
    -------
    MotionRAO
        dims ``(omega, heading, speed, dof)``, per unit wave amplitude.

    Raises
    ------
    HydroDBError
        The database fails :meth:`HydroDB.validate`'s checks (finite, in range; symmetry is not re-checked).
    InputError
        Bad arguments, or equations of motion that give non-finite motions (never NaN RAOs).
    """
    from ..hydrodb import HydroDB

    if not isinstance(hydrodb, HydroDB):
        raise InputError(f"hydrodb must be a HydroDB (see seakeep_core.open_hydrodb), got {type(hydrodb).__name__}")
    if not isinstance(loading, LoadingCondition):
        raise InputError(f"loading must be a LoadingCondition, got {type(loading).__name__}")
    hydrodb.validate(symmetry_rtol=np.inf, strict_symmetry=False)  # finite, in range (symmetry: at open)
    models = _as_models(damping)
    db = hydrodb
    if loading.draft is not None:
        db = db.interp(draft=loading.draft)
    speeds = finite_array("speeds [m/s]", speeds, ndim=1)
    if np.any(speeds < 0):
        raise InputError(f"speeds must be >= 0 m/s, got {speeds.tolist()}")
    heading = _default_headings(db) if headings is None else finite_array("headings [rad]", headings, ndim=1)
    if omegas is None:
        omega = db.omega[db.omega > 0]
    else:
        omega = finite_array("omegas [rad/s]", omegas, ndim=1)
        if np.any(omega <= 0):
            raise InputError(f"omegas must be > 0 rad/s, got {omega.tolist()}")
    if omega.size == 0:
        raise HydroDBError("the hydro database has no frequency > 0")
    system = MotionSystem(db, loading, omega, heading, speeds, speed_method)
    fixed = [m for m in models if not m.amplitude_dependent]
    varying = [m for m in models if m.amplitude_dependent]
    b_fixed = sum((m.damping(system.context()) for m in fixed), np.zeros((1, 1, 1, 6, 6)))
    if not varying:
        xi = system.solve(b_fixed)
        return system.to_rao(xi, damping=_damping_array(system, b_fixed) if fixed else None,
                             info={"damping_models": [m.name for m in models]})
    from ._linearise import linearise

    return linearise(system, fixed_damping=b_fixed, models=varying, sea_state=sea_state,
                     roll_amplitude=roll_amplitude, tolerance=tolerance, max_iterations=max_iterations,
                     all_models=models)


def _damping_array(system: MotionSystem, b: np.ndarray) -> xr.DataArray:
    full = np.broadcast_to(b, (*system.omega_e.shape, 6, 6))
    return xr.DataArray(full, dims=("omega", "heading", "speed", "influenced_dof", "radiating_dof"),
                        coords={"omega": system.omega, "heading": system.heading, "speed": system.speed,
                                "influenced_dof": list(DOFS), "radiating_dof": list(DOFS)},
                        attrs={"units": "N·s/m, N·m·s/rad", "long_name": "additional damping"})
