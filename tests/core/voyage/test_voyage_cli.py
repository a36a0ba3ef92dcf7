"""``seakeep voyage`` end to end on a small synthetic case, and its bad-input errors (exit 2, nothing written)."""

from __future__ import annotations

from pathlib import Path

import pytest

from seakeep_core.cli import main

ROOT = Path(__file__).resolve().parents[3]

VOYAGE = """
title = "test voyage"
analysis = "{analysis}"
[route]
waypoints = [[57.0, 1.0], [54.0, -1.0], [51.0, -4.5]]
speed_kn = 8.0
[hindcast.synthetic]
start = "2001-01-01"
end = "2001-03-01"
lat_deg = [50.0, 58.0, 1.0]
lon_deg = [-6.0, 3.0, 1.0]
seed = 3
[voyages]
first_departure = "2001-01-02"
last_departure = "2001-02-20"
interval_days = 1.0
[design]
exposure = "voyage"
"""


def _write(tmp_path, text):
    path = tmp_path / "trip.toml"
    path.write_text(text.replace("{analysis}", (ROOT / "examples/barge/analysis.toml").as_posix()), encoding="utf-8")
    return path


def test_voyage_cli_writes_tables_and_figures(tmp_path, capsys):
    path = _write(tmp_path, VOYAGE)
    assert main(["voyage", str(path), "--quiet"]) == 0
    out = tmp_path / "trip-results"
    names = {p.name for p in out.iterdir()}
    assert {"voyages.csv", "design_values.csv", "design_responses.csv", "route_scatter.csv", "voyages.nc",
            "voyage_utilisation.png", "route_map.png", "summary.md"} <= names
    rows = (out / "voyages.csv").read_text().splitlines()
    assert rows[0] == "departure_utc,max_utilisation,governing_criterion,success,hs_at_maximum_m"
    assert len(rows) == 1 + 50
    assert "success rate" in (out / "summary.md").read_text()
    for png in ("voyage_utilisation.png", "route_map.png"):
        data = (out / png).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000


@pytest.mark.parametrize(("edit", "match"), [
    (("waypoints = [[57.0, 1.0], [54.0, -1.0], [51.0, -4.5]]", "waypoints = [[57.0, 1.0]]"), "at least two"),
    (("speed_kn = 8.0", "speed_kn = 0.0"), "> 0 kn"),
    (("interval_days = 1.0", "interval_dayz = 1.0"), "interval_days"),
    (('last_departure = "2001-02-20"', 'last_departure = "2001-04-20"'), "does not cover time"),
    (('start = "2001-01-01"', 'start = "yesterday"'), "hindcast.synthetic.start"),
    (("[design]\nexposure = \"voyage\"", "[design]\nexposure = \"season\""), "design.exposure"),
])
def test_bad_voyage_files_exit_2_and_write_nothing(tmp_path, capsys, edit, match):
    path = _write(tmp_path, VOYAGE.replace(*edit))
    assert main(["voyage", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert match in err and "Traceback" not in err
    assert not (tmp_path / "trip-results").exists()


def test_voyage_never_replaces_a_folder_it_did_not_write(tmp_path, capsys):
    """A user's folder in the way: exit 2 before computing, the user's file intact; --overwrite replaces it."""
    path = _write(tmp_path, VOYAGE)
    out = tmp_path / "trip-results"
    out.mkdir()
    (out / "notes.txt").write_text("mine", encoding="utf-8")
    assert main(["voyage", str(path), "--quiet"]) == 2
    assert "seakeep did not write" in capsys.readouterr().err
    assert (out / "notes.txt").read_text(encoding="utf-8") == "mine"
    assert main(["voyage", str(path), "--quiet", "--overwrite"]) == 0
    assert not (out / "notes.txt").exists() and (out / "voyages.csv").is_file()


SPECTRAL = """
title = "spectral voyage"
analysis = "{analysis}"
[route]
waypoints = [[20.3, 92.4], [19.5, 91.8]]
speed_kn = 8.0
[hindcast]
spectra = "{spectra}"
[voyages]
first_departure = "2014-12-01"
last_departure = "2014-12-04"
interval_days = 0.5
[design]
exposure = "voyage"
hs_bin_m = 0.02
"""


def test_voyage_cli_on_a_spectral_record(tmp_path, data_dir):
    """[hindcast] spectra = a WW3 point file: the voyages meet its 2-D spectra; the map marks the sites."""
    import warnings

    import seakeep_core as sk

    text = SPECTRAL.replace("{spectra}", (data_dir / "waves/spectra/wavespectra/ww3file.nc").as_posix())
    path = _write(tmp_path, text)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)  # STF forward speed of the zero-speed barge
        assert main(["voyage", str(path), "--quiet"]) == 0
    out = tmp_path / "trip-results"
    summary = (out / "summary.md").read_text()
    assert "ww3_netcdf 2-D spectra" in summary and "2-D spectra" in summary
    assert len((out / "voyages.csv").read_text().splitlines()) == 1 + 7
    assert (out / "route_map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_voyage_file_with_two_hindcasts_is_refused(tmp_path, capsys, data_dir):
    ww3 = (data_dir / "waves/spectra/wavespectra/ww3file.nc").as_posix()
    text = SPECTRAL.replace("{spectra}", ww3).replace("[hindcast]\n", f'[hindcast]\nfile = "{ww3}"\n')
    assert main(["voyage", str(_write(tmp_path, text)), "--quiet"]) == 2
    assert "exactly one of 'file', 'spectra'" in capsys.readouterr().err
    assert not (tmp_path / "trip-results").exists()
