"""Nemoh hydrostatics and mass files: ``KH.dat``, ``Hydrostatics.dat``, ``Mechanics/Inertia.dat``.

``KH.dat`` (``KH_<i>.dat`` per body, or one 6N × 6N matrix) is the hydrostatic *and*
gravitational restoring matrix about the rotation point, computed with the centre of gravity
the mesher was given (``XG … ZG`` in ``Hydrostatics.dat``); it is imported as written.
``Hydrostatics.dat`` lines ``XF = x - XG = x_G`` (Y, Z; Capytaine labels all three ``XF``) give
the centre of buoyancy; ``Displacement = V`` and ``Waterplane area = A`` follow (formats.md §5.4).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from seakeep_core import HydroDBError
from seakeep_core.parsing import read_text

from ._text import find, read_matrix

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[EeDd][-+]?\d+)?"


def _candidates(name: str, body: int, n_bodies: int, folders: tuple[str, ...]) -> list[str]:
    stem, ext = name.rsplit(".", 1)
    names = [f"{stem}_{body - 1}.{ext}"] if n_bodies > 1 else []
    return [f"{folder}/{n}" if folder else n for n in [*names, name] for folder in folders]


def _block(matrix: np.ndarray, body: int, path: Path) -> np.ndarray:
    """The 6 × 6 block of ``body`` (1-based) from a 6 × 6 or 6N × 6N matrix."""
    if matrix.shape[0] == 6:
        return matrix
    if matrix.shape[0] < 6 * body:
        raise HydroDBError(f"{path}: a {matrix.shape[0]}×{matrix.shape[0]} matrix has no block for body "
                           f"{body}")
    s = slice(6 * (body - 1), 6 * body)
    return matrix[s, s]


def stiffness(root: Path, body: int, n_bodies: int) -> tuple[np.ndarray, Path]:
    """The restoring matrix of ``body`` and the file it came from."""
    path = find(root, *_candidates("Kh.dat", body, n_bodies, ("Mechanics",)),
                *_candidates("KH.dat", body, n_bodies, ("Mesh", "")))
    if path is None:
        raise HydroDBError(f"{root}: no hydrostatic stiffness file (Mechanics/Kh.dat, Mesh/KH.dat or KH.dat)")
    return _block(read_matrix(path), body, path), path


def mass(root: Path, body: int, n_bodies: int) -> np.ndarray | None:
    """The v3 mass matrix ``Mechanics/Inertia.dat`` of ``body``, if present."""
    path = find(root, *_candidates("Inertia.dat", body, n_bodies, ("Mechanics",)))
    return None if path is None else _block(read_matrix(path), body, path)


def particulars(root: Path, body: int, n_bodies: int) -> tuple[dict, np.ndarray | None]:
    """Centre of buoyancy, displacement and waterplane area from ``Hydrostatics.dat``, if present, and
    the centre of gravity the stiffness was computed with (the ``XG``, ``YG``, ``ZG`` values)."""
    path = find(root, *_candidates("Hydrostatics.dat", body, n_bodies, ("Mesh", "")))
    if path is None:
        return {}, None
    out: dict = {}
    cob, cog = [], []
    for n, line in enumerate(read_text(path).splitlines(), start=1):
        text = line.strip()
        if not text:
            continue
        if m := re.match(rf"[XYZ]F\s*=\s*({_NUM})\s*-\s*[XYZ]G\s*=\s*({_NUM})", text):
            cob.append(float(m.group(1)))
            cog.append(float(m.group(2)))
        elif m := re.match(rf"Displacement\s*=\s*({_NUM})", text, re.IGNORECASE):
            out["displacement_volume"] = float(m.group(1))
        elif m := re.match(rf"Waterplane area\s*=\s*({_NUM})", text, re.IGNORECASE):
            out["waterplane_area"] = float(m.group(1))
        elif not re.match(r"Mass\s*=", text, re.IGNORECASE):
            raise HydroDBError(f"{path}, line {n}: unexpected {text[:60]!r}; expected 'XF = … - XG = …', "
                               f"'Displacement = …', 'Waterplane area = …' or 'Mass = …'")
    if cob and len(cob) != 3:
        raise HydroDBError(f"{path}: {len(cob)} 'XF = … - XG = …' lines, expected 3 (x, y, z)")
    if cob:
        out["center_of_buoyancy"] = np.array(cob)
    return out, (np.array(cog) if cog else None)
