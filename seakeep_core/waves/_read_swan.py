"""SWAN standard ASCII 2-D spectra files (``.spec``; SWAN User Manual, appendix "spectrum files").

Supported: ``SWAN 1`` files with optional ``TIME``, locations ``LONLAT``/``LOCATIONS``, frequencies
``AFREQ`` (absolute) or ``RFREQ`` (relative), directions ``NDIR`` (nautical coming-from) or ``CDIR``
(Cartesian going-to, counter-clockwise from east), quantity ``VaDens`` [m²/Hz/degr] as the first
quantity, and per location a ``FACTOR`` block of integers, ``ZERO`` or ``NODATA``. 1-D spectra and
energy densities (``EnDens``) are rejected with an error naming the line.
"""

from __future__ import annotations

import numpy as np

from ._textfile import TextFile
from ._wavespectra import make_dataset


def _keyword(line: str) -> str:
    return line.split()[0].upper() if line.split() else ""


def read_swan(path):
    """Read a SWAN ``.spec`` file into a wavespectra-style dataset (dims time?, site, freq, dir)."""
    f = TextFile(path)
    line = f.next("the SWAN header")
    if _keyword(line) != "SWAN":
        raise f.error(f"not a SWAN spectral file: first line is {line.strip()[:40]!r}")
    timed, locations, freq, dirs, cartesian = False, None, None, None, False
    exception = None
    while True:
        line = f.next("the SWAN header keywords")
        key = _keyword(line)
        if key.startswith("$") or not key:
            continue
        if key == "TIME":
            timed = True
            f.next("the time coding option")
        elif key in ("LONLAT", "LOCATIONS"):
            n = f.integer(f.next("the number of locations"), "number of locations")
            locations = np.array([f.numbers(2, "location coordinates") for _ in range(n)])
        elif key in ("AFREQ", "RFREQ"):
            n = f.integer(f.next("the number of frequencies"), "number of frequencies")
            freq = f.numbers(n, "frequencies [Hz]")
        elif key in ("NDIR", "CDIR"):
            cartesian = key == "CDIR"
            n = f.integer(f.next("the number of directions"), "number of directions")
            dirs = f.numbers(n, "directions [deg]")
        elif key == "QUANT":
            nq = f.integer(f.next("the number of quantities"), "number of quantities")
            if nq < 1:  # found by the spectra fuzzer (seed 3, mutant 92: two lines swapped)
                raise f.error(f"number of quantities is {nq}; expected at least 1 (VaDens)")
            names = []
            for _ in range(nq):
                names.append(_keyword(f.next("a quantity name")))
                f.next("the quantity unit")
                exc_value = f.first_float(f.next("the exception value"), "exception value")
                exception = exc_value if len(names) == 1 else exception
            if names[0] != "VADENS":
                raise f.error(f"quantity {names[0]!r} is not supported; expected VaDens (variance "
                              f"density m2/Hz/degr)")
            break
        elif key in ("FREQ", "RDIR", "CDIR1"):
            raise f.error(f"keyword {key!r}: 1-D or unsupported SWAN spectra")
        else:
            raise f.error(f"unexpected keyword {key!r} in the SWAN header")
    if freq is None or dirs is None or locations is None:
        raise f.error("the header must give locations, frequencies (AFREQ) and directions (NDIR/CDIR); 1-D "
                      "SWAN spectra are not supported")
    nf, nd, ns = freq.size, dirs.size, len(locations)
    blocks, times = [], []
    while not f.at_end():
        if timed:
            stamp = f.next("a date-time line").split()[0]
            try:
                times.append(np.datetime64(f"{stamp[0:4]}-{stamp[4:6]}-{stamp[6:8]}T{stamp[9:11]}:{stamp[11:13]}"
                                           f":{stamp[13:15]}"))
            except ValueError:
                raise f.error(f"expected a date-time yyyymmdd.hhmmss, got {stamp!r}") from None
        sites = []
        for _ in range(ns):
            key = _keyword(f.next("FACTOR, ZERO or NODATA"))
            if key == "FACTOR":
                factor = f.numbers(1, "the factor")[0]
                raw = f.numbers(nf * nd, "spectral values").reshape(nf, nd)
                values = raw * factor
                if exception is not None:
                    values[raw == exception] = np.nan
            elif key in ("ZERO", "NODATA"):
                values = np.zeros((nf, nd)) if key == "ZERO" else np.full((nf, nd), np.nan)
            else:
                raise f.error(f"expected FACTOR, ZERO or NODATA, got {key!r}")
            sites.append(values)
        blocks.append(sites)
        if not timed:
            break
    efth = np.array(blocks)  # (time, site, freq, dir)
    dir_from = np.mod(270.0 - dirs, 360.0) if cartesian else dirs
    coords = {"site": (("site",), np.arange(ns)), "lon": (("site",), locations[:, 0]),
              "lat": (("site",), locations[:, 1])}
    attrs = {"source_file": str(f.path), "source_format": "swan"}
    if timed:
        coords["time"] = (("time",), np.array(times))
        return make_dataset(efth, freq, dir_from, ("time", "site"), coords, attrs)
    return make_dataset(efth[0], freq, dir_from, ("site",), coords, attrs)
