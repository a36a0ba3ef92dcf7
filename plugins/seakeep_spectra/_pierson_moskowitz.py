"""Two-parameter spectra of the form S(ω) = A ω⁻⁵ exp(−B ω⁻⁴): Pierson–Moskowitz, Bretschneider, ISSC.

Moments are closed-form: with u = B ω⁻⁴, m_n = (A/4) B^((n−4)/4) Γ((4−n)/4) for n < 4 (m_n = ∞ for
n ≥ 4). Period ratios of the PM shape follow from them exactly:
Tz/Tp = (5π/4)^(−1/4) = 0.71033 and T1/Tp = 1/((5/4)^(1/4) Γ(3/4)) = 0.77178.
"""

from __future__ import annotations

from typing import ClassVar

import attrs
import numpy as np
from scipy.special import gamma as gamma_fn

import seakeep_core

from ._params import as_param, col, given_period, one_of, positive, set_periods

#: Exact period ratios of the PM shape 5/16 Hs² ωp⁴ ω⁻⁵ exp(−5/4 (ωp/ω)⁴).
PM_TZ_OVER_TP = (5.0 * np.pi / 4.0) ** -0.25
PM_T1_OVER_TP = 1.0 / (1.25**0.25 * gamma_fn(0.75))
#: SKP / ITTC relation T1 = 0.772 Tp for the ISSC spectrum (criteria.md §4.2, seed 001 App. 2).
SKP_ISSC_T1_OVER_TP = 0.772


def power_exp_moments(a, b, orders) -> np.ndarray:
    """Closed-form moments of A ω⁻⁵ exp(−B ω⁻⁴), shape ``(len(orders),) + shape(A)``."""
    orders = np.asarray(orders, dtype=float).reshape(-1, *([1] * np.ndim(a)))
    with np.errstate(invalid="ignore"):
        finite = a / 4.0 * np.asarray(b) ** ((orders - 4.0) / 4.0) * gamma_fn(np.maximum((4.0 - orders) / 4.0,
                                                                                          1e-300))
    return np.where(orders < 4.0, finite, np.inf)


@attrs.frozen(kw_only=True)
class _PowerExp(seakeep_core.Spectrum):
    """Shared fields: ``hs`` [m] and exactly one of ``tp``, ``tz``, ``t1`` [s]."""

    hs: float = attrs.field(converter=as_param, validator=positive("m"))
    tp: float | None = attrs.field(default=None, converter=as_param, validator=positive("s"))
    tz: float | None = attrs.field(default=None, converter=as_param, validator=positive("s"))
    t1: float | None = attrs.field(default=None, converter=as_param, validator=positive("s"))

    def _coefficients(self):  # pragma: no cover - contract
        raise NotImplementedError

    def _density(self, omega):
        a, b = self._coefficients()
        return col(a) * omega**-5.0 * np.exp(-col(b) * omega**-4.0)

    def moments(self, orders=(0, 1, 2)) -> np.ndarray:
        """Exact moments m_n [m²·(rad/s)ⁿ], shape ``(len(orders),) + batch_shape`` (∞ for n ≥ 4)."""
        a, b = self._coefficients()
        return power_exp_moments(np.broadcast_to(a, self.batch_shape), b, orders)


@attrs.frozen(kw_only=True)
class PiersonMoskowitz(_PowerExp):
    """Pierson–Moskowitz spectrum in DNV-RP-C205's two-parameter form.

    S(ω) = 5/16 Hs² ωp⁴ ω⁻⁵ exp(−5/4 (ωp/ω)⁴), ωp = 2π/Tp; exactly normalised (4√m0 = Hs).

    Parameters
    ----------
    hs : float or array_like
        Significant wave height Hs [m], > 0.
    tp, tz, t1 : float or array_like
        Exactly one of the peak period Tp, zero-upcrossing period Tz = 2π√(m0/m2) or mean period
        T1 = 2π m0/m1 [s]; the others are computed with the exact ratios of the shape.
    """

    name: ClassVar[str] = "pierson_moskowitz"
    description: ClassVar[str] = "Pierson-Moskowitz two-parameter spectrum (DNV-RP-C205 form)"

    def __attrs_post_init__(self):
        key, value = given_period(self)
        ratio = {"tp": 1.0, "tz": PM_TZ_OVER_TP, "t1": PM_T1_OVER_TP}[key]
        set_periods(self, np.asarray(value) / ratio, PM_TZ_OVER_TP, PM_T1_OVER_TP)

    def _coefficients(self):
        wp = 2.0 * np.pi / np.asarray(self.tp)
        return 5.0 / 16.0 * np.asarray(self.hs) ** 2 * wp**4, 1.25 * wp**4


@attrs.frozen(kw_only=True)
class Bretschneider(PiersonMoskowitz):
    """Bretschneider spectrum: the same two-parameter form as :class:`PiersonMoskowitz` (WAFO name)."""

    name: ClassVar[str] = "bretschneider"
    description: ClassVar[str] = "Bretschneider spectrum (= two-parameter Pierson-Moskowitz)"


@attrs.frozen(kw_only=True)
class Issc(_PowerExp):
    """ISSC / ITTC two-parameter spectrum as used by SKP (seed 001, Appendix 2).

    S(ω) = 173 Hs² T1⁻⁴ ω⁻⁵ exp(−691 T1⁻⁴ ω⁻⁴). The rounded constants give 16 m0/Hs² = 1.0015.

    Parameters
    ----------
    hs : float or array_like
        Significant wave height Hs [m], > 0.
    tp, tz, t1 : float or array_like
        Exactly one of Tp, Tz or T1 [s]. T1 is the form's own parameter.
    period_relation : {"skp", "exact"}
        How Tp converts to T1: ``"skp"`` uses SKP's T1 = 0.772 Tp; ``"exact"`` the true peak of this
        form (T1/Tp = (4·691/5)^(1/4)/(2π) = 0.77143). Tz always uses the exact moment ratio
        Tz/T1 = 2π/(691 π)^(1/4) = 0.9205.
    """

    name: ClassVar[str] = "issc"
    description: ClassVar[str] = "ISSC/ITTC two-parameter spectrum 173/691 in T1, as in SKP"

    period_relation: str = attrs.field(default="skp", validator=one_of("skp", "exact"))

    def __attrs_post_init__(self):
        t1_over_tp = (SKP_ISSC_T1_OVER_TP if self.period_relation == "skp"
                      else (4.0 * 691.0 / 5.0) ** 0.25 / (2.0 * np.pi))
        tz_over_tp = t1_over_tp * 2.0 * np.pi / (691.0 * np.pi) ** 0.25
        key, value = given_period(self)
        ratio = {"tp": 1.0, "tz": tz_over_tp, "t1": t1_over_tp}[key]
        set_periods(self, np.asarray(value) / ratio, tz_over_tp, t1_over_tp)

    def _coefficients(self):
        t1 = np.asarray(self.t1)
        return 173.0 * np.asarray(self.hs) ** 2 / t1**4, 691.0 / t1**4
