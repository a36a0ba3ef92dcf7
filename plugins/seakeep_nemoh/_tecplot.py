"""Read Nemoh's Tecplot result files (formats.md §5.2, §5.3, §5.5).

Strict (Nemoh v2/v3)::

    VARIABLES="w (rad/s)"
    "A   1   1" "B   1   1"            ← one quoted name per value column
    Zone t="Motion of body    1 in DoF   1",I=   41,F=POINT
      w  A B A B …                     ← I rows

Lenient (Capytaine's imitation): header lines ``...``, zone lines that are just a DOF name
(``Surge``) or ``angle=<rad>``, no row counts, frequencies in rad/s.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from seakeep_core import HydroDBError
from seakeep_core.parsing import number, read_text

_ZONE = re.compile(r'^zone\s+t\s*=\s*"([^"]*)"(?:.*?\bI\s*=\s*(\d+))?', re.IGNORECASE)


@dataclass(frozen=True)
class Zone:
    """One zone: its title, the line it starts on and its numeric rows (n_rows, 1 + n_columns)."""

    title: str
    line: int
    rows: np.ndarray


@dataclass(frozen=True)
class TecFile:
    """A parsed result file; ``omega`` [rad/s] is shared by all zones."""

    path: Path
    lenient: bool
    omega: np.ndarray
    zones: tuple[Zone, ...]


def _to_omega(path: Path, unit_name: str, x: np.ndarray) -> np.ndarray:
    """Convert the first column to ω [rad/s] from its declared unit."""
    u = unit_name.lower().replace(" ", "")
    if "rad/s" in u:
        return x
    if "(hz)" in u:
        return 2 * np.pi * x
    if "(s)" in u:
        return 2 * np.pi / x
    raise HydroDBError(f"{path}, line 1: unknown frequency unit in {unit_name!r}; expected '(rad/s)', '(Hz)' "
                       f"or '(s)'")


def read_tec(path: Path, lenient: bool | None) -> TecFile:
    """Parse a Nemoh (or, leniently, Capytaine-imitation) Tecplot file.

    ``lenient=None`` detects the variant from the first line (``VARIABLES=`` → strict).
    """
    lines = read_text(path).splitlines()
    first = next((n for n, s in enumerate(lines) if s.strip()), None)
    if first is None:
        raise HydroDBError(f"{path}: empty file")
    strict = lines[first].strip().upper().startswith("VARIABLES")
    if lenient is False and not strict:
        raise HydroDBError(f"{path}, line {first + 1}: expected 'VARIABLES=' (Nemoh Tecplot); for "
                           "Capytaine's Nemoh-like export pass lenient=True")
    lenient = not strict
    names: list[str] = []
    zones: list[tuple[str, int, int | None, list[list[float]]]] = []
    width = None
    for n, line in enumerate(lines, start=1):
        text = line.strip()
        if not text:
            continue
        values = [number(t) for t in text.split()]
        if None not in values:
            if not zones:
                raise HydroDBError(f"{path}, line {n}: numbers before the first zone line")
            if not all(math.isfinite(v) for v in values):
                raise HydroDBError(f"{path}, line {n}: non-finite value (NaN or inf) in {text[:80]!r}")
            width = width or (len(names) if strict else len(values))
            if len(values) != width or width < 3 or width % 2 == 0:
                raise HydroDBError(f"{path}, line {n}: {len(values)} columns, expected {width} (frequency "
                                   "then pairs of values); is the line truncated?")
            zones[-1][3].append(values)
            continue
        if not zones and (text.upper().startswith("VARIABLES") or text.startswith('"') or text == "..."):
            names += re.findall(r'"([^"]*)"', text)
            continue
        m = _ZONE.match(text)
        if strict and m is None:
            raise HydroDBError(f"{path}, line {n}: expected a 'Zone t=\"...\",I=...' line or numbers, got "
                               f"{text[:60]!r}")
        zones.append((m.group(1) if m else text, n, int(m.group(2)) if m and m.group(2) else None, []))
    if strict and len(names) < 2:
        raise HydroDBError(f"{path}: the VARIABLES header names no value columns")
    if not zones:
        raise HydroDBError(f"{path}: no zones found")
    out = []
    for title, n, expected, rows in zones:
        count = expected if expected is not None else len(zones[0][3])
        if len(rows) != count or not rows:
            raise HydroDBError(f"{path}, line {n}: zone {title!r} has {len(rows)} rows, expected {count}; "
                               "is the file truncated?")
        out.append(Zone(title, n, np.array(rows)))
    x = out[0].rows[:, 0]
    for z in out[1:]:
        if z.rows.shape[0] != x.size or not np.allclose(z.rows[:, 0], x, rtol=1e-6):
            raise HydroDBError(f"{path}, line {z.line}: zone {z.title!r} lists other frequencies than the "
                               "first zone")
    omega = x if lenient else _to_omega(path, names[0], x)
    if np.any(omega <= 0) or np.any(np.diff(np.sort(omega)) <= 0):
        raise HydroDBError(f"{path}: frequencies must be > 0 and distinct, got {x[:6].tolist()}…")
    return TecFile(Path(path), lenient, omega, tuple(out))
