"""Short-term statistics of linear responses: spectral moments and the distributions built on them.

* :func:`response_moments` — the one vectorised kernel (responses × ω × direction × ship heading ×
  speed × sea state) for moments in the encounter-frequency domain;
* :func:`short_term` → :class:`Statistics` — RMS, significant amplitude, periods, bandwidth, MPE,
  exceedance probabilities, Rice quantiles of maxima and extreme quantiles, event rates;
* :func:`prepare_transfer` — validate a transfer once and cache |H|² for repeated calls (polar diagrams);
* :func:`rms_per_unit_hs` — the SKP table g(T; V, β) of RMS per unit Hs against wave period.
"""

from ._inputs import prepare_transfer
from ._kernel import moment_array, response_moments
from ._short_term import Statistics, short_term
from ._skp import rms_per_unit_hs

__all__ = ["Statistics", "moment_array", "prepare_transfer", "response_moments", "rms_per_unit_hs", "short_term"]
