"""Properties of the search: A* = Dijkstra = scipy on random fields, the trace is consistent, errors are clear."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from seakeep_core.errors import InputError
from seakeep_core.routing import NoRouteError, earliest_arrival, planar_graph, stencil_offsets


def _random_model(graph, seed, closures=True):
    """Random speeds in [0.5, 1] per edge, modulated in time by ±30 % (FIFO-safe; at most 1/0.7 m/s), and
    random edges closed in windows."""
    rng = np.random.default_rng(seed)
    base = graph.length / rng.uniform(0.5, 1.0, graph.n_edges)
    phase = rng.uniform(0, 2 * np.pi, graph.n_edges)
    omega = 0.5 / base.max()  # |d tau / dt| <= 0.3 * 0.5 < 1: travel time never falls faster than the clock
    shut = rng.random(graph.n_edges) < (0.3 if closures else 0.0)
    t_open = rng.uniform(0.0, 6.0, graph.n_edges)

    def edge_time(edges, t):
        tau = base[edges][:, None] * (1 + 0.3 * np.sin(omega * t + phase[edges][:, None]))
        closed = shut[edges][:, None] & (t < t_open[edges][:, None])
        choice = np.broadcast_to(edges[:, None] % 5, t.shape)
        return np.where(closed, np.inf, tau), choice

    return edge_time


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), stencil=st.sampled_from([8, 16, 32]),
       wait=st.sampled_from([(None, 0.0), (0.5, 3.0)]))
def test_astar_equals_dijkstra_on_random_fields(seed, stencil, wait):
    """A*, plain Dijkstra (heuristic=False) and the batched search on random time-dependent fields with closures
    and waits.

    Source: label setting with a consistent heuristic computes the same labels as Dijkstra (the heuristic,
    straight distance / max speed, never exceeds an edge's time), and so does the batched search (nodes within
    the shortest edge time of the least label are final). Same arrival to 1e-12 relative, A* expands no more
    nodes, the batched search makes fewer edge-model calls, and the returned trace is consistent: arrive − depart
    is the model's travel time at the depart time, depart = previous arrival + wait, the choice is the model's.
    """
    x = np.arange(12.0)
    y = np.arange(9.0)
    g = planar_graph(x, y, start=(0.0, 4.0), end=(11.0, 3.0), stencil=stencil)
    model = _random_model(g, seed)
    step, max_wait = wait
    try:
        a = earliest_arrival(g, 1.0, model, max_speed=1.5, wait_step=step, max_wait=max_wait)
    except NoRouteError:
        with pytest.raises(NoRouteError):
            earliest_arrival(g, 1.0, model, max_speed=1.5, wait_step=step, max_wait=max_wait, heuristic=False)
        return
    d = earliest_arrival(g, 1.0, model, max_speed=1.5, wait_step=step, max_wait=max_wait, heuristic=False)
    assert a.arrival == pytest.approx(d.arrival, rel=1e-12)
    assert a.expanded <= d.expanded
    for heuristic in (True, False):
        b = earliest_arrival(g, 1.0, model, max_speed=1.5, wait_step=step, max_wait=max_wait, heuristic=heuristic,
                             batch=True)
        assert b.arrival == pytest.approx(d.arrival, rel=1e-12)
        assert b.calls < d.calls
    tt, choice = model(a.edges, a.depart[:, None])
    np.testing.assert_allclose(a.arrive - a.depart, tt[:, 0], rtol=1e-12)
    np.testing.assert_array_equal(a.choice, choice[:, 0])
    np.testing.assert_allclose(a.depart, np.concatenate([[1.0], a.arrive[:-1]]) + a.wait, rtol=1e-12)
    assert np.all(a.wait <= max_wait) and np.all(a.wait >= 0)
    assert a.nodes[0] == g.start and a.nodes[-1] == g.end
    np.testing.assert_array_equal(g.tail[a.edges], a.nodes[:-1])
    np.testing.assert_array_equal(g.indices[a.edges], a.nodes[1:])


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), stencil=st.sampled_from([8, 16, 32, 48]))
def test_static_field_matches_scipy_dijkstra(seed, stencil):
    """Static random edge times: the arrival equals scipy.sparse.csgraph.dijkstra's distance (an independent
    implementation) to 1e-12 relative, with and without the heuristic, batched or not."""
    g = planar_graph(np.arange(10.0), np.arange(8.0), start=(1.0, 1.0), end=(8.0, 6.0), stencil=stencil)
    rng = np.random.default_rng(seed)
    tau = g.length / rng.uniform(0.2, 1.0, g.n_edges)

    def edge_time(edges, t):
        return np.broadcast_to(tau[edges][:, None], t.shape), np.zeros(t.shape, dtype=np.int64)

    ref = dijkstra(csr_matrix((tau, g.indices, g.indptr), shape=(g.n_nodes, g.n_nodes)), indices=g.start)[g.end]
    for heuristic, batch in ((True, False), (False, False), (True, True), (False, True)):
        r = earliest_arrival(g, 0.0, edge_time, max_speed=1.0, heuristic=heuristic, batch=batch)
        assert r.arrival == pytest.approx(ref, rel=1e-12)
        assert tau[r.edges].sum() == pytest.approx(ref, rel=1e-12)


def test_astar_expands_fewer_nodes_on_an_open_field():
    """Uniform speed on a 60 x 40 grid: A* reaches the end expanding far fewer nodes than Dijkstra (measured
    60 against 2 285 of 2 400 for the straight line along x); same arrival (1e-12)."""
    g = planar_graph(np.arange(60.0), np.arange(40.0), start=(0.0, 20.0), end=(59.0, 20.0), stencil=16)

    def edge_time(edges, t):
        return np.broadcast_to(g.length[edges][:, None], t.shape), np.zeros(t.shape, dtype=np.int64)

    a = earliest_arrival(g, 0.0, edge_time, max_speed=1.0)
    d = earliest_arrival(g, 0.0, edge_time, max_speed=1.0, heuristic=False)
    assert a.arrival == pytest.approx(59.0, rel=1e-12) and d.arrival == pytest.approx(59.0, rel=1e-12)
    assert a.expanded < 0.1 * d.expanded


def test_stencil_offsets_counts_and_gcd():
    """Stencils: 8, 16, 32, 48 distinct offsets with max(|i|, |j|) <= nu and gcd 1 (the knight's-move sets)."""
    from math import gcd

    for n, nu in ((8, 1), (16, 2), (32, 3), (48, 4)):
        off = stencil_offsets(n)
        assert off.shape == (n, 2) and len({tuple(o) for o in off}) == n
        assert np.abs(off).max() == nu
        assert all(gcd(abs(int(i)), abs(int(j))) == 1 for i, j in off)
    with pytest.raises(InputError, match="stencil must be one of"):
        stencil_offsets(12)


@pytest.mark.parametrize("batch", [False, True])
def test_progress_reports_to_completion(batch):
    """The progress callback gets ('route search', done, total) calls, non-decreasing, ending at total."""
    g = planar_graph(np.arange(30.0), np.arange(20.0), start=(0.0, 0.0), end=(29.0, 19.0), stencil=8)
    calls = []

    def edge_time(edges, t):
        return np.broadcast_to(g.length[edges][:, None], t.shape), np.zeros(t.shape, dtype=np.int64)

    earliest_arrival(g, 0.0, edge_time, max_speed=1.0, heuristic=False, batch=batch,
                     progress=lambda *a: calls.append(a))
    assert calls[0] == ("route search", 0, g.n_nodes) and calls[-1] == ("route search", g.n_nodes, g.n_nodes)
    assert len(calls) > 3 and all(b[1] >= a[1] for a, b in itertools.pairwise(calls))


def _wall(g, t1):
    """A band x in (4, 5) across the whole grid, closed to edges departed before t1; speed 1."""
    cut = (np.minimum(g.lon[g.tail], g.lon[g.indices]) < 5) & (np.maximum(g.lon[g.tail], g.lon[g.indices]) > 4)

    def edge_time(edges, t):
        closed = cut[edges][:, None] & (t < t1)
        return np.where(closed, np.inf, g.length[edges][:, None]), np.zeros(t.shape, dtype=np.int64)

    return edge_time


def test_unreachable_end_reports_reach_and_first_opening():
    """A wall closed until t1 = 7.3 and no waiting: NoRouteError (an InputError) naming the nodes reached; with a
    horizon it names the first edge to open and when (the probe grid of 0.25 s: 7.3 <= t < 7.55)."""
    g = planar_graph(np.arange(10.0), np.arange(5.0), start=(0.0, 2.0), end=(9.0, 2.0), stencil=16)
    with pytest.raises(NoRouteError, match="reached 25 of 50 nodes") as info:
        earliest_arrival(g, 0.0, _wall(g, 7.3), max_speed=1.0)
    assert isinstance(info.value, InputError) and info.value.reached == 25 and info.value.opens_at is None
    assert info.value.blocked_edges.size > 0
    with pytest.raises(NoRouteError, match="first to open is edge") as info:
        earliest_arrival(g, 0.0, _wall(g, 7.3), max_speed=1.0, wait_step=0.25, horizon=20.0)
    assert 7.3 <= info.value.opens_at < 7.55
    with pytest.raises(NoRouteError, match="none of them opens before"):
        earliest_arrival(g, 0.0, _wall(g, 70.0), max_speed=1.0, wait_step=0.25, horizon=20.0)
    r = earliest_arrival(g, 0.0, _wall(g, 7.3), max_speed=1.0, wait_step=0.25, max_wait=8.0)
    assert r.arrival == pytest.approx(7.5 + 5.0, abs=1e-12)


def test_disconnected_graph_is_a_clear_error():
    """Every node of the column x = 5 blocked: the graph itself does not connect start and end."""
    g = planar_graph(np.arange(10.0), np.arange(5.0), start=(0.0, 2.0), end=(9.0, 2.0), stencil=8,
                     blocked=lambda x, y: x == 5.0)

    def edge_time(edges, t):
        return np.broadcast_to(g.length[edges][:, None], t.shape), np.zeros(t.shape, dtype=np.int64)

    with pytest.raises(NoRouteError, match="does not connect them"):
        earliest_arrival(g, 0.0, edge_time, max_speed=1.0)


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"max_speed": 0.0}, "max_speed must be a speed > 0"),
    ({"max_speed": 0.5}, "faster than max_speed"),
    ({"max_speed": 1.0, "max_wait": 5.0}, "needs a wait_step"),
    ({"max_speed": 1.0, "max_wait": -1.0}, "max_wait must be"),
    ({"max_speed": 1.0, "max_wait": 5.0, "wait_step": 0.0}, "wait_step must be"),
])
def test_bad_search_arguments(kwargs, match):
    """Bad arguments raise InputError naming the argument, its value and what was expected."""
    g = planar_graph(np.arange(5.0), np.arange(5.0), start=(0.0, 0.0), end=(4.0, 4.0), stencil=8)

    def edge_time(edges, t):
        return np.broadcast_to(g.length[edges][:, None], t.shape), np.zeros(t.shape, dtype=np.int64)

    with pytest.raises(InputError, match=match):
        earliest_arrival(g, 0.0, edge_time, **kwargs)


def test_bad_edge_model_and_planar_input():
    """A NaN travel time, a start off the grid or on a blocked node, a bad grid: InputError with the value."""
    g = planar_graph(np.arange(5.0), np.arange(5.0), start=(0.0, 0.0), end=(4.0, 4.0), stencil=8)
    with pytest.raises(InputError, match="travel time of nan s for edge"):
        earliest_arrival(g, 0.0, lambda e, t: (np.full(t.shape, np.nan), np.zeros(t.shape, int)), max_speed=1.0)
    with pytest.raises(InputError, match=r"start=\(0.5, 0.0\) is not a node"):
        planar_graph(np.arange(5.0), np.arange(5.0), start=(0.5, 0.0), end=(4.0, 4.0))
    with pytest.raises(InputError, match=r"end=\(4.0, 4.0\) is a blocked node"):
        planar_graph(np.arange(5.0), np.arange(5.0), start=(0.0, 0.0), end=(4.0, 4.0), blocked=lambda x, y: x > 3)
    with pytest.raises(InputError, match="strictly increasing"):
        planar_graph([0.0, 0.0, 1.0], np.arange(5.0), start=(0.0, 0.0), end=(1.0, 4.0))
    with pytest.raises(InputError, match="same node"):
        planar_graph(np.arange(5.0), np.arange(5.0), start=(0.0, 0.0), end=(0.0, 0.0))


def test_batched_search_in_small_chunks_gives_the_same_labels():
    """The batched search splits a large batch's edges into chunks of ``max_edges``; with chunks of 7 edges (many
    per batch) every node labelled before the end gets the one-at-a-time Dijkstra label (1e-12). Source: label
    setting; a chunk only lowers the labels of unfinished heads, so the order of the chunks does not matter."""
    from seakeep_core.routing._search import _batched, _offsets, _one_at_a_time, _Search

    g = planar_graph(np.arange(15.0), np.arange(11.0), start=(0.0, 5.0), end=(14.0, 10.0), stencil=16)
    model = _random_model(g, 3)
    labels = []
    for run in (lambda s: _one_at_a_time(s, lambda *a: None, 10**9),
                lambda s: _batched(s, lambda *a: None, 10**9, max_edges=7)):
        s = _Search(g, 0.0, model, _offsets(0.5, 2.0), 1.5, heuristic=False)
        run(s)
        labels.append(s.label)
    final = labels[0] <= labels[0][g.end]  # final in both orders
    assert final.sum() > 0.8 * g.n_nodes
    np.testing.assert_allclose(labels[1][final], labels[0][final], rtol=1e-12)
