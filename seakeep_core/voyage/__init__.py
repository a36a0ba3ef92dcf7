"""Voyages: routes on the ellipsoid, sea states met along them, simulations over a hindcast, design values."""

from ._route import Route
from ._simulate import SeaModel, default_sea_models, design_values, simulate
from ._table import UnitHsTable, period_ratio

__all__ = ["Route", "SeaModel", "UnitHsTable", "default_sea_models", "design_values", "period_ratio", "simulate"]
