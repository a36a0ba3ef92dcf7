"""Forward-speed corrections of a zero-speed database (Salvesen, Tuck & Faltinsen 1970).

References:
* STF (1970), SNAME Trans. 78, Table 1 without end terms: A35 = A35⁰ − U/ω² B33⁰,
  B35 = B35⁰ + U A33⁰, A53 = A53⁰ + U/ω² B33⁰, B53 = B53⁰ − U A33⁰, A55 = A55⁰ + U²/ω² A33⁰,
  B55 = B55⁰ + U²/ω² B33⁰; A26 = A26⁰ + U/ω² B22⁰, B26 = B26⁰ − U A22⁰, A62 = A62⁰ − U/ω² B22⁰,
  B62 = B62⁰ + U A22⁰, A66 = A66⁰ + U²/ω² A22⁰, B66 = B66⁰ + U²/ω² B22⁰, and for roll–yaw the
  same with A24⁰, B24⁰. Checked on analytic coefficients to rtol 1e-12 (rounding only).
* STF diffraction: F5^D = −∫(x + U/iωe) h3 dx, F6^D = ∫(x + U/iωe) h2 dx, i.e. ΔF5 = −(U/iωe) F3^D,
  ΔF6 = +(U/iωe) F2^D (rtol 1e-12).
* Timman & Newman (1962): A_jk(U) = A_kj(−U), B_jk(U) = B_kj(−U) (hypothesis, rtol 1e-9).
* Munk moment (Newman 1977, *Marine Hydrodynamics*, ch. 4): a slender body advancing at U with heave
  velocity w feels the destabilising pitch moment M_y = (A33 − A11) U w, bow-down positive in
  seakeep axes (y to port); so −ΔB53·w = +U A33⁰ w, which fixes the signs in our axes.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import xarray as xr
from hypothesis import given, settings
from hypothesis import strategies as st

import seakeep_core as sk
from seakeep_core.conventions import encounter_frequency
from seakeep_core.hydrodb._forward_speed import stf_radiation

SURGE, SWAY, HEAVE, ROLL, PITCH, YAW = range(6)
SPEEDS = [0.0, 2.0, 3.0]


@pytest.fixture(scope="module")
def zero_and_fast(analytic_db):
    zero = analytic_db()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # U ≤ 3 m/s on ω ≥ 0.2 rad/s: ωe stays above the clip
        fast = zero.with_forward_speed(SPEEDS)
    return zero.dataset, fast.dataset


def _ab(ds, speed=None):
    a, b = ds["added_mass"], ds["radiation_damping"]
    if speed is not None:
        a, b = a.sel(speed=speed), b.sel(speed=speed)
    return a.values.squeeze(), b.values.squeeze()


@pytest.mark.parametrize("speed", [2.0, 3.0])
def test_stf_heave_pitch_and_sway_roll_yaw_relations(zero_and_fast, speed):
    zero, fast = zero_and_fast
    a0, b0 = _ab(zero)
    a, b = _ab(fast, speed)
    u = speed
    w2 = zero["omega"].values ** 2
    pairs = {  # (j, k): (ΔA, ΔB)
        (HEAVE, PITCH): (-u / w2 * b0[:, HEAVE, HEAVE], u * a0[:, HEAVE, HEAVE]),
        (PITCH, HEAVE): (u / w2 * b0[:, HEAVE, HEAVE], -u * a0[:, HEAVE, HEAVE]),
        (PITCH, PITCH): (u**2 / w2 * a0[:, HEAVE, HEAVE], u**2 / w2 * b0[:, HEAVE, HEAVE]),
        (SWAY, YAW): (u / w2 * b0[:, SWAY, SWAY], -u * a0[:, SWAY, SWAY]),
        (YAW, SWAY): (-u / w2 * b0[:, SWAY, SWAY], u * a0[:, SWAY, SWAY]),
        (ROLL, YAW): (u / w2 * b0[:, SWAY, ROLL], -u * a0[:, SWAY, ROLL]),
        (YAW, ROLL): (-u / w2 * b0[:, SWAY, ROLL], u * a0[:, SWAY, ROLL]),
        (YAW, YAW): (u**2 / w2 * a0[:, SWAY, SWAY], u**2 / w2 * b0[:, SWAY, SWAY]),
        (HEAVE, HEAVE): (0.0, 0.0), (SWAY, SWAY): (0.0, 0.0), (ROLL, ROLL): (0.0, 0.0),
        (SWAY, ROLL): (0.0, 0.0), (HEAVE, SURGE): (0.0, 0.0),
        (SURGE, PITCH): (-u / w2 * b0[:, SURGE, HEAVE], u * a0[:, SURGE, HEAVE]),  # same mode rule
    }
    for (j, k), (da, db) in pairs.items():
        label = f"{j + 1}{k + 1}"
        np.testing.assert_allclose(a[:, j, k], a0[:, j, k] + da, rtol=1e-12, atol=1e-9, err_msg=f"A{label}")
        np.testing.assert_allclose(b[:, j, k], b0[:, j, k] + db, rtol=1e-12, atol=1e-9, err_msg=f"B{label}")
    # the published symmetry forms
    a33, b33, a22, b22 = a0[:, HEAVE, HEAVE], b0[:, HEAVE, HEAVE], a0[:, SWAY, SWAY], b0[:, SWAY, SWAY]
    np.testing.assert_allclose(a[:, HEAVE, PITCH] - a[:, PITCH, HEAVE], -2 * u * b33 / w2, rtol=1e-12)
    np.testing.assert_allclose(b[:, HEAVE, PITCH] - b[:, PITCH, HEAVE], 2 * u * a33, rtol=1e-12)
    np.testing.assert_allclose(a[:, SWAY, YAW] - a[:, YAW, SWAY], 2 * u * b22 / w2, rtol=1e-12)
    np.testing.assert_allclose(b[:, SWAY, YAW] - b[:, YAW, SWAY], -2 * u * a22, rtol=1e-12)


def test_zero_speed_is_reproduced_exactly(zero_and_fast):
    zero, fast = zero_and_fast
    for name in ("added_mass", "radiation_damping", "excitation", "diffraction", "froude_krylov",
                 "added_mass_inf"):
        np.testing.assert_array_equal(fast[name].sel(speed=0.0).values, zero[name].values[0])
    assert "added_mass_zero" not in fast
    sk.HydroDB(fast).validate()


def test_munk_moment_sign_in_seakeep_axes(zero_and_fast):
    """Upward heave velocity w > 0 at U > 0: extra pitch moment −ΔB53·w = +U·A33⁰·w, bow down (> 0)."""
    zero, fast = zero_and_fast
    a0, b0 = _ab(zero)
    _, b = _ab(fast, 3.0)
    moment = -(b[:, PITCH, HEAVE] - b0[:, PITCH, HEAVE]) * 1.0
    assert np.all(moment > 0)
    np.testing.assert_allclose(moment, 3.0 * a0[:, HEAVE, HEAVE], rtol=1e-12)


def test_diffraction_speed_term_at_the_encounter_frequency(zero_and_fast):
    zero, fast = zero_and_fast
    omega, heading = zero["omega"].values, zero["heading"].values
    u = 3.0
    we = encounter_frequency(omega[:, None], heading[None, :], u, np.inf, 9.81)
    d0 = zero["diffraction"].values[0]
    x0 = zero["excitation"].values[0]
    x = fast["excitation"].sel(speed=u).values
    expected = x0.copy()
    expected[..., PITCH] += -(u / (1j * we)) * d0[..., HEAVE]
    expected[..., YAW] += (u / (1j * we)) * d0[..., SWAY]
    np.testing.assert_allclose(x, expected, rtol=1e-12)
    np.testing.assert_array_equal(fast["froude_krylov"].sel(speed=u).values, zero["froude_krylov"].values[0])
    np.testing.assert_allclose(fast["diffraction"].sel(speed=u).values - d0, x - x0, rtol=1e-12, atol=1e-6)


@settings(max_examples=40, deadline=None)
@given(u=st.floats(-8.0, 8.0), omega=st.floats(0.2, 3.0), seed=st.integers(0, 2**31))
def test_timman_newman_symmetry_and_parity_in_speed(u, omega, seed):
    """A(U) = A(−U)ᵀ; the symmetric part of A(U) − A⁰ is even in U, the antisymmetric part odd."""
    rng = np.random.default_rng(seed)
    m = rng.normal(size=(2, 6, 6))
    a0, b0 = (x @ x.T * 1e5 for x in m)  # symmetric zero-speed coefficients
    a_p, b_p = stf_radiation(a0[None], b0[None], [omega], u)
    a_m, b_m = stf_radiation(a0[None], b0[None], [omega], -u)
    scale = np.abs(a0).max() * (1 + (u / omega) ** 2) + np.abs(b0).max() * abs(u) / omega**2
    np.testing.assert_allclose(a_p[0], a_m[0].T, rtol=1e-9, atol=1e-12 * scale)
    np.testing.assert_allclose(b_p[0], b_m[0].T, rtol=1e-9, atol=1e-12 * scale * omega)
    sym = (a_p[0] - a0) + (a_p[0] - a0).T
    np.testing.assert_allclose(sym, (a_m[0] - a0) + (a_m[0] - a0).T, rtol=1e-9, atol=1e-12 * scale)


def test_encounter_method_keeps_zero_speed_coefficients(analytic_db):
    zero = analytic_db()
    enc = zero.with_forward_speed([0.0, 5.0], method="encounter").dataset
    for name in ("added_mass", "radiation_damping", "excitation"):
        for u in (0.0, 5.0):
            np.testing.assert_array_equal(enc[name].sel(speed=u).values, zero.dataset[name].values[0])
    assert enc.attrs["forward_speed_method"].startswith("encounter")


def test_without_diffraction_the_excitation_is_kept_with_a_warning(analytic_db):
    ds = analytic_db().dataset.drop_vars(["diffraction", "froude_krylov"])
    with pytest.warns(sk.SeakeepWarning, match="no separate diffraction force"):
        fast = sk.HydroDB(ds).with_forward_speed([2.0]).dataset
    np.testing.assert_array_equal(fast["excitation"].values, ds["excitation"].values)


def test_near_zero_encounter_frequency_is_regularised_with_a_warning(analytic_db):
    """U = 8 m/s, β = 0: ωe = ω − ω²U/g vanishes at ω = g/U ≈ 1.23 rad/s (following seas)."""
    db = analytic_db(heading=[0.0, np.pi])
    with pytest.warns(sk.SeakeepWarning, match="below min_encounter_omega = 0.1 rad/s"):
        fast = db.with_forward_speed([8.0]).dataset
    assert np.all(np.isfinite(fast["excitation"].values))
    head = fast["excitation"].sel(heading=np.pi).values  # head seas: ωe = ω + ω²U/g, never clipped
    we = db.omega + db.omega**2 * 8.0 / 9.81
    d0 = db.dataset["diffraction"].sel(heading=np.pi).values[0]
    x0 = db.dataset["excitation"].sel(heading=np.pi).values[0]
    np.testing.assert_allclose(head[0, :, PITCH] - x0[:, PITCH], -(8.0 / (1j * we)) * d0[:, HEAVE],
                               rtol=1e-12)


def test_expansion_and_forward_speed_commute(analytic_db):
    half = analytic_db(heading=np.deg2rad([0, 45, 90, 135, 180]))
    a = half.with_forward_speed([2.0]).expand_headings().dataset
    b = half.expand_headings().with_forward_speed([2.0]).dataset
    xr.testing.assert_allclose(a["excitation"], b["excitation"], rtol=1e-13)


def test_bad_requests_raise_clear_errors(analytic_db):
    zero = analytic_db()
    with pytest.raises(sk.InputError, match="method must be one of stf, encounter"):
        zero.with_forward_speed([1.0], method="magic")
    with pytest.raises(sk.InputError, match="strictly increasing"):
        zero.with_forward_speed([2.0, 1.0])
    with pytest.raises(sk.InputError, match="min_encounter_omega must be > 0"):
        zero.with_forward_speed([1.0], min_encounter_omega=0.0)
    with pytest.raises(sk.HydroDBError, match="start from zero-speed data"):
        zero.with_forward_speed([0.0, 1.0]).with_forward_speed([2.0])
    at_rest = analytic_db(omega=np.linspace(0.0, 2.0, 6))
    with pytest.raises(sk.HydroDBError, match="singular at omega = 0"):
        at_rest.with_forward_speed([1.0])
    assert at_rest.with_forward_speed([1.0], method="encounter") is not None


def test_signs_agree_with_capytaine_forward_speed_solution(data_dir, capytaine_converter,
                                                           capytaine_reader):
    """Independent sign check: Capytaine 3.0.0's own 3-D forward-speed solution of the box barge
    (shared/data box_barge_speed.nc, U = 2 m/s, Fn = 0.14) against STF applied to its U = 0 slice.

    The box is not slender and has a transom (STF end terms omitted), so only the signs and rough
    size of the speed-induced antisymmetric couplings are compared: B35 − B53 (STF: +2U A33⁰) within
    35 %, A35 − A53 (STF: −2U B33⁰/ωe²) within a factor 2.2 (measured ratios Capytaine/STF 0.81–1.01
    and 0.50–0.86; STF evaluated at Capytaine's ωe by interpolating the 4-frequency zero-speed data).
    """
    raw = capytaine_reader(data_dir / "hydro/generated/box_barge/box_barge_speed.nc")
    still = raw.sel(forward_speed=0.0)
    for name in ("added_mass", "radiation_damping"):  # at U = 0 they do not depend on the heading
        still[name] = still[name].isel(wave_direction=0, drop=True)
    stf = capytaine_converter(still).with_forward_speed([2.0])
    pairs = {"B": ("radiation_damping", 0.65, 1.35), "A": ("added_mass", 0.45, 1.0 / 0.45)}
    dofs = ["Heave", "Pitch"]
    for beta in raw.wave_direction.values:
        we = raw["encounter_omega"].sel(forward_speed=2.0, wave_direction=beta).values
        inside = (we >= 0.5) & (we <= 1.4)
        ours = stf.interp(omega=we[inside]).dataset
        for name, lo, hi in pairs.values():
            cpt = raw[name].sel(forward_speed=2.0, wave_direction=beta).isel(omega=np.flatnonzero(inside))
            cpt_anti = (cpt.sel(influenced_dof=dofs[0], radiating_dof=dofs[1])
                        - cpt.sel(influenced_dof=dofs[1], radiating_dof=dofs[0])).values
            m = ours[name].isel(speed=0)
            stf_anti = (m.sel(influenced_dof="heave", radiating_dof="pitch")
                        - m.sel(influenced_dof="pitch", radiating_dof="heave")).values
            ratio = cpt_anti / stf_anti
            assert np.all((ratio > lo) & (ratio < hi)), (name, beta, ratio)
