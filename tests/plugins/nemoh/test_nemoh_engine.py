"""The ``nemoh`` engine on Capytaine's Nemoh-like box-barge export, WEC-Sim's NEMOH v3.0.2 runs and
synthetic multi-body cases.

References: ``box_barge_reference.npz`` (Capytaine 3.0.0, e^{−iωt}; formats.md §11) — the export
prints 7 significant digits, so rtol = 1e-5 plus atol = 1e-6 × the largest entry; Nemoh's
conventions (formats.md §5: SI, phases in radians, e^{−iωt}); WEC-Sim's sphere/cylinder runs
(``real/wecsim/README.md``: ρ = 1000, g = 9.81, depths 50 m and 3 m, rotation point z = −2 m).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from seakeep_nemoh import NemohEngine

import seakeep_core
from seakeep_core import HydroDBError, SeakeepWarning, open_hydrodb

SI = {"rho": 1025.0, "g": 9.81, "water_depth": np.inf, "reference_point": (0.0, 0.0, 0.0)}
# The box barge's coarse-mesh damping is asymmetric beyond HydroDB.validate()'s 5 % (B sway–roll 18.6 %,
# test_engine_physics), so it is opened with validate=False.


def close(actual, expected, rtol=1e-5):
    expected = np.asarray(expected)
    np.testing.assert_allclose(actual, expected, rtol=rtol, atol=1e-6 * np.abs(expected).max())


@pytest.fixture(scope="module")
def barge(data_dir):
    return open_hydrodb(data_dir / "hydro/generated/box_barge/nemoh_like", **SI, validate=False).dataset


@pytest.fixture(scope="module")
def sphere(data_dir):
    return open_hydrodb(data_dir / "hydro/real/wecsim/nemoh_v3.0.2/sphere").dataset


def test_lenient_box_barge_matches_reference(barge, box_ref):
    """Capytaine's imitation is detected; X = |F| e^{−iφ} (conjugate of Nemoh's e^{−iωt} amplitude)."""
    assert barge.attrs["source_solver"] == "Capytaine (Nemoh-like export)"
    close(barge.omega, box_ref["omega"][1:-1], rtol=1e-6)
    close(barge.added_mass[0], box_ref["added_mass"][1:-1])
    close(barge.radiation_damping[0], box_ref["radiation_damping"][1:-1])
    close(barge.excitation[0], np.conj(box_ref["excitation_force"][1:-1]))
    close(barge.hydrostatic_stiffness, box_ref["hydrostatic_stiffness"])
    assert barge.attrs["displacement_volume"] == 320.0
    np.testing.assert_allclose(barge.attrs["center_of_buoyancy"], [0, 0, -1])


def test_strict_mode_refuses_the_imitation(data_dir):
    with pytest.raises(HydroDBError, match="pass lenient=True"):
        NemohEngine().open(data_dir / "hydro/generated/box_barge/nemoh_like", lenient=False, **SI)


def test_lenient_export_without_constants_warns(data_dir):
    with pytest.warns(SeakeepWarning) as record:
        ds = NemohEngine().open(data_dir / "hydro/generated/box_barge/nemoh_like").dataset
    text = " ".join(str(w.message) for w in record)
    assert "assuming 1025" in text and "reference point is not in the files" in text
    assert ds.attrs["water_depth"] == np.inf


def test_real_sphere_setup_from_nemoh_cal(sphere):
    """Nemoh.cal: ρ = 1000, g = 9.81, depth 50, rotations about (0, 0, −2), 420 ω in 0.02–8.4 rad/s;
    Mechanics/Kh.dat, Mechanics/Inertia.dat and Mesh/Hydrostatics.dat as written."""
    assert (sphere.attrs["rho"], sphere.attrs["g"], sphere.attrs["water_depth"]) == (1000.0, 9.81, 50.0)
    np.testing.assert_allclose(sphere.attrs["reference_point"], [0, 0, -2])
    assert sphere.sizes["omega"] == 420
    np.testing.assert_allclose(sphere.omega[[0, -1]], [0.02, 8.4])
    assert sphere.attrs["source_stiffness_file"] == "Kh.dat" and sphere.attrs["source_solver"] == "Nemoh v3"
    np.testing.assert_allclose(sphere.hydrostatic_stiffness.values[2, 2], 0.7699646e6)
    np.testing.assert_allclose(sphere.mass_matrix.values[0, 0], 0.2613639e6)
    assert sphere.attrs["displacement_volume"] == 0.2613639e3 and sphere.attrs["waterplane_area"] == 78.48785
    np.testing.assert_allclose(sphere.attrs["center_of_buoyancy"], [0, 0, -1.874])


def test_froude_krylov_plus_diffraction_is_the_excitation(sphere):
    """FKForce.tec + DiffractionForce.tec = ExcitationForce.tec (Nemoh's decomposition), to the 7 printed
    digits: 1e-5 of the largest excitation (measured 5e-7)."""
    total = sphere.froude_krylov + sphere.diffraction
    assert float(np.abs(total - sphere.excitation).max() / np.abs(sphere.excitation).max()) < 1e-5


def test_sphere_phase_sign(sphere):
    """Nemoh writes angle(F₁) = −π/2 at ω = 0.02 rad/s (e^{−iωt}); in e^{+iωt} the long-wave surge force
    leads the wave crest by +90° (it follows the fluid acceleration −ω² ∂ζ/∂(kx); Newman 1977 §6.17)."""
    assert abs(np.angle(complex(sphere.excitation[0, 0, 0, 0]), deg=True) - 90.0) < 0.1
    assert abs(np.angle(complex(sphere.excitation[0, 0, 0, 2]), deg=True)) < 0.1


@pytest.mark.parametrize("member", ["", "Nemoh.cal", "Results", "Results/ExcitationForce.tec"])
def test_open_folder_cal_or_result_file(sphere_dir, sphere, member):
    ds = NemohEngine().open(sphere_dir / member).dataset
    np.testing.assert_array_equal(ds.excitation.values, sphere.excitation.values)


def test_real_cylinder_lowercase_folders_and_depth(data_dir):
    """The cylinder case uses ``mesh/`` and ``results/``, depth 3 m and no Mechanics/ (C44 < 0 with ZG = 0,
    formats.md §5.4: imported as written)."""
    ds = NemohEngine().open(data_dir / "hydro/real/wecsim/nemoh_v3.0.2/cylinder").dataset
    assert ds.attrs["water_depth"] == 3.0 and ds.attrs["source_stiffness_file"] == "KH.dat"
    np.testing.assert_allclose(ds.hydrostatic_stiffness.values[3, 3], -0.6326667e3)
    assert ds.sizes["omega"] == 525


def test_nemoh_v2_frequency_line(small_sphere):
    """v2 writes ``NW WMIN WMAX`` (3 numbers) where v3 writes ``TYPE NW MIN MAX``."""
    cal = small_sphere / "Nemoh.cal"
    cal.write_text(cal.read_text().replace("1   20\t0.02\t0.4", "20\t0.02\t0.4"))
    ds = NemohEngine().open(small_sphere).dataset
    assert ds.attrs["source_solver"] == "Nemoh v2" and ds.sizes["omega"] == 20


def test_frequency_unit_from_header(small_sphere):
    """``VARIABLES="f (Hz)"`` → ω = 2πf."""
    reference = NemohEngine().open(small_sphere).dataset
    for name in ("RadiationCoefficients.tec", "ExcitationForce.tec"):
        path = small_sphere / "Results" / name
        lines = path.read_text().splitlines()
        out = ['VARIABLES="f (Hz)"' if ln.startswith("VARIABLES") else
               (f"  {float(ln.split()[0]) / (2 * np.pi):.10E} " + " ".join(ln.split()[1:])
                if ln.startswith("  ") else ln) for ln in lines]
        path.write_text("\n".join(out) + "\n")
    ds = NemohEngine().open(small_sphere).dataset
    np.testing.assert_allclose(ds.omega, reference.omega, rtol=1e-9)


def test_phase_moved_from_wave_point(small_sphere):
    """With XEFF = 3 m the file's phases refer to the wave at x = 3; seakeep refers them to the rotation
    point x = 0: X_ref = X_eff · exp(+i k (x_ref − x_eff) cos β), k from ω² = g k tanh(k h)."""
    reference = NemohEngine().open(small_sphere).dataset
    cal = small_sphere / "Nemoh.cal"
    cal.write_text("\n".join("3. 0. ! XEFF YEFF" if "XEFF" in ln else ln for ln in cal.read_text().splitlines()))
    ds = NemohEngine().open(small_sphere).dataset
    k = seakeep_core.conventions.wavenumber(ds.omega.values, 50.0, 9.81)
    expected = reference.excitation.values * np.exp(1j * k * (0.0 - 3.0))[None, :, None, None]
    np.testing.assert_allclose(ds.excitation.values, expected, rtol=1e-12)


@pytest.mark.parametrize("strict", [True, False])
def test_two_bodies(tmp_path, box_ref, nemoh_writer, strict):
    """Two uncoupled barges (body 2 scaled ×2): body= selects the block; no body= lists the bodies."""
    root = nemoh_writer(tmp_path, box_ref, (1.0, 2.0), strict=strict)
    options = {} if strict else SI
    with pytest.raises(HydroDBError, match="choose one with body="):
        NemohEngine().open(root, **options)
    ds = NemohEngine().open(root, body=2 if strict else "b1", **options).dataset
    close(ds.added_mass[0], 2 * box_ref["added_mass"][1:-1])
    close(ds.excitation[0], 2 * np.conj(box_ref["excitation_force"][1:-1]))
    close(ds.hydrostatic_stiffness, 2 * box_ref["hydrostatic_stiffness"])


def test_guess_can_open(data_dir, sphere_dir, tmp_path):
    eng = NemohEngine()
    lenient = data_dir / "hydro/generated/box_barge/nemoh_like"
    for yes in (sphere_dir, sphere_dir / "Nemoh.cal", sphere_dir / "Results/RadiationCoefficients.tec", lenient):
        assert eng.guess_can_open(yes)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for no in (tmp_path, tmp_path / "missing", sphere_dir / "Mesh/KH.dat", "\0bad"):
            assert eng.guess_can_open(no) is False


def test_registered_through_the_entry_point():
    assert seakeep_core.default_registry().get("hydrodb_engine", "nemoh") is NemohEngine


def test_origin_and_gravity_terms(sphere_dir, sphere):
    """KH.dat uses the mesher's CoG (Hydrostatics.dat ZG = −2): hydrostatics_gravity "included"; origin=
    shifts the points into ship axes and leaves the coefficients unchanged."""
    assert sphere.attrs["hydrostatics_gravity"] == "included"
    np.testing.assert_allclose(sphere.attrs["hydrostatics_cog"], [0, 0, -2])
    moved = NemohEngine().open(sphere_dir, origin=(1.0, 0.0, 0.0)).dataset
    np.testing.assert_allclose(moved.attrs["reference_point"], [1, 0, -2])
    np.testing.assert_allclose(moved.attrs["center_of_buoyancy"], [1, 0, -1.874])
    np.testing.assert_allclose(moved.attrs["hydrostatics_cog"], [1, 0, -2])
    np.testing.assert_array_equal(moved.excitation.values, sphere.excitation.values)
