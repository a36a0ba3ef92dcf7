"""Values of a parameter entering only M or B solved in one stacked solve, on one grid per study (issue 14 §2).

Sources: the stacked solve against :func:`seakeep_core.solve_motions` of each value on the same grid (brute
force, the same equations solved one by one), including Ikeda's stochastic linearisation on the shipped
monohull; the common grid against each value's own refined grid and against a 3000-point grid (brute force);
θ against a ten times smaller finite-difference step.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from tuning_cases import oscillator_model, roll_sea

import seakeep_core as sk
from seakeep_core.errors import InputError
from seakeep_core.motions._stacked import solve_stacked
from seakeep_core.tuning import PARAMETERS, Measurement, TuningModel, identify, predict, sweep
from seakeep_core.tuning._grid import common_grid, model_grid, with_grid
from seakeep_core.tuning._predict import grid_statistics

SPEED = 10.0 * sk.conventions.KNOT
HEADINGS = np.deg2rad([60.0, 90.0, 120.0, 150.0])


@pytest.fixture(scope="module")
def ikeda(repo_root):
    """The shipped monohull with its Ikeda roll damping linearised in the design sea state, at 10 kn."""
    model = TuningModel.from_analysis(repo_root / "examples" / "monohull" / "analysis.toml")
    return model.evolve(speeds=[SPEED], headings=np.deg2rad(np.arange(0.0, 360.0, 30.0)))  # a short-crested sea


@pytest.fixture(scope="module")
def linear(ikeda):
    damping = sk.damping("linear", fraction={"roll": 0.03, "heave": 0.02, "pitch": 0.02})
    return ikeda.evolve(headings=HEADINGS, damping=(damping,))


def _stacked_vs_single(model, name, values):
    models = [model.with_values({name: v}) for v in values]
    db = model.prepared([SPEED])
    omegas = db.omega[db.omega > 0]
    options = {k: v for k, v in model.solve_options.items() if k != "refine"}
    stacked = solve_stacked(db, [m.loading for m in models], [m.damping for m in models], omegas=omegas,
                            speeds=[SPEED], headings=model.headings, sea_state=model.linearise_in, **options)
    single = [sk.solve_motions(db, m.loading, damping=m.damping, speeds=[SPEED], headings=model.headings,
                               omegas=omegas, sea_state=model.linearise_in, **options) for m in models]
    return stacked, single


@pytest.mark.parametrize("name, values", [("kxx", [5.5, 6.1, 6.7]), ("bk_breadth", [0.0, 0.27, 0.5]),
                                          ("damping_roll", [0.0, 0.03, 0.1])])
def test_stacked_equals_single_with_ikeda_linearisation(ikeda, name, values):
    """An M-only (kxx) and B-only (bilge keel, additional roll fraction) parameter, with Ikeda's damping
    linearised stochastically per value: the stacked RAOs equal each value's own solve on the same grid
    (rtol 1e-9 of the largest amplitude of each DOF), and so do the converged σ_φ̇ (rtol 1e-9); the values do
    differ from one another (the test is not trivially equal)."""
    stacked, single = _stacked_vs_single(ikeda, name, values)
    for a, b in zip(stacked, single, strict=True):
        scale = np.abs(b.data.values).max(axis=(0, 1, 2))
        assert np.all(np.abs(a.data.values - b.data.values) <= 1e-9 * scale)
        np.testing.assert_allclose(a.info["roll_velocity_std"], b.info["roll_velocity_std"], rtol=1e-9)
    roll = [r.data.sel(dof="roll").values for r in stacked]
    assert np.max(np.abs(roll[0] - roll[-1])) > 1e-3 * np.abs(roll[0]).max()


def test_stacked_refuses_a_stiffness_change(linear):
    """GMT changes the restoring matrix: the stacked solve refuses it (values solved one by one instead)."""
    models = [linear.with_values({"gmt": v}) for v in (0.7, 0.9)]
    db = linear.prepared([SPEED])
    with pytest.raises(InputError, match="restoring matrix"):
        solve_stacked(db, [m.loading for m in models], [m.damping for m in models], omegas=db.omega[db.omega > 0],
                      speeds=[SPEED], headings=HEADINGS)


def test_declared_effects_match_what_the_values_change(ikeda):
    """Every stackable parameter leaves the restoring matrix unchanged when its value changes by 10 % (or its
    step from 0); every parameter entering the stiffness changes it (or is a speed/depth, per value anyway)."""
    base = ikeda.loading.restoring_matrix(ikeda.hydrostatics())
    for name, p in PARAMETERS.items():
        if name in ("speed", "water_depth", "ycg"):
            continue  # no speed of its own / one depth in the database / C46 = 0 taken for any YCG
        v = p.value(ikeda)
        changed = p.apply(ikeda, v * 1.1 if v else p.step * 10)
        same = np.array_equal(changed.loading.restoring_matrix(changed.hydrostatics()), base)
        assert same == p.stackable or (not p.stackable and "stiffness" not in p.enters), name
    assert {n for n, p in PARAMETERS.items() if p.stackable} == {"xcg", "ycg", "kxx", "kyy", "kzz", "bk_breadth",
                                                                 *(f"damping_{d}" for d in sk.conventions.DOFS)}


@settings(max_examples=5, deadline=None)
@given(kxx=st.lists(st.floats(2.0, 8.0), min_size=2, max_size=4),
       zeta=st.floats(0.005, 0.3))
def test_stacked_oscillator_invariant(kxx, zeta):
    """Hypothesis, 1-DOF roll oscillator with every other DOF held: for any radii of gyration and damping the
    stacked predictions equal the model-by-model ones (rtol 1e-9)."""
    from seakeep_core.tuning._stack import predict_many

    model = oscillator_model(zeta=zeta)
    ms = [Measurement("roll", roll_sea(), value=1.0, ship_heading_deg=90.0, statistic=s)
          for s in ("rms", "p90_max")]
    models = [model.with_values({"kxx": k}) for k in kxx]
    np.testing.assert_allclose(predict_many(models, ms), np.stack([predict(m, ms) for m in models]), rtol=1e-9)


def test_sweep_stacked_equals_value_by_value(linear):
    """sweep(stacked=True) against sweep(stacked=False) on the monohull (kxx and damping_roll stacked, gmt per
    value anyway): the same statistics, Diff and θ (rtol 1e-9), on one common grid larger than the database's."""
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=3.0, tp=10.0), 0.0, None)])
    args = ({"kxx": [5.8, 6.4], "damping_roll": [0.02, 0.05], "gmt": [0.6, 0.8]}, sea)
    kwargs = {"responses": ["roll", "pitch"], "ship_headings_deg": [240.0, 270.0], "speed": SPEED}
    a = sweep(linear, *args, **kwargs)
    b = sweep(linear, *args, stacked=False, **kwargs)
    for key in ("statistic", "theta", "diff"):
        np.testing.assert_allclose(a[key].values, b[key].values, rtol=1e-9)
    assert a.attrs["n_omega"] > linear.prepared([SPEED]).omega.size


def test_common_grid_is_as_accurate_as_each_own_grid(linear):
    """The common grid of 3 roll-damping values (resonance widths 1–7 % critical) against each value's own
    refined grid and a 3000-point grid (brute force): P90 roll and pitch (3 h) within 3 % of the own-grid value
    (the refinement's own error against the fine grid reaches 2.8 % here), and no further from the fine grid
    than the own grid is, plus 0.5 % (measured: common 0.42 %, own up to 2.8 %)."""
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=3.0, tp=14.0), 0.0, None)])
    models = [linear.with_values({"damping_roll": v}) for v in (0.01, 0.03, 0.07)]
    grid = common_grid(models, [SPEED])
    assert grid.size < sum(model_grid(m, [SPEED]).size for m in models)
    omega = linear.prepared([SPEED]).omega
    fine = np.unique(np.concatenate([np.linspace(omega[omega > 0][0], omega[-1], 3000), grid]))
    for m in models:
        args = (["roll", "pitch"], [sea], np.deg2rad([240.0, 270.0]), SPEED, "p90_max", 10800.0)
        own = grid_statistics(m, *args)
        common = grid_statistics(with_grid(m, grid), *args)
        ref = grid_statistics(with_grid(m, fine), *args)
        assert np.all(np.abs(common / own - 1) <= 0.03)
        assert np.all(np.abs(common / ref - 1) <= np.abs(own / ref - 1) + 5e-3)


def test_theta_is_smooth_on_the_common_grid(linear):
    """θ = Var0·dV/dVar on the refined (common) grid with relative steps 1e-3 and 3e-4 agree within 1e-3 of
    the statistic, for a stacked (kxx) and a per-value (gmt) parameter: on a fixed grid V is smooth in the
    parameter, so only the O(h²) truncation separates them. Its size, measured on a 3000-point uniform grid: kxx θ
    −0.51204 at 1e-2 and −0.51027 at 1e-3 (c h² with c ≈ −18, so ~2e-5 between 1e-3 and 3e-4; V 0.1407 rad).
    (Each model on its own refined grid no longer jitters either since the refinement equidistributes its points:
    GMT θ 0.1543 and 0.1537 at 1e-2 and 1e-3; the common grid is what lets the values share one stacked solve.)"""
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=3.0, tp=14.0), 0.0, None)])
    kwargs = {"responses": ["roll"], "ship_headings_deg": [240.0], "speed": SPEED}
    parameters = {"kxx": [6.1], "gmt": [0.71]}
    coarse = sweep(linear, parameters, sea, relative_step=1e-3, **kwargs)
    small = sweep(linear, parameters, sea, relative_step=3e-4, **kwargs)
    scale = np.abs(coarse.base.values)
    assert np.all(np.abs(coarse.theta.values - small.theta.values) <= 1e-3 * scale)
    assert np.all(np.abs(coarse.theta.values) > 1e-2 * scale)  # a real sensitivity, not zero against zero


def test_identify_stacked_scan_equals_value_by_value(linear):
    """identify's stacked scan (kxx) against the value-by-value scan (forced by an executor): the same roots
    (rtol 1e-9), found on one grid per identification."""
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=3.0, tp=14.0), 0.0, None)])
    truth = linear.with_values({"kxx": 6.3})
    m = Measurement("roll", sea, value=1.0, ship_heading_deg=240.0, speed=SPEED)
    value = predict(with_grid(truth, common_grid([truth], [SPEED])), [m])[0]
    m = Measurement("roll", sea, value=value, ship_heading_deg=240.0, speed=SPEED)
    a = identify(linear, [m], {"kxx": (5.5, 7.0)}, n_scan=5)
    with ThreadPoolExecutor(1) as pool:
        b = identify(linear, [m], {"kxx": (5.5, 7.0)}, n_scan=5, executor=pool)
    np.testing.assert_allclose(a.table.roots.values, b.table.roots.values, rtol=1e-9)
    assert np.isfinite(a.table.roots.values).sum() == 1
