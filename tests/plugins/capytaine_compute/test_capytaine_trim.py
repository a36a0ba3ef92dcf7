"""``[conditions]`` draft × trim sets from one hull file: parsing, trimmed meshes, the assembled database.

Reference (exact for a box, whose trimmed immersed part is a prism with a trapezoidal profile): with mean
draft T and trim by the stern t over length L, the displaced volume stays L B T, the centre of buoyancy in
ship axes is x̄ = L/2 − t L/(12 T), z̄ = (T² + t²/12)/(2T), and the waterplane of the tilted box is L/cos θ
long, θ = atan(t/L); in the waterline-parallel axes of the computation x̄ is rotated by θ about the
midship waterline point.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from seakeep_core import AnalysisFileError, HydroDBError, SeakeepWarning, open_hydrodb

pytest.importorskip("capytaine")

from seakeep_capytaine._compute import compute_hull_file
from seakeep_capytaine._hullfile import load_hull_file

L, B, T, TRIM = 20.0, 8.0, 2.0, 0.4
HULL = f"""
[hull]
kind = "KIND"
length = {L}
beam = {B}
draft = {T}
depth = 3.0
[mesh]
panel_size = 2.0
lid = false
[frequencies]
omega = [0.5]
zero = false
infinite = false
[headings]
heading_deg = [180.0]
[body]
reference_point = [10.0, 0.0, 2.0]
[conditions]
CONDITIONS
"""


def _write(tmp_path, conditions, kind="box"):
    path = tmp_path / "hull.toml"
    path.write_text(HULL.replace("CONDITIONS", conditions).replace("KIND", kind))
    return path


@pytest.mark.parametrize(("conditions", "kind", "match"), [
    ("trim = [0.0, 0.5]", "wigley", "Wigley"),
    ("draft = [2.0, 2.9]\ntrim = [0.4]", "box", "hull depth 3 m"),
    ("trim = [0.2, 0.2]", "box", "distinct"),
    ("heel = [1.0]", "box", "heel"),
])
def test_bad_conditions_are_refused_before_computing(tmp_path, conditions, kind, match):
    """Trim on a Wigley hull, an end below the hull depth, duplicates and unknown keys → AnalysisFileError."""
    with pytest.raises(AnalysisFileError, match=match):
        load_hull_file(_write(tmp_path, conditions, kind))


@pytest.fixture(scope="module")
def trimmed(tmp_path_factory):
    path = _write(tmp_path_factory.mktemp("trim"), f"trim = [0.0, {TRIM}]")
    calls = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SeakeepWarning)  # 2 m panels leave a few % asymmetry in B (reported)
        out = compute_hull_file(path, progress=lambda done, total: calls.append((done, total)))
        return open_hydrodb(out), calls


def test_set_is_one_database_over_trim(trimmed):
    """One hull file gives one database with a trim axis [0, 0.4] m; progress counts up to all 2 × 7 BEM problems
    (reported after each batch of whole frequencies, so the count never decreases within a condition)."""
    db, calls = trimmed
    assert db.dataset["added_mass"].dims[0] == "trim"
    np.testing.assert_array_equal(db.dataset["trim"].values, [0.0, TRIM])
    assert calls[-1] == (14, 14) and all(total == 14 for _, total in calls)
    assert [done for done, _ in calls] == sorted(done for done, _ in calls)
    assert db.attr("draft") == T


def test_trimmed_box_hydrostatics_are_exact(trimmed):
    """Volume L B T, waterplane L B / cos θ (C33 = ρ g A_wp) and the trapezoid centre of buoyancy, to 1e-9."""
    db, _ = trimmed
    ds = db.dataset
    theta = math.atan(TRIM / L)
    np.testing.assert_allclose(ds["displacement_volume"].values if "displacement_volume" in ds
                               else ds.attrs["displacement_volume"], L * B * T, rtol=1e-9)
    c33 = ds["hydrostatic_stiffness"].sel(influenced_dof="heave", radiating_dof="heave").values
    np.testing.assert_allclose(c33 / (1025.0 * 9.81), [L * B, L * B / math.cos(theta)], rtol=1e-9)
    x_ship, z_ship = L / 2 - TRIM * L / (12 * T), (T**2 + TRIM**2 / 12) / (2 * T)
    x_axes = L / 2 + (x_ship - L / 2) * math.cos(-theta) + (z_ship - T) * math.sin(-theta)
    cb = ds["center_of_buoyancy"].values
    assert cb[1, 0] == pytest.approx(x_axes, rel=1e-9)
    assert cb[0, 0] == pytest.approx(L / 2, rel=1e-12)


def test_interpolation_and_nearest_condition(trimmed):
    """Between the computed trims the database interpolates; outside, the error names the nearest trim (0.4 m)."""
    db, _ = trimmed
    mid = db.interp(trim=TRIM / 2)
    a = db.dataset["added_mass"].values
    np.testing.assert_allclose(mid.dataset["added_mass"].values, 0.5 * (a[0] + a[1]), rtol=1e-12)
    with pytest.raises(HydroDBError, match=r"nearest computed trim is 0\.4 m"):
        db.interp(trim=1.0)
