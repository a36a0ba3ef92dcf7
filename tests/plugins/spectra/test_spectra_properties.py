"""Invariants of the spectra (hypothesis): S ∝ Hs², shape invariance in ω·Tp, batches = loops."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from seakeep_spectra import Issc, Jonswap, JonswapIttc, OchiHubble, PiersonMoskowitz, Torsethaugen

hs_values = st.floats(0.2, 15.0)
tp_values = st.floats(3.0, 25.0)
gammas = st.floats(1.0, 7.0)


@settings(max_examples=30, deadline=None)
@given(hs=hs_values, tp=tp_values, gamma=gammas, factor=st.floats(0.1, 10.0))
def test_density_scales_with_hs_squared(hs, tp, gamma, factor):
    """S(ω; k Hs) = k² S(ω; Hs) for fixed Tp and γ (definition of every two-parameter form), to 1e-10 relative,
    and 1e-12 of the peak where the density underflows to denormal numbers far in the low-frequency tail."""
    w = np.linspace(0.05, 4.0, 50)
    for make in (lambda h: Jonswap(hs=h, tp=tp, gamma=gamma), lambda h: PiersonMoskowitz(hs=h, tp=tp),
                 lambda h: Issc(hs=h, tp=tp), lambda h: JonswapIttc(hs=h, tp=tp)):
        expected = factor**2 * make(hs).density(w)
        np.testing.assert_allclose(make(factor * hs).density(w), expected, rtol=1e-10, atol=1e-12 * expected.max())


@settings(max_examples=30, deadline=None)
@given(tp=tp_values, gamma=gammas, scale=st.floats(0.3, 3.0))
def test_shape_invariant_in_omega_tp(tp, gamma, scale):
    """S(ω; Tp)/(Hs² Tp) depends on ω·Tp only: S(ω/k; k Tp) = k S(ω; Tp) (dimensional analysis)."""
    x = np.linspace(0.5, 30.0, 60)  # ω·Tp
    for make in (lambda t: Jonswap(hs=1.0, tp=t, gamma=gamma), lambda t: PiersonMoskowitz(hs=1.0, tp=t),
                 lambda t: JonswapIttc(hs=1.0, tp=t)):
        np.testing.assert_allclose(make(scale * tp).density(x / (scale * tp)), scale * make(tp).density(x / tp),
                                   rtol=1e-10)


@settings(max_examples=25, deadline=None)
@given(hs=hs_values, tp=tp_values)
def test_torsethaugen_hs_recovered(hs, tp):
    """Torsethaugen: 4√m0 = Hs within 0.5 % over Hs 0.2–15 m, Tp 3–25 s (WAFO normalisation cut at 6 ωp)."""
    m0 = Torsethaugen(hs=hs, tp=tp).moments((0,))[0]
    assert 4 * np.sqrt(m0) == pytest.approx(hs, rel=5e-3)


def test_batched_parameters_equal_single_spectra():
    """A batched spectrum's density and moments equal those of the individual spectra (1e-12)."""
    hs = np.array([1.0, 3.0, 6.0, 9.0])
    tp = np.array([6.0, 9.0, 12.0, 15.0])
    w = np.linspace(0.1, 3.0, 40)
    for cls, extra in ((Jonswap, {}), (PiersonMoskowitz, {}), (Torsethaugen, {}), (JonswapIttc, {})):
        batch = cls(hs=hs, tp=tp, **extra)
        singles = [cls(hs=h, tp=t, **extra) for h, t in zip(hs, tp, strict=True)]
        assert batch.batch_shape == (4,)
        np.testing.assert_allclose(batch.density(w), [s.density(w) for s in singles], rtol=1e-12)
        np.testing.assert_allclose(batch.moments((0, 1, 2)), np.array([s.moments((0, 1, 2)) for s in singles]).T,
                                   rtol=1e-12)
    oh = OchiHubble(hs=hs, par=3)
    np.testing.assert_allclose(oh.density(w), [OchiHubble(hs=h, par=3).density(w) for h in hs], rtol=1e-12)
    np.testing.assert_allclose(oh.tp, [OchiHubble(hs=h, par=3).tp for h in hs], rtol=1e-12)


def test_ochi_hubble_peak_period_is_global_maximum():
    """ochi_hubble.tp is the period of the global maximum of S (dense-grid check, rtol 1e-4)."""
    s = OchiHubble(hs=4.0, par=0)
    w = np.linspace(0.2, 2.5, 200001)
    assert s.tp == pytest.approx(2 * np.pi / w[np.argmax(s.density(w))], rel=1e-4)
