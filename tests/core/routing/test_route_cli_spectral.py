"""``seakeep route`` with a 2-D spectral forecast (``[forecast] spectra``) and with an ``[imo]`` table.

Sources: the WAVEWATCH III point file of the wavespectra test data (tests/data/waves/spectra/wavespectra/
ww3file.nc, SOURCES.md) read by ``read_spectra``; IMO MSC.1/Circ.1228 §4.2.1 (surf-riding above 1.8√L kn in
following seas, α within 135°–225°) for the zones.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from test_route_cli import ROUTE, _write

from seakeep_core.cli import main

ROOT = Path(__file__).resolve().parents[3]

SPECTRAL = """
title = "spectral route"
analysis = "{analysis}"
[route]
start = [19.7, 91.85]
end = [20.05, 92.25]
departure = "2014-12-01T06:00"
[speeds]
list_kn = [8.0, 5.5, 3.0]
[graph]
corridor_width_nm = 20.0
spacing_nm = 2.0
stencil = 16
land = false
[forecast]
spectra = "{spectra}"
"""


def _spectral(tmp_path, data_dir, text=SPECTRAL):
    path = data_dir / "waves/spectra/wavespectra/ww3file.nc"
    return _write(tmp_path, text.replace("{spectra}", path.as_posix()))


@pytest.fixture(scope="module")
def spectral_run(tmp_path_factory, data_dir):
    tmp = tmp_path_factory.mktemp("spectral")
    path = _spectral(tmp, data_dir)
    assert main(["route", str(path), "--quiet"]) == 0
    return tmp / "trip-results"


def test_spectral_forecast_through_the_cli(spectral_run):
    """Exit 0; route.nc says the edge model read the 2-D spectra; every leg re-checks on the direct spectral path
    with a rounding tolerance (1e-9); route.csv and the map PNG are written; the summary names the model."""
    out = spectral_run
    ds = xr.open_dataset(out / "route.nc", engine="h5netcdf")
    assert ds.attrs["edge_model"] == "2-D spectra" and ds.attrs["recheck_tolerance"] <= 1e-9
    assert bool(ds["recheck_ok"].all())
    np.testing.assert_allclose(ds["recheck_utilisation"].values, ds["utilisation"].values, rtol=1e-9)
    ds.close()
    summary = (out / "summary.md").read_text(encoding="utf-8")
    assert "edge model on the 2-D spectra" in summary
    data = (out / "route_map.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000


@pytest.mark.parametrize(("edit", "match"), [
    (('spectra = "{spectra}"', 'spectra = "missing.nc"'), "forecast.spectra"),
    (('spectra = "{spectra}"', 'spectra = "{spectra}"\nfile = "{spectra}"'), "exactly one of 'file', 'spectra'"),
    (("start = [19.7, 91.85]", "start = [18.0, 90.0]"), "nm from the nearest spectral site"),
    (('departure = "2014-12-01T06:00"', 'departure = "2015-01-01T06:00"'), "outside the spectral forecast's record"),
    (('spectra = "{spectra}"', 'spectra = "{spectra}"\nmax_site_distance_nm = -1.0'), "max_site_distance_nm"),
])
def test_bad_spectral_route_files_exit_2(tmp_path, data_dir, capsys, edit, match):
    """Each bad spectral file: exit 2 with a message naming the key or the problem, no traceback, nothing written."""
    path = _spectral(tmp_path, data_dir, SPECTRAL.replace(*edit))
    assert main(["route", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert match in err and "Traceback" not in err
    assert not (tmp_path / "trip-results").exists()


def test_non_spectral_file_as_spectra_exits_2(tmp_path, data_dir, capsys):
    """A bulk-parameter netCDF given as ``spectra``: exit 2 naming forecast.spectra."""
    bulk = tmp_path / "bulk.nc"
    xr.Dataset({"hs": (("time",), np.ones(3))}, coords={"time": np.arange(3).astype("datetime64[h]")}).to_netcdf(
        bulk, engine="h5netcdf")
    path = _write(tmp_path, SPECTRAL.replace("{spectra}", bulk.as_posix()))
    assert main(["route", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "forecast.spectra" in err and "Traceback" not in err


IMO = "\n[imo]\nship_length_m = 12.0\nroll_period_s = 60.0\n"


def test_imo_table_closes_speeds_through_the_cli(tmp_path):
    """The small storm with its swell coming from the south (going north, the route's way) and [imo] with
    L = 12 m: surf-riding closes speeds above 1.8√12 = 6.2 kn in following seas (the 60 s roll period keeps the
    roll zones out of reach). Exit 0; the legs where an IMO zone alone closes the faster speed are governed by
    'imo_circ1228' in route.csv and sail below 8 kn; the summary says so; every leg re-checks."""
    text = ROUTE.replace("swell_hs_m = 0.8", "swell_hs_m = 0.8\nswell_from_deg = 180.0") + IMO
    path = _write(tmp_path, text)
    assert main(["route", str(path), "--quiet"]) == 0
    out = tmp_path / "trip-results"
    with open(out / "route.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    imo = [r for r in rows if r["governing_criterion"] == "imo_circ1228"]
    assert imo and all(float(r["speed_kn"]) < 8.0 for r in imo)
    assert all(r["recheck_ok"] == "True" for r in rows)
    ds = xr.open_dataset(out / "route.nc", engine="h5netcdf")
    assert ds.attrs["imo_limited_legs"] == len(imo) and int(ds["imo_limited"].sum()) == len(imo)
    assert np.all(ds["utilisation"].values <= 1.0)
    ds.close()
    assert "IMO MSC.1/Circ.1228 zones close the faster speeds" in (out / "summary.md").read_text(encoding="utf-8")


def test_bad_imo_key_exits_2_with_did_you_mean(tmp_path, capsys):
    """A misspelt [imo] key: exit 2, did-you-mean naming 'ship_length_m', nothing written."""
    path = _write(tmp_path, ROUTE + IMO.replace("ship_length_m", "ship_lenght_m"))
    assert main(["route", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "did you mean 'ship_length_m'" in err and "Traceback" not in err
    assert not (tmp_path / "trip-results").exists()
