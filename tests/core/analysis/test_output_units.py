"""Every output names its units: CSV columns of a run, netCDF variables, returned DataArrays (CF attributes).

References: unit definitions (1 kn = 1852/3600 m/s, g = 9.80665 m/s², 180° = π rad); the CSV values are the SI
results converted with them, to the 6 significant digits written (relative tolerance 1e-5).
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import seakeep_core as sk
from seakeep_core._columns import UNITLESS
from seakeep_core.analysis import load_analysis, run_analysis
from seakeep_core.conventions import KNOT, STANDARD_GRAVITY

EXAMPLE = Path(__file__).resolve().parents[3] / "examples" / "monohull" / "analysis.toml"
#: unit suffixes of seakeep's CSV columns
UNIT_SUFFIXES = ("_s", "_deg", "_kn", "_g", "_m", "_pct", "_per_m", "_per_s", "_deg_per_s", "_deg_per_s2", "_N",
                 "_N_m", "_years")
#: columns whose unit is given per row in the file's ``units`` column (long tables mixing criteria)
PER_ROW_UNITS = {"statistic", "allowable"}


@pytest.fixture(scope="module")
def example_run(tmp_path_factory):
    """The monohull example, reduced to 2 speeds, 3 ship headings, a long-crested design sea and no plots (same
    chain, every table; a few seconds)."""
    tmp = tmp_path_factory.mktemp("units")
    text = EXAMPLE.read_text(encoding="utf-8").replace("../vessels/", str(EXAMPLE.parent.parent / "vessels") + "/")
    text = text.replace("speeds_kn = [0.0, 10.0, 15.0]", "speeds_kn = [0.0, 10.0]")
    text = text.replace('spreading = { name = "cos2s", s = 10 }\n', "")
    start = text.index("ship_heading_deg = [")
    end = text.index("]", text.index("345.0", start)) + 1
    text = text[:start] + "ship_heading_deg = [0.0, 90.0, 180.0]" + text[end:] + "\n[output]\nplots = false\n"
    start = text.index("heading_weights = [")  # [longterm]: per ship heading, half the time at each speed
    text = text[:start] + "speed_weights = [0.5, 0.5]" + text[text.index("]", text.index("speed_weights")) + 1:]
    (tmp / "analysis.toml").write_text(text, encoding="utf-8")
    analysis = load_analysis(tmp / "analysis.toml")
    result = run_analysis(analysis, tmp / "results")
    return analysis, result, tmp / "results"


def _header(path: Path) -> list[str]:
    with path.open(newline="", encoding="utf-8") as fh:
        return next(csv.reader(fh))


def test_every_csv_column_names_its_unit(example_run):
    """Each column of each CSV ends with a unit suffix, or is a label, or has its unit in the row's ``units``."""
    _, _, out = example_run
    tables = sorted(out.glob("*.csv"))
    assert {p.name for p in tables} >= {"raos.csv", "statistics.csv", "criteria.csv", "rms_per_unit_hs.csv",
                                        "limiting_hs.csv", "operability.csv", "longterm_extremes.csv"}
    for path in tables:
        header = _header(path)
        for name in header:
            ok = name.endswith(UNIT_SUFFIXES) or name in UNITLESS or (name in PER_ROW_UNITS and "units" in header)
            assert ok, f"{path.name}: column {name!r} does not name its unit"


def test_csv_values_match_their_headers(example_run):
    """Rotations in deg and accelerations in g in statistics.csv and raos.csv, coordinates in deg and kn."""
    _, result, out = example_run
    with (out / "statistics.csv").open(newline="", encoding="utf-8") as fh:
        rows = [r for r in csv.DictReader(fh) if r["sea_state"] == "design"]
    stats_roll = result.statistics[("design", "roll")]
    stats_acc = result.statistics[("design", "acc_z@fp")]
    for row in rows:
        psi, u = np.deg2rad(float(row["ship_heading_deg"])), float(row["speed_kn"]) * KNOT
        sel = {"ship_heading": psi, "speed": u}
        roll = float(stats_roll.rms.sel(sel, method="nearest"))
        acc = float(stats_acc.rms.sel(sel, method="nearest"))
        assert float(row["roll_rms_deg"]) == pytest.approx(np.rad2deg(roll), rel=1e-5)
        assert float(row["acc_z@fp_rms_g"]) == pytest.approx(acc / STANDARD_GRAVITY, rel=1e-5)
    with (out / "raos.csv").open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        assert {"heave_amplitude_m_per_m", "roll_amplitude_deg_per_m", "roll_phase_deg", "speed_kn",
                "heading_deg"} <= set(reader.fieldnames)
        row = next(reader)
    rao = result.motions.data.isel(speed=0, heading=0, omega=0)
    assert float(row["roll_amplitude_deg_per_m"]) == pytest.approx(np.rad2deg(abs(complex(rao.sel(dof="roll")))),
                                                                   rel=1e-5)
    assert _header(out / "limiting_hs.csv")[:3] == ["tz_s", "ship_heading_deg", "speed_kn"]


def test_netcdf_and_returned_arrays_carry_cf_units(example_run):
    """Data variables and numeric coordinates of motions.nc, limiting_hs.nc, operability.nc and the returned
    DataArrays (MotionRAO.data, Statistics, moments, limiting Hs, operability) have ``units`` and ``long_name``."""
    analysis, result, out = example_run

    def check(da, what):
        assert "units" in da.attrs and "long_name" in da.attrs, f"{what}: {da.name} lacks units/long_name"
        for name, coord in da.coords.items():
            if coord.dtype.kind in "fiuc":
                assert "units" in coord.attrs, f"{what}: coordinate {name} lacks units"

    for name in ("motions.nc", "limiting_hs.nc", "operability.nc"):
        with xr.open_dataset(out / name) as ds:
            for var in ds.data_vars:
                if ds[var].dtype.kind in "fiuc":
                    check(ds[var], name)
    check(result.motions.data, "MotionRAO.data")
    stats = result.statistics[("design", "roll")]
    for attr in ("m0", "rms", "significant", "tz", "mpe", "bandwidth"):
        check(getattr(stats, attr), f"Statistics.{attr}")
    assert stats.rms.attrs["units"] == "rad" and stats.m0.attrs["units"] == "rad²" and stats.tz.attrs["units"] == "s"
    check(stats.maximum_quantile(0.9), "Statistics.maximum_quantile")
    transfer = result.transfers["acc_z@fp"]
    check(transfer, "transfer")
    check(sk.response_moments(transfer, analysis.sea_states["design"], ship_heading_deg=[0.0, 180.0]),
          "response_moments")
    for var in ("limiting_hs", "criterion_limiting_hs"):
        check(result.criteria["limiting_hs"][var], var)
    check(result.criteria["operability"]["operability"], "operability")
