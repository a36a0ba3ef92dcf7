"""The :class:`Criterion` contract: a statistic of one response compared with an allowable value.

A criterion kind is a frozen attrs class (registered through the ``seakeep_criterion_kinds``
hook, or one of the core kinds) that implements two private methods on clean inputs:

``_statistic(m)``
    the statistic [SI] of the response in a sea state whose response moments are ``m``;
``_limiting_hs(m)``
    the significant wave height [m] at which the statistic reaches the allowable value, when
    ``m`` holds the response moments *per unit significant wave height* (Hs = 1 m).

``m`` maps a moment order n to an array of m_n (encounter domain) [SI² · (rad/s)^n]. Linear
responses have m_n ∝ Hs² for every n, and every statistic used here is either proportional to
√m0 or a function of √m0 and scale-free ratios (Tz, ε), so the limiting wave height is exact:
the public :meth:`utilisation` of a sea state is ``1 / limiting_hs(m)`` evaluated on the sea
state's own moments — the ratio Hs / Hs_limit, ≤ 1 when the criterion is met.

A safety margin η (seed 000: 75 % of the allowable) scales the allowable *response level*:
the allowable amplitude of amplitude kinds, the threshold level of probability kinds. Hence
the limiting wave height of every kind is multiplied by η.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import ClassVar

import attrs
import numpy as np

from ..components import Component
from ..errors import InputError
from ._units import SI_UNITS, dimension_of

Moments = Mapping[int, np.ndarray]


def check_positive(instance, attribute, value):
    """attrs validator: ``value`` finite and > 0 (the message names the criterion and field)."""
    if not (np.isfinite(value) and value > 0):
        raise InputError(f"criterion {instance.id or instance.response!r}: {attribute.name} must be finite "
                         f"and > 0, got {value!r}")


def _response_units(instance, attribute, value):
    if value is not None and dimension_of(value) is None:
        raise InputError(f"criterion {instance.id or instance.response!r}: response_units {value!r} is not "
                         f"a known unit; expected one of {', '.join(sorted(SI_UNITS.values()))}")


def safe_ratio(numerator, denominator) -> np.ndarray:
    """``numerator / denominator`` with ``inf`` where the denominator is 0 (a response that is
    identically zero never limits the wave height)."""
    num, den = np.broadcast_arrays(np.asarray(numerator, float), np.asarray(denominator, float))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(den > 0, num / np.where(den > 0, den, 1.0), np.inf)


@attrs.frozen(kw_only=True)
class Criterion(Component):
    """Base of criterion kinds.

    Parameters
    ----------
    response : str
        Label of the response the criterion applies to (e.g. ``"acc_z@bridge"``).
    allowable : float
        Allowable value in SI: [response units] for amplitude kinds, [-] for probabilities,
        [1/s] for event rates.
    id : str, optional
        Name of the criterion in tables and plots; defaults to ``"<kind>:<response>"``.
    response_units : str, optional
        SI units the response must have (``"m/s2"``, ``"rad"``, ``"m"``…); when given,
        :func:`~seakeep_core.limiting_hs` refuses a response declared in other units.
    units : str, optional
        The units the allowable was written in at the edge (``"g"``, ``"deg"``), for reports.
    safety_margin : float
        Fraction η (> 0, typically 0.75–1) of the allowable response level actually allowed.
    note : str
        Free text (location, source row).
    """

    kind: ClassVar[str] = "criterion_kind"
    #: moment orders the kind reads
    orders: ClassVar[tuple[int, ...]] = (0,)
    #: dimensions the allowable may have; ``"response"`` is the response's own dimension
    allowable_dimensions: ClassVar[tuple[str, ...]] = ("response",)
    #: numeric parameters (TOML keys) and their dimensions, converted to SI on load
    parameters: ClassVar[dict[str, str]] = {}

    response: str = attrs.field(validator=attrs.validators.instance_of(str))
    allowable: float = attrs.field(converter=float, validator=check_positive)
    id: str | None = None
    response_units: str | None = attrs.field(default=None, validator=_response_units)
    units: str | None = None
    safety_margin: float = attrs.field(default=1.0, converter=float, validator=check_positive)
    note: str = ""

    @property
    def key(self) -> str:
        """The criterion's name in results (``id`` or ``"<kind>:<response>"``)."""
        return self.id or f"{self.name}:{self.response}"

    @property
    def required_orders(self) -> tuple[int, ...]:
        """Moment orders this criterion needs."""
        return self.orders

    def _moments(self, moments: Moments) -> dict[int, np.ndarray]:
        missing = [n for n in self.required_orders if n not in moments]
        if missing:
            raise InputError(f"criterion {self.key!r} ({self.name}) needs spectral moments of order "
                             f"{self.required_orders} of response {self.response!r}; missing {missing}")
        out = {n: np.asarray(moments[n], dtype=float) for n in self.required_orders}
        for n, m in out.items():
            if not np.all(np.isfinite(m)) or np.any(m < 0):
                raise InputError(f"criterion {self.key!r}: moment m{n} of response {self.response!r} must be "
                                 f"finite and >= 0")
        return out

    def limiting_hs(self, moments: Moments) -> np.ndarray:
        """Limiting significant wave height [m] (``inf`` if never reached), safety margin included.

        Parameters
        ----------
        moments : mapping of int to array_like
            Response moments m_n per unit significant wave height (Hs = 1 m) [SI²·(rad/s)^n].
        """
        return self.safety_margin * self._limiting_hs(self._moments(moments))

    def statistic(self, moments: Moments, *, check: bool = True) -> np.ndarray:
        """The statistic [SI] in a sea state with response moments ``moments``.

        ``check=False`` skips the finite / non-negative check of the moments, for callers that hold moments
        straight from the statistics kernel (which guarantees both), e.g. the polar diagram's hot path.
        """
        return self._statistic(self._moments(moments) if check else self._orders_of(moments))

    def utilisation(self, moments: Moments, *, check: bool = True) -> np.ndarray:
        """Hs / Hs_limit [-] of a sea state with response moments ``moments`` (≤ 1: satisfied); ``check`` as
        for :meth:`statistic`."""
        m = self._moments(moments) if check else self._orders_of(moments)
        with np.errstate(divide="ignore"):
            return 1.0 / (self.safety_margin * self._limiting_hs(m))

    def _orders_of(self, moments: Moments) -> dict[int, np.ndarray]:
        return {n: moments[n] for n in self.required_orders}

    def satisfied(self, moments: Moments) -> np.ndarray:
        """Whether the criterion is met in a sea state with response moments ``moments``."""
        return self.utilisation(moments) <= 1.0

    def _statistic(self, m: dict[int, np.ndarray]) -> np.ndarray:  # pragma: no cover - contract
        raise NotImplementedError

    def _limiting_hs(self, m: dict[int, np.ndarray]) -> np.ndarray:  # pragma: no cover - contract
        raise NotImplementedError
