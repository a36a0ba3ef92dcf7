"""``seakeep run`` with a [polar] table: the polar PNG and netCDF are written; bad tables are named.

The run's polar must equal a direct ``decision.polar`` call on the run's own transfers (1e-12); the
barge of examples/barge (linear damping, no speed dependence that needs solving twice) keeps it fast.
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from seakeep_core import AnalysisFileError
from seakeep_core.analysis import load_analysis, run_analysis
from seakeep_core.cli import main
from seakeep_core.decision import ImoGuidance, polar

ANALYSIS = """
schema_version = 1
title = "barge polar test"
[vessel]
hydrodb = "{db}"
[loading]
mass = 36.9e6
cog = [75.0, 0.0, 11.51]
radii_of_gyration = [25.97, 42.12, 38.40]
gmt = 13.71
gml = 303.99
draft = 6.0
[[damping]]
model = "linear"
fraction = {{ roll = 0.10 }}
[[response]]
kind = "motion"
label = "roll"
dof = "roll"
[[response]]
kind = "motion"
label = "pitch"
dof = "pitch"
[motions]
speeds_kn = [0.0, 4.0]
omega = {{ min = 0.2, max = 1.6, n = 15 }}
[[sea_state]]
name = "sea and swell"
[[sea_state.component]]
name = "jonswap"
parameters = {{ hs = 3.0, tp = 10.0 }}
direction_deg = 0.0
spreading = {{ name = "cos2s", s = 10 }}
[[sea_state.component]]
name = "jonswap"
parameters = {{ hs = 2.0, tp = 13.0 }}
direction_deg = 90.0
[statistics]
ship_heading_deg = [0.0, 90.0]
[criteria]
file = "{pack}"
{polar}
"""

PACK = """
schema_version = 1
name = "test-motions"
version = "1"
description = "roll and pitch limits for the polar test"
vessel_types = ["barge"]
source = "test"
[[criterion]]
id = "roll"
kind = "significant"
response = "roll"
allowable = 4.0
units = "deg"
[[criterion]]
id = "pitch"
kind = "significant"
response = "pitch"
allowable = 2.0
units = "deg"
"""


def write(tmp_path, repo_root, polar_table):
    (tmp_path / "pack.toml").write_text(PACK, encoding="utf-8")
    db = (repo_root / "examples" / "vessels" / "barge" / "barge.nc").as_posix()
    path = tmp_path / "analysis.toml"
    path.write_text(ANALYSIS.format(db=db, pack=(tmp_path / "pack.toml").as_posix(), polar=polar_table),
                    encoding="utf-8")
    return path


def test_run_writes_the_polar(tmp_path, repo_root):
    """[polar] → polar_diagram_<sea>.png and .nc; the netCDF equals decision.polar on the run's transfers."""
    path = write(tmp_path, repo_root, '[polar]\nreference = "north"\nheading_step_deg = 15.0\ncourse_deg = 30.0\n'
                 'speed_kn = 4.0\nship_length = 150.0\nroll_period_s = 9.0\n')
    analysis = load_analysis(path)
    result = run_analysis(analysis, tmp_path / "out")
    assert {"polar_diagram_sea_and_swell.png", "polar_diagram_sea_and_swell.nc"} <= set(result.files)
    written = xr.open_dataset(tmp_path / "out" / "polar_diagram_sea_and_swell.nc")
    transfers = [result.transfers[k].assign_attrs(label=k) for k in ("pitch", "roll")]
    direct = polar(transfers, analysis.criteria, analysis.sea_states["sea and swell"], speeds=analysis.speeds,
                   ship_headings=np.deg2rad(np.arange(0.0, 360.0, 15.0)), reference="north",
                   imo=ImoGuidance(ship_length=150.0, roll_period=9.0))
    np.testing.assert_allclose(written["utilisation"].values, direct["utilisation"].values, rtol=1e-12)
    np.testing.assert_array_equal(written["imo_synchronous_roll"].values.astype(bool),
                                  direct["imo_synchronous_roll"].values)
    assert written.attrs["present_course_deg"] == pytest.approx(30.0)
    summary = (tmp_path / "out" / "summary.md").read_text(encoding="utf-8")
    assert "polar diagrams" in summary and "sea and swell: utilisation" in summary


@pytest.mark.parametrize(("table", "message"), [
    ('[polar]\nsea_states = ["storm"]\n', "polar.sea_states': got 'storm'"),
    ("[polar]\nheading_step_deg = 7.0\n", "polar.heading_step_deg"),
    ("[polar]\namber_from = 1.5\n", "polar.amber_from"),
    ('[polar]\nreference = "magnetic"\n', "polar.reference"),
])
def test_bad_polar_tables_are_named(tmp_path, repo_root, table, message, capsys):
    """Unknown sea states, uneven heading steps, impossible thresholds: the CLI names the key (exit 2)."""
    path = write(tmp_path, repo_root, table)
    with pytest.raises(AnalysisFileError, match=message):
        load_analysis(path)
    assert main(["validate", str(path)]) == 2
