"""Decode the hydrodynamic records of a G-file (formats.md §2.2) into plain arrays, file units.

Only the layout is decoded here; unit conversion and the seakeep schema are in ``_assemble``.
Every record's field count is checked against its NFIELD and its expected layout, and integer
fields must be integers, so that a corrupt file fails here naming the record and line.
"""

from __future__ import annotations

import math
from pathlib import Path

import attrs
import numpy as np

from seakeep_core import HydroDBError

from ._sif import SifRecord, read_sif

#: IMTYP codes of W1MATRIX (freesif ``get_matrix``)
MATRIX_TYPES = {11: "body mass", 12: "added mass", 21: "potential damping", 22: "viscous damping",
                31: "hydrostatic restoring", 32: "mooring restoring"}
FREQUENCY_DEPENDENT = (12, 21)
#: W1EXFORC/W1MOTION-like records: NFIELD, IBCOND, IWRES, ICOMPL, 6 values (complex or real)
VECTOR_RECORDS = ("W1EXFORC", "W1MOTION")
#: WDRESREF reference types
DIRECTION, FREQUENCY, TIME = 1, 2, 3
WBODY_FIELDS = ("nfield", "ibcond", "clenb", "bmass", "area5", "area6", "vol", "xcg", "ycg", "zcg",
                "xcb", "ycb", "zcb", "xrb", "yrb", "zrb")


@attrs.frozen
class ResultCase:
    """What a result case IWRES refers to: wave direction [rad], frequency [rad/s], time [s]."""

    direction: float | None = None
    omega: float | None = None
    time: float | None = None


@attrs.frozen(eq=False)
class GFile:
    """The decoded content of a Sesam hydrodynamic G-file, in the file's own units.

    Attributes
    ----------
    path : pathlib.Path
        The file.
    producer : str
        Program named in the DATE record (``"WADAM"``, ``"WASIM"``) or ``""``.
    date_text : tuple of str
        The DATE record's text lines.
    g, rho : float
        Gravity [L/s²] and water density [M/L³] as written on WGLOBDEF.
    water_depth : float
        Depth [L]; ``inf`` when WGLOBDEF says IDEPTH = 0.
    conditions : dict
        IBCOND → (IBODY, refcond array (NUMCON, 3)) from WBODCON.
    cases : dict
        IWRES → :class:`ResultCase` from WDRESREF.
    bodies : dict
        IBCOND → dict of WBODY fields (names in ``WBODY_FIELDS``, ``t`` the 4×4 matrix).
    matrices : dict
        (IMTYP, IBCONI, IBCONJ) → list of (IWRES, 6×6 row-major matrix, line).
    vectors : dict
        Record name → {(IBCOND, IWRES): (complex 6-vector, line)} for W1EXFORC, W1MOTION.
    drift : dict
        ``"W2MDRIFT"`` (6 values) / ``"W2HDRIFT"`` (3 values) → {(IBCOND, IWRES): (array, line)}.
    """

    path: Path
    producer: str
    date_text: tuple[str, ...]
    g: float
    rho: float
    water_depth: float
    conditions: dict
    cases: dict
    bodies: dict
    matrices: dict
    vectors: dict
    drift: dict


def _where(path: Path, rec: SifRecord) -> str:
    return f"{path}, record {rec.name} at line {rec.line}"


def _check_count(path: Path, rec: SifRecord, expected: int, layout: str) -> None:
    nfield = rec.values[0]
    if nfield != expected or rec.values.size != expected:
        raise HydroDBError(f"{_where(path, rec)}: expected {expected} numbers ({layout}); NFIELD says "
                           f"{nfield:g} and the record holds {rec.values.size} (truncated or corrupt record?)")


#: Largest integer field accepted (indices, counts): a corrupt value must not size arrays or loops.
MAX_INTEGER = 10**9


def _ints(path: Path, rec: SifRecord, positions, names, minimum: int = 1) -> list[int]:
    out = []
    for pos, name in zip(positions, names, strict=True):
        value = float(rec.values[pos])
        if not (math.isfinite(value) and value == int(value) and minimum <= value <= MAX_INTEGER):
            raise HydroDBError(f"{_where(path, rec)}: field {pos + 1} ({name}) must be an integer ≥ {minimum}, "
                               f"got {value:g} (at most {MAX_INTEGER:g} accepted)")
        out.append(int(value))
    return out


def _globdef(path, rec):
    if rec.values.size < 4:
        raise HydroDBError(f"{_where(path, rec)}: expected NFIELD, G, RO, IDEPTH[, DEPTH], got "
                           f"{rec.values.size} numbers")
    idepth = _ints(path, rec, [3], ["IDEPTH"], minimum=0)[0]
    _check_count(path, rec, 5 if idepth else 4, "NFIELD, G, RO, IDEPTH" + (", DEPTH" if idepth else ""))
    g, rho = float(rec.values[1]), float(rec.values[2])
    depth = float(rec.values[4]) if idepth else np.inf
    for label, value in (("G", g), ("RO", rho), ("DEPTH", depth)):
        if not value > 0:
            raise HydroDBError(f"{_where(path, rec)}: {label} must be > 0, got {value:g}")
    return g, rho, depth


def _resref(path, rec) -> tuple[int, ResultCase]:
    if rec.values.size < 4:
        raise HydroDBError(f"{_where(path, rec)}: expected NFIELD, IWRES, NRESRF, NUMTYP, …")
    iwres, nresrf, numtyp = _ints(path, rec, [1, 2, 3], ["IWRES", "NRESRF", "NUMTYP"])
    _check_count(path, rec, 4 + numtyp * (1 + 2 * nresrf), "NFIELD, IWRES, NRESRF, NUMTYP, NUMTYP × "
                 "(IREFTY, NRESRF × (index, value))")
    if nresrf != 1:
        raise HydroDBError(f"{_where(path, rec)}: NRESRF = {nresrf} references per type is not supported "
                           "(expected 1)")
    refs = {}
    for k in range(numtyp):
        irefty = rec.values[4 + 3 * k]
        if irefty not in (DIRECTION, FREQUENCY, TIME):
            raise HydroDBError(f"{_where(path, rec)}: unknown reference type IREFTY = {irefty:g} (expected 1 "
                               "direction, 2 frequency or 3 time)")
        refs[int(irefty)] = float(rec.values[4 + 3 * k + 2])
    if refs.get(FREQUENCY, 1.0) < 0:
        raise HydroDBError(f"{_where(path, rec)}: negative angular frequency {refs[FREQUENCY]:g} rad/s")
    return iwres, ResultCase(refs.get(DIRECTION), refs.get(FREQUENCY), refs.get(TIME))


def _vector(path, rec):
    if rec.values.size < 4:
        raise HydroDBError(f"{_where(path, rec)}: expected NFIELD, IBCOND, IWRES, ICOMPL, 6 values")
    ibcond, iwres = _ints(path, rec, [1, 2], ["IBCOND", "IWRES"])
    icompl = _ints(path, rec, [3], ["ICOMPL"], minimum=0)[0]
    if icompl > 1:
        raise HydroDBError(f"{_where(path, rec)}: ICOMPL must be 0 or 1, got {icompl}")
    _check_count(path, rec, 16 if icompl else 10, "NFIELD, IBCOND, IWRES, ICOMPL, 6 " +
                 ("complex (Re, Im) pairs" if icompl else "real values"))
    data = rec.values[4:]
    return (ibcond, iwres), (data[0::2] + 1j * data[1::2] if icompl else data.astype(complex))


def decode(path: Path, records: list[SifRecord]) -> GFile:
    """Decode the hydrodynamic records.

    Parameters
    ----------
    path : pathlib.Path
        The file, for messages.
    records : list of SifRecord
        From :func:`seakeep_sesam._sif.read_sif`.

    Returns
    -------
    GFile
    """
    producer, date_text, globdef = "", (), None
    conditions, cases, bodies, matrices = {}, {}, {}, {}
    vectors = {name: {} for name in VECTOR_RECORDS}
    drift = {"W2MDRIFT": {}, "W2HDRIFT": {}}
    for rec in records:
        name = rec.name
        if name == "DATE":
            date_text = rec.text
            for text in rec.text:
                if "PROGRAM:" in text:
                    words = text.split("PROGRAM:", 1)[1].split()
                    words = words[1:] if words[:1] == ["SESAM"] else words
                    producer = words[0].upper() if words else ""
        elif name == "WGLOBDEF":
            if globdef is not None:
                raise HydroDBError(f"{_where(path, rec)}: second WGLOBDEF record (one expected)")
            globdef = _globdef(path, rec)
        elif name == "WBODCON":
            if rec.values.size < 4:
                raise HydroDBError(f"{_where(path, rec)}: expected NFIELD, IBCOND, IBODY, NUMCON, …")
            ibcond, ibody = _ints(path, rec, [1, 2], ["IBCOND", "IBODY"])
            numcon = _ints(path, rec, [3], ["NUMCON"], minimum=0)[0]
            _check_count(path, rec, 4 + 3 * numcon, "NFIELD, IBCOND, IBODY, NUMCON, NUMCON × 3")
            conditions[ibcond] = (ibody, rec.values[4:].reshape(numcon, 3))
        elif name == "WDRESREF":
            iwres, case = _resref(path, rec)
            if iwres in cases:
                raise HydroDBError(f"{_where(path, rec)}: result case IWRES = {iwres} defined twice")
            cases[iwres] = case
        elif name == "WBODY":
            _check_count(path, rec, 32, "NFIELD, IBCOND, CLENB, BMASS, 2 areas, VOL, COG, COB, body "
                         "origin, 4×4 transformation")
            ibcond = _ints(path, rec, [1], ["IBCOND"])[0]
            body = dict(zip(WBODY_FIELDS, rec.values[:16], strict=True))
            body.update(t=rec.values[16:].reshape(4, 4), line=rec.line)
            bodies[ibcond] = body
        elif name == "W1MATRIX":
            _check_count(path, rec, 42, "NFIELD, IMATRX, IBCONI, IBCONJ, IWRES, IMTYP, 36 matrix elements")
            _, ibconi, ibconj = _ints(path, rec, [1, 2, 3], ["IMATRX", "IBCONI", "IBCONJ"])
            iwres, imtyp = _ints(path, rec, [4, 5], ["IWRES", "IMTYP"], minimum=0)
            if imtyp not in MATRIX_TYPES:
                raise HydroDBError(f"{_where(path, rec)}: unknown matrix type IMTYP = {imtyp} (expected one of "
                                   f"{sorted(MATRIX_TYPES)})")
            matrices.setdefault((imtyp, ibconi, ibconj), []).append(
                (iwres, rec.values[6:].reshape(6, 6), rec.line))
        elif name in VECTOR_RECORDS:
            key, value = _vector(path, rec)
            if key in vectors[name]:
                raise HydroDBError(f"{_where(path, rec)}: second {name} for IBCOND, IWRES = {key}")
            vectors[name][key] = (value, rec.line)
        elif name in drift:
            n = 6 if name == "W2MDRIFT" else 3
            _check_count(path, rec, 3 + n, f"NFIELD, IBCOND, IWRES, {n} values")
            key = tuple(_ints(path, rec, [1, 2], ["IBCOND", "IWRES"]))
            drift[name][key] = (rec.values[3:], rec.line)
    if globdef is None:
        raise HydroDBError(f"{path}: no WGLOBDEF record (gravity, water density, depth); is this a "
                           "hydrodynamic G-file?")
    return GFile(Path(path), producer, date_text, *globdef, conditions, cases, bodies, matrices, vectors, drift)


def read_gfile(path) -> GFile:
    """Read and decode a formatted G-file (``G1.SIF``), keeping the file's units.

    Parameters
    ----------
    path : str or path-like
        The formatted ``.SIF`` file.

    Returns
    -------
    GFile
        Raw records by type; :func:`seakeep_sesam.gfile_arrays` puts them on an SI grid.

    Raises
    ------
    HydroDBError
        Naming the file, record and line of anything unreadable or inconsistent.
    """
    path = Path(path)
    return decode(path, read_sif(path))
