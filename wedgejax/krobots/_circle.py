"""One circle (n = 1): each component of G is a cycle of 2k vertices; a two-rule planner on it.

Conf_k(S¹) has (k − 1)! components, one per cyclic order, each deformation-retracting onto a
cycle of G. The vertices of a cycle get positions 0 … 2k − 1 in walking order, and a point of
the cycle at parameter s on the edge between positions p and p + 1 the coordinate x ∈ [0, 2k)
(x = p at position p, linear in s). Rule 0 (x_f − x_i mod 2k ≠ k, open): the shorter way round;
rule 1 (= k, closed): forwards. Both are continuous on their domain (the arc between the two
points moves continuously with them), so together with H this is a planner with TC = 2 rules.
"""

from __future__ import annotations

import functools

import jax.numpy as jnp
import numpy as np

from ._graph import graph
from ._routes import route_tables

__all__ = ["cycle_tables", "arc_segments", "coordinate"]


@functools.cache
def cycle_tables(n_robots: int) -> tuple[np.ndarray, np.ndarray]:
    """(position of each vertex in its cycle, ``(V,)``; edge between positions p and p + 1 of
    each component, ``(C, 2k)``) for the graph of ``n_robots`` robots on one circle."""
    g = graph(1, n_robots)
    component = route_tables(1, n_robots).component
    incident: list[list[int]] = [[] for _ in range(g.num_vertices)]
    for e, (w, u) in enumerate(g.edge_vertices):
        incident[w].append(e)
        incident[u].append(e)
    size = 2 * n_robots
    position = np.zeros(g.num_vertices, np.int32)
    cycle = np.zeros((component.max() + 1, size), np.int32)
    for c in range(component.max() + 1):
        x = int(np.flatnonzero(component == c)[0])
        e = min(incident[x])
        for p in range(size):
            position[x], cycle[c, p] = p, e
            w, u = g.edge_vertices[e]
            x = int(u if x == w else w)
            e = [f for f in incident[x] if f != e][0] if len(set(incident[x])) > 1 else e
    return position, cycle


def coordinate(edge, s, n_robots):
    """x ∈ [0, 2k) of the point at parameter s on ``edge`` (the edge between positions p and
    p + 1 of its cycle covers [p, p + 1])."""
    g = graph(1, n_robots)
    position, cycle = cycle_tables(n_robots)
    slot = np.zeros(g.num_edges, np.int32)
    slot[cycle] = np.arange(cycle.shape[1])[None, :]
    p = jnp.asarray(slot)[edge]
    at_w = jnp.asarray(position)[jnp.asarray(g.edge_vertices)[edge, 0]] == p
    return jnp.mod(p.astype(s.dtype) + jnp.where(at_w, s, 1.0 - s), 2 * n_robots)


def arc_segments(edge_i, s_i, edge_f, s_f, component, n_robots: int, dtype):
    """The k + 1 pieces of the arc from r(P_i) to r(P_f) on their cycle, and the rule.

    Returns:
        ``(pieces, rule)``: a list of (edge, s_start, s_end), each ``(*batch,)``, and the rule
        (0 shorter way, 1 antipodal) ``(*batch,)``.
    """
    g = graph(1, n_robots)
    size = 2 * n_robots
    _, cycle = cycle_tables(n_robots)
    position = jnp.asarray(cycle_tables(n_robots)[0])
    x_i = coordinate(edge_i, s_i, n_robots)
    x_f = coordinate(edge_f, s_f, n_robots)
    d = jnp.mod(x_f - x_i, size)
    rule = (d == n_robots).astype(jnp.int32)
    step = jnp.where(d <= n_robots, 1.0, -1.0).astype(dtype)
    total = jnp.where(d <= n_robots, d, size - d)
    # Cut points: x_i, then the integers in the direction of motion, up to x_f.
    first = jnp.where(step > 0, jnp.floor(x_i) + 1 - x_i, x_i - jnp.ceil(x_i) + 1)
    cuts = [jnp.zeros_like(x_i)] + [jnp.minimum(first + j, total) for j in range(n_robots)]
    cuts.append(total)
    ends = jnp.asarray(g.edge_vertices)
    pieces = []
    for a, b in zip(cuts[:-1], cuts[1:], strict=True):
        y0, y1 = x_i + step * a, x_i + step * b
        mid = jnp.mod(0.5 * (y0 + y1), size)
        p = jnp.floor(mid).astype(jnp.int32)
        e = jnp.asarray(cycle)[component, p]
        at_w = position[ends[e, 0]] == p
        base = p.astype(dtype)

        def param(y, at_w=at_w, base=base):
            off = jnp.mod(y - base, size)
            off = jnp.where(off > size - 1, off - size, off)
            return jnp.clip(jnp.where(at_w, off, 1.0 - off), 0.0, 1.0)

        pieces.append((e, param(y0), param(y1)))
    return pieces, rule
