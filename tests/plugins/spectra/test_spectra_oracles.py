"""Spectra against published values and closed forms.

Oracles: shared/reference/data/spectrum_test_oracles_from_public_code.csv (WAFO unit tests and
docstrings, 8 significant digits; the `jonswap` crate README example); closed-form moments of
A ω⁻⁵ exp(−B ω⁻⁴); scipy.integrate.quad as an independent integrator.
"""

from __future__ import annotations

import csv

import numpy as np
import pytest
from scipy.integrate import quad
from seakeep_spectra import Bretschneider, Jonswap, JonswapIttc, OchiHubble, PiersonMoskowitz, Torsethaugen

import seakeep_core

ORACLE_CSV = "reference/spectrum_test_oracles_from_public_code.csv"


def _oracles(data_dir):
    with open(data_dir / ORACLE_CSV) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    return [dict(zip(rows[0], r, strict=True)) for r in rows[1:]]


def _wafo(data_dir, model_prefix):
    return [(float(r["w_rad_s"]), float(r["S_or_value"])) for r in _oracles(data_dir)
            if r["source"] == "WAFO" and r["model"].startswith(model_prefix) and r["w_rad_s"]]


def test_bretschneider_matches_wafo(data_dir):
    """WAFO Bretschneider(Hm0=6.5, Tp=10) at ω = 0…3 rad/s, printed to 8 decimals: rtol 1e-7 or 5e-9 absolute."""
    s = Bretschneider(hs=6.5, tp=10.0)
    for w, expected in _wafo(data_dir, "Bretschneider"):
        assert s.density(w) == pytest.approx(expected, rel=1e-7, abs=5e-9)


def test_jonswap_gamma_one_is_wafo_bretschneider(data_dir):
    """WAFO Jonswap(Hm0=7, Tp=11, γ=1) (= Bretschneider): rtol 1e-7; our A_γ(1) = 1."""
    s = Jonswap(hs=7.0, tp=11.0, gamma=1.0)
    for w, expected in _wafo(data_dir, "Jonswap gamma=1"):
        assert s.density(w) == pytest.approx(expected, rel=1e-7, abs=5e-9)


def test_torsethaugen_matches_wafo(data_dir):
    """WAFO Torsethaugen(Hm0=7, Tp=11), total and its wind/swell parts at ω = 1: rtol 1e-7."""
    s = Torsethaugen(hs=7.0, tp=11.0)
    for w, expected in _wafo(data_dir, "Torsethaugen (WAFO"):
        assert s.density(w) == pytest.approx(expected, rel=1e-7, abs=5e-9)
    (w_wind, wind), = _wafo(data_dir, "Torsethaugen wind")
    (w_swell, swell), = _wafo(data_dir, "Torsethaugen swell")
    assert s.part_density("wind", np.array([w_wind]))[0] == pytest.approx(wind, rel=1e-7)
    assert s.part_density("swell", np.array([w_swell]))[0] == pytest.approx(swell, rel=1e-7)


def test_ochi_hubble_matches_wafo(data_dir):
    """WAFO OchiHubble(par=2, Hm0=7) at ω = 1, 2, 3: rtol 1e-7."""
    s = OchiHubble(hs=7.0, par=2)
    for w, expected in _wafo(data_dir, "OchiHubble"):
        assert s.density(w) == pytest.approx(expected, rel=1e-7, abs=5e-9)


def test_ochi_hubble_table_equals_reference_csv(data_dir):
    """The family table in the plugin is the one in ochi_hubble_1976_parameters.csv (exactly)."""
    from seakeep_spectra._ochi_hubble import FAMILY

    with open(data_dir / "reference/ochi_hubble_1976_parameters.csv") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))][1:]
    np.testing.assert_array_equal(FAMILY, np.array([[float(v) for v in r[1:]] for r in rows]))


def test_cos2s_peak_matches_wafo(data_dir):
    """WAFO cos-2s, s = 15: D(0) = 1.10168934 (rtol 1e-8)."""
    (value,) = [float(r["S_or_value"]) for r in _oracles(data_dir) if r["model"].startswith("Spreading")]
    assert seakeep_core.spreading("cos2s", s=15).density(0.0) == pytest.approx(value, rel=1e-8)


def test_jonswap_crate_example(data_dir):
    """`jonswap` crate README (Hs 2.5 m, Tp 7 s, γ per DNV): γ = 1.932 (3 decimals printed);
    m0 = 0.3897 m² (4 digits; ours is the exact integral, theirs a 200-harmonic sum: rtol 2e-4);
    m2 = 0.5635: their discretisation truncates the ω⁻¹ tail of ω² S, so only 1 % agreement is
    expected (m4 = 2.5620 is a cut-off artefact: the exact m4 of an ω⁻⁵ spectrum is infinite)."""
    oracle = {r["quantity"].split()[0]: float(r["S_or_value"]) for r in _oracles(data_dir)
              if r["source"] == "jonswap crate"}
    s = Jonswap(hs=2.5, tp=7.0)
    assert s.gamma == pytest.approx(oracle["gamma"], abs=5e-4)
    m0, m2, m4 = s.moments((0, 2, 4))
    assert m0 == pytest.approx(oracle["m0"], rel=2e-4)
    assert 4 * np.sqrt(m0) == pytest.approx(oracle["Hm0"], rel=2e-4)
    assert m2 == pytest.approx(oracle["m2"], rel=1e-2)
    assert np.isinf(m4)


@pytest.mark.parametrize("gamma", [1.0, 2.0, 3.3, 5.0, 7.0])
def test_jonswap_moments_against_quad(gamma):
    """Shape-integral moments m0, m1, m2, m3 against scipy quad of S(ω) ωⁿ (rtol 1e-8)."""
    s = Jonswap(hs=3.0, tp=9.0, gamma=gamma)
    for n, m in zip(range(4), s.moments((0, 1, 2, 3)), strict=True):
        wp = 2 * np.pi / 9.0
        ref = sum(quad(lambda w, n=n: s.density(w) * w**n, a, b, limit=200, epsabs=0)[0]
                  for a, b in ((0.2 * wp, wp), (wp, 4 * wp), (4 * wp, 60 * wp), (60 * wp, np.inf)))
        assert m == pytest.approx(ref, rel=1e-8)


@pytest.mark.parametrize(("gamma", "expected"), [(2.0, 0.9978), (3.3, 1.0024)])
def test_dnv_normalisation_error(gamma, expected):
    """criteria.md §4.1: with A_γ = 1 − 0.287 ln γ, 16 m0/Hs² = 0.9978 (γ=2), 1.0024 (γ=3.3) (±1e-4);
    the exact normalisation makes it 1 (1e-12)."""
    assert 16 * Jonswap(hs=1.0, tp=10.0, gamma=gamma).moments((0,))[0] == pytest.approx(expected, abs=1e-4)
    exact = Jonswap(hs=1.0, tp=10.0, gamma=gamma, normalisation="exact")
    assert 16 * exact.moments((0,))[0] == pytest.approx(1.0, abs=1e-12)


def test_pm_closed_form_moments_and_hs():
    """PM: m0 = Hs²/16 exactly, and the closed-form m1, m2 equal the base-class numerical integral (1e-7)."""
    s = PiersonMoskowitz(hs=4.0, tp=11.0)
    closed = s.moments((0, 1, 2))
    assert closed[0] == pytest.approx(1.0, rel=1e-14)
    np.testing.assert_allclose(seakeep_core.Spectrum.moments(s, (0, 1, 2)), closed, rtol=1e-7)
    assert np.isinf(s.moments((4,))[0])


def test_ittc_forms_normalisation():
    """criteria.md §4.2: 16 m0/Hs² = 1.0015 for ISSC 173/691 and 1.0011 for ITTC JONSWAP 155/944 (±1e-4)."""
    issc = seakeep_core.spectrum("issc", hs=1.0, t1=8.0)
    assert 16 * issc.moments((0,))[0] == pytest.approx(1.0015, abs=1e-4)
    assert 16 * JonswapIttc(hs=1.0, t1=8.0).moments((0,))[0] == pytest.approx(1.0011, abs=1e-4)
    # closed forms against the base-class numerical integral
    np.testing.assert_allclose(seakeep_core.Spectrum.moments(issc, (0, 1, 2)), issc.moments((0, 1, 2)), rtol=1e-7)
    ittc = JonswapIttc(hs=1.0, t1=8.0)
    np.testing.assert_allclose(seakeep_core.Spectrum.moments(ittc, (0, 1, 2)), ittc.moments((0, 1, 2)), rtol=1e-6)


def test_torsethaugen_and_ochi_hubble_total_hs():
    """Total Hs: Ochi–Hubble m0 = (H1² + H2²)/16 exactly (closed form, 1e-12; and vs numerical 1e-7);
    Torsethaugen 4√m0 within 0.5 % of Hs (WAFO normalises the γ > 1 part only up to 6 ωp)."""
    oh = OchiHubble(hs=5.0, par=0)
    assert oh.moments((0,))[0] == pytest.approx((oh.hs1**2 + oh.hs2**2) / 16, rel=1e-12)
    assert oh.hs == pytest.approx(5.0 * np.hypot(0.84, 0.54))
    np.testing.assert_allclose(seakeep_core.Spectrum.moments(oh, (0, 1, 2)), oh.moments((0, 1, 2)), rtol=1e-7)
    for hs, tp in [(2.0, 5.0), (7.0, 11.0), (4.0, 16.0), (10.0, 14.0)]:
        m0 = Torsethaugen(hs=hs, tp=tp).moments((0,))[0]
        assert 4 * np.sqrt(m0) == pytest.approx(hs, rel=5e-3)
