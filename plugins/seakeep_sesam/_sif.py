"""The formatted Sesam interface file container (``.SIF``), formats.md §2.1.

Fixed columns: an 8-character record name (blank on continuation lines), then up to four numbers of
16 characters each (Fortran E16.8). A record is its named line plus the continuation lines after it.
Text records (``DATE``, ``TEXT``) carry ``nlines`` lines of text after their header numbers. Named
lines whose first number is negative are not data (formats.md §2.1) and are dropped with their
continuation lines.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import attrs
import numpy as np

from seakeep_core import HydroDBError

NAME_WIDTH = 8
FIELD_WIDTH = 16
TEXT_RECORDS = ("DATE", "TEXT")
_NAME = re.compile(r"[A-Z][A-Z0-9]{0,7}")
#: Fortran drops the "E" of three-digit exponents: 1.0-100 means 1.0E-100
_FORTRAN_EXPONENT = re.compile(r"(?<=[0-9.])([+-]\d{3})$")
#: bytes that never occur in a formatted SIF outside text records (binary .SIU/.SIN content)
_BINARY = re.compile(rb"[\x01-\x08\x0e-\x1f\x7f-\xff]")


@attrs.frozen
class SifRecord:
    """One record: its name, its numbers and where it starts.

    Attributes
    ----------
    name : str
        Record name (``WBODY``, ``W1MATRIX``, …).
    values : numpy.ndarray
        All numbers of the record, continuation lines included.
    line : int
        1-based line number of the named line.
    text : tuple of str
        The text lines of a ``DATE``/``TEXT`` record (empty otherwise).
    """

    name: str
    values: np.ndarray
    line: int
    text: tuple[str, ...] = ()


def _number(field: str, path: Path, lineno: int, column: int) -> float:
    text = field.strip(" \0")
    try:
        value = float(text)  # fast path: plain E16.8
    except ValueError:
        value = None
    try:
        value = float(_FORTRAN_EXPONENT.sub(r"E\1", text)) if value is None else value
    except ValueError:
        raise HydroDBError(f"{path}, line {lineno}, columns {column}–{column + FIELD_WIDTH - 1}: cannot "
                           f"read {text!r} as a number (expected E16.8 fields)") from None
    if not math.isfinite(value):
        raise HydroDBError(f"{path}, line {lineno}, columns {column}–{column + FIELD_WIDTH - 1}: "
                           f"non-finite value {text!r}")
    return value


def _numbers(line: str, path: Path, lineno: int) -> list[float]:
    body = line[NAME_WIDTH:].rstrip(" \0\t")
    out = []
    for start in range(0, len(body), FIELD_WIDTH):
        field = body[start:start + FIELD_WIDTH]
        if not field.strip(" \0"):
            raise HydroDBError(f"{path}, line {lineno}, columns {NAME_WIDTH + start + 1}–"
                               f"{NAME_WIDTH + start + FIELD_WIDTH}: empty field between numbers")
        out.append(_number(field, path, lineno, NAME_WIDTH + start + 1))
    return out


def read_sif(path: Path) -> list[SifRecord]:
    """Split a formatted SIF into records.

    Parameters
    ----------
    path : pathlib.Path
        The ``.SIF`` file.

    Returns
    -------
    list of SifRecord
        In file order, without the non-data lines (negative first number).

    Raises
    ------
    HydroDBError
        Naming the file and line for unreadable numbers, truncated text records, continuation
        lines without a record and binary content.
    """
    try:
        raw = Path(path).read_bytes()
    except OSError as exc:
        raise HydroDBError(f"{path}: cannot read the file: {exc}") from exc
    lines = raw.decode("latin-1").splitlines()
    records: list[SifRecord] = []
    pending: tuple[str, list[float], int] | None = None
    skipping = False
    index = 0

    def flush():
        if pending is not None and not skipping:
            records.append(SifRecord(pending[0], np.asarray(pending[1], dtype=float), pending[2]))

    while index < len(lines):
        line, lineno = lines[index], index + 1
        index += 1
        name = line[:NAME_WIDTH].strip(" \0")
        if not name:
            if not line.strip(" \0\t"):
                continue
            if pending is None:
                raise HydroDBError(f"{path}, line {lineno}: continuation line before any record")
            if _BINARY.search(line.encode("latin-1")):
                raise HydroDBError(f"{path}, line {lineno}: binary content; only the formatted .SIF is "
                                   "supported (convert .SIU/.SIN to formatted SIF in Sesam)")
            pending[1].extend(_numbers(line, path, lineno))
            continue
        if not _NAME.fullmatch(name):
            raise HydroDBError(f"{path}, line {lineno}: {name!r} is not a SIF record name (upper-case "
                               "letters and digits in columns 1–8); is this a formatted Sesam .SIF?")
        flush()
        pending, skipping = None, False
        numbers = _numbers(line, path, lineno)
        if not numbers:
            raise HydroDBError(f"{path}, line {lineno}: record {name} has no numbers")
        if name in TEXT_RECORDS:
            nlines = numbers[2] if len(numbers) == 4 else -1.0
            if nlines < 0 or nlines != int(nlines):
                raise HydroDBError(f"{path}, line {lineno}: {name} header must be 4 numbers (…, …, number of "
                                   f"text lines, characters per line), got {numbers}")
            nlines = int(nlines)
            if index + nlines > len(lines):
                raise HydroDBError(f"{path}, line {lineno}: {name} announces {nlines} text lines but the file "
                                   f"ends after {len(lines) - index} (truncated file?)")
            text = tuple(s[NAME_WIDTH:].strip(" \0") for s in lines[index:index + nlines])
            records.append(SifRecord(name, np.asarray(numbers), lineno, text))
            index += nlines
            continue
        pending, skipping = (name, numbers, lineno), numbers[0] < 0
    flush()
    return records


def sniff(path: Path, size: int = 65536) -> tuple[bool, str]:
    """Cheap look at the head of a file: (looks like a hydrodynamic G-file, producer program).

    Parameters
    ----------
    path : path-like
        The file.
    size : int
        Bytes read from its start.

    Returns
    -------
    tuple of (bool, str)
        Whether a hydrodynamic record (WGLOBDEF, WBODCON, WDRESREF, WBODY, W1…) starts a line, and the
        program named on the DATE text's ``PROGRAM:`` line (``"WADAM"``, ``"WASIM"``, …) or ``""``.
        Never raises.
    """
    try:
        with open(path, "rb") as handle:
            head = handle.read(size).decode("latin-1")
    except (OSError, TypeError, ValueError):
        return False, ""
    first = head.lstrip("\r\n")[:NAME_WIDTH].strip(" \0")
    if first not in ("IDENT", "DATE", "TEXT") and not first.startswith("W"):
        return False, ""
    hydro = re.search(r"^(WGLOBDEF|WBODCON|WDRESREF|WBODY|W1MATRIX|W1EXFORC|W1MOTION)\b", head, re.M)
    match = re.search(r"PROGRAM:\s*(?:SESAM\s+)?([A-Z][A-Z0-9_]*)", head)
    return hydro is not None, match.group(1).upper() if match else ""
