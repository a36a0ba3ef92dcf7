"""Edge models for the routing tests: a ship of speed V through the water in a current field (planar)."""

from __future__ import annotations

import numpy as np
import pytest


def ground_time(graph, edges, speed, current):
    """Travel time [s] of ``edges`` at speed ``speed`` [m/s] through the water, current ``current(x, y)`` [m/s].

    Ground speed along the unit edge direction e: c·e + sqrt(V² − |c|² + (c·e)²) (velocity triangle, the ship
    steering so that its track follows the edge), with the current at the edge midpoint; inf where the ship cannot
    make way along e.
    """
    x, y = graph.mid_lon[edges], graph.mid_lat[edges]
    cx, cy = current(x, y)
    ex, ey = np.cos(graph.heading[edges]), np.sin(graph.heading[edges])
    ce = cx * ex + cy * ey
    disc = speed**2 - (cx**2 + cy**2) + ce**2
    gs = ce + np.sqrt(np.maximum(disc, 0.0))
    ok = (disc >= 0) & (gs > 0)
    return np.where(ok, graph.length[edges] / np.where(ok, gs, 1.0), np.inf)


@pytest.fixture
def current_model():
    """Factory: an ``edge_time`` for a steady current field, the choice always 0."""

    def make(graph, speed, current):
        def edge_time(edges, t_depart):
            tt = ground_time(graph, edges, speed, current)[:, None]
            return np.broadcast_to(tt, t_depart.shape), np.zeros(t_depart.shape, dtype=np.int64)

        return edge_time

    return make
