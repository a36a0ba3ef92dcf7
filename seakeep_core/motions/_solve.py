"""Equations of motion in the frequency domain, solved for all ω × headings × speeds at once."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr

from .._arguments import SPEED_TOLERANCE, angle_argument, grid_argument, speed_argument
from .._validation import finite_array
from ..conventions import DOFS, encounter_frequency
from ..errors import HydroDBError, InputError
from ._checks import PhysicalChecks
from ._coefficients import database_at_speeds, excitation_on_grid, radiation_at_encounter
from ._damping import DampingContext, DampingModel
from ._loading import LoadingCondition
from ._rao import MotionRAO

DEFAULT_CHECKS = PhysicalChecks()
#: Encounter frequencies below this [rad/s] are clipped (keeping the sign) to keep the system regular.
MIN_ENCOUNTER_OMEGA = 1e-3


def _default_headings(db) -> np.ndarray:
    """The database's headings [rad], a 0–π set mirrored to 0–2π (as :meth:`HydroDB.expand_headings`)."""
    h = db.dataset["heading"].values
    if h.max() <= np.pi + 1e-9:
        own = np.isclose(h, 0.0, atol=1e-9) | np.isclose(h, np.pi, atol=1e-9)  # 0 and π are their own mirrors
        h = np.sort(np.concatenate([h, np.mod(2 * np.pi - h[~own], 2 * np.pi)]))
    return h


def natural_periods(loading, db, speed_index: int = 0, stiffness=None, held=()) -> dict[str, float]:
    """Undamped uncoupled natural periods [s] of heave, roll and pitch, about the centre of gravity.

    The added mass is transferred from the reference point R to the COG G (A_G = Tᵀ A_R T with
    T = [[I, −[r]×], [0, I]], r = R − G), so that the rotational inertias do not carry the parallel-axis
    terms of the reference point; ωn solves C_ii = ωn² (M_ii + A_ii(ωn)) with A interpolated in ω.
    ``stiffness`` (default the loading's restoring) may include external springs; ``held`` DOFs give nan.
    """
    from ._loading import skew

    ds = db.dataset
    omega_db = ds["omega"].values
    transfer = np.eye(6)
    transfer[:3, 3:] = -skew(db.reference_point - loading.cog)
    a = transfer.T @ ds["added_mass"].values[speed_index] @ transfer
    mass = loading.mass_matrix(loading.cog, db.rho)
    stiffness = loading.restoring_matrix(db) if stiffness is None else stiffness
    out = {}
    for name in ("heave", "roll", "pitch"):
        i = DOFS.index(name)
        if stiffness[i, i] <= 0 or i in held:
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

    Build with :meth:`assemble`; :meth:`solve` takes the additional damping and returns RAOs. ``db_speed``: the
    database already at ``speed`` (``database_at_speeds``), when known.
    """

    def __init__(self, db, loading, omega, heading, speed, speed_method="stf", restraints=None, db_speed=None):
        from ._restraints import Restraints

        self.db = db
        self.loading = loading
        self.restraints = Restraints() if restraints is None else restraints
        self.omega, self.heading, self.speed = omega, heading, speed
        self.speed_method = speed_method
        dbs = database_at_speeds(db, speed, speed_method) if db_speed is None else db_speed
        self.db_speed = dbs
        rho, g, depth = db.rho, db.g, db.water_depth
        we = encounter_frequency(omega[:, None, None], heading[None, :, None], speed[None, None, :], depth, g)
        self.omega_e = np.where(np.abs(we) < MIN_ENCOUNTER_OMEGA, np.copysign(MIN_ENCOUNTER_OMEGA, we), we)
        self.mass = loading.mass_matrix(db.reference_point, rho)
        self.stiffness = self._stiffness(loading, db)
        self.added_mass, self.radiation_damping, self.report = radiation_at_encounter(dbs, np.abs(self.omega_e))
        self.excitation = excitation_on_grid(dbs, omega, heading, speed)
        if np.linalg.matrix_rank(self.mass) < 6 or np.any(np.linalg.eigvalsh(self.mass) <= 0):
            raise InputError(f"{loading.name}: the 6×6 mass matrix is not positive definite; check mass, "
                             "radii of gyration and inertia")

    def on_grid(self, omega) -> MotionSystem:
        """The same equations of motion assembled on the wave frequencies ``omega`` [rad/s]."""
        return MotionSystem(self.db, self.loading, omega, self.heading, self.speed, self.speed_method,
                            self.restraints, db_speed=self.db_speed)

    def _stiffness(self, loading, db) -> np.ndarray:
        """Restoring plus external stiffness; a DOF held or sprung need not be hydrostatically stable."""
        r = self.restraints
        sprung = [DOFS[i] for i in range(6) if r.stiffness[i, i] > 0]
        unchecked = (*r.held_names, *sprung)
        total = loading.restoring_matrix(db, unchecked=unchecked) + r.stiffness
        for name in ("heave", "roll", "pitch"):
            i = DOFS.index(name)
            if name in sprung and i not in r.held and total[i, i] <= 0:
                raise InputError(f"{loading.name}: {name} stiffness with the external spring C{i + 1}{i + 1} = "
                                 f"{total[i, i]:.4g} must be > 0 (the restoring is "
                                 f"{total[i, i] - r.stiffness[i, i]:.4g}); stiffen the spring or hold {name}")
        return total

    def context(self, **amplitudes) -> DampingContext:
        """A damping context on this grid (optionally with roll amplitude / sea-state statistics)."""
        return DampingContext(omega=np.abs(self.omega_e), speed=self.speed, loading=self.loading,
                              hydrodb=self.db_speed, mass=self.mass, added_mass=self.added_mass,
                              radiation_damping=self.radiation_damping, stiffness=self.stiffness, **amplitudes)

    def impedance(self, additional_damping: np.ndarray | float = 0.0) -> np.ndarray:
        """Z = C − ωe²(M + A) + iωe(B + B_add), shape (n_w, n_h, n_s, 6, 6)."""
        we = self.omega_e[..., None, None]
        z = np.empty(self.added_mass.shape, dtype=complex)
        z.real = self.stiffness - we**2 * (self.mass + self.added_mass)
        z.imag = we * (self.radiation_damping + additional_damping + self.restraints.damping)
        return z

    def solve_many(self, z: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """Z⁻¹ · rhs for right-hand sides ``rhs`` (n_w, n_h, n_s, 6, n_rhs)."""
        free = self.restraints.free
        try:
            with np.errstate(all="ignore"):
                if free.size == 6:
                    xi = np.linalg.solve(z, rhs)
                else:
                    xi = np.zeros(rhs.shape, dtype=complex)  # held DOFs do not move
                    xi[..., free, :] = np.linalg.solve(z[..., free[:, None], free], rhs[..., free, :])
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

    def solve(self, additional_damping: np.ndarray | float = 0.0) -> np.ndarray:
        """RAOs ξ (n_w, n_h, n_s, 6) for additional damping broadcastable to (n_w, n_h, n_s, 6, 6)."""
        return self.solve_many(self.impedance(additional_damping), self.excitation[..., None])[..., 0]

    def to_rao(self, xi: np.ndarray, *, damping=None, info=None) -> MotionRAO:
        """Wrap solver output as a :class:`MotionRAO`."""
        ds = self.db.dataset
        rao = MotionRAO.from_array(xi, omega=self.omega, heading=self.heading, speed=self.speed,
                                   reference_point=self.db.reference_point, g=self.db.g,
                                   water_depth=self.db.water_depth, rho=self.db.rho,
                                   natural_periods=natural_periods(self.loading, self.db_speed,
                                                                   stiffness=self.stiffness,
                                                                   held=self.restraints.held),
                                   damping=damping, info=dict(info or {}))
        for key in ("lpp", "beam", "draft", "displacement_volume"):
            if key in ds.attrs:
                rao.data.attrs[key] = ds.attrs[key]
        unchecked = (*self.restraints.held_names,
                     *(DOFS[i] for i in range(6) if self.restraints.stiffness[i, i] > 0))
        rao.info.update(self.report, loading=self.loading,
                        gmt_gml=self.loading.metacentric_heights(self.db, unchecked=unchecked))
        if self.restraints.held or np.any(self.restraints.stiffness) or np.any(self.restraints.damping):
            rao.info.update(restrained=self.restraints.held_names, external_stiffness=self.restraints.stiffness,
                            external_damping=self.restraints.damping)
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
                  speeds=None, headings=None, omegas=None, sea_state=None, roll_amplitude=None,
                  speed_method: str = "stf", tolerance: float = 1e-4, max_iterations: int = 50,
                  speeds_kn=None, headings_deg=None, roll_amplitude_deg=None,
                  checks: PhysicalChecks | None = DEFAULT_CHECKS, restrained=(), external_stiffness=None,
                  external_damping=None, external_point=None, refine: bool = True) -> MotionRAO:
    """Motion RAOs from (−ωe²(M + A(ωe)) + iωe(B(ωe) + B_add) + C) ξ = F(ω, β, U).

    Parameters
    ----------
    hydrodb : HydroDB
        Hydrodynamic database (zero speed or with a speed axis).
    loading : LoadingCondition
        Mass, COG, inertia and stability.
    damping : DampingModel or sequence of them
        Additional damping (e.g. ``damping("linear", fraction={"roll": 0.05})``, Ikeda).
    speeds : sequence of float, optional
        Forward speeds U [m/s], ≥ 0 (default 0); or ``speeds_kn`` [kn], not both. Sorted increasingly.
    headings : sequence of float, optional
        Wave headings β [rad], |β| ≤ 2π (wrapped into [0, 2π) and sorted increasingly); or
        ``headings_deg`` [deg], not both. Default the database's, expanded to 0–2π by symmetry.
    omegas : sequence of float, optional
        Absolute wave frequencies ω [rad/s], > 0 (sorted increasingly); default the database's (ω > 0).
    sea_state : SeaState, optional
        For amplitude-dependent damping: stochastic linearisation in this sea state, each RAO
        heading column treated as the mean relative wave direction (see :mod:`._linearise`).
    roll_amplitude : float, optional
        For amplitude-dependent damping without a sea state: linearise at this roll amplitude [rad]
        (or ``roll_amplitude_deg`` [deg], not both).
    speed_method : {"stf", "encounter"}
        Forward-speed approximation for zero-speed databases.
    tolerance, max_iterations
        Convergence control of the stochastic-linearisation loop (relative change of σ_φ̇).
    speeds_kn, headings_deg, roll_amplitude_deg
        The same in knots and degrees.
    checks : PhysicalChecks or None
        Plausibility of the loading condition against the database (displacement, natural periods,
        block coefficient; docs/motions.md); ``None`` skips them.
    restrained : sequence of str
        DOFs held (``"surge"`` … ``"yaw"``): their RAO is zero and the rest solve the reduced system. A
        held (or sprung) roll or pitch need not be hydrostatically stable (GMT ≤ 0 of a model held in roll).
    external_stiffness, external_damping : array_like (6, 6), optional
        External springs [N/m, N, N·m/rad] and dampers [N·s/m, N·s, N·m·s/rad] (moorings, a test rig)
        about ``external_point``, transformed to the reference point (see :mod:`._restraints`).
    external_point : (x, y, z), optional
        Point [m] the external matrices refer to; default the database reference point.
    refine : bool
        With the database's grid (``omegas=None``), add frequencies around every resonance (|ωe| = ωn
        of heave, roll and pitch, at every heading and speed) that matters and whose half-power bandwidth
        the grid resolves with fewer than 4 steps (see :mod:`._resonance`); the result is on the refined
        grid. The bandwidths are those of the damping the solve uses: in a sea state with amplitude-dependent
        damping the damping linearised on the database's grid (a second plan); otherwise the fixed models,
        and amplitude-dependent ones at ``roll_amplitude``. On by default (the shipped monohull: 95 → 252
        frequencies, no peak left thin); ``refine=False`` keeps the database's grid. Either way a
        :class:`SeakeepWarning` says when a peak spans fewer than 4 steps of the grid solved on.

    Returns
    -------
    MotionRAO
        dims ``(omega, heading, speed, dof)``, per unit wave amplitude, with ``omega``, ``heading`` and
        ``speed`` in increasing order.

    Raises
    ------
    HydroDBError
        The database fails :meth:`HydroDB.validate`'s checks (finite, in range; symmetry is not re-checked).
    InputError
        Naming the argument: degrees passed as radians, both of a pair (``headings``/``headings_deg``)
        given, repeated or non-finite values, negative speeds, a loading condition that fails ``checks``,
        or equations of motion that give non-finite motions (never NaN RAOs).
    """
    speeds = grid_argument("speeds_kn" if speeds_kn is not None else "speeds",
                           speed_argument("speeds", speeds, speeds_kn, default=0.0),
                           tolerance=SPEED_TOLERANCE, unit="m/s")
    if headings is not None or headings_deg is not None:
        headings = grid_argument("headings_deg" if headings_deg is not None else "headings",
                                 angle_argument("headings", headings, headings_deg), tolerance=1e-9,
                                 unit="rad", periodic=True)
    roll_amplitude = None if roll_amplitude is None and roll_amplitude_deg is None else \
        angle_argument("roll_amplitude", roll_amplitude, roll_amplitude_deg)
    models = _as_models(damping)
    two_pass = refine and omegas is None and sea_state is not None and any(m.amplitude_dependent for m in models)
    system, fixed, varying, b_fixed = prepare_system(
        hydrodb, loading, damping=damping, speeds=speeds, headings=headings, omegas=omegas,
        speed_method=speed_method, restraints={"restrained": restrained, "external_stiffness": external_stiffness,
                                               "external_damping": external_damping,
                                               "external_point": external_point}, refine=refine and not two_pass,
        checks=checks, roll_amplitude=roll_amplitude if sea_state is None else None)
    if not varying:
        xi = system.solve(b_fixed)
        rao = system.to_rao(xi, damping=_damping_array(system, b_fixed) if fixed else None,
                            info={"damping_models": [m.name for m in models]})
    else:
        from ._linearise import linearise

        def solve(system, b_fixed, start=None, tolerance=tolerance):
            return linearise(system, fixed_damping=b_fixed, models=varying, sea_state=sea_state,
                             roll_amplitude=roll_amplitude, tolerance=tolerance, max_iterations=max_iterations,
                             all_models=models, start=start)

        if not two_pass:
            rao = solve(system, b_fixed)
        else:  # linearised on the database's grid (σ_φ̇ to 1 %), planned again with that damping, solved there
            from ._resonance import PLAN_TOLERANCE

            first = solve(system, b_fixed, tolerance=max(tolerance, PLAN_TOLERANCE))
            omega = planned_grid(system, first.damping.values, system.omega, first.data.values)
            if omega.size > system.omega.size:
                system = system.on_grid(omega)
                b_fixed = fixed_damping(system, fixed)
            rao = solve(system, b_fixed, start=first.info["roll_velocity_std"])
    from ._resonance import warn_thin_peaks

    warn_thin_peaks(system, rao.damping.values if rao.damping is not None else b_fixed, rao.data.values,
                    stacklevel=3)
    return rao


def prepare_system(hydrodb, loading, *, damping=(), speeds=(0.0,), headings=None, omegas=None,
                   speed_method: str = "stf", restraints: dict | None = None, refine: bool = True,
                   checks: PhysicalChecks | None = None, roll_amplitude: float | None = None):
    """Check the inputs of :func:`solve_motions` and assemble the equations of motion.

    Returns ``(system, fixed_models, varying_models, fixed_damping)``: the :class:`MotionSystem`, the
    damping models that do not and that do depend on the motion amplitude, and the former's damping
    [SI] broadcastable to (n_w, n_h, n_s, 6, 6). ``restraints`` holds the restraint keywords of
    :func:`solve_motions`; ``refine`` refines the database's grid around resonances (with ``omegas=None``),
    planned with the fixed models' damping plus the amplitude-dependent models' at ``roll_amplitude`` [rad] or,
    without one, at their least (σ_φ̇ → 0: valid for every sea state, whose damping is only larger;
    :func:`._linearise.least_damping`); ``checks`` are enforced on the loading condition against the database
    (None: not checked here).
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
        omega = grid_argument("omegas", omega, tolerance=0.0, unit="rad/s")
    if omega.size == 0:
        raise HydroDBError("the hydro database has no frequency > 0")
    from ._restraints import make_restraints

    held = make_restraints(**(restraints or {}), reference_point=db.reference_point)
    if checks is not None:
        checks.enforce(loading, db, held=held.held_names)
        checks.enforce_speeds(speeds, db)
    fixed = [m for m in models if not m.amplitude_dependent]
    varying = [m for m in models if m.amplitude_dependent]
    system = MotionSystem(db, loading, omega, heading, speeds, speed_method, held)
    if refine and omegas is None:  # planned with the least damping of any sea state (or at roll_amplitude)
        from ._linearise import least_damping

        plan = fixed_damping(system, fixed) + least_damping(system, varying, roll_amplitude)
        refined = planned_grid(system, plan, omega, system.solve(plan))
        if refined.size > omega.size:
            system = system.on_grid(refined)
    return system, fixed, varying, fixed_damping(system, fixed)


def fixed_damping(system: MotionSystem, models) -> np.ndarray:
    """The damping [SI] of amplitude-independent ``models`` on ``system``'s grid, broadcastable to its shape."""
    return sum((m.damping(system.context()) for m in models), np.zeros((1, 1, 1, 6, 6)))


def planned_grid(system: MotionSystem, additional_damping, omega, xi) -> np.ndarray:
    """``omega`` [rad/s] refined around every resonance that matters and ``system``'s damping leaves thin.

    Each resonance's half-power bandwidth is that of ``system``'s radiation and external damping plus
    ``additional_damping`` (broadcastable to (n_w, n_h, n_s, 6, 6) on ``system.omega``) at the root, for the
    heading and speed of the root (:func:`._resonance.system_widths`). ``xi`` are the RAOs solved on ``system``
    with that damping: only resonances whose peak may matter are refined (:func:`._resonance.major_resonances`,
    the thin-peak warning's test, at :data:`._resonance.MINOR_PEAK` / :data:`._resonance.PLAN_MARGIN` and as if
    left on ``omega``); see :func:`._resonance.refined_grid`.
    """
    from ._resonance import MINOR_PEAK, PLAN_MARGIN, major_resonances, refined_grid, system_widths

    widths = system_widths(system, additional_damping, omega)
    return refined_grid(omega, major_resonances(widths, system.omega, xi, minor=MINOR_PEAK / PLAN_MARGIN,
                                                left_on=omega))


def _damping_array(system: MotionSystem, b: np.ndarray) -> xr.DataArray:
    full = np.broadcast_to(b, (*system.omega_e.shape, 6, 6))
    return xr.DataArray(full, dims=("omega", "heading", "speed", "influenced_dof", "radiating_dof"),
                        coords={"omega": system.omega, "heading": system.heading, "speed": system.speed,
                                "influenced_dof": list(DOFS), "radiating_dof": list(DOFS)},
                        attrs={"units": "N·s/m, N·m·s/rad", "long_name": "additional damping"})
