"""``HydroDB.validate()`` refuses non-finite, huge, out-of-range and mislabelled data with HydroDBError only.

Source: issue 9 §4 and the ranges of ``seakeep_core/hydrodb/_checks.py`` (docs/hydrodb.md §2). No
numerical tolerance: each case asserts the error class and that the message names the variable. The
invariant "one corrupt entry anywhere → HydroDBError naming that variable" is checked with hypothesis.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import seakeep_core as sk
from seakeep_core import HydroDBError

BAD = (np.nan, np.inf, -np.inf, 1e308, -1e21)


@pytest.fixture
def clean(analytic_db):
    return analytic_db(displacement_volume=1000.0, waterplane_area=200.0, lpp=40.0, beam=10.0,
                             center_of_buoyancy=(20.0, 0.0, 1.0))


def _with(db, **attrs):
    ds = db.dataset.copy(deep=True)
    ds.attrs.update(attrs)
    return sk.HydroDB(ds)


@pytest.mark.parametrize(("attr", "value"), [
    ("rho", np.inf), ("rho", 1.025), ("rho", "salt"), ("g", 0.0), ("g", 981.0), ("g", np.nan),
    ("water_depth", np.nan), ("water_depth", -10.0), ("reference_point", [0.0, np.inf, 0.0]),
    ("reference_point", [1.0, 2.0]), ("displacement_volume", 0.0), ("displacement_volume", np.nan),
    ("waterplane_area", np.nan), ("lpp", -1.0), ("center_of_buoyancy", (20.0, 0.0, np.inf)),
])
def test_attributes_out_of_range(clean, attr, value):
    with pytest.raises(HydroDBError, match=f"attribute '{attr}'"):
        _with(clean, **{attr: value}).validate()


@pytest.mark.parametrize(("coord", "index", "value", "message"), [
    ("omega", 3, np.nan, "non-finite"), ("heading", 0, np.inf, "non-finite"), ("speed", 0, -1.0, "within"),
    ("omega", 2, 0.1, "strictly increasing"),
])
def test_coordinates(clean, coord, index, value, message):
    values = clean.dataset[coord].values.astype(float).copy()
    values[index] = value
    with pytest.raises(HydroDBError, match=f"'{coord}'.*{message}|{message}.*'{coord}'"):
        sk.HydroDB(clean.dataset.assign_coords({coord: values})).validate()


def test_empty_axis_and_renamed_dofs_and_text(clean):
    with pytest.raises(HydroDBError, match="'speed' is empty"):
        sk.HydroDB(clean.dataset.isel(speed=slice(0, 0))).validate()
    renamed = clean.dataset.assign_coords(influenced_dof=["surge", "sway", "Heavy", "roll", "pitch", "yaw"])
    with pytest.raises(HydroDBError, match="'influenced_dof' must be"):
        sk.HydroDB(renamed).validate()
    with pytest.raises(HydroDBError, match="'radiating_dof' must be"):
        sk.HydroDB(clean.dataset.isel(radiating_dof=slice(0, 5))).validate()
    text = clean.dataset.assign(added_mass=clean.dataset["added_mass"].astype(str))
    with pytest.raises(HydroDBError, match="'added_mass' must be numeric"):
        sk.HydroDB(text).validate()


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(name=st.sampled_from(["added_mass", "radiation_damping", "excitation", "hydrostatic_stiffness"]),
       position=st.floats(0.0, 1.0, exclude_max=True), bad=st.sampled_from(BAD))
def test_one_corrupt_entry_anywhere_is_named(clean, name, position, bad):
    ds = clean.dataset.copy(deep=True)
    values = ds[name].values
    values.flat[int(position * values.size)] = bad
    with pytest.raises(HydroDBError, match=f"variable '{name}' has"):
        sk.HydroDB(ds).validate()
