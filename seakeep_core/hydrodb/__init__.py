"""Hydrodynamic databases: schema, container, engines and interpolation."""

from ._conditions import at_conditions, concat_conditions
from ._engine import HydroDBEngine, guess_engines, open_hydrodb
from ._hydrodb import HydroDB
from ._schema import VARIABLES, build_dataset

__all__ = ["VARIABLES", "HydroDB", "HydroDBEngine", "at_conditions", "build_dataset", "concat_conditions",
           "guess_engines", "open_hydrodb"]
