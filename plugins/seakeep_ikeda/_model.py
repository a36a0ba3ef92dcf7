"""The ``ikeda`` damping model: Ikeda's viscous roll damping for the equations of motion."""

from __future__ import annotations

from typing import Any, ClassVar

import attrs
import numpy as np

import seakeep_core
from seakeep_core import InputError

from ._checks import check_hull, warn_outside_simplified_range
from ._linearise import FIT_AMPLITUDES_DEG, stochastic_damping, stochastic_damping_function
from ._sectional import sectional_components
from ._sections import Sections
from ._simplified import COMPONENTS, KINEMATIC_VISCOSITY, simplified_components

ROLL = 3
VISCOUS_COMPONENTS = ("friction", "eddy", "lift", "bilge_keel")


def _nonnegative(instance, attribute, value):
    if value is not None and not (np.isfinite(value) and value >= 0):
        raise InputError(f"Ikeda: {attribute.name} must be >= 0, got {value!r}")


def _positive_or_none(instance, attribute, value):
    if value is not None and not (np.isfinite(value) and value > 0):
        raise InputError(f"Ikeda: {attribute.name} must be > 0, got {value!r}")


def _one_of(*choices):
    def check(instance, attribute, value):
        if value not in choices:
            raise InputError(f"Ikeda: {attribute.name} must be one of {choices}, got {value!r}")
    return check


def _check_include(instance, attribute, value):
    unknown = [c for c in value if c not in VISCOUS_COMPONENTS]
    if unknown:
        raise InputError(f"Ikeda: include has unknown component(s) {unknown}; choose from "
                         f"{VISCOUS_COMPONENTS} (the wave component is set by wave_damping)")


def _check_fit(instance, attribute, value):
    if len(set(value)) < 2 or not all(np.isfinite(v) and 0 < v < 90 for v in value):
        raise InputError(f"Ikeda: fit_amplitudes_deg needs >= 2 distinct amplitudes in (0, 90) deg, "
                         f"got {value!r}")


def _float_or_none(value):
    return None if value is None else float(value)


@attrs.frozen(kw_only=True)
class Ikeda(seakeep_core.DampingModel):
    r"""Ikeda's roll damping added to the [roll, roll] entry, evaluated at |ωe|, U and the roll amplitude.

    Parameters
    ----------
    method : {"simplified", "sectional"}
        Kawahara, Maekawa & Ikeda (2009) from main particulars (:func:`simplified_components`), or
        Ikeda's original method on Lewis sections (:func:`sectional_components`, needs ``sections``).
    bk_length, bk_breadth : float
        Bilge-keel length and breadth (height) [m]; 0 for none.
    bk_height_scale : float
        Factor on ``bk_breadth`` [-] (artificial bilge-keel height for tuning, seed 000).
    multiplier : float
        Factor on the viscous damping added [-] (tuning).
    include : tuple of str
        Viscous components added: any of ``friction``, ``eddy``, ``lift``, ``bilge_keel``.
    wave_damping : {"database", "ikeda"}
        ``"database"`` (default): the wave-making part of roll damping is the potential-flow
        radiation damping B44(ωe) already in the hydro database, which the solver adds anyway —
        Ikeda's wave component is itself an estimate of that same potential-flow damping (the
        simplified one is a regression of strip-theory results), so adding it would count it twice.
        ``"ikeda"``: Ikeda's estimate replaces the database value, i.e. B_W,Ikeda − B44,database is
        added (for databases without, or with doubtful, roll radiation damping).
    lpp, beam, draft, cb, cm : float, optional
        Overrides of the hull particulars [m, m, m, -, -]. Defaults: ``lpp`` and ``beam`` from the
        hydro database attributes (or the sections); ``draft`` from the loading condition, else the
        database; ``cb`` = ∇/(Lpp·B·d) with ∇ from the loading condition's mass (or the database's
        ``displacement_volume``); ``cm`` from the sections — the simplified method needs ``cm``
        given or sections. The sectional method takes beam, draft, Cb and Cm from its sections.
    og : float, optional
        Override of OG [m], waterline to roll axis, positive downward. Default OG = d − KG with KG
        = ``loading.cog[2]`` (z up from the keel): G above the waterline gives OG < 0.
    sections : Sections, optional
        Hull sections at the loading draft (required for ``method="sectional"``).
    bk_center : float, optional
        x of the bilge keel's middle [m] (sectional method; default Lpp/2).
    nu : float
        Kinematic viscosity [m²/s].
    lift_kappa : {"ittc", "journee"}
        Hull-lift κ(Cm) variant.
    fit_amplitudes_deg : tuple of float
        Reference amplitudes [deg] of the B1/B2/B3 split used in a sea state (≥ 3 distinct values;
        two give a B1/B2 line).

    Notes
    -----
    Harmonic motion (``context.roll_amplitude``): the components at φa, |ωe|, U. Irregular sea
    (``context.roll_velocity_std`` σ_φ̇, or ``context.roll_std`` σ_φ): at every |ωe| the harmonic
    damping is split into B1 + (8/3π)ωφa·B2 + (3/4)ω²φa²·B3 by least squares over
    ``fit_amplitudes_deg`` and the statistical-linearisation value B1 + √(8/π)·σ_φ̇·B2 + 3σ_φ̇²·B3
    is returned (derivation in :mod:`seakeep_ikeda._linearise`). The moment is
    about the roll axis through G and is put in B44 about the database reference point; the
    sway–roll coupling from the offset between the two axes is neglected.
    """

    name: ClassVar[str] = "ikeda"
    description: ClassVar[str] = ("Ikeda's viscous roll damping (simplified Kawahara 2009 or sectional), "
                                  "amplitude dependent")
    amplitude_dependent: ClassVar[bool] = True

    method: str = attrs.field(default="simplified", validator=_one_of("simplified", "sectional"))
    bk_length: float = attrs.field(default=0.0, converter=float, validator=_nonnegative)
    bk_breadth: float = attrs.field(default=0.0, converter=float, validator=_nonnegative)
    bk_height_scale: float = attrs.field(default=1.0, converter=float, validator=_nonnegative)
    multiplier: float = attrs.field(default=1.0, converter=float, validator=_nonnegative)
    include: tuple[str, ...] = attrs.field(default=VISCOUS_COMPONENTS, converter=tuple,
                                           validator=_check_include)
    wave_damping: str = attrs.field(default="database", validator=_one_of("database", "ikeda"))
    lpp: float | None = attrs.field(default=None, converter=_float_or_none, validator=_positive_or_none)
    beam: float | None = attrs.field(default=None, converter=_float_or_none, validator=_positive_or_none)
    draft: float | None = attrs.field(default=None, converter=_float_or_none, validator=_positive_or_none)
    cb: float | None = attrs.field(default=None, converter=_float_or_none, validator=_positive_or_none)
    cm: float | None = attrs.field(default=None, converter=_float_or_none, validator=_positive_or_none)
    og: float | None = attrs.field(default=None, converter=_float_or_none)
    sections: Sections | None = attrs.field(default=None)
    bk_center: float | None = attrs.field(default=None, converter=_float_or_none)
    nu: float = attrs.field(default=KINEMATIC_VISCOSITY, converter=float, validator=_positive_or_none)
    lift_kappa: str = attrs.field(default="ittc", validator=_one_of("ittc", "journee"))
    fit_amplitudes_deg: tuple[float, ...] = attrs.field(default=FIT_AMPLITUDES_DEG, converter=tuple,
                                                        validator=_check_fit)

    def __attrs_post_init__(self):
        if self.method == "sectional" and self.sections is None:
            raise InputError("Ikeda: method='sectional' needs sections= (seakeep_ikeda.Sections, e.g. "
                             "Sections.from_offsets(...))")
        if self.sections is not None and not isinstance(self.sections, Sections):
            raise InputError("Ikeda: sections must be a seakeep_ikeda.Sections, got "
                             f"{type(self.sections).__name__}")

    # -- hull particulars ------------------------------------------------------------------------
    def hull(self, context) -> dict[str, Any]:
        """Hull and bilge-keel parameters used for ``context`` (SI), after defaults and overrides."""
        db, loading = context.hydrodb, context.loading
        rho, g = float(db.attr("rho", 1025.0)), float(db.attr("g", 9.81))
        part = self.sections.particulars(self._lpp(db)) if self.sections is not None else {}
        draft = self.draft or getattr(loading, "draft", None) or part.get("draft") or db.attr("draft")
        if draft is None:
            raise InputError("Ikeda: the draft is unknown: give draft= [m], a loading condition with a draft "
                             "or a hydro database with a 'draft' attribute")
        draft = float(draft)
        beam = self.beam or part.get("beam") or self._from_db(db, "beam")
        lpp = self._lpp(db)
        cb = self.cb or part.get("cb") or self._volume(loading, db, rho) / (lpp * beam * draft)
        cm = self.cm or part.get("cm")
        if cm is None and self.method == "simplified":
            raise InputError("Ikeda: the midship-section coefficient is unknown: give cm= (or sections=)")
        if self.og is not None:
            og = self.og
        else:
            cog = getattr(loading, "cog", None)
            if cog is None:
                raise InputError("Ikeda: OG is unknown: give og= [m] or a loading condition with cog "
                                 "(x, y, z)")
            og = draft - float(np.asarray(cog, dtype=float)[2])
        hull = {"lpp": lpp, "beam": float(beam), "draft": draft, "cb": float(cb),
                "cm": None if cm is None else float(cm), "og": float(og), "bk_length": self.bk_length,
                "bk_breadth": self.bk_breadth * self.bk_height_scale}
        check_hull(**hull)
        return {**hull, "rho": rho, "g": g}

    def _lpp(self, db) -> float:
        return float(self.lpp or self._from_db(db, "lpp"))

    @staticmethod
    def _from_db(db, key):
        value = db.attr(key)
        if value is None:
            raise InputError(f"Ikeda: {key} is not given and the hydro database has no {key!r} attribute; "
                             f"pass {key}= [m]")
        return float(value)

    @staticmethod
    def _volume(loading, db, rho) -> float:
        if hasattr(loading, "ship_mass"):
            return float(loading.ship_mass(rho)) / rho
        value = db.attr("displacement_volume")
        if value is None:
            raise InputError("Ikeda: cb is not given and neither the loading condition nor the hydro "
                             "database gives the displacement; pass cb=")
        return float(value)

    # -- damping -----------------------------------------------------------------------------------
    def components(self, context, roll_amplitude, names=COMPONENTS) -> dict[str, np.ndarray]:
        """Harmonic components ``names`` [N·m·s/rad] at ``roll_amplitude`` [rad] and the context's |ωe|, U."""
        h = self.hull(context)
        omega = np.asarray(context.omega, dtype=float)
        speed = np.asarray(context.speed, dtype=float).reshape((1,) * (omega.ndim - 1) + (-1,))
        common = {"og": h["og"], "bk_length": h["bk_length"], "bk_breadth": h["bk_breadth"],
                  "roll_amplitude": roll_amplitude, "omega": omega, "speed": speed, "g": h["g"],
                  "nu": self.nu, "rho": h["rho"], "lift_kappa": self.lift_kappa, "dimensional": True}
        if self.method == "simplified":
            return simplified_components(lpp=h["lpp"], beam=h["beam"], draft=h["draft"], cb=h["cb"],
                                         cm=h["cm"], check_range=False, components=names, **common)
        return sectional_components(sections=self.sections, lpp=h["lpp"], bk_center=self.bk_center,
                                    check_range=False, components=names, **common)

    def _damping(self, context) -> np.ndarray:
        omega = np.asarray(context.omega, dtype=float)
        self._warn_range(context)

        def viscous(phi):
            return self.multiplier * self.components(context, phi, self.include)["total"]

        if context.roll_amplitude is not None:
            b44 = viscous(np.asarray(context.roll_amplitude, dtype=float))
        elif context.roll_velocity_std is not None or context.roll_std is not None:
            b44 = stochastic_damping(viscous, omega, roll_velocity_std=context.roll_velocity_std,
                                     roll_std=context.roll_std,
                                     fit_amplitudes=np.deg2rad(self.fit_amplitudes_deg))
        else:
            raise InputError("Ikeda damping depends on the roll amplitude, but neither a roll amplitude "
                             "(harmonic motion) nor roll statistics of a sea state were given: pass "
                             "roll_amplitude= [rad] or sea_state= to solve_motions")
        if self.wave_damping == "ikeda":
            wave = self.components(context, np.zeros(()), ("wave",))["wave"]
            b44 = b44 + wave - np.asarray(context.radiation_damping)[..., ROLL, ROLL]
        out = np.zeros((*np.broadcast_shapes(np.shape(b44), omega.shape), 6, 6))
        out[..., ROLL, ROLL] = b44
        return out

    def sea_state_damping(self, context):
        """Roll damping B44 as a function of σ_φ̇ (σ_φ) with the amplitude fit done once for ``context``."""
        omega = np.asarray(context.omega, dtype=float)
        self._warn_range(context)

        def viscous(phi):
            return self.multiplier * self.components(context, phi, self.include)["total"]

        linearised = stochastic_damping_function(viscous, omega, np.deg2rad(self.fit_amplitudes_deg))
        extra = 0.0
        if self.wave_damping == "ikeda":
            wave = self.components(context, np.zeros(()), ("wave",))["wave"]
            extra = wave - np.asarray(context.radiation_damping)[..., ROLL, ROLL]

        def evaluate(roll_velocity_std, roll_std):
            return (linearised(roll_velocity_std, roll_std) + extra)[..., None, None]

        return (ROLL,), evaluate

    def _warn_range(self, context) -> None:
        """Range warning of the simplified method: hull ratios, and ω̂ at the roll natural frequency."""
        if self.method != "simplified" and self.wave_damping != "ikeda":
            return
        h = self.hull(context)
        values = {"cb": h["cb"], "B/d": h["beam"] / h["draft"], "OG/d": h["og"] / h["draft"]}
        if h["cm"] is not None:
            values["cm"] = h["cm"]
        omega_n = _roll_natural_frequency(context)
        if omega_n is not None:
            values["omega_hat"] = omega_n * np.sqrt(h["beam"] / (2.0 * h["g"]))
        if self.method == "simplified" and h["bk_length"] > 0 and h["bk_breadth"] > 0:
            values["bBK/B"] = h["bk_breadth"] / h["beam"]
            values["lBK/Lpp"] = h["bk_length"] / h["lpp"]
        warn_outside_simplified_range(values, stacklevel=5)


def _roll_natural_frequency(context) -> float | None:
    """Undamped roll natural frequency √(C44/(M44 + A44)) [rad/s], A44 taken near √(C44/M44)."""
    try:
        c44, m44 = float(context.stiffness[ROLL, ROLL]), float(context.mass[ROLL, ROLL])
        a44 = np.asarray(context.added_mass)[..., ROLL, ROLL]
    except (TypeError, IndexError, ValueError):
        return None
    if not (c44 > 0 and m44 > 0):
        return None
    omega = np.broadcast_to(np.asarray(context.omega, dtype=float), np.shape(a44))
    first = np.sqrt(c44 / m44)
    a = float(a44.ravel()[np.argmin(np.abs(omega - first).ravel())])
    return float(np.sqrt(c44 / (m44 + a))) if m44 + a > 0 else None
