"""The spatial graph the router searches: nodes, a neighbour stencil, and edges in CSR form.

A node links to its neighbours through a *stencil* of grid offsets (Δi, Δj): every offset with
max(|Δi|, |Δj|) ≤ ν and gcd(|Δi|, |Δj|) = 1, so that no edge runs over another node of the grid. ν = 1, 2, 3, 4
gives 8, 16, 32 and 48 directions. The angle between neighbouring directions, not the grid spacing, sets the
error of a graph route against the continuous optimum (reference: 8 directions +4.2 %, 32 directions +0.4 % on
Zermelo's linear-shear problem).

Edges are stored in compressed sparse row (CSR) form: the out-edges of node ``i`` are
``indptr[i]:indptr[i + 1]``, with head nodes ``indices[...]``, so an expanded node's edges are one slice.
"""

from __future__ import annotations

from math import gcd

import attrs
import numpy as np

from ..errors import InputError

#: number of directions → hop distance ν of the stencil
STENCILS = {8: 1, 16: 2, 32: 3, 48: 4}


def stencil_offsets(stencil: int) -> np.ndarray:
    """Grid offsets (Δi, Δj) of a ``stencil``-direction neighbour set, shape (stencil, 2), int.

    Raises :class:`InputError` for a stencil other than 8, 16, 32 or 48.
    """
    if isinstance(stencil, bool) or stencil not in STENCILS:
        raise InputError(f"stencil must be one of {sorted(STENCILS)} directions, got {stencil!r}")
    nu = STENCILS[stencil]
    offsets = [(di, dj) for di in range(-nu, nu + 1) for dj in range(-nu, nu + 1)
               if (di or dj) and gcd(abs(di), abs(dj)) == 1]
    out = np.array(offsets, dtype=np.int64)
    assert out.shape[0] == stencil
    return out


def _frozen(value) -> np.ndarray:
    arr = np.ascontiguousarray(value)
    arr.setflags(write=False)
    return arr


@attrs.frozen(eq=False)
class Graph:
    """Spatial graph in CSR form, the input of :func:`~seakeep_core.routing.earliest_arrival`.

    Attributes
    ----------
    lat, lon : ndarray, (n_nodes,)
        Node positions [deg] (planar graphs: y, x [m]).
    indptr : ndarray, (n_nodes + 1,) int64
        CSR row pointers: the out-edges of node ``i`` are ``indptr[i]:indptr[i + 1]``.
    indices : ndarray, (n_edges,) int64
        Head node of each edge.
    length : ndarray, (n_edges,)
        Edge length [m] (geodesic on WGS-84 for geographic graphs, Euclidean for planar ones).
    heading : ndarray, (n_edges,)
        Ship heading ψ along the edge at its midpoint [rad, counter-clockwise from East (planar: from +x), in
        [0, 2π)].
    mid_lat, mid_lon : ndarray, (n_edges,)
        Edge midpoints [deg] (planar: y, x [m]).
    start, end : int
        Node ids of the departure and the destination.
    geographic : bool
        True for a lat/lon graph, False for a planar one.
    tail : ndarray, (n_edges,) int64
        Tail node of each edge (derived from ``indptr``).
    to_end : ndarray, (n_nodes,)
        A lower bound of the distance from each node to ``end`` [m]: the geodesic (geographic) or straight
        (planar) distance; the A* heuristic divides it by the maximum speed over ground.
    node_ij : ndarray, (n_nodes, 2) int64
        Grid indices (i, j) of each node (corridor graphs: i along the great circle, j across it, positive to
        port; planar graphs: i along x, j along y).
    """

    lat: np.ndarray = attrs.field(converter=_frozen)
    lon: np.ndarray = attrs.field(converter=_frozen)
    indptr: np.ndarray = attrs.field(converter=_frozen)
    indices: np.ndarray = attrs.field(converter=_frozen)
    length: np.ndarray = attrs.field(converter=_frozen)
    heading: np.ndarray = attrs.field(converter=_frozen)
    mid_lat: np.ndarray = attrs.field(converter=_frozen)
    mid_lon: np.ndarray = attrs.field(converter=_frozen)
    start: int = attrs.field(converter=int)
    end: int = attrs.field(converter=int)
    geographic: bool = True
    to_end: np.ndarray = attrs.field(default=None, kw_only=True)
    node_ij: np.ndarray | None = attrs.field(default=None, kw_only=True)
    tail: np.ndarray = attrs.field(init=False)

    def __attrs_post_init__(self):
        n, m = self.lat.shape[0], self.indices.shape[0]
        if self.indptr.shape != (n + 1,) or self.indptr[0] != 0 or self.indptr[-1] != m:
            raise InputError(f"indptr must have n_nodes + 1 = {n + 1} entries from 0 to n_edges = {m}")
        for name in ("length", "heading", "mid_lat", "mid_lon"):
            if getattr(self, name).shape != (m,):
                raise InputError(f"Graph.{name} must have one value per edge ({m}), got {getattr(self, name).shape}")
        for name in ("start", "end"):
            if not 0 <= getattr(self, name) < n:
                raise InputError(f"Graph.{name} = {getattr(self, name)} is not a node id in [0, {n})")
        if self.start == self.end:
            raise InputError(f"start and end are the same node ({self.start})")
        tail = np.repeat(np.arange(n, dtype=np.int64), np.diff(self.indptr))
        object.__setattr__(self, "tail", _frozen(tail))
        if self.to_end is None:
            raise InputError("Graph.to_end (distance from each node to the end [m]) is required")
        object.__setattr__(self, "to_end", _frozen(np.asarray(self.to_end, dtype=float)))

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return int(self.lat.shape[0])

    @property
    def n_edges(self) -> int:
        """Number of edges."""
        return int(self.indices.shape[0])

    def out_edges(self, node: int) -> np.ndarray:
        """Edge ids leaving ``node``."""
        return np.arange(self.indptr[node], self.indptr[node + 1])


def csr_from_pairs(n_nodes: int, tail: np.ndarray, head: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sort edges by tail: the permutation to apply to per-edge arrays, and the CSR ``indptr``."""
    order = np.argsort(tail, kind="stable")
    indptr = np.zeros(n_nodes + 1, dtype=np.int64)
    np.cumsum(np.bincount(tail, minlength=n_nodes), out=indptr[1:])
    return order, indptr


def _node_of(point, x, y, name) -> tuple[int, int]:
    px, py = (float(v) for v in point)
    ix, iy = int(np.argmin(np.abs(x - px))), int(np.argmin(np.abs(y - py)))
    tol = 1e-9 * max(np.ptp(x), np.ptp(y), 1.0)
    if abs(x[ix] - px) > tol or abs(y[iy] - py) > tol:
        raise InputError(f"planar_graph {name}=({px}, {py}) is not a node of the grid "
                         f"(x in [{x[0]}, {x[-1]}], y in [{y[0]}, {y[-1]}]); the nearest node is ({x[ix]}, {y[iy]})")
    return ix, iy


def planar_graph(x, y, *, start, end, stencil: int = 16, blocked=None) -> Graph:
    """A regular planar grid graph, for analytical tests of the search.

    Parameters
    ----------
    x, y : array_like
        Grid coordinates [m], 1-D, strictly increasing; node (i, j) is at (x[i], y[j]).
    start, end : (x, y)
        Departure and destination [m]; each must be a grid node.
    stencil : {8, 16, 32, 48}
        Number of directions of the neighbour stencil.
    blocked : callable or array_like of bool, optional
        Nodes to leave out: a function ``blocked(x, y) -> bool array`` of node coordinates, or a (len(x),
        len(y)) boolean array. Edges touching a blocked node are dropped (an edge can still pass *between*
        blocked nodes: close such edges in the edge model instead).

    Returns
    -------
    Graph
        ``geographic=False``: ``lat`` holds y and ``lon`` holds x; ``heading`` is the angle from +x [rad].
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    for name, v in (("x", x), ("y", y)):
        if v.ndim != 1 or v.size < 2 or not np.all(np.isfinite(v)) or np.any(np.diff(v) <= 0):
            raise InputError(f"planar_graph {name} must be a 1-D strictly increasing finite array of >= 2 values")
    offsets = stencil_offsets(stencil)
    nx, ny = x.size, y.size
    keep = np.ones((nx, ny), dtype=bool)
    if blocked is not None:
        if callable(blocked):
            xx, yy = np.meshgrid(x, y, indexing="ij")
            keep = ~np.asarray(blocked(xx, yy), dtype=bool).reshape(nx, ny)
        else:
            b = np.asarray(blocked, dtype=bool)
            if b.shape != (nx, ny):
                raise InputError(f"planar_graph blocked must have shape (len(x), len(y)) = {(nx, ny)}, got {b.shape}")
            keep = ~b
    (si, sj), (ei, ej) = _node_of(start, x, y, "start"), _node_of(end, x, y, "end")
    for name, (i, j) in (("start", (si, sj)), ("end", (ei, ej))):
        if not keep[i, j]:
            raise InputError(f"planar_graph {name}=({x[i]}, {y[j]}) is a blocked node")
    node_id = np.full((nx, ny), -1, dtype=np.int64)
    ii, jj = np.nonzero(keep)
    node_id[ii, jj] = np.arange(ii.size)
    ti = ii[:, None] + offsets[None, :, 0]
    tj = jj[:, None] + offsets[None, :, 1]
    inside = (ti >= 0) & (ti < nx) & (tj >= 0) & (tj < ny)
    head = np.full(ti.shape, -1, dtype=np.int64)
    head[inside] = node_id[ti[inside], tj[inside]]
    ok = head >= 0
    tail = np.broadcast_to(np.arange(ii.size)[:, None], ok.shape)[ok]
    head = head[ok]
    x0, y0 = x[ii[tail]], y[jj[tail]]
    x1, y1 = x[ii[head]], y[jj[head]]
    dx, dy = x1 - x0, y1 - y0
    ex, ey = x[ei], y[ej]
    return Graph(lat=y[jj], lon=x[ii], indptr=np.concatenate([[0], np.cumsum(ok.sum(axis=1))]).astype(np.int64),
                 indices=head, length=np.hypot(dx, dy), heading=np.mod(np.arctan2(dy, dx), 2 * np.pi),
                 mid_lat=0.5 * (y0 + y1), mid_lon=0.5 * (x0 + x1), start=node_id[si, sj], end=node_id[ei, ej],
                 geographic=False, to_end=np.hypot(x[ii] - ex, y[jj] - ey), node_ij=np.stack([ii, jj], axis=1))
