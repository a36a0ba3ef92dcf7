"""Tiny Capytaine computations through ``compute_hull_file``, checked against independent references.

References
----------
- ``shared/data/hydro/generated/box_barge/box_barge_reference.npz`` (README there): Capytaine 3.0.0 on the
  same 20 × 8 × 2 m box with the same 1 m panels, rotation centre on the waterline at midship, in
  Capytaine's e^{−iωt} convention. Its lid (generated at z = −0.01 m) has no measurable effect: our
  lid-free run reproduces it to ~1e-5, so the comparison is made without a lid, tolerance 1e-3.
- Hydrostatics of a box (exact): C33 = ρgLB, C44 = ρg(LB³/12 − ∇T/2), C55 = ρg(BL³/12 − ∇T/2) about the
  waterline at midship; the reference's C44/(ρg) = 520 is Capytaine's one-point panel quadrature.
- Long waves (Newman 1977, *Marine Hydrodynamics* §6.17): the body follows the wave, heave RAO → 1,
  i.e. F3 → C33 − ω²(m + A33) with m = ρ∇.
- Irregular frequencies of a box with the source method: the interior Dirichlet eigenvalues
  ω² = g k coth(kT), k = π√((m/L)² + (n/B)²); the first (1,1) is 2.454 rad/s for this box.
"""

from __future__ import annotations

import sys

import numpy as np
import pytest
import xarray as xr

from seakeep_core import AnalysisFileError, HydroDB, PluginError, SeakeepWarning, is_seakeep_netcdf

pytest.importorskip("capytaine")

from seakeep_capytaine._compute import compute_hull_file, compute_hydrodb
from seakeep_capytaine._hullfile import load_hull_file

RHO, G = 1025.0, 9.81
L, B, T = 20.0, 8.0, 2.0

BOX = f"""
[hull]
kind = "box"
length = {L}
beam = {B}
draft = {T}
[mesh]
panel_size = 1.0
MESH
[frequencies]
FREQ
[body]
reference_point = [10.0, 0.0, 2.0]
"""


def compute(tmp_path, name, freq, mesh="", **kwargs):
    path = tmp_path / f"{name}.toml"
    if "[headings]" not in freq:
        freq += "\n[headings]\nstep_deg = 45"
    path.write_text(BOX.replace("FREQ", freq).replace("MESH", mesh))
    out = compute_hull_file(path, **kwargs)
    return out, HydroDB.from_netcdf_dataset(xr.open_dataset(out)).validate()


@pytest.fixture(scope="module")
def box(tmp_path_factory):
    calls = []
    out, db = compute(tmp_path_factory.mktemp("box"), "box", "omega = [0.05, 0.3, 0.7]", "lid = false",
                      progress=lambda done, total: calls.append((done, total)))
    return out, db, calls


def test_writes_seakeep_netcdf_with_progress(box):
    out, db, calls = box
    assert out.name == "box.nc" and out.is_file()
    assert not list(out.parent.glob(".*.part"))
    # 3 frequencies x (6 radiation + 5 diffraction) + A(0) and A(inf): 6 radiation problems each, reported
    # before the solve and after each batch of whole frequencies
    assert calls[0] == (0, 45) and calls[-1] == (45, 45) and len(calls) <= 6
    done = [d for d, _ in calls]
    assert done == sorted(done) and set(done) <= {0, 11, 22, 33, 39, 45}
    assert int(db.dataset.attrs["source_compute_jobs"]) >= 1
    ds = db.dataset
    np.testing.assert_allclose(db.omega, [0.05, 0.3, 0.7])
    np.testing.assert_allclose(np.rad2deg(db.heading), [0, 45, 90, 135, 180])
    assert ds.attrs["source_engine"] == "capytaine" and ds.attrs["hydrostatics_gravity"] == "excluded"
    for name in ("added_mass_inf", "added_mass_zero", "froude_krylov", "diffraction"):
        assert name in ds
    np.testing.assert_allclose(ds["froude_krylov"] + ds["diffraction"], ds["excitation"], rtol=1e-12)


class _Problem:
    body = None  # one body: _chunks groups problems by (body, frequency)

    def __init__(self, omega):
        self.omega = omega


@pytest.mark.parametrize("n_jobs", [1, 2, 3])
def test_batches_hold_whole_frequencies_for_every_process(n_jobs):
    """About 10 progress reports; a frequency (sharing Capytaine's cached LU factors) is never split and
    every batch but the last holds a multiple of n_jobs frequencies."""
    from seakeep_capytaine._compute import _chunks

    problems = [_Problem(w) for w in np.repeat(np.linspace(0.1, 3.0, 53), 31)]
    batches = _chunks(problems, n_jobs)
    assert [p for b in batches for p in b] == problems
    per_batch = [len({p.omega for p in b}) for b in batches]
    assert all(n % n_jobs == 0 for n in per_batch[:-1]) and 6 <= len(batches) <= 12
    omegas = [{p.omega for p in b} for b in batches]
    assert all(a.isdisjoint(b) for i, a in enumerate(omegas) for b in omegas[i + 1:])


def test_particulars_and_hydrostatics_are_exact_for_a_box(box):
    _, db, _ = box
    attrs = db.dataset.attrs
    assert (attrs["lpp"], attrs["beam"], attrs["draft"]) == (L, B, T)
    assert attrs["displacement_volume"] == pytest.approx(L * B * T, rel=1e-12)
    assert attrs["waterplane_area"] == pytest.approx(L * B, rel=1e-12)
    np.testing.assert_allclose(attrs["center_of_buoyancy"], [10.0, 0.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(attrs["center_of_flotation"], [10.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(db.reference_point, [10.0, 0.0, 2.0])
    c = db.dataset["hydrostatic_stiffness"].values / (RHO * G)
    volume = L * B * T
    assert c[2, 2] == pytest.approx(L * B, rel=1e-12)
    assert c[3, 3] == pytest.approx(L * B**3 / 12 - volume * T / 2, rel=1e-12)    # 533.3, not 520
    assert c[4, 4] == pytest.approx(B * L**3 / 12 - volume * T / 2, rel=1e-12)


def reference_comparison(db, ref, frequencies):
    ds = db.dataset
    for w in frequencies:
        i, j = int(np.argmin(abs(ref["omega"] - w))), int(np.argmin(abs(db.omega - w)))
        for name in ("added_mass", "radiation_damping"):
            ours, theirs = ds[name].values[0, j], ref[name][i]
            scale = np.abs(np.diag(theirs)).max()
            np.testing.assert_allclose(ours, theirs, atol=1e-3 * scale, err_msg=f"{name} at {w} rad/s")
        # e^{−iωt} → e^{+iωt}: ours is the complex conjugate; both headings 0, 45, ..., 180 deg
        theirs = np.conj(ref["excitation_force"][i])
        error = np.abs(ds["excitation"].values[0, j] - theirs) / np.abs(theirs).max(axis=0)
        assert error.max() < 1e-3, f"excitation at {w} rad/s: relative error {error.max():.2g}"


def test_matches_box_barge_reference(box, data_dir):
    _, db, _ = box
    ref = np.load(data_dir / "hydro" / "generated" / "box_barge" / "box_barge_reference.npz")
    reference_comparison(db, ref, (0.3, 0.7))
    for name, k in (("added_mass_zero", 0), ("added_mass_inf", -1)):
        assert np.isinf(ref["omega"][-1]) and ref["omega"][0] == 0
        theirs = ref["added_mass"][k]
        np.testing.assert_allclose(db.dataset[name].values[0], theirs, atol=1e-3 * np.abs(np.diag(theirs)).max())


def test_coarse_mesh_asymmetry_is_reported_not_fixed(tmp_path, data_dir):
    # At 1.5 rad/s Capytaine's B24 and B42 on this 1 m mesh differ by 13 % (the reference has the same:
    # -1.23e5 vs -1.07e5), beyond HydroDB.validate's tolerance; 0.5 m panels bring it to 5 %.
    path = tmp_path / "coarse.toml"
    path.write_text(BOX.replace("FREQ", "omega = [1.5]\nzero = false\ninfinite = false\n[headings]\n"
                                        "step_deg = 45").replace("MESH", "lid = false"))
    db = compute_hydrodb(load_hull_file(path))
    ref = np.load(data_dir / "hydro" / "generated" / "box_barge" / "box_barge_reference.npz")
    reference_comparison(db, ref, (1.5,))
    with pytest.warns(SeakeepWarning, match=r"radiation_damping is not symmetric.*written as computed.*panel_size"):
        written = compute_hull_file(path)
    saved = HydroDB.from_netcdf_dataset(xr.open_dataset(written)).dataset["radiation_damping"].values[0, 0]
    assert saved[1, 3] != pytest.approx(saved[3, 1], rel=0.05)  # written as computed, not symmetrised


def test_long_wave_limit_heave_follows_the_wave(box):
    _, db, _ = box
    ds = db.dataset
    w = db.omega[0]
    f3 = ds["excitation"].values[0, 0, :, 2]
    a33, b33 = ds["added_mass"].values[0, 0, 2, 2], ds["radiation_damping"].values[0, 0, 2, 2]
    c33 = ds["hydrostatic_stiffness"].values[2, 2]
    mass = RHO * L * B * T
    assert np.abs(f3) / c33 == pytest.approx(np.ones(5), abs=3e-3)       # ρ g A_wp, observed 0.9981
    np.testing.assert_allclose(np.abs(f3), c33 - w**2 * (mass + a33), rtol=2e-4)
    rao = f3 / (c33 - w**2 * (mass + a33) + 1j * w * b33)
    np.testing.assert_allclose(np.abs(rao), 1.0, atol=2e-4)
    # phase: in phase with the wave crest at the reference point (e^{+iωt})
    np.testing.assert_allclose(np.angle(rao), 0.0, atol=2e-2)


@pytest.fixture(scope="module")
def near_irregular(tmp_path_factory):
    """Heave damping B33 at 2.40, 2.46 and 2.52 rad/s without and with the lid (not validated)."""
    path = tmp_path_factory.mktemp("irregular") / "box.toml"
    out = {}
    for lid in ("false", "true"):
        path.write_text(BOX.replace("FREQ", "omega = [1.5, 2.40, 2.46, 2.52]\nzero = false\ninfinite = false\n"
                                            "[headings]\nheading_deg = [90.0]").replace("MESH", f"lid = {lid}"))
        out[lid == "true"] = compute_hydrodb(load_hull_file(path)).dataset
    return out


def test_lid_removes_the_first_irregular_frequency(near_irregular):
    k = np.pi * np.hypot(1 / L, 1 / B)
    w_irr = np.sqrt(G * k / np.tanh(k * T))
    assert w_irr == pytest.approx(2.454, abs=1e-3)
    # without the lid the heave damping turns negative (energy created) next to ω_irr
    bare = near_irregular[False]["radiation_damping"].values[0, 1:, 2, 2]
    assert bare[1] < 0 < bare[0]
    # with it, B33 decreases smoothly through ω_irr (observed within 0.3 % of linear interpolation)
    b33 = near_irregular[True]["radiation_damping"].values[0, 1:, 2, 2]
    assert np.all(np.diff(b33) < 0)
    assert b33[1] == pytest.approx((b33[0] + b33[2]) / 2, rel=0.01)


def test_lid_barely_changes_regular_frequencies(near_irregular):
    # away from ω_irr the lid changes A and B by less than the mesh does (1 m vs 0.5 m panels: up to
    # 3 % for these 1 m panels in B44 at 1.5 rad/s, shrinking under refinement)
    for name in ("added_mass", "radiation_damping"):
        bare_d = np.diag(near_irregular[False][name].values[0, 0])
        lid_d = np.diag(near_irregular[True][name].values[0, 0])
        np.testing.assert_allclose(lid_d, bare_d, rtol=0.04)


def test_invalid_hull_file_fails_before_computing(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(BOX.replace("FREQ", "omega = [-1.0]").replace("MESH", ""))
    with pytest.raises(AnalysisFileError, match=r"omega = \[-1.0\]: expected values > 0"):
        compute_hull_file(path)
    assert not (tmp_path / "bad.nc").exists()


def test_missing_capytaine_is_a_plugin_error(tmp_path, monkeypatch):
    path = tmp_path / "box.toml"
    path.write_text(BOX.replace("FREQ", "omega = [1.0]").replace("MESH", ""))
    monkeypatch.setitem(sys.modules, "capytaine", None)
    with pytest.raises(PluginError, match=r"pip install 'seakeep\[capytaine\]'"):
        compute_hull_file(path)


def test_out_argument_shallow_water_and_mass_matrix(tmp_path):
    path = tmp_path / "box.toml"
    body = "cog = [10.0, 0.0, 3.0]\nmass = 3.28e5\nradii_of_gyration = [3.0, 6.0, 6.5]\n"
    path.write_text(BOX.replace("FREQ", "omega = [0.8]\nzero = false\ninfinite = false")
                    .replace("MESH", "lid = false").replace("[body]\n", "[body]\n" + body)
                    + "[environment]\nwater_depth = 10.0\n")
    out = compute_hull_file(path, out=tmp_path / "sub" / "other.nc")
    assert out == tmp_path / "sub" / "other.nc"
    db = HydroDB.from_netcdf_dataset(xr.open_dataset(out)).validate()
    assert db.water_depth == 10.0 and "added_mass_inf" not in db.dataset
    # rigid-body mass matrix about the reference point (10, 0, 2): r = G − R = (0, 0, 1) m, so
    # M15 = m z, M24 = −m z, M44 = m (kxx² + z²), M55 = m (kyy² + z²), M66 = m kzz²
    m = db.dataset["mass_matrix"].values
    mass, z = 3.28e5, 1.0
    np.testing.assert_allclose(np.diag(m), mass * np.array([1, 1, 1, 9 + z**2, 36 + z**2, 6.5**2]), rtol=1e-12)
    assert m[0, 4] == pytest.approx(mass * z) and m[1, 3] == pytest.approx(-mass * z)


def test_out_file_seakeep_did_not_write_is_refused_before_computing(tmp_path, monkeypatch, capsys):
    """``hydro compute --out`` never replaces a user's file (issue 9 §2): exit 2 at once, file intact;
    ``--overwrite`` replaces it (a seakeep netCDF is replaced without it: tests/core/test_outdir.py)."""
    import seakeep_capytaine._compute as compute_module

    from seakeep_core.cli import main

    path = tmp_path / "box.toml"
    path.write_text(BOX.replace("FREQ", "omega = [0.8]\nzero = false\ninfinite = false").replace("MESH", "lid = false"))
    user = tmp_path / "user.nc"
    user.write_bytes(b"someone's database")
    monkeypatch.setattr(compute_module, "compute_hydrodb", lambda *a, **k: pytest.fail("computed before refusing"))
    assert main(["hydro", "compute", str(path), "--out", str(user), "--quiet"]) == 2
    assert "user.nc is an existing file, which seakeep did not write" in capsys.readouterr().err
    assert user.read_bytes() == b"someone's database"
    monkeypatch.undo()
    assert main(["hydro", "compute", str(path), "--out", str(user), "--quiet", "--overwrite"]) == 0
    assert is_seakeep_netcdf(user) and HydroDB.from_netcdf_dataset(xr.open_dataset(user)).validate()
