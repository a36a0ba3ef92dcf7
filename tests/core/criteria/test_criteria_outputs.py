"""Outputs: PNG charts (opened back and checked for size and content) and CSV / netCDF tables."""

from __future__ import annotations

import csv

import matplotlib.image as mpimg
import numpy as np
import pytest
import xarray as xr

from seakeep_core import InputError
from seakeep_core.criteria import (
    Mpe,
    Rms,
    ScatterDiagram,
    criterion_label,
    limiting_hs,
    operability,
    plot_limiting_hs,
    plot_limiting_hs_headings,
    plot_operability_per_criterion,
    plot_operability_polar,
    plot_operability_vs_heading,
    write_table,
)

G = 9.80665


@pytest.fixture(scope="module")
def results():
    t = np.array([3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 25.0, 30.0])
    heading = np.deg2rad([0.0, 45.0, 90.0, 135.0, 180.0])
    speed = np.array([0.0, 5.0])
    m0 = 0.05 * np.exp(-(((t[:, None, None] - 8) / 4) ** 2)) * (1 + np.cos(heading)[None, :, None] ** 2) \
        * (1 + 0.1 * speed)[None, None, :]
    data = np.stack([m0, 0.8 * m0, 0.8 * m0, 0.7 * m0], axis=-1)[None]
    moments = xr.DataArray(data, dims=("response", "period", "ship_heading", "speed", "order"),
                           coords={"response": ["acc"], "period": ("period", t, {"period_kind": "tp"}),
                                   "ship_heading": heading, "speed": speed, "order": [0, 1, 2, 4]})
    lim = limiting_hs([Rms(response="acc", allowable=0.05 * G, id="rms"),
                       Mpe(response="acc", allowable=0.2 * G, id="mpe")], moments)
    sd = ScatterDiagram.builtin("iacs-rec34-north-atlantic")
    return lim, sd, operability(lim, sd, period_ratio=0.71, heading_weights=[0.2] * 5, speed_weights=[0.5, 0.5])


def check_png(path):
    """A report figure: 600–1400 px wide, 300–1000 px high (5.5–12 × 2.7–9 inches at 110 dpi), with content."""
    image = mpimg.imread(path)
    assert 600 <= image.shape[1] <= 1400 and 300 <= image.shape[0] <= 1000, image.shape
    rgb = image[..., :3]
    assert rgb.std() > 0.05  # not a blank canvas
    assert np.mean(rgb.sum(axis=-1) < 2.9) > 0.01  # at least 1 % of the pixels are not white


def test_limiting_hs_chart(tmp_path, results):
    lim, sd, _ = results
    path = plot_limiting_hs(lim, tmp_path / "limiting.png", scatter=sd, period_ratio=0.71, ship_heading=np.pi)
    check_png(path)
    check_png(plot_limiting_hs(lim, tmp_path / "plain.png", speed=5.0))
    with pytest.raises(InputError, match="give period_ratio"):
        plot_limiting_hs(lim, tmp_path / "x.png", scatter=sd)
    check_png(plot_limiting_hs_headings(lim, tmp_path / "headings.png", scatter=sd, period_ratio=0.71))


def test_readable_criterion_names():
    """Ids become words (FP/AP/RMS upper case); a caller's mapping wins."""
    assert criterion_label("vertical_acceleration_fp") == "vertical acceleration FP"
    assert criterion_label("all") == "all criteria"
    assert criterion_label("rms", {"rms": "RMS acceleration ≤ 0.05 g"}) == "RMS acceleration ≤ 0.05 g"


def test_operability_charts(tmp_path, results):
    _, _, op = results
    check_png(plot_operability_polar(op, tmp_path / "polar.png"))
    check_png(plot_operability_vs_heading(op, tmp_path / "heading.png"))
    check_png(plot_operability_per_criterion(op, tmp_path / "criteria.png"))
    check_png(plot_operability_per_criterion(op, tmp_path / "one.png", variable="operability", ship_heading=np.pi))


def test_csv_and_netcdf_tables(tmp_path, results):
    lim, _, op = results
    path = write_table(lim, tmp_path / "limiting.csv", variables=["limiting_hs", "governing"])
    with path.open() as fh:
        rows = list(csv.reader(fh))
    kind = lim.attrs["period_kind"]
    assert rows[0] == [f"{kind}_s", "ship_heading_deg", "speed_kn", "limiting_hs_m", "governing"]
    assert len(rows) == 1 + lim["limiting_hs"].size
    first = lim["limiting_hs"].isel(period=0, ship_heading=0, speed=0)
    assert float(rows[1][3]) == pytest.approx(float(first), rel=1e-9)
    assert float(rows[1][1]) == pytest.approx(np.rad2deg(float(lim["ship_heading"][0])), rel=1e-9)
    assert rows[1][4] == str(lim["governing"].values[0, 0, 0])
    nc = write_table(op, tmp_path / "operability.nc")
    with xr.open_dataset(nc) as back:
        np.testing.assert_allclose(back["operability"], op["operability"])
        assert list(back["criterion"].values) == list(op["criterion"].values)
    with pytest.raises(InputError, match=r"must end in \.csv or \.nc"):
        write_table(op, tmp_path / "x.txt")
    with pytest.raises(InputError, match="no variable"):
        write_table(op, tmp_path / "x.csv", variables=["nope"])
