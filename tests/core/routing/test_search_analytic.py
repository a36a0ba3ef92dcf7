"""The search against closed-form optima on planar graphs: uniform current, Zermelo's linear shear, a circular
no-go disc, a band closed until t1 (wait against detour)."""

from __future__ import annotations

import numpy as np
import pytest

from seakeep_core.routing import earliest_arrival, planar_graph

#: Zermelo, V = 1, u = y, (0, 0) -> (4, 0): exact minimum time (reference decision-layer.md §1.3)
T_ZERMELO = 3.055707


def _grid(x0, x1, y0, y1, h):
    return (np.round(np.arange(round(x0 / h), round(x1 / h) + 1) * h, 12),
            np.round(np.arange(round(y0 / h), round(y1 / h) + 1) * h, 12))


@pytest.mark.parametrize(("end", "current"), [((3.0, 1.0), (0.3, -0.2)), ((2.0, -2.0), (-0.4, 0.1)),
                                              ((4.0, 0.0), (0.0, 0.0)), ((1.0, 3.0), (0.5, 0.5))])
def test_uniform_current_straight_line(current_model, end, current):
    """Uniform current c: the fastest track is the straight line, time |d| / (c·e + sqrt(V² − |c|² + (c·e)²)).

    Source: the velocity triangle (closed form); the reachable set of a ship in a uniform current is a shifted
    disc, so the time "norm" is convex and the straight line (a stencil direction here) is optimal.
    Tolerance 1e-12 relative, and every edge of the route in the straight line's direction to 1e-12 rad.
    """
    x, y = _grid(-1.0, 4.0, -3.0, 4.0, 0.5)
    g = planar_graph(x, y, start=(0.0, 0.0), end=end, stencil=32)
    speed = 1.0
    model = current_model(g, speed, lambda px, py: (np.full_like(px, current[0]), np.full_like(px, current[1])))
    r = earliest_arrival(g, 0.0, model, max_speed=speed + np.hypot(*current))
    d = np.hypot(*end)
    e = np.array(end) / d
    ce = current[0] * e[0] + current[1] * e[1]
    expected = d / (ce + np.sqrt(speed**2 - current[0] ** 2 - current[1] ** 2 + ce**2))
    assert r.arrival == pytest.approx(expected, rel=1e-12)
    direction = np.arctan2(end[1], end[0]) % (2 * np.pi)
    np.testing.assert_allclose(g.heading[r.edges], direction, atol=1e-12)
    assert r.nodes[0] == g.start and r.nodes[-1] == g.end
    np.testing.assert_allclose(np.diff(np.concatenate([[0.0], r.arrive])), g.length[r.edges] / (
        ce + np.sqrt(speed**2 - current[0] ** 2 - current[1] ** 2 + ce**2)), rtol=1e-12)


def test_zermelo_linear_shear_converges_from_above(current_model):
    """Zermelo's problem, V = 1, current u = y along x, (0, 0) -> (4, 0), grid h = 0.1.

    Source: the exact optimum T* = 3.055707 (analytic extremals, decision-layer.md §1.3, computed independently
    of this code). The graph time is >= T* for every stencil, decreases as the stencil grows 8 -> 16 -> 32 -> 48,
    and is within 0.5 % of T* at 32 directions. The reference measured +4.233 %, +1.223 %, +0.478 % at h = 0.1 with
    its own lattice Dijkstra; we match those to 0.01 percentage point. The batched search gives the same times
    (1e-12).
    """
    x, y = _grid(0.0, 4.0, -0.3, 1.2, 0.1)
    times = {}
    for stencil in (8, 16, 32, 48):
        g = planar_graph(x, y, start=(0.0, 0.0), end=(4.0, 0.0), stencil=stencil)
        model = current_model(g, 1.0, lambda px, py: (py, np.zeros_like(py)))
        times[stencil] = earliest_arrival(g, 0.0, model, max_speed=1.0 + 1.2).arrival
        batched = earliest_arrival(g, 0.0, model, max_speed=1.0 + 1.2, batch=True)
        assert batched.arrival == pytest.approx(times[stencil], rel=1e-12)
    excess = {k: (t / T_ZERMELO - 1) * 100 for k, t in times.items()}
    assert all(v > 0 for v in excess.values())
    assert excess[8] > excess[16] > excess[32] > excess[48]
    assert excess[32] < 0.5
    for stencil, ref in ((8, 4.233), (16, 1.223), (32, 0.478)):
        assert excess[stencil] == pytest.approx(ref, abs=0.01)


def _segment_distance(graph, edges, centre):
    """Distance [m] from ``centre`` to each edge's straight segment."""
    tail, head = graph.tail[edges], graph.indices[edges]
    ax, ay = graph.lon[tail], graph.lat[tail]
    dx, dy = graph.lon[head] - ax, graph.lat[head] - ay
    s = np.clip(((centre[0] - ax) * dx + (centre[1] - ay) * dy) / (dx**2 + dy**2), 0.0, 1.0)
    return np.hypot(ax + s * dx - centre[0], ay + s * dy - centre[1])


def test_circular_no_go_tangent_arc():
    """A static no-go disc (centre (2, 0), R = 1) between (0, 0) and (4, 0), speed 1.

    Source: the shortest path around a disc is tangent segment + arc + tangent segment, closed form
    L* = 2·sqrt(d² − R²) + R·(π − 2·acos(R / d)) with d = 2 (= 2√3 + π/3 = 4.511299). Edges touching the open
    disc are closed (exact segment–circle distance), so the graph path is feasible for the continuum problem:
    time >= L* (to 1e-12), and within 0.5 % of it at 32 directions, h = 0.05 (measured: 16 directions +1.11 %,
    32 +0.45 %, 48 +0.36 %), closer at 48 than at 16.
    """
    d, radius = 2.0, 1.0
    exact = 2 * np.sqrt(d**2 - radius**2) + radius * (np.pi - 2 * np.arccos(radius / d))
    x, y = _grid(0.0, 4.0, -1.6, 1.6, 0.05)
    times = {}
    for stencil in (16, 32, 48):
        g = planar_graph(x, y, start=(0.0, 0.0), end=(4.0, 0.0), stencil=stencil)

        def edge_time(edges, t_depart, g=g):
            closed = _segment_distance(g, edges, (2.0, 0.0)) < radius
            tt = np.where(closed, np.inf, g.length[edges])[:, None]
            return np.broadcast_to(tt, t_depart.shape), np.zeros(t_depart.shape, dtype=np.int64)

        r = earliest_arrival(g, 0.0, edge_time, max_speed=1.0)
        assert np.all(_segment_distance(g, r.edges, (2.0, 0.0)) >= radius)
        times[stencil] = r.arrival
    assert min(times.values()) >= exact * (1 - 1e-12)
    assert times[32] / exact - 1 < 0.005
    assert times[48] < times[16]


def _band_model(graph, t1, band=((1.5, 2.5), 2.0)):
    """Speed 1; edges cutting the open band x in (1.5, 2.5), y < 2 are closed while departed before t1."""
    (xa, xb), ytop = band
    tail, head = graph.tail, graph.indices
    ax, ay = graph.lon[tail], graph.lat[tail]
    dx, dy = graph.lon[head] - ax, graph.lat[head] - ay
    # parameter interval of the segment inside the open band (Liang–Barsky clipping)
    lo, hi = np.zeros(graph.n_edges), np.ones(graph.n_edges)
    with np.errstate(divide="ignore", invalid="ignore"):
        for p, q in ((-dx, ax - xa), (dx, xb - ax), (dy, ytop - ay)):
            t = q / p
            lo = np.where(p < 0, np.maximum(lo, t), lo)
            hi = np.where(p > 0, np.minimum(hi, t), hi)
            lo = np.where((p == 0) & (q <= 0), 2.0, lo)
    cuts = hi - lo > 1e-12

    def edge_time(edges, t_depart):
        closed = cuts[edges][:, None] & (t_depart < t1)
        return np.where(closed, np.inf, graph.length[edges][:, None]), np.zeros(t_depart.shape, dtype=np.int64)

    return edge_time


@pytest.mark.parametrize(("t1", "expected", "waits"), [(0.0, 4.0, False), (3.0, 5.5, True), (3.25, 5.75, True),
                                                      (4.0, 6.0, False), (5.0, 6.0, False)])
@pytest.mark.parametrize("batch", [False, True])
def test_band_closed_until_t1_wait_or_detour(t1, expected, waits, batch):
    """A band x in (1.5, 2.5), y < 2 (the whole width below y = 2) closed to edges departed before t1; speed 1,
    (0, 0) -> (4, 0), 48 directions, h = 0.5, waits in steps of 0.25 up to 10.

    Source: closed form min(wait-then-straight, detour). Any path through the band starts a band-cutting edge at
    t >= t1 from x <= 1.5: T >= t1 + 2.5, reached by waiting at (1.5, 0) (t1 − 1.5 is a multiple of the wait
    step); any path around it is >= the Euclidean detour over the corners (1.5, 2), (2.5, 2): 2·2.5 + 1 = 6,
    which the 48-stencil holds exactly ((3, 4) hops). Tolerance 1e-12; a wait happens iff waiting wins. Both the
    one-node-at-a-time and the batched search.
    """
    x, y = _grid(0.0, 4.0, -1.0, 3.0, 0.5)
    g = planar_graph(x, y, start=(0.0, 0.0), end=(4.0, 0.0), stencil=48)
    r = earliest_arrival(g, 0.0, _band_model(g, t1), max_speed=1.0, wait_step=0.25, max_wait=10.0, batch=batch)
    assert r.arrival == pytest.approx(expected, abs=1e-12)
    assert (r.total_wait > 0) == waits
    if waits:
        assert r.total_wait == pytest.approx(t1 - 1.5, abs=1e-12)
        assert np.all(g.lat[r.nodes] == 0.0)
    elif t1 > 0:
        assert g.lat[r.nodes].max() == 2.0
    np.testing.assert_allclose(r.arrive - r.depart, g.length[r.edges], rtol=1e-12)
    np.testing.assert_allclose(r.depart[1:], r.arrive[:-1] + r.wait[1:], rtol=1e-12)


def test_band_without_waiting_never_enters_early():
    """Same band, t1 = 3, no waiting (max_wait = 0): the ship may only dawdle by sailing a longer track.

    Source: the closed-form bounds. The result lies between the wait-then-straight optimum 5.5 (waiting is a
    relaxation of not waiting) and the detour 6; no wait is recorded; every band-cutting edge of the route is
    departed at t >= t1 (closure is by departure time, so the ship may enter the band from its top edge once
    t >= t1: measured 5.83 via the corner (1.5, 2)).
    """
    x, y = _grid(0.0, 4.0, -1.0, 3.0, 0.5)
    g = planar_graph(x, y, start=(0.0, 0.0), end=(4.0, 0.0), stencil=48)
    model = _band_model(g, 3.0)
    r = earliest_arrival(g, 0.0, model, max_speed=1.0)
    assert 5.5 - 1e-12 <= r.arrival <= 6.0 + 1e-12
    assert r.total_wait == 0.0
    open_late, _ = model(r.edges, r.depart[:, None])
    assert np.all(np.isfinite(open_late))
