"""Land and no-go areas: the ``global-land-mask`` coastline plus user polygons, for points and edges.

The land mask is the GLOBE 1-km dataset shipped by the PyPI package `global-land-mask
<https://github.com/toddkarin/global-land-mask>`_ (a 1/120° ≈ 0.93 km lat/lon raster; lakes count as land).
Loading it takes a few seconds and about 1 GB of memory, once per process, on first use.

An edge (a geodesic) is tested against the raster in stages. An edge whose tail is farther from any land block
than the edge can reach is clear at once (the open ocean). Otherwise, the two chords tail → geodesic midpoint →
head are sampled every 0.2° (in latitude and in longitude) against a *coarse* mask (0.25° blocks holding any land,
dilated by one block): an edge whose samples all fall in clear dilated blocks cannot touch land, because every
point of the geodesic lies within one block of a sample (edges bending away from their chords by more than
0.04° — a quarter of the midpoint's offset from the straight chord — skip this stage). Only the edges
that fail this go to the second stage, sampled every quarter raster cell (1/480°, ≈ 230 m in latitude) against
the raster itself; only a cut across the corner of a land cell shorter than that spacing can slip between two
samples.

Polygons are lists of (lat, lon) vertices [deg] joined by straight lines in the lat/lon plane (they must not
straddle the ±180° meridian). An edge crosses one if a piece of it intersects a side or it starts inside.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..errors import InputError
from ..voyage._route import GEOD

#: coarse block size of the land screen [raster cells of 1/120°] and its spacing of samples [deg]
_BLOCK = 30
_COARSE_STEP = 0.2
#: spacing of the fine samples against the raster [deg]: a quarter of a cell
_FINE_STEP = 1.0 / 480.0


@lru_cache(maxsize=1)
def _globe():
    """(ocean raster, coarse blocks holding any land) of global-land-mask, loaded once per process."""
    from global_land_mask import globe  # imported on first use: a 1-GB raster

    ocean = globe._mask  # (21600, 43200) bool, True at sea; row 0 at 90° N, column 0 at 180° W
    nlat, nlon = ocean.shape[0] // _BLOCK, ocean.shape[1] // _BLOCK
    return ocean, ~ocean.reshape(nlat, _BLOCK, nlon, _BLOCK).all(axis=(1, 3))


@lru_cache(maxsize=8)
def _grown(radius: int) -> np.ndarray:
    """Coarse land blocks dilated by ``radius`` blocks (Chebyshev; longitude wraps round)."""
    grown = _globe()[1]
    for _ in range(radius):
        step = grown.copy()
        step[1:] |= grown[:-1]
        step[:-1] |= grown[1:]
        grown = step | np.roll(step, 1, axis=1) | np.roll(step, -1, axis=1)
    return grown


def _raster_index(lat, lon, n_lat, n_lon):
    i = np.clip(np.floor((90.0 - lat) * (n_lat / 180.0)).astype(np.int64), 0, n_lat - 1)
    j = np.floor((np.mod(lon + 180.0, 360.0)) * (n_lon / 360.0)).astype(np.int64) % n_lon
    return i, j


def _polygon(value, k) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != 2 or arr.shape[0] < 3 or not np.all(np.isfinite(arr)):
        raise InputError(f"polygon {k} must be a list of at least 3 finite (lat, lon) vertices [deg], "
                         f"got shape {arr.shape}")
    if np.any(np.abs(arr[:, 0]) > 90):
        raise InputError(f"polygon {k}: latitudes must be within [-90, 90] deg")
    return arr


def polygons(value, name="polygons") -> tuple[np.ndarray, ...]:
    """Validate a sequence of (lat, lon) polygons [deg]."""
    if value is None:
        return ()
    try:
        items = list(value)
    except TypeError as exc:
        raise InputError(f"{name} must be a sequence of polygons, each a list of (lat, lon) vertices") from exc
    if items and np.ndim(items[0]) == 1:  # a single polygon given bare
        items = [items]
    return tuple(_polygon(p, k) for k, p in enumerate(items))


def inside_polygon(poly: np.ndarray, lat, lon) -> np.ndarray:
    """Whether points (lat, lon) [deg] are inside ``poly`` ((k, 2) lat/lon vertices), even-odd rule."""
    lat = np.asarray(lat, dtype=float)
    lon = _near(np.asarray(lon, dtype=float), poly)
    inside = np.zeros(np.broadcast(lat, lon).shape, dtype=bool)
    y, x = poly[:, 0], poly[:, 1]
    for a in range(len(poly)):
        b = a - 1
        cross = (y[a] > lat) != (y[b] > lat)
        with np.errstate(divide="ignore", invalid="ignore"):
            xi = x[a] + (lat - y[a]) * (x[b] - x[a]) / (y[b] - y[a])
        inside ^= cross & (lon < xi)
    return inside


def _near(lon, poly):
    """Longitudes shifted by whole turns to the polygon's side of the globe."""
    centre = 0.5 * (poly[:, 1].min() + poly[:, 1].max())
    return centre + np.mod(lon - centre + 180.0, 360.0) - 180.0


def _segments_cross(poly, lat0, lon0, lat1, lon1) -> np.ndarray:
    """Whether segments (lat0, lon0)→(lat1, lon1) [deg] touch a side of ``poly`` (or start inside it)."""
    lon0 = _near(lon0, poly)
    lon1 = lon0 + (lon1 - lon0 + 180.0) % 360.0 - 180.0
    hit = inside_polygon(poly, lat0, lon0)
    py, px = poly[:, 0], poly[:, 1]
    qy, qx = np.roll(py, 1), np.roll(px, 1)

    def orient(ax, ay, bx, by, cx, cy):
        return np.sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))

    for a in range(len(poly)):
        d1 = orient(lon0, lat0, lon1, lat1, px[a], py[a])
        d2 = orient(lon0, lat0, lon1, lat1, qx[a], qy[a])
        d3 = orient(px[a], py[a], qx[a], qy[a], lon0, lat0)
        d4 = orient(px[a], py[a], qx[a], qy[a], lon1, lat1)
        hit |= (d1 * d2 <= 0) & (d3 * d4 <= 0) & ~((d1 == 0) & (d2 == 0) & (d3 == 0) & (d4 == 0))
    return hit


class LandMask:
    """Where the land is: the global-land-mask raster and/or user polygons.

    Parameters
    ----------
    polygons : sequence of (k, 2) array_like, optional
        Extra land (or no-go) polygons, (lat, lon) vertices [deg].
    globe : bool
        Use the global-land-mask raster (default True); False: the polygons only.
    """

    def __init__(self, polygons=(), *, globe: bool = True):
        self.polygons = globals()["polygons"](polygons)
        self.globe = bool(globe)

    def __repr__(self) -> str:
        return f"LandMask(globe={self.globe}, polygons={len(self.polygons)})"

    def is_land(self, lat, lon) -> np.ndarray:
        """Whether each point (lat, lon) [deg] is on land (raster cell or inside a polygon); bool array."""
        lat = np.asarray(lat, dtype=float)
        lon = np.asarray(lon, dtype=float)
        if np.any(~np.isfinite(lat)) or np.any(np.abs(lat) > 90) or np.any(~np.isfinite(lon)):
            raise InputError("is_land: latitudes must be finite within [-90, 90] deg and longitudes finite")
        lat, lon = np.broadcast_arrays(lat, lon)
        land = np.zeros(lat.shape, dtype=bool)
        if self.globe:
            ocean, _ = _globe()
            i, j = _raster_index(lat, lon, *ocean.shape)
            land |= ~ocean[i, j]
        for poly in self.polygons:
            land |= inside_polygon(poly, lat, lon)
        return land

    def crosses(self, lat0, lon0, lat1, lon1) -> np.ndarray:
        """Whether each geodesic edge (lat0, lon0)→(lat1, lon1) [deg] touches land; bool array (n,)."""
        return edges_blocked(self.globe, self.polygons, lat0, lon0, lat1, lon1)


def _geodesic_pieces(lat0, lon0, lat1, lon1, pieces=8):
    """(lat, unwrapped lon) at pieces + 1 equally spaced points along each geodesic, shape (n, pieces + 1)."""
    az, _, dist = GEOD.inv(lon0, lat0, lon1, lat1)
    frac = np.linspace(0.0, 1.0, pieces + 1)
    n = lat0.size
    lon, lat, _ = GEOD.fwd(np.repeat(lon0, pieces + 1), np.repeat(lat0, pieces + 1), np.repeat(az, pieces + 1),
                           (np.asarray(dist)[:, None] * frac[None, :]).ravel())
    lat = np.asarray(lat).reshape(n, pieces + 1)
    lon = np.asarray(lon).reshape(n, pieces + 1)
    lon = lon0[:, None] + np.mod(lon - lon0[:, None] + 180.0, 360.0) - 180.0
    lat[:, -1], lon[:, -1] = lat1, lon0 + np.mod(lon1 - lon0 + 180.0, 360.0) - 180.0
    lat[:, 0], lon[:, 0] = lat0, lon0
    return lat, lon


def _resample(lat, lon, step, budget=2_000_000):
    """Yield (rows, lat, lon) of points at most ``step`` [deg] apart in lat and lon along polylines (n, p).

    Rows are grouped by sample count in octaves (padding at most doubles the work) and chunked so that a chunk
    holds about ``budget`` points.
    """
    p = lat.shape[1] - 1
    # samples are uniform in the piece parameter: the widest piece sets the spacing
    span = np.maximum(np.abs(np.diff(lat, axis=1)), np.abs(np.diff(lon, axis=1))).max(axis=1) * p
    count = np.ceil(span / step).astype(np.int64) + 2
    band = np.floor(np.log2(count)).astype(np.int64)
    for b in np.unique(band):
        group = np.flatnonzero(band == b)
        s = int(count[group].max())
        u = np.linspace(0.0, p, s)
        k = np.minimum(u.astype(np.int64), p - 1)
        f = u - k
        for rows in np.array_split(group, max(1, group.size * s // budget)):
            la, lo = lat[rows], lon[rows]
            yield rows, la[:, k] * (1 - f) + la[:, k + 1] * f, lo[:, k] * (1 - f) + lo[:, k + 1] * f


def _unwrap(lon, ref):
    """Longitudes shifted by whole turns to within 180° of ``ref``."""
    return ref + np.mod(lon - ref + 180.0, 360.0) - 180.0


def _coarse_lines(lat0, lon0, lat1, lon1, mid):
    """Three-point polylines (tail, geodesic midpoint, head), unwrapped, and how far the geodesic may stray [deg]."""
    if mid is None:
        az, _, dist = GEOD.inv(lon0, lat0, lon1, lat1)
        mlon, mlat, _ = GEOD.fwd(lon0, lat0, az, 0.5 * np.asarray(dist))
    else:
        mlat, mlon = mid
    lat = np.stack([lat0, np.asarray(mlat, dtype=float), lat1], axis=1)
    lon = np.stack([lon0, _unwrap(np.asarray(mlon, dtype=float), lon0), _unwrap(lon1, lon0)], axis=1)
    # the geodesic is close to a parabola in (lat, lon): off the two chords by about a quarter of its midpoint's
    # offset from the straight chord
    stray = 0.25 * np.maximum(np.abs(lat[:, 1] - 0.5 * (lat[:, 0] + lat[:, 2])),
                              np.abs(lon[:, 1] - 0.5 * (lon[:, 0] + lon[:, 2])))
    return lat, lon, stray


def edges_blocked(globe: bool, polys, lat0, lon0, lat1, lon1, mid=None) -> np.ndarray:
    """Whether each geodesic edge touches the raster's land (if ``globe``) or one of ``polys``; bool (n,).

    ``mid`` = (lat, lon) of the edges' geodesic midpoints [deg], if already known.
    """
    lat0, lon0, lat1, lon1 = (np.atleast_1d(np.asarray(v, dtype=float)) for v in (lat0, lon0, lat1, lon1))
    n = lat0.size
    blocked = np.zeros(n, dtype=bool)
    if n == 0 or not (globe or polys):
        return blocked
    lat, lon, stray = _coarse_lines(lat0, lon0, lat1, lon1, mid)
    # edges bending more than the coarse screen's margin (0.25° block − 0.2° step) go to the fine test directly
    bent = stray > 0.8 * (_BLOCK / 120.0 - _COARSE_STEP)
    if globe:
        ocean = _globe()[0]
        block = _BLOCK / 120.0
        # stage 0: an edge reaching at most `reach` degrees from its tail is clear if no land block lies within
        # floor(reach / block) + 1 blocks of the tail's block
        reach = float(np.max(np.maximum(np.abs(lat - lat0[:, None]), np.abs(lon - lon0[:, None])).max(axis=1)
                             + stray))
        far = _grown(int(reach // block) + 1)
        i, j = _raster_index(lat0, lon0, *far.shape)
        near_land = np.flatnonzero(far[i, j] | bent)
        suspect = bent.copy()
        coarse = _grown(1)
        for rows, la, lo in _resample(lat[near_land], lon[near_land], _COARSE_STEP):
            i, j = _raster_index(la, lo, *coarse.shape)
            suspect[near_land[rows]] |= coarse[i, j].any(axis=1)
        idx = np.flatnonzero(suspect)
        if idx.size:
            flat, flon = _geodesic_pieces(lat0[idx], lon0[idx], lat1[idx], lon1[idx])
            for rows, la, lo in _resample(flat, flon, _FINE_STEP):
                i, j = _raster_index(la, lo, *ocean.shape)
                blocked[idx[rows]] = ~ocean[i, j].all(axis=1)
    for poly in polys:
        margin = stray + 1e-9
        near = _near(lon, poly)
        cand = np.flatnonzero(~blocked & (lat.max(axis=1) + margin >= poly[:, 0].min())
                              & (lat.min(axis=1) - margin <= poly[:, 0].max())
                              & (near.max(axis=1) + margin >= poly[:, 1].min())
                              & (near.min(axis=1) - margin <= poly[:, 1].max()))
        if cand.size == 0:
            continue
        plat, plon = _geodesic_pieces(lat0[cand], lon0[cand], lat1[cand], lon1[cand])
        hit = np.zeros(cand.size, dtype=bool)
        for k in range(plat.shape[1] - 1):
            hit |= _segments_cross(poly, plat[:, k], plon[:, k], plat[:, k + 1], plon[:, k + 1])
        blocked[cand[hit]] = True
    return blocked
