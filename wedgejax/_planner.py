"""The planner (paper s.6): retract, move to a node, follow a route, reverse.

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

Every entry point takes k robots, read from the last axis of its Configs (a static shape):
k = 2 is the paper's planner below; any other k is the k-robot planner of
:mod:`wedgejax.krobots` (a :class:`~wedgejax.krobots.KPlan`), which has no ``route`` option.

For one circle (n = 1, X ≃ S¹, TC = 2) the main step is the paper-free two-rule planner on the
connecting circle D(1): the shorter way round when r(P_i), r(P_f) are not antipodal on D(1)
(domain 0, open), counterclockwise by half a turn when they are (domain 1, closed; antipodal up
to ``ANTIPODAL_TOL``); it is split at v and at the pole so no segment crosses the vertex
(S = 7 segments for n = 1).
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
import typing
from collections.abc import Iterator

import jax
import jax.numpy as jnp
import numpy as np

from ._jit import is_concrete, jit
from ._network import CROSS, DIAGONAL, NODE, ROUTES, classify, network, route_moves
from ._retract import retract_unchecked as retract
from ._retract import same_circle
from ._space import (
    Config,
    _as_array,
    as_config,
    as_float,
    common_float,
    count_robots,
    safe_divide,
    status,
    validate,
)
from ._status import Status, error_if, raise_on_failure
from ._steps import FINAL, FIRST, MAIN, PRELIMINARY, STEP_NAMES, THIRD, check_num_samples, times
from ._types import Array, Bool, Float, Int, no_type_check
from .krobots._planner import (
    KPlan,
    domain_k,
    is_vertex_k,
    path_at_k,
    plan_k,
    plan_paths_k,
    sample_k,
)
from .krobots._planner import _prepare as _prepare_k

__all__ = [
    "Plan", "plan", "sample", "path_at", "plan_paths", "plan_paths_chunked", "default_chunk",
    "domain", "is_node_point",
    "PRELIMINARY", "FIRST", "MAIN", "THIRD", "FINAL", "STEP_NAMES", "default_route",
    "NODE", "CROSS", "DIAGONAL",
]

# Not checked by jaxtyping's import hook: JAX rebuilds this pytree through __init__ with
# non-array leaves (vmap axes, tree_map results).
@typing.no_type_check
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
    """The paper's zigzag for n = 3, the shortest routes otherwise.

    Args:
        n_circles: number of circles.

    Returns:
        ``"zigzag"`` or ``"shortest"``.
    """
    return "zigzag" if n_circles == 3 else "shortest"


def _check_static(n_circles: int, route: str | None) -> str:
    if not isinstance(n_circles, int | np.integer) or isinstance(n_circles, bool) \
            or n_circles < 1:
        raise ValueError(f"n_circles must be an integer >= 1, got {n_circles!r}")
    route = default_route(int(n_circles)) if route is None else route
    if route not in ROUTES:
        raise ValueError(f"route must be one of {ROUTES}, got {route!r}")
    return route


def _two_robots(route: str | None, **configs) -> bool:
    """Whether the Configs hold the paper's two robots (else k robots, which take no route)."""
    k = count_robots(**configs)
    if k != 2 and route is not None:
        raise ValueError(f"route={route!r} applies to two robots only (the routes of the "
                         f"paper's network N); {k} robots follow the fixed routes of the graph "
                         f"G of wedgejax.krobots: leave route out")
    return k == 2


def _k_configs(**configs) -> list[Config]:
    """k-robot Config arguments through the one check (:func:`~wedgejax._space.as_config`).

    Concrete ones keep their circles as given, so that validation quotes them as given (2³²,
    not the 2³¹ − 1 it is clipped to); traced ones are converted (a wrong dtype marked).
    """
    out = []
    for name, cfg in configs.items():
        checked = as_config(cfg, name, robots=None)
        out.append(Config(_as_array(cfg.circle), checked.angle) if is_concrete(cfg) else checked)
    return out


def _prepare(start, goal, n_circles, route, check):
    """Shared front of the two-robot entry points: static checks, eager validation,
    broadcast."""
    route = _check_static(n_circles, route)
    if check and is_concrete(start, goal):
        start, goal = validate(start, n_circles, "start", 2), validate(goal, n_circles, "goal", 2)
    else:
        start, goal = as_config(start, "start"), as_config(goal, "goal")
    batch = jnp.broadcast_shapes(start.shape, goal.shape)
    dtype = common_float(start.angle.dtype, goal.angle.dtype)

    def bcast(c: Config) -> Config:
        return Config(jnp.broadcast_to(c.circle, (*batch, 2)),
                      jnp.broadcast_to(c.angle.astype(dtype), (*batch, 2)))

    return bcast(start), bcast(goal), int(n_circles), route


def _eager_throw(start: Config, goal: Config, n_circles: int, what: str) -> bool:
    """``throw`` for the kernel: on concrete input raise here (a plain ValueError) and compile
    no callback; under a trace let the kernel raise at run time."""
    if not is_concrete(start, goal):
        return True
    code = np.maximum(np.asarray(status(start, n_circles)), np.asarray(status(goal, n_circles)))
    raise_on_failure(code, what)
    return False


# -- building the segment list -------------------------------------------------------------------

def _sanitize(cfg: Config, code, n_circles: int) -> Config:
    """Replace invalid configurations by a fixed valid one (double-where: finite gradients)."""
    ok = (code == Status.OK)[..., None]
    safe_circle = jnp.array([0, min(1, n_circles - 1)], jnp.int32)
    safe_angle = jnp.array([0.25, 0.75], cfg.angle.dtype)
    return Config(jnp.where(ok, cfg.circle, safe_circle), jnp.where(ok, cfg.angle, safe_angle))


ANTIPODAL_TOL = 1e-6
"""n = 1: r(P_i), r(P_f) count as antipodal on D(1) when their θ_A differ by ½ within this
tolerance (so decimal inputs such as 0.1 and 0.6 are antipodal in float32 too)."""


def _d1_arcs(phi_i, phi_f):
    """n = 1: the move on D(1) from θ_A = φ_i to φ_f, as three pieces that do not cross v.

    Domain 1 (antipodal, |d − ½| ≤ ANTIPODAL_TOL with d = φ_f − φ_i mod 1): counterclockwise
    by d ≈ ½. Domain 0: the shorter way round. A move of up to ½ + ANTIPODAL_TOL can pass two
    multiples of ½ (starting just below one), so it is cut at both; the last piece is usually
    empty. Returns ``(domain, [(start_A, end_A)] * 3)``; robot B is at θ_A + ½.
    """
    d = jnp.mod(phi_f - phi_i, 1.0)
    antipodal = jnp.abs(d - 0.5) <= ANTIPODAL_TOL
    delta = jnp.where(antipodal | (d < 0.5), d, d - 1.0)
    goal = phi_i + delta
    # The first two multiples of ½ strictly beyond φ_i in the direction of motion (nodes of D(1)).
    up = jnp.floor(2 * phi_i) / 2 + 0.5
    down = jnp.ceil(2 * phi_i) / 2 - 0.5
    forward = delta > 0
    cut1 = jnp.where(forward, jnp.minimum(up, goal), jnp.maximum(down, goal))
    cut2 = jnp.where(forward, jnp.minimum(up + 0.5, goal), jnp.maximum(down - 0.5, goal))
    return antipodal.astype(jnp.int32), ((phi_i, cut1), (cut1, cut2), (cut2, goal))


def _normalize(start, end):
    """Write a robot's move inside [0, 1] by a whole number of turns (it does not cross v)."""
    base = jnp.floor(jnp.minimum(start, end))
    return start - base, end - base


@functools.cache
def _move_codes(n_circles: int) -> tuple[np.ndarray, int]:
    """Every move of the network packed into one int32, indexed by move id.

    A move's angles are 0, ½ or 1 (nodes and semicircle ends), stored as 2θ in two bits each
    (start_A, start_B, end_A, end_B), followed by the circles of A and B in ``width`` bits each.
    A gather of the route's move ids (:func:`route_moves`) then gives the whole main step.
    """
    moves = network(n_circles).move_table()
    width = max(1, (n_circles - 1).bit_length())
    if 8 + 2 * width > 31:
        raise ValueError(f"n_circles = {n_circles} is too large for the packed move codes")
    twice = np.concatenate([moves["start"], moves["end"]], -1) * 2
    if not np.array_equal(twice, np.round(twice)) or twice.min() < 0 or twice.max() > 2:
        raise AssertionError("move angles must be 0, 1/2 or 1")
    fields = [*twice.astype(np.int64).T, *moves["circle"].astype(np.int64).T]
    shifts = [0, 2, 4, 6, 8, 8 + width]
    code = np.zeros(len(twice), np.int64)
    for f, s in zip(fields, shifts, strict=True):
        code += f << s
    return code.astype(np.int32), width


def _decode_move(code: Int[Array, "*batch"], width: int, dtype) -> Segment:
    """(circle, start, end) of a move packed by :func:`_move_codes`."""
    def field(shift, bits):
        return (code >> shift) & ((1 << bits) - 1)

    def angles(shift):
        return jnp.stack([field(shift, 2), field(shift + 2, 2)], -1).astype(dtype) * 0.5

    circle = jnp.stack([field(8, width), field(8 + width, width)], -1)
    return circle, angles(0), angles(4)


Segment = tuple[Int[Array, "*batch 2"], Float[Array, "*batch 2"], Float[Array, "*batch 2"]]


def _segments(start: Config, goal: Config, n_circles: int, route: str):
    """The S segments (circle, start angles, end angles) of each plan, each ``(*batch, 2)``.

    Returns ``(segments, states, nodes, code)``; invalid pairs are planned from a fixed valid
    stand-in (:func:`_sanitize`) and flagged by ``code`` only.
    """
    code = jnp.maximum(status(start, n_circles), status(goal, n_circles))
    start, goal = _sanitize(start, code, n_circles), _sanitize(goal, code, n_circles)
    r_i, r_f = retract(start), retract(goal)
    same_i, same_f = same_circle(start), same_circle(goal)
    state_i, node_i, first_i = classify(r_i, same_i, n_circles)
    state_f, node_f, first_f = classify(r_f, same_f, n_circles)
    dtype = start.angle.dtype

    def seg(circle, a, b) -> Segment:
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
        nodes = jnp.full((*start.shape, 2), -1, jnp.int32)
    else:
        codes, width = _move_codes(n_circles)
        moves = jnp.asarray(codes)[route_moves(node_i, node_f, n_circles, route)]  # (*b, L)
        main = [_decode_move(moves[..., k], width, dtype) for k in range(moves.shape[-1])]
        nodes = jnp.stack([node_i, node_f], -1)
    states = jnp.stack([state_i, state_f], -1)
    return [*head, *main, *tail], states, nodes, code


def _plan_impl(start: Config, goal: Config, n_circles: int, route: str,
               throw: bool = False) -> Plan:
    segments, states, nodes, code = _segments(start, goal, n_circles, route)
    if throw:
        error_if(code, "plan")
    circle, seg_start, seg_end = (jnp.stack(x, -2) for x in zip(*segments, strict=True))
    steps = np.array([PRELIMINARY, FIRST, *([MAIN] * (len(segments) - 4)), THIRD, FINAL],
                     np.int32)
    bad = (code != Status.OK)[..., None, None]
    nan = jnp.asarray(jnp.nan, seg_start.dtype)
    return Plan(
        circle=circle.astype(jnp.int32),
        start=jnp.where(bad, nan, seg_start),
        end=jnp.where(bad, nan, seg_end),
        step=jnp.broadcast_to(jnp.asarray(steps), (*code.shape, len(segments))),
        states=states,
        nodes=nodes,
        status=code,
        n_circles=n_circles,
    )


_plan_jit = jit(_plan_impl, static_argnames=("n_circles", "route", "throw"))


def plan(start: Config, goal: Config, n_circles: int = 3, route: str | None = None, *,
         check: bool = True, throw: bool = False) -> Plan | KPlan:
    """Plan collision-free paths of k robots from ``start`` to ``goal`` (batched, jit-compiled).

    Angles are fractions of a turn (θ ∈ [0, 1), θ = 0 the vertex, θ = ½ the pole); circles are
    0-based indices. The path retracts P_i onto the network, moves to a node, follows the
    route to the node of P_f and reverses P_f's first two steps. For k ≠ 2 robots this is
    :func:`~wedgejax.krobots.plan_k` (the graph G instead of N).

    Args:
        start: configurations P_i ``(*batch_i, k)``; k (static) from the last axis, k ≥ 1.
        goal: configurations P_f ``(*batch_f, k)``; the batch shapes broadcast together.
        n_circles: number of circles of the wedge (static), ≥ 1.
        route: route policy between nodes, ``"zigzag"`` or ``"shortest"`` (static); default
            :func:`default_route`. Two robots only.
        check: validate concrete inputs eagerly. Under ``jit``/``vmap`` inputs are traced and
            an invalid pair instead gives a plan with ``status != 0`` and NaN angles.
        throw: also raise at run time, inside ``jit`` too, when some pair is invalid
            (:func:`~wedgejax._status.error_if`; under ``jit`` JAX reports it as its runtime
            error carrying the message).

    Returns:
        For k = 2 a :class:`Plan` of batch shape ``broadcast(batch_i, batch_f)`` with ``S``
        segments (``S = 15`` for the zigzag with n = 3), otherwise a
        :class:`~wedgejax.krobots.KPlan`; ``plan.status`` holds a :class:`Status` code per
        pair.

    Raises:
        TypeError: an argument that is not a Config, or a wrong dtype (circles must be
            integers, angles floats).
        ValueError: (eagerly, with ``check``) an invalid configuration, naming its batch
            index; a bad ``n_circles`` or ``route``; a ``route`` for k ≠ 2; start and goal
            with different k; shapes that do not broadcast.
    """
    if not _two_robots(route, start=start, goal=goal):
        start, goal = _k_configs(start=start, goal=goal)
        return plan_k(start, goal, n_circles, check=check, throw=throw)
    start, goal, n_circles, route = _prepare(start, goal, n_circles, route, check)
    throw = _eager_throw(start, goal, n_circles, "plan") if throw else False
    return _plan_jit(start, goal, n_circles=n_circles, route=route, throw=throw)


# -- sampling by travelled length ----------------------------------------------------------------

def _evaluate_segments(segments: list[Segment], valid: Bool[Array, "*batch"],
                       t: Float[Array, "*#batch K"]) -> Config:
    """Positions at fractions ``t`` of the travelled length; t = 0, 1 give P_i, P_f exactly.

    The sample at arc length s = t·L lies on segment ``j`` = the number of segments (but the
    last) that end at or before s, so zero-length segments are skipped, at the fraction
    (s − begin_j) / length_j of it. ``j`` is never formed: one select per segment boundary
    picks that segment's data, elementwise in (pair, sample), so XLA fuses the whole chain into
    one vectorized loop per output (a gather per sample does not vectorize on CPU). Each
    segment's length enters as its reciprocal (0 for a segment of length 0), which keeps
    divisions out of the per-sample loop, and both robots' circles travel packed in one int32
    (A in the low, B in the high 16 bits), so the circle output needs one select chain, not two.
    """
    def scalar(x):                                                   # (*b,) → (*b, 1, 1)
        return x[..., None, None]

    def pair(x):                                                     # (*b, 2) → (*b, 1, 2)
        return x[..., None, :]

    def packed(circle):                                              # (*b, 2) → (*b, 1, 1)
        return scalar(circle[..., 0] | (circle[..., 1] << 16))

    lengths = [jnp.abs(e[..., 0] - a[..., 0]) + jnp.abs(e[..., 1] - a[..., 1])
               for _, a, e in segments]
    cum_end = list(itertools.accumulate(lengths))
    s = (t * cum_end[-1][..., None])[..., None]                      # (*b, K, 1)
    circles, a0, a1 = packed(segments[0][0]), pair(segments[0][1]), pair(segments[0][2])
    inv_len, begin = scalar(safe_divide(1.0, lengths[0])), scalar(cum_end[0] - lengths[0])
    for k in range(1, len(segments)):
        on = scalar(cum_end[k - 1]) <= s                             # s is past segment k − 1
        c_k, a0_k, a1_k = segments[k]
        circles = jnp.where(on, packed(c_k), circles)
        a0, a1 = jnp.where(on, pair(a0_k), a0), jnp.where(on, pair(a1_k), a1)
        inv_len = jnp.where(on, scalar(safe_divide(1.0, lengths[k])), inv_len)
        begin = jnp.where(on, scalar(cum_end[k] - lengths[k]), begin)
    frac = jnp.clip(jnp.where(inv_len > 0, (s - begin) * inv_len, 0.0), 0.0, 1.0)
    angle = a0 + frac * (a1 - a0)
    angle = angle - jnp.floor(angle)                                 # mod 1 (angle ∈ [0, 1])
    c_first, a_first, _ = segments[0]
    c_last, _, a_last = segments[-1]
    first = (t == 0)[..., None]
    last = (t == 1)[..., None]
    angle = jnp.where(first, pair(a_first), angle)
    angle = jnp.where(last, pair(a_last - jnp.floor(a_last)), angle)
    circles = jnp.where(first, packed(c_first), circles)
    circles = jnp.where(last, packed(c_last), circles)
    circle = (circles >> jnp.array([0, 16], jnp.int32)) & 0xFFFF     # unpack (A, B)
    bad = ~scalar(valid)
    return Config(jnp.where(bad, -1, circle), jnp.where(bad, jnp.nan, angle))


def _evaluate(p: Plan, t: Float[Array, "*#batch K"]) -> Config:
    """:func:`_evaluate_segments` on the segments of a plan."""
    segments = [(p.circle[..., k, :], p.start[..., k, :], p.end[..., k, :])
                for k in range(p.circle.shape[-2])]
    return _evaluate_segments(segments, p.valid, t)


@jit(static_argnames=("num_samples",))
def _sample_jit(p: Plan, num_samples: int) -> Config:
    return _evaluate(p, times(num_samples, p.start.dtype))


def _check_plan(p, name: str = "p") -> None:
    if not isinstance(p, Plan | KPlan):
        raise TypeError(f"{name} must be a wedgejax.Plan or a wedgejax.krobots.KPlan (from "
                        f"wedgejax.plan), got {type(p).__name__}")


def sample(p: Plan | KPlan, num_samples: int = 129) -> Config:
    """Sample each path at t = j/(num_samples − 1), t ∈ [0, 1] by travelled length.

    Args:
        p: plans of batch shape ``(*batch,)`` (from :func:`plan`): a :class:`Plan` of two
            robots or a :class:`~wedgejax.krobots.KPlan` of k (:func:`~wedgejax.krobots.sample_k`).
        num_samples: samples per path K ≥ 2 (static).

    Returns:
        Config ``(*batch, K, k)``; a path of length 0 is constant. An invalid plan gives NaN
        angles and circle −1.

    Raises:
        TypeError: ``p`` is neither a Plan nor a KPlan.
        ValueError: ``num_samples < 2``.
    """
    _check_plan(p)
    check_num_samples(num_samples)
    if isinstance(p, KPlan):
        return sample_k(p, num_samples=int(num_samples))
    return _sample_jit(p, num_samples=int(num_samples))


@jit
def _path_at_jit(p: Plan, t) -> Config:
    t = jnp.broadcast_to(t, p.shape)
    c = _evaluate(p, t[..., None])
    bad = ~((t >= 0) & (t <= 1))[..., None]                          # NaN fails both
    return Config(jnp.where(bad, -1, c.circle[..., 0, :]), jnp.where(bad, jnp.nan,
                                                                     c.angle[..., 0, :]))


def path_at(p: Plan | KPlan, t: Float[Array, "*batch"] | float) -> Config:
    """The path's position at parameter ``t`` ∈ [0, 1] of travelled length.

    Differentiable in ``t`` and in the plan's angles. At the sample times it gives what
    :func:`sample` gives; t = 0 and t = 1 are P_i and P_f exactly.

    Args:
        p: plans of batch shape ``(*batch,)``: a :class:`Plan` or a
            :class:`~wedgejax.krobots.KPlan` (:func:`~wedgejax.krobots.path_at_k`).
        t: parameters, broadcast against ``(*batch,)``; Python numbers or a float array.

    Returns:
        Config ``(*batch, k)``. Where ``t`` is NaN or outside [0, 1] (under ``jit``, where
        nothing can raise) or the plan is invalid: NaN angles and circle −1.

    Raises:
        TypeError: ``p`` is neither a Plan nor a KPlan, or ``t`` is not a float.
        ValueError: (eagerly) ``t`` NaN or outside [0, 1], or not broadcastable.
    """
    _check_plan(p)
    t = as_float(t, "t", p.start.dtype)
    if is_concrete(t):
        values = np.asarray(t)
        bad = ~((values >= 0) & (values <= 1))
        if bad.any():
            first = values.reshape(-1)[np.flatnonzero(bad.reshape(-1))[0]]
            raise ValueError(f"t must be in [0, 1] (the fraction of the path's length), got "
                             f"{first:.6g}")
    return path_at_k(p, t) if isinstance(p, KPlan) else _path_at_jit(p, t)


def plan_paths(start: Config, goal: Config, num_samples: int = 129, n_circles: int = 3,
               route: str | None = None, *, check: bool = True, throw: bool = False
               ) -> Config:
    """The planned paths of k robots sampled at t = j/(num_samples − 1), in one kernel.

    Equal to ``sample(plan(start, goal, …), num_samples)``; for k ≠ 2 robots
    :func:`~wedgejax.krobots.plan_paths_k`.

    Args:
        start: configurations P_i ``(*batch_i, k)``; k (static) from the last axis.
        goal: configurations P_f ``(*batch_f, k)``, broadcast against ``start``.
        num_samples: samples per path K ≥ 2 (static).
        n_circles: number of circles (static).
        route: ``"zigzag"`` or ``"shortest"`` (static); default :func:`default_route`. Two
            robots only.
        check: validate concrete inputs eagerly (as :func:`plan`).
        throw: raise at run time, inside ``jit`` too, when some pair is invalid.

    Returns:
        Config ``(*batch, K, k)``; an invalid pair gives NaN angles and circle −1.

    Raises:
        TypeError: a wrong argument type or dtype.
        ValueError: an invalid configuration (eagerly, with ``check``), ``num_samples < 2``,
            a bad ``n_circles`` or ``route``, a ``route`` for k ≠ 2, start and goal with
            different k.
    """
    check_num_samples(num_samples)
    if not _two_robots(route, start=start, goal=goal):
        start, goal = _k_configs(start=start, goal=goal)
        return plan_paths_k(start, goal, int(num_samples), n_circles, check=check, throw=throw)
    start, goal, n_circles, route = _prepare(start, goal, n_circles, route, check)
    throw = _eager_throw(start, goal, n_circles, "plan_paths") if throw else False
    return _plan_paths_jit(start, goal, num_samples=int(num_samples), n_circles=n_circles,
                           route=route, throw=throw)


def _plan_paths_impl(start, goal, num_samples, n_circles, route, throw=False):
    t = times(num_samples, start.angle.dtype)
    segments, _, _, code = _segments(start, goal, n_circles, route)
    if throw:
        error_if(code, "plan_paths")
    return _evaluate_segments(segments, code == Status.OK, t)


_STATIC = ("num_samples", "n_circles", "route")
_plan_paths_jit = jit(_plan_paths_impl, static_argnames=(*_STATIC, "throw"))


@jit(static_argnames=_STATIC, donate_argnames="out", keep_unused=True)
def _plan_paths_into(start, goal, out, num_samples, n_circles, route):
    """:func:`_plan_paths_jit` writing into the donated buffers of ``out`` (same shapes)."""
    del out
    return _plan_paths_impl(start, goal, num_samples, n_circles, route)


def default_chunk(num_samples: int) -> int:
    """Pairs per chunk of :func:`plan_paths_chunked`: a power of two with at most 2²² samples
    (17 MB per float32 output array), between 1024 and 16384 pairs.

    Below glibc's 32 MB mmap threshold XLA's output and temporary buffers are reused from the
    heap; larger ones are mapped, and page-faulted in, afresh on every call.

    Args:
        num_samples: samples per path K.

    Returns:
        The chunk size in pairs.
    """
    return min(16384, 1 << max(10, (2**22 // max(int(num_samples), 1)).bit_length() - 1))


@no_type_check
def plan_paths_chunked(start: Config, goal: Config, num_samples: int = 129, n_circles: int = 3,
                       route: str | None = None, *, chunk: int | np.integer | None = None,
                       check: bool = True
                       ) -> Iterator[Config]:
    """:func:`plan_paths` over a large batch, one chunk at a time, in bounded memory.

    Yields NumPy-backed Configs ``(n, num_samples, k)`` for consecutive chunks of the flattened
    batch (``n = chunk``, default :func:`default_chunk`, but for the last one). Every chunk
    runs the same compiled kernel (the last one is padded), which writes into the donated
    output buffers of the chunk before the previous one: no fresh memory is paged in per chunk,
    and peak memory is two chunks whatever the batch size (a batch that fits in one chunk is
    planned by one plain call). Results equal :func:`plan_paths`.
    A yielded Config is overwritten two chunks later unless it is still referenced then (its
    buffers are then kept and new ones are allocated); copy it (``np.array``) to keep it
    without holding up the reuse. For k ≠ 2 robots each chunk is one call of
    :func:`~wedgejax.krobots.plan_paths_k` (fresh buffers, the last chunk padded), and a pair
    on one circle whose cyclic orders differ comes back NaN (:attr:`Status.CYCLIC_ORDER`).

    Args:
        start: configurations P_i ``(*batch_i, k)``; k (static) from the last axis.
        goal: configurations P_f, broadcast against ``start``.
        num_samples: samples per path K ≥ 2.
        n_circles: number of circles.
        route: route policy; default :func:`default_route`. Two robots only.
        chunk: pairs per chunk; default :func:`default_chunk`.
        check: validate the inputs eagerly (as :func:`plan`).

    Returns:
        An iterator of Configs ``(n, K, k)`` over the flattened batch.

    Raises:
        TypeError: a wrong argument type or dtype.
        ValueError: an invalid configuration (with ``check``), a bad ``chunk``,
            ``num_samples``, ``n_circles`` or ``route``, a ``route`` for k ≠ 2, start and
            goal with different k.
    """
    check_num_samples(num_samples)
    chunk = default_chunk(num_samples) if chunk is None else chunk
    if not isinstance(chunk, int | np.integer) or isinstance(chunk, bool) or chunk < 1:
        raise ValueError(f"chunk must be a positive integer, got {chunk!r}")
    two = _two_robots(route, start=start, goal=goal)
    if two:
        start, goal, n_circles, route = _prepare(start, goal, n_circles, route, check)
    else:
        start_k, goal_k = _k_configs(start=start, goal=goal)
        start, goal, n_circles = _prepare_k(start_k, goal_k, n_circles, check)
    k = start.angle.shape[-1]
    arrays = [np.asarray(x).reshape(-1, k) for x in (start.circle, start.angle, goal.circle,
                                                      goal.angle)]
    chunk = min(int(chunk), max(1, len(arrays[0])))        # a small batch is a single chunk
    if not two:
        return _chunks_k(arrays, chunk, num_samples, n_circles)
    return _chunks(arrays, chunk, num_samples, n_circles, route)


def _chunks(arrays, chunk, num_samples, n_circles, route) -> Iterator[Config]:
    size = len(arrays[0])
    if size <= chunk:                   # one chunk: nothing to reuse, no buffers to set up
        out = _plan_paths_jit(Config(*arrays[:2]), Config(*arrays[2:]), num_samples=num_samples,
                              n_circles=n_circles, route=route)
        yield Config(np.asarray(out.circle), np.asarray(out.angle))
        return
    shape = (chunk, num_samples, 2)
    # Two output buffers in turn: while a consumer's loop still holds chunk i − 1, chunk i
    # overwrites the buffers of chunk i − 2.
    buffers = [Config(jnp.zeros(shape, jnp.int32), jnp.zeros(shape, arrays[1].dtype))
               for _ in range(2)]
    for i, lo in enumerate(range(0, size, chunk)):
        n = min(chunk, size - lo)
        part = [np.pad(x[lo:lo + n], ((0, chunk - n), (0, 0)), mode="edge") for x in arrays]
        out = buffers[i % 2] = _plan_paths_into(
            Config(*part[:2]), Config(*part[2:]), buffers[i % 2], num_samples=num_samples,
            n_circles=n_circles, route=route)
        yield Config(np.asarray(out.circle)[:n], np.asarray(out.angle)[:n])


def _chunks_k(arrays, chunk, num_samples, n_circles) -> Iterator[Config]:
    """k robots: :func:`~wedgejax.krobots.plan_paths_k` on each chunk (the last one padded)."""
    size = len(arrays[0])
    for lo in range(0, size, chunk):
        n = min(chunk, size - lo)
        part = [np.pad(x[lo:lo + n], ((0, chunk - n), (0, 0)), mode="edge") for x in arrays]
        out = plan_paths_k(Config(*part[:2]), Config(*part[2:]), num_samples, n_circles,
                           check=False)
        yield Config(np.asarray(out.circle)[:n], np.asarray(out.angle)[:n])


# -- domains of continuity --------------------------------------------------------------------

def _node_point(cfg: Config, n_circles: int):
    state, _, _ = classify(retract(cfg), same_circle(cfg), n_circles)
    return state == NODE


@functools.partial(jax.jit, static_argnames=("n_circles",))
def _node_point_jit(cfg: Config, n_circles: int):
    return _node_point(cfg, n_circles) & (status(cfg, n_circles) == Status.OK)


def is_node_point(cfg: Config, n_circles: int = 3, *, check: bool = True
                  ) -> Bool[Array, "*batch"]:
    """True where r(P) is a node: one robot at v, or different circles with α = β > 0.

    For k ≠ 2 robots: where r(P) is a vertex of the graph G
    (:func:`~wedgejax.krobots.is_vertex_k`).

    Args:
        cfg: configurations ``(*batch, k)``.
        n_circles: number of circles (static).
        check: validate concrete input eagerly.

    Returns:
        bool ``(*batch,)``; False for an invalid configuration (under ``jit``).

    Raises:
        TypeError: not a Config, or a wrong dtype.
        ValueError: (eagerly, with ``check``) an invalid configuration; a bad ``n_circles``.
    """
    if not _two_robots(None, cfg=cfg):
        (cfg,) = _k_configs(cfg=cfg)
        return is_vertex_k(cfg, n_circles, check=check)
    _check_static(n_circles, None)
    cfg = validate(cfg, n_circles) if check and is_concrete(cfg) else as_config(cfg, "cfg")
    return _node_point_jit(cfg, n_circles=int(n_circles))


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
    two domains are 0 = r(P_i), r(P_f) not antipodal on D(1), 1 = antipodal. For k ≠ 2
    robots the node points are the preimages of the vertices of G
    (:func:`~wedgejax.krobots.domain_k`).

    Args:
        start: configurations P_i ``(*batch_i, k)``.
        goal: configurations P_f, broadcast against ``start``.
        n_circles: number of circles (static).
        check: validate concrete inputs eagerly.

    Returns:
        int32 ``(*batch,)``: the domain, −1 for an invalid pair (under ``jit``).

    Raises:
        TypeError: not a Config, or a wrong dtype.
        ValueError: (eagerly, with ``check``) an invalid configuration; a bad ``n_circles``;
            start and goal with different k.
    """
    if not _two_robots(None, start=start, goal=goal):
        start, goal = _k_configs(start=start, goal=goal)
        return domain_k(start, goal, n_circles, check=check)
    start, goal, n_circles, _ = _prepare(start, goal, n_circles, None, check)
    return _domain_jit(start, goal, n_circles=n_circles)
