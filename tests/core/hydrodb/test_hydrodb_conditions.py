"""Trim and water-depth axes: assembly from several runs, exact nodes, second-order interpolation, errors."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import seakeep_core as sk
from seakeep_core.errors import HydroDBError, InputError


def _factor(draft, trim, depth=np.inf):
    """Smooth analytic dependence of every coefficient on the condition (exp/tanh: not linear)."""
    return (1.0 + 0.3 * draft**2) * np.exp(0.4 * trim) * (1.0 + 0.5 * np.tanh(40.0 / depth))


def _run(analytic_db, draft, trim, depth=np.inf):
    """One 'solver run': the analytic database scaled by the condition, with its scalar attributes."""
    base = analytic_db().dataset
    f = _factor(draft, trim, depth)
    ds = base.copy()
    for name in ("added_mass", "radiation_damping", "excitation", "diffraction", "froude_krylov", "added_mass_inf"):
        ds[name] = base[name] * (f * np.exp(0.2j * trim) if np.iscomplexobj(base[name].values) else f)
    ds.attrs.update(draft=float(draft), trim=float(trim), water_depth=float(depth),
                    displacement_volume=100.0 * draft * (1 + 0.01 * trim**2))
    return sk.HydroDB(ds)


def _grid(analytic_db, drafts, trims):
    return sk.concat_conditions([_run(analytic_db, d, t) for d in drafts for t in trims], dims=("draft", "trim"))


def test_nodes_are_exact(analytic_db):
    """At a computed (draft, trim) node the interpolated database equals that run bit for bit (exact)."""
    db = _grid(analytic_db, [4.0, 5.0, 6.0], [-1.0, 0.0, 1.0])
    db.validate()
    assert db.dataset["added_mass"].dims[:2] == ("draft", "trim")
    run = _run(analytic_db, 5.0, 1.0)
    at = db.interp(draft=5.0, trim=1.0)
    for name in ("added_mass", "excitation", "hydrostatic_stiffness"):
        np.testing.assert_array_equal(at.dataset[name].values, run.dataset[name].values)
    assert at.attr("trim") == 1.0 and at.attr("draft") == 5.0
    assert at.attr("displacement_volume") == pytest.approx(100.0 * 5.0 * 1.01, rel=1e-15)


def test_between_nodes_is_second_order(analytic_db):
    """Bilinear interpolation in draft and trim: halving the node spacing divides the mid-cell error by 4
    (second order; observed ratio within 3.6–4.4) for the analytic exp/quadratic dependence."""
    errors = []
    for h in (1.0, 0.5):
        db = _grid(analytic_db, [5.0 - h, 5.0, 5.0 + h], [-h, 0.0, h])
        at = db.interp(draft=5.0 + h / 2, trim=h / 2)
        exact = _run(analytic_db, 5.0 + h / 2, h / 2)
        diff = np.abs(at.dataset["added_mass"].values - exact.dataset["added_mass"].values).max()
        errors.append(diff / np.abs(exact.dataset["added_mass"].values).max())
    assert 3.6 < errors[0] / errors[1] < 4.4


@pytest.fixture(scope="module")
def grid_3x3(analytic_db):
    return _grid(analytic_db, [4.0, 5.0, 6.0], [-1.0, 0.0, 1.0])


@settings(max_examples=30, deadline=None)
@given(draft=st.floats(4.0, 6.0), trim=st.floats(-1.0, 1.0))
def test_interpolation_stays_within_the_nodes(grid_3x3, draft, trim):
    """Invariant: a bilinear value is a convex combination of the four surrounding nodes, so it lies between their
    smallest and largest value (heave added mass)."""
    db = grid_3x3
    a33 = db.dataset["added_mass"].sel(influenced_dof="heave", radiating_dof="heave").isel(speed=0, omega=3)
    value = float(db.interp(draft=draft, trim=trim).dataset["added_mass"].sel(
        influenced_dof="heave", radiating_dof="heave").isel(speed=0, omega=3))
    assert float(a33.min()) * (1 - 1e-12) <= value <= float(a33.max()) * (1 + 1e-12)


def test_outside_the_computed_set_names_the_nearest(analytic_db):
    """Trim or water depth outside the computed set → HydroDBError naming the nearest computed value."""
    db = _grid(analytic_db, [4.0, 5.0], [-0.5, 0.0, 0.5])
    with pytest.raises(HydroDBError, match=r"trim = 2 m requested.*nearest computed trim is 0\.5 m"):
        db.interp(trim=2.0)
    assert db.interp(trim=2.0, extrapolate=True).attr("trim") == 2.0
    single = _run(analytic_db, 5.0, 0.0, depth=40.0)
    with pytest.raises(HydroDBError, match="computed at trim 0 m only"):
        single.interp(trim=0.3)
    with pytest.raises(HydroDBError, match="computed at water_depth 40 m only"):
        single.interp(water_depth=60.0)
    assert single.interp(trim=0.0005, water_depth=40.0).attr("water_depth") == 40.0
    with pytest.raises(InputError, match="water_depth must be > 0"):
        single.interp(water_depth=-1.0)


def test_water_depth_axis(analytic_db):
    """A draft × water-depth set: validation, interpolation to a scalar depth (attribute restored, nodes exact)
    and the refusal to guess deep water from finite depths."""
    db = sk.concat_conditions([_run(analytic_db, d, 0.0, h) for d in (4.0, 5.0) for h in (20.0, 40.0, 80.0)],
                              dims=("water_depth", "draft"))
    db.validate()
    assert db.dataset["excitation"].dims[:2] == ("draft", "water_depth")
    with pytest.raises(HydroDBError, match="spans water depths"):
        _ = db.water_depth
    at = db.interp(water_depth=40.0, draft=4.0)
    assert at.water_depth == 40.0
    np.testing.assert_array_equal(at.dataset["excitation"].values, _run(analytic_db, 4.0, 0.0, 40.0).dataset[
        "excitation"].values)
    with pytest.raises(HydroDBError, match="nearest computed depth is 80 m"):
        db.interp(water_depth=np.inf)


def test_concat_drafts_is_the_draft_only_case(analytic_db):
    """concat_conditions(dims=("draft",)) reproduces concat_drafts exactly (same variables and attributes)."""
    runs = [_run(analytic_db, d, 0.0) for d in (6.0, 4.0, 5.0)]
    a = sk.concat_conditions(runs, dims=("draft",)).dataset
    b = sk.concat_drafts(runs).dataset
    assert a.drop_vars("displacement_volume").identical(b.drop_vars("displacement_volume"))
    np.testing.assert_array_equal(a["displacement_volume"].values, b["displacement_volume"].values)


def test_incomplete_or_inconsistent_sets_are_refused(analytic_db):
    """A missing grid combination, a duplicate, a run without the attribute or a different frequency grid →
    HydroDBError naming what is wrong."""
    runs = [_run(analytic_db, d, t) for d in (4.0, 5.0) for t in (0.0, 1.0)]
    with pytest.raises(HydroDBError, match=r"missing \{'draft': 5.0, 'trim': 1.0\}"):
        sk.concat_conditions(runs[:3])
    with pytest.raises(HydroDBError, match="share the condition"):
        sk.concat_conditions([*runs, runs[0]])
    bare = sk.HydroDB(runs[0].dataset.drop_attrs(deep=False).assign_attrs(
        {k: v for k, v in runs[0].dataset.attrs.items() if k != "trim"}))
    with pytest.raises(HydroDBError, match="scalar 'trim' attribute"):
        sk.concat_conditions([bare, *runs[1:]])
    other = sk.HydroDB(_run(analytic_db, 6.0, 0.0).dataset.isel(omega=slice(0, 5)))
    with pytest.raises(HydroDBError, match="omega axis differs"):
        sk.concat_conditions([*runs, other, _run(analytic_db, 6.0, 1.0)])
    with pytest.raises(InputError, match="dims"):
        sk.concat_conditions(runs, dims=("heel",))


def test_netcdf_round_trip(analytic_db, tmp_path):
    """A draft × trim database survives seakeep netCDF exactly (coordinates, complex excitation, attributes)."""
    db = _grid(analytic_db, [4.0, 5.0], [0.0, 1.0])
    db.to_netcdf(tmp_path / "grid.nc")
    back = sk.open_hydrodb(tmp_path / "grid.nc")
    np.testing.assert_array_equal(back.dataset["trim"].values, [0.0, 1.0])
    np.testing.assert_array_equal(back.dataset["excitation"].values, db.dataset["excitation"].values)
    assert back.interp(draft=4.5, trim=0.5).attr("trim") == 0.5
