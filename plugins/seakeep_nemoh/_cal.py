"""Parse ``Nemoh.cal`` (Nemoh v2 and v3; formats.md §5.1).

Free format: values first, ``!`` starts a comment, lines starting with ``--`` are section
headers. Environment (ρ, g, depth with 0 = infinite, wave measurement point), bodies (mesh, DOF
and force lines ``1 dx dy dz 0 0 0`` = translation, ``2 ax ay az x0 y0 z0`` = rotation about a
point), then the load cases: v2 ``NW WMIN WMAX`` [rad/s], v3 ``TYPE NW MIN MAX`` (TYPE 1 rad/s,
2 Hz, 3 s), and ``NBETA BMIN BMAX`` [deg].
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from seakeep_core import HydroDBError
from seakeep_core.parsing import leading_numbers, read_text

_AXES = {1: ("surge", "sway", "heave"), 2: ("roll", "pitch", "yaw")}


@dataclass(frozen=True)
class Body:
    """One body of ``Nemoh.cal``: seakeep DOF names of its motion and force lines, rotation point."""

    mesh: str
    dofs: tuple[str, ...]
    forces: tuple[str, ...]
    rotation_point: np.ndarray | None


@dataclass(frozen=True)
class NemohCal:
    """The parts of ``Nemoh.cal`` the importer uses (SI; headings in degrees as written)."""

    path: Path
    rho: float
    g: float
    water_depth: float
    wave_point: np.ndarray
    bodies: tuple[Body, ...]
    n_omega: int
    n_beta: int
    version: int


class _Lines:
    """Significant lines of the file with their numbers, consumed in order."""

    def __init__(self, path: Path):
        self.path = path
        self.items = []
        for n, line in enumerate(read_text(path).splitlines(), start=1):
            text = line.split("!", 1)[0].strip()
            if text and not text.startswith("--"):
                self.items.append((n, text))
        self.pos = 0

    def error(self, line: int | None, message: str) -> HydroDBError:
        where = f"{self.path}, line {line}" if line else f"{self.path}"
        return HydroDBError(f"{where}: {message}")

    def next(self, what: str) -> tuple[int, str]:
        if self.pos >= len(self.items):
            raise self.error(None, f"unexpected end of file; expected {what} (is the file truncated?)")
        self.pos += 1
        return self.items[self.pos - 1]

    def numbers(self, what: str, count: int) -> tuple[int, list[float]]:
        n, text = self.next(what)
        values = leading_numbers(text)
        if len(values) < count or not all(np.isfinite(values[:count])):
            raise self.error(n, f"expected {what} ({count} finite number{'s' * (count > 1)}), got "
                                f"{text[:60]!r}")
        return n, values

    def count(self, what: str) -> int:
        n, values = self.numbers(what, 1)
        if values[0] != int(values[0]) or values[0] < 0:
            raise self.error(n, f"expected {what} (an integer >= 0), got {values[0]:g}")
        return int(values[0])


def _motion(lines: _Lines, what: str) -> tuple[str, np.ndarray | None]:
    """A DOF or force line → (seakeep DOF name, rotation point or None)."""
    n, v = lines.numbers(what, 7)
    kind, axis = v[0], np.asarray(v[1:4])
    k = np.flatnonzero(np.abs(axis) > 1e-9)
    if kind not in _AXES or k.size != 1 or not np.isclose(axis[k[0]], 1.0):
        shown = " ".join(f"{x:g}" for x in v[:7])
        raise lines.error(n, f"{what} {shown} is not a translation (1) or rotation (2) along +x, +y or +z; "
                             f"generalised modes are not supported")
    return _AXES[int(kind)][k[0]], (np.asarray(v[4:7]) if kind == 2 else None)


def read_cal(path: Path) -> NemohCal:
    """Parse a ``Nemoh.cal``; errors name the line and what was expected."""
    lines = _Lines(path)
    rho = lines.numbers("RHO [kg/m³]", 1)[1][0]
    g = lines.numbers("G [m/s²]", 1)[1][0]
    n_depth, (depth, *_) = lines.numbers("DEPTH [m] (0 = infinite)", 1)
    if rho <= 0 or g <= 0 or depth < 0:
        raise lines.error(n_depth, f"RHO = {rho:g}, G = {g:g}, DEPTH = {depth:g} must be > 0 (DEPTH 0 = "
                                   "infinite)")
    wave_point = np.asarray(lines.numbers("XEFF YEFF [m]", 2)[1][:2])
    bodies = []
    for b in range(lines.count("the number of bodies")):
        mesh = lines.next(f"the mesh file of body {b + 1}")[1].split()[0]
        lines.numbers(f"NPOINTS NPANELS of body {b + 1}", 2)
        dofs, points = [], []
        for _ in range(lines.count(f"the number of DOFs of body {b + 1}")):
            name, point = _motion(lines, f"a DOF line of body {b + 1}")
            dofs.append(name)
            points.append(point)
        forces = []
        for _ in range(lines.count(f"the number of forces of body {b + 1}")):
            name, point = _motion(lines, f"a force line of body {b + 1}")
            forces.append(name)
            points.append(point)
        for _ in range(lines.count(f"the number of additional lines of body {b + 1}")):
            lines.next("an additional-information line")
        rotations = [p for p in points if p is not None]
        if rotations and not all(np.allclose(p, rotations[0]) for p in rotations):
            raise lines.error(None, f"body {b + 1}: rotations and moments are about different points "
                                    f"{[p.tolist() for p in rotations]}; one reference point is required")
        bodies.append(Body(mesh, tuple(dofs), tuple(forces), rotations[0] if rotations else None))
    n, freq = lines.numbers("the frequency line (v2: NW WMIN WMAX, v3: TYPE NW MIN MAX)", 3)
    version = 3 if len(freq) >= 4 else 2
    n_omega = freq[1] if version == 3 else freq[0]
    if n_omega != int(n_omega) or n_omega < 1:
        raise lines.error(n, f"the number of frequencies must be a positive integer, got {n_omega:g}")
    n_b, beta = lines.numbers("the heading line NBETA BMIN BMAX [deg]", 3)
    if beta[0] != int(beta[0]) or beta[0] < 1:
        raise lines.error(n_b, f"the number of headings must be a positive integer, got {beta[0]:g}")
    if not bodies:
        raise lines.error(None, "no bodies declared")
    return NemohCal(Path(path), rho, g, np.inf if depth == 0 else depth, wave_point, tuple(bodies),
                    int(n_omega), int(beta[0]), version)
