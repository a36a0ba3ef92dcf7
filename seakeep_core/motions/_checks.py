"""Physical consistency of a loading condition with a hydro database: catches unit slips.

A mass given in tonnes instead of kilograms (∇ 1000× off), a GMT of 710 m instead of 0.71 m or a
radius of gyration in the wrong unit do not make the equations of motion singular: they give
smooth, wrong RAOs. :class:`PhysicalChecks` compares what the loading condition implies with the
database it meets and refuses implausible combinations, naming the quantity, its value, what it
implies and how to override (docs/motions.md, "Physical consistency checks").
"""

from __future__ import annotations

import math

import attrs
import numpy as np

from ..conventions import ms_to_knots
from ..errors import InputError
from ._loading import _optional_float

#: default relative tolerance on ∇ = m/ρ against the database's displaced volume [-]
DISPLACEMENT_TOLERANCE = 0.05


def _band(name):
    def convert(value):
        if value is None:
            return None
        try:
            lo, hi = (float(v) for v in value)
        except (TypeError, ValueError):
            raise InputError(f"PhysicalChecks.{name} must be (low, high) or None, got {value!r}") from None
        if not (math.isfinite(lo) and lo >= 0 and hi > lo):
            raise InputError(f"PhysicalChecks.{name} must be 0 <= low < high, got {value!r}")
        return (lo, hi)
    return convert


def _tolerance(value):
    if value is None:
        return None
    x = float(value)
    if not x > 0:
        raise InputError(f"PhysicalChecks.displacement_tolerance must be > 0 (e.g. 0.05) or None, got {value!r}")
    return x


@attrs.frozen(eq=False)
class Finding:
    """One failed check: the quantity, its value, what it implies and how to override it."""

    quantity: str  # the loading-condition field that is probably wrong, e.g. "mass"
    message: str  # what was found and what it implies
    override: str  # the PhysicalChecks field that relaxes it: displacement_tolerance, roll_period, …


@attrs.frozen(kw_only=True)
class PhysicalChecks:
    """Plausibility limits applied where a :class:`LoadingCondition` meets a hydro database.

    Parameters
    ----------
    displacement_tolerance : float or None
        Largest relative difference [-] between the loading's ∇ (mass/ρ, or ``displacement``) and the
        database's ``displacement_volume`` (default 0.05 = 5 %); ``None`` switches the check off.
    roll_period, heave_period, pitch_period : (float, float) or None
        Plausible bands [s] of the undamped natural periods (defaults 3–40 s roll, 2–20 s heave and
        pitch: full-scale ships and barges); ``None`` switches a check off.
    block_coefficient : (float, float) or None
        Plausible band [-] of Cb = ∇/(Lpp·B·T) from the database's ``lpp``, ``beam`` and the draft
        (default 0.3–1.0; a box barge has 1.0); ``None`` switches it off. Skipped when the database
        does not carry ``lpp`` and ``beam``.
    froude_number : float or None
        Largest plausible Froude number Fn = U/√(g·Lpp) [-] of the solved speeds (default 1.0: beyond it a
        displacement-hull database and the forward-speed corrections do not hold, and such a speed is more
        likely a unit slip, e.g. knots where m/s are expected); ``None`` switches it off. Skipped when the
        database does not carry ``lpp``.

    Examples
    --------
    A model-scale database (periods of a few tenths of a second) needs other period bands:

    >>> checks = PhysicalChecks(roll_period=(0.3, 10.0), heave_period=(0.2, 5.0), pitch_period=(0.2, 5.0))
    """

    displacement_tolerance: float | None = attrs.field(default=DISPLACEMENT_TOLERANCE, converter=_tolerance)
    roll_period: tuple | None = attrs.field(default=(3.0, 40.0), converter=_band("roll_period"))
    heave_period: tuple | None = attrs.field(default=(2.0, 20.0), converter=_band("heave_period"))
    pitch_period: tuple | None = attrs.field(default=(2.0, 20.0), converter=_band("pitch_period"))
    block_coefficient: tuple | None = attrs.field(default=(0.3, 1.0), converter=_band("block_coefficient"))
    froude_number: float | None = attrs.field(default=1.0, converter=_optional_float("PhysicalChecks.froude_number",
                                                                                      positive=True))

    @classmethod
    def off(cls) -> PhysicalChecks:
        """No checks at all (for synthetic or deliberately unusual systems)."""
        return cls(displacement_tolerance=None, roll_period=None, heave_period=None, pitch_period=None,
                   block_coefficient=None, froude_number=None)

    def findings(self, loading, hydrodb, *, held=()) -> list[Finding]:
        """Every failed check of ``loading`` against ``hydrodb`` (already at the loading's draft).

        A displacement mismatch is reported alone: the natural periods and Cb follow from the mass.
        ``held`` names DOFs a restraint holds (``solve_motions(restrained=...)``): no natural period is
        checked for them, and their stiffness may be ≤ 0 (a model held in roll).
        """
        out = []
        volume = loading.ship_mass(hydrodb.rho) / hydrodb.rho
        given = "mass" if loading.mass is not None else "displacement"
        shown = (f"mass = {loading.mass:.6g} kg gives ∇ = m/ρ = {volume:.4g} m³" if given == "mass"
                 else f"displacement = {volume:.6g} m³")
        db_volume = hydrodb.attr("displacement_volume")
        if self.displacement_tolerance is not None and db_volume is not None and float(db_volume) > 0:
            ratio = volume / float(db_volume)
            if abs(ratio - 1) > self.displacement_tolerance:
                out.append(Finding(given, f"{shown} but the hydro database displaces "
                                   f"{float(db_volume):.6g} m³ (ratio {ratio:.4g}, more than "
                                   f"{self.displacement_tolerance:.0%} off{_unit_hint(ratio, given)})",
                                   "displacement_tolerance"))
                return out  # periods and Cb follow from the wrong mass: fix it first
        out.extend(self._period_findings(loading, hydrodb, held))
        cb = None if self.block_coefficient is None else self._block_coefficient(loading, hydrodb, volume)
        if cb is not None and not _inside(cb, self.block_coefficient, slack=0.01):
            lo, hi = self.block_coefficient
            out.append(Finding(given, f"{shown}, a block coefficient Cb = ∇/(Lpp·B·T) = "
                               f"{cb:.3g} with the database's Lpp, B and T, outside the plausible "
                               f"{lo:g}–{hi:g}", "block_coefficient"))
        return out

    def enforce(self, loading, hydrodb, *, held=()) -> None:
        """Raise :class:`InputError` listing every failed check (API wording; the analysis loader rewords)."""
        found = self.findings(loading, hydrodb, held=held)
        if found:
            lines = [f"{loading.name}: the loading condition is physically inconsistent with the hydro "
                     "database:"]
            lines += [f"  - LoadingCondition.{f.quantity}: {f.message}; to accept it deliberately pass "
                      f"checks=PhysicalChecks({f.override}=...) (or None to switch this check off)" for f in found]
            raise InputError("\n".join(lines))

    def speed_findings(self, speeds, hydrodb) -> list[Finding]:
        """The failed speed check of ``speeds`` [m/s] against the database's ``lpp`` (empty when it passes)."""
        lpp = hydrodb.attr("lpp")
        speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
        if self.froude_number is None or lpp is None or not float(lpp) > 0 or speeds.size == 0:
            return []
        fn = float(speeds.max()) / math.sqrt(hydrodb.g * float(lpp))
        if fn <= self.froude_number:
            return []
        return [Finding("speeds", f"the speed {speeds.max():.4g} m/s ({ms_to_knots(speeds.max()):.4g} kn) gives a "
                        f"Froude number U/√(g·Lpp) = {fn:.3g} with the database's Lpp = {float(lpp):.4g} m, above the "
                        f"plausible {self.froude_number:g} for the hull the database describes (a unit slip?)",
                        "froude_number")]

    def enforce_speeds(self, speeds, hydrodb) -> None:
        """Raise :class:`InputError` when :meth:`speed_findings` finds an implausible speed (API wording)."""
        found = self.speed_findings(speeds, hydrodb)
        if found:
            raise InputError(f"speeds: {found[0].message}; to accept it deliberately pass "
                             f"checks=PhysicalChecks(froude_number=...) (or None to switch this check off)")

    def _period_findings(self, loading, hydrodb, held=()) -> list[Finding]:
        from ._solve import natural_periods

        bands = {"roll": self.roll_period, "heave": self.heave_period, "pitch": self.pitch_period}
        bands = {dof: band for dof, band in bands.items() if dof not in held}
        if all(b is None for b in bands.values()):
            return []
        unchecked = tuple(d for d in ("roll", "pitch") if d in held)
        from ..conventions import DOFS

        periods = natural_periods(loading, hydrodb, stiffness=loading.restoring_matrix(hydrodb, unchecked=unchecked),
                                  held=tuple(DOFS.index(d) for d in held))
        gmt, gml = loading.metacentric_heights(hydrodb, unchecked=unchecked)
        cause = {"roll": f"GMT = {gmt:.4g} m and kxx (radii_of_gyration[0] or inertia)",
                 "heave": "the mass and the database's waterplane",
                 "pitch": f"GML = {gml:.4g} m and kyy (radii_of_gyration[1] or inertia)"}
        field = {"roll": "gmt", "heave": "mass", "pitch": "gml"}
        out = []
        for dof, band in bands.items():
            t = periods.get(dof, float("nan"))
            if band is None or not np.isfinite(t) or _inside(t, band):
                continue
            out.append(Finding(field[dof], f"the undamped {dof} natural period is {t:.3g} s, "
                               f"outside the plausible {band[0]:g}–{band[1]:g} s for a ship; check "
                               f"{cause[dof]} (a unit slip?)", f"{dof}_period"))
        return out

    @staticmethod
    def _block_coefficient(loading, hydrodb, volume) -> float | None:
        lpp, beam = hydrodb.attr("lpp"), hydrodb.attr("beam")
        draft = loading.draft if loading.draft is not None else hydrodb.attr("draft")
        if None in (lpp, beam, draft) or not float(lpp) * float(beam) * float(draft) > 0:
            return None
        return volume / (float(lpp) * float(beam) * float(draft))


def _inside(value: float, band: tuple, slack: float = 0.0) -> bool:
    lo, hi = band
    return lo * (1 - slack) <= value <= hi * (1 + slack)


def _unit_hint(ratio: float, given: str) -> str:
    """A guess at the unit slip behind a volume ratio ∇_loading/∇_database."""
    if given == "mass" and 0.0005 < ratio < 0.002:
        return ": a mass in tonnes, or the volume in m³? give the mass in kg"
    if 500 < ratio < 2000:
        return ": a mass in grams, or a full-scale condition on a model-scale database?"
    return ""
