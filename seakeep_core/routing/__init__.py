"""Routing: the fastest safe route through a forecast under every motion criterion (issue 13).

- :func:`optimise` — corridor graph + response-based edge model + time-dependent A* with waits; every leg
  re-checked with the direct kernel path; compared with the great circle at the service speed.
- :class:`EdgeModel`, :class:`Segments` — sea state at a segment's midpoint and time → utilisation per speed →
  the largest safe speed and the travel time (the ``edge_time`` of the search); :func:`speed_set`.
- :class:`SpectralEdgeModel` — the same on a 2-D spectral forecast (WW3 / ERA5 ``d2fd`` …): the kernel's moments
  tabulated on a ship-heading grid by a circular correlation; both derive from :class:`EdgeModelBase`.
- :func:`partition_spectra` — a parametric forecast's partitions as a 2-D spectral record (validation).
- :func:`storm_forecast` — a synthetic moving-storm forecast in ERA5's layout (tests, examples).
- :func:`corridor_graph` — a geographic grid graph in a corridor around the great circle, land and no-go
  areas removed; :func:`planar_graph` — a planar grid for analytical tests.
- :class:`LandMask` — the global-land-mask coastline plus user polygons.
- :func:`earliest_arrival` — label-setting A* with waiting at nodes; :class:`SearchResult`,
  :class:`NoRouteError`.

See ``docs/routing.md`` (use, edge model, validation) and ``docs/routing-engine.md`` (graph and search).
"""

from ._corridor import corridor_graph
from ._discretise import partition_spectra
from ._edges import EdgeDetail, EdgeModel, EdgeModelBase, Segments
from ._graph import STENCILS, Graph, planar_graph, stencil_offsets
from ._land import LandMask
from ._optimise import optimise, speed_set
from ._search import NoRouteError, SearchResult, earliest_arrival
from ._spectral import SpectralEdgeModel
from ._storm import storm_forecast

__all__ = ["STENCILS", "EdgeDetail", "EdgeModel", "EdgeModelBase", "Graph", "LandMask", "NoRouteError", "SearchResult",
           "Segments", "SpectralEdgeModel", "corridor_graph", "earliest_arrival", "optimise", "partition_spectra",
           "planar_graph", "speed_set", "stencil_offsets", "storm_forecast"]
