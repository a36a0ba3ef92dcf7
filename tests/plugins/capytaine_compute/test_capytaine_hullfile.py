"""Hull description files: parsing, defaults and the clear errors of bad input (docs/hydro-compute.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from seakeep_capytaine._hullfile import load_hull_file, read_offsets

from seakeep_core import AnalysisFileError

BOX = """
[hull]
kind = "box"
length = 20.0
beam = 8.0
draft = 2.0
depth = 4.0
[frequencies]
omega_min = 0.5
omega_max = 1.5
n = 3
"""


def write(tmp_path, text, name="hull.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_box_defaults(tmp_path):
    spec = load_hull_file(write(tmp_path, BOX))
    assert spec.kind == "box" and spec.name == "hull"
    assert (spec.length, spec.beam, spec.draft, spec.depth) == (20.0, 8.0, 2.0, 4.0)
    np.testing.assert_allclose(spec.omega, [0.5, 1.0, 1.5])
    # default headings: 0-180 deg every 15 deg (the database is expanded to 360 deg by symmetry)
    np.testing.assert_allclose(np.rad2deg(spec.heading), np.arange(0, 181, 15))
    assert spec.rho == 1025.0 and spec.g == 9.81 and math.isinf(spec.water_depth)
    assert spec.mesh.lid and spec.zero_frequency and spec.infinite_frequency
    assert spec.output == tmp_path / "hull.nc"


def test_periods_and_explicit_headings(tmp_path):
    text = BOX.replace("omega_min = 0.5\nomega_max = 1.5\nn = 3", "period = [10.0, 5.0, 20.0]")
    text += "[headings]\nheading_deg = [180, 0, 90]\n[output]\nfile = 'out/x.nc'\n"
    spec = load_hull_file(write(tmp_path, text))
    np.testing.assert_allclose(spec.omega, np.sort(2 * np.pi / np.array([10.0, 5.0, 20.0])))
    np.testing.assert_allclose(spec.heading, np.deg2rad([0, 90, 180]))
    assert spec.output == tmp_path / "out" / "x.nc"


RANGES = "ranges = [{ omega_min = 0.1, omega_max = 0.3, n = 3 }, { omega_min = 0.3, omega_max = 0.32, n = 5 }]"


def test_frequency_ranges_are_joined_without_duplicates(tmp_path):
    """Several evenly spaced ranges form one sorted grid; a shared end point is computed once."""
    spec = load_hull_file(write(tmp_path, BOX.replace("omega_min = 0.5\nomega_max = 1.5\nn = 3", RANGES)))
    np.testing.assert_allclose(spec.omega, [0.1, 0.2, 0.3, 0.305, 0.31, 0.315, 0.32])


def test_heading_step_and_range(tmp_path):
    spec = load_hull_file(write(tmp_path, BOX + "[headings]\nstep_deg = 30\nrange_deg = [0, 350]\n"))
    np.testing.assert_allclose(np.rad2deg(spec.heading), np.arange(0, 331, 30))


@pytest.mark.parametrize(("edit", "message"), [
    (lambda t: t.replace('kind = "box"', 'kind = "barge"'), r"\[hull\] kind = 'barge': expected one of"),
    (lambda t: t.replace("draft = 2.0", "draft = -2.0"), r"\[hull\] draft = -2.0: expected a number > 0"),
    (lambda t: t.replace("draft = 2.0", 'draft = "2"'), r"\[hull\] draft = '2': expected a number"),
    (lambda t: t.replace("beam = 8.0\n", ""), r"\[hull\] beam is missing"),
    (lambda t: t.replace("depth = 4.0", "depth = 1.0"), r"depth = 1.0: expected a hull depth >= draft"),
    (lambda t: t.replace("length", "lenght"), r"unknown key \[hull\] lenght.*did you mean 'length'"),
    (lambda t: t + "[mesh]\npanel_sise = 1.0\n", r"unknown key \[mesh\] panel_sise.*did you mean 'panel_size'"),
    (lambda t: t + "[enviroment]\nrho = 1000.0\n", r"unknown section \[enviroment\].*\[environment\]"),
    (lambda t: t + "[environment]\nwater_depth = 1.5\n", r"water_depth = 1.5: expected a number > 2"),
    (lambda t: t + "[environment]\nrho = nan\n", r"rho = nan: expected a finite number"),
    (lambda t: t.replace("n = 3", "n = 1"), r"\[frequencies\] n = 1: expected an integer >= 2"),
    (lambda t: t.replace("omega_max = 1.5", "omega_max = 0.2"), r"omega_max = 0.2: expected a number > 0.5"),
    (lambda t: t.replace("n = 3", "n = 3\nperiod = [5.0]"), r"needs exactly one of"),
    (lambda t: t.replace("n = 3", "n = 3\nperiod_max = 5.0"), r"period_max cannot be combined with omega_min"),
    (lambda t: t.replace("omega_min = 0.5\nomega_max = 1.5\nn = 3", "ranges = [{ omega_min = 0.5, n = 3 }]"),
     r"\[frequencies\] ranges\[0\] omega_max is missing"),
    (lambda t: t.replace("omega_min = 0.5\nomega_max = 1.5\nn = 3", "ranges = [{ omega_min = 0.5, omega_max = 1, "
                         "n = 3, step = 1 }]"), r"ranges\[0\] step = 1: expected only omega_min, omega_max and n"),
    (lambda t: t.replace("omega_min = 0.5\nomega_max = 1.5\nn = 3", "ranges = [0.5, 1.0]"),
     r"ranges = \[0.5, 1.0\]: expected a non-empty list of tables"),
    (lambda t: t.replace("n = 3", "n = 3\nranges = []"), r"needs exactly one of"),
    (lambda t: t + "[headings]\nheading_deg = [0, 360]\n", r"heading_deg = \[0, 360\]: expected angles in \[0, 360\)"),
    (lambda t: t + "[headings]\nstep_deg = 0\n", r"step_deg = 0: expected a number > 0"),
    (lambda t: t + "[body]\nreference_point = [10.0, 1.0, 2.0]\n", r"reference_point.*centre plane \(y = 0\)"),
    (lambda t: t + "[body]\nreference_point = [10.0, 2.0]\n", r"reference_point.*a list of 3 finite numbers"),
    (lambda t: t + "[body]\nmass = 3.2e5\n", r"mass and radii_of_gyration go together"),
    (lambda t: t + "[mesh]\nlid_z = 0.5\n", r"lid_z = 0.5: expected a lid elevation in \(-draft, 0\]"),
    (lambda t: t + "[mesh]\nnx = 2.5\n", r"nx = 2.5: expected an integer >= 1"),
    (lambda t: t + "[output]\nfile = 'db.txt'\n", r"file = 'db.txt': expected a netCDF file name ending in .nc"),
    (lambda t: t + "[[hull]]\n", r"invalid TOML"),
])
def test_bad_input_names_file_key_value(tmp_path, edit, message):
    path = write(tmp_path, edit(BOX))
    with pytest.raises(AnalysisFileError, match=message) as info:
        load_hull_file(path)
    assert str(path) in str(info.value)


def test_missing_file_and_tables(tmp_path):
    with pytest.raises(AnalysisFileError, match="hull file not found"):
        load_hull_file(tmp_path / "nope.toml")
    with pytest.raises(AnalysisFileError, match=r"missing table \[hull\]"):
        load_hull_file(write(tmp_path, "[mesh]\nlid = true\n"))
    with pytest.raises(AnalysisFileError, match=r"missing table \[frequencies\]"):
        load_hull_file(write(tmp_path, BOX.split("[frequencies]")[0]))


OFFSETS = """# comment line
station,x_from_AP_m,z_above_base_m,half_breadth_m
0,0.0,0.0,0.0
0,0.0,2.0,1.0
1,10.0,0.0,0.0
1,10.0,1.0,2.0
1,10.0,2.0,2.0
"""


def test_offsets_are_read_grouped_and_scaled(tmp_path):
    csv = write(tmp_path, OFFSETS, "lines.csv")
    stations = read_offsets(csv, scale=0.5)
    assert [s[0] for s in stations] == [0.0, 5.0]
    np.testing.assert_allclose(stations[1][1], [0.0, 0.5, 1.0])
    np.testing.assert_allclose(stations[1][2], [0.0, 1.0, 1.0])
    spec = load_hull_file(write(tmp_path, "[hull]\nkind = 'offsets'\nfile = 'lines.csv'\ndraft = 1.5\n"
                                          "[frequencies]\nomega = [1.0]\n"))
    assert len(spec.stations) == 2 and spec.scale == 1.0


@pytest.mark.parametrize(("text", "message"), [
    ("x,z\n0,0\n", r"has no column 'half_breadth_m'"),
    ("x,z,y\n0,0,0\n0,1\n", r":3: 2 columns, expected 3"),
    ("x,z,y\n0,0,0\n0,a,1\n", r":3: non-numeric offset"),
    ("x,z,y\n0,0,0\n0,1,-1\n", r":3: offsets must be finite with half-breadth >= 0"),
    ("x,z,y\n0,1,0\n0,0,1\n1,0,0\n1,1,1\n", r":3: heights z of station x = 0.0 must not decrease"),
    ("x,z,y\n0,0,0\n0,1,1\n", r"has 1 station\(s\); expected at least 2"),
    ("x,z,y\n0,0,0\n1,0,0\n1,1,1\n", r":2: station x = 0.0 has a single point"),
])
def test_offsets_errors_name_the_line(tmp_path, text, message):
    with pytest.raises(AnalysisFileError, match=message):
        read_offsets(write(tmp_path, text, "bad.csv"))


def test_offsets_file_must_exist(tmp_path):
    path = write(tmp_path, "[hull]\nkind = 'offsets'\nfile = 'missing.csv'\ndraft = 1.0\n"
                           "[frequencies]\nomega = [1.0]\n")
    with pytest.raises(AnalysisFileError, match=r"\[hull\] file = 'missing.csv': expected an existing file"):
        load_hull_file(path)
