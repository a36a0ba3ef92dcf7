"""Running a valid analysis: results appear atomically with tables and figures."""

from __future__ import annotations

import csv

import matplotlib.image as mpimg
import numpy as np

from seakeep_core.cli import main


def test_run_writes_tables_and_figures(analysis_dir, capsys):
    out = analysis_dir / "results"
    assert main(["run", str(analysis_dir / "analysis.toml"), "--out", str(out), "--quiet"]) == 0
    names = {p.name for p in out.iterdir()}
    assert {"summary.md", "raos.csv", "motions.nc", "statistics.csv", "rao_0kn.png", "polar_design.png"} <= names
    with open(out / "statistics.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert {"roll_rms_deg", "roll_tz_s", "acc_z@bow_rms_g", "acc_z@bow_mpe_g"} <= set(rows[0])
    assert len(rows) == 4 * 2  # ship headings × speeds (one sea state), a column group per response
    assert all(float(r["roll_rms_deg"]) >= 0 and float(r["acc_z@bow_rms_g"]) >= 0 for r in rows)
    image = mpimg.imread(out / "rao_0kn.png")
    assert image.shape[0] > 300 and image.shape[1] > 600 and np.std(image) > 0.01
    assert not [p for p in analysis_dir.iterdir() if p.name.startswith(".results.partial")]


def test_failed_run_keeps_the_previous_results(analysis_dir, capsys):
    out = analysis_dir / "results"
    assert main(["run", str(analysis_dir / "analysis.toml"), "--out", str(out), "--quiet"]) == 0
    text = (analysis_dir / "analysis.toml").read_text().replace("hs = 3.0", "hs = -3.0")
    (analysis_dir / "analysis.toml").write_text(text)
    assert main(["run", str(analysis_dir / "analysis.toml"), "--out", str(out), "--quiet"]) == 2
    assert (out / "summary.md").exists()


def test_validate_and_plugins_commands(analysis_dir, capsys):
    assert main(["validate", str(analysis_dir / "analysis.toml")]) == 0
    assert "valid" in capsys.readouterr().out
    assert main(["plugins"]) == 0
    table = capsys.readouterr().out
    for name in ("linear", "ikeda", "jonswap", "point_acceleration", "skp-merchant", "capytaine", "wamit"):
        assert f" {name} " in table
    assert "seakeep" in table
