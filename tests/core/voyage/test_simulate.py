"""Voyage simulation against a brute-force loop over departures and samples.

Reference: for every departure and every 3-hour sample, the sea state met (wind sea + swell read
from the hindcast at the ship's cell and time), built with ``SeaState.from_components`` on the
transfers' own frequency grid and a 2.5° direction grid, and handed to ``response_moments`` at the ship's
heading and speed, then each criterion's ``utilisation``. The simulation tabulates moments per unit Hs and
interpolates them (ln Tp, relative heading); tolerance 1 % of the utilisation, the measured error being
0.04 % at most since the tables spread seas on 5° (0.6 % before, against a brute force on the same 10° grid).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from voyage_cases import DEPARTURES, no_warning

import seakeep_core as sk
from seakeep_core.conventions import heading_from_course_deg
from seakeep_core.errors import InputError
from seakeep_core.metocean import along_track
from seakeep_core.voyage import design_values, simulate
from seakeep_core.voyage._table import period_ratio

SPEED = 8.0 * sk.conventions.KNOT  # the route speed, as in conftest.py

#: the brute force's spreading grid: 2.5°, converged (the tables' default 5° is within 0.5 % of a 1° grid)
FINE_DIRECTIONS = np.deg2rad(np.arange(0.0, 360.0, 2.5))


def _brute_force(route, hindcast, transfers, pack, departures):
    track = route.track(3 * 3600.0)
    psi = heading_from_course_deg(track["course_deg"])
    wind = lambda hs, tp: sk.spectrum("jonswap", hs=hs, tp=tp, gamma=3.3)  # noqa: E731
    swell = lambda hs, tp: sk.spectrum("jonswap", hs=hs, tp=tp, gamma=5.0)  # noqa: E731
    r_wind, r_swell = period_ratio(wind, "tm10"), period_ratio(swell, "tm10")
    omega = transfers[0]["omega"].values
    out = np.empty((departures.size, len(pack)))
    for d, dep in enumerate(departures):
        times = dep + np.round(track["elapsed"]).astype("timedelta64[s]")
        sea = along_track(hindcast, track["lat_deg"], track["lon_deg"], times)
        worst = np.zeros(len(pack))
        for k in range(times.size):
            state = sk.SeaState.from_components(
                [(wind(float(sea.hs_wind[k]), float(sea.tm10_wind[k]) / r_wind), float(sea.dir_wind[k]),
                  sk.spreading("cos2s", s=10.0)),
                 (swell(float(sea.hs_swell[k]), float(sea.tm10_swell[k]) / r_swell), float(sea.dir_swell[k]), None)],
                omega=omega, direction=FINE_DIRECTIONS)
            m = sk.response_moments(transfers, state, ship_heading=float(psi[k]), speed=SPEED, energy_tolerance=1.0)
            for c, crit in enumerate(pack):
                mom = {int(o): np.squeeze(m.sel(response=crit.response, order=o).values) for o in m["order"].values}
                worst[c] = max(worst[c], float(crit.utilisation(mom)))
        out[d] = worst
    return out


@pytest.fixture(scope="module")
def result(route, hindcast, barge_transfers, small_pack):
    with no_warning():
        return simulate(route, hindcast, barge_transfers, small_pack, departures=DEPARTURES)


def test_matches_brute_force_loop(result, route, hindcast, barge_transfers, small_pack):
    """Per departure and criterion, the voyage maximum utilisation equals the brute-force loop within 1 %."""

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        expected = _brute_force(route, hindcast, barge_transfers, small_pack, DEPARTURES)
    got = result["criterion_max_utilisation"].values
    np.testing.assert_allclose(got, expected, rtol=0.01)
    assert 0.0 < float(result.success_rate) < 1.0, "the case should mix successes and failures"


def test_success_and_maxima_are_consistent(result):
    """max_utilisation is the largest over criteria and legs; success ⇔ max ≤ 1; the rate is the mean."""
    per_leg = result["utilisation"].max("leg")
    np.testing.assert_allclose(per_leg.values, result["criterion_max_utilisation"].values, rtol=0, atol=0)
    np.testing.assert_array_equal(result["max_utilisation"].values, per_leg.max("criterion").values)
    np.testing.assert_array_equal(result["success"].values, result["max_utilisation"].values <= 1.0)
    assert float(result["success_rate"]) == pytest.approx(result["success"].values.mean(), abs=0)


def test_design_values_are_order_statistics(result):
    """design_value at 0.9 is numpy's linear quantile of the per-voyage maxima (hand check on the arrays)."""
    dv = design_values(result, success_rate=0.9)
    stat = result["statistic"].values
    for c in range(stat.shape[1]):
        assert dv["design_value"].values[c] == pytest.approx(np.quantile(stat[:, c], 0.9), rel=1e-12)
    assert float(dv["design_max_utilisation"]) == pytest.approx(np.quantile(result["max_utilisation"], 0.9))
    with pytest.raises(InputError, match="success_rate"):
        design_values(result, success_rate=1.5)


def test_executor_runs_equal_serial(route, hindcast, barge_transfers, small_pack, result):
    """A thread pool gives the identical Dataset (chunks of 2 departures)."""
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(2) as pool, no_warning():
        parallel = simulate(route, hindcast, barge_transfers, small_pack, departures=DEPARTURES, executor=pool,
                            chunk_size=2)
    np.testing.assert_array_equal(parallel["criterion_max_utilisation"].values,
                                  result["criterion_max_utilisation"].values)
    np.testing.assert_array_equal(parallel["utilisation"].values, result["utilisation"].values)


def test_progress_callback_counts_chunks(route, hindcast, barge_transfers, small_pack):
    calls = []
    with no_warning():
        simulate(route, hindcast, barge_transfers, small_pack, departures=DEPARTURES, chunk_size=4,
                 progress=lambda step, done, total: calls.append((step, done, total)))
    assert calls == [("voyages", 1, 2), ("voyages", 2, 2)]


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"departures": []}, "non-empty"),
    ({"departures": DEPARTURES[::-1]}, "increasing"),
    ({"departures": np.array(["2001-03-01"], dtype="datetime64[s]")}, "does not cover time"),
])
def test_bad_departures(route, hindcast, barge_transfers, small_pack, kwargs, match):
    with pytest.raises(InputError, match=match):
        simulate(route, hindcast, barge_transfers, small_pack, **kwargs)


def test_route_outside_hindcast_names_the_sample(hindcast, barge_transfers, small_pack):
    from seakeep_core.voyage import Route

    far = Route([(57.0, 1.0), (45.0, -20.0)], speed_kn=8.0)
    with pytest.raises(InputError, match="leaves the hindcast's grid"):
        simulate(far, hindcast, barge_transfers, small_pack, departures=DEPARTURES[:1])


def test_unknown_response_and_speed(route, hindcast, barge_transfers, small_pack):
    from seakeep_core.criteria._kinds import Rms
    from seakeep_core.voyage import Route

    with pytest.raises(InputError, match="not among the transfers"):
        simulate(route, hindcast, barge_transfers, [Rms(response="heave", allowable=1.0)], departures=DEPARTURES)
    slow = Route(route.waypoints, speed_kn=5.0)
    with pytest.raises(InputError, match="not among the transfers' speeds"):
        simulate(slow, hindcast, barge_transfers, small_pack, departures=DEPARTURES)


def test_energy_outside_the_transfers_is_reported_once(route, hindcast, short_transfers, small_pack):
    """The barge's RAOs cut at 1.6 rad/s (short_transfers): the Hs²-weighted share of the wave variance beyond it
    is warned once (the tables' per-period warnings are folded into it), and not at all with energy_tolerance=1."""

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        simulate(route, hindcast, short_transfers, small_pack, departures=DEPARTURES)
    texts = [str(w.message) for w in caught if issubclass(w.category, sk.SeakeepWarning)]
    share = [t for t in texts if "of the wave variance the voyages meet" in t]
    assert len(share) == 1 and not any(t.startswith("the frequency grid") for t in texts)
    assert 0.0 < float(share[0].split(" %")[0]) < 100.0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        simulate(route, hindcast, short_transfers, small_pack, departures=DEPARTURES, energy_tolerance=1.0)
    assert not any("voyages meet" in str(w.message) for w in caught)
