"""polar_svg: one well-formed <svg> whose cells carry the polar's numbers (read back from the DOM)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

from seakeep_core import InputError
from seakeep_core.decision import ImoGuidance, polar, polar_svg
from seakeep_core.decision._svg import heading_edges, sector_path, speed_edges

SPEED = np.array([0.0, 2.5, 5.0])
NS = {"s": "http://www.w3.org/2000/svg"}


@pytest.fixture(scope="module")
def ds(transfers, criteria, sea_swell):
    return polar(transfers, criteria, sea_swell, speeds=SPEED, reference="north", course=np.deg2rad(300.0),
                 present_speed=2.5, imo=ImoGuidance(ship_length=60.0, roll_period=12.0))


def test_cells_carry_the_polar_values(ds):
    """One <path class="cell"> per (heading, speed) with the Dataset's numbers (4–6 significant digits)."""
    root = ET.fromstring(polar_svg(ds))
    cells = root.findall(".//s:path[@class='cell']", NS)
    assert len(cells) == ds.sizes["ship_heading"] * ds.sizes["speed"]
    by_key = {(round(float(c.get("data-heading_deg")), 3), round(float(c.get("data-speed_kn")), 3)): c for c in cells}
    for i, j in [(0, 0), (13, 1), (60, 2)]:
        cell = by_key[(round(float(ds["heading_deg"][i]), 3), round(float(ds["speed_kn"][j]), 3))]
        assert float(cell.get("data-utilisation")) == pytest.approx(float(ds["utilisation"][i, j]), rel=1e-3)
        assert cell.get("data-governing") == str(ds["governing"].values[i, j])
        assert int(cell.get("data-status")) == int(ds["status"][i, j])
        k = list(ds["criterion"].values).index(cell.get("data-governing"))
        value = float(ds["statistic"][k, i, j]) * float(ds["report_scale"][k])
        assert float(cell.get("data-value")) == pytest.approx(value, rel=1e-3)
        assert float(cell.get("data-allowable")) == pytest.approx(float(ds["effective_allowable"][k]), rel=1e-3)
        assert cell.get("fill") == {0: "#2ca02c", 1: "#f5a623", 2: "#d62728"}[int(ds["status"][i, j])]


def test_zones_marker_and_no_external_references(ds):
    """IMO zones as toggleable groups, the present state as a marker, and nothing fetched from elsewhere."""
    text = polar_svg(ds)
    root = ET.fromstring(text)
    zones = {g.get("data-zone"): g for g in root.findall(".//s:g[@class='imo-zone']", NS)}
    assert set(zones) == {"surf_riding", "high_wave_attack", "synchronous_roll", "parametric_roll"}
    assert len(zones["parametric_roll"].findall("s:path", NS)) == int(ds["imo_parametric_roll"].sum())
    marker = root.find(".//s:g[@class='marker']", NS)
    assert float(marker.get("data-heading_deg")) == pytest.approx(300.0)
    assert "http" not in text.replace('xmlns="http://www.w3.org/2000/svg"', "")
    assert "imo-zone" not in polar_svg(ds, show_imo=False)


def test_geometry():
    """Sectors half-way between headings (periodic) and rings half-way between speeds; a wedge at the centre."""
    start, end = heading_edges(np.array([0.0, 90.0, 180.0, 270.0]))
    np.testing.assert_allclose(start, [-45.0, 45.0, 135.0, 225.0])
    np.testing.assert_allclose(end, [45.0, 135.0, 225.0, 315.0])
    np.testing.assert_allclose(speed_edges(np.array([0.0, 2.0, 4.0])), [0.0, 1.0, 3.0, 5.0])
    assert sector_path(100.0, 0.0, 50.0, -10.0, 10.0).endswith("L100.00,100.00Z")
    assert sector_path(100.0, 10.0, 50.0, -10.0, 10.0).count("A") == 2


def test_refuses_what_is_not_a_polar():
    """A Dataset without the polar's variables: a clear error naming the missing one."""
    import xarray as xr

    with pytest.raises(InputError, match="utilisation"):
        polar_svg(xr.Dataset())
