"""Helpers for engines that read solver text files: numbers, text, and the file's unit system.

Used by the built-in engines (Nemoh, WAMIT, Sesam, AQWA) and open to third-party engines:

* :func:`read_text`, :func:`number`, :func:`leading_numbers`: read a file whatever its bytes and
  turn Fortran-style tokens (``-0.1D+01``) into floats without raising.
* :class:`UnitSystem`, :func:`infer_units`: a file written in a consistent (length L, mass M,
  time s) unit system that states it only through g [L/s²] and ρ [M/L³] (Sesam G-files, AQWA
  ``.AH1``), and the SI factors of the matrices and forces it holds.

Every problem is a :class:`~seakeep_core.errors.HydroDBError` naming the file (``where``).
"""

from __future__ import annotations

from pathlib import Path

import attrs
import numpy as np

from .conventions import STANDARD_GRAVITY
from .errors import HydroDBError

__all__ = ["GRAVITY_RTOL", "LENGTH_UNITS", "MASS_UNITS", "ROTATIONAL", "WATER_DENSITY_RANGE", "UnitSystem",
           "infer_units", "leading_numbers", "number", "read_text"]


def read_text(path) -> str:
    """The text of ``path`` (decoded as latin-1, so any byte decodes) or a HydroDBError naming it."""
    try:
        return Path(path).read_bytes().decode("latin-1")
    except OSError as exc:
        raise HydroDBError(f"{path}: cannot read the file ({exc.strerror or exc})") from None


def number(token: str) -> float | None:
    """A float from a (Fortran-style, ``D`` exponent allowed) token, or ``None`` when it is not one."""
    try:
        return float(token.replace("D", "E").replace("d", "e"))
    except ValueError:
        return None


def leading_numbers(text: str) -> list[float]:
    """The numbers at the start of ``text``, up to the first whitespace-separated token that is not one."""
    values = []
    for token in text.split():
        v = number(token)
        if v is None:
            break
        values.append(v)
    return values


#: length unit [m] → name, recognised from g [L/s²]
LENGTH_UNITS = {1.0: "m", 1e-3: "mm", 0.3048: "ft"}
#: mass unit [kg] → name, recognised from ρ [M/L³]
MASS_UNITS = {1.0: "kg", 1e3: "t", 1e6: "kt (10⁶ kg)", 14.593903: "slug"}
#: plausible density of fresh to salt water [kg/m³]
WATER_DENSITY_RANGE = (990.0, 1060.0)
#: relative tolerance on g when recognising the length unit
GRAVITY_RTOL = 0.01
#: DOF kind: 0 translation, 1 rotation (the exponent of the length unit a rotation adds)
ROTATIONAL = np.array([0, 0, 0, 1, 1, 1])


@attrs.frozen
class UnitSystem:
    """A consistent (L, M, s) unit system and the SI factors of the quantities written in it.

    Attributes
    ----------
    length_m : float
        Size of the file's length unit [m].
    mass_kg : float
        Size of the file's mass unit [kg].
    how : str
        How the units were found (``"inferred from g and rho"`` or ``"given"``).
    """

    length_m: float
    mass_kg: float
    how: str = "given"

    def matrix_factor(self) -> np.ndarray:
        """SI factor of a 6×6 mass, damping or stiffness matrix element: M·L^(r_i + r_j)."""
        r = ROTATIONAL[:, None] + ROTATIONAL[None, :]
        return self.mass_kg * self.length_m**r

    def force_factor(self) -> np.ndarray:
        """SI factor of force/moment per unit wave amplitude, per DOF: M·L^(r_i) (time in s)."""
        return self.mass_kg * self.length_m**ROTATIONAL

    def motion_factor(self) -> np.ndarray:
        """SI factor of motion per unit wave amplitude, per DOF: 1 (m/m), L⁻¹ (rad/m)."""
        return self.length_m ** (-ROTATIONAL.astype(float))

    def drift_factor(self) -> np.ndarray:
        """SI factor of mean drift force/moment per squared wave amplitude: M·L^(r_i − 1)."""
        return self.mass_kg * self.length_m ** (ROTATIONAL - 1.0)

    def density(self, rho: float) -> float:
        """Density in kg/m³ of ``rho`` given in M/L³."""
        return rho * self.mass_kg / self.length_m**3

    def describe(self) -> str:
        """Human-readable summary, e.g. ``"m, kt (10⁶ kg), s (inferred from g and rho)"``."""
        length = LENGTH_UNITS.get(self.length_m, f"{self.length_m:g} m")
        mass = MASS_UNITS.get(self.mass_kg, f"{self.mass_kg:g} kg")
        return f"{length}, {mass}, s ({self.how})"


def infer_units(g: float, rho: float, *, where: str, length_unit_m: float | None = None,
                mass_unit_kg: float | None = None) -> UnitSystem:
    """Find a file's unit system from its gravity and water density.

    Parameters
    ----------
    g : float
        Acceleration of gravity as written in the file [L/s²].
    rho : float
        Water density as written in the file [M/L³].
    where : str
        File and record or line, for error messages.
    length_unit_m, mass_unit_kg : float, optional
        Explicit sizes of the length unit [m] and mass unit [kg]; each is inferred when omitted.

    Raises
    ------
    HydroDBError
        If g or ρ does not match a known unit system and no explicit unit was given, or if the
        resulting SI density is not that of water.
    """
    given = length_unit_m is not None or mass_unit_kg is not None
    if length_unit_m is None:
        length_unit_m = next((size for size in LENGTH_UNITS
                              if abs(g * size / STANDARD_GRAVITY - 1.0) < GRAVITY_RTOL), None)
        if length_unit_m is None:
            raise HydroDBError(f"{where}: unknown units: gravity g = {g!r} is not 9.81 m/s², 9810 mm/s² or "
                               "32.2 ft/s²; pass length_unit_m= (size of the file's length unit in metres)")
    elif not length_unit_m > 0:
        raise HydroDBError(f"{where}: length_unit_m must be > 0 m, got {length_unit_m!r}")
    lo, hi = WATER_DENSITY_RANGE
    if mass_unit_kg is None:
        mass_unit_kg = next((size for size in MASS_UNITS
                             if lo <= rho * size / length_unit_m**3 <= hi), None)
        if mass_unit_kg is None:
            raise HydroDBError(f"{where}: unknown units: water density rho = {rho!r} per cubic "
                               f"{LENGTH_UNITS.get(length_unit_m, 'length unit')} is not {lo:g}–{hi:g} kg/m³ in "
                               "kg, t, 10⁶ kg or slug; pass mass_unit_kg= (size of the file's mass unit in kg)")
    elif not mass_unit_kg > 0:
        raise HydroDBError(f"{where}: mass_unit_kg must be > 0 kg, got {mass_unit_kg!r}")
    units = UnitSystem(float(length_unit_m), float(mass_unit_kg),
                       "given" if given else "inferred from g and rho")
    if not lo <= units.density(rho) <= hi:
        raise HydroDBError(f"{where}: with the units {units.describe()} the water density is "
                           f"{units.density(rho):.6g} kg/m³, not {lo:g}–{hi:g} kg/m³; check length_unit_m and "
                           "mass_unit_kg")
    return units
