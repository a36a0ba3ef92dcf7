"""Parameter sweeps: the statistic over parameter values × sea states × responses × ship headings, with seed
002's sensitivity indicators Diff = max − min (eq. 13) and θ = dV/(dVar/Var₀) (eq. 14) and their rankings.

θ is a central finite difference at the base value Var₀ with the step h = ``relative_step``·|Var₀| (the
parameter's own ``step`` when Var₀ = 0): θ = Var₀ (V(Var₀ + h) − V(Var₀ − h)) / (2h), truncation error
O(h²) relative; where Var₀ − h is not a valid value (a damping of 0) the one-sided second-order difference
(−3V₀ + 4V(Var₀ + h) − V(Var₀ + 2h)) / (2h) is used. ``slope`` = dV/dVar is reported too (θ = 0 when Var₀ = 0).

Every model of a sweep (the base, every value, every finite-difference point) is solved on ONE frequency grid,
planned before any solve from the refined grids of the base and the values (:mod:`._grid`), so that the
statistic is a smooth function of the parameter and θ is not polluted by a grid that moves with the value. The
values and finite-difference points of a :attr:`~seakeep_core.tuning.Parameter.stackable` parameter (entering
only M or B) are solved in one stacked solve (:mod:`._stack`); the others one model at a time.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import numpy as np
import xarray as xr

from .._arguments import angle_argument, speed_argument
from ..conventions import DEFAULT_DURATION
from ..errors import InputError
from ._grid import common_grid, with_grid
from ._parameters import parameter
from ._predict import grid_statistics
from ._stack import grid_statistics_many
from ._statistic import STATISTICS, check_statistic

Progress = Callable[[str, int, int], None]


def _sea_states(sea_states) -> dict:
    from ..waves import SeaState

    if isinstance(sea_states, SeaState):
        sea_states = {"sea state": sea_states}
    elif not isinstance(sea_states, Mapping):
        sea_states = {str(i): s for i, s in enumerate(sea_states or ())}
    if not sea_states:
        raise InputError("sweep needs at least one sea state (a SeaState, a sequence or a {name: SeaState} dict)")
    for name, s in sea_states.items():
        if not isinstance(s, SeaState) or s.is_batched:
            raise InputError(f"sea state {name!r} must be a single (not batched) SeaState, got {type(s).__name__}")
    return dict(sea_states)


def _responses(model, responses, locations):
    """The model with the swept responses and their labels (``locations`` → heave velocity at each point)."""
    from ..factories import response

    added = []
    for label, point in dict(locations or {}).items():
        added.append(response("point_velocity", point=point, axis="z", label=str(label)))
    if added:
        model = model.evolve(responses=(*model.responses, *added))
    labels = list(responses) if responses is not None else [r.key for r in added] or [r.key for r in model.responses]
    if not labels:
        raise InputError("sweep needs responses: give locations={label: (x, y, z)} (heave velocity there), "
                         "responses=[labels], or a model with responses")
    units = [model.response(label).units for label in labels]
    return model, labels, units


def _values(model, name, values):
    p = parameter(name)
    array = np.asarray(values, dtype=float).ravel()
    if array.size == 0:
        raise InputError(f"sweep: parameter {name!r} has no values")
    models = [p.apply(model, v) for v in array]  # bad values are refused here, before any solve
    return p, array, models


def _difference_points(model, p, relative_step):
    base = p.value(model)
    h = relative_step * abs(base) if base != 0 else p.step
    try:
        minus = p.apply(model, base - h)
        return base, h, "central", [minus, p.apply(model, base + h)]
    except InputError:
        return base, h, "forward", [p.apply(model, base + h), p.apply(model, base + 2 * h)]


def _evaluate(batch, labels, seas, headings, speed, statistic, duration):
    """One batch's statistics (module level so that executors can ship it): stacked for several models."""
    if len(batch) == 1:
        return [grid_statistics(batch[0], labels, seas, headings, speed, statistic, duration)]
    return grid_statistics_many(batch, labels, seas, headings, speed, statistic, duration)


def _run(batches, args, executor, progress):
    report = progress or (lambda *a: None)
    total, done, results = sum(len(b) for b in batches), 0, []
    if executor is None:
        outcomes = (_evaluate(b, *args) for b in batches)
    else:
        futures = [executor.submit(_evaluate, b, *args) for b in batches]
        outcomes = (f.result() for f in futures)
    for batch, out in zip(batches, outcomes, strict=True):
        results += out
        done += len(batch)
        report("sweep", done, total)
    return results


def _batches(groups, stacked: bool):
    """Models in solve batches: a stackable parameter's models together (when ``stacked``), else one by one."""
    out = []
    for p, models in groups:
        if stacked and p is not None and p.stackable and len(models) > 1 and \
                models[0].solve_options.get("omegas") is not None:
            out.append(models)
        else:
            out += [[m] for m in models]
    return out


def sweep(model, parameters: Mapping[str, Sequence[float]], sea_states, *, responses=None, locations=None,
          ship_headings=None, speed=None, statistic: str = "p90_max", duration: float = DEFAULT_DURATION,
          relative_step: float = 0.01, executor=None, progress: Progress | None = None, ship_headings_deg=None,
          speed_kn=None, stacked: bool = True) -> xr.Dataset:
    """Statistics over parameter values and seed 002's sensitivity indicators.

    Parameters
    ----------
    model : TuningModel
        The base model.
    parameters : dict of str → sequence of float
        Values [SI] per parameter name (:data:`PARAMETERS`); lengths may differ (shorter ones are padded
        with NaN along ``step``).
    sea_states : SeaState, sequence or dict of name → SeaState
        Sea states (each single).
    responses : sequence of str, optional
        Response labels of the model (default: those ``locations`` define, else all the model's).
    locations : dict of label → (x, y, z), optional
        Points [m] whose vertical (heave) velocity is swept — seed 002's V_P90 at each location.
    ship_headings : sequence of float, optional
        Ship headings ψ [rad] (or ``ship_headings_deg``), default 0 … 345° by 15°.
    speed : float, optional
        Speed [m/s] (or ``speed_kn``), default 0 (``model.speed`` when set).
    statistic : str
        One of :data:`STATISTICS`; default ``"p90_max"``, P90 of the largest maximum in ``duration`` (Rice).
    duration : float
        Exposure [s] (default 3 h).
    relative_step : float
        Finite-difference step for θ relative to the base value (default 0.01).
    executor : concurrent.futures.Executor, optional
        Runs the solve batches in parallel (e.g. ``dask.distributed.Client(...).get_executor()``): a
        stackable parameter's stacked solve is one task, every other model one; results do not depend on it.
    progress : callable, optional
        ``progress("sweep", done, total)`` after each batch of models solved (``total`` models).
    stacked : bool
        Solve a stackable parameter's values in one stacked solve (default); ``False`` solves every model
        alone (the same results to rounding, on the same grid).

    Returns
    -------
    xarray.Dataset
        ``statistic`` (parameter, step, sea_state, response, ship_heading) with coordinate ``value``
        (parameter, step); ``base`` (sea_state, response, ship_heading); ``diff`` and ``theta`` and
        ``slope`` (parameter, sea_state, response, ship_heading); ``rank`` (parameter, response,
        ship_heading): 1 = largest Diff over the sea states (seed 002 Tables 3–4). Units: the statistics,
        Diff and θ are in each response's unit (coordinate ``response_units``), ``value`` and
        ``base_value`` in each parameter's (``parameter_units``), ``slope`` per unit of the parameter.
        Attribute ``n_omega``: the size of the common frequency grid (0 when the models' own grid is used).
    """
    check_statistic(statistic)
    if not (np.isfinite(relative_step) and 0 < relative_step < 0.5):
        raise InputError(f"relative_step must lie in (0, 0.5), got {relative_step!r}")
    if not parameters:
        raise InputError("sweep needs parameters={name: values}")
    seas = _sea_states(sea_states)
    model, labels, units = _responses(model, responses, locations)
    headings = np.atleast_1d(angle_argument("ship_headings", ship_headings, ship_headings_deg,
                                            default=np.deg2rad(np.arange(0.0, 360.0, 15.0)))).astype(float)
    speed = float(speed_argument("speed", speed, speed_kn, default=0.0))
    if "speed" in parameters and model.speed is None:
        model = model.evolve(speed=speed)
    swept, differences, groups, planned = [], [], [(None, [model])], [model]
    for name, values in parameters.items():
        p, array, models = _values(model, name, values)
        base, h, scheme, points = _difference_points(model, p, relative_step)
        swept.append((p, array))
        differences.append((base, h, scheme))
        groups.append((p, models + points))
        planned += models
    # planned from the base and the values, not the finite-difference points: the grid (and so V) does not
    # depend on relative_step, and those points sit within a few % of the base, whose grid resolves them
    grid = common_grid(planned, [speed])
    groups = [(p, [with_grid(m, grid) for m in ms]) for p, ms in groups]
    args = (labels, list(seas.values()), headings, speed, statistic, duration)
    results = _run(_batches(groups, stacked), args, executor, progress)
    out = _assemble(results, swept, differences, seas, labels, units, headings, statistic)
    out.attrs["n_omega"] = 0 if grid is None else int(grid.size)
    return out


def _assemble(results, swept, differences, seas, labels, units, headings, statistic) -> xr.Dataset:
    base_stat, k = results[0], 1
    n_step = max(a.size for _, a in swept)
    shape = (len(swept), n_step, *base_stat.shape)
    stat = np.full(shape, np.nan)
    value = np.full((len(swept), n_step), np.nan)
    slope = np.empty((len(swept), *base_stat.shape))
    for i, ((_, array), (_, h, scheme)) in enumerate(zip(swept, differences, strict=True)):
        stat[i, :array.size] = np.stack(results[k:k + array.size])
        value[i, :array.size] = array
        a, b = results[k + array.size], results[k + array.size + 1]
        k += array.size + 2
        slope[i] = (b - a) / (2 * h) if scheme == "central" else (-3 * base_stat + 4 * a - b) / (2 * h)
    names = [p.name for p, _ in swept]
    base_value = np.array([d[0] for d in differences])
    diff = np.nanmax(stat, axis=1) - np.nanmin(stat, axis=1)
    theta = slope * base_value[:, None, None, None]
    order = np.argsort(np.argsort(-diff.max(axis=1), axis=0, kind="stable"), axis=0, kind="stable") + 1
    dims = ("parameter", "sea_state", "response", "ship_heading")
    coords = {"parameter": names, "step": np.arange(n_step), "sea_state": list(seas), "response": labels,
              "ship_heading": xr.Variable("ship_heading", headings, {"units": "rad", "long_name": "ship heading"}),
              "value": (("parameter", "step"), value, {"units": "see parameter_units", "long_name": "parameter value"}),
              "parameter_units": ("parameter", [p.units for p, _ in swept]),
              "category": ("parameter", [p.category for p, _ in swept]),
              "response_units": ("response", units)}
    unit = units[0] if len(set(units)) == 1 else "see response_units"
    stat_units = {"units": unit}
    described = STATISTICS[statistic][1]
    return xr.Dataset(
        {"statistic": (("parameter", "step", *dims[1:]), stat, {**stat_units, "long_name": described}),
         "base": (dims[1:], base_stat, {**stat_units, "long_name": f"{described}, base model"}),
         "base_value": ("parameter", base_value, {"units": "see parameter_units", "long_name": "base value Var0"}),
         "diff": (dims, diff, {**stat_units, "long_name": "Diff = max − min over the values (seed 002 eq. 13)"}),
         "theta": (dims, theta, {**stat_units, "long_name": "θ = dV/(dVar/Var0) at the base (seed 002 eq. 14)"}),
         "slope": (dims, slope, {"units": f"{unit} per unit of the parameter (parameter_units)",
                                 "long_name": "dV/dVar at the base"}),
         "fd_step": ("parameter", np.array([d[1] for d in differences]),
                     {"units": "see parameter_units", "long_name": "finite-difference step h"}),
         "rank": (("parameter", "response", "ship_heading"), order,
                  {"units": "1", "long_name": "rank by the largest Diff over sea states (1 = most sensitive)"})},
        coords=coords, attrs={"statistic": statistic, "description": described,
                              "fd_scheme": ", ".join(f"{p.name}: {d[2]}" for (p, _), d in
                                                      zip(swept, differences, strict=True))})
