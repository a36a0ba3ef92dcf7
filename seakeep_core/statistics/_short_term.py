"""Short-term (stationary, Gaussian, linear) statistics of a response from its spectral moments."""

from __future__ import annotations

from typing import Any

import attrs
import numpy as np
import xarray as xr

from .._arguments import angle_argument, speed_argument
from ..conventions import DEFAULT_DURATION
from ..errors import InputError
from ._distributions import largest_of_n_survival, rayleigh_exceedance, rice_level
from ._kernel import response_moments

EULER_GAMMA = 0.5772156649015329


def _apply(func, *args):
    """Elementwise ``func`` on floats or DataArrays (broadcast by dimension name)."""
    if any(isinstance(a, xr.DataArray) for a in args):
        with np.errstate(divide="ignore", invalid="ignore"):
            return xr.apply_ufunc(func, *args)
    with np.errstate(divide="ignore", invalid="ignore"):
        return float(func(*(np.asarray(a, dtype=float) for a in args)))


def _squared(units: str) -> str:
    """The unit of a variance: ``"rad"`` → ``"rad²"``, ``"m/s²"`` → ``"(m/s²)²"``."""
    units = str(units or "")
    if not units or units in ("1", "-"):
        return "1"
    return f"{units}²" if units.isalpha() else f"({units})²"


def _along(values, dim: str, what: str, low: float, high: float, closed: bool = False):
    """A scalar stays scalar; a sequence becomes a DataArray along ``dim``; range-checked."""
    if isinstance(values, xr.DataArray):
        array = values.values
    else:
        array = np.asarray(values, dtype=float)
        if array.ndim > 1:
            raise InputError(f"{what} must be a scalar, a 1-D sequence or a DataArray, got shape {array.shape}")
        values = float(array) if array.ndim == 0 else xr.DataArray(array, dims=[dim], coords={dim: array})
    ok = np.isfinite(array) & ((array >= low) & (array <= high) if closed else (array > low) & (array < high))
    if not np.all(ok):
        raise InputError(f"{what} must lie in {'[' if closed else '('}{low}, {high}{']' if closed else ')'}, "
                         f"got {np.asarray(array)[~ok].ravel()[:5]}")
    return values


@attrs.frozen(eq=False)
class Statistics:
    """Short-term statistics of a zero-mean stationary Gaussian response.

    Values are floats when the inputs were scalar, DataArrays (dims ``response``, ``ship_heading``,
    ``speed``, ``sea_state`` as present) otherwise. Where m0 = 0 (a response the sea does not
    excite, e.g. roll in head seas) amplitudes are 0 and periods NaN (undefined).

    Attributes
    ----------
    m0, m1, m2, m4 : float or xarray.DataArray
        Spectral moments in the encounter-frequency domain [u², u²·rad/s, u²·(rad/s)², u²·(rad/s)⁴],
        u the response unit.
    duration : float
        Exposure time [s] for the extreme-value statistics (default 3 h).
    attrs : dict
        Metadata of the transfer (``label``, ``units``, …).
    """

    m0: Any
    m1: Any
    m2: Any
    m4: Any
    duration: float = DEFAULT_DURATION
    attrs: dict = attrs.field(factory=dict)

    @classmethod
    def from_moments(cls, moments: xr.DataArray, duration: float = DEFAULT_DURATION) -> Statistics:
        """Build from :func:`response_moments` output holding orders 0, 1, 2 and 4."""
        if not (np.isfinite(duration) and duration > 0):
            raise InputError(f"duration must be a finite number of seconds > 0, got {duration!r}")
        missing = [n for n in (0, 1, 2, 4) if n not in moments["order"].values]
        if missing:
            raise InputError(f"moments lack order(s) {missing}; compute orders=(0, 1, 2, 4)")
        picked = [moments.sel(order=n, drop=True) for n in (0, 1, 2, 4)]
        u = _squared(moments.attrs.get("response_units", moments.attrs.get("units", "")))
        units = [u, f"{u}·rad/s", f"{u}·(rad/s)²", f"{u}·(rad/s)⁴"]
        picked = [float(m) if m.ndim == 0 else m.drop_attrs(deep=False).assign_attrs(
            units=unit, long_name=f"spectral moment m{n} (encounter frequency)")
            for m, unit, n in zip(picked, units, (0, 1, 2, 4), strict=True)]
        return cls(*picked, duration=float(duration), attrs=dict(moments.attrs))

    def _labelled(self, value, units: str | None, long_name: str):
        """Attach CF ``units`` (``None``: the response's) and ``long_name`` to a DataArray result."""
        if not isinstance(value, xr.DataArray):
            return value
        units = str(self.attrs.get("response_units", self.attrs.get("units", "1"))) if units is None else units
        return value.assign_attrs(units=units or "1", long_name=long_name)

    # -- moments-derived quantities -----------------------------------------------------------
    @property
    def rms(self):
        """Root mean square (standard deviation) √m0 [u]."""
        return self._labelled(_apply(np.sqrt, self.m0), None, "root mean square (standard deviation)")

    @property
    def significant(self):
        """Significant amplitude 2√m0 [u] (significant double amplitude is 4√m0)."""
        return self._labelled(_apply(lambda m0: 2.0 * np.sqrt(m0), self.m0), None, "significant amplitude 2√m0")

    @property
    def tz(self):
        """Mean zero-upcrossing period 2π√(m0/m2) [s] (encounter domain)."""
        return self._labelled(_apply(lambda m0, m2: np.where(m2 > 0, 2 * np.pi * np.sqrt(m0 / m2), np.nan),
                                     self.m0, self.m2), "s", "mean zero-upcrossing period")

    @property
    def t1(self):
        """Mean period 2π m0/m1 [s]."""
        return self._labelled(_apply(lambda m0, m1: np.where(m1 > 0, 2 * np.pi * m0 / m1, np.nan),
                                     self.m0, self.m1), "s", "mean period T1")

    @property
    def tc(self):
        """Mean period between maxima (crests) 2π√(m2/m4) [s]."""
        return self._labelled(_apply(lambda m2, m4: np.where(m4 > 0, 2 * np.pi * np.sqrt(m2 / m4), np.nan),
                                     self.m2, self.m4), "s", "mean period between maxima")

    @property
    def bandwidth(self):
        """Spectral bandwidth ε = √(1 − m2²/(m0 m4)) [-], in [0, 1]."""
        return self._labelled(_apply(lambda m0, m2, m4: np.where(
            m0 * m4 > 0, np.sqrt(np.clip(1 - m2**2 / (m0 * m4), 0, 1)), np.nan), self.m0, self.m2, self.m4),
            "1", "spectral bandwidth")

    def n_cycles(self, duration: float | None = None):
        """Mean number of zero-upcrossing cycles duration/Tz [-] (``duration`` [s], default own)."""
        duration = self.duration if duration is None else float(duration)
        return self._labelled(_apply(lambda tz: duration / tz, self.tz), "1", "mean number of zero-upcrossing cycles")

    # -- extremes --------------------------------------------------------------------------------
    def _log_cycles(self, duration):
        n = self.n_cycles(duration)
        low = float(np.nanmin(np.asarray(n))) if np.any(np.isfinite(np.asarray(n))) else np.inf
        if low <= 1.0:
            raise InputError(f"duration {self.duration if duration is None else duration} s holds only "
                             f"{low:.3g} mean response cycles (Tz too long); extreme statistics need many")
        return n

    @property
    def mpe(self):
        """Most probable maximum (extreme) in ``duration``: √(2 m0 ln(duration/Tz)) [u].

        Rayleigh amplitudes, N = duration/Tz cycles: the large-N mode of the largest of N amplitudes
        (Ochi 1973; ``reference/criteria.md`` §2.3, §5; seed 000 "MPE").
        """
        return self._labelled(_apply(lambda m0, n: np.where(m0 > 0, np.sqrt(2 * m0 * np.log(n)), 0.0),
                                     self.m0, self._log_cycles(None)), None, "most probable maximum")

    @property
    def expected_maximum(self):
        """Expected largest amplitude in ``duration``: √m0 (√(2 ln N) + γ/√(2 ln N)) [u].

        Cartwright & Longuet-Higgins (1956) large-N expansion for Rayleigh amplitudes, γ = 0.5772.
        """
        def f(m0, n):
            root = np.sqrt(2 * np.log(n))
            return np.where(m0 > 0, np.sqrt(m0) * (root + EULER_GAMMA / root), 0.0)
        return self._labelled(_apply(f, self.m0, self._log_cycles(None)), None, "expected maximum")

    def p_exceed(self, level):
        """Rayleigh probability that an amplitude (one cycle) exceeds ``level`` [u]: exp(−a²/(2 m0)).

        ``level`` may be a scalar, a sequence (new dim ``level``) or a DataArray.
        """
        level = _along(level, "level", "level", -np.inf, np.inf)
        return self._labelled(_apply(lambda m0, a: np.where(m0 > 0, rayleigh_exceedance(a / np.sqrt(m0)),
                                                            (a < 0) * 1.0), self.m0, level),
                              "1", "probability that an amplitude exceeds the level")

    def upcrossing_rate(self, level):
        """Mean rate of upcrossings of ``level`` [u]: exp(−a²/(2 m0))/Tz [1/s] (Rice 1944)."""
        level = _along(level, "level", "level", -np.inf, np.inf)
        return self._labelled(_apply(lambda m0, tz, a: np.where(m0 > 0, np.exp(-0.5 * a**2 / m0) / tz, 0.0),
                                     self.m0, self.tz, level), "1/s", "mean upcrossing rate of the level")

    def events_per_hour(self, probability):
        """Events per hour for a per-cycle probability [-]: P · 3600 / Tz (slamming, deck wetness)."""
        return self._labelled(_apply(lambda p, tz: np.where(np.isfinite(tz), p * 3600.0 / tz, 0.0),
                                     probability, self.tz), "1/h", "events per hour")

    def quantile_of_maxima(self, p):
        """Level [u] not exceeded by a single maximum with probability ``p``.

        Rice / Cartwright & Longuet-Higgins (1956) distribution of all maxima (negative ones included)
        with the bandwidth ε of this response; e.g. ``p=0.9`` gives the "P90" amplitude used in
        seed 002. ε → 0 gives the Rayleigh value √(2 m0 ln 10) = 2.146 √m0.
        """
        p = _along(p, "probability", "p", 0.0, 1.0)
        eps = _apply(lambda e: np.nan_to_num(e, nan=0.0), self.bandwidth)
        return self._labelled(_apply(lambda m0, e, q: np.sqrt(m0) * rice_level(1.0 - q, e), self.m0, eps, p),
                              None, "level not exceeded by a single maximum with probability p")

    def maximum_quantile(self, p, duration: float | None = None, method: str = "rayleigh"):
        """Level [u] that the largest maximum in ``duration`` [s] stays below with probability ``p``.

        The maxima are taken as independent, so P(largest ≤ a) = F(a)^N, with

        * ``method="rayleigh"`` (default, consistent with :attr:`mpe`): F Rayleigh, N = duration/Tz,
          giving a = √(−2 m0 ln(1 − p^{1/N})) (Ochi & Bolton 1973);
        * ``method="rice"``: F the Cartwright & Longuet-Higgins (1956) distribution with bandwidth ε,
          N = duration/Tc maxima (Tc = 2π√(m2/m4)).

        At high levels both agree, since N(1 − F) ≈ (duration/Tz) e^{−a²/(2 m0)} in either case.
        ``p=0.9`` and a 3-h ``duration`` gives the P90 3-hour extreme.
        """
        p = _along(p, "probability", "p", 0.0, 1.0)
        duration = self.duration if duration is None else float(duration)
        if not (np.isfinite(duration) and duration > 0):
            raise InputError(f"duration must be a finite number of seconds > 0, got {duration!r}")
        if method == "rayleigh":
            return self._labelled(_apply(lambda m0, tz, q: np.where(
                m0 > 0, np.sqrt(-2 * m0 * np.log(largest_of_n_survival(q, np.maximum(duration / tz, 1.0)))),
                0.0), self.m0, self.tz, p), None, "quantile of the largest maximum")
        if method == "rice":
            eps = _apply(lambda e: np.nan_to_num(e, nan=0.0), self.bandwidth)
            return self._labelled(_apply(lambda m0, tc, e, q: np.where(
                m0 > 0, np.sqrt(m0) * rice_level(largest_of_n_survival(q, np.maximum(duration / tc, 1.0)), e),
                0.0), self.m0, self.tc, eps, p), None, "quantile of the largest maximum")
        raise InputError(f"method must be 'rayleigh' or 'rice', got {method!r}")


def short_term(transfer, sea_state, *, ship_heading=None, speed=None, duration=DEFAULT_DURATION,
               ship_heading_deg=None, speed_kn=None, **options) -> Statistics:
    """Short-term statistics of responses in a sea state.

    Parameters
    ----------
    transfer : xarray.DataArray or list of xarray.DataArray
        Transfer functions per unit wave amplitude (see :func:`response_moments`).
    sea_state : SeaState or duck-typed equivalent
        Wave variance per (ω [rad/s], direction [rad]) cell [m²], optionally batched.
    ship_heading : float or array_like
        Ship heading(s) ψ [rad], |ψ| ≤ 2π (default 0); a scalar drops the ``ship_heading`` dim.
    speed : float or array_like
        Ship speed(s) [m/s], ≥ 0 (default 0); a scalar drops the ``speed`` dim.
    duration : float
        Exposure [s] for extremes (default 10 800 s = 3 h).
    ship_heading_deg, speed_kn : float or array_like, optional
        Instead of ``ship_heading`` [deg] and ``speed`` [kn] (one of each pair only).
    **options
        Passed to :func:`response_moments` (``g``, ``water_depth``, ``energy_tolerance``, ``method``).

    Returns
    -------
    Statistics
        Floats for a single response in a single sea state at a scalar heading and speed.
    """
    ship_heading = angle_argument("ship_heading", ship_heading, ship_heading_deg, default=0.0)
    speed = speed_argument("speed", speed, speed_kn, default=0.0)
    moments = response_moments(transfer, sea_state, ship_heading=ship_heading, speed=speed,
                               orders=(0, 1, 2, 4), **options)
    squeeze = [d for d, v in (("ship_heading", ship_heading), ("speed", speed)) if np.ndim(v) == 0]
    return Statistics.from_moments(moments.squeeze(squeeze), duration)
