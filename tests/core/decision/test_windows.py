"""Weather windows on hand-made forecasts whose answers are known, forecast files, and bad forecasts.

The transfers are flat in frequency (|H| = 1 or 2 − cos β), so the RMS response is exactly Hs/4 · |H| and
an RMS criterion of 0.5 m is met iff Hs · |H| ≤ 2 m: the acceptable steps and the windows follow by hand.
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from seakeep_core import InputError, SeaState
from seakeep_core.criteria import Rms
from seakeep_core.decision import plot_windows, read_forecast, weather_windows, windows_table
from seakeep_core.waves._wavespectra import make_dataset

OMEGA = np.linspace(0.3, 2.0, 18)
HEADING = np.deg2rad(np.arange(0.0, 360.0, 15.0))
CRITERION = Rms(response="z", allowable=0.5, id="z_rms", response_units="m")
T0 = np.datetime64("2026-01-05T00:00:00")
HOURS = np.timedelta64(3600, "s")


def transfer(heading_shape):
    values = np.ones((OMEGA.size, 1)) * heading_shape(HEADING)[None, :] + 0j
    return xr.DataArray(values, dims=("omega", "heading"), coords={"omega": OMEGA, "heading": HEADING},
                        attrs={"label": "z", "units": "m", "g": 9.81, "water_depth": np.inf})


def forecast(hs, theta, step_h=3):
    """Long-crested steps on the transfer's grid: variance Hs²/16 spread over ω at direction θ (exact m0)."""
    hs, theta = np.asarray(hs, float), np.broadcast_to(np.asarray(theta, float), np.shape(hs))
    direction = np.deg2rad(np.arange(0.0, 360.0, 90.0))
    shape = np.exp(-((OMEGA - 0.8) / 0.3) ** 2)
    variance = np.zeros((hs.size, OMEGA.size, direction.size))
    for s, (h, th) in enumerate(zip(hs, theta, strict=True)):
        variance[s, :, int(np.argmin(np.abs(direction - th)))] = h**2 / 16 * shape / shape.sum()
    times = T0 + np.arange(hs.size) * step_h * HOURS
    return SeaState(OMEGA, direction, variance, parameters={"time": times})


def test_windows_from_a_hand_made_forecast():
    """Hs per 3 h step [1, 1.6, 3, 1, 1, 1, 1, 2.5, 1, 1], limit 2 m, 9 h operation: the only window is steps
    3–6 (03 Jan 09:00 to 21:00, 12 h), latest start 12:00; steps 0–1 and 8–9 are workable but too short."""
    hs = [1.0, 1.6, 3.0, 1.0, 1.0, 1.0, 1.0, 2.5, 1.0, 1.0]
    calls = []
    ds = weather_windows([transfer(np.ones_like)], [CRITERION], forecast(hs, 0.0), duration=9 * 3600.0,
                         speeds=[0.0], ship_headings=np.deg2rad([0.0, 90.0]), progress=lambda *a: calls.append(a))
    assert calls[-1] == ("done", 2, 2) and len(calls) == 3  # progress reported around the one kernel call
    np.testing.assert_allclose(ds["best_utilisation"].values, np.asarray(hs) / 2.0, rtol=1e-12)
    np.testing.assert_array_equal(ds["workable"].values, np.asarray(hs) <= 2.0)
    np.testing.assert_array_equal(ds["fits"].values, [False] * 3 + [True] * 4 + [False] * 3)
    (window,) = windows_table(ds)
    assert window == {"start": "2026-01-05T09:00:00", "end": "2026-01-05T21:00:00", "length_h": 12.0,
                      "latest_start": "2026-01-05T12:00:00", "best_utilisation": pytest.approx(0.5, rel=1e-12)}
    np.testing.assert_array_equal(ds["status"].values[:, 0, 0], [0, 1, 2, 0, 0, 0, 0, 2, 0, 0])
    assert ds.attrs["step_s"] == 10800.0


def alternating():
    """Waves travelling north, then south, alternately (Hs 1.6 m); |H| = 2 − cos β is 1 in following seas and 3
    in head seas, so course 000° works when the waves go north and course 180° when they go south."""
    return forecast([1.6] * 6, [np.pi / 2, 3 * np.pi / 2] * 3)


def test_same_cell_and_any_cell():
    """Any cell: every step is workable and a 6 h operation fits everywhere; same cell: no course stays
    acceptable for two steps, so only a 3 h operation fits."""
    tr = [transfer(lambda b: 2.0 - np.cos(b))]
    kwargs = {"speeds": [0.0], "ship_headings": np.deg2rad([0.0, 180.0])}
    ds = weather_windows(tr, [CRITERION], alternating(), duration=6 * 3600.0, **kwargs)
    assert ds["fits"].values.all()
    np.testing.assert_allclose(ds["utilisation"].values[:2, :, 0], [[0.8, 2.4], [2.4, 0.8]], rtol=1e-12)
    np.testing.assert_array_equal(ds["best_course_deg"].values, [0.0, 180.0] * 3)
    same = weather_windows(tr, [CRITERION], alternating(), duration=6 * 3600.0, same_cell=True, **kwargs)
    assert not same["fits"].values.any() and windows_table(same) == []
    short = weather_windows(tr, [CRITERION], alternating(), duration=3 * 3600.0, same_cell=True, **kwargs)
    assert short["fits"].values.all()


def test_heading_range_restricts_the_cells():
    """A fixed course sector 350°–010° (clockwise) leaves only course 000°: workable only while waves go north."""
    ds = weather_windows([transfer(lambda b: 2.0 - np.cos(b))], [CRITERION], alternating(), duration=3 * 3600.0,
                         speeds=[0.0], ship_headings=np.deg2rad([0.0, 180.0]),
                         heading_range=np.deg2rad([350.0, 10.0]))
    np.testing.assert_array_equal(ds["allowed"].values[:, 0], [True, False])
    np.testing.assert_array_equal(ds["workable"].values, [True, False] * 3)
    with pytest.raises(InputError, match="no \\(course, speed\\) cell"):
        weather_windows([transfer(np.ones_like)], [CRITERION], alternating(), duration=3600.0, speeds=[0.0],
                        speed_range=(1.0, 2.0))


def test_gaps_and_unsorted_times_name_the_step():
    """A missing 3 h step and a step out of order: the error names the step and its time."""
    sea = forecast([1.0] * 4, 0.0)
    gap = T0 + np.array([0, 3, 9, 12]) * HOURS
    with pytest.raises(InputError, match=r"step 2 \(2026-01-05T09:00:00\).*gap"):
        weather_windows([transfer(np.ones_like)], [CRITERION], sea, duration=3600.0, speeds=[0.0], times=gap)
    unsorted = T0 + np.array([0, 3, 6, 5]) * HOURS
    with pytest.raises(InputError, match=r"step 3 \(2026-01-05T05:00:00\) does not come after step 2"):
        weather_windows([transfer(np.ones_like)], [CRITERION], sea, duration=3600.0, speeds=[0.0], times=unsorted)
    with pytest.raises(InputError, match="duration"):
        weather_windows([transfer(np.ones_like)], [CRITERION], sea, duration=0.0, speeds=[0.0])


def test_parametric_csv_forecast(tmp_path):
    """A CSV of sea + swell rows: one sea state per row with its time; Hs combines the systems (√(2²+1.5²))."""
    path = tmp_path / "forecast.csv"
    path.write_text("# two systems\ntime,sea_hs_m,sea_tp_s,sea_from_deg,sea_spreading_s,swell_hs_m,swell_tp_s,"
                    "swell_from_deg\n2026-01-05T00:00,2.0,7.0,45,10,1.5,12,270\n"
                    "2026-01-05T03:00,2.5,7.5,45,10,1.5,12,270\n", encoding="utf-8")
    sea = read_forecast(path, omega=np.linspace(0.15, 4.0, 120))
    assert sea.n_sea_states == 2
    np.testing.assert_array_equal(sea.parameters["time"], T0 + np.array([0, 3]) * HOURS)
    assert 4 * np.sqrt(sea.variance[0].sum()) == pytest.approx(np.hypot(2.0, 1.5), rel=0.01)
    path.write_text("time,sea_hs_m,sea_tp_s,sea_from_deg\n2026-01-05T00:00,-1,7,0\n", encoding="utf-8")
    with pytest.raises(InputError, match=r"sea_hs_m, step 0 .* must be > 0"):
        read_forecast(path)
    path.write_text("time,sea_hs_m,sea_tp_s,sea_from_deg\n2026-01-05T00:00,high,7,0\n", encoding="utf-8")
    with pytest.raises(InputError, match="'high' is not a number"):
        read_forecast(path)


def test_wavespectra_netcdf_forecast_and_chart(tmp_path):
    """A wavespectra netCDF (time, freq, dir) reads as a forecast with its times; the chart is written."""
    freq = np.linspace(0.05, 0.3, 26)
    dirs = np.arange(0.0, 360.0, 30.0)
    efth = np.zeros((3, freq.size, dirs.size))
    efth[:, :, 9] = np.exp(-((freq - 0.1) / 0.03) ** 2)[None] * np.array([0.5, 1.0, 2.0])[:, None]
    times = T0 + np.arange(3) * 6 * HOURS
    ds = make_dataset(efth, freq, dirs, ("time",), {"time": (("time",), times)})
    ds.to_netcdf(tmp_path / "spectra.nc")
    sea = read_forecast(tmp_path / "spectra.nc")
    np.testing.assert_array_equal(sea.parameters["time"], times)
    windows = weather_windows([transfer(np.ones_like)], [CRITERION], tmp_path / "spectra.nc", duration=6 * 3600.0,
                              speeds=[0.0], ship_headings=np.deg2rad([0.0, 90.0]))
    assert windows.sizes["time"] == 3
    out = plot_windows(windows, tmp_path / "windows.png")
    assert out.stat().st_size > 10_000
