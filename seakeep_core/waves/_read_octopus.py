"""Octopus ``.oct`` spectra files (the text format wavespectra reads and writes), one or several sites.

A file is one block per site (wavespectra's ``to_octopus`` writes "one location header per site"):
a header (description, ``nfreqs``, ``ndir``, ``nrecs``, ``Latitude``, ``Longitude``, ``Depth``), then
``nrecs`` records, each a ``CCYYMM,DDHHmm,...`` summary (with ``HSig``), a ``freq,...`` row and one
row per direction (coming-from, deg) of variance *per bin* [m²], then the ``fSpec`` and ``den`` rows.
Densities are the bin values / (Δf Δdir) with bin-centred Δf.

Every number is checked where it is read (counts positive integers, frequencies positive and
increasing, directions in [0, 360] deg, variances per bin within 0–1e4 m², HSig within 0–100 m,
position finite); every
site must share the first site's frequencies, directions and times. A multi-site file gives a
``site`` dimension; a single-site file keeps the ``(time, freq, dir)`` layout.
"""

from __future__ import annotations

import numpy as np

from ._textfile import TextFile, bin_widths
from ._wavespectra import make_dataset

_HEADER = ("nfreqs", "ndir", "nrecs", "latitude", "longitude", "depth")
_COORDINATE_ATTRS = {"hsig": ("m", "significant wave height stated by the file (HSig)"),
                     "latitude": ("degree_north", "site latitude"),
                     "longitude": ("degree_east", "site longitude"), "depth": ("m", "water depth at the site")}
#: Largest count accepted for nfreqs / ndir (a corrupt header must not drive the reader).
MAX_BINS = 100_000
#: Largest variance per (frequency, direction) bin [m²] and HSig [m] accepted: far above any sea
#: (Hs = 100 m is m0 = 625 m²), far below overflow.
MAX_VARIANCE, MAX_HSIG = 1e4, 100.0


def _csv_numbers(f: TextFile, line: str, what: str, count: int | None = None) -> np.ndarray:
    """Comma-separated finite numbers after the row label (the first ``count`` of them, if given)."""
    tokens = [v for v in line.split(",")[1:] if v.strip()][:count]
    try:
        values = np.array([float(v) for v in tokens], dtype=float)
    except ValueError:
        raise f.error(f"expected comma-separated numbers ({what}), got {line.strip()[:60]!r}") from None
    if not np.all(np.isfinite(values)):
        raise f.error(f"non-finite value in the {what}: {line.strip()[:60]!r}")
    return values


def _count(f: TextFile, value: float, key: str) -> int:
    if not (np.isfinite(value) and value == int(value) and 1 <= value <= MAX_BINS):
        raise f.error(f"{key} must be an integer in 1..{MAX_BINS}, got {value:.6g}")
    return int(value)


def _header(f: TextFile) -> dict:
    while not f.next("the description line").strip():
        pass
    header = {}
    for key in _HEADER:
        line = f.next(f"the {key} line")
        name, _, value = line.partition(",")
        if name.strip().lower() != key:
            raise f.error(f"expected '{key},<value>', got {line.strip()[:40]!r}")
        header[key] = f.first_float(value, key)
        if not np.isfinite(header[key]):
            raise f.error(f"{key} must be finite, got {value.strip()[:20]!r}")
    for key in ("nfreqs", "ndir", "nrecs"):
        header[key] = _count(f, header[key], key)
    if not (-90 <= header["latitude"] <= 90 and -360 <= header["longitude"] <= 360 and header["depth"] >= 0):
        raise f.error(f"site position out of range: latitude {header['latitude']:g} deg, longitude "
                      f"{header['longitude']:g} deg, depth {header['depth']:g} m")
    return header


def _record(f: TextFile, nf: int, nd: int) -> tuple[np.datetime64, float, np.ndarray, np.ndarray, np.ndarray]:
    """One record: time, HSig [m], frequencies [Hz], directions [deg], variance per bin (freq, dir) [m²]."""
    line = f.next("a CCYYMM record header")
    while not line.startswith("CCYYMM"):
        if line.strip():
            raise f.error(f"expected the 'CCYYMM,...' record header, got {line.strip()[:40]!r}")
        line = f.next("a CCYYMM record header")
    names = [n.strip() for n in line.split(",")]
    values = [v.strip().lstrip("'") for v in f.next("a record summary").split(",")]
    try:
        stamp = values[0] + values[1]
        time = np.datetime64(f"{stamp[:4]}-{stamp[4:6]}-{stamp[6:8]}T{stamp[8:10]}:{stamp[10:12]}")
        hsig = float(values[names.index("HSig")])
    except (ValueError, IndexError):
        raise f.error("malformed record summary (date or HSig)") from None
    if not (np.isfinite(hsig) and 0 <= hsig <= MAX_HSIG):
        raise f.error(f"HSig must be finite and within 0–{MAX_HSIG:g} m, got {hsig:g}")
    line = f.next("the freq row")
    if not line.startswith("freq"):
        raise f.error(f"expected the 'freq,...' row, got {line.strip()[:40]!r}")
    freq = _csv_numbers(f, line, "frequencies", nf)
    if freq.size != nf:
        raise f.error(f"expected {nf} frequencies, got {freq.size}")
    if np.any(freq <= 0) or np.any(np.diff(freq) <= 0):
        raise f.error("frequencies must be > 0 Hz and strictly increasing")
    table = [_csv_numbers(f, "x," + f.next("a direction row"), "direction row", nf + 1) for _ in range(nd)]
    if any(row.size < nf + 1 for row in table):
        raise f.error(f"direction rows must have a direction and {nf} values")
    table = np.array(table)
    if np.any(table[:, 0] < 0) or np.any(table[:, 0] > 360):
        raise f.error(f"directions must lie in [0, 360] deg, got {table[:, 0].tolist()[:8]}")
    if np.any(table[:, 1:] < 0) or np.any(table[:, 1:] > MAX_VARIANCE):
        raise f.error(f"variance per bin must lie within 0–{MAX_VARIANCE:g} m² in the direction rows")
    for row in ("fSpec", "den"):
        if not f.next(f"the {row} row").startswith(row):
            raise f.error(f"expected the '{row},...' row")
    return time, hsig, freq, table[:, 0], table[:, 1:].T


def _site(f: TextFile) -> dict:
    header = _header(f)
    start = f.pos - len(_HEADER)  # the description line
    records = [_record(f, header["nfreqs"], header["ndir"]) for _ in range(header["nrecs"])]
    times, hsig, freqs, dirs, energies = (list(x) for x in zip(*records, strict=True))
    for k in range(1, len(records)):
        if not (np.array_equal(freqs[k], freqs[0]) and np.array_equal(dirs[k], dirs[0])):
            raise f.error(f"record {k + 1} of the site starting on line {start} has other frequencies or "
                          f"directions than its first record")
    return {**header, "line": start, "time": np.array(times), "hsig": np.array(hsig), "freq": freqs[0],
            "dir": dirs[0], "energy": np.array(energies)}


def read_octopus(path):
    """Read an Octopus ``.oct`` file into a wavespectra-style dataset.

    Returns
    -------
    xarray.Dataset
        ``efth(time, freq, dir)`` for a single-site file, ``efth(time, site, freq, dir)`` with
        ``latitude``/``longitude``/``depth`` coordinates per site for a file of several sites; the
        per-record ``HSig`` [m] is the ``hsig`` coordinate (the file's own stated Hs).

    Raises
    ------
    InputError
        Naming the file and line: malformed or out-of-range numbers, or sites that do not share
        the first site's frequencies, directions and times.
    """
    f = TextFile(path)
    sites = [_site(f)]
    while not f.at_end():
        sites.append(_site(f))
    first = sites[0]
    for s in sites[1:]:
        same = (np.array_equal(s["freq"], first["freq"]) and np.array_equal(s["dir"], first["dir"])
                and np.array_equal(s["time"], first["time"]))
        if not same:
            raise f.error(f"the site starting on line {s['line']} has other frequencies, directions or times "
                          f"than the first site; split the file per site", s["line"])
    df = bin_widths(first["freq"])
    dd = 360.0 / first["ndir"]
    efth = np.stack([s["energy"] for s in sites], axis=1) / (df[:, None] * dd)  # (time, site, freq, dir)
    attrs = {"source_file": str(f.path), "source_format": "octopus"}
    if len(sites) == 1:
        attrs.update(latitude=first["latitude"], longitude=first["longitude"], depth=first["depth"])
        ds = make_dataset(efth[:, 0], first["freq"], first["dir"], ("time",),
                          {"time": (("time",), first["time"]), "hsig": (("time",), first["hsig"])}, attrs)
    else:
        coords = {"time": (("time",), first["time"]), "site": (("site",), np.arange(len(sites))),
                  "hsig": (("time", "site"), np.stack([s["hsig"] for s in sites], axis=1))}
        for key in ("latitude", "longitude", "depth"):
            coords[key] = (("site",), np.array([s[key] for s in sites]))
        ds = make_dataset(efth, first["freq"], first["dir"], ("time", "site"), coords, attrs)
    for name, (units, long_name) in _COORDINATE_ATTRS.items():
        if name in ds.coords:
            ds[name].attrs.update(units=units, long_name=long_name)
    return ds
