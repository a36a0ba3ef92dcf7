"""polar(): cells against direct short_term + criterion calls, status boundaries, heading frames, bad input.

References: the statistics kernel and the criteria are validated elsewhere (tests/core/statistics,
tests/core/criteria); here each polar cell must equal an independent call of ``short_term`` at that one
heading and speed followed by ``Criterion.utilisation`` (1e-10 relative), and the frames must agree with
hand-worked compass cases.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import xarray as xr

from seakeep_core import InputError, SeakeepWarning, SeaState, prepare_transfer, short_term, spectrum
from seakeep_core.decision import polar, polar_grid, status_of

SPEED = np.array([0.0, 2.5, 5.0])  # the conftest transfers' speeds [m/s]


def test_cells_equal_short_term_and_criterion(transfers, criteria, sea_swell):
    """Spot cells: polar utilisation = Criterion.utilisation(short_term moments at that cell), rtol 1e-10."""
    ds = polar(transfers, criteria, sea_swell, speeds=SPEED, reference="north")
    assert ds["per_criterion"].dims == ("criterion", "ship_heading", "speed")
    assert ds.sizes == {"criterion": 3, "ship_heading": 72, "speed": 3}
    labels = [t.attrs["label"] for t in transfers]
    for i, j in [(0, 0), (7, 1), (18, 2), (41, 0), (66, 2)]:
        psi, u = float(ds["psi"][i]), float(ds["speed"][j])
        for k, crit in enumerate(criteria):
            st = short_term(transfers[labels.index(crit.response)], sea_swell, ship_heading=psi, speed=u)
            expected = crit.utilisation({0: st.m0, 1: st.m1, 2: st.m2, 4: st.m4})
            assert float(ds["per_criterion"][k, i, j]) == pytest.approx(float(expected), rel=1e-10)
    per = ds["per_criterion"].values
    np.testing.assert_array_equal(ds["utilisation"].values, per.max(axis=0))
    np.testing.assert_array_equal(ds["governing"].values, np.asarray(ds["criterion"].values)[per.argmax(axis=0)])
    assert len(set(ds["governing"].values.ravel())) >= 2  # the test case is not dominated by one criterion


def test_course_of_cells_matches_north_reference(transfers, criteria, sea_swell):
    """reference="north": the heading coordinate is the true course; ψ = 90° − C (hand check at 0°, 90°)."""
    ds = polar(transfers, criteria, sea_swell, speeds=SPEED[:1], reference="north",
               ship_headings=np.deg2rad([0.0, 90.0]))
    np.testing.assert_allclose(ds["course_deg"].values, [0.0, 90.0], atol=1e-12)
    np.testing.assert_allclose(ds["psi"].values, [np.pi / 2, 0.0], atol=1e-12)


def test_status_boundaries():
    """Seed 000: green below 75 %, red above 100 %; exactly 0.75 and exactly 1.0 are amber."""
    u = np.array([0.0, 0.7499999, 0.75, 0.9, 1.0, 1.0000001, np.inf])
    np.testing.assert_array_equal(status_of(u), [0, 0, 1, 1, 1, 2, 2])
    np.testing.assert_array_equal(status_of(u, amber_from=1.0), [0, 0, 0, 0, 1, 2, 2])


def test_status_and_margin_in_polar(transfers, criteria, sea_swell):
    """The status variable is status_of(utilisation, amber_from) and tracks amber_from."""
    for amber in (0.5, 0.75, 1.0):
        ds = polar(transfers, criteria, sea_swell, speeds=SPEED, amber_from=amber)
        np.testing.assert_array_equal(ds["status"].values, status_of(ds["utilisation"].values, amber))
        assert ds.attrs["amber_from"] == amber
    with pytest.raises(InputError, match="amber_from"):
        polar(transfers, criteria, sea_swell, speeds=SPEED, amber_from=1.5)


def test_north_equals_waves_rotated(transfers, criteria, sea_swell):
    """A "waves" polar at angle α is the "north" polar at course D + α (D = reference wave direction)."""
    waves = polar(transfers, criteria, sea_swell, speeds=SPEED, reference="waves")
    d = waves.attrs["wave_from_deg"]
    assert d == pytest.approx(45.0)  # the component with the largest Hs: the 2.5 m wind sea from the north-east
    north = polar(transfers, criteria, sea_swell, speeds=SPEED, reference="north",
                  ship_headings=np.deg2rad(np.mod(d + waves["heading_deg"].values, 360.0)))
    np.testing.assert_allclose(waves["per_criterion"].values, north["per_criterion"].values, rtol=1e-12)
    np.testing.assert_allclose(waves["course_deg"].values, north["course_deg"].values, atol=1e-9)
    # and with an explicit reference direction the rotation is by that direction
    rotated = polar(transfers, criteria, sea_swell, speeds=SPEED, reference="waves", wave_from=np.deg2rad(45.0),
                    ship_headings=np.deg2rad([0.0, 90.0]))
    direct = polar(transfers, criteria, sea_swell, speeds=SPEED, reference="north",
                   ship_headings=np.deg2rad([45.0, 135.0]))
    np.testing.assert_allclose(rotated["utilisation"].values, direct["utilisation"].values, rtol=1e-12)


def test_present_state_attributes(transfers, criteria, sea_swell):
    """The present course/speed are stored in the polar's frame: course 300° true in a sea from 45° is α = 255°."""
    ds = polar(transfers, criteria, sea_swell, speeds=SPEED, course=np.deg2rad(300.0), present_speed=2.5)
    assert ds.attrs["present_heading_deg"] == pytest.approx(255.0)
    assert ds.attrs["present_course_deg"] == pytest.approx(300.0)
    assert ds.attrs["present_speed_kn"] == pytest.approx(2.5 * 3600 / 1852)


def test_prepared_transfer_and_mapping_give_the_same_polar(transfers, criteria, sea_swell):
    """prepare_transfer(list) and a mapping label -> DataArray are accepted and give identical cells."""
    a = polar(prepare_transfer(transfers), criteria, sea_swell, speeds=SPEED)
    b = polar({t.attrs["label"]: t for t in transfers}, criteria, sea_swell, speeds=SPEED)
    xr.testing.assert_identical(a, b)


def test_default_grid():
    """5° over 360° (72 headings) and speeds 0 … service speed in steps of at most 1 kn."""
    h, u = polar_grid(15.5 * 1852 / 3600)
    assert h.size == 72 and np.rad2deg(h[1]) == pytest.approx(5.0)
    assert u[0] == 0.0 and u[-1] == pytest.approx(15.5 * 1852 / 3600)
    assert np.max(np.diff(u)) <= 1852 / 3600 + 1e-12 and u.size == 17
    with pytest.raises(InputError, match="service_speed"):
        polar_grid(-1.0)


def test_missing_responses_are_named(transfers, criteria, sea_swell):
    """Criteria naming responses that the transfers lack: every missing label is named."""
    with pytest.raises(InputError, match=r"\['rel', 'roll'\]"):
        polar(transfers[:1], criteria, sea_swell, speeds=SPEED)


def test_speeds_outside_the_database_are_named(transfers, criteria, sea_swell):
    """A polar speed the RAOs were not computed at: the error names it in m/s and kn."""
    with pytest.raises(InputError, match=r"3 m/s \(5.832 kn\)"):
        polar(transfers, criteria, sea_swell, speeds=[0.0, 3.0])


def test_headings_outside_the_database_are_named(transfers, criteria, sea_swell):
    """RAOs on 0–180° only (no symmetry expansion) cannot serve port-side relative headings: named."""
    half = [t.sel(heading=slice(0.0, np.pi + 1e-9)) for t in transfers]
    with pytest.raises(InputError, match="do not cover the relative wave headings"):
        polar(half, criteria, sea_swell, speeds=SPEED)


def test_sea_state_outside_the_frequency_range_warns_with_lost_energy(transfers, criteria):
    """A 2.5 s chop carries much of its variance above the RAOs' 3 rad/s: the warning gives the lost %."""
    w = np.linspace(0.5, 8.0, 151)
    sea = SeaState.from_components([(spectrum("jonswap", hs=0.5, tp=2.5), 0.0, None)], omega=w)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        polar(transfers, criteria, sea, speeds=SPEED)
    messages = [str(c.message) for c in caught if issubclass(c.category, SeakeepWarning)]
    assert any("outside the transfer's frequency range" in m and "%" in m for m in messages)


def test_batch_of_sea_states_is_refused(transfers, criteria):
    """polar takes one sea state; a forecast batch is pointed to weather_windows."""
    sea = SeaState.from_components([(spectrum("jonswap", hs=[1.0, 2.0], tp=8.0), 0.0, None)])
    with pytest.raises(InputError, match="weather_windows"):
        polar(transfers, criteria, sea, speeds=SPEED)


def test_statistic_and_report_units(transfers, criteria, sea_swell):
    """statistic = Criterion.statistic at each cell; for amplitude kinds utilisation = statistic/(allowable·margin)
    (criterion contract); report_scale converts SI to the pack's units (rad → deg: 180/π)."""
    crit = [criteria[0], criteria[1].__class__(response="roll", allowable=np.deg2rad(6.0), id="roll_sig",
                                                  response_units="rad", units="deg")]
    ds = polar(transfers, crit, sea_swell, speeds=SPEED)
    ratio = ds["statistic"] / (ds["allowable"] * ds["safety_margin"])
    np.testing.assert_allclose(ratio.values, ds["per_criterion"].values, rtol=1e-12)
    assert list(ds["criterion_units"].values) == ["m/s2", "rad"]
    assert list(ds["report_units"].values) == ["m/s2", "deg"]
    np.testing.assert_allclose(ds["report_scale"].values, [1.0, 180 / np.pi])


def test_measured_spectrum_dataset(transfers, criteria, data_dir):
    """A measured 2-D spectrum (WW3 point output, tests/data/onboard/ww3file.nc) as a wavespectra Dataset gives
    the same polar as its SeaState; the reference waves come from its peak direction."""
    from seakeep_core import read_spectra
    from seakeep_core.decision._inputs import dominant_direction

    one = read_spectra(data_dir / "onboard" / "ww3file.nc").isel(time=0, site=0)
    a = polar(transfers, criteria, one, speeds=SPEED)
    b = polar(transfers, criteria, SeaState.from_wavespectra(one), speeds=SPEED)
    xr.testing.assert_identical(a, b)
    sea = SeaState.from_wavespectra(one)
    assert a.attrs["hs"] == pytest.approx(float(sea.hs), rel=1e-12)
    peak = sea.direction[np.argmax(sea.variance.sum(axis=0))]
    assert dominant_direction(sea) == peak
    assert a.attrs["wave_from_deg"] == pytest.approx(float(np.mod(270.0 - np.rad2deg(peak), 360.0)))
