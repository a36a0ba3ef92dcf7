"""Criteria packs as TOML data: units to SI on load, options, extends/override, clear errors.

Unit factors: g = 9.80665 m/s² (standard gravity, seakeep_core.conventions), 1° = π/180 rad,
1/h = 1/3600 s⁻¹ — exact (1e-15 relative).
"""

from __future__ import annotations

import textwrap

import numpy as np
import pytest

from seakeep_core import InputError
from seakeep_core.criteria import CriteriaPack, Mpe, Probability, Rms, load_pack

HEAD = """
schema_version = 1
name = "test-pack"
version = "1"
description = "a pack for tests"
vessel_types = ["test"]
source = "written for the test"
"""


def write(tmp_path, body: str, name: str = "pack.toml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(body), encoding="utf-8")
    return path


def test_units_converted_to_si_on_load(tmp_path):
    path = write(tmp_path, HEAD + """
        [[criterion]]
        id = "acc"
        kind = "rms"
        response = "acc_z@bridge"
        units = "g"
        allowable = 0.15

        [[criterion]]
        id = "roll"
        kind = "mpe"
        response = "roll"
        units = "deg"
        allowable = 6.0
        duration = 3.0
        duration_units = "h"

        [[criterion]]
        id = "wet"
        kind = "event_rate"
        response = "rel@fp"
        units = "1/h"
        allowable = 20.0
        level = 5.5
        level_units = "m"
        """)
    pack = load_pack(path)
    acc, roll, wet = pack.criteria
    assert isinstance(acc, Rms) and acc.allowable == pytest.approx(0.15 * 9.80665, rel=1e-15)
    assert acc.response_units == "m/s2" and acc.units == "g"
    assert isinstance(roll, Mpe) and roll.allowable == pytest.approx(np.deg2rad(6.0), rel=1e-15)
    assert roll.duration == pytest.approx(10800.0) and roll.response_units == "rad"
    assert wet.allowable == pytest.approx(20.0 / 3600.0, rel=1e-15) and wet.level == 5.5
    assert wet.response_units == "m"
    assert pack.name == "test-pack" and pack.ids == ("acc", "roll", "wet")
    assert "| acc | rms | acc_z@bridge | 0.15 | g |" in pack.describe()


def test_options_interpolation_choice_and_missing(tmp_path):
    path = write(tmp_path, HEAD + """
        [options.length]
        description = "ship length [m]"

        [[criterion]]
        id = "acc"
        kind = "rms"
        response = "acc"
        units = "g"
        allowable = { interpolate = "length", x = [100.0, 300.0], y = [0.2, 0.05] }

        [[criterion]]
        id = "roll"
        kind = "rms"
        response = "roll"
        units = "deg"
        allowable = { choose = "case", values = { small = 6.0, large = 4.0 } }

        [[criterion]]
        id = "wet"
        kind = "probability"
        response = "rel"
        allowable = 0.05
        level = { option = "freeboard" }
        level_units = "m"
        """)
    pack = load_pack(path)
    missing = r"needs option\(s\): 'length' \(ship length \[m\]\) for 'acc'.*'case'.*'roll'"
    with pytest.raises(InputError, match=missing):
        _ = pack.criteria
    cfg = pack.configure(length=200.0, case="large", freeboard=7.0)
    acc, roll, wet = cfg.criteria
    # linear in L: 0.2 + (200-100)/(300-100) (0.05-0.2) = 0.125 g (hand calculation)
    assert acc.allowable == pytest.approx(0.125 * 9.80665, rel=1e-14)
    assert roll.allowable == pytest.approx(np.deg2rad(4.0))
    assert isinstance(wet, Probability) and wet.level == 7.0  # option values are SI
    # outside the table the end values hold
    assert cfg.configure(length=50.0)["acc"].allowable == pytest.approx(0.2 * 9.80665)
    assert cfg.configure(length=400.0)["acc"].allowable == pytest.approx(0.05 * 9.80665)
    # geometric rule: exp of the linear interpolation of ln y
    geo = cfg.configure(interpolation="geometric")["acc"].allowable / 9.80665
    assert geo == pytest.approx(np.sqrt(0.2 * 0.05), rel=1e-12)
    # a callable rule
    step = cfg.configure(interpolation=lambda x, xp, fp: fp[0])["acc"].allowable / 9.80665
    assert step == pytest.approx(0.2)
    # exclusion, renaming and safety margins
    only = cfg.configure(exclude=["wet"], responses={"acc": "acc_z@fp"}, safety_margin={"acc": 0.75})
    assert only.ids == ("acc", "roll")
    assert only["acc"].response == "acc_z@fp" and only["acc"].safety_margin == 0.75
    assert only["roll"].safety_margin == 1.0
    with pytest.raises(InputError, match="expected one of \\['large', 'small'\\]"):
        pack.configure(case="medium")
    with pytest.raises(InputError, match=r"unknown option 'lenght'.*did you mean 'length'"):
        pack.configure(lenght=100.0)
    with pytest.raises(InputError, match="no response 'accel'"):
        pack.configure(responses={"accel": "x"})


def test_extends_overrides_and_removes(tmp_path):
    write(tmp_path, HEAD + """
        [[criterion]]
        id = "acc"
        kind = "rms"
        response = "acc"
        units = "g"
        allowable = 0.15

        [[criterion]]
        id = "roll"
        kind = "rms"
        response = "roll"
        units = "deg"
        allowable = 6.0
        """, "base.toml")
    path = write(tmp_path, """
        schema_version = 1
        name = "my-pack"
        version = "2"
        description = "user pack"
        source = "user"
        extends = "base.toml"

        [[criterion]]
        id = "acc"
        allowable = 0.10

        [[criterion]]
        id = "roll"
        remove = true

        [[criterion]]
        id = "pitch"
        kind = "significant"
        response = "pitch"
        units = "deg"
        allowable = 3.0
        """)
    pack = load_pack(path)
    assert pack.ids == ("acc", "pitch") and pack.vessel_types == ("test",)
    assert pack["acc"].allowable == pytest.approx(0.10 * 9.80665)
    assert pack["acc"].response == "acc"


def test_mapping_source_and_pack_passthrough():
    data = {"schema_version": 1, "name": "m", "version": "1", "description": "d", "vessel_types": [],
            "source": "s", "criterion": [{"id": "a", "kind": "rms", "response": "r", "units": "m", "allowable": 1.0}]}
    pack = load_pack(data)
    assert isinstance(pack, CriteriaPack) and load_pack(pack) is pack
    assert pack.criteria[0].allowable == 1.0


@pytest.mark.parametrize(("body", "message"), [
    ('[[criterion]]\nid = "a"\nkind = "rms"\nresponse = "r"\nunits = "g"\nallowable = 0.1\nalowable = 2',
     "unknown key 'alowable'.*did you mean 'allowable'"),
    ('[[criterion]]\nid = "a"\nkind = "rms"\nresponse = "r"\nunits = "gee"\nallowable = 0.1',
     "criterion 'a'.units: unknown units 'gee'"),
    ('[[criterion]]\nid = "a"\nkind = "rmss"\nresponse = "r"\nunits = "g"\nallowable = 0.1',
     "criterion 'a'.kind: no criterion_kind named 'rmss'"),
    ('[[criterion]]\nid = "a"\nkind = "rms"\nresponse = "r"\nallowable = 0.1',
     "criterion 'a': key 'units' is required"),
    ('[[criterion]]\nid = "a"\nkind = "rms"\nresponse = "r"\nunits = "1/h"\nallowable = 0.1',
     "criterion 'a'.units: kind 'rms' needs an allowable in units of the response's units, got a rate"),
    ('[[criterion]]\nid = "a"\nkind = "probability"\nresponse = "r"\nallowable = 0.1\nlevel = 2.0\nlevel_units = "s"',
     "level_units.*is a time.*the response"),
    ('[[criterion]]\nid = "a"\nkind = "mpe"\nresponse = "r"\nunits = "m"\nallowable = 1.0\nduration = 3\n'
     'duration_units = "m"', "duration_units: 'm' is a length; 'duration' needs a time"),
    ('[[criterion]]\nid = "a"\nkind = "rms"\nresponse = "r"\nunits = "m"\nallowable = { interpolate = "length", '
     'x = [300.0, 100.0], y = [1.0, 2.0] }', "allowable.x must be strictly increasing"),
    ('[[criterion]]\nid = "a"\nkind = "rms"\nresponse = "r"\nunits = "m"\nallowable = 1.0\n'
     '[[criterion]]\nid = "a"\nkind = "rms"\nresponse = "r"\nunits = "m"\nallowable = 1.0',
     "two \\[\\[criterion\\]\\] tables have id 'a'"),
])
def test_malformed_packs_name_the_key(tmp_path, body, message):
    with pytest.raises(InputError, match=message):
        load_pack(write(tmp_path, HEAD + body))


def test_top_level_errors(tmp_path):
    with pytest.raises(InputError, match="invalid TOML"):
        load_pack(write(tmp_path, "schema_version = \n"))
    with pytest.raises(InputError, match="schema_version must be 1, got 2"):
        load_pack(write(tmp_path, HEAD.replace("schema_version = 1", "schema_version = 2")))
    with pytest.raises(InputError, match="name 'Bad Name' must match"):
        load_pack(write(tmp_path, HEAD.replace('"test-pack"', '"Bad Name"')))
    with pytest.raises(InputError, match=r"unknown top-level key 'criteria'.*did you mean 'criterion'"):
        load_pack(write(tmp_path, HEAD + "criteria = 1\n"))
    with pytest.raises(InputError, match="at least one \\[\\[criterion\\]\\]"):
        load_pack(write(tmp_path, HEAD))
    with pytest.raises(InputError, match="cannot read criteria pack"):
        load_pack(tmp_path / "missing.toml")


def test_plugin_pack_with_a_foreign_kind_fails_clearly(tmp_path):
    """A plugin's pack naming a non-core kind without passing it to load_pack(kinds=...) would need the
    registry while it is being built: a PluginError says so instead of recursing."""
    import seakeep_core
    from seakeep_core import PluginError
    from seakeep_core.registry import set_default_registry

    path = write(tmp_path, HEAD + """
        [[criterion]]
        id = "s"
        kind = "third_party_kind"
        response = "r"
        units = "m"
        allowable = 1.0
        """)

    class Plugin:
        @seakeep_core.hookimpl
        def seakeep_criteria_packs(self):
            return [seakeep_core.load_pack(path)]

    registry = seakeep_core.Registry(autoload=False, plugins=[Plugin()])
    old = set_default_registry(registry)
    try:
        with pytest.raises(PluginError, match="needed while the plugin registry is being built"):
            registry.get("criteria_pack", "test-pack")
    finally:
        set_default_registry(old)
