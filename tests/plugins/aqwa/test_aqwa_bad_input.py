"""Truncated and corrupt ``.AH1`` files → HydroDBError naming the file, line and block.

The property test applies random corruptions (truncation, changed characters, dropped, duplicated
or garbage lines) to the real WEC-Sim sphere file and asserts that only SeakeepError subclasses
come out of reading and validating.
"""

from __future__ import annotations

import pytest
import seakeep_aqwa
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from seakeep_core import HydroDBError, SeakeepError


@pytest.fixture(scope="module")
def sphere_lines(data_dir):
    return (data_dir / "hydro" / "real" / "wecsim" / "aqwa" / "sphere" / "sphere.AH1").read_text().splitlines()


def line_of(lines, keyword, offset=0):
    return lines.index(keyword) + offset


def open_lines(tmp_path, lines):
    path = tmp_path / "bad.AH1"
    path.write_text("\n".join(lines) + "\n")
    return seakeep_aqwa.AqwaEngine().open(path)


def test_truncated_matrix(tmp_path, sphere_lines):
    k = line_of(sphere_lines, "DAMPING", 4)
    with pytest.raises(HydroDBError, match=rf"bad\.AH1, line {k - 2}: DAMPING \(1, 1, 1\): matrix has 18 of 36"):
        open_lines(tmp_path, sphere_lines[:k])


def test_wrong_field_count(tmp_path, sphere_lines):
    lines = list(sphere_lines)
    k = line_of(lines, "ADDEDMASS", 3)
    lines[k] = lines[k].rsplit(None, 1)[0]
    with pytest.raises(HydroDBError, match=rf"line {k + 1}: ADDEDMASS: expected 3 indices \+ 6 numbers.*got 5"):
        open_lines(tmp_path, lines)


def test_text_and_nan(tmp_path, sphere_lines):
    lines = list(sphere_lines)
    k = line_of(lines, "MASS", 2)
    lines[k] = lines[k].replace("0.0000E+00", "zero", 1)
    with pytest.raises(HydroDBError, match=rf"line {k + 1}: 'zero' is not a number"):
        open_lines(tmp_path, lines)
    lines[k] = sphere_lines[k].replace("0.0000E+00", "nan", 1)
    with pytest.raises(HydroDBError, match=rf"line {k + 1}: 'nan' is not a number"):
        open_lines(tmp_path, lines)


def test_missing_frequency_and_heading(tmp_path, sphere_lines):
    lines = list(sphere_lines)
    k = line_of(lines, "FORCERAO", 1)
    del lines[k:k + 2]  # body 1, heading 1, frequency 1
    with pytest.raises(HydroDBError, match=r"FORCERAO is missing for body 1, heading -180 deg, frequency 0\.02"):
        open_lines(tmp_path, lines)
    lines = list(sphere_lines)
    k = line_of(lines, "DAMPING", 1)
    del lines[k:k + 6]
    with pytest.raises(HydroDBError, match=r"DAMPING is missing for body 1 at frequency 1 \(omega 0\.02"):
        open_lines(tmp_path, lines)


def test_header_counts(tmp_path, sphere_lines):
    lines = list(sphere_lines)
    k = next(i for i, line in enumerate(lines) if line.startswith("  1  3  50"))
    lines[k] = lines[k].replace("  1  3  50", "  1  4  50", 1)
    with pytest.raises(HydroDBError, match=rf"line {k + 1}: header announces 4 headings and 50 frequencies "
                                           r"\(54 numbers\) but 53 follow"):
        open_lines(tmp_path, lines)


def test_inconsistent_duplicate_heading(tmp_path, sphere_lines):
    """−180° and 180° are one heading; different data under them is an error."""
    lines = list(sphere_lines)
    k = next(i for i, line in enumerate(lines) if line.startswith("  1  3   1 "))  # heading 180, frequency 1
    lines[k] = lines[k].replace("3.5642E+03", "4.5642E+03")
    with pytest.raises(HydroDBError, match="coincides with it after wrapping"):
        open_lines(tmp_path, lines)


def test_missing_blocks_and_bodies(tmp_path, sphere_lines):
    k = line_of(sphere_lines, "GENERAL")
    with pytest.raises(HydroDBError, match="no GENERAL block"):
        open_lines(tmp_path, sphere_lines[:k] + sphere_lines[k + 2:])
    with pytest.raises(HydroDBError, match="no 'NB NH NF"):
        open_lines(tmp_path, [line for line in sphere_lines if line.startswith("*")])
    open_lines(tmp_path, sphere_lines)
    with pytest.raises(HydroDBError, match=r"body must be 1…1, got 2"):
        seakeep_aqwa.AqwaEngine().open(tmp_path / "bad.AH1", body=2)
    with pytest.raises(HydroDBError, match="cannot read the file"):
        seakeep_aqwa.AqwaEngine().open(tmp_path / "absent.AH1")


CORRUPTIONS = st.sampled_from(["truncate", "replace", "drop", "duplicate", "garbage"])


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_random_corruptions(tmp_path, sphere_lines, data):
    lines = list(sphere_lines)
    for _ in range(data.draw(st.integers(1, 3))):
        kind = data.draw(CORRUPTIONS)
        k = data.draw(st.integers(0, len(lines) - 1))
        if kind == "truncate":
            lines = [*lines[:k], lines[k][:data.draw(st.integers(0, len(lines[k])))]]
        elif kind == "replace" and lines[k]:
            pos = data.draw(st.integers(0, len(lines[k]) - 1))
            lines[k] = lines[k][:pos] + data.draw(st.sampled_from(list("0123456789.-+E AXn*\t"))) + lines[k][pos + 1:]
        elif kind == "drop" and len(lines) > 1:
            del lines[k]
        elif kind == "duplicate":
            lines.insert(k, lines[k])
        else:
            lines.insert(k, data.draw(st.text(alphabet=st.characters(codec="latin-1", exclude_characters="\r\n"),
                                              max_size=40)))
    path = tmp_path / "corrupt.AH1"
    path.write_text("\n".join(lines), encoding="latin-1")
    try:
        seakeep_aqwa.AqwaEngine().open(path).validate()
    except SeakeepError:
        pass
