"""Routing: time-dependent earliest-arrival search on a spatial graph under an edge model.

- :func:`corridor_graph` — a geographic grid graph in a corridor around the great circle, land and no-go
  areas removed; :func:`planar_graph` — a planar grid for analytical tests.
- :class:`LandMask` — the global-land-mask coastline plus user polygons.
- :func:`earliest_arrival` — label-setting A* with waiting at nodes; :class:`SearchResult`,
  :class:`NoRouteError`.

See ``docs/routing-engine.md`` for the algorithm, conventions and validation.
"""

from ._corridor import corridor_graph
from ._graph import STENCILS, Graph, planar_graph, stencil_offsets
from ._land import LandMask
from ._search import NoRouteError, SearchResult, earliest_arrival

__all__ = ["STENCILS", "Graph", "LandMask", "NoRouteError", "SearchResult", "corridor_graph", "earliest_arrival",
           "planar_graph", "stencil_offsets"]
