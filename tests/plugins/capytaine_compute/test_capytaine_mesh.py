"""Hull meshes against closed-form geometry and the S-175 offsets.

References
----------
- Box: ∇ = L B T, A_wp = L B, centre of buoyancy at half draft (exact for a planar-panel mesh).
- Wigley family (Journée 1992, TU Delft report 909; hulls/README.md), with ξ = 2x'/L, ζ = depth/T:
  y = (B/2)[(1 − ζ²)(1 − ξ²)(1 + a₂ξ² + a₄ξ⁴) + α ζ²(1 − ζ⁸)(1 − ξ²)⁴]. Integrating,
  ∇ = (L B T / 2)[(4/3)(2/3 + 2a₂/15 + 2a₄/35) + α (8/33)(256/315)],
  A_wp = L B (2/3 + 2a₂/15 + 2a₄/35); for a₂ = a₄ = α = 0: ∇ = (4/9) L B T, A_wp = (2/3) L B and
  KB = 5T/8 (∫ζ(1 − ζ²)dζ / ∫(1 − ζ²)dζ = 3/8 of the draft below the waterline).
  Flat panels inscribe the curved hull, so the error is second order in the panel size: the tests
  check the 4× error reduction of a 2× refinement, not only a tolerance.
- S-175 (shared/data/hulls/s175_offsets_seaway.csv): ∇ and A_wp by the trapezoid rule on the same
  offsets, computed independently in this test (the file header quotes 24016 m³ and 3152 m²), and
  the block coefficient 0.572 commonly quoted for the S-175 — marked *unverified* in that header,
  hence a named parameter with a loose 2 % tolerance.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("capytaine")

from seakeep_capytaine._hullfile import load_hull_file, read_offsets
from seakeep_capytaine._mesh import build_hull_mesh, wigley_half

#: Commonly quoted S-175 block coefficient at T = 9.5 m (unverified, see module docstring).
S175_CB_QUOTED = 0.572
S175_LPP, S175_BEAM, S175_DRAFT = 175.0, 25.4, 9.5


def hull_file(tmp_path, hull: str, mesh: str = "", body: str = "") -> object:
    path = tmp_path / "hull.toml"
    path.write_text(f"[hull]\n{hull}\n[mesh]\n{mesh}\n[frequencies]\nomega = [1.0]\n[body]\n{body}\n")
    return load_hull_file(path)


def wigley_volume(length, beam, draft, a2=0.0, a4=0.0, alpha=0.0):
    return length * beam * draft / 2 * ((4 / 3) * (2 / 3 + 2 * a2 / 15 + 2 * a4 / 35)
                                        + alpha * (8 / 33) * (256 / 315))


def wigley_waterplane(length, beam, a2=0.0, a4=0.0):
    return length * beam * (2 / 3 + 2 * a2 / 15 + 2 * a4 / 35)


def test_box_geometry_is_exact(tmp_path):
    spec = hull_file(tmp_path, 'kind = "box"\nlength = 20.0\nbeam = 8.0\ndraft = 2.0',
                     "panel_size = 1.0", "reference_point = [10.0, 0.0, 2.0]")
    mesh = build_hull_mesh(spec)
    hull = mesh.hull
    np.testing.assert_allclose(mesh.origin, [10.0, 0.0, 2.0])
    # all three divergence-theorem estimates agree only with outward normals on every patch
    np.testing.assert_allclose(hull.volumes, [320.0] * 3, rtol=1e-12)
    assert hull.waterplane_area == pytest.approx(160.0, rel=1e-12)
    np.testing.assert_allclose(np.asarray(hull.center_of_buoyancy) + mesh.origin, [10.0, 0.0, 1.0], atol=1e-12)
    # 1 m panels: 20 x 4 bottom + 20 x 2 side + 2 x (4 x 2) ends, per side
    assert hull.nb_faces == 2 * (80 + 40 + 16)
    assert (mesh.lpp, mesh.beam, mesh.draft) == (20.0, 8.0, 2.0)


@pytest.mark.parametrize(("a2", "a4", "alpha"), [(0.0, 0.0, 0.0), (0.2, 0.0, 1.0), (0.6, 1.0, 1.0)])
def test_wigley_volume_converges_to_closed_form(a2, a4, alpha):
    import capytaine as cpt

    length, beam, draft = 100.0, 10.0, 6.25
    exact = wigley_volume(length, beam, draft, a2, a4, alpha)
    errors = []
    for nx, nz in ((30, 6), (60, 12)):
        vertices, faces, _ = wigley_half(length, beam, draft, panel_size=1.0, nx=nx, nz=nz, a2=a2, a4=a4,
                                         alpha=alpha)
        half = cpt.Mesh(vertices - [0.0, 0.0, draft], faces, auto_check=False)
        hull = cpt.ReflectionSymmetricMesh(half, plane="xOz")
        errors.append(hull.volume / exact - 1)
        assert hull.waterplane_area == pytest.approx(wigley_waterplane(length, beam, a2, a4), rel=2e-3)
    # inscribed flat panels: volume too small, error O(h²) (observed ratio 3.9-4.0)
    assert errors[0] < errors[1] < 0
    assert 3.5 < errors[0] / errors[1] < 4.5
    assert abs(errors[1]) < 5e-3


def test_parabolic_wigley_particulars_and_lid(tmp_path):
    spec = hull_file(tmp_path, 'kind = "wigley"\nlength = 100.0\nbeam = 10.0\ndraft = 6.25',
                     "nx = 60\nnz = 12\nlid_z = -0.0625\nlid_panel_size = 2.0")
    mesh = build_hull_mesh(spec)
    hull = mesh.hull
    assert hull.volume == pytest.approx(4 / 9 * 100 * 10 * 6.25, rel=2.5e-3)     # O(h²), observed 1.9e-3
    assert hull.waterplane_area == pytest.approx(2 / 3 * 100 * 10, rel=3e-4)     # observed 2.0e-4
    kb = hull.center_of_buoyancy[2] + mesh.origin[2]
    assert kb == pytest.approx(5 / 8 * 6.25, rel=2e-3)                           # observed 1.1e-3
    lid = mesh.lid
    # lid: horizontal at z = -0.0625 m, normals down, covering the section of the hull at that height
    # inset by the gap g = 0.2 m (0.1 x lid panel): with Y = (B/2)(1 - ζ²) the half-breadth there and
    # a = √(1 - g/Y), its area is 2 L a (Y - Y a²/3 - g)
    np.testing.assert_allclose(lid.faces_centers[:, 2], -0.0625, atol=1e-12)
    assert np.all(lid.faces_normals[:, 2] < -0.999)
    big_y, gap = 5.0 * (1 - (0.0625 / 6.25) ** 2), 0.2
    a = np.sqrt(1 - gap / big_y)
    assert lid.faces_areas.sum() == pytest.approx(2 * 100 * a * (big_y - big_y * a**2 / 3 - gap), rel=1e-3)
    assert np.max(np.abs(lid.vertices[:, 1])) <= big_y - gap + 1e-9


def trapezoid_hydrostatics(stations, draft):
    """∇ and A_wp by the trapezoid rule on the offsets (sections in z, then along x)."""
    xs, areas, breadths = [], [], []
    for x, z, y in stations:
        xs.append(x)
        if z[0] >= draft:
            areas.append(0.0)
            breadths.append(0.0)
            continue
        zz = np.r_[z[z < draft], draft]
        yy = np.r_[y[z < draft], np.interp(draft, z, y)]
        areas.append(2 * np.trapezoid(yy, zz))
        breadths.append(2 * yy[-1])
    return np.trapezoid(areas, xs), np.trapezoid(breadths, xs)


def test_s175_offsets_mesh_matches_offsets_and_quoted_cb(tmp_path, data_dir):
    csv = data_dir / "hulls" / "s175_offsets_seaway.csv"
    spec = hull_file(tmp_path, f'kind = "offsets"\nfile = "{csv}"\ndraft = {S175_DRAFT}\nlpp = {S175_LPP}',
                     "panel_size = 3.0\nn_girth = 24\nlid = false")
    mesh = build_hull_mesh(spec)
    volume, waterplane = trapezoid_hydrostatics(read_offsets(csv), S175_DRAFT)
    assert volume == pytest.approx(24016, rel=5e-4)          # the file header's trapezoid value
    assert waterplane == pytest.approx(3152, rel=5e-4)
    # PCHIP between stations vs straight lines, girth chords at the bilge: observed +0.1 % / +0.3 %
    assert mesh.hull.volume == pytest.approx(volume, rel=5e-3)
    assert mesh.hull.waterplane_area == pytest.approx(waterplane, rel=5e-3)
    assert mesh.beam == pytest.approx(S175_BEAM, rel=1e-9)
    cb = mesh.hull.volume / (S175_LPP * S175_BEAM * S175_DRAFT)
    assert cb == pytest.approx(S175_CB_QUOTED, rel=0.02)
    # LCB 1.46 % Lpp aft of midship by the trapezoid rule on these offsets (file header), KB 5.21 m
    lcb = np.asarray(mesh.hull.center_of_buoyancy) + mesh.origin
    assert (lcb[0] - S175_LPP / 2) / S175_LPP == pytest.approx(-0.0146, abs=1e-3)
    assert lcb[2] == pytest.approx(5.21, abs=0.03)


def test_scaled_offsets_scale_the_volume_by_the_cube(tmp_path, data_dir):
    csv = data_dir / "hulls" / "s175_offsets_seaway.csv"
    scale = 120 / 175
    full = hull_file(tmp_path, f'kind = "offsets"\nfile = "{csv}"\ndraft = 9.5',
                     "panel_size = 5.0\nn_girth = 10\nlid = false")
    small = hull_file(tmp_path, f'kind = "offsets"\nfile = "{csv}"\ndraft = {9.5 * scale}\nscale = {scale}',
                      f"panel_size = {5.0 * scale}\nn_girth = 10\nlid = false")
    # the same mesh topology scaled geometrically: exact similarity ∇ ∝ s³, A_wp ∝ s²
    small_mesh, full_mesh = build_hull_mesh(small), build_hull_mesh(full)
    assert small_mesh.hull.volume == pytest.approx(full_mesh.hull.volume * scale**3, rel=1e-9)
    assert small_mesh.hull.waterplane_area == pytest.approx(full_mesh.hull.waterplane_area * scale**2, rel=1e-9)
    assert small_mesh.lpp == pytest.approx(120.0)


def test_offsets_with_an_immersed_end_station_get_a_closed_cap(tmp_path):
    # a prismatic hull given by two identical rectangular stations: the mesh must be closed by caps
    csv = tmp_path / "prism.csv"
    rows = ["x,z,y"] + [f"{x},{z},{y}" for x in (0.0, 10.0) for z, y in ((0.0, 0.0), (0.0, 2.0), (3.0, 2.0))]
    csv.write_text("\n".join(rows) + "\n")
    spec = hull_file(tmp_path, 'kind = "offsets"\nfile = "prism.csv"\ndraft = 1.5', "panel_size = 0.5")
    hull = build_hull_mesh(spec).hull
    np.testing.assert_allclose(hull.volumes, [10.0 * 4.0 * 1.5] * 3, rtol=1e-12)
    assert hull.waterplane_area == pytest.approx(40.0, rel=1e-12)
