"""IMO MSC.1/Circ.1228 zones against hand-computed encounter periods (reference/criteria.md §3).

Hand formula: T_E = T_W / |1 + 2π V cos α / (g T_W)| (deep-water Doppler, α = 0 head seas), written out
here independently of the code's ω form; the Circular's nomogram 3 T_W² / (3 T_W + V_kn cos α) agrees to
about 1 % (criteria.md §3: 6.67 s vs 6.69 s for T_W = 10 s, 15 kn, head seas).
"""

from __future__ import annotations

import numpy as np
import pytest

from seakeep_core import InputError, SeaState, spectrum
from seakeep_core.decision import ImoGuidance, encounter_period, imo_zones, polar

G = 9.81
KN = 1852.0 / 3600.0

# (T_W [s], α [deg], V [kn], T_E by hand [s])  — the last rows are following seas where ωe changes sign
CASES = [
    (10.0, 0.0, 15.0, 6.6924),     # head seas: 10 / (1 + 0.49424)
    (10.0, 180.0, 15.0, 19.7723),  # following: 10 / (1 − 0.49424)
    (8.0, 90.0, 20.0, 8.0),        # beam seas: no Doppler shift
    (12.0, 135.0, 10.0, 14.8912),  # quartering: 12 / (1 − 0.19416)
    (8.0, 180.0, 30.0, 33.9547),   # overtaking the waves: 1 − 1.23561 < 0, |.| = 0.23561
    (8.0, 225.0, 40.0, 48.5019),    # quartering, faster than the waves: |1 − 1.16494| = 0.16494
]


def hand(tw, alpha_deg, v_kn):
    return tw / abs(1.0 + 2 * np.pi * v_kn * KN * np.cos(np.deg2rad(alpha_deg)) / (G * tw))


@pytest.mark.parametrize(("tw", "alpha", "v", "expected"), CASES)
def test_encounter_period_table(tw, alpha, v, expected):
    """encounter_period against the table (hand values to 1e-4 relative) and the hand formula (1e-12)."""
    te = encounter_period(tw, np.deg2rad(alpha), v * KN, G)
    assert te == pytest.approx(expected, rel=1e-4)
    assert te == pytest.approx(hand(tw, alpha, v), rel=1e-12)


def test_encounter_period_sign_change_and_nomogram():
    """Following seas: T_E grows to ∞ where V cos α = −c (ωe = 0) and falls again beyond (|ωe|); IMO's
    nomogram formula within 1 % where it applies (criteria.md §3)."""
    tw = 8.0
    c = G * tw / (2 * np.pi)  # phase speed [m/s]
    assert np.isinf(encounter_period(tw, np.pi, c, G))
    below, above = encounter_period(tw, np.pi, [0.9 * c, 1.1 * c], G)
    assert below == pytest.approx(tw / 0.1) and above == pytest.approx(tw / 0.1)
    assert encounter_period(tw, np.deg2rad(225.0), 40 * KN, G) == pytest.approx(hand(tw, 225.0, 40.0), rel=1e-12)
    nomogram = 3 * 10.0**2 / (3 * 10.0 + 15.0)
    assert encounter_period(10.0, 0.0, 15 * KN, G) == pytest.approx(nomogram, rel=0.01)


def long_crested(hs, tp, wave_from_deg):
    """A long-crested JONSWAP sea from a compass direction (one wave system with tp, hs, direction)."""
    theta = np.deg2rad(np.mod(270.0 - wave_from_deg, 360.0))
    return SeaState.from_components([(spectrum("jonswap", hs=hs, tp=tp), theta, None)],
                                    omega=np.linspace(0.2, 4.0, 77))


def zones_at(guidance, sea, alpha_deg, v_kn, wave_from_deg=0.0):
    """Zones at encounter angles α (the course is the waves' from-direction + α), speeds in knots."""
    course = np.deg2rad(wave_from_deg + np.asarray(alpha_deg, dtype=float))
    psi = np.mod(np.pi / 2 - course, 2 * np.pi)
    return imo_zones(guidance, sea, psi, np.asarray(v_kn, dtype=float) * KN)


def test_surf_riding_sector_and_speed():
    """§4.2.1: 135° < α < 225° and V > 1.8 √L kn; L = 100 m gives 18 kn."""
    z = zones_at(ImoGuidance(ship_length=100.0), long_crested(3.0, 10.0, 0.0), [130.0, 140.0, 180.0, 220.0, 230.0],
                 [17.0, 19.0])["imo_surf_riding"].values
    np.testing.assert_array_equal(z, [[False, False], [False, True], [False, True], [False, True], [False, False]])


def test_successive_high_waves():
    """§4.2.2, L = 100 m, T_W = 10 s (λ = 156 m > 80 m), Hs = 5 m > 4 m: following seas 1.8 ≤ T_E/T_W ≤ 3
    for V cos α = −(0.444…0.667)·g T_W/2π, i.e. 13.5–20.2 kn, and again past the waves' speed (40.5–47.2 kn)."""
    g = ImoGuidance(ship_length=100.0, g=G)
    z = zones_at(g, long_crested(5.0, 10.0, 90.0), [180.0], [10.0, 13.0, 14.0, 20.0, 21.0, 41.0, 47.0, 48.0],
                 wave_from_deg=90.0)["imo_high_wave_attack"].values[0]
    np.testing.assert_array_equal(z, [False, False, True, True, False, True, True, False])
    low = zones_at(g, long_crested(3.0, 10.0, 90.0), [180.0], [16.0], wave_from_deg=90.0)
    assert not low["imo_high_wave_attack"].values.any()  # Hs 3 m < 0.04 L
    short = zones_at(g, long_crested(5.0, 6.0, 90.0), [180.0], [8.0], wave_from_deg=90.0)
    assert not short["imo_high_wave_attack"].values.any()  # λ = 56 m < 0.8 L


def test_synchronous_and_parametric_rolling():
    """§4.2.3: T_R = 20 s, T_W = 10 s. Following seas at 15 kn: T_E = 19.77 s (ratio 0.989) → synchronous and
    parametric; beam seas: T_E = T_W = 10 s = T_R/2 → parametric only; head seas 15 kn: T_E = 6.69 s → neither."""
    g = ImoGuidance(ship_length=100.0, roll_period=20.0, g=G)
    z = zones_at(g, long_crested(2.0, 10.0, 0.0), [180.0, 90.0, 0.0], [15.0])
    np.testing.assert_array_equal(z["imo_synchronous_roll"].values[:, 0], [True, False, False])
    np.testing.assert_array_equal(z["imo_parametric_roll"].values[:, 0], [True, True, False])
    np.testing.assert_allclose(z["imo_encounter_period"].values[0, :, 0], [hand(10.0, a, 15.0) for a in (180, 90, 0)],
                               rtol=1e-9)
    narrow = zones_at(ImoGuidance(ship_length=100.0, roll_period=20.0, synchronous_band=(0.995, 1.005)),
                      long_crested(2.0, 10.0, 0.0), [180.0], [15.0])
    assert not narrow["imo_synchronous_roll"].values.any()  # the band is a parameter
    none = zones_at(ImoGuidance(ship_length=100.0), long_crested(2.0, 10.0, 0.0), [180.0, 90.0], [15.0])
    assert not none["imo_synchronous_roll"].values.any() and not none["imo_parametric_roll"].values.any()


def test_sea_and_swell_are_separate_wave_systems():
    """Two components → two wave systems (their own T_p and direction); zones are the union."""
    sea = SeaState.from_components([(spectrum("jonswap", hs=2.0, tp=6.0), 0.0, None),
                                    (spectrum("jonswap", hs=2.0, tp=14.0), np.pi / 2, None)],
                                   omega=np.linspace(0.2, 4.0, 77))
    z = imo_zones(ImoGuidance(ship_length=100.0, roll_period=14.0), sea, np.array([0.0]), np.array([0.0]))
    assert z.sizes["wave_system"] == 2
    np.testing.assert_allclose(z["wave_system_period"].values, [6.0, 14.0])
    assert z["imo_synchronous_roll"].values.all()  # at rest T_E = T_W = 14 s = T_R of the swell


def test_measured_spectrum_is_one_system_at_its_peak():
    """A sea state without component parameters: Hs = 4√m0, T_W from the peak of S(ω)."""
    sea = long_crested(3.0, 10.0, 0.0)
    bare = SeaState(sea.omega, sea.direction, sea.variance)
    z = imo_zones(ImoGuidance(ship_length=100.0), bare, np.array([0.0]), np.array([0.0]))
    assert float(z["wave_system_hs"][0]) == pytest.approx(3.0, rel=0.02)
    assert float(z["wave_system_period"][0]) == pytest.approx(10.0, rel=0.05)


def test_roll_period_from_motions_and_bad_input():
    """from_motions reads natural_periods["roll"]; a missing one, or nonsense bands, are clear errors."""

    motions = type("Motions", (), {"natural_periods": {"heave": 7.0, "roll": 16.5}})()
    assert ImoGuidance.from_motions(motions, 120.0).roll_period == 16.5
    with pytest.raises(InputError, match="natural roll period"):
        ImoGuidance.from_motions(type("M", (), {"natural_periods": {}})(), 120.0)
    with pytest.raises(InputError, match="synchronous_band"):
        ImoGuidance(ship_length=100.0, synchronous_band=(1.1, 0.9))
    with pytest.raises(InputError, match="ship_length"):
        ImoGuidance(ship_length=-1.0)


def test_zones_in_the_polar(transfers, criteria, sea_swell):
    """polar(imo=...) carries the zone booleans on its own grid, equal to imo_zones at the cells' ψ."""
    guidance = ImoGuidance(ship_length=60.0, roll_period=12.0)
    ds = polar(transfers, criteria, sea_swell, speeds=[0.0, 2.5, 5.0], imo=guidance)
    direct = imo_zones(guidance, sea_swell, ds["psi"].values, ds["speed"].values)
    for zone in ("imo_surf_riding", "imo_high_wave_attack", "imo_synchronous_roll", "imo_parametric_roll"):
        assert ds[zone].dims == ("ship_heading", "speed") and ds[zone].dtype == bool
        np.testing.assert_array_equal(ds[zone].values, direct[zone].values)
    assert ds["imo_parametric_roll"].values.any()
