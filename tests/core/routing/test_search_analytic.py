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
    its own lattice Dijkstra; we match those to 0.01 percentage point.
    """
    x, y = _grid(0.0, 4.0, -0.3, 1.2, 0.1)
    times = {}
    for stencil in (8, 16, 32, 48):
        g = planar_graph(x, y, start=(0.0, 0.0), end=(4.0, 0.0), stencil=stencil)
        model = current_model(g, 1.0, lambda px, py: (py, np.zeros_like(py)))
        times[stencil] = earliest_arrival(g, 0.0, model, max_speed=1.0 + 1.2).arrival
    excess = {k: (t / T_ZERMELO - 1) * 100 for k, t in times.items()}
    assert all(v > 0 for v in excess.values())
    assert excess[8] > excess[16] > excess[32] > excess[48]
    assert excess[32] < 0.5
    for stencil, ref in ((8, 4.233), (16, 1.223), (32, 0.478)):
        assert excess[stencil] == pytest.approx(ref, abs=0.01)
