"""The tune TOML file of ``seakeep tune`` (docs/tuning.md): a vessel analysis, measurements, parameters, a mode.

Every error names the file, the key (or CSV row and column), the value and what was expected; unknown keys
get a did-you-mean suggestion (the analysis file's validator, :mod:`seakeep_core.analysis._fields`).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import attrs

from ..analysis._fields import Checker
from ..analysis._fields import Field as F
from ..analysis._load import _sea_state, _tables, build_component, read_toml
from ..analysis._schema import SEA_STATE
from ..errors import AnalysisFileError, SeakeepError

POSITIVE = {"exclusive_minimum": 0.0}
MODES = ("estimate", "identify", "sweep")
MEASUREMENT = {
    "name": F("string", help="label in the reports (default: response and sea state)"),
    "response": F("string", required=True, help="a response label of the analysis or this file, or a DOF name"),
    "sea_state": F("string", required=True, help="name of a [[sea_state]] of the analysis or of this file"),
    "ship_heading_deg": F("number", default=0.0),
    "speed_kn": F("number", default=0.0, minimum=0.0),
    "statistic": F("string", default="p90_max", help="see docs/tuning.md"),
    "value": F("number", required=True, minimum=0.0, help="the measured statistic, SI units of the response"),
    "std": F("number", **POSITIVE, help="its standard deviation (default: the record's sampling noise)"),
    "duration_s": F("number", default=10800.0, **POSITIVE, help="record length in s"),
    "condition": F("string", default="", help="loading condition label (identify)"),
}
PARAMETER = {
    "name": F("string", required=True, help="a tuning parameter, e.g. 'gmt' (docs/tuning.md)"),
    "mean": F("number", help="estimate: prior mean (median for a log-normal prior), SI"),
    "std": F("number", **POSITIVE, help="estimate: prior std (of ln value for a log-normal prior)"),
    "kind": F("string", choices=("normal", "lognormal"), help="estimate: prior kind (default by parameter)"),
    "range": F("numbers", length=2, help="identify: [low, high] searched, SI"),
    "values": F("numbers", help="sweep: values, SI"),
}
ESTIMATE = {
    "method": F("string", default="lm", choices=("lm", "gn")),
    "mcmc": F("bool", default=False, help="check the Laplace posterior with emcee"),
    "mcmc_steps": F("integer", default=3000, minimum=30),
    "max_iterations": F("integer", default=100, minimum=1),
}
IDENTIFY = {
    "n_scan": F("integer", default=21, minimum=2),
    "tolerance": F("number", default=1e-3, **POSITIVE, help="agreement, fraction of each range"),
}
SWEEP = {
    "sea_states": F("strings", help="sea-state names (default: those of the measurements, else all)"),
    "responses": F("strings", help="response labels (default: the measurements', else all)"),
    "ship_heading_deg": F("numbers", help="ship headings (default 0–345° by 15°)"),
    "speed_kn": F("number", default=0.0, minimum=0.0),
    "statistic": F("string", default="p90_max"),
    "duration_s": F("number", default=10800.0, **POSITIVE),
}
TUNE = {
    "schema_version": F("integer", default=1, minimum=1, maximum=1),
    "title": F("string", default="seakeep tuning"),
    "analysis": F("path", required=True, help="the vessel's analysis TOML (vessel, loading, damping, responses)"),
    "mode": F("string", default="estimate", choices=MODES),
    "refine": F("bool", help="solve on the refined frequency grid (default: the analysis')"),
    "response": F("any", help="[[response]] tables added to the analysis' responses (kind = name, label, …)"),
    "sea_state": F("tables", schema=SEA_STATE, help="[[sea_state]] tables added to the analysis'"),
    "measurements": F("path", help="CSV file of measurements (columns as [[measurement]] keys)"),
    "measurement": F("tables", schema=MEASUREMENT, help="[[measurement]] tables"),
    "parameter": F("tables", required=True, schema=PARAMETER, help="[[parameter]] tables"),
    "estimate": F("table", schema=ESTIMATE),
    "identify": F("table", schema=IDENTIFY),
    "sweep": F("table", schema=SWEEP),
}


@attrs.frozen
class TuneFile:
    """A checked tune file: the objects to run."""

    file: Path
    title: str
    mode: str
    model: object
    sea_states: dict
    measurements: list
    parameters: list
    options: dict


def _read_csv(checker: Checker, path: Path) -> list[dict]:
    """Rows of a measurements CSV as [[measurement]] tables (numbers parsed; empty cells omitted)."""
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            reader = csv.DictReader(fh)
            rows = list(reader)
            header = reader.fieldnames or []
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise AnalysisFileError(f"{checker.file}: key 'measurements': cannot read {path}: {exc}") from None
    unknown = [h for h in header if h not in MEASUREMENT]
    if unknown:
        from .._suggest import did_you_mean

        raise AnalysisFileError(f"{path}: unknown column {unknown[0]!r}{did_you_mean(unknown[0], MEASUREMENT)}; "
                                f"allowed: {', '.join(MEASUREMENT)}")
    out = []
    for i, row in enumerate(rows):
        table = {}
        for key, text in row.items():
            text = (text or "").strip()
            if not text:
                continue
            if MEASUREMENT[key].kind == "number":
                try:
                    number = float(text)
                except ValueError:
                    raise AnalysisFileError(f"{path}: row {i + 2}, column '{key}': got {text!r}; expected a "
                                            "number") from None
                if not math.isfinite(number):
                    raise AnalysisFileError(f"{path}: row {i + 2}, column '{key}': got {text!r}; expected a "
                                            "finite number")
                table[key] = number
            else:
                table[key] = text
        out.append(table)
    if not out:
        raise AnalysisFileError(f"{path}: the measurements file holds no rows")
    return out


def _measurements(checker: Checker, doc: dict, sea_states: dict) -> list:
    from .._suggest import did_you_mean
    from ._measurement import Measurement

    if doc["measurements"] is not None and doc["measurement"] is not None:
        raise checker.fail("measurements", str(doc["measurements"]), "either a CSV file or [[measurement]] tables")
    if doc["measurements"] is not None:
        tables = [checker.table(t, MEASUREMENT, f"measurements row {i + 2}")
                  for i, t in enumerate(_read_csv(checker, doc["measurements"]))]
    else:
        tables = doc["measurement"] or []
    out = []
    for i, t in enumerate(tables):
        where = f"measurement[{i}]"
        if t["sea_state"] not in sea_states:
            raise checker.fail(f"{where}.sea_state", t["sea_state"], "the name of a [[sea_state]]"
                               f"{did_you_mean(t['sea_state'], sea_states)}; defined: {', '.join(sea_states)}")
        try:
            out.append(Measurement(t["response"], sea_states[t["sea_state"]], value=t["value"], std=t["std"],
                                   ship_heading_deg=t["ship_heading_deg"], speed_kn=t["speed_kn"],
                                   statistic=t["statistic"], duration=t["duration_s"], condition=t["condition"],
                                   name=t["name"] or f"{t['response']} in {t['sea_state']}"))
        except SeakeepError as exc:
            raise AnalysisFileError(f"{checker.file}: [{where}]: {exc}") from None
    return out


def _parameters(checker: Checker, mode: str, tables: list) -> list:
    from ._estimate import Prior
    from ._parameters import parameter

    need = {"estimate": ("mean", "std"), "identify": ("range",), "sweep": ("values",)}[mode]
    out, seen = [], set()
    for i, t in enumerate(tables):
        where = f"parameter[{i}]"
        try:
            parameter(t["name"])
        except SeakeepError as exc:
            raise AnalysisFileError(f"{checker.file}: key '{where}.name': {exc}") from None
        if t["name"] in seen:
            raise checker.fail(f"{where}.name", t["name"], "each parameter once")
        seen.add(t["name"])
        for key in need:
            if t[key] is None:
                raise AnalysisFileError(f"{checker.file}: [{where}] ({t['name']}): mode '{mode}' needs key "
                                        f"'{key}' ({PARAMETER[key].help})")
        if mode == "estimate":
            try:
                kind = {} if t["kind"] is None else {"kind": t["kind"]}
                out.append(Prior(t["name"], float(t["mean"]), float(t["std"]), **kind))
            except SeakeepError as exc:
                raise AnalysisFileError(f"{checker.file}: [{where}]: {exc}") from None
        elif mode == "identify":
            low, high = (float(v) for v in t["range"])
            if not high > low:
                raise checker.fail(f"{where}.range", t["range"], "[low, high] with high > low")
            out.append((t["name"], (low, high)))
        else:
            out.append((t["name"], [float(v) for v in t["values"]]))
    return out


def load_tune(path) -> TuneFile:
    """Check a tune file completely and build its objects (errors name the file, key and value)."""
    from ..analysis import load_analysis
    from ..registry import default_registry
    from ._model import TuningModel

    path = Path(path).resolve()
    checker = Checker(path)
    doc = checker.table(read_toml(path), TUNE)
    analysis = load_analysis(doc["analysis"])
    registry = default_registry()
    model = TuningModel.from_analysis(analysis)
    added = tuple(build_component(checker, "response", "kind", t, f"response[{i}]", registry)
                  for i, t in enumerate(_tables(checker, doc["response"], "response")))
    known = {r.key for r in model.responses}
    for r in added:
        if r.key in known:
            raise AnalysisFileError(f"{path}: [[response]] label {r.key!r} is already a response of the analysis")
        known.add(r.key)
    model = model.evolve(responses=(*model.responses, *added))
    if doc["refine"] is not None:
        model = model.evolve(solve_options={**model.solve_options, "refine": doc["refine"]})
    sea_states = dict(analysis.sea_states)
    for i, table in enumerate(doc["sea_state"] or []):
        if table["name"] in sea_states:
            raise checker.fail(f"sea_state[{i}].name", table["name"], "a name the analysis does not use")
        sea_states[table["name"]] = _sea_state(checker, table, f"sea_state[{i}]", registry)
    measurements = _measurements(checker, doc, sea_states)
    mode = doc["mode"]
    if mode != "sweep" and not measurements:
        raise AnalysisFileError(f"{path}: mode '{mode}' needs measurements: a 'measurements' CSV file or "
                                "[[measurement]] tables")
    for i, m in enumerate(measurements):
        try:
            model.response(m.response)
        except SeakeepError as exc:
            raise AnalysisFileError(f"{path}: [measurement[{i}]] ({m.name}): {exc}") from None
    parameters = _parameters(checker, mode, doc["parameter"])
    options = doc[mode] or checker.table({}, {"estimate": ESTIMATE, "identify": IDENTIFY, "sweep": SWEEP}[mode],
                                         mode)
    if mode == "sweep":
        for key, pool in (("sea_states", sea_states), ("responses", known)):
            for name in options[key] or []:
                if name not in pool:
                    raise checker.fail(f"sweep.{key}", name, f"one of {', '.join(sorted(pool))}")
    return TuneFile(file=path, title=doc["title"], mode=mode, model=model, sea_states=sea_states,
                    measurements=measurements, parameters=parameters, options=options)
