"""The ``[checks]`` table: physical consistency of ``[loading]`` with the hydro database, as errors.

``seakeep validate`` and ``seakeep run`` refuse a loading condition whose mass disagrees with the
database's displaced volume, whose natural periods or block coefficient are implausible for a ship
(docs/motions.md, "Physical consistency checks"); each error names the key, its value, what it
implies and the ``checks.*`` key that accepts it deliberately.
"""

from __future__ import annotations

from ..errors import AnalysisFileError, SeakeepError
from ..motions._checks import PhysicalChecks
from ._fields import Checker

#: PhysicalChecks field → (its [checks] band/tolerance key, the [checks] key that switches it off)
_KEYS = {
    "displacement_tolerance": ("checks.displacement_tolerance", "checks.allow_displacement_mismatch"),
    "roll_period": ("checks.roll_period_s", "checks.allow_implausible_periods"),
    "heave_period": ("checks.heave_period_s", "checks.allow_implausible_periods"),
    "pitch_period": ("checks.pitch_period_s", "checks.allow_implausible_periods"),
    "block_coefficient": ("checks.block_coefficient", "checks.allow_implausible_block_coefficient"),
    "froude_number": ("checks.froude_number_max", "checks.allow_high_speed"),
}


def physical_checks(checker: Checker, table: dict) -> PhysicalChecks:
    """The :class:`PhysicalChecks` a ``[checks]`` table asks for (allowed checks switched off)."""
    periods = not table["allow_implausible_periods"]
    try:
        return PhysicalChecks(
            displacement_tolerance=None if table["allow_displacement_mismatch"] else table["displacement_tolerance"],
            roll_period=table["roll_period_s"] if periods else None,
            heave_period=table["heave_period_s"] if periods else None,
            pitch_period=table["pitch_period_s"] if periods else None,
            block_coefficient=None if table["allow_implausible_block_coefficient"] else table["block_coefficient"],
            froude_number=None if table["allow_high_speed"] else table["froude_number_max"])
    except SeakeepError as exc:
        raise AnalysisFileError(f"{checker.file}: [checks]: {exc}") from None


def enforce(checker: Checker, checks: PhysicalChecks, loading, given: dict, hydrodb, held=(), speeds=None,
            speeds_key: str = "motions.speeds_kn") -> None:
    """Raise :class:`AnalysisFileError` listing every failed check, in the analysis file's keys.

    ``held`` names the DOFs ``[motions] restrained`` holds (no natural-period check for them); ``speeds`` [m/s]
    are checked against the Froude-number limit, reported under ``speeds_key``."""
    db = hydrodb.interp(draft=loading.draft) if loading.draft is not None else hydrodb
    try:
        found = checks.findings(loading, db, held=tuple(held))
        found += checks.speed_findings([] if speeds is None else speeds, db)
    except SeakeepError as exc:
        raise AnalysisFileError(f"{checker.file}: [loading]: {exc}") from None
    if not found:
        return
    lines = [f"{checker.file}: [loading] / [motions] is physically inconsistent with the hydro database "
             f"({hydrodb.attr('source_file', 'vessel.hydrodb')}):"]
    for f in found:
        key = speeds_key if f.quantity == "speeds" else f"loading.{f.quantity}"
        value = given.get(f.quantity)
        shown = f"{key} = {value!r}" if value is not None else f"{key} (not given: derived from the database)"
        band, switch = _KEYS[f.override]
        lines.append(f"  - {shown}: {f.message}. If this is deliberate, set {switch} = true (or change {band})")
    raise AnalysisFileError("\n".join(lines))
