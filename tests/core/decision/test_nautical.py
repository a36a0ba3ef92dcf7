"""The nautical edges of conventions.py: true courses and waves coming *from*, against cases a person can check."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from seakeep_core import conventions as cv


def test_swell_from_the_west_travels_east_and_a_ship_steering_090_has_following_seas():
    """Hand case (DESIGN.md §5): waves from 270° travel towards east (θ = 0); course 090° is ψ = 0; β = θ − ψ = 0
    is following seas (DESIGN.md §2)."""
    theta = cv.direction_from_wave_from_deg(270.0)
    psi = cv.heading_from_course_deg(90.0)
    assert theta == pytest.approx(0.0, abs=1e-12)
    assert psi == pytest.approx(0.0, abs=1e-12)
    assert np.mod(theta - psi, 2 * np.pi) == pytest.approx(0.0, abs=1e-12)
    # steering 270° into that swell is head seas (β = π), steering 000° puts it on the port beam... from the
    # west, i.e. travelling towards starboard (β = 270°)
    assert np.mod(theta - cv.heading_from_course_deg(270.0), 2 * np.pi) == pytest.approx(np.pi)
    assert np.rad2deg(np.mod(theta - cv.heading_from_course_deg(0.0), 2 * np.pi)) == pytest.approx(270.0)


def test_compass_points():
    """North is ψ = 90° CCW from east; waves travelling south (θ = 270°) come from the north (0°)."""
    assert cv.course_deg_true(np.pi / 2) == pytest.approx(0.0)
    assert cv.course_deg_true(np.pi) == pytest.approx(270.0)
    assert cv.wave_from_deg_true(np.deg2rad(270.0)) == pytest.approx(0.0)
    assert cv.wave_from_deg_true(0.0) == pytest.approx(270.0)


@given(st.floats(-720.0, 720.0))
def test_round_trips(angle_deg):
    """The conversions are inverse to each other modulo 360° (1e-9°)."""
    course = cv.course_deg_true(cv.heading_from_course_deg(angle_deg))
    assert np.mod(course - angle_deg + 180.0, 360.0) - 180.0 == pytest.approx(0.0, abs=1e-9)
    wave = cv.wave_from_deg_true(cv.direction_from_wave_from_deg(angle_deg))
    assert np.mod(wave - angle_deg + 180.0, 360.0) - 180.0 == pytest.approx(0.0, abs=1e-9)
