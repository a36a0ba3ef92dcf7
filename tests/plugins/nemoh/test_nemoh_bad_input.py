"""Corrupt Nemoh cases → a HydroDBError naming the file, the line and what was expected.

Cases are copies of WEC-Sim's NEMOH v3.0.2 sphere (cut to 20 frequencies) and of Capytaine's
Nemoh-like box-barge export, damaged on purpose; the property test feeds random damage and accepts
only seakeep's own errors (SeakeepError subclasses).
"""

from __future__ import annotations

import shutil
import tempfile
import warnings
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from seakeep_nemoh import NemohEngine

from seakeep_core import HydroDBError, SeakeepError

LENIENT = {"rho": 1025.0, "g": 9.81, "water_depth": np.inf, "reference_point": (0.0, 0.0, 0.0)}


def edit(path: Path, line: int, new: str | None) -> None:
    """Replace (``None``: delete) 1-based ``line`` of ``path``."""
    lines = path.read_text().splitlines()
    if new is None:
        del lines[line - 1]
    else:
        lines[line - 1] = new
    path.write_text("\n".join(lines) + "\n")


def test_truncated_zone(small_sphere):
    path = small_sphere / "Results/RadiationCoefficients.tec"
    lines = path.read_text().splitlines()
    path.write_text("\n".join(lines[:-3]) + "\n")
    zone_line = max(n for n, ln in enumerate(lines, 1) if ln.startswith("Zone"))
    with pytest.raises(HydroDBError, match=rf"RadiationCoefficients\.tec, line {zone_line}: zone 'Motion of body +"
                                           r"1 in DoF +6' has 17 rows, expected 20; is the file truncated\?"):
        NemohEngine().open(small_sphere)


def test_wrong_column_count_and_nan(small_sphere):
    path = small_sphere / "Results/ExcitationForce.tec"
    row = path.read_text().splitlines()[9].split()
    edit(path, 10, "  " + " ".join(row[:-1]))
    with pytest.raises(HydroDBError, match=r"ExcitationForce\.tec, line 10: 12 columns, expected 13"):
        NemohEngine().open(small_sphere)
    edit(path, 10, "  " + " ".join([*row[:-1], "NaN"]))
    with pytest.raises(HydroDBError, match=r"ExcitationForce\.tec, line 10: non-finite value"):
        NemohEngine().open(small_sphere)


def test_unknown_frequency_unit(small_sphere):
    edit(small_sphere / "Results/RadiationCoefficients.tec", 1, 'VARIABLES="w (rpm)"')
    with pytest.raises(HydroDBError, match=r"RadiationCoefficients\.tec, line 1: unknown frequency unit in "
                                           r"'w \(rpm\)'"):
        NemohEngine().open(small_sphere)


def test_truncated_nemoh_cal(small_sphere):
    cal = small_sphere / "Nemoh.cal"
    cal.write_text("\n".join(cal.read_text().splitlines()[:20]) + "\n")
    with pytest.raises(HydroDBError, match=r"Nemoh\.cal: unexpected end of file; expected a force line of body 1"):
        NemohEngine().open(small_sphere)


def test_generalised_mode_refused(small_sphere):
    edit(small_sphere / "Nemoh.cal", 13, "1 0.7 0.7 0. 0. 0. 0.\t! oblique")
    with pytest.raises(HydroDBError, match=r"Nemoh\.cal, line 13: a DOF line of body 1 1 0\.7 0\.7 .* generalised"):
        NemohEngine().open(small_sphere)


def test_declared_counts_must_match(small_sphere):
    cal = small_sphere / "Nemoh.cal"
    cal.write_text(cal.read_text().replace("1   20\t0.02\t0.4", "1   21\t0.02\t0.42"))
    with pytest.raises(HydroDBError, match=r"hold 20 frequencies × 1 headings; Nemoh\.cal declares 21 × 1"):
        NemohEngine().open(small_sphere)


def test_missing_zone(small_sphere):
    path = small_sphere / "Results/RadiationCoefficients.tec"
    lines = path.read_text().splitlines()
    start = next(n for n, ln in enumerate(lines) if "DoF   6" in ln)
    path.write_text("\n".join(lines[:start]) + "\n")
    with pytest.raises(HydroDBError, match=r"radiation zones .* do not match the DOFs declared in Nemoh\.cal"):
        NemohEngine().open(small_sphere)


def test_bad_stiffness_files(small_sphere):
    kh = small_sphere / "Mechanics/Kh.dat"
    edit(kh, 3, "  0.0  0.0  0.7699646E+06  0.0  0.0")
    with pytest.raises(HydroDBError, match=r"Kh\.dat, line 3: 5 numbers in a file of 6 rows"):
        NemohEngine().open(small_sphere)
    kh.unlink()
    (small_sphere / "Mesh/KH.dat").unlink()
    with pytest.raises(HydroDBError, match="no hydrostatic stiffness file"):
        NemohEngine().open(small_sphere)


def test_bad_hydrostatics_dat(small_sphere):
    edit(small_sphere / "Mesh/Hydrostatics.dat", 4, " Displacment ~ 261")
    with pytest.raises(HydroDBError, match=r"Hydrostatics\.dat, line 4: unexpected ' ?Displacment ~ 261'"):
        NemohEngine().open(small_sphere)


def test_lenient_unknown_dof_name(tmp_path, data_dir):
    root = Path(shutil.copytree(data_dir / "hydro/generated/box_barge/nemoh_like", tmp_path / "x"))
    path = root / "RadiationCoefficients.tec"
    path.write_text(path.read_text().replace("Surge\n", "Surg\n"))
    with pytest.raises(HydroDBError, match=r"the radiating DOFs are \['surg', 'sway', .*expected the six"):
        NemohEngine().open(root, **LENIENT)


def test_force_parts_must_match(small_sphere):
    path = small_sphere / "Results/FKForce.tec"
    path.write_text(path.read_text().replace("beta =   0.000", "beta =  90.000"))
    with pytest.raises(HydroDBError, match=r"FKForce\.tec: wave directions \[90\.0\] deg differ"):
        NemohEngine().open(small_sphere)


def test_missing_results(tmp_path):
    (tmp_path / "Nemoh.cal").write_text("1000\n")
    with pytest.raises(HydroDBError, match=r"no Results/RadiationCoefficients\.tec"):
        NemohEngine().open(tmp_path)


# -- random corruption ------------------------------------------------------------------------------
TOKENS = ("", "nan", "inf", "-1", "0", "3", "7", "1.5", "x", "1e400", "Zone", '"', "...", "angle=", "--")
STRICT_FILES = ("Nemoh.cal", "Results/RadiationCoefficients.tec", "Results/ExcitationForce.tec",
                "Results/FKForce.tec", "Results/DiffractionForce.tec", "Mechanics/Kh.dat", "Mesh/Hydrostatics.dat")
LENIENT_FILES = ("RadiationCoefficients.tec", "ExcitationForce.tec", "KH.dat", "Hydrostatics.dat")


def damage(text: str, edits) -> str:
    for kind, where, token in edits:
        lines = text.splitlines()
        if not lines:
            return text
        n = min(int(where * len(lines)), len(lines) - 1)
        if kind == "delete":
            del lines[n]
        elif kind == "duplicate":
            lines.insert(n, lines[n])
        elif kind == "replace":
            words = lines[n].split() or [""]
            words[int(where * 97) % len(words)] = token
            lines[n] = " ".join(words)
        else:
            return text[: int(where * len(text))]
        text = "\n".join(lines) + "\n"
    return text


@pytest.fixture(scope="module")
def lenient_template(data_dir) -> Path:
    return data_dir / "hydro/generated/box_barge/nemoh_like"


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(strict=st.booleans(), pick=st.integers(0, 6),
       edits=st.lists(st.tuples(st.sampled_from(("delete", "replace", "truncate", "duplicate")), st.floats(0, 1),
                                st.sampled_from(TOKENS)), min_size=1, max_size=4))
def test_random_corruption_raises_only_seakeep_errors(small_sphere_template, lenient_template, strict, pick,
                                                      edits):
    """Random deletions, duplications, token replacements and truncations of any file of a strict or a
    lenient case: a valid database or a SeakeepError — never a raw numpy/IndexError/ValueError."""
    files = STRICT_FILES if strict else LENIENT_FILES
    with tempfile.TemporaryDirectory() as folder:
        root = Path(shutil.copytree(small_sphere_template if strict else lenient_template, Path(folder) / "c"))
        target = root / files[pick % len(files)]
        target.write_text(damage(target.read_text(), edits))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                NemohEngine().open(root, **({} if strict else LENIENT)).validate()
            except SeakeepError:
                pass
