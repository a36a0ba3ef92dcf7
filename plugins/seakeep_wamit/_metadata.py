"""Metadata a WAMIT run leaves beside its numeric files: g, ULEN, depth, XBODY, volumes, mass.

Sources (formats.md §4.6): ``.out`` (``Gravity: … Length scale: …``, ``Water depth:``,
``XBODY = … YBODY = … ZBODY = … PHIBODY = …``, ``Volumes (VOLX,VOLY,VOLZ):``,
``Center of Buoyancy (Xb,Yb,Zb):``), ``.mmx`` (g, ULEN, normalised mass matrix per body),
``.gdf`` (line 2 ``ULEN GRAV``), ``.pot`` (line 2 ``HBOT``; per body a ``.gdf`` name then
``XBODY(1-4)``), ``.frc`` alternative form 2 (line 3 ``RHO``) and ``.cfg`` / ``config.wam``
(``IPEROUT``/``IPERIO``). Each value remembers which file gave it. ρ appears in no numeric file.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from seakeep_core import HydroDBError
from seakeep_core.parsing import number, read_text

FAMILY = (".1", ".2", ".3", ".3fk", ".3sc", ".4", ".hst", ".out", ".mmx", ".pot", ".frc", ".cfg", ".gdf")
_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[EeDd][-+]?\d+)?"


@dataclass
class Body:
    """What the metadata files say about one body (lengths dimensional, as WAMIT prints them)."""

    name: str = ""
    xbody: np.ndarray | None = None  # (x, y, z, phi_deg) of the body origin in the global frame
    volume: float | None = None  # VOLZ [m³]
    cob: np.ndarray | None = None  # centre of buoyancy in body coordinates [m]
    cog: np.ndarray | None = None  # centre of gravity in body coordinates [m]
    mass: np.ndarray | None = None  # (6, 6) mass matrix / (ρ L^k)


@dataclass
class Metadata:
    """Values found in the metadata files; each scalar is ``(value, source description)``."""

    g: tuple[float, str] | None = None
    ulen: tuple[float, str] | None = None
    rho: tuple[float, str] | None = None
    water_depth: tuple[float, str] | None = None
    iperout: tuple[int, str] | None = None
    bodies: list[Body] = field(default_factory=list)

    def body(self, index: int) -> Body:
        """Body ``index`` (0-based), growing the list as needed."""
        while len(self.bodies) <= index:
            self.bodies.append(Body())
        return self.bodies[index]


def family(path: Path) -> dict[str, Path]:
    """The files of the WAMIT run that ``path`` (a member file or the stem) belongs to.

    Matching is case-insensitive; ``config.wam`` in the same folder is returned as ``'config'``.
    """
    path = Path(path)
    stem = path.parent / path.stem if path.suffix.lower() in FAMILY else path
    folder = stem.parent if str(stem.parent) else Path(".")
    try:
        listing = {p.name.lower(): p for p in folder.iterdir() if p.is_file()}
    except OSError as exc:
        raise HydroDBError(f"{path}: cannot list the folder {folder} ({exc})") from None
    names = {sfx: (stem.name + sfx).lower() for sfx in FAMILY}
    found = {sfx: listing[name] for sfx, name in names.items() if name in listing}
    if "config.wam" in listing:
        found["config"] = listing["config.wam"]
    return found


def _floats(text: str) -> list[float]:
    return [float(t.replace("D", "E").replace("d", "e")) for t in re.findall(_NUM, text)]


def _leading_numbers(line: str) -> list[float]:
    values = []
    for token in line.split():
        v = number(token)
        if v is None:
            break
        values.append(v)
    return values


_VOLUMES = rf"Volumes \(VOLX,VOLY,VOLZ\):\s*{_NUM}\s+{_NUM}\s+({_NUM})"
_COB = rf"Center of Buoyancy \(Xb,Yb,Zb\):\s*({_NUM})\s+({_NUM})\s+({_NUM})"
_COG = rf"Center of Gravity:?\s*\(Xg,Yg,Zg\):?\s*({_NUM})\s+({_NUM})\s+({_NUM})"


def _bodies(meta: Metadata, text: str) -> None:
    """Per-body volumes, centres of buoyancy and gravity (in order of appearance), where not yet known."""
    for pattern, attr in ((_VOLUMES, "volume"), (_COB, "cob"), (_COG, "cog")):
        for b, m in enumerate(re.finditer(pattern, text)):
            body = meta.body(b)
            if getattr(body, attr) is None:
                values = _floats(" ".join(m.groups()))
                setattr(body, attr, values[0] if attr == "volume" else np.array(values))


def _from_out(meta: Metadata, path: Path) -> None:
    text = read_text(path)
    if m := re.search(rf"Gravity:\s*({_NUM})\s+Length scale:\s*({_NUM})", text):
        g, ulen = _floats(m.group(1) + " " + m.group(2))
        meta.g, meta.ulen = (g, f"{path.name} 'Gravity:'"), (ulen, f"{path.name} 'Length scale:'")
    if m := re.search(rf"Water depth:\s*({_NUM}|infinite)", text, re.IGNORECASE):
        depth = np.inf if m.group(1).lower() == "infinite" else _floats(m.group(1))[0]
        meta.water_depth = (depth, f"{path.name} 'Water depth:'")
    pattern = rf"XBODY\s*=\s*({_NUM})\s*YBODY\s*=\s*({_NUM})\s*ZBODY\s*=\s*({_NUM})\s*PHIBODY\s*=\s*({_NUM})"
    for b, m in enumerate(re.finditer(pattern, text)):
        meta.body(b).xbody = np.array(_floats(" ".join(m.groups())))
    _bodies(meta, text)


def _from_mmx(meta: Metadata, path: Path) -> None:
    text = read_text(path)
    if meta.g is None and (m := re.search(rf"Gravity:\s*({_NUM})\s+Length scale:\s*({_NUM})", text)):
        g, ulen = _floats(m.group(1) + " " + m.group(2))
        meta.g, meta.ulen = (g, f"{path.name} 'Gravity:'"), (ulen, f"{path.name} 'Length scale:'")
    _bodies(meta, text)
    lines = text.splitlines()
    starts = [n for n, line in enumerate(lines) if "normalized mass matrix" in line.lower()]
    for b, start in enumerate(starts):
        mass = np.zeros((6, 6))
        seen = False
        for n in range(start + 1, len(lines)):
            values = _leading_numbers(lines[n])
            if len(values) != 3:
                if seen:
                    break
                continue  # the 'I J MASS(I,J)/RHO' caption
            seen = True
            i, j, v = values
            if not (1 <= i <= 6 and 1 <= j <= 6 and i == int(i) and j == int(j)):
                raise HydroDBError(f"{path}, line {n + 1}: mass-matrix indices must be 1..6, got {i:g} {j:g}")
            mass[int(i) - 1, int(j) - 1] = v
        meta.body(b).mass = mass


def _from_pot(meta: Metadata, path: Path) -> None:
    lines = read_text(path).splitlines()
    if meta.water_depth is None and len(lines) > 1 and (hbot := _leading_numbers(lines[1])):
        meta.water_depth = (np.inf if hbot[0] <= 0 else hbot[0], f"{path.name} line 2 (HBOT)")
    b = 0
    for n, line in enumerate(lines):
        tokens = line.split()
        if tokens and tokens[0].lower().endswith(".gdf"):
            xbody = _leading_numbers(lines[n + 1]) if n + 1 < len(lines) else []
            if len(xbody) < 4:
                raise HydroDBError(f"{path}, line {n + 2}: expected XBODY(1-4) (4 numbers) after the "
                                   f"geometry file {tokens[0]!r}")
            body = meta.body(b)
            body.name = tokens[0].rsplit(".", 1)[0]
            if body.xbody is None:
                body.xbody = np.array(xbody[:4])
            b += 1


def _from_gdf(meta: Metadata, path: Path) -> None:
    lines = read_text(path).splitlines()
    values = _leading_numbers(lines[1]) if len(lines) > 1 else []
    if len(values) < 2:
        raise HydroDBError(f"{path}, line 2: expected 'ULEN GRAV' (2 numbers)")
    if meta.ulen is None:
        meta.ulen = (values[0], f"{path.name} line 2 (ULEN)")
    if meta.g is None:
        meta.g = (values[1], f"{path.name} line 2 (GRAV)")


def _from_frc(meta: Metadata, path: Path) -> None:
    lines = [line for line in read_text(path).splitlines() if line.strip()]
    # alternative form 2: header, IOPTN, RHO, XCG YCG ZCG, IMASS …; form 1 has 3 XPRDCT numbers on line 5
    if len(lines) >= 5 and len(_leading_numbers(lines[4])) == 1 and len(_leading_numbers(lines[3])) == 3:
        rho = _leading_numbers(lines[2])
        if len(rho) == 1 and rho[0] > 0:
            meta.rho = (rho[0], f"{path.name} line 3 (RHO, alternative form 2)")


def _from_cfg(meta: Metadata, path: Path) -> None:
    text = read_text(path)
    for key in ("IPEROUT", "IPERIO"):
        if meta.iperout is None and (m := re.search(rf"^\s*{key}\s*=\s*(\d+)", text, re.MULTILINE | re.I)):
            meta.iperout = (int(m.group(1)), f"{path.name} {key}")


def read_metadata(files: dict[str, Path]) -> Metadata:
    """Collect metadata from the run's files, the most specific source first."""
    meta = Metadata()
    for key, reader in ((".out", _from_out), (".mmx", _from_mmx), (".gdf", _from_gdf),
                        (".pot", _from_pot), (".frc", _from_frc), (".cfg", _from_cfg), ("config", _from_cfg)):
        if key in files:
            reader(meta, files[key])
    return meta
