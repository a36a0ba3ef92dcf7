"""The nearest spectral site of many positions (the spherical screen before the WGS-84 geodesics) against brute
force: pyproj's geodesic distance to every site, argmin. Exact (same index, or an equally distant site)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from pyproj import Geod

from seakeep_core.metocean._spectra import _nearest_sites

GEOD = Geod(ellps="WGS84")


def _brute(lat_s, lon_s, lat, lon):
    n, m = lat.size, lat_s.size
    _, _, d = GEOD.inv(np.repeat(lon, m), np.repeat(lat, m), np.tile(lon_s, n), np.tile(lat_s, n))
    return d.reshape(n, m)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), m=st.integers(1, 60), spread=st.sampled_from([0.01, 1.0, 90.0]))
def test_nearest_site_equals_brute_force(seed, m, spread):
    """Sites clustered within ``spread`` degrees (near-ties at 0.01°) or spread over the globe, positions anywhere
    (poles, antimeridian): the chosen site is at the brute-force minimum geodesic distance (1e-6 m)."""
    rng = np.random.default_rng(seed)
    centre = rng.uniform(-70, 70), rng.uniform(-180, 180)
    lat_s = np.clip(centre[0] + spread * rng.uniform(-1, 1, m), -89.9, 89.9)
    lon_s = centre[1] + spread * rng.uniform(-1, 1, m)
    lat, lon = rng.uniform(-89.9, 89.9, 300), rng.uniform(-180, 180, 300)
    got = _nearest_sites(lat_s, lon_s, lat, lon, 1e9)
    d = _brute(lat_s, lon_s, lat, lon)
    np.testing.assert_allclose(d[np.arange(lat.size), got], d.min(axis=1), rtol=0, atol=1e-6)


def test_many_equidistant_sites_are_all_weighed():
    """A position at the centre of a ring of 24 sites 1° away (all within the spherical screen's margin, more than
    the k-d tree's first few): the chosen site is still the geodesically nearest of all 24 (1e-6 m)."""
    bearing = np.deg2rad(np.arange(24) * 15.0)
    lat_s, lon_s = 50.0 + np.cos(bearing), -20.0 + np.sin(bearing) / np.cos(np.deg2rad(50.0))
    lat, lon = np.array([50.0, 50.001]), np.array([-20.0, -20.0])
    got = _nearest_sites(lat_s, lon_s, lat, lon, 1e9)
    d = _brute(lat_s, lon_s, lat, lon)
    np.testing.assert_allclose(d[np.arange(2), got], d.min(axis=1), rtol=0, atol=1e-6)
