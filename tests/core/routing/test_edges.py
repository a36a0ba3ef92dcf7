"""The routing edge model against the direct kernel path, brute force over speeds and hand-interpolated forecasts.

Source of truth: the sea state read by hand from the forecast (nearest cell via xarray ``sel``, linear in time,
directions as unit vectors), ``SeaState.from_components`` of the same wind-sea (JONSWAP γ 3.3, cos-2s s = 10) and
swell (JONSWAP γ 5, long-crested) partitions on the transfers' frequency grid and a 2.5° direction grid,
``response_moments`` at the edge's ship heading and each speed, then every criterion's ``utilisation``. Tolerance
1 % of the utilisation: the unit-Hs tables interpolate in ln Tp and relative heading (2.5° steps) and spread the
wind sea on 5° steps about its mean.
"""

from __future__ import annotations

import warnings

import _routing_case as rc
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import seakeep_core as sk
from seakeep_core.conventions import KNOT
from seakeep_core.errors import InputError
from seakeep_core.routing import EdgeModel, Segments
from seakeep_core.voyage._table import period_ratio

EPOCH = np.datetime64("2001-01-01T00:00", "s")
SEGMENTS = Segments(mid_lat=np.array([47.2, 48.6, 45.4, 50.1]), mid_lon=np.array([-6.3, -8.1, -4.2, -10.6]),
                    heading=np.array([0.3, 2.0, -1.0, 4.4]), length=np.array([20e3, 30e3, 25e3, 12e3]))
TIMES = np.array([[0.0, 5.5 * 3600, 30 * 3600], [1.0 * 3600, 44.0 * 3600, 70.25 * 3600],
                  [12 * 3600, 13.5 * 3600, 80 * 3600], [3 * 3600, 27 * 3600, 50 * 3600]])


@pytest.fixture(scope="module")
def model():
    return EdgeModel(SEGMENTS, rc.synthetic_forecast(), list(rc.barge_transfers()), rc.pack(),
                     speeds=np.asarray(rc.SPEEDS_KN) * KNOT, epoch=EPOCH)


def _by_hand(forecast, lat, lon, t):
    """(value per canonical variable) at the nearest cell, linear in time between the bracketing steps."""
    cell = forecast.sel(lat=lat, lon=lon, method="nearest")
    when = EPOCH + np.timedelta64(round(t), "s")
    grid = cell["time"].values.astype("datetime64[s]")
    i = int(np.searchsorted(grid, when, side="right") - 1)
    i = min(i, grid.size - 2)
    w = (when - grid[i]) / (grid[i + 1] - grid[i])
    out = {}
    for name in cell.data_vars:
        a, b = float(cell[name].values[i]), float(cell[name].values[i + 1])
        if name.startswith("dir"):
            out[name] = float(np.mod(np.arctan2((1 - w) * np.sin(a) + w * np.sin(b),
                                                (1 - w) * np.cos(a) + w * np.cos(b)), 2 * np.pi))
        else:
            out[name] = (1 - w) * a + w * b
    return out


def _direct(lat, lon, t, psi, speeds):
    """Largest utilisation over criteria (speed,) from the direct kernel path."""
    wind = lambda hs, tp: sk.spectrum("jonswap", hs=hs, tp=tp, gamma=3.3)  # noqa: E731
    swell = lambda hs, tp: sk.spectrum("jonswap", hs=hs, tp=tp, gamma=5.0)  # noqa: E731
    v = _by_hand(rc.synthetic_forecast(), lat, lon, t)
    transfers = list(rc.barge_transfers())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        state = sk.SeaState.from_components(
            [(wind(v["hs_wind"], v["tm10_wind"] / period_ratio(wind, "tm10")), v["dir_wind"],
              sk.spreading("cos2s", s=10.0)),
             (swell(v["hs_swell"], v["tm10_swell"] / period_ratio(swell, "tm10")), v["dir_swell"], None)],
            omega=transfers[0]["omega"].values, direction=np.deg2rad(np.arange(0.0, 360.0, 2.5)))
        m = sk.response_moments(transfers, state, ship_heading=float(np.mod(psi, 2 * np.pi)), speed=speeds,
                                energy_tolerance=1.0)
    u = np.zeros(len(speeds))
    for crit in rc.pack():
        mom = {int(o): np.squeeze(m.sel(response=crit.response, order=o).values) for o in m["order"].values}
        u = np.maximum(u, np.asarray(crit.utilisation(mom)).reshape(-1))
    return u


def test_utilisation_matches_direct_path(model):
    """Every (edge, departure time, speed) utilisation equals the direct path within 1 % (module docstring)."""
    d = model.detail(np.arange(SEGMENTS.size), TIMES)
    for e in range(SEGMENTS.size):
        for k in range(TIMES.shape[1]):
            expected = _direct(SEGMENTS.mid_lat[e], SEGMENTS.mid_lon[e], TIMES[e, k], SEGMENTS.heading[e],
                               model.speeds)
            np.testing.assert_allclose(d.utilisation[e, k], expected, rtol=0.01)
    assert np.any(d.feasible) and np.any(~d.feasible), "the case should mix open and closed edges"


def test_sea_state_is_linear_in_time_at_the_nearest_cell(model):
    """Hs, Tp and direction per partition equal the hand interpolation (rounding only, 1e-6)."""
    sea, inside = model.sea(np.arange(SEGMENTS.size), TIMES)
    assert inside.all()
    for e in range(SEGMENTS.size):
        for k in range(TIMES.shape[1]):
            v = _by_hand(rc.synthetic_forecast(), SEGMENTS.mid_lat[e], SEGMENTS.mid_lon[e], TIMES[e, k])
            hs, tp, d = sea["wind"]
            assert hs[e, k] == pytest.approx(v["hs_wind"], rel=1e-6)
            assert tp[e, k] == pytest.approx(v["tm10_wind"] / model.ratio("wind"), rel=1e-6)
            assert np.cos(d[e, k] - v["dir_wind"]) == pytest.approx(1.0, abs=1e-9)
            assert sea["swell"][0][e, k] == pytest.approx(v["hs_swell"], rel=1e-6)


def test_midway_between_steps_is_the_mean():
    """Half-way between two forecast steps Hs is their mean; at a step it is the step's value (exact)."""
    fc = rc.synthetic_forecast()
    m = EdgeModel(SEGMENTS, fc, list(rc.barge_transfers()), rc.pack(), speeds=[8.0 * KNOT], epoch=EPOCH)
    cell = fc.sel(lat=SEGMENTS.mid_lat[0], lon=SEGMENTS.mid_lon[0], method="nearest")
    sea, _ = m.sea(np.array([0, 0]), np.array([3 * 3600.0, 4.5 * 3600.0]))
    h = cell["hs_wind"].values.astype(float)
    assert sea["wind"][0][0] == pytest.approx(h[1], rel=1e-12)
    assert sea["wind"][0][1] == pytest.approx(0.5 * (h[1] + h[2]), rel=1e-12)


@settings(max_examples=25, deadline=None)
@given(st.lists(st.floats(0.0, 90 * 3600.0), min_size=1, max_size=6), st.floats(0.3, 1.0))
def test_chosen_speed_is_the_largest_feasible(model, times, limit):
    """Brute force over the speed set: the first speed (fastest first) with utilisation ≤ limit; else closed."""
    m = model.with_limit(limit)
    t = np.broadcast_to(np.asarray(times), (SEGMENTS.size, len(times)))
    d = m.detail(np.arange(SEGMENTS.size), t)
    travel, choice = m(np.arange(SEGMENTS.size), t)
    for e in range(SEGMENTS.size):
        for k in range(len(times)):
            ok = [s for s in range(m.speeds.size) if d.utilisation[e, k, s] <= limit]
            if ok:
                assert choice[e, k] == ok[0]
                assert travel[e, k] == pytest.approx(SEGMENTS.length[e] / m.speeds[ok[0]], rel=1e-12)
            else:
                assert travel[e, k] == np.inf


def test_outside_the_forecast_is_closed(model):
    """Before the first or after the last forecast step the edge is closed (inf), never extrapolated."""
    travel, _ = model(np.array([2, 2]), np.array([-3600.0, 100 * 3600.0]))
    assert np.all(np.isinf(travel))


def test_speeds_sorted_fastest_first_and_checked(model):
    """Speeds are held fastest first; a speed the transfers lack is an InputError naming it in knots."""
    assert np.all(np.diff(model.speeds) < 0)
    with pytest.raises(InputError, match=r"routing speeds \[12.0\] kn"):
        EdgeModel(SEGMENTS, rc.synthetic_forecast(), list(rc.barge_transfers()), rc.pack(),
                  speeds=[8 * KNOT, 12 * KNOT], epoch=EPOCH)


def test_forecast_gap_and_missing_cells_are_errors():
    """A missing time step (a 6-h hole in a 3-hourly forecast) or a NaN cell on a segment → InputError naming it."""
    fc = rc.synthetic_forecast()
    holed = fc.drop_isel(time=[5])
    with pytest.raises(InputError, match="gap of 21600 seconds between 2001-01-01T12:00:00"):
        EdgeModel(SEGMENTS, holed, list(rc.barge_transfers()), rc.pack(), speeds=[8 * KNOT], epoch=EPOCH)
    wet = fc.copy(deep=True)
    wet["hs_wind"][:, 4, 5] = np.nan  # the cell of (47°N, 7°W)
    seg = Segments(np.array([47.1]), np.array([-6.9]), np.array([0.0]), np.array([1e4]))
    with pytest.raises(InputError, match="no valid hs_wind"):
        EdgeModel(seg, wet, list(rc.barge_transfers()), rc.pack(), speeds=[8 * KNOT], epoch=EPOCH)


def test_imo_zones_close_speeds_like_the_polar(model):
    """With IMO guidance, a speed is closed exactly where decision.imo_zones flags any zone for that edge's
    sea state (same partitions, Tp), at the edge heading and speed (consistency with the polar layer)."""
    from seakeep_core.decision import ImoGuidance, imo_zones

    guidance = ImoGuidance(ship_length=150.0, roll_period=12.0)
    m = EdgeModel(SEGMENTS, rc.synthetic_forecast(), list(rc.barge_transfers()), rc.pack(),
                  speeds=np.asarray(rc.SPEEDS_KN) * KNOT, epoch=EPOCH, imo=guidance)
    d = m.detail(np.arange(SEGMENTS.size), TIMES)
    sea, _ = m.sea(np.arange(SEGMENTS.size), TIMES)
    for e in range(SEGMENTS.size):
        for k in range(TIMES.shape[1]):
            comps = [(sk.spectrum("jonswap", hs=float(v[0][e, k]), tp=float(v[1][e, k])), float(v[2][e, k]), None)
                     for v in sea.values()]
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", sk.SeakeepWarning)
                state = sk.SeaState.from_components(comps)
            z = imo_zones(guidance, state, [SEGMENTS.heading[e]], m.speeds)
            flagged = np.logical_or.reduce([z[n].values[0] for n in z.data_vars if n != "imo_encounter_period"])
            np.testing.assert_array_equal(d.imo[e, k], flagged)
    assert d.imo.any(), "the case should put some speeds in an IMO zone"
