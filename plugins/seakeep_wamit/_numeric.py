"""Line-accurate reading of WAMIT's whitespace-separated numeric files (.1, .2/.3, .4, .hst).

WAMIT files may start with header lines (``NUMHDR=1``: ``WAMIT Numeric Output -- ...``); numbers
are written as ``-1.000000E+00`` or ``-0.100000E+01`` (Fortran ``D`` exponents are accepted too).
Every problem is a :class:`seakeep_core.HydroDBError` naming the file, the line and what was
expected; nothing here lets a raw ``ValueError`` or ``IndexError`` escape.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from seakeep_core import HydroDBError
from seakeep_core.parsing import number, read_text

#: Column layouts, for error messages.
LAYOUTS = {
    ".1": "PER I J A [B]",
    ".2": "PER BETA I Mod Pha Re Im",
    ".3": "PER BETA I Mod Pha Re Im",
    ".3fk": "PER BETA I Mod Pha Re Im",
    ".3sc": "PER BETA I Mod Pha Re Im",
    ".4": "PER BETA I Mod Pha Re Im",
    ".hst": "I J C",
}
COLUMNS = {".1": (4, 5), ".hst": (3,)}


@dataclass(frozen=True)
class Table:
    """The numeric rows of one file.

    Attributes
    ----------
    path : pathlib.Path
        The file read.
    values : ndarray, shape (n_rows, n_columns)
        Numbers, NaN-padded where a row has fewer columns.
    ncols : ndarray of int, shape (n_rows,)
        Number of columns of each row.
    lines : ndarray of int, shape (n_rows,)
        1-based line number of each row in the file.
    """

    path: Path
    values: np.ndarray
    ncols: np.ndarray
    lines: np.ndarray

    def where(self, row: int) -> str:
        """``'<file>, line <n>'`` for row index ``row``."""
        return f"{self.path}, line {int(self.lines[row])}"

    def integers(self, column: int, name: str, minimum: int = 1, maximum: int = 10**6) -> np.ndarray:
        """Column ``column`` as integers in ``minimum``–``maximum``, or an error naming the first bad line."""
        v = self.values[:, column]
        bad = np.flatnonzero((v != np.round(v)) | (v < minimum) | (v > maximum))
        if bad.size:
            raise HydroDBError(f"{self.where(bad[0])}: {name} must be an integer >= {minimum}, got "
                               f"{v[bad[0]]:.6g} (at most {maximum} accepted)")
        return v.astype(int)

    def select(self, mask: np.ndarray) -> Table:
        """The rows where ``mask`` is true."""
        return Table(self.path, self.values[mask], self.ncols[mask], self.lines[mask])


def read_table(path: Path, suffix: str) -> Table:
    """Read the numeric rows of a WAMIT file of type ``suffix`` (``'.1'``, ``'.3'``, ``'.hst'``, …).

    Leading lines that are mostly text are headers and skipped; after the first data row, any
    non-numeric token, a wrong number of columns or a non-finite value is an error naming the line.
    """
    layout = LAYOUTS[suffix]
    allowed = COLUMNS.get(suffix, (7,))
    lines = read_text(path).splitlines()
    tokens = [line.split() for line in lines]
    start = 0
    while start < len(tokens):  # header lines before the data
        values = [number(t) for t in tokens[start]]
        if values and (None not in values or 2 * values.count(None) < len(values)):
            break
        start += 1
    rows = [n for n in range(start, len(tokens)) if tokens[n]]
    counts = np.array([len(tokens[n]) for n in rows], dtype=int)
    try:  # fast path: every token a plain float
        flat = np.array([t for n in rows for t in tokens[n]], dtype=float)
    except ValueError:
        flat = None
    if flat is None:
        for n in rows:
            bad = next((t for t in tokens[n] if number(t) is None), None)
            if bad is not None:
                raise HydroDBError(f"{path}, line {n + 1}: {bad[:40]!r} is not a number (expected the "
                                   "columns "
                                   f"{layout})")
        flat = np.array([number(t) for n in rows for t in tokens[n]], dtype=float)
    if not rows:
        raise HydroDBError(f"{path}: no numeric rows found (expected the columns {layout})")
    wrong = np.flatnonzero(~np.isin(counts, allowed))
    if wrong.size:
        n = rows[wrong[0]]
        raise HydroDBError(f"{path}, line {n + 1}: {counts[wrong[0]]} columns, expected "
                           f"{' or '.join(map(str, allowed))} ({layout}); is the file truncated?")
    width = max(allowed)
    offsets = np.concatenate([[0], np.cumsum(counts)[:-1]])
    values = np.full((len(rows), width), np.nan)
    for c in range(width):
        has = counts > c
        values[has, c] = flat[offsets[has] + c]
    bad = np.flatnonzero(~np.isfinite(flat))
    if bad.size:
        row = int(np.searchsorted(offsets, bad[0], side="right") - 1)
        raise HydroDBError(f"{path}, line {rows[row] + 1}: non-finite value in "
                           f"{lines[rows[row]].strip()[:80]!r} "
                           f"(expected finite numbers {layout})")
    return Table(Path(path), values, counts, np.array(rows) + 1)


def first_column_omega(table: Table, iperout: int, g: float, ulen: float, water_depth: float) -> np.ndarray:
    """Frequencies [rad/s] of each row from WAMIT's first column.

    ``PER = -1`` is ω = 0 and ``PER = 0`` is ω = ∞ (WAMIT's convention for the zero- and
    infinite-frequency limits). Otherwise IPEROUT selects the meaning: 1 period [s], 2 ω [rad/s],
    3 infinite-depth wavenumber KL = ω²L/g, 4 finite-depth wavenumber νL with ν tanh(νh) = ω²/g.
    """
    first = table.values[:, 0]
    zero, inf = first == -1.0, first == 0.0
    regular = ~(zero | inf)
    bad = np.flatnonzero(regular & (first <= 0))
    if bad.size:
        raise HydroDBError(f"{table.where(bad[0])}: first column {first[bad[0]]:g} is not a valid period/"
                           f"frequency (expected > 0, or -1 for ω = 0, 0 for ω = ∞)")
    x = np.where(regular, first, 1.0)
    if iperout == 1:
        omega = 2.0 * np.pi / x
    elif iperout == 2:
        omega = x
    elif iperout == 3:
        omega = np.sqrt(g * x / ulen)
    else:
        k = x / ulen
        omega = np.sqrt(g * k * (1.0 if np.isinf(water_depth) else np.tanh(k * water_depth)))
    return np.where(zero, 0.0, np.where(inf, np.inf, omega))


def check_unique(keys: np.ndarray, table: Table, what: str) -> None:
    """Raise naming the line of the first repeated ``keys`` entry (e.g. the same PER, I, J twice)."""
    order = np.argsort(keys, kind="stable")
    dup = np.flatnonzero(np.diff(keys[order]) == 0)
    if dup.size:
        first, second = sorted((int(order[dup[0]]), int(order[dup[0] + 1])))
        raise HydroDBError(f"{table.where(second)}: duplicate {what} (already given on line "
                           f"{int(table.lines[first])})")
