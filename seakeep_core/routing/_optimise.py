"""The fastest safe route through a forecast (issue 13, seed 000 "the indicative optimum voyage").

:func:`optimise` builds the corridor graph around the great circle, the response-based :class:`EdgeModel`
(voluntary speed reduction: each edge at the largest speed of the set whose utilisation is ≤ the limit) and runs
the time-dependent A* with waiting at nodes; every leg of the result is then re-checked with the direct kernel
path (:mod:`._recheck`), and the great-circle route at the same departure, sailed at the service speed with no
speed reduction, is evaluated with the same edge model for comparison.

Safety margin: ``safety_margin`` = s lowers the utilisation limit to 1 − s (a speed is feasible only when every
criterion's statistic is ≤ (1 − s) × allowable); the objective stays the earliest arrival. This is on top of
the criteria's own safety margins.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import xarray as xr

from ..conventions import (
    KNOT,
    NAUTICAL_MILE,
    course_deg_true,
    heading_from_course_deg,
    ms_to_knots,
    wave_from_deg_true,
)
from ..errors import InputError
from ..metocean import is_spectral
from ._edges import EdgeModel, Segments
from ._recheck import recheck_legs
from ._spectral import SpectralEdgeModel

#: the ``governing`` of a leg whose faster speeds meet every criterion but lie in an IMO MSC.1/Circ.1228 zone
IMO_GOVERNING = "imo_circ1228"
#: default number of speeds of the set and lowest speed as a fraction of the service speed
N_SPEEDS, MIN_SPEED_FRACTION = 5, 0.4


def speed_set(service_kn: float, *, minimum_kn: float | None = None, n: int = N_SPEEDS) -> np.ndarray:
    """``n`` speeds [m/s] evenly spaced from the service speed down to ``minimum_kn`` (default 40 % of it)."""
    service_kn = float(service_kn)
    minimum_kn = MIN_SPEED_FRACTION * service_kn if minimum_kn is None else float(minimum_kn)
    if not (np.isfinite(service_kn) and service_kn > 0):
        raise InputError(f"the service speed must be > 0 kn, got {service_kn!r}")
    if not (0 < minimum_kn <= service_kn):
        raise InputError(f"the minimum speed must be in (0, {service_kn:g}] kn, got {minimum_kn!r}")
    if int(n) < 1:
        raise InputError(f"the number of speeds must be >= 1, got {n!r}")
    return np.linspace(service_kn, minimum_kn, int(n)) * KNOT if n > 1 else np.array([service_kn * KNOT])


def _point(value, name: str) -> tuple[float, float]:
    try:
        lat, lon = (float(v) for v in value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a (lat_deg, lon_deg) pair, got {value!r}") from None
    if not (np.isfinite(lat) and np.isfinite(lon) and abs(lat) <= 90):
        raise InputError(f"{name} = ({lat}, {lon}) is not a position (|lat| <= 90°)")
    return lat, lon


def _speeds(speeds, speeds_kn) -> np.ndarray:
    if (speeds is None) == (speeds_kn is None):
        raise InputError("give exactly one of speeds [m/s] or speeds_kn [kn]")
    arr = np.atleast_1d(np.asarray(speeds if speeds is not None else speeds_kn, dtype=float))
    if speeds is None:
        arr = arr * KNOT
    if arr.size == 1:
        return speed_set(float(arr[0]) / KNOT)
    return arr


def check_coverage(forecast, points, departure, *, max_site_distance: float = 60 * NAUTICAL_MILE) -> None:
    """Start and end inside the forecast's grid (a spectral point record: within ``max_site_distance`` [m] of a
    site), the departure inside its record."""
    if is_spectral(forecast):
        _check_spectral_coverage(forecast, points, departure, max_site_distance)
        return
    lat, lon = forecast["lat"].values.astype(float), forecast["lon"].values.astype(float)
    half_lat = np.abs(np.diff(lat)).max() / 2 if lat.size > 1 else 0.5
    half_lon = np.abs(np.diff(lon)).max() / 2 if lon.size > 1 else 0.5
    for name, (la, lo) in points.items():
        lo_wrapped = (lo - lon.min() + half_lon) % 360.0 + lon.min() - half_lon
        if not (lat.min() - half_lat <= la <= lat.max() + half_lat
                and lon.min() - half_lon <= lo_wrapped <= lon.max() + half_lon):
            raise InputError(f"{name} ({la:.4g}°, {lo:.4g}°) is outside the forecast's grid "
                             f"({lat.min():.4g}…{lat.max():.4g}°N, {lon.min():.4g}…{lon.max():.4g}°E)")
    t = forecast["time"].values.astype("datetime64[s]")
    if not (t[0] <= departure < t[-1]):
        raise InputError(f"departure {departure} is outside the forecast's record {t[0]} … {t[-1]}")


def _check_spectral_coverage(spectra, points, departure, max_site_distance: float) -> None:
    from ..metocean._spectra import _LAT_NAMES, _LON_NAMES, _coordinate, spectra_points

    if "time" not in spectra["efth"].dims:
        raise InputError(f"the spectral forecast's 'efth' has no 'time' dim (dims {spectra['efth'].dims})")
    point_dims = [d for d in spectra["efth"].dims if d not in ("time", "freq", "dir")]
    for name, (la, lo) in points.items():
        if point_dims == ["site"]:
            try:
                spectra_points(spectra, [la], [lo], max_site_distance=max_site_distance)
            except InputError as exc:
                raise InputError(f"{name}: {exc}") from None
        else:
            grid = {d: np.asarray(spectra[_coordinate(spectra, names, d)].values, dtype=float)
                    for d, names in (("latitude", _LAT_NAMES), ("longitude", _LON_NAMES))}
            fake = xr.Dataset({"lat": ("lat", grid["latitude"]), "lon": ("lon", grid["longitude"]),
                               "time": ("time", spectra["time"].values)})
            check_coverage(fake, {name: (la, lo)}, departure)
    t = spectra["time"].values.astype("datetime64[s]")
    if not (t[0] <= departure < t[-1]):
        raise InputError(f"departure {departure} is outside the spectral forecast's record {t[0]} … {t[-1]}")


def great_circle_segments(start, end, spacing: float) -> tuple[Segments, object, dict]:
    """The great-circle route start → end cut into segments of about ``spacing`` [m].

    Returns the segments, the :class:`~seakeep_core.voyage.Route` (at 1 m/s) and the segment ends
    (``lat_deg``, ``lon_deg``, n + 1 points).
    """
    from ..voyage import Route

    route = Route([start, end], speed_kn=1.0 / KNOT, name="great circle")
    n = max(1, int(np.ceil(route.distance / spacing)))
    edges = np.linspace(0.0, route.duration, n + 1)
    mid = route.position(0.5 * (edges[:-1] + edges[1:]))
    seg = Segments(mid_lat=np.asarray(mid["lat_deg"], dtype=float), mid_lon=np.asarray(mid["lon_deg"], dtype=float),
                   heading=np.mod(heading_from_course_deg(np.asarray(mid["course_deg"], dtype=float)), 2 * np.pi),
                   length=np.full(n, route.distance / n))
    return seg, route, route.position(edges)


def optimise(start, end, departure, forecast: xr.Dataset, transfers, pack, *, speeds=None, speeds_kn=None,
             corridor_width_nm: float = 200.0, spacing_nm: float = 10.0, stencil: int = 32,
             max_wait: float = 0.0, wait_step: float | None = None, safety_margin: float = 0.0, imo=None,
             land=True, exclusions=(), sea_models: dict | None = None, heading_step: float = np.deg2rad(2.5),
             max_site_distance_nm: float = 60.0, recheck: bool = True,
             progress: Callable[[str, int, int], None] | None = None) -> xr.Dataset:
    """The earliest-arrival route from ``start`` to ``end`` keeping every criterion on every leg.

    Parameters
    ----------
    start, end : (float, float)
        (lat, lon) [deg] of the departure and the destination, at sea and inside the forecast.
    departure : datetime64 or str
        Departure time (UTC), inside the forecast's record.
    forecast : xarray.Dataset
        Canonical met-ocean dataset (:func:`~seakeep_core.metocean.open_metocean`) on (time, lat, lon): the
        parametric :class:`EdgeModel`; or a spectral record (``efth`` over time, sites or a grid, ``freq``, ``dir``,
        as :func:`~seakeep_core.waves.read_spectra` reads WW3, ERA5 ``d2fd``…): the
        :class:`SpectralEdgeModel` on the full 2-D spectra (``sea_models`` and ``heading_step`` do not apply).
    transfers : sequence of xarray.DataArray
        Response transfer functions per unit wave amplitude at every speed of the set.
    pack : CriteriaPack or sequence of Criterion
        The criteria (their safety margins included).
    speeds, speeds_kn : array_like
        The speed set [m/s] or [kn] (exactly one); a single value is the service speed and gives
        :func:`speed_set` (5 speeds from it down to 40 % of it).
    corridor_width_nm, spacing_nm, stencil : float, float, int
        The graph (:func:`corridor_graph`): full corridor width and node spacing [nm], directions (8/16/32/48).
    max_wait, wait_step : float
        Waits tried at each node [s] (0: no waiting).
    safety_margin : float
        s in [0, 1): a speed is feasible when its utilisation is ≤ 1 − s (module docstring).
    imo : ImoGuidance, optional
        IMO MSC.1/Circ.1228 zones as hard constraints.
    land, exclusions
        Land mask (True: the global mask; a LandMask; False: none) and exclusion polygons [(lat, lon), …].
    sea_models : dict, optional
        :class:`~seakeep_core.voyage.SeaModel` per partition.
    max_site_distance_nm : float
        Spectral point records: the farthest a segment midpoint may be from its nearest site [nm].
    recheck : bool
        Re-check every leg with the direct kernel path (``recheck_*`` variables).
    progress : callable, optional
        ``progress(step, done, total)``.

    Returns
    -------
    xarray.Dataset
        Over ``leg``: ``lat_start``/``lon_start``/``lat_end``/``lon_end`` [deg], ``depart``/``arrive`` (datetime64),
        ``wait_h`` [h], ``speed_kn``, ``course_deg`` (true), ``distance_nm``, ``utilisation`` [-] and
        ``governing`` criterion, ``hs`` [m], ``tp`` [s], ``wave_dir_deg`` (true, coming from) met; with
        ``recheck``: ``recheck_utilisation``, ``recheck_faster_utilisation``, ``recheck_ok``. Over ``gc_leg``: the
        great-circle route's segments (``gc_lat``, ``gc_lon`` midpoints, ``gc_depart``, ``gc_utilisation``,
        ``gc_governing``, ``gc_violated``). Attributes compare the two (durations [h], max utilisations,
        legs violated).
    """
    from . import corridor_graph, earliest_arrival
    from ._corridor import _land_mask
    from ._search import NoRouteError

    report = progress or (lambda *a: None)
    start, end = _point(start, "start"), _point(end, "end")
    try:
        departure = np.datetime64(departure, "s")
    except (TypeError, ValueError):
        raise InputError(f"departure must be a date-time such as '2001-01-01T06:00', got {departure!r}") from None
    if not (np.isfinite(safety_margin) and 0 <= safety_margin < 1):
        raise InputError(f"safety_margin must be in [0, 1), got {safety_margin!r}")
    speed_values = _speeds(speeds, speeds_kn)
    max_site = float(max_site_distance_nm) * NAUTICAL_MILE
    check_coverage(forecast, {"start": start, "end": end}, departure, max_site_distance=max_site)
    report("graph", 0, 1)
    graph = corridor_graph(start, end, spacing_nm=spacing_nm, width_nm=corridor_width_nm, stencil=stencil,
                           land=land, exclusions=exclusions)
    report("graph", 1, 1)
    gc, gc_route, gc_ends = great_circle_segments(start, end, spacing_nm * NAUTICAL_MILE)
    report("edge model", 0, 1)
    if is_spectral(forecast):
        model = SpectralEdgeModel(Segments.of(graph) + gc, forecast, transfers, pack, speeds=speed_values,
                                  epoch=departure, limit=1.0 - safety_margin, imo=imo, max_site_distance=max_site)
    else:
        model = EdgeModel(Segments.of(graph) + gc, forecast, transfers, pack, speeds=speed_values, epoch=departure,
                          limit=1.0 - safety_margin, sea_models=sea_models, imo=imo, heading_step=heading_step)
    report("edge model", 1, 1)
    horizon = model.forecast_end()
    try:
        found = earliest_arrival(graph, 0.0, model, max_speed=model.max_speed, wait_step=wait_step,
                                 max_wait=max_wait, batch=True, horizon=horizon, progress=report)
    except NoRouteError as exc:
        raise _explain(exc, model, departure) from None
    legs = _legs(graph, found, model, departure)
    if recheck:
        report("re-check", 0, 1)
        legs.update(recheck_legs(model, legs.pop("_mid_lat"), legs.pop("_mid_lon"), legs["depart"],
                                 legs.pop("_psi"), legs.pop("_choice")))
        report("re-check", 1, 1)
    else:
        for k in ("_mid_lat", "_mid_lon", "_psi", "_choice"):
            legs.pop(k)
    great = _great_circle(model, graph.n_edges, gc, departure)
    mask = _land_mask(land)
    great["gc_on_land"] = (mask.crosses(gc_ends["lat_deg"][:-1], gc_ends["lon_deg"][:-1], gc_ends["lat_deg"][1:],
                                        gc_ends["lon_deg"][1:]) if mask is not None else np.zeros(gc.size, bool))
    return _dataset(legs, great, model, found, graph, gc_route, departure, safety_margin)


def _legs(graph, found, model, departure) -> dict:
    edges = np.asarray(found.edges, dtype=np.int64)
    d = model.detail(edges, np.round(np.asarray(found.depart, dtype=float)))  # at the reported (whole-second) times
    k = np.arange(edges.size)
    tail, head = graph.tail[edges], graph.indices[edges]
    psi = graph.heading[edges]
    to_time = lambda s: departure + np.round(np.asarray(s, dtype=float)).astype("timedelta64[s]")  # noqa: E731
    keys = np.asarray([c.key for c in model.criteria], dtype=str)
    faster = np.arange(model.speeds.size)[None, :] < d.choice[:, None]
    imo_limited = np.any(faster & d.imo & (d.utilisation <= model.limit), axis=1)
    governing = np.where(imo_limited, IMO_GOVERNING, keys[d.governing[k, d.choice]])
    return {"lat_start": graph.lat[tail], "lon_start": graph.lon[tail], "lat_end": graph.lat[head],
            "lon_end": graph.lon[head], "depart": to_time(found.depart), "arrive": to_time(found.arrive),
            "wait_h": np.asarray(found.wait, dtype=float) / 3600.0,
            "speed_kn": ms_to_knots(model.speeds[d.choice]), "course_deg": course_deg_true(psi),
            "distance_nm": graph.length[edges] / NAUTICAL_MILE, "utilisation": d.utilisation[k, d.choice],
            "governing": governing, "imo_limited": imo_limited, "hs": d.hs, "tp": d.tp,
            "wave_dir_deg": wave_from_deg_true(d.direction),
            "_mid_lat": graph.mid_lat[edges], "_mid_lon": graph.mid_lon[edges], "_psi": psi,
            "_choice": np.asarray(found.choice, dtype=int)}


def _great_circle(model, offset: int, gc: Segments, departure) -> dict:
    """The great-circle route sailed at the service speed, no speed reduction, through the same edge model."""
    ids = offset + np.arange(gc.size)
    t = np.concatenate([[0.0], np.cumsum(gc.length / model.speeds[0])])
    d = model.detail(ids, t[:-1])
    inside = model.inside(t[:-1])
    u = np.where(inside, d.utilisation[:, 0], np.nan)
    keys = np.asarray([c.key for c in model.criteria], dtype=str)
    violated = ~(u <= model.limit) | d.imo[:, 0]
    return {"gc_lat": gc.mid_lat, "gc_lon": gc.mid_lon,
            "gc_depart": departure + np.round(t[:-1]).astype("timedelta64[s]"), "gc_utilisation": u,
            "gc_governing": keys[d.governing[:, 0]], "gc_violated": violated, "gc_hs": d.hs,
            "_duration": float(t[-1]), "_covered": bool(inside.all())}


def _dataset(legs, great, model, found, graph, gc_route, departure, safety_margin) -> xr.Dataset:
    units = {"lat_start": ("deg", "latitude of the leg's start"), "lon_start": ("deg", "longitude of the leg's start"),
             "lat_end": ("deg", "latitude of the leg's end"), "lon_end": ("deg", "longitude of the leg's end"),
             "depart": (None, "departure from the leg's start, after any wait (UTC)"),
             "arrive": (None, "arrival at the leg's end (UTC)"), "wait_h": ("h", "wait before the leg"),
             "speed_kn": ("kn", "speed through the water"), "course_deg": ("deg", "true course, clockwise from North"),
             "distance_nm": ("nmi", "leg length (geodesic)"),
             "utilisation": ("1", "largest utilisation over the criteria at the leg's speed (edge model)"),
             "governing": (None, f"governing criterion ({IMO_GOVERNING}: an IMO zone closes the faster speeds)"),
             "imo_limited": (None, "a faster speed meets every criterion but lies in an IMO MSC.1/Circ.1228 zone"),
             "hs": ("m", "total significant wave height met"),
             "tp": ("s", "peak period of the most energetic partition met"),
             "wave_dir_deg": ("deg", "true direction the most energetic partition comes from"),
             "recheck_utilisation": ("1", "utilisation at the leg's speed by the direct kernel path"),
             "recheck_faster_utilisation": ("1", "utilisation at the next faster speed, direct path (NaN: fastest)"),
             "recheck_ok": (None, "re-check passed: feasible, and the next faster speed infeasible"),
             "gc_lat": ("deg", "great-circle segment midpoint latitude"),
             "gc_lon": ("deg", "great-circle segment midpoint longitude"),
             "gc_depart": (None, "great-circle segment start time at the service speed (UTC)"),
             "gc_utilisation": ("1", "great-circle utilisation at the service speed (NaN: beyond the forecast)"),
             "gc_governing": (None, "great-circle governing criterion"),
             "gc_violated": (None, "great-circle segment over the limit or in an IMO zone"),
             "gc_hs": ("m", "total significant wave height met on the great circle"),
             "gc_on_land": (None, "great-circle segment crosses land (the land mask)")}
    data = {}
    for k, v in {**legs, **great}.items():
        if k.startswith("_"):
            continue
        dim = "gc_leg" if k.startswith("gc_") else "leg"
        unit, name = units[k]
        data[k] = (dim, np.asarray(v), {"long_name": name, **({"units": unit} if unit else {})})
    duration_h = found.duration / 3600.0
    gc_h = great["_duration"] / 3600.0
    u = np.asarray(legs["utilisation"])
    attrs = {"departure": str(departure), "arrival": str(legs["arrive"][-1]), "duration_h": duration_h,
             "distance_nm": float(np.sum(legs["distance_nm"])), "total_wait_h": found.total_wait / 3600.0,
             "max_utilisation": float(u.max()), "imo_limited_legs": int(np.sum(legs["imo_limited"])),
             "nodes_expanded": int(found.expanded),
             "graph_nodes": int(graph.n_nodes), "graph_edges": int(graph.n_edges),
             "speeds_kn": ", ".join(f"{s:.2f}" for s in ms_to_knots(model.speeds)),
             "utilisation_limit": model.limit, "safety_margin": float(safety_margin),
             "recheck_tolerance": model.recheck_tolerance, "edge_model": model.kind,
             "gc_distance_nm": gc_route.distance / NAUTICAL_MILE, "gc_duration_h": gc_h,
             "gc_max_utilisation": float(np.nanmax(great["gc_utilisation"])) if np.any(
                 np.isfinite(great["gc_utilisation"])) else float("nan"),
             "gc_legs_violated": int(np.sum(great["gc_violated"])), "gc_legs": int(great["gc_violated"].size),
             "gc_within_forecast": int(great["_covered"]), "gc_legs_on_land": int(np.sum(great["gc_on_land"])),
             "criteria": ", ".join(c.key for c in model.criteria)}
    if "recheck_ok" in legs:
        attrs["recheck_all_ok"] = int(np.all(legs["recheck_ok"]))
    return xr.Dataset(data, coords={"leg": np.arange(u.size), "gc_leg": np.arange(great["gc_lat"].size)},
                      attrs=attrs)


def _explain(exc, model, departure) -> InputError:
    """A NoRouteError with the blocking criteria and the earliest opening as UTC times."""
    from ._search import NoRouteError

    blocked = np.asarray(exc.blocked_edges, dtype=np.int64)
    lines = [str(exc)]
    if blocked.size:
        t = np.clip(model._t[model._t >= 0], 0, None)
        if t.size:
            d = model.detail(blocked, np.broadcast_to(t[:1], (blocked.size, 1)))
            keys = np.asarray([c.key for c in model.criteria], dtype=str)
            slowest = model.speeds.size - 1
            gov = keys[d.governing[:, 0, slowest]]
            names, counts = np.unique(gov, return_counts=True)
            seg = model.segments
            lines.append("blocking at departure (at the slowest speed): " + ", ".join(
                f"{n} on {c} edges" for n, c in sorted(zip(names, counts, strict=True), key=lambda x: -x[1]))
                + f", max utilisation {float(d.utilisation[:, 0, slowest].max()):.2f} (limit {model.limit:g}), "
                f"edges around {seg.mid_lat[blocked].min():.2f}…{seg.mid_lat[blocked].max():.2f}°N, "
                f"{seg.mid_lon[blocked].min():.2f}…{seg.mid_lon[blocked].max():.2f}°E")
    if exc.opens_at is not None:
        lines.append(f"the first blocked edge opens at {departure + np.timedelta64(round(exc.opens_at), 's')} UTC: "
                     "allow a longer max_wait or depart then")
    else:
        lines.append(f"none opens before the forecast ends ({model.time_grid[-1]} UTC)")
    return NoRouteError("; ".join(lines), reached=exc.reached, blocked_edges=blocked, opens_at=exc.opens_at,
                        opens_edge=exc.opens_edge)
