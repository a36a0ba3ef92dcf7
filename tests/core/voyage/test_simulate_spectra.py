"""Voyage simulation on 2-D spectra met along the track (spectral hindcasts: WW3 points, ERA5 grids).

References:
- Brute force: for every departure and 3-hour sample, the record's spectrum at the nearest site (geodesic) is
  blended linearly in time by hand, turned into a sea state with ``SeaState.from_wavespectra`` and handed to
  ``response_moments`` at the ship's heading and speed; each criterion's utilisation. The simulation must
  equal it to rounding (1e-9): it makes the same sums, in one kernel call per sample.
- A second method: a spectral record built from a parametric sea (JONSWAP γ 3.3, cos-2s s = 10) against the
  bulk path (unit-Hs tables of the same model). Agreement within 2 %: the tables' interpolation (≤ 0.6 %,
  test_simulate.py) plus the spectral record's 10° direction and 0.005 Hz frequency bins.
  The same check with the waves coming from the West and the ship steering East (following seas) pins the
  direction convention end to end.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import xarray as xr

import seakeep_core as sk
from seakeep_core.conventions import heading_from_course_deg
from seakeep_core.errors import InputError
from seakeep_core.metocean import canonicalise
from seakeep_core.metocean._spectra import spectra_along_track
from seakeep_core.voyage import Route, simulate
from seakeep_core.waves import read_spectra
from seakeep_core.waves._wavespectra import make_dataset

SPEED_KN = 8.0


@pytest.fixture(scope="module")
def ww3(data_dir):
    return read_spectra(data_dir / "waves/spectra/wavespectra/ww3file.nc")


def _nearest_site(ds, lat, lon):
    from pyproj import Geod

    lats = np.asarray(ds["latitude"].values, dtype=float).reshape(-1, ds.sizes["site"])[0]
    lons = np.asarray(ds["longitude"].values, dtype=float).reshape(-1, ds.sizes["site"])[0]
    d = Geod(ellps="WGS84").inv(np.full(lats.size, lon), np.full(lats.size, lat), lons, lats)[2]
    return int(np.argmin(d))


def _brute_force(route, ds, transfers, pack, departures):
    track = route.track(3 * 3600.0)
    psi = heading_from_course_deg(track["course_deg"])
    grid = ds["time"].values.astype("datetime64[s]").astype(np.int64)
    out = np.zeros((departures.size, len(pack)))
    for d, dep in enumerate(departures):
        for k, elapsed in enumerate(track["elapsed"]):
            t = (dep + np.timedelta64(round(elapsed), "s")).astype(np.int64)
            i = min(int(np.searchsorted(grid, t, side="right")) - 1, grid.size - 2)
            w = (t - grid[i]) / (grid[i + 1] - grid[i])
            site = _nearest_site(ds, track["lat_deg"][k], track["lon_deg"][k])
            efth = (1 - w) * ds["efth"].isel(time=i, site=site) + w * ds["efth"].isel(time=i + 1, site=site)
            sea = sk.SeaState.from_wavespectra(efth.to_dataset(name="efth"))
            m = sk.response_moments(transfers, sea, ship_heading=float(psi[k]), speed=SPEED_KN * sk.conventions.KNOT,
                                    energy_tolerance=1.0)
            for c, crit in enumerate(pack):
                mom = {int(o): np.squeeze(m.sel(response=crit.response, order=o).values) for o in m["order"].values}
                out[d, c] = max(out[d, c], float(crit.utilisation(mom)))
    return out


def test_ww3_points_match_brute_force(ww3, barge_transfers, small_pack):
    """Spectra at WW3 output points (Bay of Bengal sample, 2 sites, 12-hourly): equal to the brute force (1e-9)."""
    route = Route([(20.3, 92.4), (19.5, 91.8)], speed_kn=SPEED_KN, name="between the sites")
    departures = np.arange("2014-12-01T00", "2014-12-04T12", np.timedelta64(9, "h"), dtype="datetime64[s]")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)  # the WW3 sample's tail beyond 3 rad/s
        result = simulate(route, ww3, barge_transfers, small_pack, departures=departures, chunk_size=3)
        expected = _brute_force(route, ww3, barge_transfers, small_pack, departures)
    np.testing.assert_allclose(result["criterion_max_utilisation"].values, expected, rtol=1e-9)
    assert result.attrs["partitions"] == "2-D spectra"
    assert np.all(result["worst_hs"].values > 0)


def test_energy_outside_the_transfers_is_reported_once(ww3, short_transfers, small_pack):
    """The WW3 sample reaches 0.5 Hz (3.1 rad/s), beyond the barge's transfers cut at 1.6 rad/s: one warning."""
    route = Route([(20.3, 92.4), (19.5, 91.8)], speed_kn=SPEED_KN)
    departures = np.array(["2014-12-01T00", "2014-12-02T00"], dtype="datetime64[s]")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        simulate(route, ww3, short_transfers, small_pack, departures=departures)
    outside = [w for w in caught if "outside the transfers' frequency range" in str(w.message)]
    assert len(outside) == 1


def _parametric(hs, tp, wave_from_deg, lat, lon, time):
    """A spectral record (ERA5-like lat/lon grid) and the bulk record of one JONSWAP + cos-2s sea per time."""
    freq = np.arange(0.03, 0.6, 0.005)  # Hz
    dirs = np.arange(5.0, 360.0, 10.0)  # nautical coming-from
    omega = 2 * np.pi * freq
    theta = sk.conventions.direction_from_wave_from_deg(dirs)
    theta0 = sk.conventions.direction_from_wave_from_deg(wave_from_deg)
    spreading = sk.spreading("cos2s", s=10.0)
    efth = np.empty((time.size, lat.size, lon.size, freq.size, dirs.size))
    for k in range(time.size):
        s = sk.spectrum("jonswap", hs=hs[k], tp=tp, gamma=3.3).density(omega)  # m²·s/rad
        e = s[:, None] * spreading.density(theta[None, :] - theta0)  # m²·s/rad²
        efth[k] = e * 2 * np.pi * np.pi / 180.0  # → m²/Hz/deg
    spectra = make_dataset(efth, freq, dirs, ("time", "latitude", "longitude"),
                           {"time": (("time",), time), "latitude": (("latitude",), lat),
                            "longitude": (("longitude",), lon)})
    shape = (time.size, lat.size, lon.size)
    bulk = xr.Dataset({"swh": (("time", "latitude", "longitude"), np.broadcast_to(hs[:, None, None], shape).copy(),
                               {"units": "m"}),
                       "pp1d": (("time", "latitude", "longitude"), np.full(shape, tp), {"units": "s"}),
                       "mwd": (("time", "latitude", "longitude"), np.full(shape, float(wave_from_deg)),
                               {"units": "degree true"})},
                      coords={"time": time, "latitude": lat, "longitude": lon})
    return spectra, canonicalise(bulk, source="era5")


@pytest.mark.parametrize(("wave_from_deg", "waypoints"), [(300.0, [(57.0, 1.0), (54.0, -1.0)]),
                                                          (270.0, [(55.0, -3.0), (55.0, 1.0)])])
def test_parametric_record_equals_the_bulk_path(wave_from_deg, waypoints, barge_transfers, small_pack):
    """The same sea as 2-D spectra and as bulk parameters: the two paths agree within 2 %.

    The second case has waves from the West and the ship steering East: following seas on both paths.
    """
    time = np.arange("2001-01-01", "2001-01-04", np.timedelta64(3, "h"), dtype="datetime64[s]")
    hs = 2.0 + 1.5 * np.sin(np.arange(time.size) / 4.0)
    lat, lon = np.arange(53.0, 58.5, 0.5), np.arange(-4.0, 2.5, 0.5)
    spectra, bulk = _parametric(hs, 9.0, wave_from_deg, lat, lon, time)
    route = Route(waypoints, speed_kn=SPEED_KN)
    departures = np.arange("2001-01-01", "2001-01-02T12", np.timedelta64(6, "h"), dtype="datetime64[s]")
    models = {"": sk.voyage.SeaModel("jonswap", {"gamma": 3.3}, sk.spreading("cos2s", s=10.0))}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        a = simulate(route, spectra, barge_transfers, small_pack, departures=departures)
        b = simulate(route, bulk, barge_transfers, small_pack, departures=departures, sea_models=models)
    np.testing.assert_allclose(a["criterion_max_utilisation"].values, b["criterion_max_utilisation"].values,
                               rtol=0.02)
    np.testing.assert_allclose(a["worst_hs"].values, b["worst_hs"].values, rtol=0.02)


def test_spectral_track_errors(ww3):
    """Samples far from every site, outside the record's time, or a record without time: clear errors."""
    t = np.array([["2014-12-01T03"]], dtype="datetime64[s]")
    with pytest.raises(InputError, match="nm from the nearest spectral site"):
        spectra_along_track(ww3, [10.0], [80.0], t)
    with pytest.raises(InputError, match="does not cover time"):
        spectra_along_track(ww3, [19.9], [92.0], np.array([["2015-01-01"]], dtype="datetime64[s]"))
    with pytest.raises(InputError, match="no 'time' dim"):
        spectra_along_track(ww3.isel(time=0), [19.9], [92.0], t)


def test_executor_equals_serial_on_spectra(ww3, barge_transfers, small_pack):
    """Chunks run on a process pool give the serial result exactly (the chunk payload pickles)."""
    from concurrent.futures import ProcessPoolExecutor

    route = Route([(20.3, 92.4), (19.5, 91.8)], speed_kn=SPEED_KN)
    departures = np.arange("2014-12-01T00", "2014-12-04T12", np.timedelta64(6, "h"), dtype="datetime64[s]")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        serial = simulate(route, ww3, barge_transfers, small_pack, departures=departures, chunk_size=4)
        with ProcessPoolExecutor(max_workers=2) as pool:
            parallel = simulate(route, ww3, barge_transfers, small_pack, departures=departures, chunk_size=4,
                                executor=pool)
    np.testing.assert_array_equal(serial["utilisation"].values, parallel["utilisation"].values)
