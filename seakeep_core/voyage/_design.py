"""Route-specific design sea states: the scatter diagram a route meets, a design Hs, design responses.

Seed 000 ("design sea states"): instead of simulating voyages, take the sea states met along the route
over the hindcast, time-weighted (each track sample stands for the time the ship spends there), fit the
marginal Hs distribution, and pick a design Hs; the design responses are then the most probable maxima
in that sea state, maximised over the 0030/ND peak-period range √(13 Hs) ≤ Tp ≤ √(30 Hs) and over the
relative headings (reference criteria.md §2.3).

The design Hs is a quantile of a 3-parameter Weibull fit (SKP eq. 3.19) to the route's time-weighted
Hs distribution, by one of two documented rules:

- ``return_period_years=R``: the Hs exceeded once in R years of sea states of this route's climate,
  P(Hs > h) = τ / (R · 365.25 d) with τ the sea-state duration (3 h);
- ``exposure="voyage"``: the most probable largest Hs of one voyage, P(Hs > h) = τ / duration.

Both assume independent sea states of duration τ (persistence makes them conservative).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..conventions import DEFAULT_DURATION, heading_from_course_deg
from ..criteria._design import design_mpe
from ..criteria._moments import unit_hs_moments
from ..criteria._weibull import _fit_class, weibull_cdf
from ..errors import InputError
from ..metocean import along_track, is_spectral, spectra_along_track
from ._route import Route
from ._simulate import SeaModel, default_sea_models
from ._table import period_ratio

_YEAR = 365.25 * 86400.0


def route_scatter(route: Route, hindcast: xr.Dataset, departures, *, step: float = 3 * 3600.0,
                  hs_bins: float = 0.5, period_bins: float = 1.0, sectors: int = 8,
                  sea_model: SeaModel | None = None) -> xr.Dataset:
    """Time-weighted Hs–Tz–direction scatter diagram of the sea states met along a route.

    Parameters
    ----------
    route : Route
        The voyage plan.
    hindcast : xarray.Dataset
        Canonical met-ocean dataset with total ``hs``, a total period (``tp``, ``tm10``, ``t01`` or
        ``t02``) and ``dir``; or a spectral record (as :func:`simulate` takes), whose spectra give Hs, Tz
        (from m0, m2) and the mean direction directly.
    departures : sequence of datetime64
        Departures pooled into the diagram (e.g. daily over the record, or one season's).
    step : float
        Track sampling step [s].
    hs_bins, period_bins : float
        Class widths [m] and [s].
    sectors : int
        Number of relative-heading sectors (centred on 0 = following seas).
    sea_model : SeaModel, optional
        Spectrum shape converting the file's period to Tz (default: the total-sea model; bulk records only).

    Returns
    -------
    xarray.Dataset
        ``hours`` (``sector``, ``hs``, ``tz``) [h] per voyage on average, summing to the route's duration;
        ``probability`` (same dims) [-]; class edges ``hs_edges`` [m], ``tz_edges`` [s]; sector centres
        ``sector`` [deg] of the relative wave heading β; attrs ``exposure_h``, ``n_voyages``.
    """
    from ._simulate import _departures

    departures = _departures(departures)
    track = route.track(step)
    times = departures[:, None] + np.round(track["elapsed"]).astype("timedelta64[s]")[None, :]
    if is_spectral(hindcast):
        hs, tz, direction = spectra_along_track(hindcast, track["lat_deg"], track["lon_deg"], times).bulk()
    else:
        period = next((k for k in ("tp", "tm10", "t01", "t02") if k in hindcast), None)
        if "hs" not in hindcast or period is None or "dir" not in hindcast:
            raise InputError(f"route_scatter needs the total sea's hs, a period and dir; the hindcast gives "
                             f"{sorted(hindcast.data_vars)}")
        sea = along_track(hindcast, track["lat_deg"], track["lon_deg"], times, variables=["hs", period, "dir"])
        factory = (sea_model or default_sea_models()[""]).factory()
        tz = np.asarray(sea[period].values) * period_ratio(factory, "t02") / period_ratio(factory, period)
        hs, direction = np.asarray(sea["hs"].values), np.asarray(sea["dir"].values)
    beta = np.mod(direction - heading_from_course_deg(track["course_deg"])[None, :], 2 * np.pi)
    width = 2 * np.pi / sectors
    sector = np.floor(np.mod(beta + width / 2, 2 * np.pi) / width).astype(int) % sectors
    weight = np.broadcast_to(track["weight"] / 3600.0 / departures.size, hs.shape)
    hs_edges = np.arange(0.0, hs.max() + hs_bins, hs_bins)
    tz_edges = np.arange(0.0, tz.max() + period_bins, period_bins)
    if hs_edges[-1] <= hs.max():
        hs_edges = np.append(hs_edges, hs_edges[-1] + hs_bins)
    if tz_edges[-1] <= tz.max():
        tz_edges = np.append(tz_edges, tz_edges[-1] + period_bins)
    hours = np.zeros((sectors, hs_edges.size - 1, tz_edges.size - 1))
    for k in range(sectors):
        pick = sector == k
        hours[k], _, _ = np.histogram2d(hs[pick], tz[pick], bins=[hs_edges, tz_edges], weights=weight[pick])
    centres = np.rad2deg(np.arange(sectors) * width)
    return xr.Dataset(
        {"hours": (("sector", "hs", "tz"), hours, {"units": "h", "long_name": "time per voyage in the class"}),
         "probability": (("sector", "hs", "tz"), hours / hours.sum(), {"units": "1"}),
         "hs_edges": ("hs_edge", hs_edges, {"units": "m"}), "tz_edges": ("tz_edge", tz_edges, {"units": "s"})},
        coords={"sector": ("sector", centres, {"units": "deg", "long_name": "relative wave heading β "
                                               "(0 following, 180 head seas), sector centre"}),
                "hs": ("hs", 0.5 * (hs_edges[1:] + hs_edges[:-1]), {"units": "m"}),
                "tz": ("tz", 0.5 * (tz_edges[1:] + tz_edges[:-1]), {"units": "s"})},
        attrs={"exposure_h": route.duration / 3600.0, "n_voyages": int(departures.size), "route": route.name})


def route_scatter_from_areas(route: Route, areas: dict, *, step: float = 600.0) -> xr.Dataset:
    """Time-weighted scatter diagram of a route from sea-area tables (no hindcast needed).

    Parameters
    ----------
    route : Route
        The voyage plan.
    areas : dict of str to (polygon, ScatterDiagram)
        Each sea area's boundary (a sequence of (lat, lon) [deg]) and its Hs–period scatter diagram (e.g.
        ``ScatterDiagram.builtin("iacs-rec34-north-atlantic")`` or one read with ``ScatterDiagram.from_csv``);
        all diagrams must share their class edges and period kind. Areas should not overlap.
    step : float
        Sampling step along the track [s] for the time spent in each area.

    Returns
    -------
    xarray.Dataset
        ``hours`` (``hs``, ``tz``) [h] per voyage, Σ over areas of (time in the area) × (its probability), and
        ``probability``; ``area_hours`` (``area``) [h]; attrs ``exposure_h`` (the route's duration) and
        ``covered_fraction`` (the share of the route inside some area; a route more than 1 % outside every
        area is an error).
    """
    if not areas:
        raise InputError("route_scatter_from_areas needs at least one (polygon, scatter diagram) area")
    names = list(areas)
    diagrams = [areas[n][1] for n in names]
    first = diagrams[0]
    for name, d in zip(names, diagrams, strict=True):
        if (d.hs_edges.shape != first.hs_edges.shape or not np.allclose(d.hs_edges, first.hs_edges)
                or d.period_edges.shape != first.period_edges.shape
                or not np.allclose(d.period_edges, first.period_edges) or d.period_kind != first.period_kind):
            raise InputError(f"sea area {name!r}: its scatter diagram's classes differ from {names[0]!r}'s; all "
                             f"areas must share Hs and period edges and the period kind")
    spent = route.time_in_areas({n: areas[n][0] for n in names}, step=step)
    covered = sum(spent.values()) / route.duration
    if covered < 0.99:  # sampling loses at most one step per boundary crossing
        raise InputError(f"the route spends {100 * (1 - covered):.1f} % of its {route.duration / 3600:.0f} h outside "
                         f"every sea area ({', '.join(names)}); add the missing areas")
    scale = route.duration / sum(spent.values())  # spread the sampling loss at boundaries over the areas
    hours = sum(scale * spent[n] / 3600.0 * d.probability / d.probability.sum()
                for n, d in zip(names, diagrams, strict=True))
    return xr.Dataset(
        {"hours": (("hs", "tz"), hours, {"units": "h", "long_name": "time per voyage in the class"}),
         "probability": (("hs", "tz"), hours / hours.sum(), {"units": "1"}),
         "area_hours": ("area", [spent[n] / 3600.0 for n in names], {"units": "h"}),
         "hs_edges": ("hs_edge", first.hs_edges, {"units": "m"}), "tz_edges": ("tz_edge", first.period_edges,
                                                                              {"units": "s"})},
        coords={"hs": ("hs", first.hs_centres, {"units": "m"}), "tz": ("tz", first.period_centres, {"units": "s"}),
                "area": names},
        attrs={"exposure_h": route.duration / 3600.0, "covered_fraction": covered, "route": route.name,
               "period_kind": first.period_kind})


def design_hs(scatter: xr.Dataset, *, return_period_years: float | None = None, exposure: str | None = None,
              sea_state_duration: float = DEFAULT_DURATION, h0="fit") -> xr.Dataset:
    """Design Hs from a route scatter diagram (module docstring: the two rules).

    Returns
    -------
    xarray.Dataset
        ``design_hs`` [m], ``exceedance_probability`` [-] per sea state, the Weibull ``alpha`` [m], ``beta``
        [-], ``h0`` [m] and the fit's ``max_cdf_error`` [-].
    """
    if (return_period_years is None) == (exposure is None):
        raise InputError("give exactly one of return_period_years= or exposure='voyage'")
    if return_period_years is not None:
        if not return_period_years > 0:
            raise InputError(f"return_period_years must be > 0, got {return_period_years!r}")
        p = sea_state_duration / (return_period_years * _YEAR)
    else:
        if exposure != "voyage":
            raise InputError(f"exposure must be 'voyage', got {exposure!r}")
        p = sea_state_duration / (scatter.attrs["exposure_h"] * 3600.0)
    marginal = scatter["hours"].sum([d for d in scatter["hours"].dims if d != "hs"]).values
    edges = scatter["hs_edges"].values
    cdf = np.cumsum(marginal) / marginal.sum()
    lower = float(edges[np.argmax(marginal > 0)])
    fit = _fit_class(edges[1:], cdf, lower, h0)
    if fit is None:
        raise InputError("the route's Hs distribution has too few classes for a Weibull fit; use narrower hs_bins")
    alpha, beta, loc = fit[:3]
    if not 0 < p < 1:
        raise InputError(f"the exceedance probability per sea state is {p:.3g}; the exposure is shorter than one "
                         f"sea state")
    hs = loc + alpha * (-np.log(p)) ** (1.0 / beta)
    err = float(np.max(np.abs(weibull_cdf(edges[1:], alpha, beta, loc) - cdf)))
    return xr.Dataset({"design_hs": ((), hs, {"units": "m"}), "exceedance_probability": ((), p, {"units": "1"}),
                       "alpha": ((), alpha, {"units": "m"}), "beta": ((), beta, {"units": "1"}),
                       "h0": ((), loc, {"units": "m"}), "max_cdf_error": ((), err, {"units": "1"})},
                      attrs={"rule": f"return period {return_period_years} years" if exposure is None
                             else "most probable largest in one voyage"})


def design_responses(transfers, hs: float, *, speed: float = 0.0, heading_step: float = np.deg2rad(15.0),
                     sea_model: SeaModel | None = None, duration: float = DEFAULT_DURATION, factor: float = 1.0,
                     n_periods: int = 12) -> xr.Dataset:
    """Most probable maxima in the design sea state, maximised over the 0030/ND Tp range and headings.

    Parameters
    ----------
    transfers : list of xarray.DataArray
        Responses per unit wave amplitude (accelerations at cargo points give sea-fastening forces per
        unit mass; leg bending moments at the guides).
    hs : float
        Design significant wave height [m].
    speed : float
        Ship speed [m/s], among the transfers'.
    heading_step : float
        Relative-heading step [rad] over the full circle.
    sea_model : SeaModel, optional
        Spectrum shape and spreading of the design sea (default the wind-sea model).
    duration, factor : float
        Exposure of the MPE [s] and a multiplier on it (guideline factors; 1.0 for the bare MPE).

    Returns
    -------
    xarray.Dataset
        ``mpe`` (response, tp, ship_heading) [response units]; ``design_value`` (response), with the
        governing ``design_tp`` [s] and ``design_heading_deg`` (relative wave heading β [deg]).
    """
    from ..criteria._design import design_peak_period_range

    lo, hi = design_peak_period_range(hs)
    model = sea_model or default_sea_models()["wind"]
    beta = np.arange(0.0, 2 * np.pi - 1e-9, heading_step)
    m = unit_hs_moments(list(transfers), np.linspace(lo, hi, n_periods), spectrum=model.factory(),
                        period_kind="tp", ship_heading=np.mod(-beta, 2 * np.pi), speed=speed,
                        spreading=model.spreading, orders=(0, 2))
    m = m.isel(speed=0).assign_coords(ship_heading=np.rad2deg(beta))
    out = design_mpe(m, hs, factor=factor, duration=duration)
    flat = out["mpe"].stack(case=("tp", "ship_heading"))
    best = flat.argmax("case")
    units = [str(t.attrs.get("units", "")) for t in transfers]
    return xr.Dataset(
        {"mpe": out["mpe"].rename(ship_heading="heading_deg").assign_attrs(long_name="most probable maximum"),
         "design_value": out["mpe"].max(("tp", "ship_heading")).assign_attrs(
             long_name="design value: MPE maximised over Tp and heading"),
         "design_tp": ("response", flat["tp"].values[best.values], {"units": "s"}),
         "design_heading_deg": ("response", flat["ship_heading"].values[best.values],
                                {"units": "deg", "long_name": "relative wave heading (180 head seas)"})},
        coords={"units": ("response", units)}, attrs={"hs": float(hs), "duration_s": float(duration),
                                                      "tp_range_s": [lo, hi], "factor": float(factor)})
