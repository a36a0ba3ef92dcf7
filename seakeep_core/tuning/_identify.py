"""One-parameter identification (seed 002 Tables 5–8): for each candidate parameter and each measurement, the
values in a range that reproduce the measurement, and whether they agree as the parameter's category demands.

Roots are bracketed by scanning ``n_scan`` equally spaced values of the range (every measurement predicted at
once per value, batched) and refined by Brent's method on every bracket where the residual
(model − measured) changes sign; several brackets give several roots, none gives "no solution in range".

Every solve of one identification — the scanned values of every parameter and Brent's iterations — uses ONE
frequency grid per loading condition, planned from the refined grids of the scanned models (:mod:`._grid`): the
residual is then a smooth function of the value, not one that jitters as the refined grid moves with it. The
scanned values of a :attr:`~seakeep_core.tuning.Parameter.stackable` parameter are solved in one stacked solve
(:mod:`._stack`) when no executor is given.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping, Sequence

import numpy as np
import xarray as xr
from scipy.optimize import brentq

from ..errors import InputError
from ._grid import common_grid, with_grid
from ._identification import Identification, verdicts
from ._model import TuningModel
from ._parameters import parameter
from ._predict import check_measurements, predict
from ._stack import predict_many

Progress = Callable[[str, int, int], None]


def _models(model, measurements) -> dict:
    models = {"": model} if isinstance(model, TuningModel) else dict(model or {})
    if not models or not all(isinstance(m, TuningModel) for m in models.values()):
        raise InputError("identify needs a TuningModel or a {condition: TuningModel} dict")
    for i, m in enumerate(measurements):
        if m.condition not in models:
            raise InputError(f"measurement {i} ({m.name}) is in loading condition {m.condition!r}, which the models "
                             f"do not define ({', '.join(map(repr, models))})")
    return models


def _range(name, bounds) -> tuple[float, float]:
    try:
        low, high = (float(b) for b in bounds)
    except (TypeError, ValueError):
        raise InputError(f"identify: parameters[{name!r}] must be (low, high) [SI], got {bounds!r}") from None
    if not (np.isfinite(low) and np.isfinite(high) and low < high):
        raise InputError(f"identify: parameters[{name!r}] must be finite (low, high) with low < high, got {bounds!r}")
    return low, high


def _predictor(models, measurements, name):
    """``f(value, indices)`` → the model values of those measurements with the parameter at ``value``."""
    p = parameter(name)

    def f(value, indices):
        out = np.empty(len(indices))
        for condition, model in models.items():
            picked = [k for k, i in enumerate(indices) if measurements[i].condition == condition]
            if picked:
                out[picked] = predict(p.apply(model, value), [measurements[indices[k]] for k in picked])
        return out

    return f


def _scan_stacked(models, measurements, p, grid, report, label):
    """The scanned values of a stackable parameter: one stacked solve per loading condition (K × n)."""
    out = np.empty((len(grid), len(measurements)))
    for condition, model in models.items():
        picked = [i for i, m in enumerate(measurements) if m.condition == condition]
        if picked:
            out[:, picked] = predict_many([p.apply(model, v) for v in grid], [measurements[i] for i in picked])
    report(label, len(grid), len(grid))
    return out


def _fixed_grids(models, measurements, scanned):
    """Each condition's model on one frequency grid planned from its scanned models (:mod:`._grid`)."""
    out = {}
    for condition, model in models.items():
        speeds = sorted({m.speed for m in measurements if m.condition == condition}) or [0.0]
        out[condition] = with_grid(model, common_grid([model, *scanned[condition]], speeds))
    return out


def _scan(f, grid, n, executor, report, label):
    everyone = list(range(n))
    if executor is None:
        rows = []
        for k, v in enumerate(grid):
            rows.append(f(v, everyone))
            report(label, k + 1, len(grid))
    else:
        futures = [executor.submit(f, v, everyone) for v in grid]
        rows = []
        for k, fut in enumerate(futures):
            rows.append(fut.result())
            report(label, k + 1, len(grid))
    return np.array(rows)


def bracketed_roots(evaluate, grid, scanned, target: float, xtol: float, rtol: float) -> list[float]:
    """Every root of ``evaluate(v) = target`` bracketed by the values ``scanned`` = evaluate(grid) (Brent)."""
    r = np.asarray(scanned, dtype=float) - target
    out = []
    for k in range(len(grid) - 1):
        if r[k] == 0:
            out.append(float(grid[k]))
        elif r[k] * r[k + 1] < 0:
            out.append(float(brentq(lambda v: evaluate(v) - target, grid[k], grid[k + 1], xtol=xtol, rtol=rtol)))
    if r[-1] == 0:
        out.append(float(grid[-1]))
    return out


def identify(model, measurements: Sequence, parameters: Mapping[str, tuple[float, float]], *, n_scan: int = 21,
             xtol: float | None = None, rtol: float = 1e-12, tolerance: float = 1e-3, executor=None,
             progress: Progress | None = None) -> Identification:
    """For each parameter, the values in its range reproducing each measurement, and their consistency.

    Parameters
    ----------
    model : TuningModel or dict of str → TuningModel
        The base model, or one per loading condition (keys = ``Measurement.condition``).
    measurements : sequence of Measurement
        Measured statistics (several sea states, responses, locations).
    parameters : dict of str → (low, high)
        Candidate parameters (:data:`PARAMETERS`) and the range [SI] searched for each, one at a time (the
        others stay at the base).
    n_scan : int
        Values scanned per range to bracket roots (≥ 2; default 21): roots closer than a scan step may be
        missed in pairs.
    xtol, rtol : float
        Brent's absolute (default 1e-10 × range) and relative tolerances on the parameter value.
    tolerance : float
        Identified values agree when their spread is at most ``tolerance`` × (high − low) (default 1e-3).
    executor : concurrent.futures.Executor, optional
        Runs the scanned values in parallel (results do not depend on it).
    progress : callable, optional
        ``progress("identify <name>", done, total)`` per scanned value.

    Returns
    -------
    Identification
        Per parameter and measurement the roots (``roots``, NaN-padded along ``root``), their number and
        status (``"unique"``, ``"multiple roots"``, ``"no solution in range"``), the chosen values that agree
        best, their spread, and a verdict respecting the parameter's category (see :func:`verdicts`).

    Raises
    ------
    InputError
        Empty or invalid measurements, unknown responses or parameters, a range with a value the model
        cannot take (GMT ≤ 0, radius ≤ 0, … — naming it), or n_scan < 2.
    """
    if isinstance(model, Mapping) and not model:
        raise InputError("identify needs a TuningModel or a non-empty {condition: TuningModel} dict")
    measurements = check_measurements(next(iter(model.values())) if isinstance(model, Mapping) else model,
                                      measurements)
    models = _models(model, measurements)
    for m in measurements:
        models[m.condition].response(m.response)
    if not parameters:
        raise InputError("identify needs parameters={name: (low, high)}")
    if int(n_scan) < 2:
        raise InputError(f"n_scan must be >= 2, got {n_scan!r}")
    target = np.array([m.value for m in measurements])
    report = progress or (lambda *a: None)
    names, ranges, per_parameter, scans = [], [], [], {c: [] for c in models}
    for name, bounds in parameters.items():
        p = parameter(name)
        low, high = _range(name, bounds)
        for condition, condition_model in models.items():
            # every scanned value valid, before any solve
            scans[condition] += [p.apply(condition_model, v) for v in np.linspace(low, high, int(n_scan))]
    models = _fixed_grids(models, measurements, scans)
    for name, bounds in parameters.items():
        p = parameter(name)
        low, high = _range(name, bounds)
        grid = np.linspace(low, high, int(n_scan))
        f = _predictor(models, measurements, name)
        label = f"identify {name}"
        if p.stackable and executor is None and all(m.solve_options.get("omegas") is not None
                                                    for m in models.values()):
            scanned = _scan_stacked(models, measurements, p, grid, report, label)
        else:
            scanned = _scan(f, grid, len(measurements), executor, report, label)
        step = xtol if xtol is not None else 1e-10 * (high - low)
        per_parameter.append([bracketed_roots(lambda v, i=i, f=f: f(v, [i])[0], grid, scanned[:, i], target[i],
                                              step, rtol) for i in range(len(measurements))])
        names.append(p.name)
        ranges.append((low, high))
    return _assemble(names, ranges, per_parameter, measurements, tolerance)


def _choose(roots: list[list[float]]) -> tuple[list[float], float]:
    """One root per measurement minimising the spread (max − min); exhaustive for ≤ 10⁴ combinations."""
    sizes = [len(r) for r in roots]
    if np.prod(sizes, dtype=float) <= 1e4:
        best = min(itertools.product(*roots), key=lambda c: max(c) - min(c))
        return list(best), max(best) - min(best)
    centre = np.median([v for r in roots for v in r])
    chosen = [min(r, key=lambda v: abs(v - centre)) for r in roots]
    return chosen, max(chosen) - min(chosen)


def _assemble(names, ranges, per_parameter, measurements, tolerance) -> Identification:
    n_meas = len(measurements)
    n_root = max([1] + [len(r) for rows in per_parameter for r in rows])
    roots = np.full((len(names), n_meas, n_root), np.nan)
    count = np.zeros((len(names), n_meas), dtype=int)
    for a, rows in enumerate(per_parameter):
        for i, r in enumerate(rows):
            roots[a, i, :len(r)] = r
            count[a, i] = len(r)
    status = np.where(count == 0, "no solution in range", np.where(count == 1, "unique", "multiple roots"))
    units = [parameter(n).units for n in names]
    table = xr.Dataset(
        {"roots": (("parameter", "measurement", "root"), roots,
                   {"units": units[0] if len(set(units)) == 1 else "see parameter_units",
                    "long_name": "parameter values reproducing the measurement (NaN-padded)"}),
         "n_roots": (("parameter", "measurement"), count, {"units": "1", "long_name": "number of roots in range"}),
         "status": (("parameter", "measurement"), status.astype(object))},
        coords={"parameter": names, "measurement": [m.name for m in measurements], "root": np.arange(n_root),
                "parameter_units": ("parameter", units),
                "category": ("parameter", [parameter(n).category for n in names]),
                "low": ("parameter", [r[0] for r in ranges]), "high": ("parameter", [r[1] for r in ranges])})
    return verdicts(table, per_parameter, measurements, tolerance, _choose)
