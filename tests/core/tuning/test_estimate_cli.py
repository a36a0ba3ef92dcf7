"""``seakeep tune`` end to end on the shipped barge (linear damping: one solve per model), and its bad input.

Source of the expected values: synthetic measurements made by ``predict`` at a known GMT and roll damping;
the estimate must contain them in its 95 % intervals (noise-free values, 2 % stated std).
"""

from __future__ import annotations

import csv
import warnings
from pathlib import Path

import pytest

import seakeep_core as sk
from seakeep_core.cli import main

ROOT = Path(__file__).resolve().parents[3]
TRUTH = {"gmt": 12.5, "damping_roll": 0.13}
SEAS = """
[[sea_state]]
name = "swell"
[[sea_state.component]]
name = "jonswap"
parameters = { hs = 2.0, tp = 11.0 }
[[sea_state]]
name = "wind sea"
[[sea_state.component]]
name = "jonswap"
parameters = { hs = 3.0, tp = 7.5 }
"""
HEAD = """
title = "barge tuning test"
analysis = "{analysis}"
mode = "{mode}"
refine = false
""" + SEAS
PRIORS = """
[[parameter]]
name = "gmt"
mean = 13.71
std = 1.5
[[parameter]]
name = "damping_roll"
mean = 0.10
std = 0.5
"""
ITEMS = [("roll", "swell", 270.0), ("roll", "swell", 240.0), ("roll", "wind sea", 270.0),
         ("acc_y@jackup", "wind sea", 240.0)]


@pytest.fixture(scope="module")
def values():
    """The truth's P90 3-h maxima of ITEMS (predict on the barge with refine off, as the tune files ask)."""
    from seakeep_core.tuning import Measurement, TuningModel, predict

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        model = TuningModel.from_analysis(ROOT / "examples/barge/analysis.toml")
        model = model.evolve(solve_options={**model.solve_options, "refine": False}).with_values(TRUTH)
        seas = {}
        for name in ("swell", "wind sea"):
            spec = {"swell": (2.0, 11.0), "wind sea": (3.0, 7.5)}[name]
            seas[name] = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=spec[0], tp=spec[1]), 0.0, None)])
        return [float(v) for v in predict(model, [Measurement(r, seas[s], value=1.0, ship_heading_deg=h)
                                                  for r, s, h in ITEMS])]


def _measurements(values, std=True):
    return "".join(f'\n[[measurement]]\nresponse = "{r}"\nsea_state = "{s}"\nship_heading_deg = {h}\n'
                   f"value = {v!r}\n" + (f"std = {0.02 * v!r}\n" if std else "")
                   for (r, s, h), v in zip(ITEMS, values, strict=True))


def _write(tmp_path, text, mode="estimate"):
    path = tmp_path / "twin.toml"
    path.write_text(text.replace("{analysis}", (ROOT / "examples/barge/analysis.toml").as_posix())
                    .replace("{mode}", mode), encoding="utf-8")
    return path


def _rows(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def test_tune_estimate_writes_posterior_tables_and_figures(tmp_path, capsys, values):
    """Estimate mode: exit 0; posterior.csv holds GMT and roll damping whose 95 % intervals contain the truth,
    unit-named columns, both identified; measurements.csv, correlation.csv, posterior.nc, PNGs, summary.md."""
    path = _write(tmp_path, HEAD + PRIORS + _measurements(values))
    assert main(["tune", str(path), "--quiet"]) == 0
    out = tmp_path / "twin-results"
    names = {p.name for p in out.iterdir()}
    assert {"posterior.csv", "correlation.csv", "measurements.csv", "posterior.nc", "posterior.png", "fit.png",
            "summary.md"} <= names
    rows = {r["parameter"]: r for r in _rows(out / "posterior.csv")}
    for name, truth in TRUTH.items():
        assert float(rows[name]["lower_95"]) < truth < float(rows[name]["upper_95"])
        assert rows[name]["verdict"] == "identified"
    assert rows["gmt"]["units"] == "m" and rows["gmt"]["prior_kind"] == "normal"
    assert rows["damping_roll"]["prior_kind"] == "lognormal"
    assert float(rows["gmt"]["value"]) == pytest.approx(TRUTH["gmt"], rel=0.02)
    assert "| gmt |" in (out / "summary.md").read_text(encoding="utf-8")


def test_tune_reads_a_measurements_csv_and_fills_the_noise(tmp_path, capsys, values):
    """A measurements CSV without std: the record noise model gives every σ (> 0, below 20 % of the value)."""
    lines = ["response,sea_state,ship_heading_deg,value,duration_s"]
    lines += [f"{r},{s},{h},{v!r},10800" for (r, s, h), v in zip(ITEMS, values, strict=True)]
    (tmp_path / "measured.csv").write_text("\n".join(lines) + "\n", encoding="utf-8")
    path = _write(tmp_path, HEAD.replace("refine = false", 'refine = false\nmeasurements = "measured.csv"') + PRIORS)
    assert main(["tune", str(path), "--quiet"]) == 0
    rows = _rows(tmp_path / "twin-results" / "measurements.csv")
    assert len(rows) == len(ITEMS)
    assert all(0 < float(r["std"]) < 0.2 * float(r["observed"]) for r in rows)


def test_tune_identify_mode(tmp_path, capsys, values):
    """Identify mode (GMT alone, while the truth also differs in roll damping): identification.csv/.nc and the
    summary are written and GMT gets a verdict."""
    params = '\n[[parameter]]\nname = "gmt"\nrange = [10.0, 15.0]\n'
    path = _write(tmp_path, HEAD + params + _measurements(values) + "\n[identify]\nn_scan = 5\n",
                  mode="identify")
    assert main(["tune", str(path), "--quiet"]) == 0
    out = tmp_path / "twin-results"
    assert {"identification.csv", "identification.nc", "summary.md"} <= {p.name for p in out.iterdir()}
    rows = _rows(out / "identification.csv")
    assert len(rows) == len(ITEMS) and {r["verdict"] for r in rows} <= {"consistent", "inconsistent", "no solution"}
    assert "gmt [m]" in (out / "summary.md").read_text(encoding="utf-8")


@pytest.mark.parametrize(("edit", "match"), [
    (('mode = "{mode}"', 'mode = "estimat"'), "did you mean 'estimate'"),
    (("refine = false", "refin = false"), "unknown key 'refin'.*did you mean 'refine'"),
    (('name = "gmt"', 'name = "gtm"'), "unknown tuning parameter 'gtm'.*did you mean 'gmt'"),
    (("std = 1.5", "std = 0.0"), "parameter\\[0\\].std': got 0.0; expected a number > 0"),
    (("std = 1.5", "std = -1.5"), "expected a number > 0"),
    (('response = "roll"', 'response = "rol"'), "no response 'rol'"),
    (('sea_state = "swell"', 'sea_state = "swel"'), "did you mean 'swell'"),
    (('name = "damping_roll"', 'name = "xcg"\nkind = "lognormal"'), "can be zero or negative"),
])
def test_bad_tune_files_exit_2_and_write_nothing(tmp_path, capsys, values, edit, match):
    """Typos (did-you-mean), unknown parameters/responses/sea states, non-positive prior std, a log-normal prior on
    a signed parameter → exit 2, one message naming the key, no traceback, no output folder."""
    text = HEAD + PRIORS + _measurements(values)
    assert edit[0] in text
    path = _write(tmp_path, text.replace(edit[0], edit[1], 1))
    assert main(["tune", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    import re

    assert re.search(match, err), err
    assert not (tmp_path / "twin-results").exists()


def test_empty_and_non_finite_measurements_exit_2(tmp_path, capsys, values):
    """No measurements at all, and a 'nan' value in the CSV → exit 2 naming them, nothing written."""
    path = _write(tmp_path, HEAD + PRIORS)
    assert main(["tune", str(path), "--quiet"]) == 2
    assert "needs measurements" in capsys.readouterr().err
    (tmp_path / "measured.csv").write_text("response,sea_state,value\nroll,swell,nan\n", encoding="utf-8")
    path.write_text(path.read_text(encoding="utf-8").replace('refine = false', 'refine = false\nmeasurements = '
                                                             '"measured.csv"'), encoding="utf-8")
    assert main(["tune", str(path), "--quiet"]) == 2
    assert "row 2, column 'value'" in capsys.readouterr().err
    assert not (tmp_path / "twin-results").exists()


def test_tune_sweep_mode(tmp_path, capsys):
    """Sweep mode (the wiring to tuning.sweep, whose numbers its own tests check): GMT over three values, roll in
    one sea state at two headings → sweep.nc with three positive statistics, ranking CSVs, figures, summary."""
    import xarray as xr

    text = HEAD + '\n[[parameter]]\nname = "gmt"\nvalues = [12.0, 13.0, 14.0]\n[sweep]\nsea_states = ["swell"]\n' \
                  'responses = ["roll"]\nship_heading_deg = [240.0, 270.0]\n'
    path = _write(tmp_path, text, mode="sweep")
    assert main(["tune", str(path), "--quiet"]) == 0
    out = tmp_path / "twin-results"
    assert {"sweep.nc", "ranking_roll.csv", "sensitivity.png", "sweep.png", "summary.md"} <= {p.name for p in
                                                                                             out.iterdir()}
    with xr.open_dataset(out / "sweep.nc", engine="h5netcdf") as ds:
        values = ds["statistic"].sel(parameter="gmt").values
    assert values.shape[0] == 3 and (values > 0).all()


def test_tune_never_replaces_a_folder_it_did_not_write(tmp_path, capsys):
    """A user's folder in the way: exit 2 before loading anything, the user's file intact (docs/analysis-file.md)."""
    path = _write(tmp_path, HEAD + PRIORS)
    out = tmp_path / "twin-results"
    out.mkdir()
    (out / "notes.txt").write_text("mine", encoding="utf-8")
    assert main(["tune", str(path), "--quiet"]) == 2
    assert "seakeep did not write" in capsys.readouterr().err
    assert (out / "notes.txt").read_text(encoding="utf-8") == "mine"


def test_a_range_reaching_negative_gm_names_the_file_and_the_value(tmp_path, capsys, values):
    """Identify mode with a GMT range down to −1 m (the barge capsizes there): exit 2, the message names the tune
    file, the parameter and the value, and nothing is written."""
    params = '\n[[parameter]]\nname = "gmt"\nrange = [-1.0, 15.0]\n'
    path = _write(tmp_path, HEAD + params + _measurements(values) + "\n[identify]\nn_scan = 5\n",
                  mode="identify")
    assert main(["tune", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and str(path) in err and "gmt" in err.lower() and "-1" in err, err
    assert not (tmp_path / "twin-results").exists()
