"""The planner (SPEC s.4, paper s.6): retract, move to a node, follow a route, reverse.

A plan is a fixed-size list of ``S = 4 + L`` segments (``L`` = the longest route of the policy;
15 segments for the paper's zigzag with n = 3):

====  =====================================================  =====================
step  segment                                                  ``Plan.step``
====  =====================================================  =====================
0     preliminary: P_i → r(P_i) along H                        ``PRELIMINARY`` (0)
1     first: r(P_i) → CN_i                                      ``FIRST`` (1)
2…    main: CN_i → CN_f along the route, padded with stays      ``MAIN`` (2)
S-2   third: CN_f → r(P_f), the first step of P_f reversed      ``THIRD`` (3)
S-1   final: r(P_f) → P_f, the preliminary step reversed        ``FINAL`` (4)
====  =====================================================  =====================

Within a segment each robot moves linearly in θ on one circle without crossing v, so the
separation along it is checked analytically; a robot changes circle only at v (between
segments). The path is parametrized by travelled length (|Δθ_A| + |Δθ_B| summed over segments).

For one circle (n = 1, X ≃ S¹, TC = 2) the main step is the paper-free two-rule planner on the
connecting circle D(1): the shorter way round when r(P_i), r(P_f) are not antipodal on D(1)
(domain 0), half a turn counterclockwise when they are (domain 1); it is split at v so no
segment crosses the vertex.
"""

from __future__ import annotations

import dataclasses
import functools

import jax
import jax.numpy as jnp
import numpy as np

from ._network import CROSS, DIAGONAL, NODE, ROUTES, classify, network, routes
from ._retract import retract, same_circle
from ._space import Config, Status, status, validate
from ._types import Array, Bool, Float, Int

__all__ = [
    "Plan", "plan", "sample", "path_at", "plan_paths", "domain", "is_node_point",
    "PRELIMINARY", "FIRST", "MAIN", "THIRD", "FINAL", "STEP_NAMES", "default_route",
    "NODE", "CROSS", "DIAGONAL",
]

PRELIMINARY, FIRST, MAIN, THIRD, FINAL = range(5)
STEP_NAMES = ("preliminary", "first", "main", "third", "final")


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Plan:
    """A batch of planned paths as fixed-size segment lists (a pytree).

    Attributes:
        circle: int32 ``(*batch, S, 2)`` circles of A and B on each segment.
        start: float ``(*batch, S, 2)`` angles at the start of each segment.
        end: float ``(*batch, S, 2)`` angles at the end (θ = 1 means v reached from above).
        step: int32 ``(*batch, S)`` which step of the algorithm each segment belongs to.
        states: int32 ``(*batch, 2)`` state of r(P_i), r(P_f): NODE 0, CROSS 1, DIAGONAL 2.
        nodes: int32 ``(*batch, 2)`` chain nodes CN_i, CN_f (indices into ``network(n)``;
            −1 for n = 1, which routes on D(1) instead).
        status: int32 ``(*batch,)`` :class:`Status` code, 0 for a valid pair. For an invalid
            pair the segments are NaN and :func:`sample` returns NaN angles and circle −1.
        n_circles: static number of circles.
    """

    circle: Int[Array, "*batch S 2"]
    start: Float[Array, "*batch S 2"]
    end: Float[Array, "*batch S 2"]
    step: Int[Array, "*batch S"]
    states: Int[Array, "*batch 2"]
    nodes: Int[Array, "*batch 2"]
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
        """Travelled length |Δθ_A| + |Δθ_B| of each segment."""
        return jnp.sum(jnp.abs(self.end - self.start), axis=-1)

    @property
    def length(self) -> Float[Array, "*batch"]:
        """Total travelled length of the path."""
        return jnp.sum(self.segment_length, axis=-1)

    @property
    def start_config(self) -> Config:
        return Config(self.circle[..., 0, :], self.start[..., 0, :])

    @property
    def goal_config(self) -> Config:
        return Config(self.circle[..., -1, :], jnp.mod(self.end[..., -1, :], 1.0))

    def __getitem__(self, index) -> Plan:
        index = index if isinstance(index, tuple) else (index,)
        return jax.tree_util.tree_map(lambda x: x[(*index, Ellipsis)] if x.ndim else x, self)


def default_route(n_circles: int) -> str:
    """The paper's zigzag for n = 3, the shortest routes otherwise."""
    return "zigzag" if n_circles == 3 else "shortest"


def _check_static(n_circles: int, route: str | None) -> str:
    if not isinstance(n_circles, int | np.integer) or isinstance(n_circles, bool) \
            or n_circles < 1:
        raise ValueError(f"n_circles must be an integer >= 1, got {n_circles!r}")
    route = default_route(int(n_circles)) if route is None else route
    if route not in ROUTES:
        raise ValueError(f"route must be one of {ROUTES}, got {route!r}")
    return route


def _as_config(cfg, name: str) -> Config:
    if not isinstance(cfg, Config):
        raise TypeError(f"{name} must be a wedgejax.Config, got {type(cfg).__name__}")
    angle = jnp.asarray(cfg.angle)
    if not jnp.issubdtype(angle.dtype, jnp.floating):
        angle = angle.astype(jnp.result_type(float))
    return Config(jnp.asarray(cfg.circle, jnp.int32), angle)


def _is_concrete(*trees) -> bool:
    return not any(isinstance(x, jax.core.Tracer) for x in jax.tree_util.tree_leaves(trees))


def _prepare(start, goal, n_circles, route, check):
    """Shared front of the public entry points: static checks, eager validation, broadcast."""
    route = _check_static(n_circles, route)
    start, goal = _as_config(start, "start"), _as_config(goal, "goal")
    if check and _is_concrete(start, goal):
        validate(start, n_circles, "start")
        validate(goal, n_circles, "goal")
    batch = jnp.broadcast_shapes(start.shape, goal.shape)
    dtype = jnp.result_type(start.angle.dtype, goal.angle.dtype)

    def bcast(c: Config) -> Config:
        return Config(jnp.broadcast_to(c.circle, (*batch, 2)),
                      jnp.broadcast_to(c.angle.astype(dtype), (*batch, 2)))

    return bcast(start), bcast(goal), int(n_circles), route


# -- building the segment list -------------------------------------------------------------------

def _sanitize(cfg: Config, code, n_circles: int) -> Config:
    """Replace invalid configurations by a fixed valid one (double-where: finite gradients)."""
    ok = (code == Status.OK)[..., None]
    safe_circle = jnp.array([0, min(1, n_circles - 1)], jnp.int32)
    safe_angle = jnp.array([0.25, 0.75], cfg.angle.dtype)
    return Config(jnp.where(ok, cfg.circle, safe_circle), jnp.where(ok, cfg.angle, safe_angle))


def _d1_arcs(phi_i, phi_f):
    """n = 1: the move on D(1) from θ_A = φ_i to φ_f, as two pieces that do not cross v.

    Returns ``(domain, [(start_A, end_A), (start_A, end_A)])``; robot B is at θ_A ± ½.
    """
    d = jnp.mod(phi_f - phi_i, 1.0)
    antipodal = d == 0.5
    delta = jnp.where(antipodal | (d < 0.5), d, d - 1.0)
    # The first multiple of ½ strictly beyond φ_i in the direction of motion (a node of D(1)).
    up = jnp.floor(2 * phi_i) / 2 + 0.5
    down = jnp.ceil(2 * phi_i) / 2 - 0.5
    cut = jnp.where(delta > 0, jnp.minimum(up, phi_i + delta), jnp.maximum(down, phi_i + delta))
    return antipodal.astype(jnp.int32), ((phi_i, cut), (cut, phi_i + delta))


def _normalize(start, end):
    """Write a robot's move inside [0, 1] by a whole number of turns (it does not cross v)."""
    base = jnp.floor(jnp.minimum(start, end))
    return start - base, end - base


def _plan_impl(start: Config, goal: Config, n_circles: int, route: str) -> Plan:
    code = jnp.maximum(status(start, n_circles), status(goal, n_circles))
    start, goal = _sanitize(start, code, n_circles), _sanitize(goal, code, n_circles)
    r_i, r_f = retract(start), retract(goal)
    same_i, same_f = same_circle(start), same_circle(goal)
    state_i, node_i, first_i = classify(r_i, same_i, n_circles)
    state_f, node_f, first_f = classify(r_f, same_f, n_circles)
    dtype = start.angle.dtype
    batch = start.shape

    def seg(circle, a, b):
        return circle, a.astype(dtype), b.astype(dtype)

    head = [seg(start.circle, start.angle, r_i.angle), seg(start.circle, r_i.angle, first_i)]
    tail = [seg(goal.circle, first_f, r_f.angle), seg(goal.circle, r_f.angle, goal.angle)]
    if n_circles == 1:
        # Route on D(1) between the first-step ends (here r(P) itself: the first step is a stay).
        head[1] = seg(start.circle, r_i.angle, r_i.angle)
        tail[0] = seg(goal.circle, r_f.angle, r_f.angle)
        _, pieces = _d1_arcs(r_i.angle[..., 0], r_f.angle[..., 0])
        main = []
        for a0, a1 in pieces:
            (a0, a1), (b0, b1) = _normalize(a0, a1), _normalize(a0 + 0.5, a1 + 0.5)
            main.append(seg(start.circle, jnp.stack([a0, b0], -1), jnp.stack([a1, b1], -1)))
        nodes = jnp.full((*batch, 2), -1, jnp.int32)
    else:
        table = routes(n_circles, route)
        moves = network(n_circles).move_table()
        ids = jnp.asarray(table.moves)[node_i, node_f]                      # (*batch, L)
        m_circle = jnp.asarray(moves["circle"])[ids]
        m_start = jnp.asarray(moves["start"], dtype)[ids]
        m_end = jnp.asarray(moves["end"], dtype)[ids]
        main = [(m_circle[..., k, :], m_start[..., k, :], m_end[..., k, :])
                for k in range(table.max_moves)]
        nodes = jnp.stack([node_i, node_f], -1)
    segments = [*head, *main, *tail]
    circle = jnp.stack([s[0] for s in segments], -2).astype(jnp.int32)
    seg_start = jnp.stack([s[1] for s in segments], -2)
    seg_end = jnp.stack([s[2] for s in segments], -2)
    steps = np.array([PRELIMINARY, FIRST, *([MAIN] * len(main)), THIRD, FINAL], np.int32)
    bad = (code != Status.OK)[..., None, None]
    nan = jnp.asarray(jnp.nan, dtype)
    return Plan(
        circle=circle,
        start=jnp.where(bad, nan, seg_start),
        end=jnp.where(bad, nan, seg_end),
        step=jnp.broadcast_to(jnp.asarray(steps), (*batch, len(segments))),
        states=jnp.stack([state_i, state_f], -1),
        nodes=nodes,
        status=code,
        n_circles=n_circles,
    )


_plan_jit = jax.jit(_plan_impl, static_argnames=("n_circles", "route"))


def plan(start: Config, goal: Config, n_circles: int = 3, route: str | None = None, *,
         check: bool = True) -> Plan:
    """Plan collision-free paths from ``start`` to ``goal`` (batched, jit-compiled).

    Args:
        start, goal: configurations P_i, P_f; batch shapes broadcast together.
        n_circles: number of circles of the wedge (static).
        route: route policy between nodes, ``"zigzag"`` or ``"shortest"`` (static); default
            :func:`default_route`.
        check: validate concrete inputs eagerly and raise ``ValueError`` naming the offending
            batch index. Under ``jit``/``vmap`` inputs are traced and invalid pairs instead give
            a plan with ``status != 0`` (see :class:`Plan`).
    """
    start, goal, n_circles, route = _prepare(start, goal, n_circles, route, check)
    return _plan_jit(start, goal, n_circles=n_circles, route=route)


# -- sampling by travelled length ----------------------------------------------------------------

def _evaluate(p: Plan, t: Float[Array, "*batch K"]) -> Config:
    """Positions at fractions ``t`` of the travelled length; t = 0, 1 give P_i, P_f exactly."""
    lengths = p.segment_length                                       # (*b, S)
    cum_end = jnp.cumsum(lengths, axis=-1)
    total = cum_end[..., -1:]
    s = t * total                                                    # (*b, K)
    # Segment index: how many segments (but the last) end at or before s. Zero-length
    # segments are skipped, so each sample lies on a segment of positive length.
    idx = jnp.sum(cum_end[..., None, :-1] <= s[..., :, None], axis=-1)

    def take2(x):                                                    # (*b, S, 2) → (*b, K, 2)
        return jnp.take_along_axis(x, idx[..., None], axis=-2)

    seg_len = jnp.take_along_axis(lengths, idx, axis=-1)
    seg_begin = jnp.take_along_axis(cum_end - lengths, idx, axis=-1)
    positive = seg_len > 0
    frac = jnp.where(positive, (s - seg_begin) / jnp.where(positive, seg_len, 1.0), 0.0)
    frac = jnp.clip(frac, 0.0, 1.0)[..., None]
    a0, a1 = take2(p.start), take2(p.end)
    angle = jnp.mod(a0 + frac * (a1 - a0), 1.0)
    circle = take2(p.circle)
    first = (t == 0)[..., None]
    last = (t == 1)[..., None]
    angle = jnp.where(first, p.start[..., None, 0, :], angle)
    angle = jnp.where(last, jnp.mod(p.end[..., None, -1, :], 1.0), angle)
    circle = jnp.where(first, p.circle[..., None, 0, :], circle)
    circle = jnp.where(last, p.circle[..., None, -1, :], circle)
    bad = ~p.valid[..., None, None]
    return Config(jnp.where(bad, -1, circle), jnp.where(bad, jnp.nan, angle))


@functools.partial(jax.jit, static_argnames=("num_samples",))
def sample(p: Plan, num_samples: int = 129) -> Config:
    """Sample each path at t = k/(num_samples − 1), t ∈ [0, 1] by travelled length.

    Returns a :class:`Config` of shape ``(*batch, num_samples, 2)``; invalid plans give NaN
    angles and circle −1. A path of length 0 is constant.
    """
    if num_samples < 2:
        raise ValueError(f"num_samples must be >= 2, got {num_samples}")
    t = jnp.linspace(0.0, 1.0, num_samples, dtype=p.start.dtype)
    return _evaluate(p, jnp.broadcast_to(t, (*p.shape, num_samples)))


@jax.jit
def path_at(p: Plan, t: Float[Array, "*batch"] | float) -> Config:
    """The path's position at parameter ``t`` ∈ [0, 1] (broadcast against the plan's batch).

    Differentiable in ``t`` and in the plan's angles.
    """
    t = jnp.broadcast_to(jnp.asarray(t, p.start.dtype), p.shape)
    c = _evaluate(p, t[..., None])
    return Config(c.circle[..., 0, :], c.angle[..., 0, :])


def plan_paths(start: Config, goal: Config, num_samples: int = 129, n_circles: int = 3,
               route: str | None = None, *, check: bool = True) -> Config:
    """The planned paths sampled at t = k/(num_samples − 1): Config ``(*batch, num_samples, 2)``.

    Same arguments and failure behaviour as :func:`plan` and :func:`sample`.
    """
    start, goal, n_circles, route = _prepare(start, goal, n_circles, route, check)
    return _plan_paths_jit(start, goal, num_samples=num_samples, n_circles=n_circles,
                           route=route)


@functools.partial(jax.jit, static_argnames=("num_samples", "n_circles", "route"))
def _plan_paths_jit(start, goal, num_samples, n_circles, route):
    return sample(_plan_impl(start, goal, n_circles, route), num_samples)


# -- domains of continuity (SPEC s.5) ------------------------------------------------------------

def _node_point(cfg: Config, n_circles: int):
    state, _, _ = classify(retract(cfg), same_circle(cfg), n_circles)
    return state == NODE


def is_node_point(cfg: Config, n_circles: int = 3) -> Bool[Array, "*batch"]:
    """True where r(P) is a node: one robot at v, or different circles with α = β > 0."""
    return jax.jit(_node_point, static_argnames="n_circles")(cfg, n_circles=n_circles)


@functools.partial(jax.jit, static_argnames=("n_circles",))
def _domain_jit(start: Config, goal: Config, n_circles: int):
    if n_circles == 1:
        d, _ = _d1_arcs(retract(start).angle[..., 0], retract(goal).angle[..., 0])
    else:
        d = (_node_point(start, n_circles).astype(jnp.int32)
             + _node_point(goal, n_circles).astype(jnp.int32))
    code = jnp.maximum(status(start, n_circles), status(goal, n_circles))
    return jnp.where(code == Status.OK, d, -1)


def domain(start: Config, goal: Config, n_circles: int = 3, *, check: bool = True
           ) -> Int[Array, "*batch"]:
    """The domain of continuity of each pair: 0 = U', 1 = V', 2 = W' (paper s.6; n ≥ 2).

    U' = neither P_i nor P_f is a node point, V' = exactly one is, W' = both are. For n = 1 the
    two domains are 0 = r(P_i), r(P_f) not antipodal on D(1), 1 = antipodal. Invalid pairs give
    −1 inside ``jit``; eager calls raise ``ValueError``.
    """
    start, goal, n_circles, _ = _prepare(start, goal, n_circles, None, check)
    return _domain_jit(start, goal, n_circles=n_circles)
