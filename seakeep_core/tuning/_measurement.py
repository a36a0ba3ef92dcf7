"""A measured short-term statistic of one response in one sea state at one heading and speed."""

from __future__ import annotations

from typing import Any

import attrs
import numpy as np

from .._arguments import angle_argument, speed_argument
from ..conventions import DEFAULT_DURATION
from ..errors import InputError
from ._statistic import check_statistic


@attrs.frozen(init=False)
class Measurement:
    """A measured statistic (SI) to compare with the model's prediction.

    Parameters
    ----------
    response : str
        A response label of the model (``Response.key``, e.g. ``"vel_z@tip"``) or a DOF name (``"roll"``).
    sea_state : SeaState
        The sea state during the record (parametric or measured, one sea state).
    ship_heading : float
        Ship heading ψ [rad] (or ``ship_heading_deg`` [deg], not both).
    speed : float
        Speed [m/s] ≥ 0 (or ``speed_kn`` [kn], not both; default 0).
    statistic : str
        One of :data:`~seakeep_core.tuning.STATISTICS` (default ``"p90_max"``: P90 of the record's largest
        maximum, Rice).
    value : float
        The measured value [response units, SI], finite and ≥ 0.
    std : float or None
        Its standard deviation [same units], > 0 (``None``: a noise model decides).
    duration : float
        Record length [s] (default 10 800 s = 3 h).
    name : str
        A label for reports (default the response label).
    condition : str
        The loading condition the ship was in (a key of the models :func:`identify` gets; default ``""``:
        the one model). A ``"loading"`` parameter must agree within a condition, a ``"permanent"`` one across.
    """

    response: str
    sea_state: Any
    ship_heading: float
    speed: float
    statistic: str
    value: float
    std: float | None
    duration: float
    name: str
    condition: str

    def __init__(self, response, sea_state, *, value, ship_heading=None, speed=None, statistic="p90_max",
                 std=None, duration=DEFAULT_DURATION, ship_heading_deg=None, speed_kn=None, name="",
                 condition=""):
        if not isinstance(response, str) or not response:
            raise InputError(f"Measurement: response must be a response label, got {response!r}")
        if sea_state is None or not hasattr(sea_state, "variance"):
            raise InputError(f"Measurement {response!r}: sea_state must be a SeaState, got {type(sea_state).__name__}")
        heading = angle_argument("ship_heading", ship_heading, ship_heading_deg, default=0.0)
        u = speed_argument("speed", speed, speed_kn, default=0.0)
        if np.ndim(heading) or np.ndim(u):
            raise InputError(f"Measurement {response!r}: ship_heading and speed must be single numbers")
        if u < 0:
            raise InputError(f"Measurement {response!r}: speed must be >= 0 m/s, got {u}")
        value = _number(response, "value", value)
        if value < 0:
            raise InputError(f"Measurement {response!r}: value must be >= 0 (an amplitude statistic), got {value}")
        if std is not None:
            std = _number(response, "std", std)
            if std <= 0:
                raise InputError(f"Measurement {response!r}: std must be > 0, got {std}")
        duration = _number(response, "duration", duration)
        if duration <= 0:
            raise InputError(f"Measurement {response!r}: duration must be > 0 s, got {duration}")
        self.__attrs_init__(response=response, sea_state=sea_state, ship_heading=float(np.mod(heading, 2 * np.pi)),
                            speed=float(u), statistic=check_statistic(statistic), value=value, std=std,
                            duration=duration, name=str(name or response), condition=str(condition))


def _number(response, key, value) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"Measurement {response!r}: {key} must be a number, got {value!r}") from None
    if not np.isfinite(x):
        raise InputError(f"Measurement {response!r}: {key} must be finite, got {value!r}")
    return x
