"""The synthetic hindcast: reproducible, persistent, coherent, seasonal, and read like a real ERA5 file.

References: the model of seakeep_core/metocean/_synthetic.py (its docstring): AR(1) persistence
ρ(Δt) = exp(−Δt/τ) of the driving field; stationary plane-wave field coherent over the chosen
wavelengths; seasonal modulation peaking mid-January north of the equator; the stored Tm−1,0/Tp ratios
equal the sea models' spectra integrated by quadrature (1e-3).
"""

from __future__ import annotations

import numpy as np
import pytest

import seakeep_core as sk
from seakeep_core.metocean import canonicalise, synthetic_hindcast
from seakeep_core.metocean._synthetic import TM10_OVER_TP_JONSWAP, TM10_OVER_TP_SWELL
from seakeep_core.voyage._table import period_ratio


@pytest.fixture(scope="module")
def one_year():
    time = np.arange("2001-01-01", "2002-01-01", np.timedelta64(3, "h"), dtype="datetime64[s]")
    return synthetic_hindcast(np.arange(40.0, 61.0, 5.0), np.arange(-30.0, 1.0, 5.0), time, seed=11)


def test_reproducible_and_era5_layout(one_year):
    again = synthetic_hindcast(one_year.latitude.values, one_year.longitude.values,
                               one_year.time.values.astype("datetime64[s]"), seed=11)
    np.testing.assert_array_equal(again.swh.values, one_year.swh.values)
    ds = canonicalise(one_year)
    assert {"hs", "tp", "dir", "hs_wind", "tm10_wind", "hs_swell", "tm10_swell"} <= set(ds.data_vars)
    np.testing.assert_allclose(ds.hs.values ** 2, ds.hs_wind.values ** 2 + ds.hs_swell.values ** 2, rtol=1e-5)
    assert "SYNTHETIC" in one_year.attrs["title"]


def test_persistence_decays_with_lag(one_year):
    x = np.log(one_year.shww.values[:, 2, 3])
    x = x - x.mean()

    def acf(lag):
        return float(np.mean(x[:-lag] * x[lag:]) / np.mean(x * x))

    r3h, r1d, r5d = acf(1), acf(8), acf(40)
    assert r3h > 0.85 > r1d > r5d
    assert r1d == pytest.approx(np.exp(-24.0 / 30.0), abs=0.2)  # τ = 30 h for the wind sea, sampling noise


def test_spatial_coherence_and_seasons(one_year):
    hs = one_year.swh.values
    near = np.corrcoef(hs[:, 2, 3], hs[:, 2, 4])[0, 1]
    far = np.corrcoef(hs[:, 0, 0], hs[:, 4, 6])[0, 1]
    assert near > 0.8 and near > far
    month = one_year.time.dt.month.values
    assert hs[month == 1].mean() > 1.4 * hs[month == 7].mean()


def test_stored_period_ratios_match_the_sea_models():
    wind = lambda hs, tp: sk.spectrum("jonswap", hs=hs, tp=tp, gamma=3.3)  # noqa: E731
    swell = lambda hs, tp: sk.spectrum("jonswap", hs=hs, tp=tp, gamma=5.0)  # noqa: E731
    assert period_ratio(wind, "tm10") == pytest.approx(TM10_OVER_TP_JONSWAP, abs=1e-3)
    assert period_ratio(swell, "tm10") == pytest.approx(TM10_OVER_TP_SWELL, abs=1e-3)
    pm = lambda hs, tp: sk.spectrum("pierson_moskowitz", hs=hs, tp=tp)  # noqa: E731
    assert period_ratio(pm, "t02") == pytest.approx(0.7104, abs=1e-3)  # Tz/Tp of PM (DNV-RP-C205)
    assert period_ratio(pm, "t01") == pytest.approx(0.7718, abs=1e-3)  # T1/Tp of PM (DNV-RP-C205)
