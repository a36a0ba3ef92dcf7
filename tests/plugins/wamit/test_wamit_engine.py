"""The ``wamit`` engine on the generated box barge, synthetic WAMIT files and real WAMIT 7.2 runs.

References: ``box_barge_reference.npz`` (Capytaine 3.0.0 arrays, e^{−iωt}; formats.md §11); WAMIT
normalisation and conventions (WAMIT manual v7.4 ch. 3–4, formats.md §4.4–4.5); WEC-Sim's WAMIT
7.2 sphere/RM3 runs (``real/wecsim/README.md``). Numeric files carry 7 significant digits, so
comparisons use rtol = 1e-5 plus atol = 1e-6 × the largest entry (formats.md §12).
"""

from __future__ import annotations

import shutil
import warnings

import numpy as np
import pytest
from seakeep_wamit import WamitEngine

import seakeep_core
from seakeep_core import HydroDBError, SeakeepWarning, open_hydrodb

SI = {"rho": 1025.0, "g": 9.81, "ulen": 1.0, "water_depth": np.inf}
# The box barge's coarse-mesh damping is asymmetric beyond HydroDB.validate()'s 5 % (B sway–roll 18.6 %,
# test_engine_physics), so it is opened with validate=False.


def close(actual, expected, rtol=1e-5):
    """7-significant-digit agreement: rtol plus an atol of 1e-6 of the largest entry."""
    expected = np.asarray(expected)
    np.testing.assert_allclose(actual, expected, rtol=rtol, atol=1e-6 * np.abs(expected).max())


@pytest.fixture(scope="module")
def barge(box_dir):
    """The Capytaine-exported WAMIT files, read with the transposed-.1 option."""
    return open_hydrodb(box_dir / "box_barge.1", **SI, transposed_radiation=True, read_rao=True,
                        validate=False).dataset


@pytest.fixture(scope="module")
def sphere(data_dir):
    """WEC-Sim's WAMIT 7.2 sphere (ρ = 1000 kg/m³ per the run's README; not in the files)."""
    return open_hydrodb(data_dir / "hydro/real/wecsim/wamit/sphere/sphere.out", rho=1000.0).dataset


def test_box_barge_matches_capytaine_reference(barge, box_ref):
    """A, B, A(0), A(∞), X and C equal the npz (X conjugated: e^{−iωt} → e^{+iωt})."""
    close(barge.omega, box_ref["omega"][1:-1], rtol=1e-6)
    close(barge.added_mass[0], box_ref["added_mass"][1:-1])
    close(barge.radiation_damping[0], box_ref["radiation_damping"][1:-1])
    close(barge.added_mass_zero[0], box_ref["added_mass"][0])
    close(barge.added_mass_inf[0], box_ref["added_mass"][-1])
    close(barge.excitation[0], np.conj(box_ref["excitation_force"][1:-1]))
    close(barge.hydrostatic_stiffness, box_ref["hydrostatic_stiffness"])
    np.testing.assert_allclose(barge.heading, box_ref["wave_direction_rad"], atol=1e-7)


def test_froude_krylov_plus_diffraction_is_the_excitation(barge):
    """.3fk + .3sc = .3 (WAMIT's decomposition), to file precision."""
    close(barge.froude_krylov + barge.diffraction, barge.excitation)


def test_without_the_transpose_option_the_coupling_is_transposed(box_dir, box_ref):
    """Capytaine's .1 has I = radiating DOF (formats.md §4.7): read plainly, A[i, j] = A_ref[j, i]."""
    plain = WamitEngine().open(box_dir / "box_barge.1", **SI).dataset
    close(plain.added_mass[0], np.swapaxes(box_ref["added_mass"][1:-1], -1, -2))
    close(plain.added_mass_zero[0], box_ref["added_mass"][0].T)


def test_dot4_motion_raos_long_wave_limits(barge, box_ref):
    """.4 RAOs equal the npz RAOs conjugated; heave → 1 ∠ 0 and pitch(β = 0) → k ∠ +90° in long waves.

    Long-wave limits: a freely floating body follows the wave surface (Newman 1977, Marine
    Hydrodynamics §6.17); k = ω²/g. At ω = 0.3 rad/s, kL = 0.18, tolerance 2 % and 2°.
    """
    rao = barge.motion_rao[0]
    close(rao, np.conj(box_ref["rao"]))
    heave = complex(rao.sel(heading=0.0, influenced_dof="heave")[0])
    pitch = complex(rao.sel(heading=0.0, influenced_dof="pitch")[0])
    k = barge.omega.values[0] ** 2 / 9.81
    assert abs(abs(heave) - 1) < 0.02 and abs(np.angle(heave, deg=True)) < 2
    assert abs(abs(pitch) / k - 1) < 0.02 and abs(np.angle(pitch, deg=True) - 90) < 2


@pytest.mark.parametrize("ulen", [1.0, 2.5])
def test_ulen_scaling(tmp_path, box_ref, wamit_writer, ulen):
    """Files non-dimensionalised with ULEN = L (WAMIT manual §4.4) give back the SI arrays."""
    path = wamit_writer(tmp_path, box_ref, ulen=ulen)
    ds = WamitEngine().open(path, **{**SI, "ulen": ulen}).dataset
    close(ds.added_mass[0], box_ref["added_mass"][1:-1])
    close(ds.radiation_damping[0], box_ref["radiation_damping"][1:-1])
    close(ds.excitation[0], np.conj(box_ref["excitation_force"][1:-1]))
    close(ds.hydrostatic_stiffness, box_ref["hydrostatic_stiffness"])


def test_ulen_and_gravity_from_gdf(tmp_path, box_ref, wamit_writer):
    """Line 2 of the .gdf is ``ULEN GRAV`` (formats.md §4.6)."""
    path = wamit_writer(tmp_path, box_ref, ulen=2.0)
    (tmp_path / "barge.gdf").write_text("box\n 2.0  9.81 ULEN GRAV\n 0 0\n 0\n")
    ds = WamitEngine().open(path, rho=1025.0, water_depth=np.inf).dataset
    assert ds.attrs["source_ulen_from"] == "barge.gdf line 2 (ULEN)" and ds.attrs["g"] == 9.81
    close(ds.added_mass[0], box_ref["added_mass"][1:-1])


def test_iperout_from_cfg_and_option(tmp_path, box_ref, wamit_writer):
    """IPEROUT = 2 (ω column) from the .cfg; IPEROUT = 3 (KL = ω²L/g) as an option."""
    path = wamit_writer(tmp_path, box_ref, iperout=2)
    (tmp_path / "barge.cfg").write_text(" IPEROUT=2   (output frequencies in rad/s)\n")
    close(WamitEngine().open(path, **SI).dataset.omega, box_ref["omega"][1:-1], rtol=1e-6)
    other = tmp_path / "kl"
    other.mkdir()
    path = wamit_writer(other, box_ref, iperout=3)
    ds = WamitEngine().open(path, **SI, iperout=3).dataset
    close(ds.omega, box_ref["omega"][1:-1], rtol=1e-6)
    close(ds.radiation_damping[0], box_ref["radiation_damping"][1:-1])


def test_header_lines_and_omitted_elements(tmp_path, box_ref, wamit_writer):
    """WAMIT headers (NUMHDR = 1) are skipped; omitted negligible elements read as 0 (formats.md §4.2)."""
    path = wamit_writer(tmp_path, box_ref, header=True, drop_below=1e-9)
    assert "1.4" not in (tmp_path / "barge.1").read_text().split("\n")[2]  # an omitted (1, 2) entry
    ds = WamitEngine().open(path, **SI).dataset
    close(ds.added_mass[0], box_ref["added_mass"][1:-1])
    assert ds.added_mass[0, 0, 0, 1] == 0.0


def test_real_sphere_metadata(sphere):
    """sphere.out: g = 9.81, ULEN = 1, depth 50 m, XBODY = (0, 0, −2), VOLZ = 261.363 m³, COB z = 0.126361
    in body axes (→ −1.873639 m); C33/(ρg) = 78.488 m² vs the exact π·5² = 78.54 m² (0.1 %)."""
    assert sphere.attrs["g"] == 9.81 and sphere.attrs["water_depth"] == 50.0
    np.testing.assert_allclose(sphere.attrs["reference_point"], [0, 0, -2])
    assert sphere.attrs["displacement_volume"] == 261.363
    np.testing.assert_allclose(sphere.attrs["center_of_buoyancy"], [0, 0, -1.873639])
    assert abs(sphere.attrs["waterplane_area"] / (np.pi * 25) - 1) < 1e-3
    assert sphere.sizes["omega"] == 420 and sphere.heading.values.tolist() == [0.0]
    np.testing.assert_allclose(sphere.mass_matrix.values.diagonal()[:3], 261.3637 * 1000)
    # A(∞)/ρ from the .out block "Wave period = zero": A(3,3) = 1.308590E+02
    np.testing.assert_allclose(sphere.added_mass_inf.values[0, 2, 2], 130.8590 * 1000, rtol=1e-6)


def test_any_member_or_the_stem_opens_the_run(data_dir, sphere):
    """Opening ``sphere.3`` or the stem ``sphere`` finds the same sibling files."""
    folder = data_dir / "hydro/real/wecsim/wamit/sphere"
    for path in (folder / "sphere.3", folder / "sphere"):
        ds = WamitEngine().open(path, rho=1000.0).dataset
        np.testing.assert_array_equal(ds.added_mass.values, sphere.added_mass.values)


def test_multibody_rm3_needs_body(data_dir):
    """RM3 (float + spar): modes 1–12; the error lists both bodies; body=2 is the spar at ZBODY = −21.29 m."""
    path = data_dir / "hydro/real/wecsim/wamit/rm3/rm3.1"
    with pytest.raises(HydroDBError, match=r"2 bodies: 1 \(float\), 2 \(spar\)"):
        WamitEngine().open(path, rho=1000.0)
    spar = WamitEngine().open(path, rho=1000.0, body=2).dataset
    np.testing.assert_allclose(spar.attrs["reference_point"], [0, 0, -21.29])
    assert spar.attrs["displacement_volume"] == 886.691
    float_ = WamitEngine().open(path, rho=1000.0, body=1).dataset
    assert float_.attrs["displacement_volume"] == 725.834
    with pytest.raises(HydroDBError, match="body=3"):
        WamitEngine().open(path, rho=1000.0, body=3)


def test_phase_is_moved_to_the_body_origin(tmp_path, box_ref, wamit_writer):
    """WAMIT phases refer to the wave at X = Y = 0; with XBODY = (4, 0, 0) seakeep's phase refers to the
    wave there: X_ref = X_0 · exp(+i k x_b cos β) (seakeep_core.conventions.wave_phase_at)."""
    path = wamit_writer(tmp_path, box_ref)
    (tmp_path / "barge.pot").write_text("pot\n -1 HBOT\n 1 1\n barge.gdf\n 4.0 0.0 0.0 0.0  XBODY\n")
    ds = WamitEngine().open(path, **SI).dataset
    k = ds.omega.values[:, None] ** 2 / 9.81
    expected = np.conj(box_ref["excitation_force"][1:-1]) * np.exp(
        1j * k * 4.0 * np.cos(box_ref["wave_direction_rad"])[None, :])[..., None]
    close(ds.excitation[0], expected)
    np.testing.assert_allclose(ds.attrs["reference_point"], [4, 0, 0])


def test_rotated_body_frame_is_refused(tmp_path, box_ref, wamit_writer):
    path = wamit_writer(tmp_path, box_ref)
    (tmp_path / "barge.pot").write_text("pot\n -1 HBOT\n 1 1\n barge.gdf\n 0.0 0.0 0.0 30.0  XBODY\n")
    with pytest.raises(HydroDBError, match="PHIBODY = 30"):
        WamitEngine().open(path, **SI)


def test_rho_from_frc_alternative_form_2(tmp_path, box_ref, wamit_writer):
    """.frc form 2: header, IOPTN, RHO, XCG YCG ZCG, IMASS … (formats.md §4.6)."""
    path = wamit_writer(tmp_path, box_ref)
    (tmp_path / "barge.frc").write_text("frc\n 1 0 1 0 0 0 0 0 0\n 1025.0\n 0 0 0\n 0\n 0\n 0\n 0\n 0\n")
    ds = WamitEngine().open(path, g=9.81, ulen=1.0, water_depth=np.inf).dataset
    assert ds.attrs["rho"] == 1025.0 and "barge.frc" in ds.attrs["source_rho_from"]


def test_missing_constants_default_with_warnings(box_dir):
    with pytest.warns(SeakeepWarning) as record:
        ds = WamitEngine().open(box_dir / "box_barge.1", transposed_radiation=True).dataset
    text = " ".join(str(w.message) for w in record)
    for name in ("rho", "g", "ulen", "water_depth"):
        assert f"give {name};" in text
    assert (ds.attrs["rho"], ds.attrs["g"], ds.attrs["water_depth"]) == (1025.0, 9.81, np.inf)


def test_option_that_contradicts_the_run_warns(data_dir):
    with pytest.warns(SeakeepWarning, match=r"sphere.out 'Gravity:' says 9.81"):
        WamitEngine().open(data_dir / "hydro/real/wecsim/wamit/sphere/sphere.1", rho=1000.0, g=9.80665)


def test_haskind_excitation_option(tmp_path, box_dir):
    for suffix in (".1", ".hst"):
        shutil.copy(box_dir / f"box_barge{suffix}", tmp_path / f"b{suffix}")
    with pytest.raises(HydroDBError, match=r"lacks \.2"):
        WamitEngine().open(tmp_path / "b.1", **SI, excitation="haskind")
    shutil.copy(box_dir / "box_barge.3", tmp_path / "b.2")
    ds = WamitEngine().open(tmp_path / "b.1", **SI, excitation="auto").dataset
    assert ds.attrs["source_excitation_file"] == "b.2"


def test_guess_can_open(data_dir, tmp_path):
    folder = data_dir / "hydro/real/wecsim/wamit/sphere"
    eng = WamitEngine()
    assert eng.guess_can_open(folder / "sphere.1") and eng.guess_can_open(folder / "sphere.out")
    assert eng.guess_can_open(folder / "sphere")  # the stem
    (tmp_path / "other.out").write_text("some other program's log\n")
    (tmp_path / "other.1").write_text("1 1 1 1 1\n")
    assert not eng.guess_can_open(tmp_path / "other.out")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        (tmp_path / "v3.0.2").mkdir()  # a folder whose name ends like a WAMIT suffix
        for odd in (tmp_path, tmp_path / "v3.0.2", tmp_path / "none.txt", tmp_path / "missing" / "x.pot", "\0bad"):
            assert eng.guess_can_open(odd) is False


def test_registered_through_the_entry_point():
    assert seakeep_core.default_registry().get("hydrodb_engine", "wamit") is WamitEngine


def test_origin_and_gravity_terms(data_dir, sphere):
    """sphere.out: CoG (0, 0, 0) in body axes → hydrostatics_gravity "included" at (0, 0, −2); origin=
    shifts the reference point, COB and CoG into ship axes and leaves the coefficients unchanged."""
    assert sphere.attrs["hydrostatics_gravity"] == "included"
    np.testing.assert_allclose(sphere.attrs["hydrostatics_cog"], [0, 0, -2])
    moved = WamitEngine().open(data_dir / "hydro/real/wecsim/wamit/sphere/sphere.1", rho=1000.0,
                               origin=(0.0, 0.0, 5.0)).dataset
    np.testing.assert_allclose(moved.attrs["reference_point"], [0, 0, 3])
    np.testing.assert_allclose(moved.attrs["center_of_buoyancy"], [0, 0, 3.126361])
    np.testing.assert_allclose(moved.attrs["hydrostatics_cog"], [0, 0, 3])
    np.testing.assert_array_equal(moved.excitation.values, sphere.excitation.values)
