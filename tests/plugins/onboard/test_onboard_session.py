"""What the session takes from the analysis file's ``[polar]`` table (first sea state, marker, IMO data)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
from seakeep_onboard import polar_speeds
from seakeep_onboard._session import _imo_guidance, _initial_request

import seakeep_core as sk


def _sea(hs):
    return sk.SeaState.from_components([(sk.spectrum("jonswap", hs=hs, tp=9.0), 0.0, None)])


def test_polar_table_sets_the_first_sea_state_and_the_marker():
    """[polar] sea_states[0], course_deg 250 and speed_kn 12 → that sea state, marker at 250° true (rad), 12 kn
    (12 × 1852/3600 m/s, 1e-12)."""
    seas = {"design": _sea(2.0), "storm": _sea(6.0)}
    analysis = SimpleNamespace(polar={"sea_states": ["storm"], "course_deg": 250.0, "speed_kn": 12.0},
                               sea_states=seas, linearise_in="design")
    req = _initial_request(analysis)
    assert req.sea_state is seas["storm"]
    assert req.course == pytest.approx(np.deg2rad(250.0), abs=1e-12)
    assert req.speed == pytest.approx(12 * 1852 / 3600, rel=1e-12)
    without = _initial_request(SimpleNamespace(polar=None, sea_states=seas, linearise_in="design"))
    assert without.sea_state is seas["design"] and without.course == 0.0 and without.speed == 0.0


def test_imo_guidance_from_the_polar_table_or_the_database():
    assert _imo_guidance({"ship_length": 120.0, "roll_period_s": 14.0}, None, None) == \
        sk.decision.ImoGuidance(ship_length=120.0, roll_period=14.0)
    assert _imo_guidance({}, None, None) is None  # no length anywhere: no zones


def test_polar_speeds_every_knot_up_to_the_fastest():
    """0 to the largest analysis speed in equal steps of at most 1 kn (issue 11's default grid)."""
    np.testing.assert_allclose(polar_speeds([0.0, 15 * 1852 / 3600]) * 3600 / 1852, np.arange(16.0), atol=1e-12)
    np.testing.assert_allclose(polar_speeds([0.0, 2.5 * 1852 / 3600]) * 3600 / 1852, [0, 2.5 / 3, 5 / 3, 2.5],
                               atol=1e-12)
    assert polar_speeds([0.0]).tolist() == [0.0]
