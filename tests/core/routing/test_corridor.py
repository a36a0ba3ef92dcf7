"""Geographic graphs: corridor geometry against pyproj, land avoidance around Brittany, exclusions, bad input.

The land tests load the global-land-mask raster (a few seconds, once per process).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pyproj import Geod

from seakeep_core.conventions import heading_from_course_deg
from seakeep_core.errors import InputError
from seakeep_core.routing import LandMask, corridor_graph, earliest_arrival

GEOD = Geod(ellps="WGS84")
NM = 1852.0
#: south of Brittany (off Lorient) and north of it (off Roscoff); the great circle between crosses Finistère
SOUTH, NORTH = (47.3, -3.8), (49.0, -4.0)


def _speed_model(graph, speed):
    def edge_time(edges, t):
        return np.broadcast_to((graph.length[edges] / speed)[:, None], t.shape), np.zeros(t.shape, dtype=np.int64)

    return edge_time


def _dense(lat0, lon0, lat1, lon1, step_m=100.0):
    """Points every ``step_m`` along each geodesic (pyproj npts), an independent sampling of the edges."""
    out = []
    for a, b, c, d in zip(lat0, lon0, lat1, lon1, strict=True):
        dist = GEOD.inv(b, a, d, c)[2]
        pts = GEOD.npts(b, a, d, c, max(1, int(dist // step_m)), initial_idx=0, terminus_idx=0)
        out.append(np.array(pts)[:, ::-1])
    return np.concatenate(out)


@pytest.fixture(scope="module")
def globe():
    """The public point test of global-land-mask (the raster the router uses, queried independently)."""
    from global_land_mask import globe

    return globe


def test_corridor_geometry_against_pyproj():
    """A mid-Atlantic corridor without land check, 32 directions.

    Source: pyproj's geodesic inverse (Karney) computed here independently. Edge length = inverse distance of its
    end nodes (1e-9 relative); the midpoint is half way along (1e-6 m); the heading is the inverse azimuth from
    the midpoint to the head node, turned into ψ = CCW from East (1e-9 rad); start and end are exactly the given
    points; a node (i, j) lies |j|·spacing off the great-circle point i (1e-6 m); to_end is the inverse distance
    to the end; interior nodes have all 32 out-edges.
    """
    g = corridor_graph((40.0, -40.0), (45.0, -20.0), spacing_nm=20.0, width_nm=200.0, stencil=32, land=False)
    lat0, lon0 = g.lat[g.tail], g.lon[g.tail]
    lat1, lon1 = g.lat[g.indices], g.lon[g.indices]
    _, _, dist = GEOD.inv(lon0, lat0, lon1, lat1)
    np.testing.assert_allclose(g.length, dist, rtol=1e-9)
    _, _, half = GEOD.inv(lon0, lat0, g.mid_lon, g.mid_lat)
    np.testing.assert_allclose(half, 0.5 * dist, atol=1e-6)
    az_mid, _, _ = GEOD.inv(g.mid_lon, g.mid_lat, lon1, lat1)
    dpsi = np.angle(np.exp(1j * (g.heading - heading_from_course_deg(az_mid))))
    np.testing.assert_allclose(dpsi, 0.0, atol=1e-9)
    assert (g.lat[g.start], g.lon[g.start]) == (40.0, -40.0) and (g.lat[g.end], g.lon[g.end]) == (45.0, -20.0)
    az, _, total = GEOD.inv(-40.0, 40.0, -20.0, 45.0)
    i, j = g.node_ij[:, 0], g.node_ij[:, 1]
    n_along = i.max()
    glon, glat, _ = GEOD.fwd(np.full(i.size, -40.0), np.full(i.size, 40.0), np.full(i.size, az), i * total / n_along)
    off = GEOD.inv(glon, glat, g.lon, g.lat)[2]
    np.testing.assert_allclose(off, np.abs(j) * 20.0 * NM, atol=1e-6)
    assert j.max() == 5 and j.min() == -5
    np.testing.assert_allclose(g.to_end, GEOD.inv(g.lon, g.lat, np.full(g.n_nodes, -20.0),
                                                  np.full(g.n_nodes, 45.0))[2], rtol=1e-12, atol=1e-6)
    interior = (i >= 3) & (i <= n_along - 3) & (np.abs(j) <= 2)
    assert np.all(np.diff(g.indptr)[interior] == 32)


def test_heading_convention_a_person_can_check():
    """Eastward along the equator the axis edges have ψ = 0 (true course 090°); northward along 30° W,
    ψ = π/2 (course 000°). Source: the DESIGN convention (ψ CCW from East); tolerance 1e-9 rad."""
    east = corridor_graph((0.0, -30.0), (0.0, -25.0), spacing_nm=30.0, width_nm=0.0 + 60.0, stencil=8, land=False)
    axis = (east.node_ij[east.tail, 1] == 0) & (east.node_ij[east.indices, 1] == 0) & (
        east.node_ij[east.indices, 0] == east.node_ij[east.tail, 0] + 1)
    np.testing.assert_allclose(east.heading[axis], 0.0, atol=1e-9)
    north = corridor_graph((10.0, -30.0), (15.0, -30.0), spacing_nm=30.0, width_nm=60.0, stencil=8, land=False)
    axis = (north.node_ij[north.tail, 1] == 0) & (north.node_ij[north.indices, 1] == 0) & (
        north.node_ij[north.indices, 0] == north.node_ij[north.tail, 0] + 1)
    np.testing.assert_allclose(north.heading[axis], np.pi / 2, atol=1e-9)
    # j > 0 is to port: west of a northbound track
    assert np.all(north.lon[north.node_ij[:, 1] > 0] < -30.0)


def test_corridor_across_the_antimeridian():
    """(50 N, 175 E) -> (52 N, 170 W): longitudes wrap into [-180, 180) and no edge is longer than the longest
    hop (no 360° jump): max length < 1.05 × sqrt(2) × spacing for 8 directions; the route is the great circle
    (uniform speed, arrival = geodesic distance / speed to 0.1 %)."""
    g = corridor_graph((50.0, 175.0), (52.0, -170.0), spacing_nm=15.0, width_nm=60.0, stencil=8, land=False)
    assert np.all((g.lon >= -180) & (g.lon < 180)) and (g.lon > 170).any() and (g.lon < -170).any()
    assert g.length.max() < 1.05 * np.sqrt(2) * 15.0 * NM
    r = earliest_arrival(g, 0.0, _speed_model(g, 7.0), max_speed=7.0)
    assert r.arrival * 7.0 == pytest.approx(GEOD.inv(175.0, 50.0, -170.0, 52.0)[2], rel=1e-3)


def test_route_around_brittany_never_crosses_land(globe):
    """South of Brittany to north of it (47.3 N 3.8 W -> 49.0 N 4.0 W), 3 nm grid, 160 nm wide, 32 directions.

    Source: global-land-mask's own ``globe.is_land`` on every edge of the route sampled every 100 m along its
    geodesic (pyproj npts, independent of the router's sampling): no sample on land. The great circle between the
    two points, sampled the same way, crosses land (Finistère); the route is longer (measured 132 nm against
    102 nm) and rounds Pointe du Raz and Ouessant (min longitude < 4.6 W). The batched search arrives at the same
    time (1e-12).
    """
    assert not globe.is_land(np.array([SOUTH[0], NORTH[0]]), np.array([SOUTH[1], NORTH[1]])).any()
    g = corridor_graph(SOUTH, NORTH, spacing_nm=3.0, width_nm=160.0, stencil=32)
    r = earliest_arrival(g, 0.0, _speed_model(g, 7.0), max_speed=7.0)
    assert earliest_arrival(g, 0.0, _speed_model(g, 7.0), max_speed=7.0, batch=True).arrival == pytest.approx(
        r.arrival, rel=1e-12)
    pts = _dense(g.lat[r.nodes[:-1]], g.lon[r.nodes[:-1]], g.lat[r.nodes[1:]], g.lon[r.nodes[1:]])
    assert not globe.is_land(pts[:, 0], pts[:, 1]).any()
    gc = _dense([SOUTH[0]], [SOUTH[1]], [NORTH[0]], [NORTH[1]])
    assert globe.is_land(gc[:, 0], gc[:, 1]).any()
    distance = g.length[r.edges].sum()
    assert distance > GEOD.inv(SOUTH[1], SOUTH[0], NORTH[1], NORTH[0])[2] * 1.2
    assert g.lon[r.nodes].min() < -4.6
    assert not globe.is_land(g.lat, g.lon).any()


def test_land_screen_matches_dense_sampling(globe):
    """The router's staged land screen of edges against dense sampling with global-land-mask's is_land.

    Source: 1 500 random 2–40 km edges off the Brittany coast (seeded), each sampled every 50 m (pyproj npts).
    The screen may only miss corner cuts of raster cells shorter than its 1/480° spacing: disagreement < 0.5 % of
    edges (measured 0 of 1 500; on 3 000 such edges a 1/240° spacing missed 4 cuts of 150–250 m, 1/480° none),
    and every edge the dense sampling finds more than 300 m of land on is blocked.
    """
    from seakeep_core.routing._land import edges_blocked

    rng = np.random.default_rng(7)
    n = 1500
    lat0 = rng.uniform(47.5, 48.9, n)
    lon0 = rng.uniform(-5.3, -4.2, n)
    az = rng.uniform(0, 360, n)
    lon1, lat1, _ = GEOD.fwd(lon0, lat0, az, rng.uniform(2e3, 40e3, n))
    mine = edges_blocked(True, (), lat0, lon0, lat1, lon1)
    land_m = np.empty(n)
    for k in range(n):
        pts = _dense([lat0[k]], [lon0[k]], [lat1[k]], [lon1[k]], step_m=50.0)
        land_m[k] = globe.is_land(pts[:, 0], pts[:, 1]).sum() * 50.0
    brute = land_m > 0
    assert 0.2 < brute.mean() < 0.9  # the sample mixes open-sea and coastal edges
    assert np.mean(mine != brute) < 0.005
    assert np.all(mine[land_m > 300.0])


def test_land_mask_points_and_polygons():
    """Paris and Mont Blanc are land, the mid-Atlantic and the Bay of Biscay are sea (global-land-mask); a user
    polygon (globe=False) contains its centre and not a point outside; exclusions accept one bare polygon."""
    mask = LandMask()
    assert mask.is_land([48.85, 45.83, 40.0, 45.5], [2.35, 6.86, -40.0, -5.0]).tolist() == [True, True, False, False]
    square = [(10.0, 10.0), (10.0, 12.0), (12.0, 12.0), (12.0, 10.0)]
    poly = LandMask([square], globe=False)
    assert poly.is_land([11.0, 13.0, 11.0], [11.0, 11.0, 9.9]).tolist() == [True, False, False]
    assert LandMask(square, globe=False).is_land(11.0, 11.0)
    with pytest.raises(InputError, match="latitudes must be finite"):
        mask.is_land(95.0, 0.0)
    with pytest.raises(InputError, match="polygon 0 must be a list of at least 3"):
        LandMask([[(0.0, 0.0), (1.0, 1.0)]])


def test_exclusion_zone_is_avoided():
    """An exclusion polygon straddling the great circle (mid-Atlantic, no land): no node inside it, no edge of the
    route touching it (the route's edges sampled every 500 m, even-odd point test), and the route longer than
    the great circle; a start inside an exclusion is an InputError naming the point."""
    from seakeep_core.routing._land import inside_polygon

    zone = np.array([(41.0, -36.0), (44.5, -36.0), (44.5, -32.0), (41.0, -32.0)])
    g = corridor_graph((42.0, -40.0), (43.0, -28.0), spacing_nm=10.0, width_nm=400.0, stencil=16, land=False,
                       exclusions=[zone])
    assert not inside_polygon(zone, g.lat, g.lon).any()
    r = earliest_arrival(g, 0.0, _speed_model(g, 7.0), max_speed=7.0)
    pts = _dense(g.lat[r.nodes[:-1]], g.lon[r.nodes[:-1]], g.lat[r.nodes[1:]], g.lon[r.nodes[1:]], step_m=500.0)
    assert not inside_polygon(zone, pts[:, 0], pts[:, 1]).any()
    assert g.length[r.edges].sum() > 1.02 * GEOD.inv(-40.0, 42.0, -28.0, 43.0)[2]
    with pytest.raises(InputError, match=r"start = \(42.5, -34\) deg is inside an exclusion polygon"):
        corridor_graph((42.5, -34.0), (43.0, -28.0), spacing_nm=10.0, width_nm=100.0, land=False, exclusions=[zone])


@pytest.mark.parametrize(("args", "kwargs", "match"), [
    (((48.85, 2.35), (49.0, -4.0)), {}, r"start = \(48.85, 2.35\) deg is on land"),
    ((NORTH, (48.0, 0.0)), {}, r"end = \(48, 0\) deg is on land"),
    (((40.0, -40.0), (45.0, -20.0)), {"stencil": 24, "land": False}, "stencil must be one of"),
    (((40.0, -40.0), (40.01, -40.0)), {"land": False}, "less than one grid spacing"),
    (((40.0, -40.0), (45.0, -20.0)), {"width_nm": -5.0, "land": False}, "width_nm must be > 0"),
    (((95.0, -40.0), (45.0, -20.0)), {"land": False}, "latitude must be within"),
    ((("a", -40.0), (45.0, -20.0)), {"land": False}, "must be a \\(lat, lon\\) pair"),
    (((40.0, -40.0), (45.0, -20.0)), {"land": "yes"}, "land must be True"),
])
def test_corridor_bad_input(args, kwargs, match):
    """Bad corridor input raises InputError naming the argument, value and expectation."""
    kw = {"spacing_nm": 10.0, "width_nm": 100.0, **kwargs}
    with pytest.raises(InputError, match=match):
        corridor_graph(*args, **kw)


@settings(max_examples=15, deadline=None)
@given(lat0=st.floats(-60, 60), lon0=st.floats(-180, 180), bearing=st.floats(0, 360),
       dist_nm=st.floats(200, 3000), stencil=st.sampled_from([8, 16, 32, 48]))
def test_corridor_graph_is_symmetric_without_land(lat0, lon0, bearing, dist_nm, stencil):
    """Without land, every edge a -> b has its reverse b -> a with the same length (1e-9 relative), the same
    midpoint (1e-6 deg) and the opposite heading (π, 1e-9 rad): a geodesic's midpoint and azimuths do not depend
    on the direction it is sailed. Source: the symmetry of geodesics (pyproj); random corridors anywhere."""
    lon1, lat1, _ = GEOD.fwd(lon0, lat0, bearing, dist_nm * NM)
    g = corridor_graph((lat0, lon0), (lat1, lon1), spacing_nm=dist_nm / 12, width_nm=dist_nm / 3, stencil=stencil,
                       land=False)
    key = {(int(a), int(b)): e for e, (a, b) in enumerate(zip(g.tail, g.indices, strict=True))}
    rev = np.array([key[(int(b), int(a))] for a, b in zip(g.tail, g.indices, strict=True)])
    np.testing.assert_allclose(g.length[rev], g.length, rtol=1e-9)
    np.testing.assert_allclose(g.mid_lat[rev], g.mid_lat, atol=1e-6)
    np.testing.assert_allclose(np.angle(np.exp(1j * np.deg2rad(g.mid_lon[rev] - g.mid_lon))), 0.0, atol=1e-6)
    np.testing.assert_allclose(np.angle(np.exp(1j * (g.heading[rev] - g.heading - np.pi))), 0.0, atol=1e-9)
    assert g.n_nodes == 13 * (2 * 2 + 1) and g.node_ij[g.end].tolist() == [12, 0]
