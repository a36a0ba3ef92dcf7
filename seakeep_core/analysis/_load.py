"""Read, validate and assemble an analysis file into ready-to-run objects (no computation)."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

import attrs
import numpy as np

from .._suggest import did_you_mean
from ..conventions import knots_to_ms
from ..errors import AnalysisFileError, SeakeepError
from ..factories import parameter_names
from ..registry import Registry, default_registry
from ._checks import enforce as enforce_checks
from ._checks import physical_checks
from ._fields import Checker
from ._longterm import check_longterm_table
from ._schema import ANALYSIS
from ._skpfit import build_skpfit, check_speeds


@attrs.frozen(eq=False)
class Analysis:
    """A validated analysis: every component built, the hydro database opened, nothing computed."""

    file: Path
    title: str
    vessel_name: str
    hydrodb: Any
    loading: Any
    damping: tuple
    speeds: np.ndarray
    headings: np.ndarray | None
    omegas: np.ndarray | None
    speed_method: str
    linearise_in: str | None
    roll_amplitude: float | None
    responses: tuple
    sea_states: dict
    ship_headings: np.ndarray
    duration: float
    criteria: Any
    operability: dict | None
    output: dict
    checks: Any = None  # PhysicalChecks for solve_motions (those the [checks] table allows are off)
    refine: bool = True
    polar: dict | None = None
    #: keyword arguments of solve_motions for restraints (restrained, external_stiffness/damping/point)
    restraints: dict = attrs.field(factory=dict)
    #: the validated [longterm] table (with its ScatterDiagram), or None
    longterm: dict | None = None
    #: responses from [[skpfit]] tables (SkpResponse), also in ``responses``
    skpfits: tuple = ()
    #: [statistics] response_coverage: statistics in sea states warn when less of a response's variance is held
    response_coverage: float = 0.999


def edge_units(params: dict) -> dict:
    """Convert ``*_deg`` → rad and ``*_kn`` → m/s in component parameters (names lose the suffix)."""
    out = {}
    for key, value in params.items():
        if key.endswith("_deg"):
            out[key[:-4]] = np.deg2rad(value).tolist() if isinstance(value, list) else float(np.deg2rad(value))
        elif key.endswith("_kn"):
            out[key[:-3]] = knots_to_ms(value).tolist() if isinstance(value, list) else float(knots_to_ms(value))
        else:
            out[key] = value
    return out


def build_component(checker: Checker, kind: str, name_key: str, table: Any, path: str,
                    registry: Registry, *, extra: dict | None = None):
    """Instantiate the registered component named by ``table[name_key]`` with the other keys."""
    if not isinstance(table, dict):
        raise checker.fail(path, table, "a table")
    params = dict(table)
    name = params.pop(name_key, None)
    if not isinstance(name, str):
        raise AnalysisFileError(f"{checker.file}: key '{path}.{name_key}' is missing or not a string; expected the "
                                f"name of a registered {kind} (see `seakeep plugins`)")
    available = sorted(e.name for e in registry.list(kind))
    if name not in available:
        raise AnalysisFileError(f"{checker.file}: key '{path}.{name_key}': no {kind} named {name!r}"
                                f"{did_you_mean(name, available)}; available: {', '.join(available) or 'none'}")
    cls = registry.get(kind, name)
    params = {**edge_units(params), **(extra or {})}
    fields = parameter_names(cls)
    if fields is not None:
        for key in params:
            if key not in fields:
                raise AnalysisFileError(f"{checker.file}: unknown key '{path}.{key}' for {kind} {name!r}"
                                        f"{did_you_mean(key, fields)}; its parameters: {', '.join(sorted(fields))}")
    try:
        return cls(**params)
    except SeakeepError as exc:
        raise AnalysisFileError(f"{checker.file}: [{path}] ({kind} {name!r}): {exc}") from None
    except (TypeError, ValueError) as exc:
        raise AnalysisFileError(f"{checker.file}: [{path}] ({kind} {name!r}): {exc}") from None


def read_toml(path: Path) -> dict:
    """Parse a TOML file; syntax errors and empty files become AnalysisFileError."""
    if not path.is_file():
        raise AnalysisFileError(f"analysis file {str(path)!r} does not exist")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise AnalysisFileError(f"{path}: not a UTF-8 text file ({exc})") from None
    if not text.strip():
        raise AnalysisFileError(f"{path}: the analysis file is empty; expected at least [vessel] and [loading]")
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise AnalysisFileError(f"{path}: TOML syntax error: {exc}") from None


def load_analysis(path, *, registry: Registry | None = None) -> Analysis:
    """Validate an analysis file completely and build its objects.

    Raises
    ------
    AnalysisFileError
        Naming the file, the key path, the value and what was expected.
    """
    from ..hydrodb import open_hydrodb
    from ..motions import LoadingCondition

    path = Path(path).resolve()
    registry = registry or default_registry()
    checker = Checker(path)
    doc = checker.table(read_toml(path), ANALYSIS)
    vessel, loading_t = doc["vessel"], doc["loading"]
    motions = doc["motions"] or checker.table({}, ANALYSIS["motions"].schema, "motions")

    try:
        loading = LoadingCondition(**{k: v for k, v in loading_t.items() if v is not None})
    except SeakeepError as exc:
        raise AnalysisFileError(f"{path}: [loading]: {exc}") from None

    damping = tuple(build_component(checker, "damping", "model", t, f"damping[{i}]", registry)
                    for i, t in enumerate(_tables(checker, doc["damping"], "damping")))
    responses = tuple(build_component(checker, "response", "kind", t, f"response[{i}]", registry)
                      for i, t in enumerate(_tables(checker, doc["response"], "response")))
    speeds = _speeds(checker, motions)
    skpfits = tuple(build_skpfit(checker, t, f"skpfit[{i}]") for i, t in enumerate(doc["skpfit"] or []))
    for i, fit in enumerate(skpfits):
        check_speeds(checker, fit, speeds, f"skpfit[{i}]")
    responses = responses + skpfits
    labels = [r.key for r in responses]
    if len(set(labels)) != len(labels):
        dup = next(lab for lab in labels if labels.count(lab) > 1)
        raise AnalysisFileError(f"{path}: two [[response]]/[[skpfit]] tables have the label {dup!r}; labels must "
                                "be unique")
    restraints = _restraints(checker, motions)
    headings = None if motions["headings_deg"] is None else np.deg2rad(np.asarray(motions["headings_deg"], float))
    omegas = None
    if motions["omega"] is not None:
        o = motions["omega"]
        if not o["max"] > o["min"]:
            raise checker.fail("motions.omega.max", o["max"], f"a frequency > motions.omega.min = {o['min']}")
        omegas = np.linspace(o["min"], o["max"], o["n"])

    sea_states = {}
    for i, table in enumerate(doc["sea_state"] or []):
        sea_states[table["name"]] = _sea_state(checker, table, f"sea_state[{i}]", registry)
    if motions["linearise_in"] is not None and motions["linearise_in"] not in sea_states:
        raise checker.fail("motions.linearise_in", motions["linearise_in"],
                           f"the name of a [[sea_state]]{did_you_mean(motions['linearise_in'], sea_states)}")
    if any(d.amplitude_dependent for d in damping) and motions["linearise_in"] is None \
            and motions["roll_amplitude_deg"] is None:
        raise AnalysisFileError(f"{path}: amplitude-dependent damping ({', '.join(d.name for d in damping)}) needs "
                                "'motions.linearise_in' (a [[sea_state]] name) or 'motions.roll_amplitude_deg'")

    stats = doc["statistics"] or checker.table({}, ANALYSIS["statistics"].schema, "statistics")
    ship_headings = np.deg2rad(np.asarray(stats["ship_heading_deg"] or np.arange(0.0, 360.0, 15.0), float))
    criteria = _criteria(checker, doc["criteria"], registry)
    if criteria is not None:
        _check_criteria_responses(checker, criteria, responses)
    output = doc["output"] or checker.table({}, ANALYSIS["output"].schema, "output")
    from ..decision._analysis import check_polar_table

    polar = check_polar_table(path, doc["polar"], sea_states, criteria)
    longterm = check_longterm_table(checker, doc["longterm"], responses, ship_headings, speeds, doc["operability"])

    try:
        hydrodb = open_hydrodb(vessel["hydrodb"], vessel["engine"], registry=registry, **vessel["engine_options"])
    except SeakeepError as exc:
        raise AnalysisFileError(f"{path}: key 'vessel.hydrodb': {exc}") from None
    try:
        loading.metacentric_heights(hydrodb)
    except SeakeepError as exc:
        raise AnalysisFileError(f"{path}: [loading]: {exc}") from None
    checks = physical_checks(checker, doc["checks"] or checker.table({}, ANALYSIS["checks"].schema, "checks"))
    enforce_checks(checker, checks, loading, {**loading_t, "speeds": motions["speeds_kn"] or motions["speeds"]},
                   hydrodb, held=restraints.get("restrained", ()), speeds=speeds,
                   speeds_key="motions.speeds" if motions["speeds"] is not None else "motions.speeds_kn")
    return Analysis(file=path, title=doc["title"], vessel_name=vessel["name"], hydrodb=hydrodb, loading=loading,
                    damping=damping, speeds=speeds, headings=headings, omegas=omegas,
                    speed_method=motions["speed_method"], linearise_in=motions["linearise_in"],
                    roll_amplitude=None if motions["roll_amplitude_deg"] is None
                    else float(np.deg2rad(motions["roll_amplitude_deg"])),
                    responses=responses, sea_states=sea_states, ship_headings=ship_headings,
                    duration=float(stats["duration_s"]), criteria=criteria, operability=doc["operability"],
                    output=output, checks=checks, refine=bool(motions["refine"]), polar=polar,
                    restraints=restraints, longterm=longterm, skpfits=skpfits,
                    response_coverage=float(stats["response_coverage"]))


def _tables(checker: Checker, value, key: str) -> list:
    if value is None:
        return []
    if isinstance(value, dict):
        return [value]
    if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
        raise checker.fail(key, value, f"one or more [[{key}]] tables")
    return value


def _restraints(checker: Checker, motions: dict) -> dict:
    """``restrained``, ``external_stiffness``/``external_damping`` (6×6 or per-DOF tables) and ``external_point``."""
    from ..conventions import DOFS
    from ..motions._restraints import make_restraints

    held = motions["restrained"] or []
    for i, name in enumerate(held):
        if name not in DOFS:
            raise checker.fail(f"motions.restrained[{i}]", name, f"a degree of freedom ({', '.join(DOFS)})"
                               f"{did_you_mean(name, DOFS)}")
    out = {}
    if held:
        out["restrained"] = tuple(held)
    for key in ("external_stiffness", "external_damping"):
        if motions[key] is not None:
            out[key] = _matrix(checker, motions[key], f"motions.{key}")
    if motions["external_point"] is not None:
        if "external_stiffness" not in out and "external_damping" not in out:
            raise AnalysisFileError(f"{checker.file}: 'motions.external_point' is given without "
                                    "'motions.external_stiffness' or 'motions.external_damping'")
        out["external_point"] = tuple(float(v) for v in motions["external_point"])
    try:
        make_restraints(**out, reference_point=np.zeros(3))
    except SeakeepError as exc:
        raise AnalysisFileError(f"{checker.file}: [motions]: {exc}") from None
    return out


def _matrix(checker: Checker, value, key: str) -> np.ndarray:
    """A 6×6 SI matrix from a list of 6 rows or a table of diagonal terms by DOF name."""
    from ..conventions import DOFS

    if isinstance(value, dict):
        m = np.zeros((6, 6))
        for name, v in value.items():
            if name not in DOFS:
                raise AnalysisFileError(f"{checker.file}: unknown key '{key}.{name}'{did_you_mean(name, DOFS)}; "
                                        f"expected degrees of freedom: {', '.join(DOFS)}")
            m[DOFS.index(name), DOFS.index(name)] = _finite(checker, v, f"{key}.{name}")
        return m
    if not (isinstance(value, list) and len(value) == 6 and all(isinstance(r, list) and len(r) == 6 for r in value)):
        raise checker.fail(key, value, "a 6×6 matrix (6 rows of 6 numbers, SI, DOFs surge … yaw) or a table of "
                                       "diagonal terms such as { surge = 1e5, roll = 2e8 }")
    return np.array([[_finite(checker, v, f"{key}[{i}][{j}]") for j, v in enumerate(row)]
                     for i, row in enumerate(value)])


def _finite(checker: Checker, value, key: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not np.isfinite(value):
        raise checker.fail(key, value, "a finite number (SI)")
    return float(value)


def _speeds(checker: Checker, motions: dict) -> np.ndarray:
    if motions["speeds_kn"] is not None and motions["speeds"] is not None:
        raise AnalysisFileError(f"{checker.file}: give either 'motions.speeds_kn' or 'motions.speeds', not both")
    if motions["speeds_kn"] is not None:
        key, speeds = "motions.speeds_kn", knots_to_ms(motions["speeds_kn"])
    elif motions["speeds"] is not None:
        key, speeds = "motions.speeds", np.asarray(motions["speeds"], float)
    else:
        return np.array([0.0])
    if np.any(speeds < 0):
        raise checker.fail(key, motions[key.split(".")[1]], "speeds >= 0")
    if np.any(np.diff(speeds) <= 0):
        raise checker.fail(key, motions[key.split(".")[1]], "strictly increasing speeds")
    return speeds


def _sea_state(checker: Checker, table: dict, path: str, registry: Registry):
    from ..waves import SeaState

    components = []
    for j, comp in enumerate(table["component"]):
        cpath = f"{path}.component[{j}]"
        spectrum = build_component(checker, "spectrum", "name", {"name": comp["name"], **comp["parameters"]},
                                   f"{cpath}.parameters", registry)
        spreading = None
        if comp["spreading"] is not None:
            spreading = build_component(checker, "spreading", "name", comp["spreading"], f"{cpath}.spreading",
                                        registry)
        components.append((spectrum, float(np.deg2rad(np.mod(comp["direction_deg"], 360.0))), spreading))
    try:
        return SeaState.from_components(components)
    except SeakeepError as exc:
        raise AnalysisFileError(f"{checker.file}: [{path}]: {exc}") from None


def _criteria(checker: Checker, table: dict | None, registry: Registry):
    if table is None:
        return None
    from ..criteria import load_pack

    if (table["pack"] is None) == (table["file"] is None):
        raise AnalysisFileError(f"{checker.file}: [criteria] needs exactly one of 'pack' (a registered pack name) or "
                                "'file' (a pack TOML file)")
    try:
        if table["file"] is not None:
            pack = load_pack(table["file"], registry=registry)
        else:
            available = sorted(e.name for e in registry.list("criteria_pack"))
            if table["pack"] not in available:
                raise checker.fail("criteria.pack", table["pack"], f"a registered criteria pack"
                                   f"{did_you_mean(table['pack'], available)} ({', '.join(available) or 'none'})")
            pack = registry.get("criteria_pack", table["pack"])
        return pack.configure(**table["options"]) if table["options"] else pack
    except AnalysisFileError:
        raise
    except SeakeepError as exc:
        raise AnalysisFileError(f"{checker.file}: [criteria]: {exc}") from None


def _check_criteria_responses(checker: Checker, pack, responses) -> None:
    """Every criterion must name a defined response label, in compatible units."""
    from ..criteria._limiting import _check_units

    by_label = {r.key: r for r in responses}
    for crit in pack.criteria:
        if crit.response not in by_label:
            raise AnalysisFileError(
                f"{checker.file}: criteria pack {pack.name!r}: criterion {crit.key!r} refers to response "
                f"{crit.response!r}, which no [[response]] table defines{did_you_mean(crit.response, by_label)}; "
                f"defined labels: {', '.join(sorted(by_label)) or 'none'}")
        try:
            _check_units(crit, by_label[crit.response].units)
        except SeakeepError as exc:
            raise AnalysisFileError(f"{checker.file}: [criteria]: {exc}") from None
