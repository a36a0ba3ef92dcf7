"""SeaState.from_components / from_grid / batch: energy bookkeeping, directions, warnings, speed.

References: m0 = Hs²/16 for exactly normalised spectra (definition of Hm0); spreading integrates to
1 (criteria.md §4.5); the cell integrals of _grid are exact to Gauss–Legendre accuracy.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from seakeep_spectra import Cos2s, Cosn, Jonswap, LongCrested, PiersonMoskowitz

import seakeep_core
from seakeep_core import SeakeepWarning, SeaState


def test_variance_sums_to_hs_squared_over_16():
    """Default grids: Σ variance = m0 = Hs²/16 within 0.5 % (default ω range holds ≥ 99.8 % of m0),
    for an exactly normalised JONSWAP with cos² spreading."""
    s = Jonswap(hs=3.0, tp=9.0, gamma=3.3, normalisation="exact")
    ss = SeaState.from_components([(s, 0.4, Cosn(n=2))])
    assert not ss.is_batched and ss.n_sea_states == 1
    assert ss.m0 == pytest.approx(3.0**2 / 16, rel=5e-3)
    assert ss.m0 <= 3.0**2 / 16 * 1.001
    assert ss.direction.size == 36 and ss.variance.shape == (ss.omega.size, 36)
    assert ss.parameters["tp"] == 9.0 and ss.parameters["direction"] == pytest.approx(0.4)


@pytest.mark.parametrize("gamma", [1.0, 3.3, 7.0])
@pytest.mark.parametrize("tp", [4.0, 12.0, 22.0])
def test_default_grid_captures_energy(gamma, tp):
    """The default ω grid captures ≥ 99.5 % of m0 (brief) and at most 100.1 % (trapezoid error)."""
    s = Jonswap(hs=2.0, tp=tp, gamma=gamma)
    ss = SeaState.from_components([(s, 0.0, None)])
    assert 0.995 <= ss.m0 / s.moments((0,))[0] <= 1.001


def test_sea_plus_swell_adds_variance_and_keeps_directions():
    """Sea (cos², towards 30°) + swell (long-crested, towards 203°): total m0 is the sum of the parts,
    the swell energy sits exactly on 203° and nowhere else behind the wind sea's ±90° sector."""
    sea = Jonswap(hs=2.5, tp=7.0, normalisation="exact")
    swell = PiersonMoskowitz(hs=1.5, tp=14.0)
    w = np.linspace(0.2, 4.0, 300)
    d_sea, d_swell = np.deg2rad(30.0), np.deg2rad(203.0)
    ss = SeaState.from_components([(sea, d_sea, Cosn(n=2)), (swell, d_swell, None)], omega=w)
    parts = [SeaState.from_components([c], omega=w, direction=ss.direction)
             for c in ((sea, d_sea, Cosn(n=2)), (swell, d_swell, None))]
    assert ss.m0 == pytest.approx(parts[0].m0 + parts[1].m0, rel=1e-12)
    assert ss.direction.size == 37  # 36 defaults + the swell direction
    j = int(np.argmin(np.abs(ss.direction - d_swell)))
    assert ss.direction[j] == pytest.approx(d_swell, abs=1e-12)
    np.testing.assert_allclose(parts[1].variance[:, j].sum(), parts[1].m0, rtol=1e-12)
    assert ss.hs == pytest.approx(np.hypot(2.5, 1.5), rel=5e-3)
    assert {"hs", "hs_0", "hs_1", "tp_0", "tp_1", "direction_0", "direction_1"} <= set(ss.parameters)


def test_long_crested_alone_uses_exact_direction_only():
    """All components long-crested, no grid: the direction grid is exactly their directions."""
    ss = SeaState.from_components([(PiersonMoskowitz(hs=1.0, tp=8.0), 1.0, LongCrested()),
                                   (PiersonMoskowitz(hs=1.0, tp=12.0), -1.5, None)])
    np.testing.assert_allclose(ss.direction, np.sort(np.mod([1.0, -1.5], 2 * np.pi)))


@pytest.mark.parametrize("spreading", [Cosn(n=2), Cosn(n=8), Cos2s(s=10), Cos2s(s=75)])
@pytest.mark.parametrize("mean", [0.0, 0.123, np.pi, 5.9])
def test_spreading_cells_conserve_energy(spreading, mean):
    """Direction cells tile the circle: the directional weights sum to 1 within 1e-7 (Gauss–Legendre on
    ≤ 2° sub-cells), also on a coarse non-uniform user grid and for narrow swell spreading."""
    w = np.linspace(0.3, 3.0, 50)
    s = PiersonMoskowitz(hs=2.0, tp=9.0)
    e1 = np.sum(s.density(w) * seakeep_core.waves._grid.frequency_weights(w))
    for direction in (None, np.deg2rad([0, 20, 50, 95, 130, 180, 230, 270, 300, 330])):
        ss = SeaState.from_components([(s, mean, spreading)], omega=w, direction=direction)
        assert ss.m0 == pytest.approx(e1, rel=1e-7)


def test_open_direction_gap_loses_energy_and_warns():
    """A sector grid (gap > 2× median spacing) leaves the energy inside the gap out, and says so."""
    w = np.linspace(0.3, 3.0, 80)
    sector = np.deg2rad(np.arange(0, 91, 10))  # 0…90°, open gap 90…360°
    with pytest.warns(SeakeepWarning, match=r"captures only"):
        ss = SeaState.from_components([(PiersonMoskowitz(hs=2.0, tp=9.0), np.deg2rad(45), Cosn(n=2))], omega=w,
                                      direction=sector)
    lower, upper = seakeep_core.waves._grid.direction_cells(ss.direction)
    assert lower[0] == pytest.approx(-np.deg2rad(5)) and upper[-1] == pytest.approx(np.deg2rad(95))


def test_mean_direction_of_spread_sea():
    """The circular mean of the directional distribution equals the component's mean direction (1e-6)."""
    ss = SeaState.from_components([(Jonswap(hs=2.0, tp=8.0), 2.0, Cos2s(s=20))])
    d = ss.variance.sum(axis=0)
    assert np.angle(np.sum(d * np.exp(1j * ss.direction))) == pytest.approx(2.0, abs=1e-6)


def test_user_grid_missing_energy_warns_with_fraction():
    """A grid stopping below the spectral peak misses most energy: SeakeepWarning with the fraction."""
    s = Jonswap(hs=2.0, tp=10.0)
    w = np.linspace(0.05, 0.5, 40)  # peak at 0.63 rad/s
    with pytest.warns(SeakeepWarning, match=r"captures only \d+\.\d% of the spectral energy"):
        ss = SeaState.from_components([(s, 0.0, None)], omega=w)
    assert ss.m0 < 0.5 * s.moments((0,))[0]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        SeaState.from_components([(s, 0.0, None)], omega=np.linspace(0.3, 4.0, 200))


def test_batched_components_equal_individual_sea_states():
    """Array-valued spectra and mean directions build a batch identical to one-by-one sea states."""
    hs, tp = np.array([1.0, 2.0, 4.0]), np.array([6.0, 9.0, 13.0])
    mean = np.array([0.0, 1.0, 4.0])
    w, th = np.linspace(0.2, 6.0, 120), np.deg2rad(np.arange(0, 360, 15))
    batch = SeaState.from_components([(Jonswap(hs=hs, tp=tp), mean, Cosn(n=4))], omega=w, direction=th)
    assert batch.is_batched and batch.n_sea_states == 3
    for i in range(3):
        single = SeaState.from_components([(Jonswap(hs=hs[i], tp=tp[i]), mean[i], Cosn(n=4))], omega=w,
                                          direction=th)
        np.testing.assert_allclose(batch.select(i).variance, single.variance, rtol=1e-12)
        assert batch.select(i).parameters["tp"] == pytest.approx(tp[i])
    again = SeaState.batch([batch.select(i) for i in range(3)])
    np.testing.assert_array_equal(again.variance, batch.variance)


def test_batch_of_thousand_jonswap():
    """The vectorised batch path: 1 000 JONSWAP sea states (DNV γ) on 100 ω × 36 θ with cos-2s in one call
    (its speed is a benchmark matter, not a test's). Energy check: m0 per sea state equals the trapezoid
    sum of its 1-D spectrum (1e-9)."""
    rng = np.random.default_rng(1)
    hs, tp = rng.uniform(0.5, 8.0, 1000), rng.uniform(5.0, 16.0, 1000)
    w, th = np.linspace(0.15, 5.0, 100), np.deg2rad(np.arange(0, 360, 10))
    ss = SeaState.from_components([(Jonswap(hs=hs, tp=tp), 0.7, Cos2s(s=10))], omega=w, direction=th)
    assert ss.variance.shape == (1000, 100, 36)
    e1 = np.sum(Jonswap(hs=hs, tp=tp).density(w) * seakeep_core.waves._grid.frequency_weights(w), axis=-1)
    np.testing.assert_allclose(ss.m0, e1, rtol=1e-9)


def test_from_grid_density_and_sorting():
    """from_grid: Σ variance = ∫∫ E dω dθ (trapezoid in ω, cells in θ) for a separable density
    E = S(ω) D(θ); unsorted directions in any range are wrapped and sorted with their values."""
    w = np.linspace(0.1, 3.0, 200)
    th = np.deg2rad(np.arange(-180, 180, 5))
    s, d = PiersonMoskowitz(hs=3.0, tp=10.0), Cos2s(s=8)
    e = s.density(w)[:, None] * d.density(th - 1.0)[None, :]
    perm = np.random.default_rng(0).permutation(th.size)
    ss = SeaState.from_grid(w, th[perm], e[:, perm])
    assert np.all(np.diff(ss.direction) > 0) and ss.direction.min() >= 0
    assert ss.m0 == pytest.approx(np.trapezoid(s.density(w), w), rel=1e-6)
    assert ss.parameters["tp"] == pytest.approx(10.0, rel=0.02)


@pytest.mark.parametrize(("call", "match"), [
    (lambda: SeaState.from_grid([0.5, 0.4], [0, 1], np.ones((2, 2))), "strictly increasing"),
    (lambda: SeaState.from_grid([0.4, 0.5], [0, 2 * np.pi], np.ones((2, 2))), "duplicate directions"),
    (lambda: SeaState.from_grid([0.4, 0.5], [0, 1], -np.ones((2, 2))), r"got -1.0 at index \(0, 0\)"),
    (lambda: SeaState.from_grid([0.4, 0.5], [0, 1], np.ones((3, 2))), "must have shape"),
    (lambda: SeaState.from_grid([0.4, 0.5], [0.0], np.ones((2, 1))), "at least 2 directions"),
    (lambda: SeaState.from_components([]), "at least one"),
    (lambda: SeaState.from_components([(1.0, 0.0, None)]), "expected a seakeep Spectrum"),
    (lambda: SeaState.from_components([(Jonswap(hs=[1, 2], tp=8), [0.0, 1.0, 2.0], None)]), "different numbers"),
    (lambda: SeaState.batch([]), "non-empty"),
])
def test_bad_input(call, match):
    with pytest.raises(seakeep_core.InputError, match=match):
        call()


def test_batch_requires_same_grid():
    a = SeaState.from_components([(PiersonMoskowitz(hs=1.0, tp=8.0), 0.0, None)], omega=np.linspace(0.2, 3, 50))
    b = SeaState.from_components([(PiersonMoskowitz(hs=1.0, tp=8.0), 0.0, None)], omega=np.linspace(0.2, 3, 51))
    with pytest.raises(seakeep_core.InputError, match="different omega/direction grid"):
        SeaState.batch([a, b])


def test_default_grid_captures_energy_of_all_spectra():
    """Default grid ≥ 99.5 % of m0 also for two-peak, ITTC and batched spectra (brief requirement)."""
    from seakeep_spectra import Issc, JonswapIttc, OchiHubble, Torsethaugen

    for s in (Torsethaugen(hs=7.0, tp=11.0), Torsethaugen(hs=np.array([1.0, 4.0, 9.0]), tp=np.array([4.0, 15.0, 12.0])),
              OchiHubble(hs=np.array([2.0, 6.0]), par=5), Issc(hs=2.0, tz=6.0), JonswapIttc(hs=1.0, tp=[3.0, 30.0])):
        ss = SeaState.from_components([(s, 0.0, None)])
        fraction = np.atleast_1d(ss.m0) / s.moments((0,))[0]
        assert np.all((fraction >= 0.995) & (fraction <= 1.001))
