"""``seakeep route`` end to end on a small synthetic storm, the shipped example, and bad input (exit 2, nothing
written, never a traceback), with the output-folder rules of ``seakeep run``."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from seakeep_core.cli import main

ROOT = Path(__file__).resolve().parents[3]

ROUTE = """
title = "test route"
analysis = "{analysis}"
[route]
start = [45.0, -8.0]
end = [48.0, -8.0]
departure = "2001-01-01T00:00"
[speeds]
list_kn = [8.0, 5.5, 3.0]
[graph]
corridor_width_nm = 160.0
spacing_nm = 8.0
stencil = 16
land = false
[forecast.storm]
start = "2001-01-01"
end = "2001-01-04"
lat_deg = [42.0, 51.0, 0.5]
lon_deg = [-14.0, -2.0, 0.5]
track = [["2001-01-01T00:00", 46.5, -8.0]]
peak_hs_m = 8.0
radius_km = 120.0
background_hs_m = 1.0
swell_hs_m = 0.8
"""


def _write(tmp_path, text):
    path = tmp_path / "trip.toml"
    path.write_text(text.replace("{analysis}", (ROOT / "examples/barge/analysis.toml").as_posix()), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("route")
    path = _write(tmp, ROUTE)
    assert main(["route", str(path), "--quiet"]) == 0
    return path, tmp / "trip-results"


def test_route_cli_writes_tables_figures_and_summary(written):
    """route.csv (unit-named columns, one row per leg, every re-check ok), route.nc, summary.md, two PNGs."""
    _, out = written
    names = {p.name for p in out.iterdir()}
    assert {"route.csv", "route.nc", "summary.md", "route_map.png", "route_utilisation.png"} <= names
    with open(out / "route.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0])[:4] == ["leg", "depart_utc", "arrive_utc", "wait_h"]
    assert {"speed_kn", "course_deg", "hs_m", "tp_s", "wave_from_deg", "recheck_ok"} <= set(rows[0])
    assert all(r["recheck_ok"] == "True" for r in rows)
    ds = xr.open_dataset(out / "route.nc", engine="h5netcdf")
    assert ds.sizes["leg"] == len(rows)
    assert float(ds["utilisation"].max()) <= 1.0 and ds.attrs["gc_legs_violated"] > 0
    np.testing.assert_allclose([float(r["utilisation"]) for r in rows], ds["utilisation"].values, rtol=1e-5)
    ds.close()
    summary = (out / "summary.md").read_text(encoding="utf-8")
    assert "great circle" in summary and "Re-check" in summary and f"{len(rows)} of {len(rows)} legs pass" in summary
    for png in ("route_map.png", "route_utilisation.png"):
        data = (out / png).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000


def test_rerun_replaces_its_own_folder_but_not_a_users(written, tmp_path, capsys):
    """A rerun replaces the folder seakeep wrote; a user's folder in the way: exit 2, the user's file intact."""
    path, out = written
    assert main(["route", str(path), "--quiet"]) == 0
    assert (out / "route.csv").exists()
    mine = _write(tmp_path, ROUTE)
    target = tmp_path / "trip-results"
    target.mkdir()
    (target / "notes.txt").write_text("mine", encoding="utf-8")
    assert main(["route", str(mine), "--quiet"]) == 2
    assert "seakeep did not write" in capsys.readouterr().err
    assert (target / "notes.txt").read_text(encoding="utf-8") == "mine"


@pytest.mark.parametrize(("edit", "match"), [
    (("stencil = 16", "stencil = 12"), "graph.stencil"),
    (("spacing_nm = 8.0", "spaceing_nm = 8.0"), "did you mean 'spacing_nm'"),
    (('departure = "2001-01-01T00:00"', 'departure = "2001-02-01T00:00"'), "outside the forecast's record"),
    (("start = [45.0, -8.0]", "start = [30.0, -8.0]"), "outside the forecast's grid"),
    (("list_kn = [8.0, 5.5, 3.0]", "list_kn = [8.0, -1.0]"), "speeds.list_kn"),
    (("track = [[\"2001-01-01T00:00\", 46.5, -8.0]]", "track = [[46.5, -8.0]]"), "forecast.storm.track"),
    (("[forecast.storm]", "[forecast]\nfile = \"trip.toml\"\n[forecast.storm]"), "exactly one of 'file'"),
    (("corridor_width_nm = 160.0", "corridor_width_nm = 16.0"), "no route"),
])
def test_bad_route_files_exit_2_and_write_nothing(tmp_path, capsys, edit, match):
    """Each bad file: exit 2, one message naming the key or the blocking criteria, no traceback, no output."""
    text = ROUTE.replace(*edit)
    if match == "no route":
        text = text.replace("peak_hs_m = 8.0", "peak_hs_m = 14.0")
    path = _write(tmp_path, text)
    assert main(["route", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert match in err and "Traceback" not in err
    assert not (tmp_path / "trip-results").exists()


def test_start_on_land_exits_2(tmp_path, capsys):
    """A start in Brittany with the land mask on: exit 2 naming the start, nothing written."""
    text = ROUTE.replace("land = false", "land = true").replace("start = [45.0, -8.0]", "start = [48.2, -3.5]")
    path = _write(tmp_path, text)
    assert main(["route", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "start" in err and "land" in err and "Traceback" not in err
    assert not (tmp_path / "trip-results").exists()


def test_shipped_example_runs(tmp_path, capsys):
    """examples/routing/route.toml: the monohull around Brittany through the storm; the route never crosses land
    (every leg sampled against the mask by R1's LandMask.crosses), every leg re-checks, the great circle crosses
    land and violates the criteria."""
    from seakeep_core.routing import LandMask

    out = tmp_path / "example"
    assert main(["route", str(ROOT / "examples/routing/route.toml"), "--out", str(out), "--quiet"]) == 0
    ds = xr.open_dataset(out / "route.nc", engine="h5netcdf")
    assert bool(ds["recheck_ok"].all())
    assert ds.attrs["gc_legs_on_land"] > 0 and ds.attrs["gc_legs_violated"] > 0
    assert not LandMask().crosses(ds["lat_start"].values, ds["lon_start"].values, ds["lat_end"].values,
                                  ds["lon_end"].values).any()
    ds.close()
