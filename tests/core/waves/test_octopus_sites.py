"""Octopus files with several sites, and corrupt Octopus files.

Source: wavespectra's documentation sample ``octopusfile_docs.oct`` (two sites, nine records each;
``tests/data/waves/spectra``). m0 of every record is recomputed here with plain string splitting
as Σ of the direction × frequency table (values are m² per bin) and compared with the SeaState
the reader builds (rtol 1e-9: same numbers, only round-off differs); positions are the headers'.
"""

from __future__ import annotations

import numpy as np
import pytest

from seakeep_core import InputError, SeaState
from seakeep_core.waves import read_spectra


@pytest.fixture(scope="module")
def sample(data_dir):
    return data_dir / "waves" / "spectra" / "octopusfile_docs.oct"


def _plain_m0(lines: list[str], nf: int) -> list[float]:
    m0, table = [], None
    for line in lines:
        if line.startswith("freq"):
            table = []
        elif line.startswith("fSpec"):
            m0.append(sum(table))
            table = None
        elif table is not None:
            table.append(sum(float(v) for v in line.split(",")[1:nf + 1]))
    return m0


def test_every_site_is_read(sample):
    """Both sites, on a site dimension (time, site); m0 per record from the file's own table."""
    lines = sample.read_text().splitlines()
    ds = read_spectra(sample)
    assert ds.efth.dims == ("time", "site", "freq", "dir")
    assert ds.sizes["time"] == 9 and ds.sizes["site"] == 2
    np.testing.assert_allclose(ds.latitude.values, [19.950001, 19.799999])
    np.testing.assert_allclose(ds.longitude.values, [92.099998, 92.0])
    np.testing.assert_allclose(ds.depth.values, [106.59, 818.66])
    assert ds.depth.attrs["units"] == "m" and ds.hsig.attrs["units"] == "m"
    m0 = np.array(_plain_m0(lines, 25)).reshape(2, 9).T  # file order: site-major
    ss = SeaState.from_wavespectra(ds)
    np.testing.assert_allclose(ss.m0, m0.ravel(), rtol=1e-9)
    assert ss.labels[1].startswith("time=2014-12-01T00:00:00, site=1")


def test_single_site_keeps_the_time_layout(sample, tmp_path):
    """The first site alone reads as (time, freq, dir), equal to site 0 of the two-site file."""
    lines = sample.read_text().splitlines()
    second = next(i for i in range(1, len(lines)) if lines[i].startswith("Forecast"))
    one = tmp_path / "one.oct"
    one.write_text("\n".join(lines[:second]) + "\n")
    ds = read_spectra(one)
    assert ds.efth.dims == ("time", "freq", "dir")
    np.testing.assert_array_equal(ds.efth.values, read_spectra(sample).efth.isel(site=0).values)
    assert ds.attrs["latitude"] == pytest.approx(19.950001)


def test_sites_with_other_frequencies_are_refused(sample, tmp_path):
    text = sample.read_text().splitlines()
    second = next(i for i in range(1, len(text)) if text[i].startswith("Forecast"))
    for k in range(second, len(text)):
        if text[k].startswith("freq"):
            text[k] = text[k].replace("0.0411800", "0.0400000", 1)
    bad = tmp_path / "bad.oct"
    bad.write_text("\n".join(text) + "\n")
    with pytest.raises(InputError, match=rf"bad\.oct:{second + 1}: the site starting on line {second + 1} has "
                                         "other frequencies"):
        read_spectra(bad)


@pytest.mark.parametrize(("old", "new", "message"), [
    ("nfreqs,25", "nfreqs,1e308", "nfreqs must be an integer"),
    ("nrecs,9", "nrecs,inf", "nrecs must be finite"),
    ("Depth,106.59", "Depth,-5", "site position out of range"),
    ("0.7552", "nan", "HSig must be finite"),
    ("0,0.0000000,0.0000000", "0,-1.0,0.0000000", "variance per bin must lie within"),
    ("0,0.0000000,0.0000000", "0,1e308,0.0000000", "variance per bin must lie within"),
])
def test_hostile_values_are_refused(sample, tmp_path, old, new, message):
    bad = tmp_path / "bad.oct"
    bad.write_text(sample.read_text().replace(old, new, 1))
    with pytest.raises(InputError, match=message):
        read_spectra(bad)
