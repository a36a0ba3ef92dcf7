"""Design sea states and design values: the 0030/ND peak-period range and the 3-h MPE.

(Core, so that voyages and the Noble Denton plugin share one implementation.)

For a design significant wave height Hs [m] the peak period is varied over
√(13 Hs) ≤ Tp ≤ √(30 Hs) [s] (reference/criteria.md §2.3, also seed 000), and the design value of
a response is its most probable maximum in the exposure, √(2 m0 ln(t/Tz)), maximised over that
range. Reduction factors for short or weather-routed transports and safety factors on the MPE
could not be verified in the guideline's text: they enter only through ``factor``, which has no
default.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from .. import conventions
from ..errors import InputError

TP_RANGE_COEFFICIENTS = (13.0, 30.0)


def design_peak_period_range(hs: float) -> tuple[float, float]:
    """(Tp_min, Tp_max) = (√(13 Hs), √(30 Hs)) [s] for a design significant wave height Hs [m]."""
    if not (np.isfinite(hs) and hs > 0):
        raise InputError(f"the design Hs must be > 0 m, got {hs!r}")
    return tuple(float(np.sqrt(c * hs)) for c in TP_RANGE_COEFFICIENTS)


def design_mpe(moments: xr.DataArray, hs: float, *, factor: float,
               duration: float = conventions.DEFAULT_DURATION) -> xr.Dataset:
    """Design values: MPE in ``duration`` maximised over the 0030/ND peak-period range.

    Parameters
    ----------
    moments : xarray.DataArray
        Response moments per unit Hs, dims ``period`` (Tp [s], increasing, covering the range),
        ``order`` (at least 0 and 2) and any others (``response``, ``ship_heading``, ``speed``).
        Between grid periods the moments are interpolated linearly; the range ends are included.
    hs : float
        Design significant wave height [m].
    factor : float
        Multiplier on the MPE (safety / reduction factors of the guideline; not verified, so no
        default — pass 1.0 for the bare MPE).
    duration : float
        Exposure [s], default 3 h.

    Returns
    -------
    xarray.Dataset
        ``mpe`` [response units] over ``(tp, <other dims>)``; ``design_value`` and ``design_tp``
        [s] (where the maximum occurs) over the other dims.
    """
    if not (np.isfinite(factor) and factor > 0):
        raise InputError(f"factor must be > 0, got {factor!r}")
    if not ({"period", "order"} <= set(moments.dims)):
        raise InputError(f"moments need dims 'period' and 'order', got {moments.dims}")
    lo, hi = design_peak_period_range(hs)
    grid = moments["period"].values
    if grid[0] > lo or grid[-1] < hi:
        raise InputError(f"the period grid [{grid[0]:g}, {grid[-1]:g}] s does not cover the design Tp range "
                         f"[{lo:.3g}, {hi:.3g}] s for Hs = {hs:g} m")
    tp = np.unique(np.concatenate([[lo], grid[(grid > lo) & (grid < hi)], [hi]]))
    m = moments.interp(period=tp).rename(period="tp")
    m0, m2 = m.sel(order=0), m.sel(order=2)
    if np.any(m2.values <= 0) or np.any(m0.values < 0):
        raise InputError("moments: m0 must be >= 0 and m2 > 0 over the design Tp range")
    tz = 2.0 * np.pi * np.sqrt(m0 / m2)
    n = duration / tz
    if np.any(n.values < 2):
        raise InputError(f"the MPE in {duration:g} s needs at least 2 response cycles; Tz reaches "
                         f"{float(tz.max()):g} s")
    mpe = factor * hs * np.sqrt(m0) * np.sqrt(2.0 * np.log(n))
    best = mpe.argmax("tp")
    return xr.Dataset({"mpe": mpe.assign_attrs(long_name="most probable maximum"),
                       "design_value": mpe.max("tp").assign_attrs(long_name="design value (max over Tp)"),
                       "design_tp": mpe["tp"][best].drop_vars("tp").assign_attrs(units="s")},
                      attrs={"hs": float(hs), "duration": float(duration), "factor": float(factor),
                             "tp_range": [lo, hi]})
