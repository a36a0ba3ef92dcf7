"""The ``netcdf`` engine: seakeep's own netCDF files, recognised from the header alone.

References: the netCDF classic header layout (Unidata, "NetCDF Classic Format Specification");
the header parser is checked against scipy.io.netcdf_file, an independent reader (exact
equality of the global attributes). Round trips are exact (IEEE float64 stored as is).
"""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import xarray as xr
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.io import netcdf_file
from seakeep_netcdf import NetCDFEngine
from seakeep_netcdf import plugin as netcdf_plugin
from seakeep_netcdf._header import global_attributes

import seakeep_core as sk

CAPYTAINE_FILES = ("hydro/generated/box_barge/box_barge.nc", "hydro/generated/box_barge/box_barge_speed.nc",
                   "hydro/real/wecsim/capytaine/sphere/sphere_hydrodynamics.nc",
                   "hydro/real/wecsim/capytaine/cylinder/cylinder_hydrodynamics.nc")


def _db() -> sk.HydroDB:
    omega = np.linspace(0.3, 1.5, 5)
    heading = np.deg2rad([0.0, 90.0, 180.0])
    a = np.broadcast_to(np.diag([1e5, 2e5, 3e5, 1e6, 5e7, 5e7]), (5, 6, 6)) * (1 + omega[:, None, None])
    x = np.exp(1j * omega[:, None, None] * np.arange(1, 7)) * (1 + heading[None, :, None])
    ds = sk.build_dataset(omega=omega, heading=heading, added_mass=a, radiation_damping=0.1 * a, excitation=x,
                          hydrostatic_stiffness=np.diag([0, 0, 1.6e6, 8e6, 4e8, 0]), reference_point=(10, 0, 2),
                          source={"engine": "test"}, lpp=20.0, beam=8.0, draft=2.0,
                          center_of_buoyancy=[10.0, 0.0, 1.0])
    return sk.HydroDB(ds)


@pytest.fixture
def seakeep_file(tmp_path):
    path = tmp_path / "barge.nc"
    _db().to_netcdf(path)
    return path


@pytest.fixture(scope="module")
def registry():
    return sk.Registry(autoload=False, plugins=[netcdf_plugin])


def test_engine_recognises_seakeep_files_only(seakeep_file, data_dir, tmp_path):
    engine = NetCDFEngine()
    assert engine.guess_can_open(seakeep_file)
    for name in CAPYTAINE_FILES:  # Capytaine netCDF belongs to the capytaine engine
        assert not engine.guess_can_open(data_dir / name), name
    other_suffix = tmp_path / "barge.cdf"
    shutil.copy(seakeep_file, other_suffix)
    assert not engine.guess_can_open(other_suffix)
    assert not engine.guess_can_open(tmp_path / "missing.nc")
    assert not engine.guess_can_open(tmp_path)
    (tmp_path / "empty.nc").write_bytes(b"")
    assert not engine.guess_can_open(tmp_path / "empty.nc")


def test_only_the_header_is_read(seakeep_file, tmp_path):
    """A copy cut to its first 700 bytes still shows its global attributes (no data is touched)."""
    head = tmp_path / "head.nc"
    head.write_bytes(seakeep_file.read_bytes()[:700])
    assert NetCDFEngine().guess_can_open(head)


def test_header_parser_agrees_with_scipy(seakeep_file, data_dir):
    for path in (seakeep_file, *(data_dir / n for n in CAPYTAINE_FILES)):
        with netcdf_file(path, "r", mmap=False) as f:
            expected = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f._attributes.items()}
        got = global_attributes(path)
        assert got.keys() == expected.keys(), path
        for key, value in expected.items():
            np.testing.assert_array_equal(np.asarray(got[key]), np.asarray(value), err_msg=f"{path}: {key}")


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.binary(max_size=400), cut=st.integers(0, 2000))
def test_guess_never_raises_on_corrupt_files(tmp_path, seakeep_file, data, cut):
    path = tmp_path / "corrupt.nc"
    path.write_bytes(seakeep_file.read_bytes()[:cut] + data)
    assert NetCDFEngine().guess_can_open(path) in (True, False)
    path.write_bytes(b"CDF\x02" + data)
    assert NetCDFEngine().guess_can_open(path) in (True, False)


def test_open_hydrodb_dispatches_and_round_trips_exactly(seakeep_file, registry):
    db = sk.open_hydrodb(seakeep_file, registry=registry)
    original = _db().dataset
    for name in ("added_mass", "radiation_damping", "excitation", "hydrostatic_stiffness"):
        np.testing.assert_array_equal(db.dataset[name].values, original[name].values)
    np.testing.assert_array_equal(db.reference_point, [10.0, 0.0, 2.0])
    np.testing.assert_array_equal(db.attr("center_of_buoyancy"), [10.0, 0.0, 1.0])
    assert db.attr("source_engine") == "netcdf" and db.attr("source_file") == str(seakeep_file)
    seakeep_file.unlink()  # everything was read into memory
    assert float(np.abs(db.dataset["excitation"]).sum()) > 0.0


def test_the_entry_point_registers_the_engine(seakeep_file):
    assert sk.default_registry().get("hydrodb_engine", "netcdf") is NetCDFEngine
    entry = next(e for e in sk.default_registry().list("hydrodb_engine") if e.name == "netcdf")
    assert entry.plugin == "netcdf"
    db = sk.open_hydrodb(seakeep_file)  # all installed engines: only netcdf may claim a seakeep file
    assert db.attr("source_engine") == "netcdf" and db.omega.size == 5


def _rewrite(src, dst, edit):
    with xr.open_dataset(src, engine="scipy") as raw:
        ds = edit(raw.load())
    ds.to_netcdf(dst, engine="scipy", format="NETCDF3_64BIT")
    return dst


@pytest.mark.parametrize(("edit", "message"), [
    (lambda ds: ds.drop_vars("radiation_damping"), "has no variable 'radiation_damping'"),
    (lambda ds: ds.drop_vars("excitation_im"), r"has no variable 'excitation' \(excitation_im is missing\)"),
    (lambda ds: ds.drop_vars("heading"), "has no coordinate 'heading'"),
    (lambda ds: ds.drop_attrs().assign_attrs(seakeep_schema=1), "has no global attribute 'rho'"),
    (lambda ds: ds.assign_attrs(seakeep_schema=99), "schema version 99 is not supported"),
])
def test_bad_files_raise_errors_naming_the_file(seakeep_file, tmp_path, registry, edit, message):
    bad = _rewrite(seakeep_file, tmp_path / "bad.nc", edit)
    with pytest.raises(sk.HydroDBError, match=message) as info:
        sk.open_hydrodb(bad, engine="netcdf", registry=registry)
    assert str(bad) in str(info.value)


def test_foreign_files_with_explicit_engine(data_dir, tmp_path, registry):
    capytaine = data_dir / CAPYTAINE_FILES[0]
    with pytest.raises(sk.HydroDBError, match=r"box_barge\.nc: not a seakeep netCDF file.*engine='capytaine'"):
        sk.open_hydrodb(capytaine, engine="netcdf", registry=registry)
    junk = tmp_path / "junk.nc"
    junk.write_text("not netCDF at all")
    with pytest.raises(sk.HydroDBError, match=r"junk\.nc: not a netCDF file"):
        sk.open_hydrodb(junk, engine="netcdf", registry=registry)
    with pytest.raises(sk.HydroDBError, match="no hydro DB engine recognises this file"):
        sk.open_hydrodb(capytaine, registry=registry)
