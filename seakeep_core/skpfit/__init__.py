"""SKP curve fitting of discrete model-test response points (seed 001 §5, Appendix 1, Table 6.1).

* :func:`fit_skp_curve` → :class:`SkpCurve` — the cubic–quintic–cubic fit of non-dimensional points
  against x = ωe √(L/g), with its goodness of fit (eq. 7.1);
* :func:`fit_skp` → :class:`SkpFit` — the same from measured amplitudes against encounter or wave
  frequency, in one of the Table 6.1 forms (:data:`FORMS`, :func:`table_end_values`);
* :func:`skp_transfer` — an amplitude-only transfer function for the statistics and criteria;
* :func:`wave_frequencies` — the up to three ω of one encounter frequency;
* :func:`plot_skp_fit` — PNG of fits.
"""

from ._fit import MIN_POINTS, SkpCurve, fit_skp_curve
from ._forms import FORMS, table_end_values
from ._frequency import wave_frequencies
from ._plots import plot_skp_fit
from ._transfer import SkpFit, fit_skp, skp_transfer

__all__ = ["FORMS", "MIN_POINTS", "SkpCurve", "SkpFit", "fit_skp", "fit_skp_curve", "plot_skp_fit", "skp_transfer",
           "table_end_values", "wave_frequencies"]
