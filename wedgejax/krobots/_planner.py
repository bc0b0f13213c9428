"""The graph planner's kernel for k robots: retract to G, go to a vertex, follow a route, reverse.

A plan is a list of ``S = 4 + L`` segments (L = the longest route, :class:`Routes`):

0. preliminary: P_i → r(P_i) along H;
1. first: along the edge of r(P_i) to its v-empty end (a stay if r(P_i) is a vertex); the
   vertex reached is u_i (the v-vertex itself when a robot is at v in P_i);
2. main: the fixed route u_i → u_f in G, padded with stays;
3. third and final: the first and preliminary steps of P_f, reversed.

Within a segment every robot moves linearly in θ on one circle without crossing v, so clearance
is exact per pair (:func:`wedgejax.linear_min_separation`); a robot changes circle only at v.
The domains (n ≥ 2) are U' (neither r(P_i) nor r(P_f) a vertex of G), V' (exactly one), W'
(both). On each the plan is continuous: u_i and the route are locally constant, and the
segments' angles depend continuously on P_i, P_f. A point on an open edge goes to its v-empty
end, so at the preimages of v-empty vertices the plan is continuous across domains too; the
true discontinuities are the pairs with a robot at v in P_i or P_f, where u_i jumps between
the v-vertex and the 2n v-empty vertices around it.

For n = 1 the robots keep their cyclic order: pairs in different components of Conf_k(S¹)
get the status :data:`~wedgejax.krobots.CYCLIC_ORDER` (eagerly a ``ValueError``). Within a
component (a cycle of G) the main step is the two-rule planner of :mod:`._circle` (the first and
third steps are stays): domain 0 = the shorter way round (r(P_i), r(P_f) not antipodal on the
cycle), 1 = antipodal, forwards; a robot at v is an ordinary point there.
"""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np

from .._space import Config
from .._status import Status
from .._steps import FINAL, FIRST, MAIN, PRELIMINARY, THIRD
from .._types import Array, Bool, Float
from ._circle import arc_segments, coordinate
from ._config import CYCLIC_ORDER, raise_invalid, status_k
from ._graph import graph
from ._retract import edge_point, locate, wrap
from ._routes import next_edge, route_tables

__all__ = ["plan_fields", "raise_components", "vertex_point", "antipodal_gap"]


def _stand_in(n: int, k: int, dtype) -> Config:
    """A fixed valid configuration: robot i on circle i mod n, spread on its circle."""
    circle = np.arange(k) % n
    per = -(-k // n)
    angle = (np.arange(k) // n + 1) / (per + 1)
    return Config(jnp.asarray(circle, jnp.int32), jnp.asarray(angle, dtype))


def _ends(cfg: Config, n: int):
    """(vertex reached, lifted r(P), first-step segment, on-vertex flag) of one end."""
    k = cfg.angle.shape[-1]
    g = graph(n, k)
    edge, s = locate(cfg, n)
    lifted = wrap(edge_point(edge, s, n, k, cfg.angle.dtype), (s == 0)[..., None])
    ends = jnp.asarray(g.edge_vertices)[edge]
    w, u = ends[..., 0], ends[..., 1]
    vertex = jnp.where(s == 0, w, u)
    far = jnp.where((s == 0)[..., None], lifted, jnp.asarray(g.edge_end, cfg.angle.dtype)[edge])
    on_vertex = (s == 0) | (s == 1)
    return vertex, lifted, far, on_vertex, edge, s


def _route(cur, target, n: int, k: int, dtype):
    """The main step: L segments (circle, start, end) from ``cur`` to ``target``."""
    g, routes = graph(n, k), route_tables(n, k)
    arrays = tuple(jnp.asarray(x) for x in (routes.table, routes.parent_edge, routes.depth))
    v_circle = jnp.asarray(np.maximum(g.vertex_circle, 0))
    v_angle = jnp.asarray(g.vertex_angle, dtype)
    e_vertices, e_circles = jnp.asarray(g.edge_vertices), jnp.asarray(g.edge_circles)
    e_start, e_end = jnp.asarray(g.edge_start, dtype), jnp.asarray(g.edge_end, dtype)
    segments = []
    for _ in range(routes.max_hops):
        e = next_edge(routes, arrays, cur, target)
        move = (e >= 0)[..., None]
        e = jnp.maximum(e, 0)
        forward = (cur == e_vertices[e, 0])[..., None]
        a = jnp.where(forward, e_start[e], e_end[e])
        b = jnp.where(forward, e_end[e], e_start[e])
        here = v_angle[cur]
        segments.append((jnp.where(move, e_circles[e], v_circle[cur]),
                         jnp.where(move, a, here), jnp.where(move, b, here)))
        cur = jnp.where(move[..., 0], jnp.where(forward[..., 0], e_vertices[e, 1],
                                                e_vertices[e, 0]), cur)
    return segments


def _segments(start: Config, goal: Config, n: int):
    """(segments, vertices, domain, code, on-vertex flags of r(P_i) and r(P_f)) of every
    pair; invalid pairs planned from a stand-in and flagged by ``code``."""
    k = start.angle.shape[-1]
    code = jnp.maximum(status_k(start, n), status_k(goal, n))
    ok = (code == Status.OK)[..., None]
    safe = _stand_in(n, k, start.angle.dtype)
    start = Config(jnp.where(ok, start.circle, safe.circle), jnp.where(ok, start.angle,
                                                                         safe.angle))
    goal = Config(jnp.where(ok, goal.circle, safe.circle), jnp.where(ok, goal.angle, safe.angle))
    u_i, r_i, far_i, vert_i, edge_i, s_i = _ends(start, n)
    u_f, r_f, far_f, vert_f, edge_f, s_f = _ends(goal, n)
    component = jnp.asarray(route_tables(n, k).component)
    apart = component[u_i] != component[u_f]
    code = jnp.where((code == Status.OK) & apart, CYCLIC_ORDER, code)
    target = jnp.where(apart, u_i, u_f)
    dtype = start.angle.dtype
    head = [(start.circle, start.angle, r_i), (start.circle, r_i, far_i)]
    tail = [(goal.circle, far_f, r_f), (goal.circle, r_f, goal.angle)]
    if n == 1:
        pieces, domain = arc_segments(edge_i, s_i, edge_f, s_f, component[u_i], k, dtype)
        head[1], tail[0] = (start.circle, r_i, r_i), (goal.circle, r_f, r_f)
        e_circles = jnp.asarray(graph(1, k).edge_circles)
        main = [(e_circles[e], edge_point(e, a, 1, k, dtype), edge_point(e, b, 1, k, dtype))
                for e, a, b in pieces]
    else:
        main = _route(u_i, target, n, k, dtype)
        domain = vert_i.astype(jnp.int32) + vert_f.astype(jnp.int32)
    domain = jnp.where(code == Status.OK, domain, -1)
    on_vertex = jnp.stack([vert_i, vert_f], -1)
    return [*head, *main, *tail], jnp.stack([u_i, u_f], -1), domain, code, on_vertex


def plan_fields(start: Config, goal: Config, n_circles: int) -> dict:
    """The arguments of :meth:`wedgejax.Plan.build` but the planner, for every pair
    (traceable)."""
    segments, vertices, domain, code, on_vertex = _segments(start, goal, n_circles)
    circle, a, b = (jnp.stack(x, -2) for x in zip(*segments, strict=True))
    steps = [PRELIMINARY, FIRST, *[MAIN] * (len(segments) - 4), THIRD, FINAL]
    return dict(circle=circle, start=a, end=b, step=steps, status=code, domain=domain,
                nodes=vertices, states=jnp.where(on_vertex, 0, 1))


def raise_components(p, start: Config, goal: Config) -> None:
    """Eagerly: a ``ValueError`` for the first pair in different components."""
    codes = np.asarray(p.status)
    bad = np.argwhere(codes == CYCLIC_ORDER)
    if len(bad):
        index = tuple(int(i) for i in bad[0])
        try:
            raise_invalid(goal, index, CYCLIC_ORDER, "goal", len(bad))
        except ValueError as error:
            raise ValueError(f"{error}; the start's cyclic order differs (start[{index}])"
                             ) from None


def vertex_point(cfg: Config, n_circles: int) -> Bool[Array, "*batch"]:
    """True where r(P) is a vertex of G and P is valid."""
    _, s = locate(cfg, n_circles)
    return ((s == 0) | (s == 1)) & (status_k(cfg, n_circles) == Status.OK)


def antipodal_gap(start: Config, goal: Config, n_robots: int) -> Float[Array, "*batch"]:
    """n = 1: (x_f − x_i mod 2k) − k for the coordinates x of r(P_i), r(P_f) on their cycle of
    G (0: antipodal, the closed rule of :func:`~._circle.arc_segments`)."""
    edge_i, s_i = locate(start, 1)
    edge_f, s_f = locate(goal, 1)
    x_i, x_f = coordinate(edge_i, s_i, n_robots), coordinate(edge_f, s_f, n_robots)
    return jnp.mod(x_f - x_i, 2 * n_robots) - n_robots
