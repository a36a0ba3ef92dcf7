"""The ``capytaine`` engine on Capytaine 3.0.0 netCDF (box barge), Capytaine 2.3.1 netCDF (WEC-Sim sphere)
and in-memory datasets.

References: ``box_barge_reference.npz`` — the arrays the netCDF was written from (formats.md §11),
so agreement is to float64 round-off (rtol 1e-12); Capytaine's conventions (formats.md §6):
e^{−iωt}, ``wave_direction`` = propagation direction (0 → +x), phases relative to the wave at the
origin; seakeep's (DESIGN.md §2): e^{+iωt}, phase relative to the wave at the reference point.
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import xarray as xr
from seakeep_capytaine import CapytaineEngine, from_capytaine_dataset

import seakeep_core
from seakeep_core import HydroDBError, SeakeepWarning, open_hydrodb

EXACT = {"rtol": 1e-12, "atol": 0.0}
# The box barge's coarse-mesh damping is asymmetric beyond HydroDB.validate()'s 5 % (B sway–roll 18.6 %,
# test_engine_physics), so the box-barge databases here are built with validate=False.


@pytest.fixture(scope="module")
def nc_path(data_dir):
    return data_dir / "hydro/generated/box_barge/box_barge.nc"


@pytest.fixture(scope="module")
def raw(nc_path):
    """The netCDF as written by Capytaine (complex split on a ``complex`` dimension)."""
    with xr.open_dataset(nc_path) as ds:
        return ds.load()


@pytest.fixture(scope="module")
def barge(nc_path):
    return open_hydrodb(nc_path, validate=False).dataset


@pytest.fixture(scope="module")
def box_ref(data_dir):
    with np.load(data_dir / "hydro/generated/box_barge/box_barge_reference.npz") as z:
        return {k: z[k] for k in z.files}


def merged(ds: xr.Dataset) -> xr.Dataset:
    """What ``fill_dataset`` returns in memory: complex variables, no ``complex`` dimension."""
    out = ds.copy()
    for name in [n for n in ds.data_vars if "complex" in ds[n].dims]:
        out[name] = ds[name].sel(complex="re") + 1j * ds[name].sel(complex="im")
    return out.drop_dims("complex")


def test_netcdf_matches_reference(barge, box_ref):
    """Finite ω rows → omega; ω = 0 → added_mass_zero; ω = ∞ → added_mass_inf; X conjugated."""
    np.testing.assert_allclose(barge.omega, box_ref["omega"][1:-1], **EXACT)
    np.testing.assert_allclose(barge.added_mass[0], box_ref["added_mass"][1:-1], **EXACT)
    np.testing.assert_allclose(barge.radiation_damping[0], box_ref["radiation_damping"][1:-1], **EXACT)
    np.testing.assert_allclose(barge.added_mass_zero[0], box_ref["added_mass"][0], **EXACT)
    np.testing.assert_allclose(barge.added_mass_inf[0], box_ref["added_mass"][-1], **EXACT)
    np.testing.assert_allclose(barge.excitation[0], np.conj(box_ref["excitation_force"][1:-1]), **EXACT)
    np.testing.assert_allclose(barge.hydrostatic_stiffness, box_ref["hydrostatic_stiffness"], **EXACT)
    np.testing.assert_allclose(barge.mass_matrix, box_ref["inertia_matrix"], **EXACT)
    np.testing.assert_allclose(barge.froude_krylov + barge.diffraction, barge.excitation, rtol=1e-12)


def test_hull_particulars(barge):
    """20 × 8 × 2 m box (README): V = disp_mass/ρ = 320 m³, draught 2 m, COB (0, 0, −1) m,
    A_wp = C33/(ρg) = 160 m², COF at the rotation centre (0, 0)."""
    attrs = barge.attrs
    assert (attrs["displacement_volume"], attrs["draft"]) == (320.0, 2.0)
    np.testing.assert_allclose(attrs["center_of_buoyancy"], [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(attrs["waterplane_area"], 160.0, rtol=1e-9)
    np.testing.assert_allclose(attrs["center_of_flotation"], [0, 0], atol=1e-9)
    np.testing.assert_allclose(attrs["reference_point"], [0, 0, 0])
    assert attrs["source_solver"] == "Capytaine 3.0.0"


def test_in_memory_dataset_gives_the_same_database(raw, barge):
    db = from_capytaine_dataset(merged(raw), validate=False)
    xr.testing.assert_allclose(db.dataset.drop_attrs(), barge.drop_attrs())
    assert db.dataset.attrs["source_file"] == "<in-memory Capytaine dataset>"


def test_capytaine_own_merge(nc_path, barge):
    """With the optional capytaine package: its ``merge_complex_values`` output converts identically."""
    cio = pytest.importorskip("capytaine.io.xarray")
    with xr.open_dataset(nc_path) as ds:
        db = from_capytaine_dataset(cio.merge_complex_values(ds.load()), validate=False)
    np.testing.assert_allclose(db.dataset.excitation, barge.excitation, **EXACT)


def test_wave_direction_is_wrapped_to_heading(raw, barge):
    """Capytaine directions −π and π are the same heading π (mod 2π)."""
    shifted = raw.assign_coords(wave_direction=raw.wave_direction.values - np.array([0, 0, 0, 0, 2 * np.pi]))
    ds = from_capytaine_dataset(shifted, validate=False).dataset
    np.testing.assert_allclose(ds.heading, barge.heading, atol=1e-12)
    np.testing.assert_allclose(ds.excitation, barge.excitation, **EXACT)


def test_phase_moved_to_rotation_center(raw, barge):
    """Capytaine's phases refer to the wave at x = y = 0; with rotation_center x = 3 m seakeep's refer to
    the wave there: X_ref = X_0 · exp(+i k x_r cos β), k = ω²/g (deep water)."""
    moved = raw.assign_coords(rotation_center=("space_coordinate", [3.0, 0.0, 0.0]))
    ds = from_capytaine_dataset(moved, validate=False).dataset
    k = barge.omega.values ** 2 / 9.81
    factor = np.exp(1j * k[:, None] * 3.0 * np.cos(barge.heading.values)[None, :])
    np.testing.assert_allclose(ds.excitation[0], barge.excitation[0] * factor[..., None], rtol=1e-12)
    np.testing.assert_allclose(ds.attrs["reference_point"], [3, 0, 0])


def two_bodies(ds: xr.Dataset) -> xr.Dataset:
    """Two uncoupled copies ``a`` and ``b`` of the barge, ``b`` scaled ×2 (multi-body DOF names)."""
    dofs = [str(d) for d in ds.radiating_dof.values]
    names = [f"{b}__{d}" for b in ("a", "b") for d in dofs]
    out = {}
    for name, var in ds.data_vars.items():
        dims = var.dims
        if "influenced_dof" not in dims:
            out[name] = var
            continue
        if "radiating_dof" in dims:
            v = np.moveaxis(var.values, [dims.index("influenced_dof"), dims.index("radiating_dof")], [-2, -1])
            big = np.zeros((*v.shape[:-2], 12, 12))
            big[..., :6, :6], big[..., 6:, 6:] = v, 2 * v
            rest = [d for d in dims if d not in ("influenced_dof", "radiating_dof")]
            out[name] = ([*rest, "influenced_dof", "radiating_dof"], big)
        else:
            v = np.moveaxis(var.values, dims.index("influenced_dof"), -1)
            rest = [d for d in dims if d != "influenced_dof"]
            out[name] = ([*rest, "influenced_dof"], np.concatenate([v, 2 * v], axis=-1))
    coords = {k: c for k, c in ds.coords.items() if k not in ("influenced_dof", "radiating_dof")}
    return xr.Dataset(out, coords={**coords, "influenced_dof": names, "radiating_dof": names})


def test_multibody_selection(raw, barge):
    ds = two_bodies(raw)
    with pytest.raises(HydroDBError, match=r"several bodies \(a, b\); choose one with body=<name>"):
        from_capytaine_dataset(ds)
    with pytest.raises(HydroDBError, match="body='c' is not in the dataset"):
        from_capytaine_dataset(ds, body="c")
    b = from_capytaine_dataset(ds, body="b", validate=False).dataset
    np.testing.assert_allclose(b.added_mass, 2 * barge.added_mass, **EXACT)
    np.testing.assert_allclose(b.excitation, 2 * barge.excitation, **EXACT)
    np.testing.assert_allclose(b.hydrostatic_stiffness, 2 * barge.hydrostatic_stiffness, **EXACT)
    assert b.attrs["source_body"] == "b"


def test_real_capytaine_sphere_failed_frequencies(data_dir):
    """WEC-Sim's Capytaine 2.3.1 sphere has NaN results at ω = 0.02–0.06 rad/s and no rotation_center."""
    path = data_dir / "hydro/real/wecsim/capytaine/sphere/sphere_hydrodynamics.nc"
    with pytest.raises(HydroDBError, match=r"NaN excitation or radiation at omega = 0\.02, 0\.04, 0\.06 rad/s"):
        open_hydrodb(path)
    with pytest.warns(SeakeepWarning) as record:
        ds = open_hydrodb(path, drop_nan_frequencies=True).dataset
    text = " ".join(str(w.message) for w in record)
    assert "dropped 3 frequencies" in text and "no rotation_center" in text
    assert ds.sizes["omega"] == 417 and ds.omega.values[0] == 0.08
    assert ds.attrs["water_depth"] == 50.0 and ds.attrs["rho"] == 1000.0


def test_guess_can_open(nc_path, tmp_path, barge):
    eng = CapytaineEngine()
    assert eng.guess_can_open(nc_path)
    native = tmp_path / "native.nc"
    seakeep_core.HydroDB(barge).to_netcdf(native)
    assert not eng.guess_can_open(native)  # seakeep's own schema belongs to the netcdf engine
    (tmp_path / "junk.nc").write_bytes(b"\x00" * 10)
    for odd in (tmp_path / "junk.nc", tmp_path, tmp_path / "none.nc", "\0bad"):
        assert eng.guess_can_open(odd) is False


def test_compute_dispatches_to_the_compute_module(monkeypatch, tmp_path):
    """``compute`` lazily imports ``seakeep_capytaine._compute.compute_hull_file`` (the CLI's entry)."""
    compute = pytest.importorskip("seakeep_capytaine._compute")
    calls = []
    monkeypatch.setattr(compute, "compute_hull_file", lambda *a, **k: calls.append((a, k)) or "db")
    engine = seakeep_core.default_registry().get("hydrodb_engine", "capytaine")
    assert engine.compute("hull.toml", tmp_path / "o.nc", progress=print) == "db"
    assert calls == [(("hull.toml", tmp_path / "o.nc"), {"progress": print, "overwrite": False, "n_jobs": None})]


def test_registered_through_the_entry_point():
    assert seakeep_core.default_registry().get("hydrodb_engine", "capytaine") is CapytaineEngine


def test_origin_places_the_file_frame_in_ship_axes(nc_path, barge):
    """origin = position of Capytaine's origin in ship axes (x from the AP, z from the keel): points move,
    coefficients and phases (referred to the same physical point) do not. Capytaine's stiffness includes
    −m g (z_G − z_ref) for its center_of_mass, recorded as hydrostatics_gravity/cog."""
    assert barge.attrs["hydrostatics_gravity"] == "included"
    np.testing.assert_allclose(barge.attrs["hydrostatics_cog"], [0, 0, 0])
    moved = CapytaineEngine().open(nc_path, origin=(10.0, 0.0, 2.0)).dataset
    np.testing.assert_allclose(moved.attrs["reference_point"], [10, 0, 2])
    np.testing.assert_allclose(moved.attrs["center_of_buoyancy"], [10, 0, 1], atol=1e-12)
    np.testing.assert_allclose(moved.attrs["center_of_flotation"], [10, 0], atol=1e-9)
    np.testing.assert_allclose(moved.attrs["hydrostatics_cog"], [10, 0, 2])
    np.testing.assert_array_equal(moved.excitation.values, barge.excitation.values)
    with pytest.raises(HydroDBError, match="origin must be 3 finite numbers"):
        CapytaineEngine().open(nc_path, origin=(1.0, 2.0))


def test_reading_does_not_need_the_capytaine_package(nc_path):
    """capytaine is an optional extra: reading a file must not import it."""
    code = ("import sys; from seakeep_capytaine import CapytaineEngine; "
            f"CapytaineEngine().open({str(nc_path)!r}); print('capytaine' in sys.modules)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120)
    assert run.stdout.strip().splitlines()[-1] == "False"
