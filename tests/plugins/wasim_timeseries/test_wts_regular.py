"""Regular-wave RAO estimation against known linear systems.

References: (1) the 1-DOF oscillator of conftest.py, H(ω) = 1/(1 − (ω/ωₙ)² + 2iζω/ωₙ), ωₙ = 0.8 rad/s,
ζ = 0.1, started from rest (exact transient); (2) the Capytaine box-barge motion RAOs
(``box_barge_reference.npz``, conjugated to e^{+iωt}) as a known 6-DOF complex RAO, and its
excitation forces for the restrained-body estimate. Error budget of the single-bin estimate with
white noise of standard deviation σ on N samples of a harmonic of amplitude |X|: δ|X|/|X| ≈ σ√(2/N)
/|X| (least squares); the tolerances below are ≥ 5× that.
"""

from __future__ import annotations

import numpy as np
import pytest
import seakeep_wasim_timeseries as wts

from seakeep_core import InputError, conventions

DOF_UNITS = {"surge": "m", "sway": "m", "heave": "m", "roll": "deg", "pitch": "deg", "yaw": "deg"}


@pytest.mark.parametrize("omega", [0.4, 0.7, 0.8, 1.0, 1.5])
def test_oscillator_from_rest(known, omega):
    """Amplitude within 0.3 % and phase within 0.2° of H(ω), with 2 % noise and the start-up transient
    (decaying as e^{−ζωₙt}, 0.08 s⁻¹) removed by the default trim (first quarter of 900 s). Keeping the
    transient (transient=0) is visibly worse at resonance."""
    rng = np.random.default_rng(3)
    t = np.arange(0.0, 900.0, 0.1)
    eta, x = known.regular_from_rest(omega, t, amplitude=1.7, phase=0.3)
    x = x + 0.02 * np.abs(known.H(omega)) * 1.7 * rng.standard_normal(t.size)
    ts = wts.TimeSeries(time=t, channels={"wave": eta, "heave": x})
    fit = wts.fit_regular(ts)
    ratio = fit.amplitude["heave"] / fit.amplitude["wave"] / known.H(omega)
    assert fit.omega == pytest.approx(omega, rel=1e-5)
    assert abs(ratio) == pytest.approx(1.0, abs=3e-3)
    assert np.rad2deg(abs(np.angle(ratio))) < 0.2
    assert abs(fit.amplitude["wave"]) == pytest.approx(1.7, rel=1e-4)
    assert fit.residual["wave"] < 1e-3 and fit.residual["heave"] < 0.05
    assert fit.n_periods == int((0.75 * 900) * omega / (2 * np.pi))
    assert fit.window[1] - fit.window[0] == pytest.approx(fit.n_periods * 2 * np.pi / omega, abs=0.15)
    assert fit.window[1] == pytest.approx(t[-1], abs=0.15)
    if omega == 0.8:
        raw = wts.fit_regular(ts, transient=0.0)
        assert abs(raw.amplitude["heave"] / raw.amplitude["wave"] / known.H(omega) - 1) > 0.01


def test_given_frequency_and_too_short_records(known):
    t = np.arange(0.0, 100.0, 0.1)
    eta, x = known.regular_from_rest(1.0, t)
    ts = wts.TimeSeries(time=t, channels={"wave": eta, "heave": x})
    fit = wts.fit_regular(ts, omega=1.0, transient=60.0)
    assert fit.omega == 1.0 and fit.n_periods == 6
    with pytest.raises(InputError, match=r"only 1 whole periods of 6\.283 s remain after the 90 s transient"):
        wts.fit_regular(ts, omega=1.0, transient=90.0)
    with pytest.raises(InputError, match="transient must be in"):
        wts.fit_regular(ts, transient=200.0)


@pytest.fixture(scope="module")
def barge_runs(tmp_path_factory, writer, data_dir):
    """Regular runs of the box barge (3 ω × 2 headings), motions from its known RAO, roll/pitch/yaw in deg,
    0.5 % noise, written to files."""
    ref = np.load(data_dir / "hydro" / "generated" / "box_barge" / "box_barge_reference.npz")
    pick_w, pick_h = [1, 4, 7], [2, 4]  # ω = 0.5, 1.1, 1.7 rad/s; headings 90°, 180°
    rao = np.conj(ref["rao"])[np.ix_(pick_w, pick_h)]
    omega, heading = ref["rao_omega"][pick_w], ref["wave_direction_rad"][pick_h]
    rng = np.random.default_rng(11)
    folder, paths = tmp_path_factory.mktemp("barge"), []
    for i, w in enumerate(omega):
        t = np.arange(0.0, 40 * 2 * np.pi / w, 0.05)
        for j, beta in enumerate(heading):
            a = 0.8
            eta = a * np.cos(w * t + 1.1)
            cols = {"wave": ("m", eta)}
            for k, (dof, unit) in enumerate(DOF_UNITS.items()):
                motion = np.real(rao[i, j, k] * a * np.exp(1j * (w * t + 1.1)))
                motion = motion + 0.005 * a * np.abs(rao[:, :, k]).max() * rng.standard_normal(t.size)
                cols[dof] = (unit, np.rad2deg(motion) if unit == "deg" else motion)
            paths.append(writer(folder / f"run_{i}_{j}.csv", t, cols,
                                metadata={"heading_deg": np.rad2deg(beta), "kind": "regular"}))
    return paths, omega, heading, rao


def test_six_dof_rao_from_files(barge_runs):
    """Every DOF within 1 % of the largest value of that DOF's RAO and 1 % relative where
    significant (> 10 % of the largest), phases within 1°; deg columns converted to rad/m."""
    paths, omega, heading, rao = barge_runs
    est = wts.estimate_rao(paths)
    np.testing.assert_allclose(est.omega, omega, rtol=1e-6)
    np.testing.assert_allclose(est.heading, heading, atol=1e-9)
    got = est.data.values[:, :, 0, :]
    scale = np.abs(rao).max(axis=(0, 1))
    assert np.all(np.abs(got - rao) <= 0.01 * scale)
    big = np.abs(rao) > 0.1 * scale
    np.testing.assert_allclose(np.abs(got[big]), np.abs(rao[big]), rtol=0.01)
    assert np.rad2deg(np.max(np.abs(np.angle(got[big] / rao[big])))) < 1.0
    assert est.info["method"] == "regular" and len(est.info["runs"]) == 6
    residual = est.info["quality"].values[:, :, 0, :]
    assert residual[big].max() < 0.1  # a DOF with ~zero response (surge in beam seas) is all noise: ≈ 1
    assert residual[np.abs(rao) < 1e-3 * scale].min() > 0.9


def test_incomplete_grid_is_refused(barge_runs):
    paths, *_ = barge_runs
    with pytest.raises(InputError, match=r"do not fill the \(omega, heading, speed\) grid.*1 of 6 points missing"):
        wts.estimate_rao(paths[:-1])
    with pytest.raises(InputError, match="a second run at heading 90 deg"):
        wts.estimate_rao([paths[0], paths[0]])


def test_missing_channels(tmp_path, writer, known):
    t = np.arange(0.0, 100.0, 0.1)
    eta, x = known.regular_from_rest(1.0, t)
    path = writer(tmp_path / "heave_only.csv", t, {"wave": ("m", eta), "heave": ("m", x)},
                  metadata={"heading_deg": 180})
    with pytest.raises(InputError, match=r"no channel.*surge, sway, roll, pitch, yaw.*missing_dofs='zero'"):
        wts.estimate_rao([path])
    est = wts.estimate_rao([path], missing_dofs="zero")
    assert est.info["missing_dofs"] == ["pitch", "roll", "surge", "sway", "yaw"]
    assert np.all(est.data.sel(dof="roll").values == 0) and np.isnan(est.info["quality"].sel(dof="roll")).all()
    no_heading = writer(tmp_path / "no_heading.csv", t, {"wave": ("m", eta), "heave": ("m", x)})
    with pytest.raises(InputError, match="wave heading is unknown"):
        wts.estimate_rao([no_heading], missing_dofs="zero")


@pytest.mark.parametrize("given_frequency", [False, True])
def test_forward_speed_head_seas(given_frequency):
    """U = 5 m/s, β = 180°: the records oscillate at ωe = ω + kU (deep water); the wave frequency is
    recovered from ωe (Newton, unique for U cos β ≤ 0) to 1e-6 and the RAO to 0.1 %."""
    omega, speed, beta = 0.6, 5.0, np.pi
    omega_e = float(conventions.encounter_frequency(omega, beta, speed))
    t = np.arange(0.0, 60 * 2 * np.pi / omega_e, 0.05)
    h = 0.7 * np.exp(0.4j)
    eta, heave = np.cos(omega_e * t), np.real(h * np.exp(1j * omega_e * t))
    meta = {"heading_deg": "180", "speed": "5.0", "kind": "regular"}
    if given_frequency:
        meta["wave_period"] = str(2 * np.pi / omega)
    ts = wts.TimeSeries(time=t, channels={"wave": eta, "heave": heave}, metadata=meta)
    est = wts.estimate_rao([ts], missing_dofs="zero")
    assert est.omega[0] == pytest.approx(omega, rel=1e-6) and est.speed.tolist() == [5.0]
    assert complex(est.dof("heave").values.ravel()[0]) == pytest.approx(h, rel=1e-3)


def test_overtaking_waves_conjugate():
    """β = 0, U = 5 m/s, ω = 2.5 rad/s: ωe = ω − ω²U/g < 0; the record at |ωe| carries conj(H) and the
    estimator returns H (rel 1e-3). Without the wave frequency the following-sea case is refused."""
    omega, speed = 2.5, 5.0
    omega_e = float(conventions.encounter_frequency(omega, 0.0, speed))
    assert omega_e < 0
    t = np.arange(0.0, 60 * 2 * np.pi / abs(omega_e), 0.05)
    h = 0.3 * np.exp(-1.2j)
    eta, pitch = np.real(np.exp(1j * omega_e * t)), np.real(h * np.exp(1j * omega_e * t))
    meta = {"heading_deg": "0", "speed": "5", "wave_frequency": "2.5"}
    ts = wts.TimeSeries(time=t, channels={"wave": eta, "pitch": pitch}, metadata=meta)
    est = wts.estimate_rao([ts], missing_dofs="zero", method="regular")
    assert complex(est.dof("pitch").values.ravel()[0]) == pytest.approx(h, rel=1e-3)
    del meta["wave_frequency"]
    with pytest.raises(InputError, match=r"following waves with speed.*wave_frequency"):
        wts.estimate_rao([wts.TimeSeries(time=t, channels={"wave": eta, "pitch": pitch}, metadata=meta)],
                         missing_dofs="zero", method="regular")


def test_excitation_of_a_restrained_body(tmp_path, writer, data_dir):
    """Box-barge excitation (Capytaine, conjugated) at 2 ω, β = 135°, forces written in kN and kN·m with
    1 % noise: recovered within 1 % of each DOF's largest value, returned in the HydroDB layout."""
    ref = np.load(data_dir / "hydro" / "generated" / "box_barge" / "box_barge_reference.npz")
    rng = np.random.default_rng(5)
    paths = []
    for i in (3, 6):
        w, x = ref["omega"][i], np.conj(ref["excitation_force"][i, 3])
        t = np.arange(0.0, 30 * 2 * np.pi / w, 0.05)
        cols = {"wave": ("m", np.cos(w * t))}
        for k, name in enumerate(("fx", "fy", "fz", "mx", "my", "mz")):
            force = np.real(x[k] * np.exp(1j * w * t)) + 0.01 * np.abs(x).max() * rng.standard_normal(t.size)
            cols[name] = ("kN" if k < 3 else "kN·m", force / 1e3)
        paths.append(writer(tmp_path / f"force_{i}.csv", t, cols, metadata={"heading_deg": 135}))
    ds = wts.estimate_excitation(paths)
    assert ds["excitation"].dims == ("speed", "omega", "heading", "influenced_dof")
    expected = np.conj(ref["excitation_force"][[3, 6], 3])
    got = ds["excitation"].values[0, :, 0]
    assert np.all(np.abs(got - expected) <= 0.01 * np.abs(expected).max(axis=0))
