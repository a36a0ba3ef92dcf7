"""Long-term statistics and extremes of responses over scatter diagrams.

* :func:`long_term` → :class:`LongTermDistribution` — full long-term integration of short-term
  Rayleigh/Rice distributions of maxima over the cells of a scatter diagram (weighted by number of
  cycles, with heading and speed weights as in operability): exceedance probabilities and n-year
  values for a given exposure (:meth:`LongTermDistribution.extreme`).
* :func:`fit_joint_hs_period` → :class:`JointHsPeriod` — 3-parameter Weibull Hs and conditional
  log-normal period (DNV-RP-C205) and its IFORM contour; :func:`iform_extreme` — the n-year
  response along the contour.
* :func:`plot_long_term` — PNG of the exceedance curves.
"""

from ._distribution import YEAR, LongTermDistribution, long_term
from ._iform import iform_extreme
from ._joint import JointHsPeriod, fit_joint_hs_period
from ._plots import plot_long_term

__all__ = ["YEAR", "JointHsPeriod", "LongTermDistribution", "fit_joint_hs_period", "iform_extreme", "long_term",
           "plot_long_term"]
