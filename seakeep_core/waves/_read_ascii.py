"""WAVEWATCH III ASCII point spectra (``ww3_outp`` type 1); Octopus ``.oct`` files are in ``_read_octopus``.

WW3 ASCII: header ``'WAVEWATCH III SPECTRA' nf nd np 'title'``, nf frequencies [Hz], nd directions
[rad] (nautical *going-to*, ww3_outp writes mod(2.5π − θ_cartesian, 2π)), then per time a line
``yyyymmdd hhmmss`` and per point a line ``'name' lat lon depth U10 U10dir cur curdir`` followed by
nf·nd densities [m²/Hz/rad], frequency fastest. The directions are printed with 3 significant digits;
when they lie within 0.5° of a uniform grid they are snapped onto it.
"""

from __future__ import annotations

import re

import numpy as np

from ._textfile import TextFile
from ._wavespectra import make_dataset

_WW3_HEADER = re.compile(r"^'WAVEWATCH III SPECTRA'\s+(\d+)\s+(\d+)\s+(\d+)")


def _snap_uniform(dir_deg: np.ndarray, tol_deg: float = 0.5) -> np.ndarray:
    """Directions printed with 3 significant digits back onto their uniform grid (within ``tol_deg``)."""
    step = 360.0 / dir_deg.size
    offset = np.mod(dir_deg[0], step)
    snapped = offset + step * np.round((dir_deg - offset) / step)
    off = np.abs(np.mod(dir_deg - snapped + 180.0, 360.0) - 180.0)
    return np.mod(snapped, 360.0) if np.all(off <= tol_deg) else dir_deg


def read_ww3_ascii(path):
    """Read a WW3 ASCII point-spectra file into a wavespectra-style dataset (time, site, freq, dir)."""
    f = TextFile(path)
    header = f.next("the WW3 header")
    match = _WW3_HEADER.match(header.strip())
    if not match:
        raise f.error(f"not a WAVEWATCH III ASCII spectra file: {header.strip()[:50]!r}")
    nf, nd, npt = (int(g) for g in match.groups())
    freq = f.numbers(nf, "frequencies [Hz]")
    dir_to = _snap_uniform(np.rad2deg(f.numbers(nd, "directions [rad]")))
    times, names, rows, spectra = [], None, [], []
    while not f.at_end():
        stamp = f.next("a time line").split()
        try:
            times.append(np.datetime64(f"{stamp[0][:4]}-{stamp[0][4:6]}-{stamp[0][6:8]}T{stamp[1][:2]}:"
                                       f"{stamp[1][2:4]}:{stamp[1][4:6]}"))
        except (ValueError, IndexError):
            raise f.error(f"expected a time 'yyyymmdd hhmmss', got {' '.join(stamp)[:40]!r}") from None
        block_names, block_rows, block_spec = [], [], []
        for _ in range(npt):
            line = f.next("a point line")
            parts = line.split("'")
            if len(parts) < 3:
                raise f.error(f"expected a point line 'name' lat lon depth ..., got {line.strip()[:60]!r}")
            try:
                numbers = [float(v) for v in parts[2].split()[:4]]
            except ValueError:
                raise f.error(f"bad numbers in point line {line.strip()[:60]!r}") from None
            if len(numbers) < 4:
                raise f.error(f"expected a point line 'name' lat lon depth U10 ..., got {line.strip()[:60]!r}")
            block_rows.append(numbers)
            block_names.append(parts[1].strip())
            block_spec.append(f.numbers(nf * nd, "spectral densities").reshape(nd, nf).T)
        if names is not None and block_names != names:
            raise f.error(f"points {block_names} differ from the first time step's {names}")
        names = block_names
        rows.append(block_rows)
        spectra.append(block_spec)
    if not spectra:
        raise f.error("no spectra in file")
    rows = np.array(rows)  # (time, site, 4)
    efth = np.array(spectra) * np.pi / 180.0  # per rad → per deg
    coords = {"time": (("time",), np.array(times)), "site": (("site",), np.array(names)),
              "lat": (("site",), rows[0, :, 0]), "lon": (("site",), rows[0, :, 1]),
              "depth": (("time", "site"), rows[:, :, 2]), "wspd": (("time", "site"), rows[:, :, 3])}
    return make_dataset(efth, freq, dir_to + 180.0, ("time", "site"), coords,
                        {"source_file": str(f.path), "source_format": "ww3_ascii"})
