"""The skp plugin's NORDFORSK 1987 packs equal the reference tables exactly.

Reference: shared/reference/data/nordforsk1987_general_operability_criteria.csv and
nordforsk1987_human_factor_criteria.csv (NORDFORSK 1987 as reproduced in lecture slides; also SKP
program manual, seed 001, Tables 4.2 and 4.5). The pack numbers (edge units) must equal the table
numbers exactly; SI values are those numbers times 9.80665 (g) or π/180 (deg), to 1e-15.
"""

from __future__ import annotations

import csv
import re

import numpy as np
import pytest
from seakeep_skp import PACK_NAMES, Slamming

import seakeep_core
from seakeep_core import InputError
from seakeep_core.criteria import load_pack

G = 9.80665
GENERAL_IDS = {("vertical_acceleration", "forward perpendicular (FP)"): "vertical_acceleration_fp",
               ("vertical_acceleration", "bridge"): "vertical_acceleration_bridge",
               ("lateral_acceleration", "bridge"): "lateral_acceleration_bridge",
               ("roll", "ship"): "roll",
               ("slamming", "forefoot (Ochi definition)"): "slamming",
               ("deck_wetness", "FP"): "deck_wetness"}
PACK_OF_COLUMN = {"merchant_ships": "skp-merchant", "naval_vessels": "skp-naval",
                  "fast_small_craft": "skp-fast-small-craft"}


def read_reference(path):
    with path.open(encoding="utf-8") as fh:
        return list(csv.DictReader(line for line in fh if not line.startswith("#")))


@pytest.fixture(scope="module")
def reference(data_dir):
    return data_dir / "reference"


def pack(name):
    return seakeep_core.plugins.get("criteria_pack", name)


def spec(pack_name, criterion_id):
    return next(s for s in pack(pack_name).specs if s["id"] == criterion_id)


def test_all_packs_registered():
    names = {e.name for e in seakeep_core.plugins.list("criteria_pack")}
    assert set(PACK_NAMES) <= names
    kinds = {e.name for e in seakeep_core.plugins.list("criterion_kind")}
    assert {"slamming", "slamming_rate"} <= kinds


def test_general_criteria_equal_the_table(reference):
    rows = read_reference(reference / "nordforsk1987_general_operability_criteria.csv")
    assert len(rows) == 6
    for row in rows:
        cid = GENERAL_IDS[(row["criterion"], row["location"])]
        for column, pack_name in PACK_OF_COLUMN.items():
            s = spec(pack_name, cid)
            assert s.get("units", "-") == row["unit"]
            cell = row[column]
            if "(" in cell:  # "0.275 (L<=100 m); 0.050 (L>=330 m)"
                pairs = re.findall(r"([\d.]+) \(L[<>]=(\d+) m\)", cell)
                assert s["allowable"]["interpolate"] == "length"
                assert s["allowable"]["y"] == [float(v) for v, _ in pairs]
                assert s["allowable"]["x"] == [float(length) for _, length in pairs]
            else:
                assert s["allowable"] == float(cell), (pack_name, cid)


def test_human_factor_packs_equal_the_table(reference):
    rows = read_reference(reference / "nordforsk1987_human_factor_criteria.csv")
    assert len(rows) == 5
    for row in rows:
        name = "skp-" + row["description"].replace(" ", "-")
        p = pack(name)
        acc_z, acc_y, roll = p.criteria
        assert spec(name, "vertical_acceleration")["allowable"] == float(row["rms_vertical_acceleration_g"])
        assert spec(name, "lateral_acceleration")["allowable"] == float(row["rms_lateral_acceleration_g"])
        assert spec(name, "roll")["allowable"] == float(row["rms_roll_deg"])
        assert acc_z.allowable == pytest.approx(float(row["rms_vertical_acceleration_g"]) * G, rel=1e-15)
        assert acc_y.allowable == pytest.approx(float(row["rms_lateral_acceleration_g"]) * G, rel=1e-15)
        assert roll.allowable == pytest.approx(np.deg2rad(float(row["rms_roll_deg"])), rel=1e-15)
        assert {c.name for c in p.criteria} == {"rms"}


@pytest.mark.parametrize(("length", "fp_g", "slam"), [
    (80.0, 0.275, 0.03), (100.0, 0.275, 0.03), (215.0, 0.1625, 0.0185), (300.0, 0.275 - 200 / 230 * 0.225, 0.01),
    (330.0, 0.05, 0.01), (400.0, 0.05, 0.01)])
def test_merchant_length_dependence_linear_by_default(length, fp_g, slam):
    """Linear in L between the tabulated lengths (the source gives no rule; criteria.md §1.1), constant outside."""
    p = seakeep_core.criteria_pack("skp-merchant", length=length, slamming_draft=5.0, freeboard=8.0)
    assert p["vertical_acceleration_fp"].allowable == pytest.approx(fp_g * G, rel=1e-12)
    assert p["slamming"].allowable == pytest.approx(slam, rel=1e-12)
    assert isinstance(p["slamming"], Slamming)
    # Ochi's critical velocity from the same length (SKP eq. 4.1)
    assert p["slamming"].velocity == pytest.approx(0.093 * np.sqrt(9.81 * length), rel=1e-12)
    assert p["deck_wetness"].level == 8.0


def test_merchant_options_are_required_and_documented():
    with pytest.raises(InputError, match="needs option\\(s\\): 'length' \\(ship length"):
        _ = pack("skp-merchant").criteria
    only_motions = pack("skp-merchant").configure(length=150.0, exclude=["slamming", "deck_wetness"])
    assert only_motions.ids == ("vertical_acceleration_fp", "vertical_acceleration_bridge",
                                "lateral_acceleration_bridge", "roll")
    geometric = pack("skp-merchant").configure(length=215.0, interpolation="geometric", exclude=["slamming",
                                                                                                "deck_wetness"])
    assert geometric["vertical_acceleration_fp"].allowable / G == pytest.approx(np.sqrt(0.275 * 0.05), rel=1e-12)


def test_user_pack_extends_a_builtin_pack(tmp_path):
    """A user pack extends skp-merchant by name, tightens one value and adds a human-factor criterion."""
    path = tmp_path / "mine.toml"
    path.write_text("""
schema_version = 1
name = "my-ferry"
version = "1"
description = "merchant criteria plus passenger comfort"
source = "project specification"
extends = "skp-merchant"

[[criterion]]
id = "roll"
allowable = 4.0

[[criterion]]
id = "passenger_vertical_acceleration"
kind = "rms"
response = "acc_z@lounge"
units = "g"
allowable = 0.05
""", encoding="utf-8")
    mine = load_pack(path).configure(length=180.0, slamming_draft=4.0, freeboard=7.5, safety_margin=0.75)
    assert mine.ids[-1] == "passenger_vertical_acceleration" and len(mine) == 7
    assert mine["roll"].allowable == pytest.approx(np.deg2rad(4.0))
    assert isinstance(mine["slamming"], Slamming)  # kind inherited from the plugin
    assert all(c.safety_margin == 0.75 for c in mine)
