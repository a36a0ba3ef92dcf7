"""Bad Capytaine data → a HydroDBError naming the file (or the in-memory dataset) and what was expected.

Damaged copies of the generated ``box_barge.nc`` (formats.md §11): truncated or overwritten bytes,
missing variables, NaN, wrong DOF names, duplicate headings. The property test feeds random byte
damage and accepts only seakeep's own errors (SeakeepError subclasses).
"""

from __future__ import annotations

import tempfile
import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from seakeep_capytaine import CapytaineEngine, from_capytaine_dataset

from seakeep_core import HydroDBError, SeakeepError


@pytest.fixture(scope="module")
def nc_bytes(data_dir) -> bytes:
    return (data_dir / "hydro/generated/box_barge/box_barge.nc").read_bytes()


@pytest.fixture(scope="module")
def raw(data_dir):
    with xr.open_dataset(data_dir / "hydro/generated/box_barge/box_barge.nc") as ds:
        return ds.load()


def test_truncated_file_names_the_file(tmp_path, nc_bytes):
    path = tmp_path / "cut.nc"
    path.write_bytes(nc_bytes[: len(nc_bytes) // 3])
    with pytest.raises(HydroDBError, match=r"cut\.nc: not a readable netCDF file"):
        CapytaineEngine().open(path)


def test_missing_variable(raw):
    with pytest.raises(HydroDBError, match="has no 'hydrostatic_stiffness' variable"):
        from_capytaine_dataset(raw.drop_vars("hydrostatic_stiffness"))
    with pytest.raises(HydroDBError, match="no excitation_force"):
        from_capytaine_dataset(raw.drop_vars(["excitation_force", "diffraction_force"]))


def test_excitation_rebuilt_from_its_parts(raw):
    """Without ``excitation_force`` but with Froude–Krylov and diffraction, X = FK + diffraction."""
    full = from_capytaine_dataset(raw, validate=False).dataset
    parts = from_capytaine_dataset(raw.drop_vars("excitation_force"), validate=False).dataset
    np.testing.assert_allclose(parts.excitation, full.excitation, rtol=1e-12)


def test_nan_at_a_finite_frequency(raw):
    bad = raw.copy(deep=True)
    bad["excitation_force"][{"omega": 4}] = np.nan
    with pytest.raises(HydroDBError, match=r"NaN excitation or radiation at omega = 0\.9 rad/s"):
        from_capytaine_dataset(bad)
    with pytest.warns(UserWarning, match="dropped 1 frequencies"):
        ds = from_capytaine_dataset(bad, drop_nan_frequencies=True, validate=False).dataset
    assert 0.9 not in ds.omega.values and ds.sizes["omega"] == 9


def test_wrong_dofs(raw):
    renamed = raw.assign_coords(radiating_dof=["Surge", "Sway", "Heave", "Roll", "Pitch", "Bow"])
    with pytest.raises(HydroDBError, match=r"radiating DOFs \['bow', .*\] are not the six rigid-body DOFs"):
        from_capytaine_dataset(renamed)
    with pytest.raises(HydroDBError, match="influenced DOFs"):
        from_capytaine_dataset(raw.isel(influenced_dof=[0, 1, 2]))


def test_duplicate_heading(raw):
    dup = raw.assign_coords(wave_direction=[0.0, np.pi / 4, np.pi / 2, 3 * np.pi / 4, 2 * np.pi])
    with pytest.raises(HydroDBError, match=r"give the same heading twice"):
        from_capytaine_dataset(dup)


def test_several_parameter_values(raw):
    two = xr.concat([raw.expand_dims(rho=[1025.0]), raw.expand_dims(rho=[1000.0])], dim="rho")
    with pytest.raises(HydroDBError, match=r"2 values of 'rho' .* select one with ds\.sel\(rho=\.\.\.\)"):
        from_capytaine_dataset(two)


def test_unexpected_dimension(raw):
    extra = raw.copy()
    extra["added_mass"] = raw.added_mass.expand_dims(draft=[1.0, 2.0])
    with pytest.raises(HydroDBError, match=r"'added_mass' has dimensions \[.*'draft'.*select one value"):
        from_capytaine_dataset(extra)


def test_not_a_dataset():
    with pytest.raises(HydroDBError, match=r"expected an xarray\.Dataset, got dict"):
        from_capytaine_dataset({})


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cut=st.floats(0.05, 1.0), flips=st.lists(st.tuples(st.floats(0, 1), st.integers(0, 255)), max_size=6))
def test_random_byte_damage_raises_only_seakeep_errors(nc_bytes, cut, flips):
    """Truncation and overwritten bytes (header or data): a valid database or a SeakeepError."""
    data = bytearray(nc_bytes[: max(16, int(cut * len(nc_bytes)))])
    for where, value in flips:
        data[int(where * (len(data) - 1))] = value
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "x.nc"
        path.write_bytes(bytes(data))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                CapytaineEngine().open(path).validate()
            except SeakeepError:
                pass
