"""The model a sweep or an identification perturbs: database, loading, damping, responses, solve options."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import attrs
import numpy as np

from ..errors import InputError


def _tuple(value) -> tuple:
    return tuple(value or ())


def _headings(value):
    if value is None:
        return None
    out = np.asarray(value, dtype=float)
    if out.ndim != 1 or out.size == 0 or not np.all(np.isfinite(out)):
        raise InputError(f"TuningModel headings must be a non-empty 1-D sequence of finite wave headings [rad], "
                         f"got {value!r}")
    return out


@attrs.frozen(eq=False)
class TuningModel:
    """A solvable ship model whose parameters :data:`PARAMETERS` can change (immutable: changes give new models).

    Attributes
    ----------
    hydrodb : HydroDB
        The hydrodynamic database.
    loading : LoadingCondition
        Mass, COG, inertia, GM.
    damping : tuple of DampingModel
        Additional damping models (Ikeda, linear, …).
    speeds : ndarray
        Forward speeds [m/s] solved by :meth:`solve` when none are asked for.
    headings : ndarray or None
        Wave headings β [rad] solved (default the database's, expanded to 0–2π).
    solve_options : dict
        Passed to :func:`~seakeep_core.solve_motions` (``refine=True`` by default: the frequency grid is
        refined around every resonance, so sensitivity curves are smooth through resonance).
    responses : tuple of Response
        Responses measurements refer to by label (``Response.key``); a DOF name (``"roll"``) always works.
    linearise_in : SeaState or None
        Sea state for amplitude-dependent damping when :meth:`solve` gets none (predictions linearise
        each measurement in its own sea state).
    speed : float or None
        Speed [m/s] replacing every measurement's when set (the ``speed`` parameter).
    water_depth : float or None
        Depth [m] picked from a database with a depth axis (the ``water_depth`` parameter).
    """

    hydrodb: Any
    loading: Any
    damping: tuple = attrs.field(default=(), converter=_tuple)
    speeds: np.ndarray = attrs.field(default=(0.0,), converter=lambda v: np.atleast_1d(np.asarray(v, dtype=float)))
    headings: np.ndarray | None = attrs.field(default=None, converter=_headings)
    solve_options: dict = attrs.field(factory=lambda: {"refine": True}, converter=dict)
    responses: tuple = attrs.field(default=(), converter=_tuple)
    linearise_in: Any = None
    speed: float | None = None
    water_depth: float | None = None
    #: databases prepared for solving, shared by the models evolved from this one (see :meth:`prepared`)
    _cache: dict = attrs.field(factory=dict, eq=False, repr=False, alias="cache")

    def evolve(self, **changes) -> TuningModel:
        """A copy with some fields replaced."""
        return attrs.evolve(self, **changes)

    @property
    def amplitude_dependent(self) -> bool:
        """True when a damping model depends on the motion (linearised per sea state)."""
        return any(getattr(d, "amplitude_dependent", False) for d in self.damping)

    def database(self):
        """The database at the model's water depth (as is when ``water_depth`` is not set)."""
        return self.hydrodb if self.water_depth is None else self.hydrodb.interp(water_depth=self.water_depth)

    def hydrostatics(self):
        """The database at the water depth and the loading's draft: what GM and the mass checks are read from."""
        db = self.database()
        return db if self.loading.draft is None else db.interp(draft=self.loading.draft)

    def prepared(self, speeds):
        """The database as every solve of this model family needs it, computed once and shared.

        At the model's water depth and the loading's draft, headings expanded to 0–2π by symmetry and, for a
        zero-speed database, the forward-speed corrections at ``speeds`` [m/s] (``speed_method``) — exactly
        what :func:`~seakeep_core.solve_motions` would do on each call, so results are unchanged.
        """
        from ..motions._coefficients import database_at_speeds

        speeds = np.unique(np.asarray(speeds, dtype=float))
        key = (id(self.hydrodb), self.water_depth, self.loading.draft, tuple(speeds.tolist()),
               self.solve_options.get("speed_method", "stf"))
        hit = self._cache.get(key)
        if hit is not None and hit[0] is self.hydrodb:
            return hit[1]
        db = self.database()
        if self.loading.draft is not None:
            db = db.interp(draft=self.loading.draft)
        if db.dataset["heading"].values.max() <= np.pi + 1e-9:
            db = db.expand_headings()
        db = database_at_speeds(db, speeds, self.solve_options.get("speed_method", "stf"))
        self._cache[key] = (self.hydrodb, db)
        return db

    def value(self, name) -> float:
        """The current value of parameter ``name`` [SI] (see :data:`PARAMETERS`)."""
        from ._parameters import parameter

        return parameter(name).value(self)

    def with_values(self, values: dict) -> TuningModel:
        """A new model with each ``{name: value}`` [SI] applied in turn (errors name the parameter and value)."""
        from ._parameters import parameter

        out = self
        for name, v in dict(values).items():
            out = parameter(name).apply(out, v)
        return out

    def check(self) -> None:
        """Refuse a model that cannot be solved: mass matrix not positive definite, GM ≤ 0 with the DOF free."""
        held = tuple(self.solve_options.get("restrained", ()))
        db = self.hydrostatics()
        mass = self.loading.mass_matrix(db.reference_point, db.rho)
        eig = np.linalg.eigvalsh(mass)
        if not np.all(np.isfinite(eig)) or eig.min() <= 0:
            raise InputError(f"the 6×6 mass matrix is not positive definite (smallest eigenvalue {eig.min():.4g})")
        self.loading.metacentric_heights(db, unchecked=held)

    def response(self, label: str):
        """The response called ``label`` (a model response's key, or a DOF name for the rigid-body motion)."""
        from ..conventions import DOFS

        for r in self.responses:
            if r.key == label:
                return r
        if label in DOFS:
            from ..factories import response

            return response("motion", dof=label, label=label)
        from .._suggest import did_you_mean

        known = [r.key for r in self.responses] + list(DOFS)
        raise InputError(f"no response {label!r} in the model{did_you_mean(label, known)}; defined: "
                         f"{', '.join(known)}")

    def solve(self, sea_state=None, *, speeds=None):
        """Motion RAOs of this model (:func:`~seakeep_core.solve_motions` with ``solve_options``).

        ``sea_state`` linearises amplitude-dependent damping (default ``linearise_in``); ``speeds`` [m/s]
        default ``speed`` when set, else ``speeds``.
        """
        from ..motions import solve_motions

        if speeds is None:
            speeds = self.speeds if self.speed is None else [self.speed]
        sea = sea_state if sea_state is not None else self.linearise_in
        options = dict(self.solve_options)
        if not self.amplitude_dependent:
            sea = None
        speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
        return solve_motions(self.prepared(speeds), self.loading, damping=self.damping, speeds=speeds,
                             headings=self.headings, sea_state=sea, **options)

    @classmethod
    def from_analysis(cls, analysis, **changes) -> TuningModel:
        """The model of an analysis (an :class:`~seakeep_core.analysis.Analysis` or the path of its TOML file).

        Its database, loading, damping, speeds, headings, responses, checks, speed method, ω grid and
        refinement (``refine``, on by default) are kept; ``changes`` replace fields.
        """
        from ..analysis import load_analysis

        if isinstance(analysis, str | Path):
            analysis = load_analysis(analysis)
        options = {"refine": bool(analysis.refine), "speed_method": analysis.speed_method,
                   "checks": analysis.checks}
        if analysis.omegas is not None:
            options["omegas"] = analysis.omegas
        if analysis.roll_amplitude is not None:
            options["roll_amplitude"] = analysis.roll_amplitude
        sea = analysis.sea_states.get(analysis.linearise_in) if analysis.linearise_in else None
        model = cls(hydrodb=analysis.hydrodb, loading=analysis.loading, damping=analysis.damping,
                    speeds=analysis.speeds, headings=analysis.headings, solve_options=options,
                    responses=analysis.responses, linearise_in=sea)
        return model.evolve(**changes) if changes else model
