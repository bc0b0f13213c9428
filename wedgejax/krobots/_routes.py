"""Fixed vertex-to-vertex routes in the graph G, as next-hop tables.

A route is a function of its two vertices alone (what continuity of the planner on each of its
domains needs). Up to :data:`ROUTE_TABLE_MAX_VERTICES` vertices the route is a shortest path by
travelled length (scipy's Dijkstra from every target, deterministic for a fixed graph; between
two vertices joined by parallel edges the lowest edge id), stored as a ``(V, V)`` next-edge
table. Beyond that it is the unique path in one fixed breadth-first spanning forest (roots the
lowest vertex of each component, O(V log V) memory): up to the common ancestor, then down.
"""

from __future__ import annotations

import dataclasses
import functools

import jax.numpy as jnp
import numpy as np

from ._graph import Graph, graph

__all__ = ["Routes", "route_tables", "next_edge", "ROUTE_TABLE_MAX_VERTICES"]

ROUTE_TABLE_MAX_VERTICES = 2048
"""Largest G routed by shortest paths (a (V, V) int32 table: 16 MiB at 2048 vertices)."""


@dataclasses.dataclass(frozen=True, eq=False)
class Routes:
    """Next-hop data of the routes of one graph (NumPy).

    Attributes:
        kind: ``"shortest"`` or ``"tree"``.
        max_hops: the most edges of any route (the planner's number of main segments).
        table: shortest: int32 ``(V, V)``, ``table[f, x]`` the edge to take at x toward f (−1
            at f); tree: int32 ``(J, V)`` binary lifting, ``table[j, x]`` the 2^j-th ancestor.
        parent_edge, depth: tree only: int32 ``(V,)`` edge to the parent (−1 at a root), depth.
        component: int32 ``(V,)`` component label of each vertex.
    """

    kind: str
    max_hops: int
    table: np.ndarray
    parent_edge: np.ndarray
    depth: np.ndarray
    component: np.ndarray


def _simple_edges(g: Graph) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One edge per adjacent vertex pair (the lowest id): (a, b, edge id), a < b."""
    a, b = np.sort(g.edge_vertices, axis=1).T
    key = a.astype(np.int64) * g.num_vertices + b
    _, first = np.unique(key, return_index=True)
    return a[first], b[first], first.astype(np.int32)


def _edge_between(g: Graph, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The lowest edge id joining x and y (arrays of adjacent vertices)."""
    a, b, ids = _simple_edges(g)
    key = a.astype(np.int64) * g.num_vertices + b
    want = np.minimum(x, y).astype(np.int64) * g.num_vertices + np.maximum(x, y)
    return ids[np.searchsorted(key, want)]


def _shortest(g: Graph, component: np.ndarray) -> Routes:
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    a, b, ids = _simple_edges(g)
    v = g.num_vertices
    weights = coo_matrix((g.edge_length[ids], (a, b)), shape=(v, v)).tocsr()
    _, pred = dijkstra(weights, directed=False, return_predecessors=True)
    hop = pred >= 0                                                   # pred[f, x]: x's next hop
    x = np.broadcast_to(np.arange(v), (v, v))
    table = np.full((v, v), -1, np.int32)
    table[hop] = _edge_between(g, x[hop], pred[hop])
    rows, cur, hops = np.arange(v)[:, None], x.copy(), 0
    while True:
        step = pred[rows, cur]
        moving = step >= 0
        if not moving.any():
            break
        cur, hops = np.where(moving, step, cur), hops + 1
    return Routes("shortest", hops, table, np.full(v, -1, np.int32), np.zeros(v, np.int32),
                  component)


def _tree(g: Graph, component: np.ndarray) -> Routes:
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import breadth_first_order

    a, b, _ = _simple_edges(g)
    v = g.num_vertices
    adjacency = coo_matrix((np.ones(len(a)), (a, b)), shape=(v, v)).tocsr()
    parent = np.full(v, -1, np.int64)
    depth = np.zeros(v, np.int64)
    for root in np.unique(component, return_index=True)[1]:
        order, pred = breadth_first_order(adjacency, int(root), directed=False)
        for x in order[1:]:                       # BFS order: parents come first
            parent[x], depth[x] = pred[x], depth[pred[x]] + 1
    has = parent >= 0
    parent_edge = np.full(v, -1, np.int32)
    parent_edge[has] = _edge_between(g, np.flatnonzero(has), parent[has])
    levels = max(1, int(depth.max()).bit_length())
    up = [np.where(has, parent, np.arange(v))]
    for _ in range(levels - 1):
        up.append(up[-1][up[-1]])
    return Routes("tree", 2 * int(depth.max()), np.stack(up).astype(np.int32), parent_edge,
                  depth.astype(np.int32), component)


@functools.cache
def route_tables(n_circles: int, n_robots: int) -> Routes:
    """The :class:`Routes` of ``graph(n_circles, n_robots)`` (cached).

    Raises:
        ValueError: as :func:`~wedgejax.krobots.graph`.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    g = graph(n_circles, n_robots)
    v = g.num_vertices
    w, u = g.edge_vertices.T
    _, component = connected_components(coo_matrix((np.ones(len(w)), (w, u)), shape=(v, v)),
                                        directed=False)
    component = component.astype(np.int32)
    return _shortest(g, component) if v <= ROUTE_TABLE_MAX_VERTICES else _tree(g, component)


def _ancestor(up, depth, x, d):
    """The ancestor of x at depth d ≤ depth[x] by binary lifting (JAX)."""
    climb = depth[x] - d
    for j in range(up.shape[0]):
        x = jnp.where((climb >> j) & 1 == 1, up[j][x], x)
    return x


def next_edge(routes: Routes, arrays: tuple, cur, target):
    """The edge to take at vertex ``cur`` toward ``target`` (−1 at the target); JAX, batched.

    Args:
        routes: the :class:`Routes` (static data: kind).
        arrays: ``(table, parent_edge, depth)`` as JAX arrays.
        cur, target: int32 vertex ids ``(*batch,)`` in one component.

    Returns:
        int32 ``(*batch,)`` edge ids.
    """
    table, parent_edge, depth = arrays
    if routes.kind == "shortest":
        return table[target, cur]
    parent = table[0]
    child = _ancestor(table, depth, target, jnp.minimum(depth[cur] + 1, depth[target]))
    down = (depth[target] > depth[cur]) & (parent[child] == cur)
    return jnp.where(cur == target, -1, jnp.where(down, parent_edge[child], parent_edge[cur]))
