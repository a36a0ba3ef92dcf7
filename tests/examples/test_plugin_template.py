"""The third-party plugin template ``examples/plugin_template``: installed with pip, listed by ``seakeep plugins``,
used from an analysis TOML (``seakeep run``) and from Python through an in-memory entry point.

The template is copied to a temporary folder before ``pip install`` so that the build (``build/``,
``*.egg-info``) never touches the source tree; ``--no-index --no-build-isolation`` keeps it offline.
"""

from __future__ import annotations

import contextlib
import csv
import importlib
import math
import os
import re
import shutil
import subprocess
import sys
import types
from importlib import metadata
from pathlib import Path

import numpy as np
import pytest

import seakeep_core as sk

TEMPLATE = Path(__file__).resolve().parents[2] / "examples" / "plugin_template"
G = 9.80665

ANALYSIS = """
title = "OSV with the plugin template"

[vessel]
name = "synthetic OSV"
hydrodb = "db.nc"

[loading]
mass = 1.0e6
cog = [50.0, 0.0, 4.0]
radii_of_gyration = [6.0, 25.0, 25.0]
gmt = 2.0
gml = 120.0

[[damping]]
model = "linear"
fraction = { roll = 0.05 }

[[response]]
kind = "point_acceleration"
label = "acc_z@work_deck"
point = [20.0, 0.0, 8.0]
axis = "z"

[[response]]
kind = "point_acceleration"
label = "acc_y@work_deck"
point = [20.0, 0.0, 8.0]
axis = "y"

[[response]]
kind = "motion"
label = "roll"
dof = "roll"

[[response]]
kind = "msi"                    # the template's response
label = "msi@passenger_deck"
point = [80.0, 4.0, 12.0]

[[sea_state]]
name = "design"
[[sea_state.component]]
name = "jonswap"
parameters = { hs = 3.0, tp = 9.0, gamma = 3.3 }
direction_deg = 180.0

[statistics]
ship_heading_deg = [0.0, 90.0, 180.0]

[criteria]
pack = "osv-deck-work"          # the template's pack, using its "msi" criterion kind
options = { msi_allowable = 0.10 }

[output]
plots = false

[checks]
allow_implausible_periods = true  # synthetic 100 m barge of 0.5 m draft: heave 1.9 s
"""


def _write_database(path: Path) -> None:
    """A 100 m barge-like database with smooth frequency-dependent coefficients (seakeep netCDF)."""
    omega = np.linspace(0.2, 2.5, 24)
    heading = np.deg2rad(np.arange(0.0, 181.0, 30.0))
    a = np.diag([5e4, 3e5, 8e5, 2e6, 5e8, 5e8]) * (1 + 0.2 / (1 + omega**2))[:, None, None]
    b = np.diag([1e3, 5e4, 6e5, 1e5, 2e8, 2e8]) * (omega**2 * np.exp(-omega))[:, None, None]
    f = np.zeros((omega.size, heading.size, 6), complex)
    k = omega**2 / 9.81
    f[:, :, 2] = (1025 * 9.81 * 2000.0 * np.exp(-k * 3.0))[:, None]
    f[:, :, 3] = (2e6 * np.sin(heading))[None, :] * np.exp(-k * 3.0)[:, None]
    f[:, :, 4] = (-1e7j * np.cos(heading))[None, :] * (omega / 2.5)[:, None]
    c = np.diag([0.0, 0.0, 1025 * 9.81 * 2000.0, 0.0, 0.0, 0.0])
    ds = sk.build_dataset(omega=omega, heading=heading, added_mass=a, radiation_damping=b, excitation=f,
                          hydrostatic_stiffness=c, reference_point=(50.0, 0.0, 0.0), displacement_volume=1e6 / 1025,
                          lpp=100.0, beam=20.0, draft=0.5)
    sk.HydroDB(ds).to_netcdf(path)


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(source copy, pip --target folder) of the template installed offline."""
    root = tmp_path_factory.mktemp("plugin_template")
    source = root / "plugin_template"
    shutil.copytree(TEMPLATE, source, ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__",
                                                                    ".pytest_cache"))
    target = root / "target"
    proc = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-build-isolation", "--no-index",
                           "--disable-pip-version-check", "--quiet", "--target", str(target), str(source)],
                          capture_output=True, text=True, timeout=300)
    if proc.returncode != 0:
        pytest.fail("pip could not build the plugin template offline. With --no-build-isolation the build backend "
                    "(setuptools with bdist_wheel: setuptools >= 70.1, or the 'wheel' package) must be installed in "
                    "this environment: `pip install wheel` (the project's `test` extra should include it)."
                    f"\n{proc.stderr[-3000:]}")
    return source, target


def _env(target: Path) -> dict:
    switches = ("SEAKEEP_DISABLE_PLUGIN_AUTOLOAD", "SEAKEEP_DISABLED_PLUGINS")
    env = {k: v for k, v in os.environ.items() if k not in switches}
    env["PYTHONPATH"] = os.pathsep.join([str(target), *filter(None, [env.get("PYTHONPATH")])])
    return env


def _seakeep(*args: str, target: Path, cwd: Path) -> subprocess.CompletedProcess:
    script = Path(sys.executable).with_name("seakeep")
    command = [str(script)] if script.exists() else [sys.executable, "-m", "seakeep_core.cli"]
    return subprocess.run([*command, *args], capture_output=True, text=True, env=_env(target), cwd=cwd, timeout=300)


def test_seakeep_plugins_lists_the_template(installed, tmp_path):
    _, target = installed
    proc = _seakeep("plugins", target=target, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    rows = {tuple(line.split()[:4]) for line in proc.stdout.splitlines()}
    for kind, name in (("response", "msi"), ("criterion_kind", "msi"), ("criteria_pack", "osv-deck-work")):
        assert (kind, name, "seakeep-osv", "0.1.0") in rows, proc.stdout
    assert ("response", "point_acceleration", "seakeep", sk.__version__) in rows  # built-ins still load


def test_seakeep_run_uses_the_template_response_and_pack(installed, tmp_path):
    """Exit 0; the tables hold the template's criteria; MSI in criteria.csv = the hand formula on statistics.csv.

    statistics.csv gives the MSI response's (acceleration's) rms = √m0 and tz = 2π√(m0/m2), so
    MSI = Φ((log10(√(2/π) rms / g) − μ(2π/tz)) / 0.4) by hand; tolerance 1e-4 (6-digit CSV values).
    """
    _, target = installed
    _write_database(tmp_path / "db.nc")
    (tmp_path / "analysis.toml").write_text(ANALYSIS, encoding="utf-8")
    proc = _seakeep("run", "analysis.toml", "--out", "results", "--quiet", target=target, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    out = tmp_path / "results"
    with open(out / "criteria.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert {r["criterion"] for r in rows} == {"deck_vertical_acceleration", "deck_lateral_acceleration", "roll",
                                              "motion_sickness"}
    with open(out / "statistics.csv", newline="") as fh:
        stats = {(r["ship_heading_deg"], r["speed_kn"]): r for r in csv.DictReader(fh)}
    msi_rows = [r for r in rows if r["criterion"] == "motion_sickness"]
    assert len(msi_rows) == 3 and all(r["allowable"] == "0.1" for r in msi_rows)
    for row in msi_rows:
        s = stats[(row["ship_heading_deg"], row["speed_kn"])]
        rms, tz = float(s["msi@passenger_deck_rms_g"]) * G, float(s["msi@passenger_deck_tz_s"])
        z = (math.log10(math.sqrt(2 / math.pi) * rms / G) - (-0.819 + 2.32 * math.log10(2 * math.pi / tz) ** 2)) / 0.4
        assert float(row["statistic"]) == pytest.approx(0.5 * (1 + math.erf(z / math.sqrt(2))), abs=1e-4)
    limits = (out / "limiting_hs.csv").read_text(encoding="utf-8")
    assert "motion_sickness" in limits and "deck_vertical_acceleration" in limits
    assert "osv-deck-work" in (out / "summary.md").read_text(encoding="utf-8")


def _template_modules() -> list[str]:
    return [m for m in sys.modules if m == "seakeep_osv" or m.startswith("seakeep_osv.")]


@contextlib.contextmanager
def _only_this_copy(target: Path):
    """Make ``seakeep_osv`` import from ``target`` in this process, isolated from any other copy.

    A user who followed the template's README has it installed too (``pip install -e``), and this
    process's default registry may already have imported that copy through its entry point: those
    modules are set aside while the tested copy is used, then restored.
    """
    saved = {name: sys.modules.pop(name) for name in _template_modules()}
    sys.path.insert(0, str(target))
    importlib.invalidate_caches()
    try:
        yield target
    finally:
        sys.path.remove(str(target))
        for name in _template_modules():
            del sys.modules[name]
        sys.modules.update(saved)


@pytest.fixture
def template_importable(installed):
    """The copy installed by ``installed``, importable in this process (see ``_only_this_copy``)."""
    with _only_this_copy(installed[1]) as target:
        yield target


def _osv_registry() -> sk.Registry:
    ep = metadata.EntryPoint(name="osv", value="seakeep_osv.plugin", group="seakeep")
    return sk.Registry(autoload=True, entry_points=[ep])


def test_an_already_imported_copy_does_not_leak_in(installed, monkeypatch):
    """Isolation: a ``seakeep_osv`` imported before (as after ``pip install -e examples/plugin_template``, when
    the default registry loaded its entry point) is set aside while the tested copy is used, and restored."""
    other = types.ModuleType("seakeep_osv")
    other.__file__ = "/elsewhere/seakeep_osv/__init__.py"
    monkeypatch.setitem(sys.modules, "seakeep_osv", other)
    before = {name: sys.modules[name] for name in _template_modules()}
    with _only_this_copy(installed[1]) as target:
        module = _osv_registry().get("response", "msi").__module__
        assert Path(sys.modules[module].__file__).is_relative_to(target)
    assert {name: sys.modules[name] for name in _template_modules()} == before
    assert sys.modules["seakeep_osv"] is other


def test_used_from_python_through_an_in_memory_entry_point(template_importable):
    """Registry(entry_points=[...]) loads the installed template; its response, kind and pack work together.

    Check: the limiting Hs of the MSI criterion, plugged back (m_n = Hs² u_n), gives MSI = 0.10 (1e-9).
    """
    registry = _osv_registry()
    msi_cls = registry.get("response", "msi")
    assert Path(sys.modules["seakeep_osv"].__file__).is_relative_to(template_importable)
    assert registry.get("criterion_kind", "msi").__module__ == "seakeep_osv._criterion"

    motions = sk.testing.synthetic_motions()
    response = msi_cls(point=(90.0, 4.0, 12.0), label="msi@passenger_deck")
    transfer = response.transfer(motions)
    omega = np.linspace(0.2, 2.0, 181)  # the RAO's range; trapezoid weights: variance = S(ω) Δω [m²]
    weights = np.gradient(omega)
    weights[[0, -1]] /= 2
    seas = sk.SeaState.batch([sk.SeaState(omega, np.array([np.pi]), (sk.spectrum("bretschneider", hs=1.0, tp=tp)
                                                                     .density(omega) * weights)[:, None])
                              for tp in (6.0, 8.0, 10.0)])
    unit = sk.response_moments(transfer.expand_dims(response=[response.key]), seas, ship_heading=np.array([0.0, np.pi]),
                               speed=motions.speed, orders=(0, 2))
    unit = unit.rename(sea_state="period").assign_coords(period=[6.0, 8.0, 10.0])
    unit["period"].attrs["period_kind"] = "tp"
    pack = registry.get("criteria_pack", "osv-deck-work").configure(msi_allowable=0.10, exclude=[
        "deck_vertical_acceleration", "deck_lateral_acceleration", "roll"])
    limits = sk.limiting_hs(pack, unit, steepness=None)
    hs = limits["limiting_hs"].transpose("period", "ship_heading", "speed")
    assert np.all(np.isfinite(hs.values)) and set(limits["governing"].values.ravel()) == {"motion_sickness"}
    at_limit = unit.sel(response=response.key) * hs**2
    np.testing.assert_allclose(response.probability(at_limit).values, 0.10, rtol=1e-9)


def test_template_tests_pass_against_the_installed_copy(installed, tmp_path):
    """The template's own tests (what a user runs after copying it) pass with the pip-installed package."""
    source, target = installed
    proc = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(source / "tests")],
                          capture_output=True, text=True, env=_env(target), cwd=tmp_path, timeout=300)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    assert " passed" in proc.stdout and "skipped" not in proc.stdout


def test_the_readme_names_only_files_that_exist():
    """Every file path the template's README quotes (`...` with a / or a file suffix) exists in the template,
    or, for paths it says are in the seakeep repository, in this repository."""
    text = (TEMPLATE / "README.md").read_text(encoding="utf-8")
    quoted = {q for q in re.findall(r"`([^`\s]+)`", text)
              if re.search(r"(/|\.(py|toml|md|csv|cfg|txt)$|^\.gitignore$)", q) and not q.startswith(("~", "http"))
              and "myplugin" not in q  # the README's placeholder for the user's own name
              and not re.match(r"^[\w.]+\.(__all__|conventions)", q) and "=" not in q}
    assert quoted  # the pattern finds the file table
    missing = [q for q in sorted(quoted) if not list(TEMPLATE.glob(q)) and not list(TEMPLATE.parents[1].glob(q))]
    assert not missing, missing
