"""The voyage TOML file (docs/voyage.md): a vessel analysis, a route, a hindcast, departures, design rules."""

from __future__ import annotations

from pathlib import Path

import attrs
import numpy as np

from ..analysis._fields import Checker
from ..analysis._fields import Field as F
from ..analysis._load import read_toml
from ..errors import AnalysisFileError, SeakeepError

POSITIVE = {"exclusive_minimum": 0.0}
ROUTE = {
    "name": F("string", default="route"),
    "waypoints": F("any", required=True, help="[[lat_deg, lon_deg], …], at least two"),
    "speed_kn": F("any", required=True, help="speed through the water in knots, one or one per leg"),
}
SYNTHETIC = {
    "start": F("string", required=True, help="first time step, e.g. '2000-01-01'"),
    "end": F("string", required=True, help="end of the record (exclusive)"),
    "step_h": F("number", default=3.0, **POSITIVE),
    "lat_deg": F("numbers", required=True, length=3, help="[first, last, step] of the grid latitudes"),
    "lon_deg": F("numbers", required=True, length=3, help="[first, last, step] of the grid longitudes"),
    "seed": F("integer", default=0, minimum=0),
}
HINDCAST = {
    "file": F("path", help="ERA5 / CMEMS / WW3 netCDF file, relative to the voyage file"),
    "aliases": F("params", default={}, help="extra {file_name = canonical_name} entries"),
    "spectra": F("path", help="a 2-D spectral record instead (WW3 / ERA5 d2fd / … as read_spectra reads), "
                              "relative to the voyage file"),
    "spectra_format": F("string", help="the spectral record's format when it cannot be guessed (ww3, era5, …)"),
    "synthetic": F("table", schema=SYNTHETIC, help="generate a synthetic hindcast instead (tests, examples)"),
}
VOYAGES = {
    "first_departure": F("string", required=True),
    "last_departure": F("string", required=True),
    "interval_days": F("number", default=1.0, **POSITIVE),
    "step_h": F("number", default=3.0, **POSITIVE, help="sampling step along the track in hours"),
    "success_rate": F("number", default=0.9, exclusive_minimum=0.0, maximum=1.0),
}
DESIGN = {
    "return_period_years": F("number", **POSITIVE, help="design Hs exceeded once in this many years"),
    "exposure": F("string", choices=("voyage",), help="or: the most probable largest Hs of one voyage"),
    "factor": F("number", default=1.0, **POSITIVE, help="multiplier on the design MPE (guideline factors)"),
    "hs_bin_m": F("number", default=0.5, **POSITIVE, help="Hs class width of the route scatter diagram [m]"),
}
VOYAGE = {
    "schema_version": F("integer", default=1, minimum=1, maximum=1),
    "title": F("string", default="seakeep voyage"),
    "analysis": F("path", required=True, help="the vessel's analysis TOML (vessel, loading, damping, responses, "
                                              "criteria)"),
    "route": F("table", required=True, schema=ROUTE),
    "hindcast": F("table", required=True, schema=HINDCAST),
    "voyages": F("table", required=True, schema=VOYAGES),
    "design": F("table", schema=DESIGN),
}


@attrs.frozen
class VoyageFile:
    """A checked voyage file: the objects to run."""

    file: Path
    title: str
    analysis: object
    route: object
    hindcast: object
    departures: np.ndarray
    step: float
    success_rate: float
    design: dict


def _time(checker: Checker, value: str, key: str) -> np.datetime64:
    try:
        return np.datetime64(value, "s")
    except ValueError:
        raise checker.fail(key, value, "a date-time such as '2005-01-01' or '2005-01-01T06:00'") from None


def _hindcast(checker: Checker, table: dict):
    from ..metocean import canonicalise, open_metocean, synthetic_hindcast

    given = [k for k in ("file", "spectra", "synthetic") if table[k] is not None]
    if len(given) != 1:
        raise checker.fail("hindcast", sorted(k for k, v in table.items() if v not in (None, {})),
                           "exactly one of 'file', 'spectra' or [hindcast.synthetic]")
    if table["spectra"] is not None:
        from ..waves import read_spectra

        try:
            return read_spectra(table["spectra"], format=table["spectra_format"])
        except SeakeepError as exc:
            raise AnalysisFileError(f"{checker.file}: key 'hindcast.spectra': {exc}") from None
    if table["file"] is not None:
        try:
            return open_metocean(table["file"], aliases=table["aliases"] or None)
        except SeakeepError as exc:
            raise AnalysisFileError(f"{checker.file}: key 'hindcast.file': {exc}") from None
    s = table["synthetic"]
    start, end = _time(checker, s["start"], "hindcast.synthetic.start"), _time(checker, s["end"],
                                                                               "hindcast.synthetic.end")
    if not end > start:
        raise checker.fail("hindcast.synthetic.end", s["end"], "a time after hindcast.synthetic.start")
    grids = []
    for key in ("lat_deg", "lon_deg"):
        first, last, step = s[key]
        if not (step > 0 and last >= first):
            raise checker.fail(f"hindcast.synthetic.{key}", s[key], "[first, last, step] with last >= first, step > 0")
        grids.append(np.arange(first, last + step / 2, step))
    time = np.arange(start, end, np.timedelta64(round(s["step_h"] * 3600), "s"))
    return canonicalise(synthetic_hindcast(grids[0], grids[1], time, seed=s["seed"]), source="synthetic hindcast")


def load_voyage(path) -> VoyageFile:
    """Check a voyage file completely and build its objects (errors name the file, key and value)."""
    from ..analysis import load_analysis
    from ._route import Route

    path = Path(path).resolve()
    checker = Checker(path)
    doc = checker.table(read_toml(path), VOYAGE)
    analysis = load_analysis(doc["analysis"])
    if analysis.criteria is None:
        raise checker.fail("analysis", str(doc["analysis"]), "an analysis file with a [criteria] table")
    r = doc["route"]
    try:
        route = Route(r["waypoints"], speed_kn=r["speed_kn"], name=r["name"])
    except (SeakeepError, TypeError, ValueError) as exc:
        raise AnalysisFileError(f"{path}: [route]: {exc}") from None
    v = doc["voyages"]
    first = _time(checker, v["first_departure"], "voyages.first_departure")
    last = _time(checker, v["last_departure"], "voyages.last_departure")
    if last < first:
        raise checker.fail("voyages.last_departure", v["last_departure"], "a time at or after first_departure")
    interval = np.timedelta64(round(v["interval_days"] * 86400), "s")
    departures = np.arange(first, last + np.timedelta64(1, "s"), interval)
    design = doc["design"] or checker.table({}, DESIGN, "design")
    if design["return_period_years"] is not None and design["exposure"] is not None:
        raise checker.fail("design", "return_period_years and exposure", "one of the two")
    if design["return_period_years"] is None and design["exposure"] is None:
        design = {**design, "return_period_years": 10.0}
    return VoyageFile(file=path, title=doc["title"], analysis=analysis, route=route,
                      hindcast=_hindcast(checker, doc["hindcast"]), departures=departures,
                      step=float(v["step_h"]) * 3600.0, success_rate=float(v["success_rate"]), design=design)
