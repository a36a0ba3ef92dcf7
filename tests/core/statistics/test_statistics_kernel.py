"""The spectral-moment kernel ``response_moments``: closed forms, brute force, invariants, bad input."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

import seakeep_core
from seakeep_core import InputError, SeakeepWarning, response_moments

G = 9.81
GRID10 = np.deg2rad(np.arange(0.0, 360.0, 10.0))


def _oscillator(omega, wn, zeta):
    return 1.0 / (wn**2 - omega**2 + 2j * zeta * wn * omega)


def test_white_noise_oscillator_closed_form(grid_sea, make_transfer, trapezoid):
    """1-DOF oscillator H = 1/(ωn² − ω² + 2iζωnω) in white noise S(ω) = S0 (one-sided, ω > 0).

    Closed form (Crandall & Mark 1963, "Random Vibration in Mechanical Systems", and Newland 1993,
    "An Introduction to Random Vibrations", §7): ∫_{-∞}^{∞} dω / |k − mω² + icω|² = π/(k c); with m = 1,
    k = ωn², c = 2ζωn and an even integrand, m0 = ∫_0^∞ |H|² S0 dω = π S0/(4 ζ ωn³) and
    m2 = ∫_0^∞ ω²|H|² S0 dω = π S0/(4 ζ ωn). The grid stops at Ω = 20 ωn; the tail beyond is
    integrated separately (scipy quad) and subtracted. Tolerance 1e-4: trapezoid error
    ≈ (Δω/(ζωn))²/12 = 1.3e-5 for Δω = ζωn/25.
    """
    wn, zeta, s0 = 0.8, 0.05, 0.7
    omega = np.arange(0.0, 20 * wn, zeta * wn / 25)
    transfer = make_transfer(lambda w, b, u: _oscillator(w, wn, zeta) + 0 * b, omega, [np.pi])
    sea = grid_sea(omega, np.array([np.pi]), (s0 * trapezoid(omega))[:, None])
    m = response_moments(transfer, sea, orders=(0, 2)).squeeze()
    tail0 = quad(lambda w: abs(_oscillator(w, wn, zeta)) ** 2, omega[-1], np.inf)[0]
    tail2 = quad(lambda w: w**2 * abs(_oscillator(w, wn, zeta)) ** 2, omega[-1], np.inf)[0]
    assert float(m.sel(order=0)) == pytest.approx(s0 * (np.pi / (4 * zeta * wn**3) - tail0), rel=1e-4)
    assert float(m.sel(order=2)) == pytest.approx(s0 * (np.pi / (4 * zeta * wn) - tail2), rel=1e-4)


def _brute_force(values, heading, omega, direction, variance, psi, speed, order):
    """Independent triple loop: periodic np.interp of |H|²|ωe|^n in heading, ωe = ω − ω²U cos β/g."""
    total = 0.0
    for iw, w in enumerate(omega):
        product = np.abs(values[iw]) ** 2 * np.abs(w - w**2 * speed * np.cos(heading) / G) ** order
        for idir, theta in enumerate(direction):
            beta = np.mod(theta - psi, 2 * np.pi)
            total += np.interp(beta, np.append(heading, 2 * np.pi), np.append(product, product[0])) * \
                variance[iw, idir]
    return total


@pytest.mark.parametrize("method", ["heading_first", "frequency_first"])
def test_kernel_matches_brute_force(method, grid_sea):
    """Both contraction orders equal an independent loop implementation (rounding, rel 1e-12)."""
    rng = np.random.default_rng(3)
    omega = np.linspace(0.2, 2.0, 25)
    speeds = np.array([0.0, 3.0, 6.0])
    values = rng.normal(size=(2, 25, 36, 3)) + 1j * rng.normal(size=(2, 25, 36, 3))
    transfer = xr.DataArray(values, dims=("response", "omega", "heading", "speed"),
                            coords={"response": ["a", "b"], "omega": omega, "heading": GRID10, "speed": speeds},
                            attrs={"g": G})
    direction = np.deg2rad(np.arange(3.0, 360.0, 15.0))
    variance = rng.random((3, 25, direction.size))
    psi = np.deg2rad([0.0, 7.5, 200.0])
    m = response_moments(transfer, grid_sea(omega, direction, variance), ship_heading=psi, speed=[6.0, 0.0],
                         method=method)
    assert m.dims == ("response", "ship_heading", "speed", "sea_state", "order")
    for r, p, u, s, n in [(0, 0, 0, 0, 0), (1, 1, 0, 2, 2), (0, 2, 1, 1, 3), (1, 2, 0, 0, 1)]:
        speed = [6.0, 0.0][u]
        expected = _brute_force(values[r, :, :, list(speeds).index(speed)], GRID10, omega, direction,
                                variance[s], psi[p], speed, [0, 1, 2, 4][n])
        assert float(m[r, p, u, s, n]) == pytest.approx(expected, rel=1e-12)


def test_frequency_interpolation_exact_for_linear_transfer(grid_sea, make_transfer):
    """Real/imag parts linear in ω are interpolated exactly onto another ω grid (rel 1e-12)."""
    omega_t = np.linspace(0.2, 2.0, 10)
    transfer = make_transfer(lambda w, b, u: (1 + 2 * w) + 1j * (3 - w) + 0 * b, omega_t, GRID10)
    omega_s = np.linspace(0.25, 1.95, 37)
    var = np.full((37, 1), 0.01)
    m0 = response_moments(transfer, grid_sea(omega_s, np.array([np.pi]), var), orders=(0,)).item()
    assert m0 == pytest.approx(np.sum(((1 + 2 * omega_s) ** 2 + (3 - omega_s) ** 2) * 0.01), rel=1e-12)


def test_energy_outside_the_transfer_range_warns(grid_sea, make_transfer):
    transfer = make_transfer(lambda w, b, u: 1.0 + 0 * w * b, np.linspace(0.5, 1.5, 11), GRID10)
    omega = np.linspace(0.1, 2.0, 20)
    with pytest.warns(SeakeepWarning, match=r"outside the transfer's frequency range \[0.5, 1.5\]"):
        m0 = response_moments(transfer, grid_sea(omega, np.array([0.0]), np.ones((20, 1))), orders=(0,)).item()
    assert m0 == pytest.approx(np.sum((omega >= 0.5 - 1e-12) & (omega <= 1.5 + 1e-12)))  # zero outside


def test_output_shapes_and_coordinates(grid_sea, make_transfer):
    transfer = make_transfer(lambda w, b, u: 1.0 + 0 * w * b * u, np.linspace(0.2, 2, 5), GRID10, [0.0, 2.0])
    sea = grid_sea(np.linspace(0.2, 2, 5), np.array([0.0]), np.ones((3, 5, 1)), labels=("a", "b", "c"),
                   parameters={"hs": np.array([1.0, 2.0, 3.0])})
    m = response_moments(transfer, sea, ship_heading=0.3, speed=2.0)
    assert m.dims == ("ship_heading", "speed", "sea_state", "order")
    assert list(m["sea_state"].values) == ["a", "b", "c"] and list(m["hs"].values) == [1.0, 2.0, 3.0]
    assert list(m["order"].values) == [0, 1, 2, 4] and m["speed"].item() == 2.0


@settings(max_examples=25, deadline=None)
@given(scale=st.floats(0.1, 10.0), psi=st.floats(0.0, 2 * np.pi), speed_index=st.integers(0, 1))
def test_moments_scale_with_hs_squared(scale, psi, speed_index):
    """Linear theory: variance ∝ Hs², so every moment scales exactly with scale² (rel 1e-12)."""
    rng = np.random.default_rng(11)
    omega = np.linspace(0.3, 1.8, 12)
    values = rng.normal(size=(12, 36, 2)) + 1j * rng.normal(size=(12, 36, 2))
    transfer = xr.DataArray(values, dims=("omega", "heading", "speed"),
                            coords={"omega": omega, "heading": GRID10, "speed": [0.0, 4.0]})
    var = rng.random((12, 8))
    direction = np.linspace(0, 2 * np.pi, 8, endpoint=False)

    def sea(v):
        return type("Sea", (), {"omega": omega, "direction": direction, "variance": v})()

    speed = [0.0, 4.0][speed_index]
    base = response_moments(transfer, sea(var), ship_heading=psi, speed=speed)
    scaled = response_moments(transfer, sea(var * scale**2), ship_heading=psi, speed=speed)
    np.testing.assert_allclose(scaled.values, scale**2 * base.values, rtol=1e-12)


def _mirrored_rao(rng, n_w):
    """RAO of a port/starboard-symmetric ship on the 10° grid: X(2π − β) = ±X(β), − for sway, roll, yaw."""
    half = rng.normal(size=(n_w, 19, 1, 6)) + 1j * rng.normal(size=(n_w, 19, 1, 6))  # 0°…180°
    half[:, [0, 18], :, 1::2] = 0.0  # sway/roll/yaw vanish in head and following seas
    full = np.concatenate([half, half[:, 17:0:-1]], axis=1)
    sign = np.array([-1.0 if d in seakeep_core.conventions.ANTISYMMETRIC_DOFS else 1.0
                     for d in seakeep_core.conventions.DOFS])
    full[:, 19:] *= sign
    return full


@settings(max_examples=25, deadline=None)
@given(psi=st.floats(0.0, 2 * np.pi), theta_mean=st.floats(0.0, 2 * np.pi), n=st.integers(1, 8))
def test_port_starboard_symmetry_of_sway_and_roll(psi, theta_mean, n):
    """Mirror the sea (θ → −θ) and the ship heading (ψ → −ψ): sway/roll statistics of a symmetric ship are
    unchanged (their transfers only change sign). Exact up to rounding because the 10° grid is symmetric: the
    interpolation weights of ψ and −ψ round differently (hypothesis found 1.6e-9 relative on a small moment),
    so 1e-8 relative and 1e-12 of the largest moment."""
    rng = np.random.default_rng(5)
    omega = np.linspace(0.3, 1.8, 10)
    rao = _mirrored_rao(rng, omega.size)
    transfer = xr.DataArray(rao[:, :, 0, [1, 3]], dims=("omega", "heading", "response"),
                            coords={"omega": omega, "heading": GRID10, "response": ["sway", "roll"]})
    direction = np.deg2rad(np.arange(0.0, 360.0, 15.0))
    rel = np.angle(np.exp(1j * (direction - theta_mean)))
    var = np.outer(rng.random(10), np.where(np.abs(rel) < np.pi / 2, np.cos(rel) ** n, 0.0))
    sea = type("Sea", (), {"omega": omega, "direction": direction, "variance": var})()
    mirrored = type("Sea", (), {"omega": omega, "direction": np.mod(-direction, 2 * np.pi), "variance": var})()
    a = response_moments(transfer, sea, ship_heading=psi)
    b = response_moments(transfer, mirrored, ship_heading=-psi)
    np.testing.assert_allclose(a.values, b.values, rtol=1e-8, atol=1e-12 * float(np.abs(a).max()))


# -- bad input ---------------------------------------------------------------------------------


def test_uncovered_relative_headings_raise_naming_them(grid_sea, make_transfer):
    half = np.deg2rad(np.arange(0.0, 181.0, 15.0))
    transfer = make_transfer(lambda w, b, u: 1.0 + 0 * w * b, np.linspace(0.2, 2, 5), half)
    sea = grid_sea(np.linspace(0.2, 2, 5), np.deg2rad([90.0, 270.0]), np.ones((5, 2)))
    with pytest.raises(InputError, match=r"do not cover the relative wave headings 270°.*expand_headings"):
        response_moments(transfer, sea)
    # on the half circle itself it works; a zero-energy direction is not needed
    sea_ok = grid_sea(np.linspace(0.2, 2, 5), np.deg2rad([90.0, 270.0]), np.c_[np.ones(5), np.zeros(5)])
    assert response_moments(transfer, sea_ok, orders=(0,)).item() == pytest.approx(5.0)


def test_single_heading_transfer_needs_an_exact_match(grid_sea, make_transfer):
    transfer = make_transfer(lambda w, b, u: 1.0 + 0 * w * b, np.linspace(0.2, 2, 5), [np.pi])
    sea = grid_sea(np.linspace(0.2, 2, 5), np.array([np.pi + 0.1]), np.ones((5, 1)))
    with pytest.raises(InputError, match=r"185\.7°"):
        response_moments(transfer, sea)


def test_missing_speed_raises_naming_it(grid_sea, make_transfer):
    transfer = make_transfer(lambda w, b, u: 1.0 + 0 * w * b * u, np.linspace(0.2, 2, 5), GRID10, [0.0, 5.0])
    sea = grid_sea(np.linspace(0.2, 2, 5), np.array([0.0]), np.ones((5, 1)))
    with pytest.raises(InputError, match=r"speed\(s\) 3 m/s \(5.832 kn\) not in the transfer's speeds \[0.0, 5.0\]"):
        response_moments(transfer, sea, speed=3.0)


def test_nan_transfer_raises_naming_the_point(grid_sea, make_transfer):
    transfer = make_transfer(lambda w, b, u: 1.0 + 0 * w * b, np.linspace(0.2, 2, 5), GRID10, label="acc")
    transfer[2, 9] = np.nan
    sea = grid_sea(np.linspace(0.2, 2, 5), np.array([np.pi / 2]), np.ones((5, 1)))
    with pytest.raises(InputError, match=r"'acc' has 1 non-finite value\(s\), first at omega=1\.1 rad/s, heading=90°"):
        response_moments(transfer, sea)


@pytest.mark.parametrize(("change", "match"), [
    (lambda s: s.__class__(s.omega, s.direction, -s.variance), "variance must be finite and >= 0"),
    (lambda s: s.__class__(s.omega, s.direction, s.variance[:, :1].T), "variance has shape"),
    (lambda s: s.__class__(s.omega * np.nan, s.direction, s.variance), "sea-state omega"),
])
def test_bad_sea_state_raises(change, match, grid_sea, make_transfer):
    transfer = make_transfer(lambda w, b, u: 1.0 + 0 * w * b, np.linspace(0.2, 2, 5), GRID10)
    sea = grid_sea(np.linspace(0.2, 2, 5), np.array([0.0, 1.0]), np.ones((5, 2)))
    with pytest.raises(InputError, match=match):
        response_moments(transfer, change(sea))


def test_bad_transfer_and_orders_raise(grid_sea, make_transfer):
    sea = grid_sea(np.linspace(0.2, 2, 5), np.array([0.0]), np.ones((5, 1)))
    good = make_transfer(lambda w, b, u: 1.0 + 0 * w * b, np.linspace(0.2, 2, 5), GRID10)
    with pytest.raises(InputError, match="unexpected"):
        response_moments(good.expand_dims(dof=["heave"]), sea)
    with pytest.raises(InputError, match=r"heading must be strictly increasing in \[0, 2π\)"):
        response_moments(good.assign_coords(heading=GRID10 + 2 * np.pi), sea)
    with pytest.raises(InputError, match="orders"):
        response_moments(good, sea, orders=(-1,))
    with pytest.raises(InputError, match=r"xarray\.DataArray"):
        response_moments(np.ones((5, 36)), sea)


def test_real_sea_states_from_the_waves_package(make_transfer):
    """seakeep_core.SeaState (long-crested, spread, batched) through the kernel: a unit transfer gives the
    sea state's own m0 (rel 1e-12); batch labels and parameters become sea_state coordinates."""
    omega = np.linspace(0.05, 4.0, 400)
    unit = make_transfer(lambda w, b, u: 1.0 + 0 * w * b, omega, GRID10)
    jonswap = seakeep_core.spectrum("jonswap", hs=2.0, tp=9.0)
    long_crested = seakeep_core.SeaState.from_components([(jonswap, np.pi, None)])
    spread = seakeep_core.SeaState.from_components([(jonswap, np.pi, seakeep_core.spreading("cos2s", s=10))])
    for sea in (long_crested, spread):
        assert response_moments(unit, sea, orders=(0,), energy_tolerance=1e-2).item() == pytest.approx(
            sea.m0, rel=1e-12)
    batch = seakeep_core.SeaState.batch([seakeep_core.SeaState.from_components(
        [(seakeep_core.spectrum("jonswap", hs=hs, tp=9.0), np.pi, None)], omega=omega) for hs in (2.0, 3.0)])
    m = response_moments(unit, batch, orders=(0,)).sel(order=0)
    assert list(m["sea_state"].values) == ["0", "1"] and list(m["hs"].values) == [2.0, 3.0]
    assert float(m[0, 0, 1] / m[0, 0, 0]) == pytest.approx(9.0 / 4.0, rel=1e-12)
