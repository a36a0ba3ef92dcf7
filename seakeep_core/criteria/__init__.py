"""Seakeeping criteria, criteria packs, limiting wave heights and percentage operability.

* :class:`Criterion` — a statistic of one response compared with an allowable value; core kinds
  ``rms``, ``significant``, ``mpe``, ``quantile``, ``probability``, ``event_rate`` (plugins add
  kinds through the ``seakeep_criterion_kinds`` hook).
* :class:`CriteriaPack`, :func:`load_pack` — named, versioned sets of criteria shipped as TOML.
* :func:`limiting_hs` — limiting significant wave height per period, heading and speed;
  :func:`limiting_hs_consistent` with the RAO linearised in each limiting sea state.
* :class:`ScatterDiagram`, :func:`operability` — percentage operability over sea areas.
* :func:`design_mpe`, :func:`design_peak_period_range` — design values in a design sea state (0030/ND).
* :func:`write_table` and the ``plot_*`` functions (PNG) — outputs.
"""

from ._consistent import limiting_hs_consistent
from ._criterion import Criterion
from ._design import TP_RANGE_COEFFICIENTS, design_mpe, design_peak_period_range
from ._kinds import CORE_KINDS, EventRate, Mpe, Probability, Quantile, Rms, Significant
from ._limiting import SKP_PERIODS, limiting_hs, steepness_limit
from ._loader import load_pack
from ._moments import unit_hs_moments
from ._operability import operability
from ._pack import CriteriaPack
from ._plots import (
    criterion_label,
    plot_limiting_hs,
    plot_limiting_hs_headings,
    plot_operability_per_criterion,
    plot_operability_polar,
    plot_operability_vs_heading,
)
from ._scatter import ScatterDiagram
from ._tables import write_table
from ._weibull import fit_weibull, weibull_cdf

__all__ = [
           "CORE_KINDS",
           "SKP_PERIODS",
           "TP_RANGE_COEFFICIENTS",
           "CriteriaPack",
           "Criterion",
           "EventRate",
           "Mpe",
           "Probability",
           "Quantile",
           "Rms",
           "ScatterDiagram",
           "Significant",
           "criterion_label",
           "design_mpe",
           "design_peak_period_range",
           "fit_weibull",
           "limiting_hs",
           "limiting_hs_consistent",
           "load_pack",
           "operability",
           "plot_limiting_hs",
           "plot_limiting_hs_headings",
           "plot_operability_per_criterion",
           "plot_operability_polar",
           "plot_operability_vs_heading",
           "steepness_limit",
           "unit_hs_moments",
           "weibull_cdf",
           "write_table",
]
