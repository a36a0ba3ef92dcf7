"""The statistics a measurement or a sweep compares, computed from :class:`~seakeep_core.statistics.Statistics`.

``"p90_max"`` (the default, seed 002's V_P90) is read as *the level the largest maximum in the record
duration (3 h) stays below with probability 0.9*: P(max ≤ a) = F(a)^N with F the Rice / Cartwright &
Longuet-Higgins distribution of maxima for the response's bandwidth ε and N = duration/Tc maxima
(``Statistics.maximum_quantile(0.9, duration, method="rice")``). Seed 002 writes "the 90-percentile value of
heave velocity ... for a duration of 3 hours", which could also be the 90 % quantile of a single maximum;
the 3-hour duration it names only matters for the first reading, so that is the one used
(``"p90_single"`` gives the other: ``Statistics.quantile_of_maxima(0.9)``).
"""

from __future__ import annotations

from .._suggest import did_you_mean
from ..errors import InputError

#: name → (function of (Statistics, duration [s]), description)
STATISTICS = {
    "p90_max": (lambda s, d: s.maximum_quantile(0.9, d, method="rice"),
                "P90 of the largest maximum in the duration (Rice, N = duration/Tc)"),
    "p90_max_rayleigh": (lambda s, d: s.maximum_quantile(0.9, d, method="rayleigh"),
                         "P90 of the largest maximum in the duration (Rayleigh, N = duration/Tz)"),
    "p90_single": (lambda s, d: s.quantile_of_maxima(0.9), "level a single maximum stays below with P = 0.9 (Rice)"),
    "significant": (lambda s, d: s.significant, "significant amplitude 2√m0"),
    "rms": (lambda s, d: s.rms, "root mean square √m0"),
    "mpe": (lambda s, d: s.mpe, "most probable maximum in the duration √(2 m0 ln(duration/Tz))"),
}


def check_statistic(name: str) -> str:
    """``name`` if it is a known statistic, else an InputError listing them."""
    if name not in STATISTICS:
        raise InputError(f"unknown statistic {name!r}{did_you_mean(str(name), STATISTICS)}; known: "
                         f"{', '.join(STATISTICS)}")
    return name


def evaluate(name: str, stats, duration: float):
    """The statistic ``name`` of ``stats`` for an exposure ``duration`` [s] (float or DataArray, response units)."""
    return STATISTICS[check_statistic(name)][0](stats, duration)
