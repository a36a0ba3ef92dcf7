"""Response-based weather routing (issue 13): the fastest safe route through a forecast.

* :class:`EdgeModel`, :class:`Segments` — sea state at a segment's midpoint and time → utilisation per
  speed → the largest safe speed and the travel time (the ``edge_time`` of the search).
"""

from ._edges import EdgeDetail, EdgeModel, Segments

__all__ = ["EdgeDetail", "EdgeModel", "Segments"]
