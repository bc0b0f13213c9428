"""The planner for k robots: retract to G, go to a vertex, follow a fixed route, reverse.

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

import dataclasses
import functools

import jax
import jax.numpy as jnp
import numpy as np

from .._jit import is_concrete
from .._space import Config, as_config, as_float, common_float, safe_divide
from .._status import Status, error_if, raise_on_failure
from .._steps import FINAL, FIRST, MAIN, PRELIMINARY, THIRD, check_num_samples, times
from .._types import Array, Bool, Float, Int
from ._circle import arc_segments
from ._config import CYCLIC_ORDER, check_container, raise_invalid, status_k, validate_k
from ._graph import graph
from ._retract import edge_point, locate, wrap
from ._routes import next_edge, route_tables

__all__ = ["KPlan", "plan_k", "sample_k", "path_at_k", "plan_paths_k", "domain_k", "is_vertex_k"]


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class KPlan:
    """A batch of k-robot plans as fixed-size segment lists (a pytree).

    Attributes:
        circle: int32 ``(*batch, S, k)`` circle of each robot on each segment.
        start, end: float ``(*batch, S, k)`` angles at the segment's ends (1 = v from above).
        step: int32 ``(*batch, S)`` the algorithm step of each segment (0 … 4).
        vertices: int32 ``(*batch, 2)`` u_i, u_f (vertex ids of :func:`graph`).
        domain: int32 ``(*batch,)`` 0 = U', 1 = V', 2 = W' (n = 1: 0 = not antipodal, 1 =
            antipodal on the cycle); −1 for an invalid pair.
        status: int32 ``(*batch,)`` 0, a :class:`wedgejax.Status` code, or
            :data:`~wedgejax.krobots.CYCLIC_ORDER`; invalid pairs have NaN angles.
        n_circles: static n.
    """

    circle: Int[Array, "*batch S k"]
    start: Float[Array, "*batch S k"]
    end: Float[Array, "*batch S k"]
    step: Int[Array, "*batch S"]
    vertices: Int[Array, "*batch 2"]
    domain: Int[Array, "*batch"]
    status: Int[Array, "*batch"]
    n_circles: int = dataclasses.field(metadata={"static": True}, default=3)

    @property
    def valid(self) -> Bool[Array, "*batch"]:
        return self.status == Status.OK

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(self.status.shape)

    @property
    def segment_length(self) -> Float[Array, "*batch S"]:
        """Travelled length Σ_robots |Δθ| of each segment."""
        return jnp.sum(jnp.abs(self.end - self.start), axis=-1)

    @property
    def length(self) -> Float[Array, "*batch"]:
        """Travelled length Σ_segments Σ_robots |Δθ|."""
        return jnp.sum(jnp.abs(self.end - self.start), axis=(-2, -1))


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
    """(segments, vertices, domain, code) of every pair; invalid pairs planned from a
    stand-in and flagged by ``code``."""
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
    return [*head, *main, *tail], jnp.stack([u_i, u_f], -1), domain, code


def _plan_impl(start: Config, goal: Config, n_circles: int, throw: bool = False) -> KPlan:
    segments, vertices, domain, code = _segments(start, goal, n_circles)
    if throw:
        error_if(code, "plan")
    circle, a, b = (jnp.stack(x, -2) for x in zip(*segments, strict=True))
    steps = np.array([PRELIMINARY, FIRST, *[MAIN] * (len(segments) - 4), THIRD, FINAL],
                     np.int32)
    bad = (code != Status.OK)[..., None, None]
    return KPlan(circle=circle.astype(jnp.int32), start=jnp.where(bad, jnp.nan, a),
                 end=jnp.where(bad, jnp.nan, b),
                 step=jnp.broadcast_to(jnp.asarray(steps), (*code.shape, len(segments))),
                 vertices=vertices.astype(jnp.int32), domain=domain, status=code,
                 n_circles=n_circles)


_plan_jit = jax.jit(_plan_impl, static_argnames=("n_circles", "throw"))


def _prepare(start, goal, n_circles, check):
    """Static checks, dtypes and shapes, eager validation, broadcasting of the batch."""
    if isinstance(n_circles, bool) or not isinstance(n_circles, int | np.integer) \
            or n_circles < 1:
        raise ValueError(f"n_circles must be an integer >= 1, got {n_circles!r}")
    check_container(start, "start")
    k = start.angle.shape[-1]
    check_container(goal, "goal", n_robots=k)
    graph(int(n_circles), k)                               # size checks
    if check and is_concrete(start, goal):
        validate_k(start, n_circles, "start")
        validate_k(goal, n_circles, "goal")
    start, goal = as_config(start, "start", robots=k), as_config(goal, "goal", robots=k)
    batch = jnp.broadcast_shapes(start.shape, goal.shape)
    dtype = common_float(start.angle.dtype, goal.angle.dtype)

    def bcast(c: Config) -> Config:
        return Config(jnp.broadcast_to(jnp.asarray(c.circle, jnp.int32), (*batch, k)),
                      jnp.broadcast_to(jnp.asarray(c.angle, dtype), (*batch, k)))

    return bcast(start), bcast(goal), int(n_circles)


def _raise_components(p: KPlan, start: Config, goal: Config) -> None:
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


def plan_k(start: Config, goal: Config, n_circles: int = 3, *, check: bool = True,
           throw: bool = False) -> KPlan:
    """Plan collision-free paths of k robots from ``start`` to ``goal`` (batched, jitted).

    Args:
        start, goal: Configs ``(*batch, k)`` (batch shapes broadcast; k ≥ 1 from the last
            axis, the same for both).
        n_circles: n (static).
        check: validate concrete inputs eagerly. Under ``jit``/``vmap`` invalid pairs give
            ``status != 0`` and NaN angles instead.
        throw: also raise when some pair is invalid, inside ``jit`` too, at run time
            (:func:`wedgejax._status.error_if`); eagerly a plain ``ValueError``.

    Returns:
        :class:`KPlan` of batch shape ``(*batch,)``.

    Raises:
        ValueError: eagerly, naming the first invalid entry (NaN, angle or circle range,
            collision, or for n = 1 different cyclic orders of start and goal); also for a bad
            ``n_circles``, dtype or shape.
        TypeError: if start or goal is not a Config.
    """
    start, goal, n = _prepare(start, goal, n_circles, check)
    eager = is_concrete(start, goal)
    p = _plan_jit(start, goal, n_circles=n, throw=throw and not eager)
    if check and eager:
        _raise_components(p, start, goal)
    if throw and eager:
        raise_on_failure(p.status, "plan")
    return p


def _evaluate(p: KPlan, t: Float[Array, "*batch K"]) -> Config:
    """Positions at fractions t of the travelled length (exact P_i, P_f at t = 0, 1).

    The sample at arc length s = t·L lies on the segment picked by one select per segment
    boundary (segments of length 0 are skipped), at the fraction (s − begin)/length of it.
    The robots' steps are summed one by one, in robot order: XLA's reduction over a short
    axis associates differently with the batch size, and a pair's path must not depend on
    the batch (or chunk) it is planned in.
    """
    steps = jnp.abs(p.end - p.start)
    lengths = steps[..., 0]                                            # (*b, S)
    for i in range(1, steps.shape[-1]):
        lengths = lengths + steps[..., i]
    cum_end = jnp.cumsum(lengths, -1)
    s = (t * cum_end[..., -1:])[..., None]                             # (*b, K, 1)
    num = p.circle.shape[-2]

    def pick(x, j):                                                    # (*b, S, k) → (*b,1,k)
        return x[..., j:j + 1, :]

    circle, a0, a1 = pick(p.circle, 0), pick(p.start, 0), pick(p.end, 0)
    inv = safe_divide(1.0, lengths)[..., None, None]
    inv_len, begin = inv[..., 0, :, :], (cum_end - lengths)[..., 0, None, None]
    for j in range(1, num):
        on = cum_end[..., j - 1, None, None] <= s
        circle = jnp.where(on, pick(p.circle, j), circle)
        a0, a1 = jnp.where(on, pick(p.start, j), a0), jnp.where(on, pick(p.end, j), a1)
        inv_len = jnp.where(on, inv[..., j, :, :], inv_len)
        begin = jnp.where(on, (cum_end - lengths)[..., j, None, None], begin)
    frac = jnp.clip(jnp.where(inv_len > 0, (s - begin) * inv_len, 0.0), 0.0, 1.0)
    angle = a0 + frac * (a1 - a0)
    angle = angle - jnp.floor(angle)
    first, last = (t == 0)[..., None], (t == 1)[..., None]
    angle = jnp.where(first, pick(p.start, 0), angle)
    angle = jnp.where(last, jnp.mod(pick(p.end, num - 1), 1.0), angle)
    circle = jnp.where(first, pick(p.circle, 0), jnp.where(last, pick(p.circle, num - 1),
                                                             circle))
    bad = ~p.valid[..., None, None]
    return Config(jnp.where(bad, -1, circle), jnp.where(bad, jnp.nan, angle))


@functools.partial(jax.jit, static_argnames="num_samples")
def sample_k(p: KPlan, num_samples: int = 129) -> Config:
    """Sample each path at t = j/(num_samples − 1) by travelled length.

    Args:
        p: a :class:`KPlan`.
        num_samples: K ≥ 2 (static).

    Returns:
        Config ``(*batch, K, k)``; invalid plans give NaN angles and circle −1.

    Raises:
        ValueError: if ``num_samples < 2``.
    """
    t = jnp.broadcast_to(times(num_samples, p.start.dtype), (*p.shape, num_samples))
    return _evaluate(p, t)


@jax.jit
def _path_at_jit(p: KPlan, t) -> Config:
    t = jnp.broadcast_to(t, p.shape)
    c = _evaluate(p, t[..., None])
    bad = ~((t >= 0) & (t <= 1))[..., None]                          # NaN fails both
    return Config(jnp.where(bad, -1, c.circle[..., 0, :]),
                  jnp.where(bad, jnp.nan, c.angle[..., 0, :]))


def path_at_k(p: KPlan, t: Float[Array, "*batch"] | float) -> Config:
    """The k-robot path's position at the fraction ``t`` ∈ [0, 1] of its travelled length.

    The positions of :func:`sample_k` at its sample times, for any t; exact P_i at t = 0 and
    P_f at t = 1. Differentiable in ``t`` and in the plan's angles.

    Args:
        p: a :class:`KPlan` of batch shape ``(*batch,)``.
        t: parameters, broadcast against ``(*batch,)``; Python numbers or a float array.

    Returns:
        Config ``(*batch, k)``; NaN angles and circle −1 where ``t`` is NaN or outside
        [0, 1], or the plan is invalid.

    Raises:
        TypeError: ``p`` is not a KPlan, or ``t`` is not a float.
    """
    if not isinstance(p, KPlan):
        raise TypeError(f"p must be a wedgejax.krobots.KPlan, got {type(p).__name__}")
    return _path_at_jit(p, as_float(t, "t", p.start.dtype))


def _plan_paths_impl(start, goal, num_samples, n_circles, throw=False):
    p = _plan_impl(start, goal, n_circles)
    if throw:
        error_if(p.status, "plan_paths")
    return sample_k(p, num_samples=num_samples), p.status


_plan_paths_jit = jax.jit(_plan_paths_impl,
                          static_argnames=("num_samples", "n_circles", "throw"))


def plan_paths_k(start: Config, goal: Config, num_samples: int = 129, n_circles: int = 3, *,
                 check: bool = True, throw: bool = False) -> Config:
    """The planned k-robot paths sampled at K = ``num_samples`` points by travelled length.

    Args:
        start, goal: Configs ``(*batch, k)``.
        num_samples: K ≥ 2 (static).
        n_circles: n (static).
        check: as :func:`plan_k`.
        throw: as :func:`plan_k`.

    Returns:
        Config ``(*batch, K, k)`` (NaN angles and circle −1 for invalid pairs).

    Raises:
        ValueError, TypeError: as :func:`plan_k`, and for ``num_samples < 2``.
    """
    check_num_samples(num_samples)
    start, goal, n = _prepare(start, goal, n_circles, check)
    eager = is_concrete(start, goal)
    paths, code = _plan_paths_jit(start, goal, num_samples=int(num_samples), n_circles=n,
                                  throw=throw and not eager)
    if check and eager and (np.asarray(code) == CYCLIC_ORDER).any():
        _raise_components(_plan_jit(start, goal, n_circles=n), start, goal)
    if throw and eager:
        raise_on_failure(code, "plan_paths")
    return paths


def domain_k(start: Config, goal: Config, n_circles: int = 3, *, check: bool = True
             ) -> Int[Array, "*batch"]:
    """The domain of each pair: 0 = U', 1 = V', 2 = W' (−1 invalid, inside jit).

    Args, Raises: as :func:`plan_k`.

    Returns:
        int32 ``(*batch,)``: how many of r(P_i), r(P_f) are vertices of G.
    """
    return plan_k(start, goal, n_circles, check=check).domain


@functools.partial(jax.jit, static_argnames="n_circles")
def _vertex_jit(cfg: Config, n_circles: int) -> Bool[Array, "*batch"]:
    _, s = locate(cfg, n_circles)
    return ((s == 0) | (s == 1)) & (status_k(cfg, n_circles) == Status.OK)


def is_vertex_k(cfg: Config, n_circles: int = 3, *, check: bool = True) -> Bool[Array, "*batch"]:
    """True where r(P) is a vertex of G (the k-robot node points: domains count them).

    Args:
        cfg: Config ``(*batch, k)``.
        n_circles: n (static).
        check: validate concrete input eagerly.

    Returns:
        bool ``(*batch,)``; False for an invalid configuration (under ``jit``).

    Raises:
        TypeError: ``cfg`` is not a Config.
        ValueError: (eagerly, with ``check``) an invalid configuration; a bad ``n_circles``.
    """
    cfg, _, n = _prepare(cfg, cfg, n_circles, check)
    return _vertex_jit(cfg, n_circles=n)
