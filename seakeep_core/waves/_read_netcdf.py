"""WAVEWATCH III spectral netCDF and ECMWF ERA5 2-D spectra netCDF files.

WW3 (``efth(time, station, frequency, direction)``, m² s rad⁻¹, ``direction`` with standard name
``sea_surface_wave_to_direction``): dir_from = dir + 180°, density × π/180 per degree.
ERA5 (``d2fd``, packed log10 of the density in m² s rad⁻¹; ``frequency``/``direction`` are bin
numbers): following the ECMWF documentation ("About ERA wave spectra"), f_n = f_1 · 1.1^(n−1) with
f_1 = 0.03453 Hz, direction bins Δ/2 + Δ (n − 1) with Δ = 360°/n_dir, *going towards* (oceanographic
convention); missing values are spectral components below the encoding threshold (~10⁻⁴) or land and
are set to 0.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from ..errors import InputError
from ._wavespectra import make_dataset

#: First ERA5 frequency [Hz] (ECMWF, ERA5 archive); other ECMWF archives use other values.
ERA5_FIRST_FREQUENCY_HZ = 0.03453


def _open(path) -> xr.Dataset:
    path = Path(path)
    try:
        return xr.open_dataset(path)
    except (OSError, ValueError, ImportError) as exc:
        raise InputError(f"cannot open netCDF spectra file {path}: {exc}") from None


def _require(ds: xr.Dataset, path, names) -> None:
    missing = [n for n in names if n not in ds.variables]
    if missing:
        raise InputError(f"{path}: missing variable(s) {missing}; has {sorted(map(str, ds.variables))}")


def read_ww3(path):
    """Read a WW3 spectral netCDF file into a wavespectra-style dataset (time, site, freq, dir)."""
    with _open(path) as ds:
        _require(ds, path, ("efth", "frequency", "direction"))
        efth = ds["efth"].load()
        standard = str(ds["direction"].attrs.get("standard_name", "sea_surface_wave_to_direction"))
        units = str(efth.attrs.get("units", ""))
        if "rad" not in units:
            raise InputError(f"{path}: variable 'efth' has units {units!r}; expected m2 s rad-1")
        batch = [d for d in efth.dims if d not in ("frequency", "direction")]
        values = efth.transpose(*batch, "frequency", "direction").values * np.pi / 180.0
        dirs = np.asarray(ds["direction"].values, dtype=float)
        dir_from = dirs if "from" in standard else dirs + 180.0
        rename = {"station": "site"}
        coords = {}
        for name in ds.variables:
            var = ds[name]
            if name in ("efth", "frequency", "direction") or not var.dims or not set(var.dims) <= set(batch):
                continue
            dims = tuple(rename.get(d, d) for d in var.dims)
            coords[rename.get(str(name), str(name))] = (dims, var.values)
        return make_dataset(values, ds["frequency"].values, dir_from, tuple(rename.get(d, d) for d in batch),
                            coords, {"source_file": str(path), "source_format": "ww3_netcdf"})


def _bins(values, path, what) -> np.ndarray:
    v = np.asarray(values, dtype=float)
    if not (np.all(v == np.round(v)) and v.min() >= 1):
        raise InputError(f"{path}: ERA5 '{what}' coordinate should hold bin numbers 1..N, got "
                         f"{v[:5].tolist()}…")
    return v


def read_era5(path, first_frequency_hz: float = ERA5_FIRST_FREQUENCY_HZ):
    """Read an ERA5 ``d2fd`` netCDF file into a wavespectra-style dataset (time, lat, lon, freq, dir).

    Parameters
    ----------
    path : path-like
        The netCDF file.
    first_frequency_hz : float
        Frequency of bin 1 [Hz]; 0.03453 Hz for ERA5 (ECMWF documentation).
    """
    with _open(path) as ds:
        _require(ds, path, ("d2fd", "frequency", "direction"))
        d2fd = ds["d2fd"].load()
        batch = [d for d in d2fd.dims if d not in ("frequency", "direction")]
        log10 = d2fd.transpose(*batch, "frequency", "direction").values
        if np.any(np.isposinf(log10)):  # NaN (missing: land, ice) and -inf (log10 of 0) are zero density
            raise InputError(f"{path}: d2fd (log10 of the density) holds +inf; the file is corrupt")
        density = np.where(np.isfinite(log10), 10.0 ** np.where(np.isfinite(log10), log10, 0.0), 0.0)
        n_f = _bins(ds["frequency"].values, path, "frequency")
        n_d = _bins(ds["direction"].values, path, "direction")
        step = 360.0 / n_d.size
        freq = first_frequency_hz * 1.1 ** (n_f - 1.0)
        dir_to = 0.5 * step + step * (n_d - 1.0)
        coords = {d: ((d,), ds[d].values) for d in batch if d in ds.coords}
        return make_dataset(density * np.pi / 180.0, freq, dir_to + 180.0, tuple(batch), coords,
                            {"source_file": str(path), "source_format": "era5"})
