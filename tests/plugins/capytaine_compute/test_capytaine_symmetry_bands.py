"""Quarter meshes (port/starboard + fore/aft symmetry) and frequency-banded meshes of ``hydro compute``.

References
----------
- A second method, the half mesh: a fore/aft symmetric hull (box, Wigley) meshed as its forward quarter and
  reflected about midship (Capytaine's nested ``ReflectionSymmetricMesh``) is the same panel set as the half
  mesh reflected about the centre plane only; Capytaine's block-symmetric solve must then give the same A, B
  and F to rounding. Tolerance 1e-6 of each variable's largest magnitude (measured ~5e-16).
- The merged banded database is, band by band, exactly what one mesh gives at those frequencies: compared
  with separate single-mesh computations to 1e-9 relative.
- The band-join check is recomputed here from the two single-mesh databases with the definition of
  ``join_change`` (relative change of a diagonal A, B and of a DOF's largest |F| over headings).
"""

from __future__ import annotations

import warnings

import attrs
import numpy as np
import pytest

from seakeep_core import AnalysisFileError, SeakeepWarning

pytest.importorskip("capytaine")

from seakeep_capytaine._compute import compute_hydrodb
from seakeep_capytaine._hullfile import load_hull_file
from seakeep_capytaine._mesh import build_hull_mesh

HULL = """
[hull]
kind = "KIND"
length = 20.0
beam = 8.0
draft = 2.0
[mesh]
panel_size = 2.0
MESH
[frequencies]
FREQ
[headings]
step_deg = 45
[body]
reference_point = [XREF, 0.0, 2.0]
"""
VARIABLES = ("added_mass", "radiation_damping", "excitation", "added_mass_zero", "added_mass_inf")


def spec(tmp_path, kind="box", mesh="", freq="omega = [0.8, 1.6]", x_ref=10.0):
    path = tmp_path / "hull.toml"
    path.write_text(HULL.replace("KIND", kind).replace("MESH", mesh).replace("FREQ", freq)
                    .replace("XREF", repr(x_ref)))
    return load_hull_file(path)


def with_mesh(s, **changes):
    return attrs.evolve(s, mesh=attrs.evolve(s.mesh, **changes))


def close(a, b):
    for name in VARIABLES:
        x, y = a.dataset[name].values, b.dataset[name].values
        assert np.max(np.abs(x - y)) <= 1e-6 * np.max(np.abs(y)), name


def test_box_quarter_mesh_gives_the_half_mesh_results(tmp_path):
    """Planar panels: the half mesh meshed directly (``symmetry = "port_starboard"``) is the same discretisation."""
    s = spec(tmp_path, mesh="lid = true")
    quarter, half = (compute_hydrodb(with_mesh(s, symmetry=sym), n_jobs=1) for sym in ("auto", "port_starboard"))
    assert quarter.dataset.attrs["source_mesh_symmetry"] == "port_starboard+fore_aft"
    assert half.dataset.attrs["source_mesh_symmetry"] == "port_starboard"
    assert quarter.dataset.attrs["source_hull_panels"] == half.dataset.attrs["source_hull_panels"]
    close(quarter, half)
    for key in ("displacement_volume", "waterplane_area"):
        assert quarter.attr(key) == pytest.approx(half.attr(key), rel=1e-12)
    np.testing.assert_allclose(quarter.dataset["hydrostatic_stiffness"].values,
                               half.dataset["hydrostatic_stiffness"].values, rtol=1e-9, atol=1e-6)


def test_wigley_quarter_mesh_is_exactly_fore_aft_symmetric_and_converges_to_the_half_mesh(tmp_path):
    """Fore/aft symmetry about the reference at midship: heave-pitch and surge-heave couplings vanish.

    The Wigley hull's panels are not planar, and Capytaine's integration over a non-planar panel depends on
    its vertex order, which a reflection reverses: the plain half mesh (even of the very same panels) is not
    solved exactly fore/aft symmetrically (its A35 is not zero), the nested quarter mesh is. The two
    discretisations converge to each other as the panels shrink: max |ΔX| / max |X| of A, B, F measured 12 %,
    3.1 %, 1.2 % at 2, 1, 0.5 m panels on this 20 m hull; asserted: below 5 % at 1 m and shrinking from 2 m.
    """
    changes = []
    for size in (2.0, 1.0):
        s = with_mesh(spec(tmp_path, "wigley"), panel_size=size)
        quarter, half = (compute_hydrodb(with_mesh(s, symmetry=sym), n_jobs=1) for sym in ("both", "port_starboard"))
        for name in ("added_mass", "radiation_damping"):
            m = quarter.dataset[name].values[0]                                   # (omega, dof, dof)
            scale = np.sqrt(np.abs(m[:, 2, 2] * m[:, 4, 4]))
            assert np.all(np.abs(m[:, 2, 4]) <= 1e-9 * scale) and np.all(np.abs(m[:, 0, 2]) <= 1e-9 * scale), name
        changes.append(max(np.max(np.abs(quarter.dataset[n].values - half.dataset[n].values))
                           / np.max(np.abs(half.dataset[n].values)) for n in VARIABLES[:3]))
    assert changes[1] < 0.05 and changes[1] < 0.5 * changes[0]


def test_quarter_mesh_is_the_half_mesh_panel_set(tmp_path):
    s = spec(tmp_path, mesh="lid = true")
    quarter = build_hull_mesh(with_mesh(s, symmetry="both"))
    half = build_hull_mesh(with_mesh(s, symmetry="port_starboard"))
    assert quarter.fore_aft and not half.fore_aft
    for a, b in ((quarter.hull, half.hull), (quarter.lid, half.lid)):
        centres_a = np.round(a.merged().faces_centers, 9)
        centres_b = np.round(b.merged().faces_centers, 9)
        np.testing.assert_allclose(centres_a[np.lexsort(centres_a.T)], centres_b[np.lexsort(centres_b.T)], atol=1e-9)
        assert a.nb_faces == b.nb_faces


@pytest.mark.parametrize(("kind", "mesh", "x_ref", "fore_aft"), [
    ("box", "", 10.0, True),                       # auto: symmetric hull, reference at midship
    ("wigley", "", 10.0, True),
    ("box", "", 9.0, False),                       # reference point off midship
    ("box", "nx = 9", 10.0, False),                # a panel straddles midship
    ("box", 'symmetry = "port_starboard"', 10.0, False),
])
def test_automatic_symmetry(tmp_path, kind, mesh, x_ref, fore_aft):
    assert build_hull_mesh(spec(tmp_path, kind, mesh, x_ref=x_ref)).fore_aft is fore_aft


@pytest.mark.parametrize(("mesh", "x_ref", "message"), [
    ('symmetry = "both"', 9.0, "not at midship"),
    ('symmetry = "both"\nnx = 9', 10.0, "straddles midship"),
    ('symmetry = "all"', 10.0, "symmetry = 'all': expected one of 'auto', 'port_starboard', 'both'"),
])
def test_required_symmetry_that_cannot_hold_is_an_error(tmp_path, mesh, x_ref, message):
    with pytest.raises(AnalysisFileError, match=message):
        build_hull_mesh(spec(tmp_path, mesh=mesh, x_ref=x_ref))


BANDED = "lid = true\n[[mesh.band]]\nomega_min = 1.6\npanel_size = 1.0"
RANGES = "ranges = [{omega_min = 0.8, omega_max = 1.6, n = 3}, {omega_min = 1.6, omega_max = 2.0, n = 2}]"


@pytest.fixture(scope="module")
def banded(tmp_path_factory):
    s = spec(tmp_path_factory.mktemp("banded"), mesh=BANDED, freq=RANGES)
    with pytest.warns(SeakeepWarning, match="band join"):     # a 2 m mesh at 1.6 rad/s is far from converged
        db = compute_hydrodb(s, n_jobs=1)
    coarse = compute_hydrodb(attrs.evolve(s, mesh=attrs.evolve(s.mesh, bands=()), omega=np.array([0.8, 1.2, 1.6]),
                                          infinite_frequency=False), n_jobs=1)
    fine = compute_hydrodb(attrs.evolve(s, mesh=attrs.evolve(s.mesh, bands=(), panel_size=1.0),
                                        omega=np.array([1.6, 2.0]), zero_frequency=False), n_jobs=1)
    return s, db, coarse, fine


def test_banded_database_is_each_band_on_its_own_mesh(banded):
    _, db, coarse, fine = banded
    np.testing.assert_allclose(db.omega, [0.8, 1.2, 1.6, 2.0])
    for name in ("added_mass", "radiation_damping", "excitation"):
        merged = db.dataset[name]
        for part, omegas in ((coarse, [0.8, 1.2]), (fine, [1.6, 2.0])):
            expected = part.dataset[name].sel(omega=omegas, method="nearest").values
            np.testing.assert_allclose(merged.sel(omega=omegas, method="nearest").values, expected, rtol=1e-9,
                                       atol=1e-9 * np.max(np.abs(expected)), err_msg=name)
    np.testing.assert_allclose(db.dataset["added_mass_zero"].values, coarse.dataset["added_mass_zero"].values,
                               rtol=1e-9)
    np.testing.assert_allclose(db.dataset["added_mass_inf"].values, fine.dataset["added_mass_inf"].values,
                               rtol=1e-9)
    db.validate(symmetry_rtol=np.inf)
    panels = db.dataset.attrs["source_hull_panels"].split(", ")
    assert panels == [coarse.dataset.attrs["source_hull_panels"], fine.dataset.attrs["source_hull_panels"]]


def test_band_join_change_is_reported(banded):
    s, db, coarse, fine = banded
    text = db.dataset.attrs["source_band_joins"]
    assert text.startswith("omega 1.6 rad/s: A ")
    # recompute the largest relative change of the diagonal added mass over the significant DOFs
    a, b = (np.diagonal(x.dataset["added_mass"].sel(omega=1.6).values[0]) for x in (coarse, fine))
    keep = np.r_[np.abs(b[:3]) > 1e-3 * np.abs(b[:3]).max(), np.abs(b[3:]) > 1e-3 * np.abs(b[3:]).max()]
    expected = np.max(np.abs(a - b)[keep] / np.abs(b)[keep])
    assert f"A {expected:.2%}" in text
    quiet = with_mesh(s, band_tolerance=10.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error", SeakeepWarning)
        compute_hydrodb(attrs.evolve(quiet, omega=np.array([1.2, 1.6]), zero_frequency=False,
                                     infinite_frequency=False), n_jobs=1)


@pytest.mark.parametrize(("band", "message"), [
    ("omega_min = 0.8\npanel_size = 1.0", r"omega_min = 0.8: expected a number > 0.8"),
    ("omega_min = 2.5\npanel_size = 1.0", "expected a frequency <= the highest"),
    ("omega_min = 1.6\npanel_sise = 1.0", "did you mean 'panel_size'"),
    ("omega_min = 1.6\npanel_size = 1.0\n[[mesh.band]]\nomega_min = 1.2", "above the previous band's 1.6"),
    ("omega_min = 1.7\npanel_size = 1.0\n[[mesh.band]]\nomega_min = 1.9", "holds no frequency"),
    ("panel_size = 1.0", r"omega_min is missing"),
])
def test_invalid_bands_are_refused(tmp_path, band, message):
    with pytest.raises(AnalysisFileError, match=message):
        spec(tmp_path, mesh="[[mesh.band]]\n" + band, freq=RANGES)
