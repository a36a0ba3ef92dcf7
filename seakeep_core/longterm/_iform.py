"""The environmental-contour (IFORM) estimate of an n-year response.

Along the n-year contour of a joint Hs–period model (:meth:`JointHsPeriod.contour`) each point is a
short-term sea state (duration ``sea_state_duration``); the n-year response is the largest, over the
contour, of a fractile ``p`` of the short-term extreme — the largest of N = duration/Tz Rayleigh
amplitudes, x = √(−2 m0 ln(1 − p^{1/N})). IFORM neglects the short-term variability of the response
(only the sea states are random), so a fractile above the median (DNV-RP-C205 §3.7.3 suggests
85–95 %) is taken to compensate; ``p=0.5`` gives the median extreme.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..errors import InputError
from ..statistics._distributions import largest_of_n_survival
from ._joint import JointHsPeriod
from ._moments import check_moments, moments_at, response_units


def iform_extreme(moments: xr.DataArray, model: JointHsPeriod, *, years, p: float = 0.9,
                  sea_state_duration: float = 10800.0, n_points: int = 72) -> xr.Dataset:
    """n-year response from the IFORM environmental contour.

    Parameters
    ----------
    moments : xarray.DataArray
        Unit-Hs moments (orders 0 and 2) from :func:`seakeep_core.criteria.unit_hs_moments`, over
        periods of ``model.period_kind`` covering the contour's periods.
    model : JointHsPeriod
        Joint Hs–period model (e.g. :func:`fit_joint_hs_period`).
    years : float
        Return period [years], > 0.
    p : float
        Fractile of the short-term extreme in each contour sea state, in (0, 1).
    sea_state_duration : float
        Duration of one sea state [s] (default 3 h).
    n_points : int
        Points on the contour.

    Returns
    -------
    xarray.Dataset
        ``extreme`` [response units] over (``response``, ``ship_heading``, ``speed``), the governing
        contour sea state ``design_hs`` [m] and ``design_period`` [s], and the contour ``contour_hs``,
        ``contour_period`` over ``point``.
    """
    if not isinstance(model, JointHsPeriod):
        raise InputError(f"model must be a JointHsPeriod, got {type(model).__name__}")
    if not (np.isfinite(years) and years > 0):
        raise InputError(f"years (return period) must be finite and > 0, got {years!r}")
    if not 0.0 < p < 1.0:
        raise InputError(f"p (fractile of the short-term extreme) must lie in (0, 1), got {p!r}")
    moments = check_moments(moments, (0, 2))
    kind = moments.attrs.get("period_kind")
    if kind != model.period_kind:
        raise InputError(f"the moments are over {kind!r} but the joint model's period is {model.period_kind!r}")
    hs, period = model.contour(years, sea_state_duration=sea_state_duration, n_points=n_points)
    unit = moments_at(moments, period, (0, 2), f"the {years:g}-year contour")
    m0 = unit[0.0] * hs[None, :, None, None] ** 2
    m2 = unit[2.0] * hs[None, :, None, None] ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        tz = np.where(m2 > 0, 2 * np.pi * np.sqrt(m0 / m2), np.inf)
        n = np.maximum(sea_state_duration / tz, 1.0)
        x = np.where(m0 > 0, np.sqrt(-2.0 * m0 * np.log(largest_of_n_survival(p, n))), 0.0)
    best = np.argmax(x, axis=1)  # (R, H, U)
    extreme = np.take_along_axis(x, best[:, None], axis=1)[:, 0]
    coords = {"response": moments["response"].values, "units": ("response", response_units(moments)),
              "ship_heading": moments["ship_heading"].values, "speed": moments["speed"].values}
    dims = ("response", "ship_heading", "speed")
    return xr.Dataset(
        {"extreme": (dims, extreme, {"long_name": f"{years:g}-year response, IFORM (fractile {p:g} of the "
                                                  "short-term extreme)"}),
         "design_hs": (dims, hs[best], {"units": "m", "long_name": "Hs of the governing contour point"}),
         "design_period": (dims, period[best], {"units": "s", "long_name": f"{model.period_kind} of the governing "
                                                                           "contour point"}),
         "contour_hs": ("point", hs, {"units": "m", "long_name": "significant wave height on the contour"}),
         "contour_period": ("point", period, {"units": "s", "long_name": f"{model.period_kind} on the contour"})},
        coords=coords, attrs={"years": float(years), "p": float(p), "sea_state_duration_s": float(sea_state_duration),
                              "method": "IFORM"})
