"""A geographic graph: a regular grid in a corridor around the great circle from start to end.

The grid lives in a frame aligned with the geodesic start→end (WGS-84, :data:`seakeep_core.voyage._route.GEOD`):
node (i, j) is reached by sailing ``i · Δs`` along the geodesic from the start, then ``j · Δc`` at right angles to
it (j > 0 to port, i.e. to the left looking from start to end). Δs = D / round(D / spacing) divides the
geodesic distance D exactly, so the start is node (0, 0) and the end is node (N, 0); Δc = spacing, and
j runs over ±floor(width / 2 / spacing): ``width_nm`` is the *full* width of the corridor. Edges join nodes
through the stencil (:func:`~seakeep_core.routing._graph.stencil_offsets`) and are geodesics; their length and
the ship heading at their midpoint come from pyproj (Karney's algorithm). Nodes on land are left out; edges
touching land or an exclusion polygon are removed (see :mod:`seakeep_core.routing._land`).
"""

from __future__ import annotations

import numpy as np

from ..conventions import NAUTICAL_MILE, heading_from_course_deg
from ..errors import InputError
from ..voyage._route import GEOD
from ._graph import Graph, csr_from_pairs, stencil_offsets
from ._land import LandMask, edges_blocked, inside_polygon, polygons


def _point(value, name) -> tuple[float, float]:
    try:
        lat, lon = (float(v) for v in value)
    except (TypeError, ValueError) as exc:
        raise InputError(f"corridor_graph {name} must be a (lat, lon) pair in degrees, got {value!r}") from exc
    if not (np.isfinite(lat) and np.isfinite(lon)) or abs(lat) > 90:
        raise InputError(f"corridor_graph {name} = ({lat}, {lon}): latitude must be within [-90, 90] deg")
    return lat, (lon + 180.0) % 360.0 - 180.0


def _positive(value, name) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError) as exc:
        raise InputError(f"corridor_graph {name} must be a number > 0, got {value!r}") from exc
    if not np.isfinite(v) or v <= 0:
        raise InputError(f"corridor_graph {name} must be > 0, got {value!r}")
    return v


def _land_mask(land) -> LandMask | None:
    if land is True:
        return LandMask()
    if land is False or land is None:
        return None
    if isinstance(land, LandMask):
        return land
    raise InputError(f"corridor_graph land must be True (global-land-mask), False/None or a LandMask, got {land!r}")


def corridor_graph(start, end, *, spacing_nm: float, width_nm: float, stencil: int = 16,
                   land: LandMask | bool | None = True, exclusions=()) -> Graph:
    """Nodes on a regular grid in a corridor around the great circle start → end, joined through a stencil.

    Parameters
    ----------
    start, end : (lat, lon)
        Departure and destination [deg]; both become nodes and must be at sea.
    spacing_nm : float
        Grid spacing along and across the great circle [nm] (along: adjusted to divide the distance).
    width_nm : float
        Full width of the corridor [nm]: nodes lie up to width_nm / 2 on either side.
    stencil : {8, 16, 32, 48}
        Number of directions each node links to.
    land : bool or LandMask
        True (default): the global-land-mask coastline; a :class:`LandMask` (e.g. with extra polygons);
        False/None: no land check.
    exclusions : sequence of polygons
        No-go areas, each a list of (lat, lon) vertices [deg]; edges touching one are removed.

    Returns
    -------
    Graph
        ``geographic=True``; ``node_ij`` holds the (along, across) grid indices.
    """
    lat0, lon0 = _point(start, "start")
    lat1, lon1 = _point(end, "end")
    spacing = _positive(spacing_nm, "spacing_nm") * NAUTICAL_MILE
    width = _positive(width_nm, "width_nm") * NAUTICAL_MILE
    offsets = stencil_offsets(stencil)
    mask = _land_mask(land)
    zones = polygons(exclusions, "exclusions")
    az, _, dist = GEOD.inv(lon0, lat0, lon1, lat1)
    if dist < spacing:
        raise InputError(f"corridor_graph: start and end are {dist / NAUTICAL_MILE:.3g} nm apart, less than one grid "
                         f"spacing ({spacing_nm} nm); use a finer spacing_nm")
    n_along = round(dist / spacing)
    n_side = int(np.floor(width / 2 / spacing + 1e-9))
    s = np.arange(n_along + 1) * (dist / n_along)
    c = np.arange(-n_side, n_side + 1) * spacing
    # points on the great circle and its azimuth there
    glon, glat, back = GEOD.fwd(np.full(s.size, lon0), np.full(s.size, lat0), np.full(s.size, az), s)
    forward = np.asarray(back) + 180.0
    ii, jj = np.meshgrid(np.arange(n_along + 1), np.arange(-n_side, n_side + 1), indexing="ij")
    ii, jj = ii.ravel(), jj.ravel()
    side_az = forward[ii] - 90.0 * np.sign(c[jj + n_side])
    lon, lat, _ = GEOD.fwd(np.asarray(glon)[ii], np.asarray(glat)[ii], side_az, np.abs(c[jj + n_side]))
    lat, lon = np.asarray(lat, dtype=float), (np.asarray(lon, dtype=float) + 180.0) % 360.0 - 180.0
    on_axis = jj == 0
    lat[on_axis], lon[on_axis] = np.asarray(glat)[ii[on_axis]], (np.asarray(glon)[ii[on_axis]] + 180) % 360 - 180
    first, last = 0 * (2 * n_side + 1) + n_side, n_along * (2 * n_side + 1) + n_side
    lat[first], lon[first], lat[last], lon[last] = lat0, lon0, lat1, lon1
    keep = np.ones(lat.size, dtype=bool)
    if mask is not None:
        keep &= ~mask.is_land(lat, lon)
    for poly in zones:
        keep &= ~inside_polygon(poly, lat, lon)
    for name, node, (la, lo) in (("start", first, (lat0, lon0)), ("end", last, (lat1, lon1))):
        if not keep[node]:
            where = "on land" if mask is not None and mask.is_land(la, lo) else "inside an exclusion polygon"
            raise InputError(f"corridor_graph {name} = ({la:.5g}, {lo:.5g}) deg is {where}; choose a point at sea")
    # renumber the nodes kept
    n_j = 2 * n_side + 1
    grid = np.full((n_along + 1, n_j), -1, dtype=np.int64)
    kept = np.flatnonzero(keep)
    grid[ii[kept], jj[kept] + n_side] = np.arange(kept.size)
    ki, kj = ii[kept], jj[kept] + n_side
    ti = ki[:, None] + offsets[None, :, 0]
    tj = kj[:, None] + offsets[None, :, 1]
    inside = (ti >= 0) & (ti <= n_along) & (tj >= 0) & (tj < n_j)
    head = np.full(ti.shape, -1, dtype=np.int64)
    head[inside] = grid[ti[inside], tj[inside]]
    ok = head >= 0
    tail = np.broadcast_to(np.arange(kept.size)[:, None], ok.shape)[ok]
    head = head[ok]
    nlat, nlon = lat[kept], lon[kept]
    az12, _, length = GEOD.inv(nlon[tail], nlat[tail], nlon[head], nlat[head])
    mlon, mlat, mback = GEOD.fwd(nlon[tail], nlat[tail], az12, 0.5 * np.asarray(length))
    per_edge = [np.asarray(v, dtype=float) for v in (length, mlat, mlon, mback)]
    if mask is not None or zones:
        bad = edges_blocked(mask is not None and mask.globe, (mask.polygons if mask is not None else ()) + zones,
                            nlat[tail], nlon[tail], nlat[head], nlon[head], mid=(per_edge[1], per_edge[2]))
        tail, head = tail[~bad], head[~bad]
        per_edge = [v[~bad] for v in per_edge]
    order, indptr = csr_from_pairs(kept.size, tail, head)
    head = head[order]
    length, mlat, mlon, mback = (v[order] for v in per_edge)
    heading = heading_from_course_deg(mback + 180.0)
    _, _, to_end = GEOD.inv(nlon, nlat, np.full(kept.size, lon1), np.full(kept.size, lat1))
    return Graph(lat=nlat, lon=nlon, indptr=indptr, indices=head, length=length, heading=heading, mid_lat=mlat,
                 mid_lon=(mlon + 180.0) % 360.0 - 180.0,
                 start=grid[0, n_side], end=grid[n_along, n_side], geographic=True,
                 to_end=np.asarray(to_end, dtype=float), node_ij=np.stack([ki, kj - n_side], axis=1))
