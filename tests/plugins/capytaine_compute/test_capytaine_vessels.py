"""The shipped example vessels (examples/vessels/): databases, hull files, loading conditions, physics.

Requirements checked (issue 3 §6): each database opens with ``HydroDB.from_netcdf_dataset``, validates,
has ≥ 40 frequencies reaching ω ≥ 3 rad/s (issue 9 §5: the spectra of the examples carry energy up to
there), headings every ≤ 15° over 0–180°, and is < 5 MB; its README gives the command that regenerates it.
The barge's frequency-banded database records its band-join check (``source_band_joins``): A, B, |F| of the
2.5 m and 1.2 m meshes at 1.6 rad/s within the hull file's ``band_tolerance``. Physics:
- long waves: the heave RAO tends to 1 (Newman 1977, *Marine Hydrodynamics* §6.17), checked at the
  lowest frequency (ω = 0.1 rad/s, λ ≥ 6 km) with the project's own equations of motion;
- no irregular-frequency or solver spikes: every diagonal A_ii(ω), B_ii(ω) stays within 2 % of its peak of
  the median of its neighbours, and B_ii ≥ −1.5e-3 of its peak (radiated energy, up to the noise of the
  barge's tiny roll damping at 3 rad/s) — the first barge database, with a lid
  too close to the free surface, failed both (B44 dipped to −30 % of its peak at 1.75 rad/s);
- loading conditions consistent with the hydrostatics: mass = ρ∇, LCG = LCB, GM = KM − KG with KM from
  the database's buoyancy stiffness (C44 = ρg∇(KM − z_ref)).
The natural periods quoted in the READMEs are recomputed (undamped, uncoupled, about the COG:
C_ii = ω²(M_ii + A_ii(ω)) solved on the database's ω grid).
"""

from __future__ import annotations

import tomllib

import numpy as np
import pytest
import xarray as xr
from seakeep_capytaine._hullfile import load_hull_file

import seakeep_core
from seakeep_core import HydroDB, LoadingCondition
from seakeep_core.analysis import load_analysis

#: README values: natural periods [s] of heave, roll, pitch (undamped, uncoupled) and particulars
EXPECTED = {
    "barge": {"periods": (8.74, 15.61, 8.39), "lpp": 150.0, "beam": 40.0, "draft": 6.0, "volume": 36000.0},
    "monohull": {"periods": (6.16, 15.47, 6.08), "lpp": 120.0, "beam": 25.4 * 120 / 175, "draft": 9.5 * 120 / 175,
                 "volume": 7739.7},
}


@pytest.fixture(scope="module", params=sorted(EXPECTED))
def vessel(request, repo_root):
    name = request.param
    folder = repo_root / "examples" / "vessels" / name
    db = HydroDB.from_netcdf_dataset(xr.open_dataset(folder / f"{name}.nc"))
    loading_table = tomllib.loads((folder / "vessel.toml").read_text())["loading"]
    loading = LoadingCondition(**{k: v for k, v in loading_table.items() if k != "name"})
    return name, folder, db, loading


def test_database_meets_the_requirements(vessel):
    name, folder, db, _ = vessel
    assert (folder / f"{name}.nc").stat().st_size < 5e6
    db.validate()
    assert db.omega.size >= 40
    assert db.omega.max() >= 3.0 - 1e-9
    heading_deg = np.rad2deg(db.heading)
    assert heading_deg[0] == 0 and heading_deg[-1] == pytest.approx(180.0)
    assert np.max(np.diff(heading_deg)) <= 15.0
    attrs = db.dataset.attrs
    assert attrs["source_engine"] == "capytaine" and attrs["hydrostatics_gravity"] == "excluded"
    expected = EXPECTED[name]
    for key in ("lpp", "beam", "draft"):
        assert attrs[key] == pytest.approx(expected[key], rel=1e-6)
    assert attrs["displacement_volume"] == pytest.approx(expected["volume"], rel=1e-3)
    for key in ("waterplane_area", "center_of_buoyancy", "center_of_flotation"):
        assert key in attrs


def test_readme_and_hull_file_regenerate_the_database(vessel):
    name, folder, db, _ = vessel
    readme = (folder / "README.md").read_text()
    assert f"seakeep hydro compute examples/vessels/{name}/hull.toml" in readme
    spec = load_hull_file(folder / "hull.toml")
    assert spec.output == folder / f"{name}.nc"
    np.testing.assert_allclose(spec.omega, db.omega, rtol=1e-12)
    np.testing.assert_allclose(spec.heading, db.heading, rtol=1e-12)


def test_band_join_is_within_the_hull_files_tolerance(vessel):
    """A banded database (the barge) records its band join within the hull file's tolerance; a one-mesh database
    (the monohull) records none."""
    _, folder, db, _ = vessel
    spec = load_hull_file(folder / "hull.toml")
    if not spec.mesh.bands:
        assert "source_band_joins" not in db.dataset.attrs
        return
    joins = db.dataset.attrs["source_band_joins"]
    assert joins.startswith(f"omega {spec.mesh.bands[0].omega_min:.4g} rad/s: A ")
    changes = [float(part.split()[1].rstrip("%")) / 100 for part in joins.split(": ", 1)[1].split(", ")]
    assert len(changes) == 3 and max(changes) <= spec.mesh.band_tolerance
    assert db.dataset.attrs["source_mesh_symmetry"].split(", ") == ["port_starboard+fore_aft"] * 2


def test_vessel_toml_is_a_valid_analysis_fragment(vessel):
    name, folder, db, loading = vessel
    analysis = load_analysis(folder / "vessel.toml")          # opens the database, builds every component
    assert analysis.hydrodb.dataset.attrs["lpp"] == db.attr("lpp")
    assert analysis.loading.mass == loading.mass
    labels = [r.key for r in analysis.responses]
    if name == "barge":   # seed 000: leg bending moments of the three legs, both axes
        assert sum(label.startswith("lbm_") for label in labels) == 6
    else:                 # bilge keels for Ikeda's roll damping
        assert any(d.name == "ikeda" and d.bk_length > 0 and d.bk_breadth > 0 for d in analysis.damping)


def test_loading_condition_is_consistent_with_the_hydrostatics(vessel):
    _, _, db, loading = vessel
    rho, g = db.rho, db.g
    volume = db.attr("displacement_volume")
    assert loading.mass == pytest.approx(rho * volume, rel=5e-4)
    assert loading.cog[0] == pytest.approx(db.attr("center_of_buoyancy")[0], abs=0.05)
    c44 = db.dataset["hydrostatic_stiffness"].values[3, 3]
    km = db.reference_point[2] + c44 / (rho * g * volume)
    assert loading.gmt == pytest.approx(km - loading.cog[2], abs=0.01)
    gmt, _ = loading.metacentric_heights(db)
    assert gmt == pytest.approx(loading.gmt)


def test_heave_rao_tends_to_one_in_long_waves(vessel):
    _, _, db, loading = vessel
    rao = seakeep_core.solve_motions(db, loading, omegas=db.omega[:1])
    heave = np.abs(rao.dof("heave").values).ravel()
    np.testing.assert_allclose(heave, 1.0, atol=2e-3)          # observed ≥ 0.9991 (barge), 0.9997 (monohull)


def test_no_spikes_in_added_mass_and_damping(vessel):
    _, _, db, _ = vessel
    for name in ("added_mass", "radiation_damping"):
        diag = np.diagonal(db.dataset[name].values[0], axis1=-2, axis2=-1)       # (omega, dof)
        peak = np.abs(diag).max(axis=0)
        neighbours = np.median(np.stack([diag[:-2], diag[1:-1], diag[2:]]), axis=0)
        jump = np.abs(diag[1:-1] - neighbours) / peak
        assert jump.max() < 0.02, f"{name}: jump {jump.max():.3g} of the peak"
        if name == "radiation_damping":
            # -1.5e-3: the barge's B44 at 3 rad/s is -1.08e-3 of its peak, numerical noise at that level (a
            # 1.5 m mesh gives +1e-3 there: README's convergence table); was -1e-3 with the database at 1.6 rad/s
            assert np.all(diag >= -1.5e-3 * peak)


def test_natural_periods_quoted_in_the_readme(vessel):
    name, _, db, loading = vessel
    # rigid-body transfer of the added mass to the COG: ξ_R = T ξ_G with T = [[I, −[r]×], [0, I]],
    # r = R − G, hence A_G = Tᵀ A_R T; the mass matrix about G is diagonal
    r = db.reference_point - loading.cog
    transfer = np.eye(6)
    transfer[:3, 3:] = -np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    added = transfer.T @ db.dataset["added_mass"].values[0] @ transfer
    mass = loading.mass_matrix(loading.cog, db.rho)
    stiffness = loading.restoring_matrix(db)
    for k, expected in zip((2, 3, 4), EXPECTED[name]["periods"], strict=True):
        f = stiffness[k, k] - db.omega**2 * (mass[k, k] + added[:, k, k])
        i = int(np.argmax(np.diff(np.sign(f)) != 0))
        w_n = db.omega[i] - f[i] * (db.omega[i + 1] - db.omega[i]) / (f[i + 1] - f[i])
        assert 2 * np.pi / w_n == pytest.approx(expected, abs=0.05), ("heave", "roll", "pitch")[k - 2]
