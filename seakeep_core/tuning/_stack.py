"""Statistics of several models that differ only in mass and damping, from one stacked solve per linearisation.

The models of a :attr:`~seakeep_core.tuning.Parameter.stackable` parameter's values (and their finite-difference
points) share the database, the frequency grid (:mod:`._grid`), the restoring and the excitation; they are solved
together by :func:`seakeep_core.motions._stacked.solve_stacked` and each gets exactly the statistics
:func:`._predict.grid_statistics` / :func:`._predict.predict` would give it alone on that grid (to rounding).
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from ._predict import _one, _solve_groups, check_measurements
from ._statistic import evaluate


def solve_models(models, sea_state=None, *, speeds) -> list:
    """Motion RAOs of ``models`` [one per model] in one stacked solve (see :meth:`TuningModel.solve`)."""
    from ..motions._stacked import solve_stacked

    first = models[0]
    options = dict(first.solve_options)
    if options.get("omegas") is None:
        raise InputError("a stacked solve needs one frequency grid for all models: set solve_options['omegas'] "
                         "(seakeep_core.tuning._grid.common_grid)")
    options.pop("refine", None)
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    sea = (sea_state if sea_state is not None else first.linearise_in) if first.amplitude_dependent else None
    return solve_stacked(first.prepared(speeds), [m.loading for m in models], [m.damping for m in models],
                         speeds=speeds, headings=first.headings, sea_state=sea, **options)


def grid_statistics_many(models, labels, sea_states, ship_headings, speed: float, statistic: str,
                         duration: float) -> list[np.ndarray]:
    """:func:`._predict.grid_statistics` of each model (n_sea, n_resp, n_head), stacked solves."""
    from ..statistics import short_term

    first = models[0]
    speed = float(speed if first.speed is None else first.speed)
    out = np.empty((len(models), len(sea_states), len(labels), len(ship_headings)))
    for group in _solve_groups(first, sea_states, lambda s: s):
        raos = solve_models(models, sea_states[group[0]], speeds=[speed])
        for k, (model, rao) in enumerate(zip(models, raos, strict=True)):
            for j, label in enumerate(labels):
                transfer = model.response(label).transfer(rao)
                for i in group:
                    stats = short_term(transfer, sea_states[i], ship_heading=np.asarray(ship_headings, float),
                                       speed=speed, duration=duration)
                    out[k, i, j] = np.asarray(evaluate(statistic, stats, duration), dtype=float)
    if not np.all(np.isfinite(out)):
        raise InputError(f"the model's {statistic} is not finite for some condition; check the sea states and "
                         "responses")
    return list(out)


def predict_many(models, measurements) -> np.ndarray:
    """:func:`._predict.predict` of each model (K, n_measurements), stacked solves."""
    first = models[0]
    measurements = check_measurements(first, measurements)
    out = np.empty((len(models), len(measurements)))
    for group in _solve_groups(first, measurements, lambda m: m.sea_state):
        picked = [measurements[i] for i in group]
        speeds = sorted({m.speed for m in picked}) if first.speed is None else [first.speed]
        raos = solve_models(models, picked[0].sea_state, speeds=speeds)
        for k, (model, rao) in enumerate(zip(models, raos, strict=True)):
            transfers = {}
            for i, m in zip(group, picked, strict=True):
                if m.response not in transfers:
                    transfers[m.response] = model.response(m.response).transfer(rao)
                out[k, i] = _one(transfers[m.response], m, m.speed if first.speed is None else first.speed)
    return out
