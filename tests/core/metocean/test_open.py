"""Canonical import of hindcast/forecast files: names, units and the one direction convention.

References: the providers' parameter tables (decision-layer notes §2.1–2.4): ERA5 and CMEMS bulk
directions are *from*, clockwise from true North; WW3's ``fp`` is a frequency [Hz]. A person can check
the conversion: a swell from the West (270°) travels East, θ = 0 in seakeep's earth frame (x East,
counter-clockwise); a ship steering 090° in it has following seas, β = θ − ψ = 0.
The real file is the CMEMS + GFS Baltic extract of tests/data/metocean (SOURCES.md).
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from seakeep_core.conventions import direction_from_wave_from_deg, heading_from_course_deg, wave_from_deg_true
from seakeep_core.errors import InputError
from seakeep_core.metocean import along_track, canonicalise, open_metocean


def _grid(**variables):
    time = np.arange("2020-01-01", "2020-01-02", np.timedelta64(3, "h"), dtype="datetime64[ns]")
    shape = (time.size, 2, 3)
    data = {name: (("time", "latitude", "longitude"), np.full(shape, value, dtype=float), attrs)
            for name, (value, attrs) in variables.items()}
    return xr.Dataset(data, coords={"time": time, "latitude": [50.0, 51.0], "longitude": [0.0, 1.0, 2.0]})


def test_compass_conversions_a_person_can_check():
    assert direction_from_wave_from_deg(270.0) == pytest.approx(0.0, abs=1e-12)  # from the West → towards East
    assert direction_from_wave_from_deg(0.0) == pytest.approx(1.5 * np.pi)  # from the North → towards South
    assert heading_from_course_deg(90.0) == pytest.approx(0.0, abs=1e-12)
    beta = direction_from_wave_from_deg(270.0) - heading_from_course_deg(90.0)
    assert np.mod(beta, 2 * np.pi) == pytest.approx(0.0, abs=1e-12)  # following seas
    beta_head = np.mod(direction_from_wave_from_deg(90.0) - heading_from_course_deg(90.0), 2 * np.pi)
    assert beta_head == pytest.approx(np.pi)  # steering into waves from the East: head seas
    np.testing.assert_allclose(wave_from_deg_true(direction_from_wave_from_deg([0.0, 45.0, 270.0, 359.0])),
                               [0.0, 45.0, 270.0, 359.0], atol=1e-9)


def test_real_cmems_file(data_dir):
    path = data_dir / "metocean" / "cmems_gfs_baltic_2023-07-20.nc"
    ds = open_metocean(path)
    raw = xr.open_dataset(path)
    assert set(ds.data_vars) == {"hs", "tp", "dir"}
    np.testing.assert_allclose(ds.hs.values, raw.VHM0.values)
    np.testing.assert_allclose(ds.tp.values, raw.VTPK.values)
    np.testing.assert_allclose(ds.dir.values, np.mod(np.deg2rad(90.0 - raw.VMDR.values - 180.0), 2 * np.pi),
                               atol=1e-12)
    assert ds.dir.attrs["units"] == "rad" and ds.dir.attrs["source_variable"] == "VMDR"
    assert ds.hs.attrs["units"] == "m" and "significant" in ds.hs.attrs["long_name"]


def test_era5_partitions_and_cds_names():
    ds = canonicalise(_grid(p140229=(3.0, {"units": "m"}), mwd=(270.0, {"units": "Degree true"}),
                            pp1d=(9.0, {"units": "s"}), shww=(2.0, {"units": "m"}),
                            mdww=(0.0, {"units": "degrees"}), mpww=(5.0, {"units": "s"}),
                            shts=(1.5, {"units": "m"}), mdts=(270.0, {"units": "degrees"}),
                            mpts=(11.0, {"units": "s"})))
    assert {"hs", "tp", "dir", "hs_wind", "dir_wind", "tm10_wind", "hs_swell", "dir_swell", "tm10_swell"} \
        <= set(ds.data_vars)
    assert float(ds.dir_swell[0, 0, 0]) == pytest.approx(0.0, abs=1e-6)  # swell from the West travels East
    assert float(ds.dir_wind[0, 0, 0]) == pytest.approx(1.5 * np.pi)  # wind sea from the North goes South


def test_ww3_frequency_and_to_direction():
    ds = canonicalise(_grid(hs=(2.0, {"units": "m"}), fp=(0.1, {"units": "s-1"}),
                            dir=(90.0, {"units": "degree", "standard_name": "sea_surface_wave_to_direction"})))
    assert float(ds.tp[0, 0, 0]) == pytest.approx(10.0)
    assert float(ds.dir[0, 0, 0]) == pytest.approx(0.0, abs=1e-6)  # travelling towards the East


def test_user_alias_and_longitudes_wrapped():
    raw = _grid(waveheight=(1.0, {"units": "m"}), period=(8.0, {"units": "s"}), wdir=(0.0, {"units": "deg"}))
    raw = raw.assign_coords(longitude=[358.0, 359.0, 360.5])
    ds = canonicalise(raw, aliases={"waveheight": "hs", "period": "tp", "wdir": {"canonical": "dir",
                                                                              "direction": "to"}})
    np.testing.assert_allclose(ds.lon.values, [-2.0, -1.0, 0.5])
    assert float(ds.dir[0, 0, 0]) == pytest.approx(0.5 * np.pi)


@pytest.mark.parametrize(("variables", "match"), [
    ({"temperature": (1.0, {"units": "K"})}, "no significant wave height found; tried swh, p140229, VHM0"),
    ({"swh": (1.0, {"units": "ft"}), "pp1d": (8.0, {"units": "s"})}, "units 'ft'"),
    ({"swh": (1.0, {"units": "m"})}, "hs has no period"),
    ({"swh": (1.0, {"units": "m"}), "pp1d": (8.0, {"units": "min"})}, "expected seconds"),
])
def test_bad_variables_name_what_was_tried(variables, match):
    with pytest.raises(InputError, match=match):
        canonicalise(_grid(**variables), source="file.nc")


def test_unsorted_and_duplicate_times_name_the_step():
    raw = _grid(swh=(1.0, {"units": "m"}), pp1d=(8.0, {"units": "s"}))
    times = raw.time.values.copy()
    times[3] = times[2]
    with pytest.raises(InputError, match=r"time step 3 .* is a duplicate"):
        canonicalise(raw.assign_coords(time=times))
    with pytest.raises(InputError, match="not increasing"):
        canonicalise(raw.isel(time=[0, 2, 1]))


def test_along_track_time_interpolation_and_direction_wrap():
    raw = _grid(swh=(1.0, {"units": "m"}), pp1d=(8.0, {"units": "s"}), mwd=(0.0, {"units": "degree"}))
    raw["swh"][1] = 3.0
    raw["mwd"][0] = 350.0  # from 350° at 00 h, from 10° at 03 h: halfway is from 0°
    raw["mwd"][1] = 10.0
    ds = canonicalise(raw)
    times = np.array([["2020-01-01T01:30", "2020-01-01T00:00"]], dtype="datetime64[s]")
    out = along_track(ds, [50.2, 50.9], [0.1, 1.8], times)
    assert float(out.hs[0, 0]) == pytest.approx(2.0)
    assert float(out.hs[0, 1]) == pytest.approx(1.0)
    assert wave_from_deg_true(float(out.dir[0, 0])) == pytest.approx(0.0, abs=1e-9)
    with pytest.raises(InputError, match="leaves the hindcast's grid"):
        along_track(ds, [50.0, 53.0], [0.0, 0.0], times)
    with pytest.raises(InputError, match="does not cover time 2020-01-02T06"):
        along_track(ds, [50.0], [0.0], np.array(["2020-01-02T06:00"], dtype="datetime64[s]"))
    gappy = ds.isel(time=[0, 1, 5, 6])
    with pytest.raises(InputError, match="gap of 43200 seconds"):
        along_track(gappy, [50.0], [0.0], np.array(["2020-01-01T08:00"], dtype="datetime64[s]"))
    land = ds.copy()
    land["hs"] = land.hs.where(land.lon < 1.5)
    with pytest.raises(InputError, match=r"no valid hs \(land or missing\) at sample 1"):
        along_track(land, [50.2, 50.9], [0.1, 1.8], times)
