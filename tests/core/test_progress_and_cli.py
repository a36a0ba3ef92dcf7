"""The CLI's progress report (rich bar on a terminal, plain lines otherwise) and grouped warnings."""

from __future__ import annotations

import io
import warnings

import pytest

from seakeep_core import SeakeepWarning, __version__
from seakeep_core._progress import ProgressReporter
from seakeep_core.cli import _report_warnings, main


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_plain_lines_off_a_terminal_about_every_ten_percent():
    """Off a terminal: a line when a step starts, then about every 10 % of it, with an estimate left."""
    stream = io.StringIO()  # not a TTY
    report = ProgressReporter(stream=stream)
    for done in range(0, 101):
        report("BEM problems", done, 100)
    lines = stream.getvalue().splitlines()
    assert 10 <= len(lines) <= 12
    assert lines[0].startswith("seakeep: BEM problems: 0/100 (0 %)")
    assert lines[-1].startswith("seakeep: BEM problems: 100/100 (100 %)")
    assert any("left" in line for line in lines[1:-1])


def test_plain_lines_report_every_new_step():
    stream = io.StringIO()
    report = ProgressReporter(stream=stream)
    for n, step in enumerate(("motions", "responses", "summary")):
        report(step, n, 3)
    report("done", 3, 3)
    assert [line.split(":")[1].strip() for line in stream.getvalue().splitlines()] == [
        "motions", "responses", "summary", "done"]


def test_rich_bar_on_a_terminal_and_silent_when_quiet():
    terminal = _Terminal()
    with ProgressReporter(stream=terminal) as report:
        report("motions", 1, 4)
        report("done", 4, 4)
    assert "4/4" in terminal.getvalue() and "seakeep:" not in terminal.getvalue()
    quiet = io.StringIO()
    with ProgressReporter(enabled=False, stream=quiet) as report:
        report("motions", 1, 2)
    assert quiet.getvalue() == ""


def test_warnings_are_grouped_once_at_the_end(capsys):
    """Each distinct warning is printed once, with its count, after the command's own output."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        for _ in range(3):
            warnings.warn("grid too coarse", SeakeepWarning, stacklevel=1)
        warnings.warn("other", SeakeepWarning, stacklevel=1)
    _report_warnings(caught)
    err = capsys.readouterr().err.splitlines()
    assert err == ["seakeep: 2 warnings:", "  - grid too coarse (x3)", "  - other"]


def test_warnings_that_differ_only_in_numbers_are_one_entry(capsys):
    """The same warning at many frequencies (one per solve of a sweep) is printed once, with the count."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        for w in (0.32, 0.34, 0.35, 0.35):
            warnings.warn(f"roll resonance at ω = {w} rad/s is under-resolved", SeakeepWarning, stacklevel=1)
        warnings.warn("other", SeakeepWarning, stacklevel=1)
    _report_warnings(caught)
    err = capsys.readouterr().err.splitlines()
    assert err == ["seakeep: 2 warnings:",
                   "  - roll resonance at ω = 0.32 rad/s is under-resolved (and 2 more like it with other values; "
                   "4 in all)", "  - other"]


def test_version_and_no_command(capsys):
    try:
        main(["--version"])
    except SystemExit as exc:
        assert exc.code == 0
    assert __version__ in capsys.readouterr().out
    assert main([]) == 2


def test_hydro_info_shows_grids_variables_and_hydrostatics(repo_root, capsys):
    """On the shipped box barge (150 × 40 × 6 m): KM_T = KB + BM = 3 + B²/(12 T) = 25.22 m and
    KM_L = 3 + L²/(12 T) = 315.5 m exactly for a box (its README); 4-digit rounding of the print."""
    assert main(["hydro", "info", str(repo_root / "examples" / "vessels" / "barge" / "barge.nc")]) == 0
    out = capsys.readouterr().out
    assert "omega: 67 values, 0.1 to 3 rad/s" in out and "heading: 25 values, 0 to 180 deg" in out
    assert "added_mass (speed, omega, influenced_dof, radiating_dof)" in out
    assert "displaced volume = 36000 m³" in out
    km_t = float(out.split("KM_T = ")[1].split()[0])
    km_l = float(out.split("KM_L = ")[1].split()[0])
    assert km_t == pytest.approx(3.0 + 40.0**2 / 72.0, abs=5e-3)
    assert km_l == pytest.approx(3.0 + 150.0**2 / 72.0, abs=5e-2)
