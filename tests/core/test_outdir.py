"""``seakeep_core._outdir``: output folders and files replace only what seakeep wrote (issue 9 §2).

The rules are those of docs/analysis-file.md "Where a run writes"; each test builds the situation in a
temporary folder and checks the files byte for byte (no tolerance).
"""

from __future__ import annotations

import numpy as np
import pytest

import seakeep_core as sk
from seakeep_core import InputError
from seakeep_core._outdir import MARKER, check_output_directory, default_output_dir


def test_default_output_dir_is_named_after_the_input_and_beside_it(tmp_path):
    assert default_output_dir(tmp_path / "monohull" / "analysis.toml") == tmp_path / "monohull" / "analysis-results"


def test_a_new_folder_gets_the_marker_and_nothing_is_left_beside_it(tmp_path):
    with sk.output_directory(tmp_path / "out", command="seakeep test") as tmp:
        (tmp / "a.csv").write_text("1")
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [MARKER, "a.csv"]
    assert "command: seakeep test" in (tmp_path / "out" / MARKER).read_text()
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


def test_a_folder_with_user_files_is_refused_before_the_block_runs(tmp_path):
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "notes.txt").write_text("mine")
    ran = []
    with pytest.raises(InputError, match=r"out is a folder holding files .*did not write.*--overwrite"):
        with sk.output_directory(tmp_path / "out"):
            ran.append(True)
    assert not ran and (tmp_path / "out" / "notes.txt").read_text() == "mine"
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


def test_a_marked_folder_is_replaced_and_a_failed_block_keeps_it(tmp_path):
    with sk.output_directory(tmp_path / "out") as tmp:
        (tmp / "first.csv").write_text("1")
    with pytest.raises(RuntimeError):
        with sk.output_directory(tmp_path / "out") as tmp:
            (tmp / "second.csv").write_text("2")
            raise RuntimeError("mid-run failure")
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [MARKER, "first.csv"]
    with sk.output_directory(tmp_path / "out") as tmp:
        (tmp / "second.csv").write_text("2")
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [MARKER, "second.csv"]
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


def test_overwrite_and_a_file_in_the_way(tmp_path):
    (tmp_path / "out").write_text("a file")
    with pytest.raises(InputError, match="is a file, not a folder"):
        check_output_directory(tmp_path / "out")
    with sk.output_directory(tmp_path / "out", overwrite=True) as tmp:
        (tmp / "a.csv").write_text("1")
    assert (tmp_path / "out" / "a.csv").read_text() == "1"


def test_something_appearing_during_the_run_is_not_replaced(tmp_path):
    """The check is repeated before the move: a user folder created meanwhile survives, the work is dropped."""
    with pytest.raises(InputError, match="did not write"):
        with sk.output_directory(tmp_path / "out") as tmp:
            (tmp / "a.csv").write_text("1")
            (tmp_path / "out").mkdir()
            (tmp_path / "out" / "late.txt").write_text("mine")
    assert [p.name for p in (tmp_path / "out").iterdir()] == ["late.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def _seakeep_netcdf(path):
    ds = sk.build_dataset(omega=np.array([0.5, 1.0]), heading=np.array([0.0]), added_mass=np.ones((2, 6, 6)),
                          radiation_damping=np.ones((2, 6, 6)), excitation=np.ones((2, 1, 6), complex),
                          hydrostatic_stiffness=np.diag([0, 0, 1e6, 1e7, 1e8, 0.0]))
    sk.HydroDB(ds).to_netcdf(path)


def test_is_seakeep_netcdf(tmp_path):
    import xarray as xr

    _seakeep_netcdf(tmp_path / "ours.nc")
    xr.Dataset({"x": ("n", [1.0, 2.0])}).to_netcdf(tmp_path / "theirs.nc", engine="scipy")
    xr.Dataset({"x": ("n", [1.0])}, attrs={"seakeep_schema": 1}).to_netcdf(tmp_path / "ours4.nc", engine="h5netcdf")
    (tmp_path / "text.nc").write_text("CDF but not really")
    assert sk.is_seakeep_netcdf(tmp_path / "ours.nc") and sk.is_seakeep_netcdf(tmp_path / "ours4.nc")
    for name in ("theirs.nc", "text.nc", "missing.nc"):
        assert not sk.is_seakeep_netcdf(tmp_path / name), name


def test_output_file_replaces_only_seakeep_files(tmp_path):
    ours, theirs = tmp_path / "ours.nc", tmp_path / "theirs.nc"
    _seakeep_netcdf(ours)
    theirs.write_bytes(b"user data")
    with sk.output_file(ours, ours=sk.is_seakeep_netcdf) as tmp:
        tmp.write_bytes(b"new")
    assert ours.read_bytes() == b"new"
    with pytest.raises(InputError, match=r"theirs.nc is an existing file, which seakeep did not write"):
        with sk.output_file(theirs, ours=sk.is_seakeep_netcdf) as tmp:
            tmp.write_bytes(b"new")
    assert theirs.read_bytes() == b"user data"
    with pytest.raises(RuntimeError):
        with sk.output_file(theirs, ours=sk.is_seakeep_netcdf, overwrite=True) as tmp:
            tmp.write_bytes(b"half")
            raise RuntimeError("failed")
    assert theirs.read_bytes() == b"user data"
    with sk.output_file(theirs, ours=sk.is_seakeep_netcdf, overwrite=True) as tmp:
        tmp.write_bytes(b"new")
    assert theirs.read_bytes() == b"new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ours.nc", "theirs.nc"]
    with pytest.raises(InputError, match="is a folder"):
        sk.check_output_file(tmp_path, ours=sk.is_seakeep_netcdf, overwrite=True)
