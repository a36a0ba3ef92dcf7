"""Onboard decision support: polar diagrams of the maximum normalised response (DESIGN.md §5).

* :func:`polar` — utilisation, governing criterion and green/amber/red status of a criteria pack
  over ship headings × speeds in one sea state (one kernel call on a prepared transfer);
* :func:`prepare_polar` → :class:`PreparedPolar` — the same, prepared once and called per sea state;
* :func:`polar_grid` — the default grid (5° headings × speeds 0 … service speed in ≤ 1 kn steps);
* :func:`status_of` — the traffic-light status of utilisations;
* :class:`ImoGuidance`, :func:`imo_zones`, :func:`encounter_period` — IMO MSC.1/Circ.1228 dangerous
  zones (surf-riding, successive high waves, synchronous and parametric rolling) on the same grid;
* :func:`plot_polar` — the polar as a report figure (PNG);
* :func:`polar_svg` — the polar as an SVG string with data attributes per cell (the onboard page);
* :func:`weather_windows`, :func:`windows_table`, :func:`plot_windows`, :func:`read_forecast` — when
  a forecast lets an operation run, batched over the time steps in one kernel call.
"""

from ._forecast import read_forecast
from ._imo import ImoGuidance, encounter_period, imo_zones
from ._inputs import polar_grid
from ._plot import plot_polar
from ._polar import PreparedPolar, polar, prepare_polar, status_of
from ._svg import polar_svg
from ._windows import weather_windows, windows_table
from ._windows_plot import plot_windows

__all__ = ["ImoGuidance", "PreparedPolar", "encounter_period", "imo_zones", "plot_polar", "plot_windows", "polar",
           "polar_grid", "polar_svg", "prepare_polar", "read_forecast", "status_of", "weather_windows",
           "windows_table"]
