"""The route TOML file (docs/routing.md): a vessel analysis, start/end/departure, a forecast, the graph, speeds."""

from __future__ import annotations

from pathlib import Path

import attrs
import numpy as np

from ..analysis._fields import Checker
from ..analysis._fields import Field as F
from ..analysis._load import read_toml
from ..conventions import NAUTICAL_MILE
from ..errors import AnalysisFileError, SeakeepError
from ..voyage._file import _time
from ._optimise import check_coverage

POSITIVE = {"exclusive_minimum": 0.0}
ROUTE = {
    "name": F("string", default="route"),
    "start": F("numbers", required=True, length=2, help="[lat_deg, lon_deg] of the departure, at sea"),
    "end": F("numbers", required=True, length=2, help="[lat_deg, lon_deg] of the destination, at sea"),
    "departure": F("string", required=True, help="UTC date-time, e.g. '2001-01-03T06:00'"),
}
SPEEDS = {
    "service_kn": F("number", **POSITIVE, help="service speed; with min_kn and count gives the speed set"),
    "min_kn": F("number", **POSITIVE, help="lowest speed of the set (default 40 % of the service speed)"),
    "count": F("integer", default=5, minimum=1, help="number of speeds from service_kn down to min_kn"),
    "list_kn": F("numbers", help="or: the speed set itself in knots"),
}
GRAPH = {
    "corridor_width_nm": F("number", default=200.0, **POSITIVE, help="full width of the corridor"),
    "spacing_nm": F("number", default=10.0, **POSITIVE, help="node spacing"),
    "stencil": F("integer", default=32, choices=None, help="8, 16, 32 or 48 directions"),
    "land": F("bool", default=True, help="remove edges crossing land (global-land-mask)"),
    "exclusions": F("any", default=[], help="[[[lat_deg, lon_deg], …], …] polygons the route must avoid"),
}
WAITS = {
    "max_h": F("number", default=0.0, minimum=0.0, help="longest wait at a node"),
    "step_h": F("number", default=3.0, **POSITIVE, help="spacing of the waits tried"),
}
STORM = {
    "start": F("string", required=True, help="first forecast step, e.g. '2001-01-01'"),
    "end": F("string", required=True, help="end of the forecast (exclusive)"),
    "step_h": F("number", default=3.0, **POSITIVE),
    "lat_deg": F("numbers", required=True, length=3, help="[first, last, step] of the grid latitudes"),
    "lon_deg": F("numbers", required=True, length=3, help="[first, last, step] of the grid longitudes"),
    "track": F("any", required=True, help="[['2001-01-02T00:00', lat_deg, lon_deg], …] storm centre"),
    "peak_hs_m": F("number", default=9.0, **POSITIVE),
    "background_hs_m": F("number", default=1.2, **POSITIVE),
    "radius_km": F("number", default=220.0, **POSITIVE),
    "swell_hs_m": F("number", default=1.5, **POSITIVE),
    "swell_tp_s": F("number", default=11.0, **POSITIVE),
    "swell_from_deg": F("number", default=285.0, minimum=0.0, maximum=360.0),
}
FORECAST = {
    "file": F("path", help="ERA5 / CMEMS / WW3 netCDF file, relative to the route file"),
    "aliases": F("params", default={}, help="extra {file_name = canonical_name} entries"),
    "spectra": F("path", help="a 2-D spectral forecast instead (WW3 / ERA5 d2fd / … as read_spectra reads), "
                              "relative to the route file"),
    "spectra_format": F("string", help="the spectral forecast's format when it cannot be guessed (ww3, era5, …)"),
    "max_site_distance_nm": F("number", default=60.0, **POSITIVE,
                              help="spectral point records: farthest a leg may be from its nearest site"),
    "storm": F("table", schema=STORM, help="generate a synthetic storm forecast instead (tests, examples)"),
}
IMO = {
    "ship_length_m": F("number", required=True, **POSITIVE),
    "roll_period_s": F("number", **POSITIVE, help="natural roll period (default: from the solved motions)"),
}
OUTPUT = {
    "map_panels": F("integer", default=4, minimum=1, maximum=9, help="small multiples of the route map"),
    "tick_hours": F("number", default=6.0, **POSITIVE, help="time ticks along the route on the map"),
}
FILE = {
    "schema_version": F("integer", default=1, minimum=1, maximum=1),
    "title": F("string", default="seakeep route"),
    "analysis": F("path", required=True, help="the vessel's analysis TOML (vessel, loading, damping, responses, "
                                              "criteria)"),
    "route": F("table", required=True, schema=ROUTE),
    "speeds": F("table", required=True, schema=SPEEDS),
    "forecast": F("table", required=True, schema=FORECAST),
    "graph": F("table", schema=GRAPH),
    "waits": F("table", schema=WAITS),
    "safety_margin": F("number", default=0.0, minimum=0.0, maximum=0.9,
                       help="feasible when utilisation <= 1 - safety_margin"),
    "imo": F("table", schema=IMO, help="IMO MSC.1/Circ.1228 zones as hard constraints"),
    "output": F("table", schema=OUTPUT),
}


@attrs.frozen
class RouteFile:
    """A checked route file: the objects to run."""

    file: Path
    title: str
    name: str
    analysis: object
    start: tuple[float, float]
    end: tuple[float, float]
    departure: np.datetime64
    speeds: np.ndarray  # m/s, fastest first
    forecast: object
    graph: dict
    max_site_distance: float  # m, spectral point records
    max_wait: float  # s
    wait_step: float  # s
    safety_margin: float
    imo: dict | None
    output: dict


def _grid(checker, values, key) -> np.ndarray:
    first, last, step = values
    if not (step > 0 and last >= first):
        raise checker.fail(key, values, "[first, last, step] with last >= first, step > 0")
    return np.arange(first, last + step / 2, step)


def _forecast(checker: Checker, table: dict):
    from ..metocean import canonicalise, open_metocean
    from ._storm import storm_forecast

    given = [k for k in ("file", "spectra", "storm") if table[k] is not None]
    if len(given) != 1:
        raise checker.fail("forecast", sorted(given), "exactly one of 'file', 'spectra' or [forecast.storm]")
    if table["spectra"] is not None:
        return _spectra(checker, table["spectra"], table["spectra_format"])
    if table["spectra_format"] is not None:
        raise checker.fail("forecast.spectra_format", table["spectra_format"], "only with forecast.spectra")
    if table["file"] is not None:
        try:
            return open_metocean(table["file"], aliases=table["aliases"] or None)
        except SeakeepError as exc:
            raise AnalysisFileError(f"{checker.file}: key 'forecast.file': {exc}") from None
    s = table["storm"]
    start, end = _time(checker, s["start"], "forecast.storm.start"), _time(checker, s["end"], "forecast.storm.end")
    if not end > start:
        raise checker.fail("forecast.storm.end", s["end"], "a time after forecast.storm.start")
    track = s["track"]
    if not isinstance(track, list) or not track or not all(isinstance(p, list) and len(p) == 3 for p in track):
        raise checker.fail("forecast.storm.track", track, "a list of [time, lat_deg, lon_deg] triples")
    for i, p in enumerate(track):
        _time(checker, p[0], f"forecast.storm.track[{i}][0]")
    time = np.arange(start, end, np.timedelta64(round(s["step_h"] * 3600), "s"))
    try:
        raw = storm_forecast(_grid(checker, s["lat_deg"], "forecast.storm.lat_deg"),
                             _grid(checker, s["lon_deg"], "forecast.storm.lon_deg"), time, track=track,
                             peak_hs=s["peak_hs_m"], radius_km=s["radius_km"], background_hs=s["background_hs_m"],
                             swell_hs=s["swell_hs_m"], swell_tp=s["swell_tp_s"], swell_from_deg=s["swell_from_deg"])
    except SeakeepError as exc:
        raise AnalysisFileError(f"{checker.file}: [forecast.storm]: {exc}") from None
    return canonicalise(raw, source="synthetic storm forecast")


def _spectra(checker: Checker, path, fmt):
    """The spectral forecast, read with read_spectra; it must hold efth over time, freq and dir."""
    from ..metocean import is_spectral
    from ..waves import read_spectra

    try:
        spectra = read_spectra(path, format=fmt)
    except SeakeepError as exc:
        raise AnalysisFileError(f"{checker.file}: key 'forecast.spectra': {exc}") from None
    if not is_spectral(spectra) or "time" not in spectra["efth"].dims:
        dims = spectra["efth"].dims if "efth" in spectra else sorted(map(str, spectra.data_vars))
        raise checker.fail("forecast.spectra", str(path), f"a spectral record with efth over (time, …, freq, dir); "
                                                          f"got {dims}")
    return spectra


def _speeds(checker: Checker, s: dict) -> np.ndarray:
    from ..conventions import KNOT
    from ._optimise import speed_set

    if (s["list_kn"] is None) == (s["service_kn"] is None):
        raise checker.fail("speeds", sorted(k for k, v in s.items() if v is not None and k != "count"),
                           "exactly one of 'service_kn' (with optional min_kn, count) or 'list_kn'")
    if s["list_kn"] is not None:
        values = np.asarray(s["list_kn"], dtype=float)
        if np.any(values <= 0):
            raise checker.fail("speeds.list_kn", s["list_kn"], "speeds > 0 kn")
        return np.sort(values)[::-1] * KNOT
    if s["min_kn"] is not None and s["min_kn"] > s["service_kn"]:
        raise checker.fail("speeds.min_kn", s["min_kn"], f"a speed <= service_kn ({s['service_kn']})")
    return speed_set(s["service_kn"], minimum_kn=s["min_kn"], n=s["count"])


def load_route(path) -> RouteFile:
    """Check a route file completely and build its objects (errors name the file, key and value)."""
    from ..analysis import load_analysis

    path = Path(path).resolve()
    checker = Checker(path)
    doc = checker.table(read_toml(path), FILE)
    analysis = load_analysis(doc["analysis"])
    if analysis.criteria is None:
        raise checker.fail("analysis", str(doc["analysis"]), "an analysis file with a [criteria] table")
    r = doc["route"]
    for key in ("start", "end"):
        lat, _ = r[key]
        if abs(lat) > 90:
            raise checker.fail(f"route.{key}", r[key], "[lat_deg, lon_deg] with |lat_deg| <= 90")
    departure = _time(checker, r["departure"], "route.departure")
    graph = doc["graph"] or checker.table({}, GRAPH, "graph")
    if graph["stencil"] not in (8, 16, 32, 48):
        raise checker.fail("graph.stencil", graph["stencil"], "8, 16, 32 or 48 directions")
    waits = doc["waits"] or checker.table({}, WAITS, "waits")
    output = doc["output"] or checker.table({}, OUTPUT, "output")
    forecast = _forecast(checker, doc["forecast"])
    max_site = doc["forecast"]["max_site_distance_nm"] * NAUTICAL_MILE
    try:  # before any motions are solved: the start, end and departure inside the forecast
        check_coverage(forecast, {"route.start": r["start"], "route.end": r["end"]}, departure,
                       max_site_distance=max_site)
    except SeakeepError as exc:
        raise AnalysisFileError(f"{path}: {exc}") from None
    if graph["land"]:
        from ._land import LandMask

        for key in ("start", "end"):
            if bool(LandMask().is_land(np.array([r[key][0]]), np.array([r[key][1]]))[0]):
                raise checker.fail(f"route.{key}", r[key], "a position at sea (it is on land by global-land-mask)")
    return RouteFile(file=path, title=doc["title"], name=r["name"], analysis=analysis,
                     start=tuple(float(v) for v in r["start"]), end=tuple(float(v) for v in r["end"]),
                     departure=departure, speeds=_speeds(checker, doc["speeds"]),
                     forecast=forecast, graph=graph, max_site_distance=max_site, max_wait=waits["max_h"] * 3600.0,
                     wait_step=waits["step_h"] * 3600.0, safety_margin=float(doc["safety_margin"]), imo=doc["imo"],
                     output=output)
