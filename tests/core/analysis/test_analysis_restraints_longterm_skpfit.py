"""Analysis-file keys for restraints ([motions]), long-term extremes ([longterm]) and SKP fits ([[skpfit]]).

Sources: the run's results are compared with the API called directly on the same inputs (tolerance 1e-9
relative, the same computation), a held DOF's RAO must be exactly zero (restraint definition, docs/motions.md),
the SKP transfer equals ``skp_transfer`` of ``fit_skp`` on the points (1e-12), and broken keys exit 2 with a
message naming the key and leave no output folder (issue 9 §2).
"""

from __future__ import annotations

import csv
import re

import numpy as np
import pytest
from analysis_fixtures import VALID

import seakeep_core as sk
from seakeep_core.analysis import load_analysis, run_analysis
from seakeep_core.cli import main

LONGTERM = """
[longterm]
responses = ["roll", "acc_z@bow"]
years = [1.0, 25.0]
scatter = "iacs-rec34-north-atlantic"
heading_weights = [1.0, 1.0, 1.0, 1.0]
spectrum_coverage = 0.5
"""


def _heave_points(path, speeds_kn=(0.0, 5.0), headings=(0.0, 90.0, 180.0)):
    """Synthetic measured heave points against encounter frequency (a 1-DOF RAO, ζ = 0.3)."""
    we = np.linspace(0.15, 2.4, 16)
    amp = 1.0 / np.sqrt((1 - (we / 0.9) ** 2) ** 2 + (0.6 * we / 0.9) ** 2)
    with open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(["heading_deg", "speed_kn", "omega_e_rad_per_s", "amplitude_m_per_m"])
        for beta in headings:
            for u in speeds_kn:
                writer.writerows([beta, u, w, a] for w, a in zip(we, amp, strict=True))
    return we, amp


SKPFIT = """
[[skpfit]]
label = "heave_measured"
file = "heave.csv"
form = "heave"
length = 100.0
end_x = [0.1, 14.0]
"""


def test_restrained_analysis_holds_the_dof_and_matches_the_api(analysis_dir):
    """[motions] restrained = ["surge", "roll"], a per-DOF spring: held RAOs are exactly 0 and the run's
    motions equal solve_motions(restrained=..., external_stiffness=...) called directly (1e-12)."""
    text = VALID.replace("speeds_kn = [0.0, 5.0]", 'speeds_kn = [0.0, 5.0]\nrestrained = ["surge", "roll"]\n'
                         "external_stiffness = { sway = 2.0e4, yaw = 1.0e7 }\nexternal_point = [60.0, 0.0, 0.0]")
    path = analysis_dir / "analysis.toml"
    path.write_text(text, encoding="utf-8")
    analysis = load_analysis(path)
    result = run_analysis(analysis, analysis_dir / "out")
    rao = result.motions.data
    assert np.all(rao.sel(dof=["surge", "roll"]).values == 0)
    assert np.abs(rao.sel(dof="heave").values).max() > 0.1
    k = np.zeros((6, 6))
    k[1, 1], k[5, 5] = 2.0e4, 1.0e7
    direct = sk.solve_motions(analysis.hydrodb, analysis.loading, damping=analysis.damping, speeds=analysis.speeds,
                              checks=analysis.checks, refine=True, restrained=("surge", "roll"), external_stiffness=k,
                              external_point=(60.0, 0.0, 0.0))
    np.testing.assert_allclose(rao.values, direct.data.values, rtol=1e-12, atol=1e-15)
    summary = (analysis_dir / "out" / "summary.md").read_text(encoding="utf-8")
    assert "restrained (held) degrees of freedom: surge, roll" in summary


def test_full_six_by_six_matrix_is_accepted(analysis_dir):
    """A 6×6 external_damping list equals the same diagonal given per DOF (the two layouts, 0 difference)."""
    rows = [[0.0] * 6 for _ in range(6)]
    rows[2][2] = 5.0e4
    full = VALID.replace("speeds_kn = [0.0, 5.0]", f"speeds_kn = [0.0, 5.0]\nexternal_damping = {rows}")
    table = VALID.replace("speeds_kn = [0.0, 5.0]", "speeds_kn = [0.0, 5.0]\nexternal_damping = { heave = 5.0e4 }")
    path = analysis_dir / "analysis.toml"
    path.write_text(full, encoding="utf-8")
    a = load_analysis(path).restraints["external_damping"]
    path.write_text(table, encoding="utf-8")
    b = load_analysis(path).restraints["external_damping"]
    np.testing.assert_array_equal(a, b)


def test_longterm_table_matches_long_term(analysis_dir):
    """[longterm] writes longterm_extremes.csv in report units (deg, g) equal to sk.long_term(...).extreme on
    unit-Hs moments at the scatter's period centres (1e-5 relative: the CSV's 6 significant digits)."""
    path = analysis_dir / "analysis.toml"
    path.write_text(VALID + LONGTERM, encoding="utf-8")
    analysis = load_analysis(path)
    result = run_analysis(analysis, analysis_dir / "out")
    files = set(result.files)
    assert {"longterm_extremes.csv", "longterm.nc", "longterm_exceedance.png"} <= files
    area = sk.criteria.ScatterDiagram.builtin("iacs-rec34-north-atlantic")
    transfers = [result.transfers["roll"], result.transfers["acc_z@bow"]]
    moments = sk.criteria.unit_hs_moments(transfers, np.unique(area.period_centres), spectrum="issc",
                                          period_kind="tz", ship_heading=analysis.ship_headings,
                                          speed=analysis.speeds, wave_direction=0.0, orders=(0, 2),
                                          energy_tolerance=1.0)
    dist = sk.long_term(moments, area, heading_weights=np.full(4, 0.25))
    expected = dist.extreme([1.0, 25.0]).transpose("response", "speed", "years").values  # (2, 2 speeds, 2 years)
    with open(analysis_dir / "out" / "longterm_extremes.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == ["speed_kn", "exposure_years", "roll_extreme_deg", "acc_z@bow_extreme_g"]
    got_roll = np.array([float(r["roll_extreme_deg"]) for r in rows]).reshape(2, 2)
    got_acc = np.array([float(r["acc_z@bow_extreme_g"]) for r in rows]).reshape(2, 2)
    np.testing.assert_allclose(got_roll, np.rad2deg(expected[0]), rtol=1e-5)
    np.testing.assert_allclose(got_acc, expected[1] / 9.80665, rtol=1e-5)
    assert np.all(got_acc > 0) and np.all(got_roll[:, 1] > got_roll[:, 0])  # 25 y above 1 y


def test_skpfit_response_equals_the_api_fit(analysis_dir):
    """[[skpfit]] gives a response whose statistics equal short_term of skp_transfer(fit_skp(points)) (1e-12);
    the 90° fit also stands for 270° (port/starboard symmetry)."""
    we, amp = _heave_points(analysis_dir / "heave.csv")
    path = analysis_dir / "analysis.toml"
    path.write_text(VALID + SKPFIT, encoding="utf-8")
    analysis = load_analysis(path)
    result = run_analysis(analysis, analysis_dir / "out")
    omega = result.motions.omega
    fits = [sk.skpfit.fit_skp(we, amp, form="heave", length=100.0, heading=np.deg2rad(b), speed=u,
                              end_x=(0.1, 14.0)) for u in analysis.speeds for b in (0.0, 90.0, 180.0, 270.0)]
    transfer = sk.skpfit.skp_transfer(fits, omega, label="heave_measured")
    np.testing.assert_allclose(result.transfers["heave_measured"].values, transfer.values, rtol=1e-12)
    stats = sk.short_term(transfer, analysis.sea_states["design"], ship_heading=analysis.ship_headings,
                          speed=analysis.speeds)
    np.testing.assert_allclose(result.statistics[("design", "heave_measured")].rms, stats.rms, rtol=1e-12)
    with open(analysis_dir / "out" / "statistics.csv", encoding="utf-8") as fh:
        assert "heave_measured_rms_m" in next(csv.reader(fh))


BROKEN = {
    "unknown restrained dof": (VALID.replace("speeds_kn = [0.0, 5.0]", 'speeds_kn = [0.0]\nrestrained = ["surg"]'),
                               r"motions\.restrained\[0\].*'surg'.*did you mean 'surge'"),
    "stiffness not 6x6": (VALID.replace("speeds_kn = [0.0, 5.0]", "speeds_kn = [0.0]\nexternal_stiffness = [[1.0]]"),
                          r"motions\.external_stiffness.*6×6"),
    "stiffness unknown dof": (VALID.replace("speeds_kn = [0.0, 5.0]",
                                            "speeds_kn = [0.0]\nexternal_stiffness = { hevae = 1.0 }"),
                              r"motions\.external_stiffness\.hevae.*did you mean 'heave'"),
    "point without matrix": (VALID.replace("speeds_kn = [0.0, 5.0]", "speeds_kn = [0.0]\nexternal_point = [0, 0, 0]"),
                             "external_point"),
    "longterm unknown key": (VALID + LONGTERM.replace("years =", "yeers ="), r"longterm\.yeers.*did you mean 'years'"),
    "longterm negative years": (VALID + LONGTERM.replace("[1.0, 25.0]", "[0.0]"), r"longterm\.years.*> 0"),
    "longterm unknown response": (VALID + LONGTERM.replace('"roll", "acc_z@bow"', '"rol"'),
                                  r"longterm\.responses\[0\].*did you mean 'roll'"),
    "longterm heading weights length": (VALID + LONGTERM.replace("[1.0, 1.0, 1.0, 1.0]", "[1.0]"),
                                        r"longterm\.heading_weights.*4 weights"),
    "longterm unknown area": (VALID + LONGTERM.replace("iacs-rec34-north-atlantic", "north-atlantc"),
                              "no built-in sea area 'north-atlantc'"),
    "longterm without scatter": (VALID + LONGTERM.replace('scatter = "iacs-rec34-north-atlantic"\n', ""),
                                 r"\[longterm\] needs 'scatter'"),
    "skpfit unknown form": (VALID + SKPFIT.replace('form = "heave"', 'form = "heav"'),
                            r"skpfit\[0\]\.form.*did you mean 'heave'"),
    "skpfit missing file": (VALID + SKPFIT.replace("heave.csv", "nope.csv"), r"skpfit\[0\]\.file.*does not exist"),
    "skpfit wrong unit for form": (VALID + SKPFIT.replace('form = "heave"', 'form = "roll"'),
                                   "amplitude column .* in m per m but the roll form"),
    "skpfit speed missing": (VALID.replace("[0.0, 5.0]", "[0.0, 5.0, 10.0]") + SKPFIT, r"no measured points at speed"),
    "skpfit too few points": (VALID + SKPFIT.replace("end_x = [0.1, 14.0]\n", "").replace("heave.csv", "few.csv"),
                              "at least 11 points"),
}


@pytest.mark.parametrize("case", sorted(BROKEN))
def test_broken_new_keys_exit_2_and_write_nothing(case, analysis_dir, capsys):
    """Each broken key: exit 2, a message naming the key (regex), no output folder (issue 9 §2, issue 10)."""
    _heave_points(analysis_dir / "heave.csv")
    with open(analysis_dir / "few.csv", "w", encoding="utf-8") as fh:
        fh.write("heading_deg,speed_kn,omega_e_rad_per_s,amplitude_m_per_m\n")
        fh.writelines(f"180,{u},{w},1.0\n" for u in (0.0, 5.0) for w in (0.2, 0.5, 0.9, 1.4))
    text, pattern = BROKEN[case]
    path = analysis_dir / "analysis.toml"
    path.write_text(text, encoding="utf-8")
    out = analysis_dir / "results"
    before = set(analysis_dir.iterdir())
    code = main(["run", str(path), "--out", str(out), "--quiet"])
    err = capsys.readouterr().err
    assert code == 2, err
    assert "Traceback" not in err
    assert re.search(pattern, err, flags=re.S), err
    assert not out.exists() and set(analysis_dir.iterdir()) == before


def test_restrained_run_solves_the_self_consistent_limits(tmp_path, repo_root):
    """The shipped monohull (Ikeda roll damping, amplitude dependent) with a sway spring and held yaw: the run's
    limiting Hs is the self-consistent one with those restraints, equal to ``limiting_hs_consistent(...,
    restrained=, external_stiffness=)`` called directly on the analysis' inputs (1e-9: the same computation)."""
    import shutil

    from seakeep_core.analysis._criteria import _tp_ratio
    from seakeep_core.criteria import SKP_PERIODS, limiting_hs_consistent

    shutil.copytree(repo_root / "examples/monohull", tmp_path / "monohull")
    shutil.copytree(repo_root / "examples/vessels", tmp_path / "vessels")
    path = tmp_path / "monohull" / "analysis.toml"
    text = path.read_text(encoding="utf-8")
    text = text.replace("[motions]\n", '[motions]\nrestrained = ["yaw"]\nexternal_stiffness = { sway = 5.0e5 }\n', 1)
    path.write_text(text + "\n[output]\nplots = false\n", encoding="utf-8")
    analysis = load_analysis(path)
    result = run_analysis(analysis, tmp_path / "out")
    limiting = result.criteria["limiting_hs"]
    assert "does not take" not in limiting.attrs.get("limiting_hs_method", "")
    op = analysis.operability or {}
    direct = limiting_hs_consistent(analysis.criteria, analysis.responses, analysis.hydrodb, analysis.loading,
                                    damping=analysis.damping, periods=np.asarray(op.get("periods_s") or SKP_PERIODS),
                                    spectrum=op.get("spectrum") or "issc", period_kind=op.get("period_kind") or "tz",
                                    ship_headings=analysis.ship_headings, speeds=analysis.speeds,
                                    steepness_tp_ratio=_tp_ratio(op.get("spectrum") or "issc",
                                                                 op.get("period_kind") or "tz"),
                                    energy_tolerance=1.0 - (op.get("spectrum_coverage") or 0.99),
                                    **analysis.restraints)
    np.testing.assert_allclose(limiting["limiting_hs"].values, direct["limiting_hs"].values, rtol=1e-9)
    shortcut = result.criteria["limiting_hs_linear_shortcut"]["limiting_hs"].values
    assert not np.allclose(limiting["limiting_hs"].values, shortcut, rtol=1e-3)
