"""Nemoh file helpers: 6×6 matrices and case-insensitive paths (text and numbers: ``seakeep_core.parsing``)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from seakeep_core import HydroDBError
from seakeep_core.parsing import number, read_text


def read_matrix(path: Path) -> np.ndarray:
    """A whitespace-separated square matrix of size 6N (``KH.dat``, ``Inertia.dat``; N bodies)."""
    rows, lines = [], []
    for n, line in enumerate(read_text(path).splitlines(), start=1):
        tokens = line.split()
        if not tokens:
            continue
        values = [number(t) for t in tokens]
        if None in values or not all(math.isfinite(v) for v in values):
            raise HydroDBError(f"{path}, line {n}: expected finite numbers (a row of a 6×6 matrix), got "
                               f"{line.strip()[:80]!r}")
        rows.append(values)
        lines.append(n)
    size = len(rows)
    for values, n in zip(rows, lines, strict=True):
        if len(values) != size or size % 6:
            raise HydroDBError(f"{path}, line {n}: {len(values)} numbers in a file of {size} rows; expected "
                               "a square matrix of 6 rows per body; is the file truncated?")
    if not size:
        raise HydroDBError(f"{path}: empty file; expected a 6×6 matrix")
    return np.array(rows)


def find(folder: Path, *relative: str) -> Path | None:
    """The first existing file among ``relative`` paths under ``folder``, matched case-insensitively."""
    for rel in relative:
        here = folder
        for part in Path(rel).parts:
            try:
                match = next((p for p in here.iterdir() if p.name.lower() == part.lower()), None)
            except OSError:
                match = None
            if match is None:
                break
            here = match
        else:
            if here.is_file():
                return here
    return None
