"""Voyages: routes on the ellipsoid, sea states met along them, simulations over a hindcast, design values.

* :class:`Route` — great-circle (geodesic) legs, positions and courses at any time, time per sea area.
* :func:`simulate`, :func:`design_values` — voyages from every departure over a hindcast; success rate;
  design values at a required success rate.
* :func:`route_scatter` (from a hindcast), :func:`route_scatter_from_areas` (from sea-area tables),
  :func:`design_hs`, :func:`design_responses` — the route-specific design sea state and the 0030/ND design
  responses (MPE over the Tp range and headings).
"""

from ._design import design_hs, design_responses, route_scatter, route_scatter_from_areas
from ._route import Route
from ._simulate import SeaModel, default_sea_models, design_values, simulate
from ._table import UnitHsTable, period_ratio

__all__ = ["Route", "SeaModel", "UnitHsTable", "default_sea_models", "design_hs", "design_responses", "design_values",
           "period_ratio", "route_scatter", "route_scatter_from_areas", "simulate"]
