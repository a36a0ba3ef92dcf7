"""``seakeep run`` never deletes or replaces a user's files, and reruns are byte-identical (issue 9 §2).

Source of the rules: docs/analysis-file.md "Where a run writes". The runs use the small synthetic
analysis of ``analysis_fixtures`` (a 100 m barge-like database), without figures except in the
byte-identity test; no tolerance: files are compared byte for byte.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from analysis_fixtures import VALID, write_database

from seakeep_core._outdir import MARKER
from seakeep_core.analysis import load_analysis, run_analysis
from seakeep_core.analysis._output import atomic_directory
from seakeep_core.cli import main

#: the analysis without figures (a run takes about a second)
FAST = VALID + """
[output]
plots = false
netcdf = false
"""
#: a lateral acceleration and the SKP heavy-manual-work pack, mapped onto the analysis' responses
CRITERIA = """
[[response]]
kind = "point_acceleration"
label = "acc_y@bow"
point = [90.0, 0.0, 8.0]
axis = "y"

[criteria]
pack = "skp-heavy-manual-work"
options = { responses = { "acc_z@work_site" = "acc_z@bow", "acc_y@work_site" = "acc_y@bow" } }
"""
# VALID at one speed plus criteria, so that every kind of output (md, csv, png, h5netcdf and
# netCDF-3 tables) is written.
FULL = VALID.replace("speeds_kn = [0.0, 5.0]", "speeds_kn = [0.0]") + CRITERIA


def _run(*args: str) -> int:
    return main(["run", *map(str, args), "--quiet"])


@pytest.fixture
def fast_dir(analysis_dir):
    """The analysis folder with the figure-free analysis file."""
    (analysis_dir / "analysis.toml").write_text(FAST, encoding="utf-8")
    return analysis_dir


def _tree(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_default_folder_is_beside_the_analysis_file_and_marked(fast_dir, monkeypatch, tmp_path_factory):
    """Run from another directory: results go to <name>-results beside the file, with the marker."""
    monkeypatch.chdir(tmp_path_factory.mktemp("elsewhere"))
    assert _run(fast_dir / "analysis.toml") == 0
    out = fast_dir / "analysis-results"
    assert (out / "summary.md").is_file()
    marker = (out / MARKER).read_text(encoding="utf-8")
    assert "written by seakeep" in marker and "command: seakeep run analysis.toml" in marker
    assert not list(Path.cwd().iterdir())


def test_a_user_folder_is_refused_and_left_intact(fast_dir, capsys):
    out = fast_dir / "mine"
    out.mkdir()
    (out / "thesis.docx").write_bytes(b"months of work")
    assert _run(fast_dir / "analysis.toml", "--out", out) == 2
    err = capsys.readouterr().err
    assert str(out) in err and "--overwrite" in err and "did not write" in err and err.count("\n") == 1
    assert [p.name for p in out.iterdir()] == ["thesis.docx"]
    assert (out / "thesis.docx").read_bytes() == b"months of work"
    assert not [p for p in fast_dir.iterdir() if ".partial-" in p.name]


def test_a_file_in_place_of_the_folder_is_refused(fast_dir, capsys):
    out = fast_dir / "results"
    out.write_text("not a folder")
    assert _run(fast_dir / "analysis.toml", "--out", out) == 2
    assert "is a file" in capsys.readouterr().err
    assert out.read_text() == "not a folder"


def test_a_seakeep_folder_is_replaced(fast_dir):
    out = fast_dir / "results"
    assert _run(fast_dir / "analysis.toml", "--out", out) == 0
    (out / "stale.csv").write_text("from an older run")  # seakeep's folder: replaced as a whole
    assert _run(fast_dir / "analysis.toml", "--out", out) == 0
    assert not (out / "stale.csv").exists() and (out / "summary.md").is_file()
    assert sorted(p.name for p in fast_dir.iterdir()) == ["analysis.toml", "db.nc", "results"]


def test_an_empty_folder_is_used(fast_dir):
    out = fast_dir / "empty"
    out.mkdir()
    assert _run(fast_dir / "analysis.toml", "--out", out) == 0
    assert (out / MARKER).is_file()


def test_overwrite_replaces_a_user_folder(fast_dir):
    out = fast_dir / "mine"
    out.mkdir()
    (out / "old.txt").write_text("replace me")
    assert _run(fast_dir / "analysis.toml", "--out", out, "--overwrite") == 0
    assert not (out / "old.txt").exists() and (out / MARKER).is_file()


def test_the_python_api_refuses_too(fast_dir):
    from seakeep_core import InputError

    out = fast_dir / "mine"
    out.mkdir()
    (out / "keep.txt").write_text("x")
    analysis = load_analysis(fast_dir / "analysis.toml")
    with pytest.raises(InputError, match="did not write"):
        run_analysis(analysis, out)
    with pytest.raises(InputError, match="did not write"):
        with atomic_directory(out):
            pass
    assert (out / "keep.txt").read_text() == "x"
    run_analysis(analysis, out, overwrite=True)
    assert not (out / "keep.txt").exists()


def test_a_failure_mid_run_leaves_the_previous_results(fast_dir, monkeypatch):
    """A step raising after some files were written: the old folder stays byte for byte, no partial folder."""
    import seakeep_core.analysis._run as run_module

    out = fast_dir / "results"
    assert _run(fast_dir / "analysis.toml", "--out", out) == 0
    before = _tree(out)

    def broken_summary(analysis, result, folder):
        (folder / "summary.md").write_text("half")
        raise RuntimeError("disk full")

    monkeypatch.setattr(run_module, "_summary", broken_summary)
    assert _run(fast_dir / "analysis.toml", "--out", out) == 1
    assert _tree(out) == before
    assert sorted(p.name for p in fast_dir.iterdir()) == ["analysis.toml", "db.nc", "results"]


def test_two_analyses_do_not_clobber_each_other(tmp_path):
    """Two analysis files in two folders, default outputs: each keeps its own results."""
    for name, hs in (("a", "3.0"), ("b", "5.0")):
        folder = tmp_path / name
        folder.mkdir()
        write_database(folder / "db.nc")
        (folder / "analysis.toml").write_text(FAST.replace("hs = 3.0", f"hs = {hs}"), encoding="utf-8")
        assert _run(folder / "analysis.toml") == 0
    a, b = (tmp_path / n / "analysis-results" / "statistics.csv" for n in "ab")
    assert a.is_file() and b.is_file() and a.read_bytes() != b.read_bytes()


def test_two_runs_give_byte_identical_folders(tmp_path):
    """Every file (summary, CSV, PNG, netCDF-3 and netCDF-4 tables, marker) is the same byte for byte on a
    rerun, and none names the absolute path of the analysis (so a copied folder reruns identically too)."""
    write_database(tmp_path / "db.nc")
    (tmp_path / "analysis.toml").write_text(FULL, encoding="utf-8")
    assert _run(tmp_path / "analysis.toml") == 0
    results = tmp_path / "analysis-results"
    once = _tree(results)
    assert {"summary.md", "statistics.csv", "criteria.csv", "limiting_hs.nc", "motions.nc", "rao_0kn.png",
            "polar_design.png", "limiting_hs_head_seas.png", "limiting_hs_headings.png", MARKER} <= set(once)
    assert _run(tmp_path / "analysis.toml") == 0
    assert _tree(results) == once
    where = str(tmp_path).encode()
    assert not [name for name, data in once.items() if where in data]
    assert "hydro database: db.nc " in (results / "summary.md").read_text(encoding="utf-8")


def test_a_scatter_file_is_named_relative_to_the_analysis_file(analysis_dir):
    """The area of an ``[operability] scatter_file`` appears as the path relative to the analysis file."""
    from seakeep_core import ScatterDiagram

    (analysis_dir / "metocean").mkdir()
    ScatterDiagram.builtin("iacs-rec34-north-atlantic").to_csv(analysis_dir / "metocean" / "site.csv")
    (analysis_dir / "analysis.toml").write_text(VALID + CRITERIA + '[operability]\nscatter_file = "metocean/site.csv"\n'
                                                "[output]\nplots = false\nnetcdf = false\n", encoding="utf-8")
    assert _run(analysis_dir / "analysis.toml") == 0
    out = _tree(analysis_dir / "analysis-results")
    assert b"metocean/site.csv" in out["summary.md"] and b"metocean/site.csv" in out["operability.csv"]
    assert not [name for name, data in out.items() if str(analysis_dir).encode() in data]
