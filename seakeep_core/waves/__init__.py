"""Waves: spectrum and spreading contracts, sea states, and readers of wave-spectrum files."""

from ._read_ascii import read_ww3_ascii
from ._read_ndbc import read_ndbc
from ._read_netcdf import read_era5, read_ww3
from ._read_octopus import read_octopus
from ._read_swan import read_swan
from ._readers import READERS, guess_format, read_spectra
from ._seastate import SeaState
from ._spectrum import Spectrum, Spreading
from ._wavespectra import make_dataset, nautical_from_to_theta, theta_to_nautical_from

__all__ = [
    "READERS", "SeaState", "Spectrum", "Spreading", "guess_format", "make_dataset", "nautical_from_to_theta",
    "read_era5", "read_ndbc", "read_octopus", "read_spectra", "read_swan", "read_ww3", "read_ww3_ascii",
    "theta_to_nautical_from",
]
