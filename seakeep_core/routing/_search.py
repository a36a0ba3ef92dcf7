"""Time-dependent earliest-arrival search (label-setting A*) with waiting at nodes.

The label of a node is the earliest time the ship can be there. Expanding a node evaluates all its out-edges
at once, at departure offsets 0, Δw, 2Δw, …, ``max_wait`` after the node's label, in *one* call of the edge
model (an (m, w) array of departure times), and keeps per edge the offset that arrives first (the smallest
wait on ties). Waiting makes arrival non-decreasing in the time the ship reaches a node (FIFO), which is what
makes label setting exact: with waits allowed on the discrete offsets, the result is the earliest arrival over
all paths that leave each node at its label plus one of the offsets.

The A* heuristic is the remaining geodesic (or straight) distance divided by ``max_speed``, the largest speed
over ground on any edge. It is admissible and consistent (the distance to the end obeys the triangle inequality
and no edge is sailed faster than ``max_speed``), so the first time the end is taken off the heap its label is
optimal and A* returns the same arrival as Dijkstra (``heuristic=False``) while expanding fewer nodes. An edge
sailed faster than ``max_speed`` would break that; the search checks every edge it relaxes and raises.

Two orders of expansion give the same labels. One node per edge-model call (default), in A* order. Or batched
(``batch=True``): no edge takes less than δ = min(length) / max_speed, so every node labelled below
L_min + δ is final at once, and all of them are expanded in one call — a few hundred calls for a
North-Atlantic corridor instead of ten thousand, which is what costs when one call is a table lookup over speeds
and responses (benchmarks/bench_routing.py). Before calling the model, edges that could not improve their head
even at ``max_speed`` are dropped.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable

import attrs
import numpy as np

from ..errors import InputError
from ._graph import Graph, _frozen


class NoRouteError(InputError):
    """The destination cannot be reached: every path is closed (or too long to wait out).

    Attributes
    ----------
    reached : int
        Number of nodes the search reached.
    blocked_edges : ndarray
        Edges from a reached node to an unreached one that were closed at every departure tried.
    opens_at : float or None
        The earliest departure time [s] at which one of ``blocked_edges`` opens, when ``horizon`` let the search
        probe later times; None if unknown.
    opens_edge : int or None
        That edge.
    """

    def __init__(self, message, *, reached=0, blocked_edges=(), opens_at=None, opens_edge=None):
        super().__init__(message)
        self.reached = int(reached)
        self.blocked_edges = np.asarray(blocked_edges, dtype=np.int64)
        self.opens_at = opens_at
        self.opens_edge = opens_edge


@attrs.frozen(eq=False)
class SearchResult:
    """The earliest-arrival route found by :func:`earliest_arrival`.

    Attributes
    ----------
    nodes : ndarray, (k,) int
        Node ids from start to end.
    edges : ndarray, (k - 1,) int
        Edge ids sailed.
    depart : ndarray, (k - 1,)
        Time each edge is started, after any wait at its tail [s, same time origin as ``departure``].
    arrive : ndarray, (k - 1,)
        Time each edge's head is reached [s].
    wait : ndarray, (k - 1,)
        Waiting at the tail node before each edge [s].
    choice : ndarray, (k - 1,) int
        The edge model's choice on each edge (e.g. the index of the speed sailed).
    expanded : int
        Nodes expanded (taken off the heap) by the search.
    departure : float
        Departure time from the start node [s].
    reached : int
        Nodes with a finite label when the search stopped.
    calls : int
        Calls of the edge model.
    """

    nodes: np.ndarray = attrs.field(converter=_frozen)
    edges: np.ndarray = attrs.field(converter=_frozen)
    depart: np.ndarray = attrs.field(converter=_frozen)
    arrive: np.ndarray = attrs.field(converter=_frozen)
    wait: np.ndarray = attrs.field(converter=_frozen)
    choice: np.ndarray = attrs.field(converter=_frozen)
    expanded: int
    departure: float = 0.0
    reached: int = 0
    calls: int = 0

    @property
    def arrival(self) -> float:
        """Arrival time at the end node [s]."""
        return float(self.arrive[-1])

    @property
    def duration(self) -> float:
        """Time from departure to arrival, waits included [s]."""
        return self.arrival - self.departure

    @property
    def total_wait(self) -> float:
        """Total time spent waiting at nodes [s]."""
        return float(self.wait.sum())


def _offsets(wait_step, max_wait) -> np.ndarray:
    max_wait = float(max_wait)
    if not np.isfinite(max_wait) or max_wait < 0:
        raise InputError(f"max_wait must be a finite time >= 0 s, got {max_wait!r}")
    if max_wait == 0:
        return np.zeros(1)
    if wait_step is None:
        raise InputError(f"max_wait = {max_wait} s needs a wait_step [s] (the spacing of the waits tried)")
    wait_step = float(wait_step)
    if not np.isfinite(wait_step) or wait_step <= 0:
        raise InputError(f"wait_step must be a time > 0 s, got {wait_step!r}")
    n = int(np.floor(max_wait / wait_step * (1 + 1e-12))) + 1
    return np.arange(n) * wait_step


def _evaluate(edge_time, edges, t_dep):
    """Call the edge model; travel times as a float array shaped like ``t_dep``, the choice as returned."""
    travel, choice = edge_time(edges, t_dep)
    travel = np.asarray(travel, dtype=float)
    if travel.shape != t_dep.shape:
        travel = np.broadcast_to(travel, t_dep.shape)
    if not (travel >= 0).all():  # NaN or negative
        row, col = (int(v[0]) for v in np.nonzero(~(travel >= 0)))
        raise InputError(f"edge_time returned a travel time of {float(travel[row, col])} s for edge {int(edges[row])} "
                         f"departed at t = {float(t_dep[row, col]):g} s; expected >= 0 s, or inf for a closed edge")
    return travel, choice


def _picked(choice, rows, cols, shape) -> np.ndarray:
    """The model's choice at (rows, cols) of an array broadcastable to ``shape``."""
    choice = np.asarray(choice)
    if choice.shape != shape:
        choice = np.broadcast_to(choice, shape)
    return choice[rows, cols]


class _Search:
    """Labels, predecessors and the heap of one search; :meth:`relax` evaluates and relaxes a set of edges."""

    def __init__(self, graph, departure, edge_time, offsets, max_speed, heuristic):
        n = graph.n_nodes
        self.graph, self.edge_time, self.offsets, self.max_speed = graph, edge_time, offsets, max_speed
        self.h = graph.to_end / max_speed if heuristic else np.zeros(n)
        self.label = np.full(n, np.inf)
        self.pred = np.full(n, -1, dtype=np.int64)
        self.pred_wait = np.zeros(n)
        self.pred_choice = np.zeros(n, dtype=np.int64)
        self.done = np.zeros(n, dtype=bool)
        self.label[graph.start] = departure
        self.min_time = graph.length / max_speed  # no edge is sailed faster
        self.calls = 0
        degree = int(np.diff(graph.indptr).max(initial=1))
        self.offset_rows = np.tile(offsets, (degree, 1))  # t_dep = label + offset_rows[:m] for one tail

    def relax(self, tail_label, edges, heads, unique_heads: bool, bound=np.inf):
        """Evaluate ``edges`` departed from tails labelled ``tail_label`` (scalar or per edge); improve heads.

        Edges that cannot improve their head (even at ``max_speed``), or whose head cannot then beat ``bound`` (the
        end's label, with the heuristic), are not evaluated. Returns the (node, key) pairs improved.
        """
        label, h = self.label, self.h
        reach = tail_label + self.min_time[edges]
        useful = (reach < label[heads]) & (reach + h[heads] < bound)
        if not useful.all():
            edges, heads = edges[useful], heads[useful]
            if np.ndim(tail_label):
                tail_label = tail_label[useful]
            if edges.size == 0:
                return None
        m, w = edges.size, self.offsets.size
        if np.ndim(tail_label):
            t_dep = tail_label[:, None] + self.offsets
        elif m <= self.offset_rows.shape[0]:
            t_dep = self.offset_rows[:m] + tail_label
        else:
            t_dep = np.add.outer(np.full(m, tail_label), self.offsets)
        travel, choice = _evaluate(self.edge_time, edges, t_dep)
        self.calls += 1
        arrive = t_dep + travel
        if w > 1:
            k = arrive.argmin(axis=1)
            best = arrive[np.arange(m), k]
        else:
            k = np.zeros(m, dtype=np.int64)
            best = arrive[:, 0]
        if not unique_heads:  # keep the earliest arrival per head
            order = np.lexsort((best, heads))
            first = np.ones(m, dtype=bool)
            first[1:] = heads[order][1:] != heads[order][:-1]
            keep = order[first]
        else:
            keep = slice(None)
        idx = np.arange(m)[keep]
        idx = idx[best[idx] < label[heads[idx]]]
        if idx.size == 0:
            return None
        ki = k[idx]
        e_idx = edges[idx]
        tt = travel[idx, ki]
        fast = self.graph.length[e_idx] > self.max_speed * tt * (1 + 1e-9)
        if fast.any():
            f0 = int(np.flatnonzero(fast)[0])
            raise InputError(f"edge {int(e_idx[f0])} is sailed at {self.graph.length[e_idx[f0]] / tt[f0]:.6g} m/s over "
                             f"ground, faster than max_speed = {self.max_speed:.6g} m/s: the A* heuristic and the "
                             "search's pruning assume no edge is faster")
        v = heads[idx]
        bv = best[idx]
        label[v] = bv
        self.pred[v] = e_idx
        self.pred_wait[v] = self.offsets[ki]
        self.pred_choice[v] = _picked(choice, idx, ki, t_dep.shape)
        return v, bv


def _one_at_a_time(s: _Search, report, every) -> int:
    """Label-setting A* (or Dijkstra with h = 0): expand the node of least label + h, one per model call."""
    graph, label, done, h = s.graph, s.label, s.done, s.h
    start, end = graph.start, graph.end
    heap = [(label[start] + h[start], start)]
    heappop, heappush = heapq.heappop, heapq.heappush
    ptr = graph.indptr.tolist()
    indices = graph.indices
    all_edges = np.arange(graph.n_edges)
    expanded = 0
    while heap:
        _, u = heappop(heap)
        if done[u]:
            continue
        done[u] = True
        expanded += 1
        if expanded % every == 0:
            report("route search", expanded, graph.n_nodes)
        if u == end:
            break
        lo, hi = ptr[u], ptr[u + 1]
        if lo == hi:
            continue
        heads = indices[lo:hi]
        open_ = ~done[heads]
        edges = all_edges[lo:hi]
        if not open_.all():
            edges, heads = edges[open_], heads[open_]
            if edges.size == 0:
                continue
        out = s.relax(label[u], edges, heads, unique_heads=True)
        if out is not None:
            v, bv = out
            for f, node in zip((bv + h[v]).tolist(), v.tolist(), strict=True):
                heappush(heap, (f, node))
    return expanded


def _batched(s: _Search, report, every, max_edges: int = 50_000) -> int:
    """Label-setting in time windows: every node labelled within δ of the least label is final at once.

    δ = the shortest possible edge time (min length / max_speed): a node x with label < L_min + δ cannot be
    improved through any other unfinished node y (that path arrives at >= label[y] + δ >= L_min + δ). All such
    nodes are expanded together in one edge-model call, which returns the same labels as Dijkstra in far fewer
    calls. With the heuristic, once the end is labelled, nodes and edges that cannot beat its label
    (label + h >= label[end]) are pruned.
    """
    graph, label, done, h = s.graph, s.label, s.done, s.h
    start, end = graph.start, graph.end
    delta = float(s.min_time.min()) if graph.n_edges else 0.0
    heap = [(label[start], start)]
    heappop, heappush = heapq.heappop, heapq.heappush
    indptr, indices = graph.indptr, graph.indices
    expanded = 0
    while heap:
        key, u = heappop(heap)
        if done[u]:
            continue
        limit = key + delta
        batch = [u]
        done[u] = True
        while heap and heap[0][0] < limit:
            _, y = heappop(heap)
            if not done[y]:
                done[y] = True
                batch.append(y)
        before = expanded
        expanded += len(batch)
        if expanded // every > before // every:
            report("route search", expanded, graph.n_nodes)
        if done[end]:
            break
        nodes = np.array(batch, dtype=np.int64)
        bound = label[end]
        if np.isfinite(bound):
            nodes = nodes[label[nodes] + h[nodes] < bound]
        counts = indptr[nodes + 1] - indptr[nodes]
        nodes, counts = nodes[counts > 0], counts[counts > 0]
        if nodes.size == 0:
            continue
        # the out-edges of every node of the batch, in chunks of about max_edges
        for part in np.array_split(np.arange(nodes.size), max(1, int(counts.sum()) // max_edges)):
            tails, deg = nodes[part], counts[part]
            first = np.repeat(indptr[tails] - (np.cumsum(deg) - deg), deg)
            edges = np.arange(int(deg.sum())) + first
            heads = indices[edges]
            tail_of = np.repeat(tails, deg)
            open_ = ~done[heads]
            edges, heads, tail_of = edges[open_], heads[open_], tail_of[open_]
            if edges.size == 0:
                continue
            out = s.relax(label[tail_of], edges, heads, unique_heads=False, bound=label[end])
            if out is not None:
                v, bv = out
                for f, node in zip(bv.tolist(), v.tolist(), strict=True):
                    heappush(heap, (f, node))
    return expanded


def earliest_arrival(graph: Graph, departure: float, edge_time: Callable, *, max_speed: float,
                     wait_step: float | None = None, max_wait: float = 0.0, heuristic: bool = True,
                     batch: bool = False, horizon: float | None = None, progress=None) -> SearchResult:
    """Earliest arrival at ``graph.end`` leaving ``graph.start`` at ``departure``, through a time-dependent graph.

    Parameters
    ----------
    graph : Graph
        The spatial graph.
    departure : float
        Departure time [s] (any origin; the edge model reads the same clock).
    edge_time : callable
        ``edge_time(edge_ids, t_depart) -> (travel_time, choice)``: ``edge_ids`` an (m,) int array,
        ``t_depart`` an (m, w) float array of departure times [s]; returns the travel times [s] (same shape,
        ``inf`` where the edge is closed at that time) and an int array of the model's choice (e.g. the
        speed index), same shape (or broadcastable to it).
    max_speed : float
        An upper bound of the speed over ground on every edge [m/s] (length / travel time); the heuristic
        divides the remaining distance by it. Exceeding it raises :class:`InputError`.
    wait_step, max_wait : float
        Waits tried at each node [s]: 0, wait_step, …, up to max_wait. ``max_wait = 0`` (default): no waiting.
    heuristic : bool
        True: A* (with ``batch``: pruning against the end's label). False: plain time-dependent Dijkstra (same
        result, more nodes expanded).
    batch : bool
        False (default): one node per edge-model call, in A*/Dijkstra order. True: label-setting in time
        windows — all nodes within the shortest possible edge time of the least label are final together and
        expanded in one call (same arrival; far fewer, larger calls: faster when a call costs more than its
        rows, as a seakeeping table lookup does).
    horizon : float, optional
        If the end cannot be reached, probe the closed frontier edges at departures up to this time [s] (in
        steps of ``wait_step``, or 1 h) to report when the first one opens.
    progress : callable, optional
        ``progress(step, done, total)``, called about every 2 % of the nodes expanded.

    Returns
    -------
    SearchResult

    Raises
    ------
    NoRouteError
        The end is not reachable; the message gives the nodes reached and, with ``horizon``, the earliest time
        a blocking edge opens.
    """
    if not isinstance(graph, Graph):
        raise InputError(f"graph must be a seakeep_core.routing.Graph, got {type(graph).__name__}")
    departure = float(departure)
    if not np.isfinite(departure):
        raise InputError(f"departure must be a finite time [s], got {departure!r}")
    max_speed = float(max_speed)
    if not np.isfinite(max_speed) or max_speed <= 0:
        raise InputError(f"max_speed must be a speed > 0 m/s, got {max_speed!r}")
    offsets = _offsets(wait_step, max_wait)
    n = graph.n_nodes
    s = _Search(graph, departure, edge_time, offsets, max_speed, heuristic)
    report = progress or (lambda *a: None)
    every = max(1, n // 50)
    report("route search", 0, n)
    expanded = (_batched if batch else _one_at_a_time)(s, report, every)
    report("route search", n, n)
    reached = int(np.isfinite(s.label).sum())
    if not np.isfinite(s.label[graph.end]):
        raise _no_route(graph, s.label, edge_time, offsets, departure, horizon, wait_step, reached)
    return _trace(graph, s.pred, s.pred_wait, s.pred_choice, s.label, expanded, departure, reached, s.calls)


def _trace(graph, pred, pred_wait, pred_choice, label, expanded, departure, reached, calls) -> SearchResult:
    edges = []
    node = graph.end
    while node != graph.start:
        e = pred[node]
        edges.append(e)
        node = graph.tail[e]
    edges = np.array(edges[::-1], dtype=np.int64)
    heads = graph.indices[edges]
    nodes = np.concatenate([[graph.start], heads])
    arrive = label[heads]
    wait = pred_wait[heads]
    depart = label[nodes[:-1]] + wait
    return SearchResult(nodes=nodes, edges=edges, depart=depart, arrive=arrive, wait=wait,
                        choice=pred_choice[heads], expanded=expanded, departure=departure, reached=reached,
                        calls=calls)


def _no_route(graph, label, edge_time, offsets, departure, horizon, wait_step, reached) -> NoRouteError:
    reached_mask = np.isfinite(label)
    frontier = np.flatnonzero(reached_mask[graph.tail] & ~reached_mask[graph.indices])
    msg = (f"no route from node {graph.start} to node {graph.end} departing at t = {departure:g} s: "
           f"the search reached {reached} of {graph.n_nodes} nodes; {frontier.size} edges leading on from them "
           f"were closed at every departure tried (waits up to {offsets[-1]:g} s)")
    opens_at = opens_edge = None
    if horizon is not None and frontier.size:
        step = float(wait_step) if wait_step else 3600.0
        tail_label = label[graph.tail[frontier]]
        start = float(tail_label.min())
        times = np.arange(start, float(horizon) + step * 1e-9, step)
        best = np.inf
        for chunk in np.array_split(times, max(1, times.size // 64)):
            if chunk.size == 0 or chunk[0] >= best:
                break
            t_dep = np.maximum(tail_label[:, None], chunk[None, :])  # never before the edge's tail is reached
            travel, _ = _evaluate(edge_time, frontier, np.ascontiguousarray(t_dep))
            ok = np.isfinite(travel)
            if ok.any():
                row, col = np.unravel_index(np.argmin(np.where(ok, t_dep, np.inf)), t_dep.shape)
                if t_dep[row, col] < best:
                    best = float(t_dep[row, col])
                    opens_at, opens_edge = best, int(frontier[row])
        if opens_at is None:
            msg += f"; none of them opens before the horizon t = {float(horizon):g} s"
        else:
            msg += (f"; the first to open is edge {opens_edge} (node {int(graph.tail[opens_edge])} -> "
                    f"{int(graph.indices[opens_edge])}) at t = {opens_at:g} s: allow waits up to "
                    f"{opens_at - float(label[graph.tail[opens_edge]]):g} s or depart later")
    elif frontier.size == 0:
        msg = (f"no route from node {graph.start} to node {graph.end}: the graph does not connect them "
               f"(the search reached {reached} of {graph.n_nodes} nodes and no edge leads on)")
    return NoRouteError(msg, reached=reached, blocked_edges=frontier, opens_at=opens_at, opens_edge=opens_edge)
