"""Regression tests of the spectra fuzzer's findings (tests/fuzz/test_fuzz_spectra.py, seed 0, docs/corrupt-input.md).

Before the fix the WW3 (netCDF and ASCII), ERA5 and SWAN readers returned NaN, infinite or negative
densities from a file with such a value, and a WW3 netCDF file with one inserted byte raised scipy's raw
``KeyError``. Oracle (no tolerance): an :class:`InputError` naming the file.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
import xarray as xr

from seakeep_core import InputError
from seakeep_core.waves import read_spectra


@pytest.fixture
def samples(data_dir):
    return data_dir / "waves" / "spectra" / "wavespectra"


@pytest.mark.parametrize(("offset", "old", "new"), [(36959, b"0.123E-14", b"nan"), (28055, b"0.376E-01", b"-1.0E+00"),
                                                    (81133, b"0.846E-16", b"inf")])
def test_ww3_ascii_density_nan_negative_or_inf_is_refused(samples, tmp_path, offset, old, new):
    """Fuzz seed 0, ww3_ascii mutants 36, 6, 28: one density replaced."""
    data = (samples / "ww3station.spec").read_bytes()
    start = data.index(old, offset - 2)
    path = tmp_path / "bad.spec"
    path.write_bytes(data[:start] + new + data[start + len(old):])
    with pytest.raises(InputError, match=re.escape(str(path)) + ".*spectral densities are not finite and >= 0"):
        read_spectra(path)


def test_swan_density_nan_is_refused(samples, tmp_path):
    """A SWAN density (the first value of the first spectrum block after FACTOR) set to NaN."""
    lines = (samples / "swanfile.spec").read_text().splitlines(keepends=True)
    k = next(i for i, line in enumerate(lines) if line.strip() == "FACTOR") + 2  # the factor, then densities
    tokens = lines[k].split()
    lines[k] = lines[k].replace(tokens[0], "NaN", 1)
    path = tmp_path / "bad.spec"
    path.write_text("".join(lines))
    with pytest.raises(InputError, match=re.escape(str(path)) + ".*not finite and >= 0"):
        read_spectra(path, format="swan")


@pytest.mark.parametrize(("name", "variable", "value"), [("ww3file.nc", "efth", np.nan), ("era5file.nc", "d2fd", 1e308),
                                                         ("ww3file.nc", "efth", -1.0)])
def test_netcdf_density_non_finite_or_negative_is_refused(samples, tmp_path, name, variable, value):
    """Fuzz seed 0, ww3 mutant 16 ("efth[0] -> nan") and ERA5's log10 density 1e308 (10**1e308 overflowed to an
    infinite density): one value replaced."""
    with xr.open_dataset(samples / name, decode_times=False) as raw:
        ds = raw.load()
    values = ds[variable].values.copy()
    values.flat[0] = value
    ds[variable] = ds[variable].copy(data=values)
    ds[variable].encoding = {}  # ERA5 packs d2fd as int16: write the replaced value as it is
    path = tmp_path / name
    ds.to_netcdf(path, engine="scipy", format="NETCDF3_64BIT")
    with pytest.raises(InputError, match=re.escape(str(path)) + ".*not finite and >= 0"):
        read_spectra(path, format=name.split("file")[0])


def test_ww3_netcdf_with_an_inserted_byte_is_a_clean_error(samples, tmp_path):
    """Fuzz seed 0, ww3 mutant 9: 'TX' → 'TXX' at byte 3288 made scipy's netCDF reader raise KeyError."""
    data = (samples / "ww3file.nc").read_bytes()
    start = data.index(b"TX", 3280)
    path = tmp_path / "bad.nc"
    path.write_bytes(data[:start] + b"TXX" + data[start + 2:])
    with pytest.raises(InputError, match=re.escape(str(path))):
        read_spectra(path, format="ww3")


def test_era5_positive_infinite_log_density_is_refused(samples, tmp_path):
    """ERA5 NaN (missing) and -inf (log10 0) are zero density; +inf is a corrupt file, not 'missing'."""
    with xr.open_dataset(samples / "era5file.nc", decode_times=False) as raw:
        ds = raw.load()
    values = ds["d2fd"].values.copy()
    values.flat[5] = np.inf
    ds["d2fd"] = ds["d2fd"].copy(data=values)
    ds["d2fd"].encoding = {}
    path = tmp_path / "era5.nc"
    ds.to_netcdf(path, engine="scipy", format="NETCDF3_64BIT")
    with pytest.raises(InputError, match=re.escape(str(path)) + ".*holds \\+inf"):
        read_spectra(path, format="era5")


def test_swan_zero_quantities_is_a_clean_error(samples, tmp_path):
    """Fuzz seed 3, swan mutant 92 (two lines swapped put a row of zeros after QUANT): the number of
    quantities 0 raised a raw IndexError."""
    lines = (samples / "swanfile.spec").read_text().splitlines(keepends=True)
    k = next(i for i, line in enumerate(lines) if line.strip() == "QUANT") + 1
    lines[k] = "     0                                  number of quantities in table\n"
    path = tmp_path / "bad.spec"
    path.write_text("".join(lines))
    with pytest.raises(InputError, match=re.escape(str(path)) + ".*number of quantities is 0"):
        read_spectra(path, format="swan")
