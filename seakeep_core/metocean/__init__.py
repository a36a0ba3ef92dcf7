"""Hindcast and forecast sea states with canonical names, SI units and one direction convention.

:func:`open_metocean` reads ERA5, CMEMS and WAVEWATCH III netCDF files (and seakeep's
:func:`synthetic_hindcast`) into one layout; :func:`along_track` pulls the sea states a ship meets.
"""

from ._aliases import BUILTIN_ALIASES, Alias, canonical_names
from ._open import canonicalise, open_metocean
from ._synthetic import synthetic_hindcast
from ._track import along_track

__all__ = ["BUILTIN_ALIASES", "Alias", "along_track", "canonical_names", "canonicalise", "open_metocean",
           "synthetic_hindcast"]
