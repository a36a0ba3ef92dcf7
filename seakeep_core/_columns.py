"""Units at the output edge: what reports and table columns show, and column names that carry them.

Results are SI inside (rad, m/s², m/s). Tables and reports show angles in degrees, accelerations in g
and ship speeds in knots (DESIGN.md §2), and every CSV column name ends with its unit
(``roll_rms_deg``, ``acc_z@fp_rms_g``, ``speed_kn``, ``amplitude_m_per_m``), or is a label without a
unit (:data:`UNITLESS`). One module owns the conversion so that the summary, the CSV tables and the
figures agree.
"""

from __future__ import annotations

import numpy as np

from .conventions import STANDARD_GRAVITY

_DEG = 180.0 / np.pi
#: SI unit → (factor from SI, unit shown in reports and tables)
_REPORT = {
    "rad": (_DEG, "deg"),
    "rad/s": (_DEG, "deg/s"),
    "rad/s²": (_DEG, "deg/s²"), "rad/s**2": (_DEG, "deg/s²"), "rad/s2": (_DEG, "deg/s²"),
    "m/s²": (1.0 / STANDARD_GRAVITY, "g"), "m/s**2": (1.0 / STANDARD_GRAVITY, "g"),
    "m/s2": (1.0 / STANDARD_GRAVITY, "g"),
}
#: column names that are labels or dimensionless numbers, not quantities with a unit
UNITLESS = frozenset({"sea_state", "response", "criterion", "governing", "area", "dof", "satisfied",
                      "utilisation", "units", "label"})
_NO_UNIT = ("", "-", "1")


def report_units(units: str | None) -> tuple[float, str]:
    """Scale and name for reports: rad → deg, rad/s → deg/s, m/s² → g; other units unchanged.

    >>> report_units("m/s²")[1], report_units("rad")[1], report_units("m")
    ('g', 'deg', (1.0, 'm'))
    """
    units = "" if units is None else str(units).strip()
    return _REPORT.get(units, (1.0, units))


def unit_suffix(units: str) -> str:
    """A unit as a column-name suffix: ``"deg/m"`` → ``"deg_per_m"``, ``"%"`` → ``"pct"``, ``"-"`` → ``""``."""
    units = str(units).strip()
    if units in _NO_UNIT:
        return ""
    text = units.replace("%", "pct").replace("²", "2").replace("³", "3").replace("**", "")
    text = text.replace("/", "_per_").replace("·", "_").replace(".", "_").replace("*", "_").replace(" ", "_")
    return text


def column(name: str, units: str | None) -> str:
    """``name`` followed by its unit: ``column("roll_rms", "deg")`` → ``"roll_rms_deg"``."""
    suffix = unit_suffix(units or "")
    return f"{name}_{suffix}" if suffix else name


def rao_units(is_rotation: bool) -> tuple[float, str]:
    """Scale from SI and the unit of an RAO amplitude in tables: m/m, or deg/m for rotations."""
    return (_DEG, "deg/m") if is_rotation else (1.0, "m/m")
