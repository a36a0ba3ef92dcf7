"""optimise() on small synthetic storms: avoidance, re-check, great-circle comparison, waiting, bad input.

Sources: the storm is placed on the great circle START → END (meridian 8°W), so the great circle at service
speed must violate the criteria near the centre (Hs 8 m) while the optimised route keeps every leg ≤ the limit;
every leg is re-checked with the direct kernel path (``recheck_ok``, tolerance 1 %). Kinematics are checked
exactly: arrive − depart = length / speed (1 s rounding of the times), legs join end to start, waits add up.
"""

from __future__ import annotations

import _routing_case as rc
import numpy as np
import pytest
from pyproj import Geod

from seakeep_core.errors import InputError
from seakeep_core.routing import NoRouteError, optimise

GEOD = Geod(ellps="WGS84")
KW = {"speeds_kn": rc.SPEEDS_KN, "corridor_width_nm": 160.0, "spacing_nm": 8.0, "stencil": 16, "land": False}


def _run(forecast, **kw):
    return optimise(rc.START, rc.END, "2001-01-01T00:00", forecast, list(rc.barge_transfers()), rc.pack(),
                    **{**KW, **kw})


@pytest.fixture(scope="module")
def storm_route():
    return _run(rc.storm())


def _distance_to_centre(lat, lon):
    n = np.size(lat)
    _, _, d = GEOD.inv(np.full(n, rc.STORM_CENTRE[1]), np.full(n, rc.STORM_CENTRE[0]), lon, lat)
    return d


def test_route_avoids_the_storm_and_every_leg_rechecks(storm_route):
    """Every leg ≤ 1 by the tables and re-checked by the direct path; the route passes farther from the centre
    than the great circle, which runs through it and violates the criteria on some legs."""
    r = storm_route
    assert r["utilisation"].max() <= 1.0
    assert bool(r["recheck_ok"].all()) and r.attrs["recheck_all_ok"] == 1
    np.testing.assert_allclose(r["recheck_utilisation"], r["utilisation"], rtol=0.01)
    assert r.attrs["gc_legs_violated"] > 0 and r.attrs["gc_max_utilisation"] > 1.0
    d_route = _distance_to_centre(r["lat_end"].values, r["lon_end"].values).min()
    d_gc = _distance_to_centre(r["gc_lat"].values, r["gc_lon"].values).min()
    assert d_route > d_gc + 20e3
    assert r.attrs["distance_nm"] > r.attrs["gc_distance_nm"]


def test_legs_are_continuous_and_kinematically_exact(storm_route):
    """Leg k ends where leg k+1 starts; the route runs START → END; arrive − depart = distance / speed (±1 s)."""
    r = storm_route
    np.testing.assert_allclose(r["lat_end"].values[:-1], r["lat_start"].values[1:], atol=0)
    np.testing.assert_allclose(r["lon_end"].values[:-1], r["lon_start"].values[1:], atol=0)
    assert (r["lat_start"].values[0], r["lon_start"].values[0]) == pytest.approx(rc.START, abs=1e-9)
    assert (r["lat_end"].values[-1], r["lon_end"].values[-1]) == pytest.approx(rc.END, abs=1e-9)
    sailed = (r["arrive"].values - r["depart"].values).astype("timedelta64[s]").astype(float)
    expected = r["distance_nm"].values * 1852.0 / (r["speed_kn"].values * 1852.0 / 3600.0)
    np.testing.assert_allclose(sailed, expected, atol=1.0)
    gaps = (r["depart"].values[1:] - r["arrive"].values[:-1]).astype("timedelta64[s]").astype(float)
    np.testing.assert_allclose(gaps, r["wait_h"].values[1:] * 3600.0, atol=1.0)
    _, _, length = GEOD.inv(r["lon_start"].values, r["lat_start"].values, r["lon_end"].values, r["lat_end"].values)
    np.testing.assert_allclose(r["distance_nm"].values * 1852.0, length, rtol=1e-9)


def test_units_are_named(storm_route):
    """Every numeric output names its units."""
    for name in ("lat_start", "wait_h", "speed_kn", "course_deg", "distance_nm", "utilisation", "hs", "tp",
                 "wave_dir_deg", "gc_utilisation", "recheck_utilisation"):
        assert storm_route[name].attrs.get("units"), name


def test_safety_margin_lowers_the_limit():
    """safety_margin 0.2: every leg ≤ 0.8 (tables) and re-checked against 0.8."""
    r = _run(rc.storm(), safety_margin=0.2)
    assert r["utilisation"].max() <= 0.8
    assert r.attrs["utilisation_limit"] == pytest.approx(0.8)
    assert bool(r["recheck_ok"].all())


def test_waiting_for_a_passing_storm():
    """A storm sitting on a narrow corridor for 24 h, then leaving: without waits there is no route (the error names
    the blocking criterion and the UTC time an edge opens); with waits of up to 36 h the ship waits, then sails."""
    narrow = {"corridor_width_nm": 16.0}
    with pytest.raises(NoRouteError, match=r"blocking at departure.*(roll_rms|pitch_mpe|acc_z_rms).*opens at 2001-01"):
        _run(rc.storm(passing=True), **narrow)
    r = _run(rc.storm(passing=True), max_wait=36 * 3600.0, wait_step=3 * 3600.0, **narrow)
    assert r.attrs["total_wait_h"] > 0
    assert bool(r["recheck_ok"].all())
    assert r["utilisation"].max() <= 1.0


@pytest.mark.parametrize(("kw", "match"), [
    ({"start": (30.0, -8.0)}, r"start \(30°, -8°\) is outside the forecast's grid"),
    ({"departure": "2001-02-01"}, "departure 2001-02-01T00:00:00 is outside the forecast's record"),
    ({"safety_margin": 1.5}, "safety_margin must be in"),
    ({"speeds_kn": (8.0, 12.0)}, r"routing speeds \[12.0\] kn are not among"),
    ({"start": "north"}, "start must be a"),
])
def test_bad_input(kw, match):
    args = {"start": rc.START, "end": rc.END, "departure": "2001-01-01T00:00", **kw}
    opts = {**KW, **{k: v for k, v in kw.items() if k in KW or k == "safety_margin"}}
    with pytest.raises(InputError, match=match):
        optimise(args["start"], args["end"], args["departure"], rc.storm(), list(rc.barge_transfers()), rc.pack(),
                 **opts)


def test_start_on_land_is_refused():
    """A start in Brittany (48.2°N, 3.5°W) is on land: InputError naming the start (global land mask)."""
    with pytest.raises(InputError, match="start"):
        optimise((48.2, -3.5), rc.END, "2001-01-01T00:00", rc.storm(), list(rc.barge_transfers()), rc.pack(),
                 **{**KW, "land": True})
