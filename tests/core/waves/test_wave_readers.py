"""Readers of the sample spectra files (shared/data/waves/spectra/wavespectra).

Each file's Hs is recomputed here independently from the file's own numbers with plain numpy
(text parsed with split, netCDF values through xarray only) and compared with the SeaState built by
the reader (rtol 1e-9: same numbers, same bin-width quadrature, so only round-off differs); where a
file states its own Hs (Octopus HSig, NDBC WVHT) that is compared with the stated tolerance.
"""

from __future__ import annotations

import gzip

import numpy as np
import pytest
import xarray as xr

import seakeep_core
from seakeep_core import SeaState
from seakeep_core.waves import guess_format, read_spectra

SAMPLES = "waves/spectra/wavespectra"


def _bins(freq):
    d = np.diff(freq)
    w = np.r_[d, 0] / 2 + np.r_[0, d] / 2
    w[0] += d[0] / 2
    w[-1] += d[-1] / 2
    return w


@pytest.fixture(scope="module")
def samples(data_dir):
    return data_dir / SAMPLES


def test_ww3_netcdf(samples):
    raw = xr.open_dataset(samples / "ww3file.nc")
    e = raw.efth.values  # m² s rad⁻¹ (time, station, frequency, direction)
    hs = 4 * np.sqrt((e * _bins(raw.frequency.values)[:, None] * np.deg2rad(15.0)).sum(axis=(-2, -1))).ravel()
    ss = SeaState.from_wavespectra(read_spectra(samples / "ww3file.nc"))
    np.testing.assert_allclose(ss.hs, hs, rtol=1e-6)  # float32 file values
    # WW3 'to' direction d_to (clockwise from north) → θ = 90° − d_to counter-clockwise from east
    k = np.unravel_index(np.argmax(e[0, 0].sum(axis=0)), e.shape[-1:])[0]
    theta = np.mod(np.deg2rad(90.0 - raw.direction.values[k]), 2 * np.pi)
    assert ss.direction[np.argmax(ss.select(0).variance.sum(axis=0))] == pytest.approx(theta, abs=1e-6)
    assert "latitude" in ss.parameters and ss.labels[1].startswith("time=2014-12-01")


def test_era5_netcdf(samples):
    raw = xr.open_dataset(samples / "era5file.nc")  # d2fd decoded to log10 of m² s rad⁻¹
    e = np.nan_to_num(10.0 ** raw.d2fd.values, nan=0.0)  # (time, freq, dir, lat, lon)
    freq = 0.03453 * 1.1 ** np.arange(30)
    m0 = np.einsum("tfdyx,f->tyx", e, _bins(freq)) * np.deg2rad(15.0)
    ss = SeaState.from_wavespectra(read_spectra(samples / "era5file.nc"))
    np.testing.assert_allclose(ss.hs, 4 * np.sqrt(m0.ravel()), rtol=1e-9)
    assert ss.hs.max() > 1.0  # real sea points present (land points are zero spectra)


def test_swan_spec(samples):
    lines = (samples / "swanfile.spec").read_text().splitlines()
    freq = np.array([float(x) for x in lines[10:34]])
    hs, i = [], 0
    while i < len(lines):
        if lines[i].startswith("FACTOR"):
            vals = np.array([float(v) for ln in lines[i + 2:i + 26] for v in ln.split()]).reshape(24, 36)
            hs.append(4 * np.sqrt((vals * float(lines[i + 1]) * _bins(freq)[:, None] * 10.0).sum()))
        i += 1
    ss = SeaState.from_wavespectra(read_spectra(samples / "swanfile.spec"))
    np.testing.assert_allclose(ss.hs, hs, rtol=1e-9)
    assert ss.n_sea_states == 5


def test_ww3_ascii_station(samples):
    lines = (samples / "ww3station.spec").read_text().splitlines()
    freq = np.array([float(v) for ln in lines[1:8] for v in ln.split()])
    assert freq.size == 50
    hs, i = [], 0
    while i < len(lines):
        if lines[i].startswith("'44097"):
            vals = []
            j = i + 1
            while len(vals) < 1800:
                vals += [float(v) for v in lines[j].split()]
                j += 1
            e = np.array(vals).reshape(36, 50).T  # m²/Hz/rad, frequency fastest; 36 directions = 10°
            hs.append(4 * np.sqrt((e * _bins(freq)[:, None] * np.deg2rad(10.0)).sum()))
            i = j
        else:
            i += 1
    ss = SeaState.from_wavespectra(read_spectra(samples / "ww3station.spec"))
    np.testing.assert_allclose(ss.hs, hs, rtol=1e-9)


def test_octopus(samples):
    """Σ of the direction × frequency table is m0 [m²] (values are per bin); the file's HSig agrees
    within 1 % — the table is rounded to 1e-5 m² per bin, which loses ~1 % of the energy."""
    ds = read_spectra(samples / "octopusfile.oct")
    lines = (samples / "octopusfile.oct").read_text().splitlines()
    m0, table = [], []
    for ln in lines:
        if ln.startswith("freq"):
            table = []
        elif ln[:1].isdigit() and not ln.startswith("2018") and ln.count(",") > 20 and "'" not in ln:
            table.append([float(v) for v in ln.split(",")[1:25]])
        elif ln.startswith("fSpec"):
            m0.append(np.sum(table))
    ss = SeaState.from_wavespectra(ds)
    np.testing.assert_allclose(ss.m0, m0, rtol=1e-9)
    np.testing.assert_allclose(ss.hs, ds.hsig.values, rtol=1e-2)


def test_ndbc_realtime_and_historical(samples):
    """Σ C11 Δf is m0 (the directional distribution integrates to 1 per frequency; rtol 1e-9); the
    real-time Hs is within 0.05 m + 4 % of the .spec summary WVHT 10 min earlier (1-decimal rounding
    and NDBC's own band widths)."""
    ss = SeaState.from_wavespectra(read_spectra(samples / "ndbc/41010.data_spec"))
    rows = [ln.split() for ln in (samples / "ndbc/41010.data_spec").read_text().splitlines()[1:]]
    c11 = np.array([[float(v) for v in r[6::2]] for r in rows])
    freq = np.array([float(v.strip("()")) for v in rows[0][7::2]])
    np.testing.assert_allclose(ss.m0, (c11 * _bins(freq)).sum(axis=1), rtol=1e-9)
    summary = [ln.split() for ln in (samples / "ndbc/41010.spec").read_text().splitlines()[2:]]
    wvht = {(r[2], r[3]): float(r[5]) for r in summary}
    pairs = [(ss.hs[k], wvht[(r[2], r[3])]) for k, r in enumerate(rows) if (r[2], r[3]) in wvht]
    assert len(pairs) > 20
    np.testing.assert_allclose(*np.array(pairs).T, rtol=0.04, atol=0.05)
    hist = SeaState.from_wavespectra(read_spectra(samples / "ndbc/41010w2019part.txt.gz"))
    with gzip.open(samples / "ndbc/41010w2019part.txt.gz", "rt") as f:
        lines = f.read().splitlines()
    freq = np.array([float(v) for v in lines[0].split()[5:]])
    dens = np.array([[float(v) for v in ln.split()[5:]] for ln in lines[1:]])
    dens[dens == 999.0] = 0.0
    np.testing.assert_allclose(hist.m0, (dens * _bins(freq)).sum(axis=1), rtol=1e-9)


def test_guess_format(samples):
    expected = {"ww3file.nc": "ww3", "era5file.nc": "era5", "swanfile.spec": "swan", "ww3station.spec": "ww3_ascii",
                "octopusfile.oct": "octopus", "ndbc/41010.data_spec": "ndbc"}
    for name, fmt in expected.items():
        assert guess_format(samples / name) == fmt


@pytest.mark.parametrize(("fmt", "text", "match"), [
    ("swan", "SWAN   1\nAFREQ\n  2\n 0.1\n abc\n", r"bad\.spec:5: expected numbers"),
    ("swan", "SWAN   1\nBOGUS\n", r"bad\.spec:2: unexpected keyword 'BOGUS'"),
    ("swan", "HELLO\n", r"bad\.spec:1: not a SWAN spectral file"),
    ("ww3_ascii", "'WAVEWATCH III SPECTRA'  2  2  1 'x'\n 0.1 0.2\n 0.0 1.0\n20200101 000000\n'p' 1 2\n",
     r"bad\.spec:5: expected a point line|bad\.spec:5: bad numbers"),
    ("octopus", "desc\nnfreqs,2\nndir,x\n", r"bad\.spec:3: expected a number \(ndir\)"),
])
def test_malformed_files_name_file_and_line(tmp_path, fmt, text, match):
    path = tmp_path / "bad.spec"
    path.write_text(text)
    with pytest.raises(seakeep_core.InputError, match=match):
        read_spectra(path, format=fmt)


def test_missing_ndbc_companions(tmp_path, samples):
    path = tmp_path / "41010.data_spec"
    path.write_text((samples / "ndbc/41010.data_spec").read_text())
    with pytest.raises(seakeep_core.InputError, match=r"need the five files; missing .*41010.swdir"):
        read_spectra(path)
