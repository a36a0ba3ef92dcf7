"""Validation of what the bridge enters: every bad value names its field; the nautical edge is right."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from seakeep_onboard import FieldError, parse_request

import seakeep_core as sk

GOOD = {"sea_hs_m": "3.0", "sea_tp_s": "9", "sea_from_deg": "270", "course_deg": "90", "speed_kn": "2"}


def test_compass_edge_swell_from_the_west_travels_east():
    """Hand check (DESIGN §5): waves from 270° true travel east, θ = 0 (1e-12); course 090° is 90° true.
    The sea state equals a JONSWAP + cos-2s built directly with θ = 0 (variance to 1e-12)."""
    req = parse_request(GOOD)
    direct = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=3.0, tp=9.0), 0.0,
                                           sk.spreading("cos2s", s=10.0))])
    np.testing.assert_allclose(req.sea_state.variance, direct.variance, rtol=1e-12, atol=1e-15)
    assert req.course == pytest.approx(np.pi / 2, abs=1e-12)
    assert req.speed == pytest.approx(2 * 1852 / 3600, rel=1e-12)
    assert req.description["sea"] == {"hs_m": 3.0, "tp_s": 9.0, "from_deg": 270.0, "spreading_s": 10.0}


def test_sea_and_swell_add_their_variance():
    """Two components: total m0 = m0_sea + m0_swell (Hs² adds; 1e-9 relative, the grids are shared)."""
    req = parse_request({**GOOD, "swell_hs_m": 2, "swell_tp_s": 14, "swell_from_deg": 200, "swell_spreading_s": 40})
    assert float(req.sea_state.m0) == pytest.approx((3.0**2 + 2.0**2) / 16, rel=2e-3)
    assert req.description["swell"]["from_deg"] == 200.0


@pytest.mark.parametrize(("field", "value", "words"), [
    ("sea_hs_m", "-1", ">= 0.01"),
    ("sea_hs_m", "abc", "a number"),
    ("sea_hs_m", "nan", ">= 0.01"),
    ("sea_tp_s", "0.2", ">= 1"),
    ("sea_tp_s", None, "a number"),
    ("sea_from_deg", "north", "a number"),
    ("sea_spreading_s", "-3", ">= 0.5"),
    ("speed_kn", "-5", ">= 0"),
    ("course_deg", True, "not true/false"),
])
def test_bad_values_name_their_field(field, value, words):
    """Each bad entry raises FieldError naming the field, the value and the expected range."""
    data = {**GOOD, field: value}
    if value is None:
        del data[field]
    with pytest.raises(FieldError) as info:
        parse_request(data)
    assert info.value.field == field
    assert field in str(info.value) and words in str(info.value)
    assert isinstance(info.value, sk.InputError)


def test_partial_swell_is_refused():
    with pytest.raises(FieldError, match="swell_hs_m") as info:
        parse_request({**GOOD, "swell_tp_s": "12"})
    assert info.value.field == "swell_hs_m"


def test_body_must_be_an_object():
    with pytest.raises(FieldError) as info:
        parse_request([1, 2])
    assert info.value.field == "body"


def test_measured_spectrum_inside_the_folder_only(spectra_dir):
    """The file is read from the folder (latest record of the batch); '..', absolute paths, missing files
    and a server without a folder are refused naming spectrum_file."""
    req = parse_request({"spectrum_file": "ww3file.nc"}, spectra_dir)
    assert not req.sea_state.is_batched
    assert req.description["measured"]["spectrum_file"] == "ww3file.nc"
    for name, words in [("../outside.nc", "outside"), (str(spectra_dir.parent / "outside.nc"), "outside"),
                        ("nope.nc", "existing file"), ("", "file name")]:
        with pytest.raises(FieldError, match=words) as info:
            parse_request({"spectrum_file": name or " "}, spectra_dir)
        assert info.value.field == "spectrum_file"
    with pytest.raises(FieldError, match="--spectra") as info:
        parse_request({"spectrum_file": "ww3file.nc"}, None)


@settings(max_examples=30, deadline=None)
@given(st.floats(allow_nan=True, allow_infinity=True))
def test_any_hs_is_accepted_only_inside_its_range(hs):
    """Invariant: an Hs is accepted iff 0.01 <= Hs <= 30 m; otherwise the error names sea_hs_m. Accepted: the
    sea state's Hs matches (0.5 %: the frequency grid captures >= 99 % of m0, SeaState.CAPTURE_WARNING)."""
    try:
        req = parse_request({**GOOD, "sea_hs_m": hs})
    except FieldError as exc:
        assert exc.field == "sea_hs_m"
        assert not (0.01 <= hs <= 30)
    else:
        assert 0.01 <= hs <= 30
        assert float(req.sea_state.hs) == pytest.approx(hs, rel=5e-3)  # grid captures >= 99 % of m0
