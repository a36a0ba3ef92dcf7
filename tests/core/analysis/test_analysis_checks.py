"""Physical consistency of [loading] with the database: unit slips are errors in validate and run.

Reference: the shipped monohull (examples/vessels/monohull/README.md: ∇ = 7739.7 m³, Cb 0.568, GMT 0.71 m, kxx
6.1 m). A mass in tonnes gives ∇ = 7940/1025 = 7.75 m³ (ratio 0.001); GMT = 710 m gives an undamped roll period
T = 2π √((I44 + A44)/(ρg∇ GMT)) well below 1 s; both far outside the documented bands (docs/motions.md).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import seakeep_core as sk
from seakeep_core.analysis import load_analysis
from seakeep_core.cli import main

EXAMPLE = Path(__file__).resolve().parents[3] / "examples" / "monohull" / "analysis.toml"


def _variant(tmp_path, old: str, new: str, extra: str = "") -> Path:
    text = EXAMPLE.read_text(encoding="utf-8")
    assert old in text
    text = text.replace(old, new).replace("../vessels/", str(EXAMPLE.parent.parent / "vessels") + "/") + extra
    path = tmp_path / "analysis.toml"
    path.write_text(text, encoding="utf-8")
    return path


def test_mass_in_tonnes_is_refused_by_validate(tmp_path, capsys):
    """Exit 2; the message names the key and value, the implied ∇ against the database's and how to override."""
    path = _variant(tmp_path, "mass = 7.94e6", "mass = 7940.0")
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "loading.mass = 7940.0" in err
    assert re.search(r"∇ = m/ρ = 7\.746 m³ but the hydro database displaces 7739\.\d+ m³", err), err
    assert "a mass in tonnes" in err and "checks.allow_displacement_mismatch = true" in err


def test_gmt_in_millimetres_is_refused(tmp_path, capsys):
    """GMT = 710 m: the roll period is implausible; the message names loading.gmt and the override key."""
    path = _variant(tmp_path, "gmt = 0.71 ", "gmt = 710.0 ")
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "loading.gmt = 710.0" in err and "roll natural period is 0." in err
    assert "checks.allow_implausible_periods = true" in err and "checks.roll_period_s" in err


def test_deliberate_overrides_are_accepted_and_reach_the_solver(tmp_path):
    """With the documented [checks] keys the file loads; the run's PhysicalChecks have those checks off."""
    path = _variant(tmp_path, "mass = 7.94e6", "mass = 8.5e6",
                    "\n[checks]\nallow_displacement_mismatch = true\n")
    analysis = load_analysis(path)
    assert analysis.checks.displacement_tolerance is None
    assert analysis.checks.roll_period == (3.0, 40.0)
    with pytest.raises(sk.InputError, match=r"LoadingCondition\.mass.*displacement_tolerance"):
        sk.solve_motions(analysis.hydrodb, analysis.loading, omegas=[0.5])
    path = _variant(tmp_path, "mass = 7.94e6", "mass = 8.5e6", "\n[checks]\ndisplacement_tolerance = 0.1\n")
    assert load_analysis(path).checks.displacement_tolerance == 0.1


def test_block_coefficient_band(tmp_path, capsys):
    """Cb = ∇/(Lpp B T) = 0.568 for the monohull; a band of [0.6, 0.9] refuses it and names the key."""
    path = _variant(tmp_path, "mass = 7.94e6", "mass = 7.94e6", "\n[checks]\nblock_coefficient = [0.6, 0.9]\n")
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert re.search(r"Cb = ∇/\(Lpp·B·T\) = 0\.56\d", err) and "checks.allow_implausible_block_coefficient" in err


def test_api_reports_every_failed_check_and_can_be_relaxed():
    """solve_motions names each failed check in API terms; PhysicalChecks(...) relaxes exactly that one."""
    db = sk.open_hydrodb(EXAMPLE.parent.parent / "vessels" / "monohull" / "monohull.nc")
    tonnes = sk.LoadingCondition(mass=7940.0, cog=(58.18, 0.0, 6.53), radii_of_gyration=(6.1, 30.0, 30.0),
                                 gmt=0.71, draft=6.514)
    with pytest.raises(sk.InputError) as info:
        sk.solve_motions(db, tonnes, omegas=[0.5])
    text = str(info.value)
    assert "LoadingCondition.mass" in text and "tonnes" in text and "displacement_tolerance=" in text
    ok = sk.PhysicalChecks(displacement_tolerance=None, block_coefficient=None, heave_period=None,
                           pitch_period=None, roll_period=None)
    assert sk.solve_motions(db, tonnes, omegas=[0.5], checks=ok).data.shape[0] == 1
    with pytest.raises(sk.InputError, match="low < high"):
        sk.PhysicalChecks(roll_period=(40.0, 3.0))


def test_implausible_speed_is_refused(tmp_path, capsys):
    """150 kn for the 120 m monohull: Fn = 77.2 m/s / √(9.81 · 120 m) = 2.25, above the plausible 1.0 (a unit slip
    or a hull the database does not describe); validate exits 2 naming motions.speeds_kn and the override key;
    the API refuses it too and ``froude_number=None`` accepts it deliberately."""
    path = _variant(tmp_path, "speeds_kn = [0.0, 10.0, 15.0]", "speeds_kn = [0.0, 10.0, 150.0]")
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "motions.speeds_kn = [0.0, 10.0, 150.0]" in err
    assert re.search(r"Froude number U/√\(g·Lpp\) = 2\.2\d", err) and "checks.allow_high_speed = true" in err
    path = _variant(tmp_path, "speeds_kn = [0.0, 10.0, 15.0]", "speeds_kn = [0.0, 10.0, 150.0]",
                    "\n[checks]\nallow_high_speed = true\n")
    assert load_analysis(path).checks.froude_number is None
    db = sk.open_hydrodb(EXAMPLE.parent.parent / "vessels" / "monohull" / "monohull.nc")
    lc = sk.LoadingCondition(mass=7.94e6, cog=(58.18, 0.0, 6.53), radii_of_gyration=(6.1, 30.0, 30.0), gmt=0.71,
                             draft=6.514)
    with pytest.raises(sk.InputError, match=r"Froude number.*froude_number="):
        sk.solve_motions(db, lc, omegas=[0.5], speeds=[77.2], refine=False)
    lenient = sk.PhysicalChecks(froude_number=None)
    assert sk.solve_motions(db, lc, omegas=[0.5], speeds=[77.2], refine=False, checks=lenient).data.shape[0] == 1
