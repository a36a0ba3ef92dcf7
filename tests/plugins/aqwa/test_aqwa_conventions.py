"""AQWA's phase sign, heading and unit conventions, settled by physics checks on the real files.

Files: WEC-Sim BEMIO examples (Apache-2.0), ``shared/data/hydro/real/wecsim/aqwa/``.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
import seakeep_aqwa

from seakeep_core import HydroDBError


@pytest.fixture(scope="module")
def aqwa_dir(data_dir):
    return data_dir / "hydro" / "real" / "wecsim" / "aqwa"


@pytest.fixture(scope="module", params=["sphere", "cylinder"])
def db(request, aqwa_dir):
    return seakeep_aqwa.AqwaEngine().open(aqwa_dir / request.param / f"{request.param}.AH1")


def test_heave_excitation_leads_by_the_damping_force(db):
    """In long waves the heave excitation per unit amplitude is C33 − ω²(…) + iωB33 for e^{+iωt}
    (relative-motion limit of the diffraction force; WAMIT 7.2's sphere, documented e^{+iωt},
    gives Im X3 / (ωB33) = 1.000 ± 0.002 for ω = 0.1–0.4 rad/s). After conversion AQWA gives the
    same within 5 % in long waves (k r ≤ 0.1 with r the waterline radius and k = ω²/g) wherever
    its printed phase (two decimals of a degree) exceeds 0.1°; AQWA's raw phase sign would give −1."""
    x3 = db.dataset["excitation"].values[0, :, :, 2]
    b33 = db.dataset["radiation_damping"].values[0, :, 2, 2]
    w = db.omega
    radius = np.sqrt(db.attr("waterplane_area") / np.pi)
    usable = (np.rad2deg(np.angle(x3[:, 0])) > 0.1) & (w**2 / db.g * radius <= 0.1)
    assert usable.sum() >= 3
    ratio = x3[usable].imag / (w[usable] * b33[usable])[:, None]
    np.testing.assert_allclose(ratio, 1.0, atol=0.05)


def test_heave_excitation_tends_to_the_hydrostatic_force(db):
    """|X3| → C33 = ρ g A_wp as ω → 0 (Froude–Krylov limit), within 0.5 % at the lowest ω."""
    x3 = db.dataset["excitation"].values[0, 0, :, 2]
    c33 = db.dataset["hydrostatic_stiffness"].values[2, 2]
    np.testing.assert_allclose(np.abs(x3), c33, rtol=5e-3)
    assert db.attr("waterplane_area") == pytest.approx(c33 / (db.rho * db.g))


def test_surge_phase_follows_the_propagation_direction(db):
    """Headings are of propagation: the fluid acceleration in waves travelling towards +x is
    Re{iω²A e^{iωt}}, so the long-wave surge force leads by 90° at β = 0 and lags by 90° at β = 180°
    (tolerance 1°). −180° and 180° in the file are one heading."""
    np.testing.assert_allclose(np.rad2deg(db.heading), [0.0, 180.0])
    phase = np.rad2deg(np.angle(db.dataset["excitation"].values[0, :4, :, 0]))
    np.testing.assert_allclose(phase[:, 0], 90.0, atol=1.0)
    np.testing.assert_allclose(phase[:, 1], -90.0, atol=1.0)


def _lis_table(lines, title):
    """First rows (period, freq, 6 × (amp, phase)) of the first table titled ``title`` in a .LIS."""
    start = next(i for i, line in enumerate(lines) if line.strip().startswith(title))
    rows = []
    for line in lines[start + 6:]:
        fields = line.split()
        if len(fields) not in (14, 15):
            if rows:
                break
            continue
        values = [float(v) for v in fields]
        rows.append(values[3:] if len(fields) == 15 else values[2:])
    return np.array(rows)


def test_listing_phases_are_lags(aqwa_dir):
    """In the cylinder's .LIS the velocity RAO phase is the displacement RAO phase − 90° for surge,
    heave and pitch (to 0.05°): x(t) = |X| cos(ωt − φ), i.e. AQWA's phase is a lag ("a positive phase
    angle indicates that a parameter reaches its peak value after the wave crest has passed the
    CoG", ANSYS Aqwa Theory Manual, "Phase angle")."""
    lines = (aqwa_dir / "cylinder" / "cylinder.LIS").read_text(errors="replace").splitlines()
    disp = _lis_table(lines, "R.A.O.S-VARIATION WITH WAVE PERIOD/FREQUENCY")
    vel = _lis_table(lines, "VEL R.A.O.S-VARIATION WITH WAVE PERIOD/FREQUENCY")
    for dof in (0, 2, 4):
        diff = np.mod(vel[:, 2 * dof + 1] - disp[:, 2 * dof + 1] + 180.0, 360.0) - 180.0
        np.testing.assert_allclose(diff, -90.0, atol=0.05)


def test_units_follow_the_file(tmp_path, aqwa_dir):
    """The same numbers with GENERAL ρ = 1.025 are in t and kN: SI values 1000 × larger."""
    text = (aqwa_dir / "sphere" / "sphere.AH1").read_text()
    tonnes = tmp_path / "tonnes.AH1"
    tonnes.write_text(re.sub(r"(GENERAL\s+1\s+\S+\s+)1025\.000", r"\g<1>1.025", text))
    si = seakeep_aqwa.AqwaEngine().open(aqwa_dir / "sphere" / "sphere.AH1")
    t = seakeep_aqwa.AqwaEngine().open(tonnes)
    assert t.rho == pytest.approx(1025.0) and "t," in t.attr("source_units")
    np.testing.assert_allclose(t.dataset["added_mass"].values, 1e3 * si.dataset["added_mass"].values)
    np.testing.assert_allclose(t.dataset["excitation"].values, 1e3 * si.dataset["excitation"].values)
    unknown = tmp_path / "unknown.AH1"
    unknown.write_text(re.sub(r"(GENERAL\s+1\s+\S+\s+)1025\.000", r"\g<1>3.000", text))
    with pytest.raises(HydroDBError, match=r"unknown\.AH1, line 17 \(GENERAL\): unknown units.*mass_unit_kg"):
        seakeep_aqwa.AqwaEngine().open(unknown)


def test_reference_point_is_the_cog_and_origin_shifts_it(aqwa_dir):
    path = aqwa_dir / "sphere" / "sphere.AH1"
    db = seakeep_aqwa.AqwaEngine().open(path)
    np.testing.assert_allclose(db.reference_point, [0.0, 0.0, -2.0])
    assert db.attr("draft") == pytest.approx(4.987) and db.attr("displacement_volume") == pytest.approx(260.56)
    shifted = seakeep_aqwa.AqwaEngine().open(path, origin=(10.0, 0.0, 4.987))
    np.testing.assert_allclose(shifted.reference_point, [10.0, 0.0, 2.987])
    np.testing.assert_allclose(shifted.dataset.attrs["hydrostatics_cog"], [10.0, 0.0, 2.987])


def test_guess(aqwa_dir, tmp_path):
    engine = seakeep_aqwa.AqwaEngine()
    assert engine.guess_can_open(aqwa_dir / "sphere" / "sphere.AH1")
    assert not engine.guess_can_open(aqwa_dir / "cylinder" / "cylinder.LIS")
    (tmp_path / "x.AH1").write_text("* comment\nGENERAL\n")
    for path in (tmp_path / "x.AH1", tmp_path / "absent.AH1", tmp_path, None):
        assert engine.guess_can_open(path) is False
