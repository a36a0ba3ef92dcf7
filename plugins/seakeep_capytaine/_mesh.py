"""Panel meshes of the immersed hull (box, Wigley, offsets) and the irregular-frequency lid.

Hulls are generated directly as their immersed part, one side only (y ≥ 0), in ship axes (x from
the aft perpendicular, y to port, z up from the keel) and then moved to Capytaine's frame, whose
origin is the reference point's (x, 0) on the still waterline (z = 0 at the free surface). The
port side comes from Capytaine's ``ReflectionSymmetricMesh`` (plane xOz), which also halves the
solver cost. A fore/aft symmetric hull (box, Wigley) with the reference point at midship is kept as
its forward quarter and reflected twice (planes xOz and yOz, nested): the influence matrices split
into four blocks, about 4× less assembly and 16× less LU work than the full mesh (``[mesh] symmetry``,
docs/hydro-compute.md). Panels are quadrilaterals with outward normals (into the water).
"""

from __future__ import annotations

import itertools
import math

import attrs
import numpy as np
from scipy.interpolate import PchipInterpolator

from seakeep_core import AnalysisFileError

from ._hullfile import HullSpec


@attrs.frozen(kw_only=True)
class HullMesh:
    """Immersed hull and lid in Capytaine's frame, with the frame's origin in ship axes.

    Attributes
    ----------
    hull : capytaine ReflectionSymmetricMesh
        Immersed hull (both sides; a nested quarter mesh when ``fore_aft``).
    lid : capytaine mesh or None
        Lid on the interior waterplane for irregular-frequency removal.
    origin : ndarray, shape (3,)
        Ship-axes position [m] of Capytaine's origin (reference point x, 0, draft).
    reference_point : ndarray, shape (3,)
        Reference point (rotation centre) [m, ship axes].
    lpp, beam, draft : float
        Length between perpendiculars, maximum immersed breadth and draft [m].
    fore_aft : bool
        Whether hull and lid are stored as a quarter reflected about yOz (midship) as well as xOz.
    """

    hull: object
    lid: object
    origin: np.ndarray = attrs.field(eq=False)
    reference_point: np.ndarray = attrs.field(eq=False)
    lpp: float
    beam: float
    draft: float
    fore_aft: bool = False


def _grid_faces(n: int, m: int, offset: int = 0) -> np.ndarray:
    """Quadrilaterals of an (n+1) × (m+1) structured grid of points stored row-major."""
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    a = (i * (m + 1) + j).ravel() + offset
    return np.stack([a, a + m + 1, a + m + 2, a + 1], axis=1)


def _area_vectors(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted normal of each quad, (c − a) × (d − b) / 2 [m²] (right-hand vertex order)."""
    a, b, c, d = (vertices[faces[:, k]] for k in range(4))
    return 0.5 * np.cross(c - a, d - b)


def _patch(points: np.ndarray, outward) -> tuple[np.ndarray, np.ndarray]:
    """Vertices and quads of a structured patch, oriented so that Σ n·outward dA > 0."""
    n, m = points.shape[0] - 1, points.shape[1] - 1
    vertices = points.reshape(-1, 3)
    faces = _grid_faces(n, m)
    if np.sum(_area_vectors(vertices, faces) @ np.asarray(outward, dtype=float)) < 0:
        faces = faces[:, ::-1]
    return vertices, faces


def _join(patches) -> tuple[np.ndarray, np.ndarray]:
    vertices, faces, offset = [], [], 0
    for v, f in patches:
        vertices.append(v)
        faces.append(f + offset)
        offset += len(v)
    return np.concatenate(vertices), np.concatenate(faces)


def _count(value: int | None, length: float, panel_size: float) -> int:
    return value if value is not None else max(1, math.ceil(length / panel_size - 1e-9))


def box_half(length, beam, draft, *, panel_size, nx=None, ny=None, nz=None):
    """Immersed half box (y ≥ 0): bottom, side and both ends, in ship axes.

    Parameters
    ----------
    length, beam, draft : float
        Box dimensions [m]; x ∈ [0, length], y ∈ [0, beam/2], z ∈ [0, draft].
    panel_size : float
        Target panel edge [m] where a count is not given.
    nx, ny, nz : int, optional
        Panels along the length, the half-beam and the draft.

    Returns
    -------
    vertices : ndarray (n, 3) [m]
    faces : ndarray (m, 4) quadrilateral vertex indices
    waterline : callable
        ``waterline(z)`` → (x, y): half-breadths [m] at height z [m] at the mesh's stations.
    """
    nx, ny, nz = (_count(nx, length, panel_size), _count(ny, beam / 2, panel_size), _count(nz, draft, panel_size))
    x, y, z = np.linspace(0, length, nx + 1), np.linspace(0, beam / 2, ny + 1), np.linspace(0, draft, nz + 1)

    def plane(u, v, fixed_axis, value, order):
        uu, vv = np.meshgrid(u, v, indexing="ij")
        coords = {order[0]: uu, order[1]: vv, fixed_axis: np.full_like(uu, value)}
        return np.stack([coords[0], coords[1], coords[2]], axis=-1)

    vertices, faces = _join([
        _patch(plane(x, y, 2, 0.0, (0, 1)), (0, 0, -1)),          # bottom
        _patch(plane(x, z, 1, beam / 2, (0, 2)), (0, 1, 0)),      # side
        _patch(plane(y, z, 0, 0.0, (1, 2)), (-1, 0, 0)),          # aft end
        _patch(plane(y, z, 0, length, (1, 2)), (1, 0, 0)),        # fore end
    ])
    return vertices, faces, lambda height: (x, np.full_like(x, beam / 2))


def wigley_half(length, beam, draft, *, panel_size, nx=None, nz=None, a2=0.0, a4=0.0, alpha=0.0):
    """Immersed half Wigley hull (y ≥ 0) in ship axes.

    With ξ = 2x'/L (x' from midship), ζ = (T − z)/T (0 at the waterline, 1 at the keel):
    y = (B/2)·[(1 − ζ²)(1 − ξ²)(1 + a₂ξ² + a₄ξ⁴) + α ζ²(1 − ζ⁸)(1 − ξ²)⁴] (Journée 1992 family;
    a₂ = a₄ = α = 0 is the parabolic Wigley hull with ∇ = (4/9) L B T).

    Parameters
    ----------
    length, beam, draft : float
        L, B, T [m]; x ∈ [0, L].
    panel_size : float
        Target panel edge [m] where a count is not given.
    nx, nz : int, optional
        Panels along the length and over the draft.
    a2, a4, alpha : float
        Shape coefficients [-].

    Returns
    -------
    vertices : ndarray (n, 3) [m]
    faces : ndarray (m, 4)
    waterline : callable
        ``waterline(z)`` → (x, y): half-breadths [m] at height z [m] at the mesh's stations.
    """
    nx, nz = _count(nx, length, panel_size), _count(nz, draft, panel_size)
    xi, zeta = np.meshgrid(np.linspace(-1, 1, nx + 1), np.linspace(1, 0, nz + 1), indexing="ij")

    def eta(xi, zeta):
        return ((1 - zeta**2) * (1 - xi**2) * (1 + a2 * xi**2 + a4 * xi**4)
                + alpha * zeta**2 * (1 - zeta**8) * (1 - xi**2) ** 4)

    points = np.stack([length / 2 * (1 + xi), beam / 2 * eta(xi, zeta), draft * (1 - zeta)], axis=-1)
    x = points[:, 0, 0]
    return (*_patch(points, (0, 1, 0)),
            lambda height: (x, beam / 2 * eta(x / (length / 2) - 1, (draft - height) / draft)))


def _contour(z, y, draft, path, x):
    """Immersed section contour (y, z) from the keel on the centre plane to the waterline, or None."""
    if z[0] >= draft:
        return None
    if z[-1] < draft:
        raise AnalysisFileError(f"{path}: station x = {x:g} m ends at z = {z[-1]:g} m, below the draft "
                                f"{draft:g} m; offsets must reach the waterline")
    if y[0] > 0:  # close the contour on the centre plane at the keel
        z, y = np.r_[z[0], z], np.r_[0.0, y]
    k = int(np.argmax(z >= draft))
    y_wl = np.interp(draft, z[k - 1:k + 1], y[k - 1:k + 1])
    return np.r_[y[:k], y_wl], np.r_[z[:k], draft]


def _resample(contour, n):
    """``n`` + 1 points at equal girth (arc-length) steps along a contour (y, z)."""
    y, z = contour
    s = np.r_[0.0, np.cumsum(np.hypot(np.diff(y), np.diff(z)))]
    t = np.linspace(0.0, s[-1], n + 1)
    return np.interp(t, s, y), np.interp(t, s, z)


def offsets_half(stations, draft, *, panel_size, n_girth=None, path=""):
    """Immersed half hull (y ≥ 0) from body-plan offsets, in ship axes.

    Each station is cut at the draft and resampled at ``n_girth`` equal girth steps from the keel to
    the waterline; stations are refined longitudinally to ``panel_size`` by shape-preserving
    (PCHIP) interpolation of the girth points. A station without immersed section next to an
    immersed one closes the hull at a point on the waterline; an immersed end station (transom,
    bow cut at the last station) is closed by a flat vertical cap.

    Parameters
    ----------
    stations : sequence of (x, z, y)
        Station position [m] and its offsets from the keel up (heights z [m], half-breadths y [m]).
    draft : float
        Draft [m] above the baseline z = 0.
    panel_size : float
        Target panel edge [m].
    n_girth : int, optional
        Panels around each half section (default from the largest girth and ``panel_size``).
    path : str
        Offsets file name used in error messages.

    Returns
    -------
    vertices : ndarray (n, 3) [m]
    faces : ndarray (m, 4)
    waterline : callable
        ``waterline(z)`` → (x, y): half-breadths [m] at height z [m] at the mesh's stations.
    """
    immersed = [st[1][0] < draft for st in stations]
    if not any(immersed):
        raise AnalysisFileError(f"{path}: no station is immersed at draft {draft:g} m")
    first, last = immersed.index(True), len(immersed) - 1 - immersed[::-1].index(True)
    if not all(immersed[first:last + 1]):
        raise AnalysisFileError(f"{path}: the immersed stations at draft {draft:g} m are not contiguous")
    lo, hi = max(first - 1, 0), min(last + 1, len(stations) - 1)
    contours = [_contour(z, y, draft, path, x) for x, z, y in stations[lo:hi + 1]]
    girth = max(float(np.sum(np.hypot(np.diff(c[0]), np.diff(c[1])))) for c in contours if c is not None)
    n_girth = n_girth or max(2, math.ceil(girth / panel_size))
    xs, ys, zs = [], [], []
    for (x, _, _), contour in zip(stations[lo:hi + 1], contours, strict=True):
        if contour is None:  # no immersed section: the hull closes at a point on the waterline
            y, z = np.zeros(n_girth + 1), np.full(n_girth + 1, float(draft))
        else:
            y, z = _resample(contour, n_girth)
        xs.append(x)
        ys.append(y)
        zs.append(z)
    xs, ys, zs = np.array(xs), np.array(ys), np.array(zs)
    x_new = np.concatenate([np.linspace(a, b, max(1, math.ceil((b - a) / panel_size)) + 1)[:-1]
                            for a, b in itertools.pairwise(xs)] + [xs[-1:]])
    y_new = np.clip(PchipInterpolator(xs, ys, axis=0)(x_new), 0.0, None)
    z_new = np.clip(PchipInterpolator(xs, zs, axis=0)(x_new), 0.0, draft)
    points = np.stack([np.broadcast_to(x_new[:, None], y_new.shape), y_new, z_new], axis=-1)
    patches = [_patch(points, (0, 1, 0))]
    for end, outward in ((0, (-1, 0, 0)), (-1, (1, 0, 0))):
        if ys[end].max() > 0 and np.ptp(zs[end]) > 0:
            patches.append(_patch(_cap(x_new[end], y_new[end], z_new[end], panel_size), outward))

    def waterline(height):
        return x_new, np.array([np.interp(height, zi, yi, left=0.0) for yi, zi in zip(y_new, z_new, strict=True)])

    return (*_join(patches), waterline)


def _cap(x, y, z, panel_size):
    """Flat end cap between a section contour (y(s), z(s)) and the centre plane, at station x."""
    n_across = max(1, math.ceil(y.max() / panel_size))
    t = np.linspace(0.0, 1.0, n_across + 1)
    yy = y[:, None] * t[None, :]
    return np.stack([np.full_like(yy, x), yy, np.broadcast_to(z[:, None], yy.shape)], axis=-1)


def lid_half(x, y, z, panel_size):
    """Lid on the interior waterplane (y ≥ 0) at height z, following the hull's waterline.

    The lid is inset by a gap of 0.1 × ``panel_size`` from the hull (across and at blunt ends), so
    that no lid edge lies on a hull panel: an edge through a hull collocation point makes the
    Green-function integrals singular (Capytaine returns NaN).

    Parameters
    ----------
    x, y : ndarray
        Stations [m] and the hull's half-breadths there at height ``z`` [m].
    z : float
        Lid height [m] (below the waterline).
    panel_size : float
        Target panel width across the waterplane [m].

    Returns
    -------
    vertices : ndarray (n, 3) [m]
    faces : ndarray (m, 4), normals pointing down (out of the body's interior fluid)
    """
    gap = 0.1 * panel_size
    x, y = np.array(x, dtype=float), np.clip(np.asarray(y, dtype=float) - gap, 0.0, None)
    for end, inward in ((0, 1.0), (-1, -1.0)):
        if y[end] > 0:
            x[end] += inward * gap
    t = np.linspace(0.0, 1.0, max(1, math.ceil(float(np.max(y)) / panel_size)) + 1)
    yy = y[:, None] * t[None, :]
    points = np.stack([np.broadcast_to(x[:, None], yy.shape), yy, np.full_like(yy, z)], axis=-1)
    return _patch(points, (0, 0, -1))


def default_panel_size(spec: HullSpec) -> float:
    """Panel edge [m] resolving the shortest wave: λ_min / 6, λ_min = 2πg/ω_max² (deep water).

    Capytaine warns when λ < 8 × the largest panel radius (half-diagonal), i.e. λ/5.7 for squares.
    """
    return 2 * math.pi * spec.g / float(np.max(spec.omega)) ** 2 / 6.0


def default_lid_z(spec: HullSpec, length: float, half_beam: float, panel_size: float) -> float:
    """Default lid elevation [m] relative to the waterline: −min(¼ panel, ¼ T, ½ d_max).

    A lid much closer to the free surface than its panel size is poorly integrated next to its
    free-surface image: on the example barge (2.5 m panels) a lid 0.06 m deep left irregular-
    frequency peaks that a lid 0.6 m deep removed. The fluid layer above a deep lid has irregular
    frequencies of its own: for a waterplane L × B the lowest exceeds ω_max while the depth
    d < d_max = artanh(π g p / ω_max²) / (π p), p = √(L⁻² + B⁻²) (the (1,1) interior Dirichlet mode,
    ω² = g k coth(k d), k = π p; the criterion of Capytaine's ``lowest_lid_position``).
    """
    p = math.hypot(1.0 / length, 1.0 / (2.0 * half_beam))
    ratio = math.pi * spec.g * p / float(np.max(spec.omega)) ** 2
    d_max = math.atanh(ratio) / (math.pi * p) if ratio < 1 else math.inf
    return -min(0.25 * panel_size, 0.25 * spec.draft, 0.5 * d_max)


def build_hull_mesh(spec: HullSpec) -> HullMesh:
    """Mesh the immersed hull (and lid) of a validated hull description.

    Parameters
    ----------
    spec : HullSpec
        Validated hull file (see :func:`load_hull_file`).

    Returns
    -------
    HullMesh
        Capytaine meshes in the frame whose origin is (x_ref, 0, draft) in ship axes.
    """
    import capytaine as cpt

    m = spec.mesh
    size = m.panel_size or default_panel_size(spec)
    if spec.kind == "box":
        vertices, faces, waterline = box_half(spec.length, spec.beam, spec.draft, panel_size=size,
                                              nx=m.nx, ny=m.ny, nz=m.nz)
    elif spec.kind == "wigley":
        a2, a4, alpha = spec.wigley
        vertices, faces, waterline = wigley_half(spec.length, spec.beam, spec.draft, panel_size=size,
                                                 nx=m.nx, nz=m.nz, a2=a2, a4=a4, alpha=alpha)
    else:
        vertices, faces, waterline = offsets_half(spec.stations, spec.draft, panel_size=size,
                                                  n_girth=m.n_girth, path=str(spec.offsets_file))
    lpp = spec.length if spec.kind != "offsets" else (spec.lpp or max(st[0] for st in spec.stations))
    reference = np.asarray(spec.reference_point if spec.reference_point is not None
                           else (lpp / 2, 0.0, spec.draft), dtype=float)
    origin = np.array([reference[0], 0.0, spec.draft])
    fore_aft = _fore_aft(spec, reference, vertices, faces)
    hull = _symmetric(cpt, vertices - origin, faces, fore_aft, spec.name)
    lid = None
    if m.lid:
        lid_size = m.lid_panel_size or size
        lid_z = spec.draft + (m.lid_z if m.lid_z is not None
                              else default_lid_z(spec, lpp, vertices[:, 1].max(), lid_size))
        x, y = waterline(lid_z)
        lid_vertices, lid_faces = lid_half(x, y, lid_z, lid_size)
        lid = _symmetric(cpt, lid_vertices - origin, lid_faces, fore_aft, f"{spec.name} lid")
    return HullMesh(hull=hull, lid=lid, origin=origin, reference_point=reference, lpp=float(lpp),
                    beam=2.0 * float(vertices[:, 1].max()), draft=spec.draft, fore_aft=fore_aft)


def _fore_aft(spec: HullSpec, reference: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> bool:
    """Whether to mesh a quarter reflected about midship too (``[mesh] symmetry``, see the module doc).

    ``"auto"`` uses it when the hull kind is fore/aft symmetric (box, Wigley), the reference point is
    at midship (|x_ref − L/2| ≤ 1e-9 L) and the half mesh has a station at midship (an even number of
    panels along the length, so that no panel straddles the plane); ``"both"`` requires it (an
    :class:`AnalysisFileError` names what is missing); ``"port_starboard"`` never uses it.
    """
    mode = spec.mesh.symmetry
    if mode == "port_starboard":
        return False
    reason = None
    if spec.kind not in ("box", "wigley"):
        reason = f"hull kind {spec.kind!r} is not fore/aft symmetric (box and wigley are)"
    elif abs(reference[0] - spec.length / 2) > 1e-9 * spec.length:
        reason = (f"the reference point x = {reference[0]:g} m is not at midship (L/2 = {spec.length / 2:g} m): "
                  "the rigid-body modes would not be symmetric")
    elif not _splits_at(vertices, faces, spec.length / 2, 1e-9 * spec.length):
        reason = ("a panel straddles midship (an odd number of panels along the length); give an even [mesh] nx "
                  "or a panel_size dividing L/2")
    if reason is not None and mode == "both":
        raise AnalysisFileError(f"{spec.path}: [mesh] symmetry = 'both' (port/starboard and fore/aft): {reason}")
    return reason is None


def _splits_at(vertices: np.ndarray, faces: np.ndarray, x_mid: float, tol: float) -> bool:
    """True when every panel lies on one side of the plane x = ``x_mid`` [m] (vertices within ``tol``)."""
    x = vertices[faces, 0]
    return bool(np.all((x.min(axis=1) >= x_mid - tol) | (x.max(axis=1) <= x_mid + tol)))


def _symmetric(cpt, vertices: np.ndarray, faces: np.ndarray, fore_aft: bool, name: str):
    """The starboard half (y ≥ 0, Capytaine frame) as a ReflectionSymmetricMesh, or its forward quarter (x ≥ 0)
    reflected about xOz then yOz (nested) when ``fore_aft``."""
    if not fore_aft:
        return cpt.ReflectionSymmetricMesh(cpt.Mesh(vertices, faces, name=f"{name} (starboard half)",
                                                    auto_check=False), plane="xOz", name=name)
    keep = faces[vertices[faces, 0].mean(axis=1) > 0]
    used, index = np.unique(keep, return_inverse=True)
    quarter = cpt.Mesh(vertices[used], index.reshape(keep.shape), name=f"{name} (starboard fore quarter)",
                       auto_check=False)
    half = cpt.ReflectionSymmetricMesh(quarter, plane="xOz", name=f"{name} (fore half)")
    return cpt.ReflectionSymmetricMesh(half, plane="yOz", name=name)
