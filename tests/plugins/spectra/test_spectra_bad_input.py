"""Bad parameters → InputError naming the parameter and the value."""

from __future__ import annotations

import numpy as np
import pytest
from seakeep_spectra import Cos2s, Cosn, Jonswap, OchiHubble, PiersonMoskowitz, Torsethaugen

import seakeep_core


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"hs": 0.0, "tp": 10.0}, r"hs must be finite and > 0 m, got 0.0"),
    ({"hs": -1.5, "tp": 10.0}, r"hs .* got -1.5"),
    ({"hs": 2.0, "tp": -3.0}, r"tp must be finite and > 0 s, got -3.0"),
    ({"hs": 2.0, "tz": 0.0}, r"tz .* got 0.0"),
    ({"hs": 2.0, "t1": np.nan}, r"t1 .* got nan"),
    ({"hs": 2.0, "tp": 8.0, "gamma": 0.5}, r"gamma must be finite and >= 1 , got 0.5"),
    ({"hs": [1.0, 2.0, -4.0], "tp": 8.0}, r"hs .* got -4.0 at index 2"),
    ({"hs": 2.0}, r"exactly one of tp, tz, t1"),
    ({"hs": 2.0, "tp": 8.0, "tz": 6.0}, r"exactly one of tp, tz, t1"),
    ({"hs": 2.0, "tp": 8.0, "normalisation": "nope"}, r"normalisation must be one of"),
])
def test_jonswap_rejects(kwargs, match):
    with pytest.raises(seakeep_core.InputError, match=match):
        Jonswap(**kwargs)


def test_other_spectra_reject():
    with pytest.raises(seakeep_core.InputError, match="pierson_moskowitz: hs"):
        PiersonMoskowitz(hs=-1, tp=8)
    with pytest.raises(seakeep_core.InputError, match="torsethaugen: tp"):
        Torsethaugen(hs=2, tp=0)
    with pytest.raises(seakeep_core.InputError, match="par must be an integer 0…10, got 11"):
        OchiHubble(hs=2, par=11)
    with pytest.raises(seakeep_core.InputError, match="all six"):
        OchiHubble(hs1=1.0, tp1=10.0)
    with pytest.raises(seakeep_core.InputError, match=r"jonswap.: unknown parameter .hss. \(did you mean .hs.\?\)"):
        seakeep_core.spectrum("jonswap", hs=1.0, tp=8.0, hss=2.0)


@pytest.mark.parametrize(("cls", "key"), [(Cos2s, "s"), (Cosn, "n")])
@pytest.mark.parametrize("value", [0.0, -2.0, np.inf])
def test_spreading_exponent_must_be_positive(cls, key, value):
    with pytest.raises(seakeep_core.InputError, match=rf"exponent {key} must be finite and > 0, got {value}"):
        cls(**{key: value})


def test_density_rejects_negative_frequency():
    with pytest.raises(seakeep_core.InputError, match="frequencies must be finite and >= 0"):
        Jonswap(hs=1.0, tp=8.0).density([-1.0, 1.0])
