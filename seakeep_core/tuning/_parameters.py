"""The documented set of model parameters a sweep or an identification may perturb (seed 002, Table 2).

Each :class:`Parameter` reads its base value from a :class:`~seakeep_core.tuning.TuningModel` and returns a
new model with another value (SI). Its ``category`` is seed 002's split (§ "Parameter identification"):

* ``"permanent"`` — a property of the hull that no loading or sea state changes (bilge-keel height);
* ``"loading"`` — fixed within one loading condition, the same in every sea state (mass, COG, radii of
  gyration, GMT, GML, water depth of the site);
* ``"sea_state"`` — may differ from one measurement to the next (additional damping, which stands for
  viscous effects that grow with the motion; the ship's speed).

What ``apply`` changes is stated per parameter in ``docs/tuning.md``: a COG or mass change changes the
inertia and the coupling of the mass matrix; it does not re-trim or heel the ship (no equilibrium solve).

Each parameter also declares what it ``enters`` (:data:`EFFECTS`). A parameter that enters only ``"mass"``
and/or ``"damping"`` leaves the database, the restoring and the excitation unchanged: its values are
:attr:`Parameter.stackable` and a sweep or an identification solves them together in one stacked linear solve
(:mod:`seakeep_core.motions._stacked`); the others are solved value by value.
"""

from __future__ import annotations

from collections.abc import Callable

import attrs
import numpy as np

from .._suggest import did_you_mean
from ..conventions import DOFS
from ..errors import InputError, SeakeepError

CATEGORIES = ("permanent", "loading", "sea_state")

#: What a parameter can enter: ``"mass"`` the rigid-body mass matrix M (inertia, COG coupling); ``"damping"`` the
#: additional damping B_add (a fraction of critical, an Ikeda input); ``"stiffness"`` the restoring matrix C
#: (GM); ``"hydrostatics"`` the floating condition (displaced volume, KG) that the checks and Ikeda's hull
#: inputs are read from; ``"hydrodynamics"`` the database's A, B and excitation (speed, water depth).
EFFECTS = ("mass", "damping", "stiffness", "hydrostatics", "hydrodynamics")
#: Effects whose values are solved in one stacked solve (the grid, C and F are shared).
STACKABLE = frozenset({"mass", "damping"})


def _effects(value) -> tuple[str, ...]:
    out = (value,) if isinstance(value, str) else tuple(value)
    unknown = [v for v in out if v not in EFFECTS]
    if not out or unknown:
        raise InputError(f"Parameter.enters must name some of {', '.join(EFFECTS)}, got {value!r}")
    return out


@attrs.frozen
class Parameter:
    """One perturbable model parameter.

    Attributes
    ----------
    name : str
        Key used by :func:`sweep`, :func:`identify` and measurements (e.g. ``"gmt"``).
    category : {"permanent", "loading", "sea_state"}
        Seed 002's split; :func:`identify` judges consistency by it.
    units : str
        SI unit of the value.
    description : str
        What the value is and what changing it does.
    step : float
        Smallest finite-difference step [units] (used when the base value is 0); see :func:`sweep`.
    enters : tuple of str
        What it changes (:data:`EFFECTS`: ``"mass"``, ``"damping"``, ``"stiffness"``, ``"hydrostatics"``,
        ``"hydrodynamics"``; a single name is accepted); sweeps and identifications stack the values of a
        parameter that enters only mass and damping (:attr:`stackable`).
    """

    name: str
    category: str = attrs.field(validator=attrs.validators.in_(CATEGORIES))
    units: str
    description: str
    step: float
    enters: tuple = attrs.field(converter=_effects)
    _get: Callable = attrs.field(eq=False, repr=False, alias="get")
    _set: Callable = attrs.field(eq=False, repr=False, alias="set")

    @property
    def stackable(self) -> bool:
        """True when the parameter enters only M and/or B_add: its values share grid, C and F (one stacked solve)."""
        return set(self.enters) <= STACKABLE

    def value(self, model) -> float:
        """The base value of this parameter in ``model`` [units]."""
        return float(self._get(model))

    def apply(self, model, value: float):
        """A new :class:`TuningModel` with this parameter at ``value`` [units] (SI).

        Raises
        ------
        InputError
            Naming the parameter and the value: non-finite, out of its physical range, or a model that
            cannot be solved with it (mass matrix not positive definite, GMT ≤ 0 with roll free, …).
        """
        try:
            x = float(value)
        except (TypeError, ValueError):
            raise InputError(f"parameter {self.name!r}: value must be a number [{self.units}], got {value!r}") from None
        if not np.isfinite(x):
            raise InputError(f"parameter {self.name!r}: value must be finite [{self.units}], got {value!r}")
        try:
            out = self._set(model, x)
            out.check()
        except SeakeepError as exc:
            raise InputError(f"parameter {self.name!r} = {x:.6g} {self.units}: {exc}") from None
        return out


def _loading(model, **changes):
    return model.evolve(loading=attrs.evolve(model.loading, **changes))


def _cog(axis: int):
    def get(model):
        return model.loading.cog[axis]

    def set_(model, value):
        cog = np.array(model.loading.cog, dtype=float)
        shift = value - cog[axis]
        cog[axis] = value
        changes = {"cog": cog}
        if axis == 2:  # KM is the hull's: a given GM moves with KG (GM = KM − KG)
            for key in ("gmt", "gml"):
                if getattr(model.loading, key) is not None:
                    changes[key] = getattr(model.loading, key) - shift
        return _loading(model, **changes)

    return get, set_


def _radius(axis: int):
    def get(model):
        lc = model.loading
        if lc.radii_of_gyration is not None:
            return lc.radii_of_gyration[axis]
        return np.sqrt(lc.inertia_about_cog(model.hydrodb.rho)[axis, axis] / lc.ship_mass(model.hydrodb.rho))

    def set_(model, value):
        lc = model.loading
        if value <= 0:
            raise InputError("a radius of gyration must be > 0 m")
        if lc.radii_of_gyration is not None:
            radii = np.array(lc.radii_of_gyration, dtype=float)
            radii[axis] = value
            return _loading(model, radii_of_gyration=radii)
        inertia = np.array(lc.inertia_about_cog(model.hydrodb.rho), dtype=float)
        inertia[axis, axis] = lc.ship_mass(model.hydrodb.rho) * value**2
        return _loading(model, inertia=inertia)

    return get, set_


def _gm(key: str, axis: int):
    def get(model):
        return model.loading.metacentric_heights(model.hydrostatics(), unchecked=DOFS)[axis] + \
            getattr(model.loading, f"free_surface_{key}")

    def set_(model, value):
        return _loading(model, **{key: value})

    return get, set_


def _mass_get(model):
    return model.loading.ship_mass(model.hydrodb.rho)


def _mass_set(model, value):
    if value <= 0:
        raise InputError("the mass must be > 0 kg")
    lc = model.loading
    changes = {"mass": value, "displacement": None}
    if lc.inertia is not None:  # radii of gyration kept: the inertia scales with the mass
        changes["inertia"] = np.asarray(lc.inertia, float) * value / lc.ship_mass(model.hydrodb.rho)
    checks = model.solve_options.get("checks", "default")
    out = _loading(model, **changes)
    # a perturbed mass departs from the database's displacement on purpose: that check is off for it
    from ..motions._solve import DEFAULT_CHECKS

    checks = DEFAULT_CHECKS if checks == "default" else checks
    if checks is not None:
        out = out.evolve(solve_options={**out.solve_options,
                                        "checks": attrs.evolve(checks, displacement_tolerance=None)})
    return out


def _linear_models(model):
    return [(i, d) for i, d in enumerate(model.damping) if getattr(d, "name", None) == "linear"]


def _damping(dof: str):
    def get(model):
        return sum(d.fraction.get(dof, 0.0) for _, d in _linear_models(model))

    def set_(model, value):
        if not 0 <= value < 1:
            raise InputError(f"additional {dof} damping must be a fraction of critical in [0, 1)")
        linear = _linear_models(model)
        damping = list(model.damping)
        if not linear:
            from ..factories import damping as make

            return model.evolve(damping=(*damping, make("linear", fraction={dof: value})))
        holder = next(((i, d) for i, d in linear if dof in d.fraction), linear[0])
        others = sum(d.fraction.get(dof, 0.0) for i, d in linear if i != holder[0])
        if value < others:
            raise InputError(f"{len(linear) - 1} other linear damping model(s) already give {others:.4g} of "
                             f"critical in {dof}")
        damping[holder[0]] = attrs.evolve(holder[1], fraction={**holder[1].fraction, dof: value - others})
        return model.evolve(damping=tuple(damping))

    return get, set_


def _ikeda(model):
    found = [(i, d) for i, d in enumerate(model.damping) if getattr(d, "name", None) == "ikeda"]
    if not found:
        raise InputError("the model has no Ikeda damping model (damping 'ikeda') whose bilge keel could change")
    return found[0]


def _bk_get(model):
    return _ikeda(model)[1].bk_breadth


def _bk_set(model, value):
    if value < 0:
        raise InputError("the bilge-keel height must be >= 0 m")
    i, model_i = _ikeda(model)
    damping = list(model.damping)
    damping[i] = attrs.evolve(model_i, bk_breadth=value)
    return model.evolve(damping=tuple(damping))


def _speed_get(model):
    if model.speed is None:
        raise InputError("the model has no speed of its own (each measurement has its speed); set "
                         "TuningModel.speed [m/s] to tune it")
    return model.speed


def _speed_set(model, value):
    if value < 0:
        raise InputError("the speed must be >= 0 m/s")
    return model.evolve(speed=value)


def _depth_get(model):
    return model.database().water_depth


def _depth_set(model, value):
    ds = model.hydrodb.dataset
    if "water_depth" not in ds.dims:
        raise InputError(f"the hydro database holds one water depth ({model.hydrodb.water_depth:.6g} m); tuning the "
                         "depth needs a database with a water_depth axis")
    depths = ds["water_depth"].values
    if not depths.min() <= value <= depths.max():
        raise InputError(f"the water depth must lie within the database's {depths.min():.6g}–{depths.max():.6g} m")
    return model.evolve(water_depth=value)


def _build() -> dict[str, Parameter]:
    out = [Parameter("mass", "loading", "kg", "ship mass; radii of gyration kept (inertia scales); GM kept (given, or "
                     "the database's KM − KG), so C44 = ρg∇·GMT scales with ∇ = m/ρ", 1.0,
                     ("mass", "stiffness", "hydrostatics", "damping"), get=_mass_get,
                     set=_mass_set)]
    for axis, name in enumerate(("xcg", "ycg", "zcg")):
        note = " (a given GMT/GML moves with it: GM = KM − KG; a derived one follows the database)" \
            if name == "zcg" else " (inertia coupling only: the ship is not re-trimmed or heeled)"
        get, set_ = _cog(axis)
        # KG moves GM (C44, C55) and Ikeda's OG = T − KG: not stackable; XCG/YCG only couple the inertia
        effects = ("mass", "stiffness", "hydrostatics", "damping") if name == "zcg" else ("mass",)
        out.append(Parameter(name, "loading", "m", f"centre of gravity, {'xyz'[axis]} in ship axes" + note, 1e-3,
                             effects, get=get, set=set_))
    for axis, name in enumerate(("kxx", "kyy", "kzz")):
        get, set_ = _radius(axis)
        out.append(Parameter(name, "loading", "m", f"radius of gyration about the {'xyz'[axis]} axis through the "
                             "COG (the inertia I = m k²)", 1e-3, "mass", get=get, set=set_))
    for axis, name in enumerate(("gmt", "gml")):
        get, set_ = _gm(name, axis)
        out.append(Parameter(name, "loading", "m", f"solid {'transverse' if axis == 0 else 'longitudinal'} "
                             "metacentric height (the free-surface correction is subtracted); sets C44 "
                             f"{'' if axis == 0 else '(C55) '}= ρg∇·GM", 1e-3, ("stiffness", "hydrostatics"), get=get,
                             set=set_))
    for dof in DOFS:
        get, set_ = _damping(dof)
        out.append(Parameter(f"damping_{dof}", "sea_state", "1", f"additional linear {dof} damping, fraction of "
                             "critical ζ (B = 2ζ√((M + A)C) per frequency)", 1e-4, "damping", get=get, set=set_))
    out.append(Parameter("bk_breadth", "permanent", "m", "bilge-keel height of the Ikeda damping model",
                         1e-3, "damping", get=_bk_get, set=_bk_set))
    out.append(Parameter("speed", "sea_state", "m/s", "forward speed replacing each measurement's (model.speed)",
                         1e-3, ("hydrodynamics",), get=_speed_get, set=_speed_set))
    out.append(Parameter("water_depth", "loading", "m", "water depth, interpolated in a database with a depth axis",
                         1e-2, ("hydrodynamics", "stiffness", "hydrostatics"), get=_depth_get, set=_depth_set))
    return {p.name: p for p in out}


#: The documented parameters by name (docs/tuning.md).
PARAMETERS: dict[str, Parameter] = _build()


def parameter(name) -> Parameter:
    """The :class:`Parameter` called ``name`` (a Parameter passes through); unknown names are refused."""
    if isinstance(name, Parameter):
        return name
    if name not in PARAMETERS:
        raise InputError(f"unknown tuning parameter {name!r}{did_you_mean(str(name), PARAMETERS)}; known: "
                         f"{', '.join(PARAMETERS)}")
    return PARAMETERS[name]
