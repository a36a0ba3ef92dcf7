"""Model statistics for measurements or for a grid of conditions, batched: one solve per linearisation."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import InputError
from ._measurement import Measurement
from ._statistic import evaluate


def check_measurements(model, measurements) -> list[Measurement]:
    """A non-empty list of :class:`Measurement` whose responses the model defines (else InputError)."""
    if isinstance(measurements, Measurement):
        measurements = [measurements]
    out = list(measurements or ())
    if not out:
        raise InputError("no measurements given; expected a non-empty sequence of seakeep_core.tuning.Measurement")
    for i, m in enumerate(out):
        if not isinstance(m, Measurement):
            raise InputError(f"measurement {i} must be a seakeep_core.tuning.Measurement, got {type(m).__name__}")
        try:
            model.response(m.response)
        except InputError as exc:
            raise InputError(f"measurement {i} ({m.name}): {exc}") from None
    return out


def _solve_groups(model, items, sea_of):
    """Group ``items`` by the sea state their damping is linearised in (one group when none is)."""
    groups: dict[int, list] = {}
    for i, item in enumerate(items):
        key = id(sea_of(item)) if model.amplitude_dependent else 0
        groups.setdefault(key, []).append(i)
    return groups.values()


def measured_transfers(model, measurements: list[Measurement]):
    """For each measurement: ``(index, measurement, transfer function, speed [m/s])``, batched.

    One :meth:`TuningModel.solve` per linearisation sea state (one for all when no damping is amplitude
    dependent), all speeds together; each response's transfer is built once per solve. ``model.speed`` replaces
    the measurements' speeds when set.
    """
    for group in _solve_groups(model, measurements, lambda m: m.sea_state):
        picked = [measurements[i] for i in group]
        speeds = sorted({m.speed for m in picked}) if model.speed is None else [model.speed]
        rao = model.solve(picked[0].sea_state, speeds=speeds)
        transfers = {}
        for i, m in zip(group, picked, strict=True):
            if m.response not in transfers:
                transfers[m.response] = model.response(m.response).transfer(rao)
            yield i, m, transfers[m.response], (m.speed if model.speed is None else model.speed)


def predict(model, measurements: Sequence[Measurement]) -> np.ndarray:
    """The model's value of each measurement's statistic [SI], in the measurements' order.

    Batched as :func:`measured_transfers`: one solve per sea state when the damping is amplitude dependent
    (each measurement is linearised in its own sea state), else one for all.
    """
    measurements = check_measurements(model, measurements)
    out = np.empty(len(measurements))
    for i, m, transfer, speed in measured_transfers(model, measurements):
        out[i] = _one(transfer, m, speed)
    return out


def _one(transfer, m: Measurement, speed: float) -> float:
    from ..statistics import short_term

    stats = short_term(transfer, m.sea_state, ship_heading=m.ship_heading, speed=speed, duration=m.duration)
    value = float(evaluate(m.statistic, stats, m.duration))
    if not np.isfinite(value):
        raise InputError(f"measurement {m.name}: the model's {m.statistic} of {m.response} is not finite")
    return value


def grid_statistics(model, labels, sea_states, ship_headings, speed: float, statistic: str,
                    duration: float) -> np.ndarray:
    """The statistic for every sea state × response × ship heading [SI], shape (n_sea, n_resp, n_head).

    One solve (per sea state when the damping is amplitude dependent), transfers once per solve, and one
    :func:`short_term` per response and sea state over all headings.
    """
    from ..statistics import short_term

    speed = float(speed if model.speed is None else model.speed)
    out = np.empty((len(sea_states), len(labels), len(ship_headings)))
    for group in _solve_groups(model, sea_states, lambda s: s):
        rao = model.solve(sea_states[group[0]], speeds=[speed])
        for j, label in enumerate(labels):
            transfer = model.response(label).transfer(rao)
            for i in group:
                stats = short_term(transfer, sea_states[i], ship_heading=np.asarray(ship_headings, float),
                                   speed=speed, duration=duration)
                out[i, j] = np.asarray(evaluate(statistic, stats, duration), dtype=float)
    if not np.all(np.isfinite(out)):
        raise InputError(f"the model's {statistic} is not finite for some condition; check the sea states and "
                         "responses")
    return out
