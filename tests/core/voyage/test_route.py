"""Routes on the WGS-84 ellipsoid.

References: Vincenty (1975) / Geoscience Australia's worked example Flinders Peak → Buninyong
(distance 54 972.271 m, azimuth 306°52′05.37″; GRS80, which differs from WGS-84 by < 0.1 mm here),
the length of one degree of latitude at 45° on WGS-84 (111 132.954 − 559.822 cos 2φ + 1.175 cos 4φ
= 111 131.779 m, the standard series of geodesy tables, 0.01 m), and
self-consistency of positions along a geodesic (pyproj inverse problem, 1e-6 m).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from seakeep_core.errors import InputError
from seakeep_core.voyage import Route
from seakeep_core.voyage._route import GEOD


def _dms(d, m, s):
    return np.sign(d) * (abs(d) + m / 60 + s / 3600)


def test_vincenty_flinders_peak_to_buninyong():
    start = (_dms(-37, 57, 3.72030), _dms(144, 25, 29.52440))
    end = (_dms(-37, 39, 10.15610), _dms(143, 55, 35.38390))
    route = Route([start, end], speed_kn=10.0)
    assert route.leg_distance[0] == pytest.approx(54972.271, abs=1e-3)
    assert route.leg_initial_course_deg[0] == pytest.approx(_dms(306, 52, 5.37), abs=1e-5)


def test_degree_of_latitude_at_45():
    route = Route([(44.5, 0.0), (45.5, 0.0)], speed_kn=12.0)
    phi = np.deg2rad(45.0)
    expected = 111132.954 - 559.822 * np.cos(2 * phi) + 1.175 * np.cos(4 * phi)
    assert route.distance == pytest.approx(expected, abs=0.01)
    assert route.leg_initial_course_deg[0] == pytest.approx(0.0, abs=1e-9)


def test_equator_eastward_course_and_timing():
    """Along the equator the course is 090° everywhere and 10 kn covers 18 520 m per hour (1 kn = 1852 m/h)."""
    route = Route([(0.0, 0.0), (0.0, 2.0)], speed_kn=10.0)
    pos = route.position([0.0, 3600.0, route.duration / 2])
    np.testing.assert_allclose(pos["course_deg"], 90.0, atol=1e-9)
    np.testing.assert_allclose(pos["lat_deg"], 0.0, atol=1e-12)
    assert pos["distance"][1] == pytest.approx(18520.0, rel=1e-12)


@settings(max_examples=40, deadline=None)
@given(st.floats(-70, 70), st.floats(-179, 179), st.floats(-70, 70), st.floats(-179, 179), st.floats(0.0, 1.0))
def test_positions_lie_on_the_leg(lat1, lon1, lat2, lon2, frac):
    """A position after a fraction of the leg is that far from the start and the rest from the end (1e-6 m)."""
    if abs(lat1 - lat2) + abs(lon1 - lon2) < 0.1:
        return
    route = Route([(lat1, lon1), (lat2, lon2)], speed_kn=15.0)
    pos = route.position(frac * route.duration)
    _, _, d1 = GEOD.inv(lon1, lat1, float(pos["lon_deg"]), float(pos["lat_deg"]))
    _, _, d2 = GEOD.inv(float(pos["lon_deg"]), float(pos["lat_deg"]), lon2, lat2)
    assert d1 == pytest.approx(frac * route.distance, abs=1e-6 * max(1.0, route.distance) + 1e-6)
    assert d1 + d2 == pytest.approx(route.distance, rel=1e-9)


def test_legs_speeds_and_track_weights():
    route = Route([(57.0, 2.0), (50.0, -8.0), (36.0, -30.0)], speed_kn=[8.0, 10.0], departure="2024-01-05T06:00")
    np.testing.assert_allclose(route.leg_duration, route.leg_distance / (np.array([8.0, 10.0]) * 1852 / 3600))
    track = route.track(3 * 3600.0)
    assert track["weight"].sum() == pytest.approx(route.duration, rel=1e-12)
    assert track["leg"][0] == 0 and track["leg"][-1] == 1
    assert route.departure == np.datetime64("2024-01-05T06:00", "s")


def test_time_in_areas_adds_up():
    """Half of an equatorial route lies east of 1°E: the time in that box is half the duration (± one step)."""
    route = Route([(0.0, 0.0), (0.0, 2.0)], speed_kn=10.0)
    box = [(-1.0, 1.0), (-1.0, 3.0), (1.0, 3.0), (1.0, 1.0)]
    spent = route.time_in_areas({"east": box, "nowhere": [(10, 10), (10, 11), (11, 11)]}, step=60.0)
    assert spent["east"] == pytest.approx(route.duration / 2, abs=60.0)
    assert spent["nowhere"] == 0.0


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"waypoints": [(0, 0)], "speed_kn": 10}, "at least two"),
    ({"waypoints": [(0, 0), (0, 0)], "speed_kn": 10}, "zero length"),
    ({"waypoints": [(0, 0), (1, 1)], "speed_kn": 0.0}, "> 0 kn"),
    ({"waypoints": [(0, 0), (1, 1), (2, 2)], "speed_kn": [10, 0]}, "leg 1"),
    ({"waypoints": [(0, 0), (1, 1), (2, 2)], "speed_kn": [10, 10, 10]}, "one per leg"),
    ({"waypoints": [(95, 0), (1, 1)], "speed_kn": 10}, "latitude"),
    ({"waypoints": [(0, 0), (1, 1)], "speed_kn": 10, "departure": "soon"}, "departure"),
])
def test_bad_routes(kwargs, match):
    with pytest.raises(InputError, match=match):
        Route(**kwargs)


def test_position_outside_duration():
    route = Route([(0.0, 0.0), (0.0, 1.0)], speed_kn=10.0)
    with pytest.raises(InputError, match="duration"):
        route.position(route.duration * 2)
