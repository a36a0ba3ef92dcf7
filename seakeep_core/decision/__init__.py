"""Onboard decision support: polar diagrams of the maximum normalised response (DESIGN.md §5).

* :func:`polar` — utilisation, governing criterion and green/amber/red status of a criteria pack
  over ship headings × speeds in one sea state (one kernel call on a prepared transfer);
* :func:`polar_grid` — the default grid (5° headings × speeds 0 … service speed in ≤ 1 kn steps);
* :func:`status_of` — the traffic-light status of utilisations;
* :class:`ImoGuidance`, :func:`imo_zones`, :func:`encounter_period` — IMO MSC.1/Circ.1228 dangerous
  zones (surf-riding, successive high waves, synchronous and parametric rolling) on the same grid;
* :func:`polar_svg` — the polar as an SVG string with data attributes per cell (the onboard page).
"""

from ._imo import ImoGuidance, encounter_period, imo_zones
from ._inputs import polar_grid
from ._polar import polar, status_of
from ._svg import polar_svg

__all__ = ["ImoGuidance", "encounter_period", "imo_zones", "polar", "polar_grid", "polar_svg", "status_of"]
