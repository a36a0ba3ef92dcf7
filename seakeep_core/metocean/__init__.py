"""Hindcast and forecast sea states with canonical names, SI units and one direction convention.

:func:`open_metocean` reads ERA5, CMEMS and WAVEWATCH III netCDF files (and seakeep's
:func:`synthetic_hindcast`) into one layout; :func:`along_track` pulls the sea states a ship meets, and
:func:`spectra_along_track` the 2-D spectra it meets in a spectral record (WW3 points, ERA5 ``d2fd`` grids).
"""

from ._aliases import BUILTIN_ALIASES, Alias, canonical_names
from ._open import canonicalise, open_metocean
from ._spectra import SpectraTrack, is_spectral, mean_hs, spectra_along_track
from ._synthetic import synthetic_hindcast
from ._track import along_track

__all__ = ["BUILTIN_ALIASES", "Alias", "SpectraTrack", "along_track", "canonical_names", "canonicalise", "is_spectral",
           "mean_hs", "open_metocean", "spectra_along_track", "synthetic_hindcast"]
