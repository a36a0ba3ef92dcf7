"""``read_spectra``: open a wave-spectrum file of any supported format as a wavespectra-style dataset."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import InputError, SeakeepError
from ._read_ascii import read_ww3_ascii
from ._read_ndbc import read_ndbc
from ._read_netcdf import read_era5, read_ww3
from ._read_octopus import read_octopus
from ._read_swan import read_swan

#: format name → reader
READERS = {"ww3": read_ww3, "ww3_ascii": read_ww3_ascii, "era5": read_era5, "swan": read_swan,
           "octopus": read_octopus, "ndbc": read_ndbc}


def guess_format(path) -> str:
    """The format of a spectra file from its name and first bytes (cheap; raises if unknown)."""
    path = Path(path)
    name = path.name.lower()
    if name.endswith(".oct"):
        return "octopus"
    if name.endswith(".data_spec") or (name.endswith((".txt", ".txt.gz")) and "w" in name):
        return "ndbc"
    try:
        with path.open("rb") as f:
            head = f.read(64)
    except OSError as exc:
        raise InputError(f"cannot read spectra file {path}: {exc.strerror or exc}") from None
    if head.startswith(b"'WAVEWATCH III SPECTRA'"):
        return "ww3_ascii"
    if head.lstrip().upper().startswith(b"SWAN"):
        return "swan"
    if head[:3] == b"CDF" or head[:4] == b"\x89HDF":
        try:
            import xarray as xr

            with xr.open_dataset(path) as ds:
                if "d2fd" in ds:
                    return "era5"
                if "efth" in ds:
                    return "ww3"
        except (OSError, ValueError, ImportError) as exc:
            raise InputError(f"cannot open netCDF spectra file {path}: {exc}") from None
    raise InputError(f"cannot tell the format of spectra file {path}; pass format= one of {sorted(READERS)}")


def read_spectra(path, format: str | None = None, **options):
    """Read a wave-spectrum file into a wavespectra-style ``xarray.Dataset``.

    Parameters
    ----------
    path : path-like
        The file (for NDBC, the spectral-density file; its directional companions sit beside it).
    format : {"ww3", "ww3_ascii", "era5", "swan", "octopus", "ndbc"}, optional
        Guessed from the name and content when omitted.
    **options
        Passed to the reader (e.g. ``n_directions`` for NDBC, ``first_frequency_hz`` for ERA5).

    Returns
    -------
    xarray.Dataset
        ``efth(..., freq, dir)`` [m²/Hz/deg], ``freq`` [Hz], ``dir`` [deg, nautical coming-from]; pass
        it to :meth:`SeaState.from_wavespectra`.
    """
    fmt = format or guess_format(path)
    if fmt not in READERS:
        raise InputError(f"unknown spectra format {fmt!r}; expected one of {sorted(READERS)}")
    if fmt not in NETCDF_FORMATS:
        return check_spectra(READERS[fmt](path, **options), path)
    try:
        return check_spectra(READERS[fmt](path, **options), path)
    except SeakeepError:
        raise
    except Exception as exc:  # the netCDF library's own parsing of a corrupt file (KeyError, struct.error, ...)
        raise InputError(f"cannot read netCDF spectra file {path}: the file is corrupt ({type(exc).__name__}: "
                         f"{str(exc)[:120]})") from None


#: formats read through the netCDF library (whose errors on corrupt bytes are not ours to name)
NETCDF_FORMATS = ("ww3", "era5")


def check_spectra(ds, path):
    """The dataset of a reader, or :class:`InputError` naming ``path`` when its densities are not finite and
    ≥ 0 or its frequencies / directions are not finite (found by the spectra fuzzer, tests/fuzz)."""
    efth = np.asarray(ds["efth"].values)
    if not np.issubdtype(efth.dtype, np.number):
        raise InputError(f"{path}: spectral densities are not numbers (dtype {efth.dtype})")
    bad = ~np.isfinite(efth) | (efth < 0)
    if bad.any():
        index = tuple(int(i[0]) for i in np.nonzero(bad))
        where = ", ".join(f"{d}={ds['efth'][d].values[i] if d in ds.coords else i}"
                          for d, i in zip(ds["efth"].dims, index, strict=True))
        raise InputError(f"{path}: {int(bad.sum())} spectral densities are not finite and >= 0, first "
                         f"{efth[index]!r} at {where}")
    for name in ("freq", "dir"):
        values = np.asarray(ds[name].values, dtype=float)
        if not np.all(np.isfinite(values)):
            raise InputError(f"{path}: coordinate {name!r} has non-finite values")
    freq = np.asarray(ds["freq"].values, dtype=float)
    if np.any(freq <= 0) or np.any(np.diff(freq) <= 0):
        raise InputError(f"{path}: frequencies must be > 0 Hz and strictly increasing, got "
                         f"{np.array2string(freq, threshold=8, precision=4)}")
    return ds
