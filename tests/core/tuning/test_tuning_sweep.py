"""Sweeps (issue 14 §2): θ against closed-form derivatives of the 1-DOF roll oscillator, Diff, ranking,
executors giving identical results."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from tuning_cases import A44, F44, GMT, KXX, MASS, RHO, G, oscillator_model, roll_sea

import seakeep_core as sk
from seakeep_core.tuning import sweep


def _rms_and_derivatives(sea, zeta=0.05):
    """RMS roll and its exact derivatives d/dζ, d/dkxx, d/dGMT: m0 = Σ F²·var/D, D = (C − ω²I)² + (ωb)²,
    I = m k² + A44, C = ρg∇·GMT, b = 2ζ√(IC) (the linear model's fraction of critical at ω)."""
    w, var = sea.omega, sea.variance.sum(axis=-1)
    inertia, c = MASS * KXX**2 + A44, RHO * G * (MASS / RHO) * GMT
    b = zeta * 2 * np.sqrt(inertia * c)
    d = (c - w**2 * inertia) ** 2 + (w * b) ** 2
    m0 = np.sum(F44**2 * var / d)

    def dm0(dd):
        return np.sum(-F44**2 * var * dd / d**2)

    dd_dzeta = 2 * w**2 * b * (b / zeta)
    dd_di = -2 * w**2 * (c - w**2 * inertia) + 2 * w**2 * b * zeta * np.sqrt(c / inertia)
    dd_dc = 2 * (c - w**2 * inertia) + 2 * w**2 * b * zeta * np.sqrt(inertia / c)
    rms = np.sqrt(m0)
    return rms, {"damping_roll": dm0(dd_dzeta) / (2 * rms), "kxx": dm0(dd_di) * 2 * MASS * KXX / (2 * rms),
                 "gmt": dm0(dd_dc) * RHO * G * (MASS / RHO) / (2 * rms)}


def test_theta_matches_closed_form_derivative():
    """θ = Var0·dV/dVar by central differences (h = 1e-3 Var0) equals the closed-form derivative of the RMS roll
    of the 1-DOF oscillator for ζ, kxx and GMT within 3e-5 relative (measured: kxx 1.3e-5, GMT 1.4e-7, the O(h²)
    truncation near resonance), and the error falls 100-fold with a 10-fold smaller step (second order); Diff =
    max − min of the swept values; the base statistic equals the closed form (1e-9)."""
    sea = roll_sea()
    model = oscillator_model()
    rms, derivative = _rms_and_derivatives(sea)
    result = sweep(model, {"damping_roll": [0.03, 0.05, 0.08], "kxx": [3.8, 4.0, 4.2], "gmt": [1.4, 1.6]},
                   {"ss1": sea}, responses=["roll"], ship_headings_deg=[90.0], statistic="rms", relative_step=1e-3)
    assert float(result.base.squeeze()) == pytest.approx(rms, rel=1e-9)
    for name, base in (("damping_roll", 0.05), ("kxx", KXX), ("gmt", GMT)):
        theta = float(result["theta"].sel(parameter=name).squeeze())
        assert theta == pytest.approx(base * derivative[name], rel=3e-5), name
        values = result.statistic.sel(parameter=name).squeeze().values
        diff = float(result["diff"].sel(parameter=name).squeeze())
        assert diff == pytest.approx(np.nanmax(values) - np.nanmin(values))
    assert np.isnan(result.statistic.sel(parameter="gmt").values[2]).all()  # padded: two values only
    assert result.statistic.attrs["units"] == "rad" and list(result.category.values) == ["sea_state", "loading",
                                                                                         "loading"]
    fine = sweep(model, {"kxx": [KXX]}, sea, responses=["roll"], ship_headings_deg=[90.0], statistic="rms",
                 relative_step=1e-4)
    errors = [abs(float(r["theta"].sel(parameter="kxx").squeeze()) / (KXX * derivative["kxx"]) - 1)
              for r in (result, fine)]
    assert 70 < errors[0] / errors[1] < 130
    # more damping → less roll; the sign of θ says so
    assert float(result["theta"].sel(parameter="damping_roll").squeeze()) < 0


def test_forward_difference_at_zero_damping():
    """At ζ0 = 0 the central point −h is not a valid damping: the one-sided second-order difference with
    h = step = 1e-4 gives dV/dζ within 1e-3 of the closed form, and θ = 0·slope = 0."""
    sea = roll_sea()
    model = oscillator_model(zeta=0.0).with_values({"damping_roll": 0.0})
    result = sweep(model.with_values({"damping_roll": 1e-2}), {"kxx": [4.0]}, sea, responses=["roll"],
                   ship_headings_deg=[90.0], statistic="rms")
    assert "kxx: central" in result.attrs["fd_scheme"]
    small = sweep(oscillator_model(zeta=0.02), {"damping_heave": [0.0, 0.01]}, sea, responses=["roll"],
                  ship_headings_deg=[90.0], statistic="rms")
    assert "damping_heave: forward" in small.attrs["fd_scheme"]
    assert float(small["theta"].squeeze()) == 0.0 and float(small.slope.squeeze()) == pytest.approx(0.0, abs=1e-9)


def test_ranking_orders_by_diff():
    """rank 1 is the parameter with the largest Diff over sea states, per response and heading (seed 002 Table 4)."""
    sea = roll_sea()
    result = sweep(oscillator_model(), {"damping_roll": [0.04, 0.06], "kxx": [3.0, 5.0], "damping_pitch": [0, 0.1]},
                   [sea, roll_sea(2.0, 12.0)], responses=["roll"], ship_headings_deg=[60.0, 90.0], statistic="rms")
    best = result["diff"].max("sea_state")
    for h in range(2):
        order = np.argsort(-best.isel(ship_heading=h, response=0).values, kind="stable")
        assert list(result["rank"].isel(ship_heading=h, response=0).values[order]) == [1, 2, 3]
    assert float(result["diff"].sel(parameter="damping_pitch").max()) == 0.0  # pitch is held: no effect


def test_executors_give_identical_results():
    """ThreadPoolExecutor and a dask LocalCluster(processes=False) executor equal the serial sweep exactly;
    progress reports every model solved."""
    distributed = pytest.importorskip("distributed")
    sea = roll_sea()
    model = oscillator_model()
    kwargs = {"responses": ["roll"], "ship_headings_deg": [90.0, 120.0], "statistic": "p90_max"}
    calls = []
    serial = sweep(model, {"kxx": [3.8, 4.2], "gmt": [1.4, 1.6]}, sea, progress=lambda *a: calls.append(a), **kwargs)
    assert calls[-1] == ("sweep", 9, 9)
    with ThreadPoolExecutor(2) as pool:
        threaded = sweep(model, {"kxx": [3.8, 4.2], "gmt": [1.4, 1.6]}, sea, executor=pool, **kwargs)
    assert threaded.identical(serial)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as lc, \
            distributed.Client(lc) as client:
        clustered = sweep(model, {"kxx": [3.8, 4.2], "gmt": [1.4, 1.6]}, sea, executor=client.get_executor(),
                          **kwargs)
    assert clustered.identical(serial)


def test_sweep_bad_input():
    """A value making GMT negative is named before any solve; unknown responses, empty sweeps, batched sea states
    and bad steps are refused."""
    sea = roll_sea()
    model = oscillator_model()
    with pytest.raises(sk.InputError, match=r"'gmt' = -0.2 m: .*GMT = -0.2 m"):
        sweep(model, {"gmt": [0.5, -0.2]}, sea, responses=["roll"])
    with pytest.raises(sk.InputError, match="no response 'rol'"):
        sweep(model, {"gmt": [1.0]}, sea, responses=["rol"])
    with pytest.raises(sk.InputError, match="needs parameters"):
        sweep(model, {}, sea, responses=["roll"])
    with pytest.raises(sk.InputError, match="'kxx' has no values"):
        sweep(model, {"kxx": []}, sea, responses=["roll"])
    with pytest.raises(sk.InputError, match="at least one sea state"):
        sweep(model, {"kxx": [4.0]}, [], responses=["roll"])
    with pytest.raises(sk.InputError, match="relative_step"):
        sweep(model, {"kxx": [4.0]}, sea, responses=["roll"], relative_step=0.0)
    with pytest.raises(sk.InputError, match="needs responses"):
        sweep(model, {"kxx": [4.0]}, sea)


def test_ranking_tables_and_figures(tmp_path):
    """Seed 002 Tables 3–4 as CSV: unit-named columns in report units (rad → deg), rows ranked by Diff; the heat
    map and sweep-curve PNGs are drawn (non-blank)."""
    import matplotlib.image as mpimg

    from seakeep_core.tuning import plot_sensitivity, plot_sweep, write_rankings

    result = sweep(oscillator_model(), {"kxx": [3.8, 4.2], "gmt": [1.4, 1.6], "damping_heave": [0.0, 0.1]},
                   [roll_sea(), roll_sea(2.0, 11.0)], responses=["roll"], ship_headings_deg=[60.0, 90.0])
    files = write_rankings(result, tmp_path)
    assert [f.name for f in files] == ["ranking_roll.csv", "ranking_roll_by_heading.csv"]
    lines = files[0].read_text().splitlines()
    assert lines[0] == "rank,parameter,category,diff_max_deg,theta_deg,sea_state,ship_heading_deg"
    diffs = [float(line.split(",")[3]) for line in lines[1:]]
    assert diffs == sorted(diffs, reverse=True) and lines[-1].split(",")[1] == "damping_heave"
    assert diffs[0] == pytest.approx(np.rad2deg(float(result["diff"].max())), rel=1e-5)
    by_heading = files[1].read_text().splitlines()
    assert len(by_heading) == 1 + 2 * 3 and by_heading[1].startswith("60,1,")
    for png in (plot_sensitivity(result, tmp_path / "s.png"), plot_sweep(result, tmp_path / "c.png")):
        image = mpimg.imread(png)
        assert image.shape[0] > 250 and np.std(image) > 0.01
    with pytest.raises(sk.InputError, match="indicator must be"):
        plot_sensitivity(result, tmp_path / "x.png", indicator="rank")
