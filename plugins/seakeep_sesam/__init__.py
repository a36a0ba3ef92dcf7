"""Sesam interface G-files (formatted ``G1.SIF``) from Wadam and WASIM.

Engines ``sesam`` (Wadam and unknown producers) and ``wasim`` (files whose DATE record names WASIM)
read the hydrodynamic records into a :class:`seakeep_core.HydroDB`; :func:`read_motion_rao` reads
the motion RAOs and :func:`read_gfile` / :func:`gfile_arrays` give every decoded record (drift
forces, viscous damping, mooring stiffness) for other uses. See ``docs/engines/sesam.md``.
"""

from seakeep_core.parsing import UnitSystem, infer_units

from ._assemble import GFileArrays, gfile_arrays
from ._engine import SesamEngine, WasimEngine, read_motion_rao
from ._gfile import GFile, ResultCase, read_gfile

__all__ = ["GFile", "GFileArrays", "ResultCase", "SesamEngine", "UnitSystem", "WasimEngine", "gfile_arrays",
           "infer_units", "read_gfile", "read_motion_rao"]
