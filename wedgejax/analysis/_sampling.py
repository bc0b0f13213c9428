"""Samplers of pairs (P_i, P_f) ∈ X × X for the continuity analyzer, for k robots.

- :func:`slice_grid`: one endpoint fixed, the other over the flat picture of X (all n² squares,
  ``resolution`` points per square side, θ = k/R, so the vertex lines θ = 0 are sampled exactly);
  for k ≠ 2 robots two robots' angles vary and the others stay fixed (:class:`SliceAxes`);
- :func:`random_pairs`: uniform over X × X (uniform circle, uniform angle per robot);
- :func:`targeted_pairs`: the predicted set and its neighbours — exactly one robot at v, the
  cross-center preimages α = β, pairs near (v, v), and pairs whose endpoints are node points
  (for the perturbations restricted to U', V', W').

Every random sample is a pure function of ``fold_in(key, index)``, so a sample does not depend on
how many samples are drawn with it, on the chunking, or on the device count.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from .._space import Config, collides, status
from .._types import Array, Bool, Int
from ..krobots._config import LETTERS
from ..planners import AbstractPlanner
from ._model import circles_of, paper_planner, resolve, robots_of
from ._seed import key_of

__all__ = ["slice_grid", "random_pairs", "targeted_pairs", "TARGETS", "GENERIC_GOAL",
           "NODE_GOAL", "STEEP_RANGE", "CROSS_RANGE", "SliceAxes", "slice_configs"]

GENERIC_GOAL = "A=2:0.35,B=3:0.80"
"""The documented generic P_f of the slice maps: different circles, α = 0.35 ≠ β = 0.2, both
off v, so P_f is not a node point (r(P_f) is a cross state on V(2, 3))."""

NODE_GOAL = "A=2:0.375,B=3:0.625"
"""The node-point P_f of the second slice: different circles with α = β = 0.375 (a cross-center
preimage, r(P_f) = CC(2, 3)), so the slice shows V' (P_i generic) and W' (P_i a node point)."""

TARGETS = ("vertex", "cross", "steep", "U", "V", "W")
"""Kinds of :func:`targeted_pairs`: one endpoint with exactly one robot at v (``vertex``), one
endpoint a cross-center preimage (``cross``), one endpoint near (v, v) (``steep``); and pairs in
U' (no node point), V' (exactly one), W' (both) for the restricted perturbations."""

STEEP_RANGE = (1e-3, 1e-2)
"""Distances to v (log-uniform) of both robots of a ``steep`` endpoint (different circles)."""

CROSS_RANGE = (1e-3, 0.5)
"""α = β (uniform) of a ``cross`` endpoint: kept ≥ 10⁻³ so that a perturbation of the analyzer's
sizes δ ≤ 10⁻³ cannot bring both robots to v (the corner (v, v) is not in X)."""


class SliceAxes(NamedTuple):
    """Which robots a slice of k ≠ 2 robots varies, and where the others stay.

    Attributes:
        robots: the robots on the x and y axes (0-based).
        fixed: the other robots of P_i as ``C=1:0.5`` text (circles from 1).
    """

    robots: tuple[int, int]
    fixed: str

    @property
    def label(self) -> str:
        """``"angles of robots A and B; robot C fixed at C=1:0.5"``."""
        x, y = (LETTERS[r] for r in self.robots)
        others = [item.split("=")[0] for item in self.fixed.split(",") if item]
        held = (f"; robot{'s' if len(others) > 1 else ''} {', '.join(others)} fixed at "
                f"{self.fixed}") if others else ""
        return f"angles of robots {x} and {y}{held}"


def slice_configs(n_robots: int, n_circles: int = 3, *, planner: AbstractPlanner | None = None
                  ) -> tuple[str, str, str]:
    """The slices' configurations of ``wedgejax analyze`` for k robots, as text.

    Returns ``(generic goal, node-point goal, P_i)``. For the paper's planner (two robots, the
    default: :func:`~wedgejax.analysis._model.paper_planner`) :data:`GENERIC_GOAL`,
    :data:`NODE_GOAL` (a cross-center preimage) and ``""``. For the others robot i of the goal
    is on circle i + 2 (mod n, from 1) at θ = frac(0.35 + 0.45·i) (for k = 3, n = 3
    ``A=2:0.35,B=3:0.8,C=1:0.25``, no node point: its least normalized distances 0.4 and 0.5
    differ); the node-point goal is the same with robot A at v (a j-point preimage, so the
    slice shows V' and W'); the robots i ≥ 2 of P_i stay on circle i − 1 (mod n, from 1) at
    θ = 0.5 − 0.1·⌊(i − 2)/n⌋ (k = 3: ``C=1:0.5``, C at the pole of circle 1).

    Args:
        n_robots: k.
        n_circles: n.
        planner: the planner (default :func:`~wedgejax.default_planner` of n and k).

    Raises:
        ValueError: k = 1 (a slice moves two robots) or k > 26; a planner for another k or n.
    """
    k, n = int(n_robots), int(n_circles)
    if not 2 <= k <= len(LETTERS):
        raise ValueError(f"a slice varies two robots' angles: it needs 2 … 26 robots, got {k}")
    if paper_planner(resolve(planner, n, k)):
        return GENERIC_GOAL, NODE_GOAL, ""
    angle = [round((0.35 + 0.45 * i) % 1.0, 6) for i in range(k)]
    goal = ",".join(f"{LETTERS[i]}={(i + 1) % n + 1}:{angle[i]:g}" for i in range(k))
    node = ",".join(f"{LETTERS[i]}={(i + 1) % n + 1}:{0.0 if i == 0 else angle[i]:g}"
                    for i in range(k))
    fixed = ",".join(f"{LETTERS[i]}={(i - 2) % n + 1}:{0.5 - 0.1 * ((i - 2) // n):g}"
                     for i in range(2, k))
    return goal, node, fixed


def slice_grid(goal: Config, resolution: int = 256, n_circles: int | None = None, *,
               start: Config | None = None, robots: tuple[int, int] = (0, 1),
               planner: AbstractPlanner | None = None
               ) -> tuple[Config, Config, Bool[np.ndarray, " N"]]:
    """The flat picture of X as starts P_i, with the fixed ``goal`` P_f.

    Square (i, j) holds θ_x = a/R on circle i (x axis) and θ_y = b/R on circle j (y axis),
    a, b = 0 … R−1, for the robots ``robots = (x, y)`` (A and B by default); any other robot
    of P_i sits where ``start`` puts it. Samples are in row-major image order: row ``j·R + b``,
    column ``i·R + a`` (``origin="lower"``). Returns ``(start, goal, valid)``: ``valid`` is
    False at the skipped collision points (for two robots the diagonal of the squares (i, i)
    and the corner (v, v) of every square; for more, also where x or y meets a fixed robot).

    Args:
        goal: P_f, a Config ``(k,)``.
        resolution: R ≥ 1.
        n_circles: n (shorthand; default 3, or the planner's).
        start: a Config ``(k,)`` holding the robots of P_i that do not vary (its entries for
            ``robots`` are ignored); needed when k > 2.
        robots: the two robots that vary (distinct, 0 … k − 1).
        planner: the planner whose track and robots the grid is for (default: n and the
            goal's k).

    Raises:
        ValueError: R < 1; k = 1; bad ``robots``; ``start`` missing or of another k; a
            planner for another k or n.
    """
    r, k = int(resolution), robots_of(goal)
    n = circles_of(planner, n_circles, k)
    if r < 1:
        raise ValueError(f"resolution must be >= 1, got {resolution}")
    x, y = (int(i) for i in robots)
    if k < 2 or x == y or not (0 <= x < k and 0 <= y < k):
        raise ValueError(f"a slice varies two distinct robots of 0 … k − 1; got robots "
                         f"{tuple(robots)} of k = {k}")
    if start is None and k > 2:
        raise ValueError("a slice of more than two robots needs start= for the fixed robots")
    base = goal if start is None else start
    if robots_of(base) != k:
        raise ValueError(f"start has {robots_of(base)} robots, the goal {k}")
    theta = np.arange(r) / r
    row_circle, row_angle = np.repeat(np.arange(n), r), np.tile(theta, n)
    cx, cy = np.meshgrid(row_circle, row_circle)
    tx, ty = np.meshgrid(row_angle, row_angle)
    dtype = jnp.result_type(float)
    circle = np.broadcast_to(np.asarray(base.circle, np.int32), (cx.size, k)).copy()
    angle = np.broadcast_to(np.asarray(base.angle, dtype), (cx.size, k)).copy()
    circle[:, x], circle[:, y] = cx.ravel(), cy.ravel()
    angle[:, x], angle[:, y] = tx.ravel(), ty.ravel()
    start_cfg = Config.of(circle, angle.astype(dtype))
    goal = Config.of(np.asarray(goal.circle), jnp.asarray(goal.angle, dtype))
    goal = Config(jnp.broadcast_to(goal.circle, circle.shape),
                  jnp.broadcast_to(goal.angle, circle.shape))
    return start_cfg, goal, np.asarray(status(start_cfg, n) == 0)


# -- random endpoints from uniform numbers ------------------------------------------------------
# Each sample draws one vector of uniform numbers (a single threefry call: fast to compile) and
# every endpoint below is a deterministic function of a slice of it.

_UNIFORMS = 16


def _circle(u, n):
    return jnp.minimum(jnp.floor(u * n), n - 1).astype(jnp.int32)


def _other_circle(i, u, n):
    """A circle j ≠ i, uniform among the n − 1 others."""
    return jnp.mod(i + 1 + jnp.minimum(jnp.floor(u * (n - 1)), n - 2).astype(jnp.int32), n)


def _separate(cfg: Config) -> Config:
    """Move B half a turn where A and B coincide (probability ~2⁻²³ per uniform draw)."""
    tb = jnp.where(collides(cfg), jnp.mod(cfg.angle[..., 1] + 0.5, 1.0), cfg.angle[..., 1])
    return Config(cfg.circle, jnp.stack([cfg.angle[..., 0], tb], -1))


def _generic(u, n) -> Config:
    """Uniform circles and angles θ ∈ [0, 1) (4 numbers)."""
    return _separate(Config(_circle(u[:2], n), u[2:4]))


def _vertex(u, n) -> Config:
    """Exactly one robot at v (which one uniform), the other uniform off v (5 numbers)."""
    g = _generic(u[:4], n)
    other = jnp.where(g.angle == 0, 0.5, g.angle)
    at_v = jnp.arange(2, dtype=jnp.int32) == (u[4] < 0.5).astype(jnp.int32)
    return Config(g.circle, jnp.where(at_v, 0.0, other))


def _quantum(dtype) -> float:
    """Spacing q on which α and 1 − α are both exact: the float epsilon (ulp of [1/2, 1) is q/2)."""
    return float(jnp.finfo(dtype).eps)


def _sides(dist, u):
    """Put each robot at distance ``dist`` from v on the first or second half (uniform)."""
    return jnp.where(u < 0.5, dist, 1.0 - dist)


def _cross(u, n) -> Config:
    """Different circles, α = β ∈ :data:`CROSS_RANGE` exactly (a multiple of :func:`_quantum`)."""
    i = _circle(u[0], n)
    q = _quantum(u.dtype)
    lo, hi = CROSS_RANGE
    alpha = jnp.round((lo + (hi - lo) * u[2]) / q) * q
    return Config(jnp.stack([i, _other_circle(i, u[1], n)]), _sides(alpha, u[3:5]))


def _steep(u, n) -> Config:
    """Different circles, distances to v log-uniform in :data:`STEEP_RANGE` (6 numbers)."""
    i = _circle(u[0], n)
    lo, hi = np.log(STEEP_RANGE[0]), np.log(STEEP_RANGE[1])
    dist = jnp.exp(lo + (hi - lo) * u[2:4])
    return Config(jnp.stack([i, _other_circle(i, u[1], n)]), _sides(dist, u[4:6]))


def _node(u, n) -> Config:
    """A j-point preimage or a cross-center preimage, with probability ½ each (6 numbers)."""
    v, c = _vertex(u[1:6], n), _cross(u[1:6], n)
    pick = u[0] < 0.5
    return Config(jnp.where(pick, v.circle, c.circle), jnp.where(pick, v.angle, c.angle))


def _pair(u, kind: str, n: int) -> tuple[Config, Config]:
    """A pair of ``kind`` from ``_UNIFORMS`` uniform numbers."""
    if kind in ("random", "U"):
        return _generic(u[:4], n), _generic(u[4:8], n)
    if kind == "W":
        return _node(u[:6], n), _node(u[6:12], n)
    special = {"vertex": _vertex, "cross": _cross, "steep": _steep, "V": _node}[kind]
    s, g = special(u[1:7], n), _generic(u[7:11], n)
    first = u[0] < 0.5                        # the special endpoint is P_i or P_f, uniform

    def pick(a, b):
        return Config(jnp.where(first, a.circle, b.circle), jnp.where(first, a.angle, b.angle))

    return pick(s, g), pick(g, s)


# -- k robots: each endpoint from a block of 3k + 7 uniform numbers ---------------------------

def _valid_k(cfg: Config, n: int) -> Config:
    """``cfg`` where valid, else robot i on circle i mod n at θ = (i + 1)/(k + 2) (valid: the
    angles differ and none is 0). A collision has probability ~k²·2⁻²³ per uniform draw."""
    k = cfg.angle.shape[-1]
    ok = (status(cfg, n) == 0)[..., None]
    stand_in = jnp.arange(1, k + 1, dtype=cfg.angle.dtype) / (k + 2)
    return Config(jnp.where(ok, cfg.circle, jnp.arange(k, dtype=jnp.int32) % n),
                  jnp.where(ok, cfg.angle, stand_in))


def _generic_k(u, n, k) -> Config:
    """Uniform circles and angles θ ∈ [0, 1) (2k numbers)."""
    return Config(_circle(u[:k], n), u[k:2 * k])


def _off_v_k(u, n, k, low) -> Config:
    """Uniform circles and sides, distances to v uniform in [low, ½] (3k numbers)."""
    dist = low + (0.5 - low) * u[k:2 * k]
    return Config(_circle(u[:k], n), _sides(dist, u[2 * k:3 * k]))


def _vertex_k(u, n, k) -> Config:
    """Exactly one robot at v (uniform), the others uniform off v (2k + 1 numbers)."""
    g = _generic_k(u, n, k)
    at_v = jnp.arange(k, dtype=jnp.int32) == _circle(u[2 * k], k)
    return Config(g.circle, jnp.where(at_v, 0.0, jnp.where(g.angle == 0, 0.5, g.angle)))


def _occupancy(cfg: Config, n: int):
    """m + 1 per robot of a configuration with every robot off v."""
    same = cfg.circle[:, None] == cfg.circle[None, :]
    return jnp.sum(same, -1).astype(jnp.int32) + 1


def _tie_k(u, n, k) -> Config:
    """A v-empty vertex preimage: the two least normalized distances tie exactly (3k numbers).

    Drawn off v at distances ≥ 10⁻³·(k + 1)/2; the robot of second-least d̃ is moved towards v
    on its side (to the other side if it shares the leader's), onto the lattice of
    :func:`~wedgejax.analysis._model.tie`, so the follower is ≥ 10⁻³ from v. For k = 1 the
    robot sits at its pole (d̃ = 1).
    """
    if k == 1:
        return Config(_circle(u[:1], n), jnp.full((1,), 0.5, u.dtype))
    g = _off_v_k(u, n, k, CROSS_RANGE[0] * (k + 1) / 2)
    occ = _occupancy(g, n)
    dist = jnp.minimum(g.angle, 1.0 - g.angle)
    d = occ.astype(u.dtype) * dist
    lead = jnp.argmin(d).astype(jnp.int32)
    follow = jnp.argmin(jnp.where(jnp.arange(k, dtype=jnp.int32) == lead, jnp.inf, d))
    gcd = jnp.gcd(occ[lead], occ[follow])
    c_l, c_f = (occ[lead] // gcd).astype(u.dtype), (occ[follow] // gcd).astype(u.dtype)
    q = _quantum(u.dtype)
    j = jnp.maximum(jnp.round(dist[lead] / (c_f * q)), 1.0)
    lead_first = g.angle[lead] <= 0.5
    flip = (g.circle[lead] == g.circle[follow]) & (lead_first == (g.angle[follow] <= 0.5))
    first = jnp.where(flip, ~lead_first, g.angle[follow] <= 0.5)
    angle = jnp.asarray(g.angle).at[lead].set(jnp.where(lead_first, j * c_f * q,
                                                        1.0 - j * c_f * q))
    angle = angle.at[follow].set(jnp.where(first, j * c_l * q, 1.0 - j * c_l * q))
    return Config(g.circle, angle)


def _steep_k(u, n, k) -> Config:
    """Two robots (uniform) on different circles near v (:data:`STEEP_RANGE`, log-uniform), the
    others off v as :func:`_off_v_k`; for k = 1 the robot near v (3k + 6 numbers)."""
    g = _off_v_k(u, n, k, STEEP_RANGE[1])
    a = _circle(u[3 * k], k)
    b = jnp.mod(a + 1 + _circle(u[3 * k + 1], max(k - 1, 1)), k)
    lo, hi = np.log(STEEP_RANGE[0]), np.log(STEEP_RANGE[1])
    dist = jnp.exp(lo + (hi - lo) * u[3 * k + 2:3 * k + 4])
    near = _sides(dist, u[3 * k + 4:3 * k + 6])
    circle, angle = jnp.asarray(g.circle), jnp.asarray(g.angle)
    if k > 1:
        circle = circle.at[b].set(_other_circle(circle[a], u[3 * k + 6], n))
        angle = angle.at[b].set(near[1])
    angle = angle.at[a].set(near[0])
    return Config(circle, angle)


def _node_k(u, n, k) -> Config:
    """A j-point preimage or a v-empty vertex preimage, with probability ½ each."""
    v, c = _vertex_k(u[1:], n, k), _tie_k(u[1:], n, k)
    pick = u[0] < 0.5
    return Config(jnp.where(pick, v.circle, c.circle), jnp.where(pick, v.angle, c.angle))


def _pair_k(u, kind: str, n: int, k: int) -> tuple[Config, Config]:
    """A pair of ``kind`` for k robots: u[0] picks the special endpoint, then one block of
    3k + 7 numbers per endpoint."""
    width = 3 * k + 7
    a, b = u[1:1 + width], u[1 + width:1 + 2 * width]
    if kind in ("random", "U"):
        return _valid_k(_generic_k(a, n, k), n), _valid_k(_generic_k(b, n, k), n)
    if kind == "W":
        return _valid_k(_node_k(a, n, k), n), _valid_k(_node_k(b, n, k), n)
    special = {"vertex": _vertex_k, "cross": _tie_k, "steep": _steep_k, "V": _node_k}[kind]
    sp, ge = _valid_k(special(a, n, k), n), _valid_k(_generic_k(b, n, k), n)
    first = u[0] < 0.5

    def pick(x, y):
        return Config(jnp.where(first, x.circle, y.circle), jnp.where(first, x.angle, y.angle))

    return pick(sp, ge), pick(ge, sp)


class _Stream(NamedTuple):
    """How a sample is drawn from its uniform numbers: how many, and the pair they make."""

    size: int
    pair: Callable[[Array, str, int], tuple[Config, Config]]


def _stream(k: int, paper: bool) -> _Stream:
    """The draws of k robots: for the paper's planner the 16 uniform numbers of :func:`_pair`
    (its cross-center preimages α = β; every seed draws the pairs it always drew), for the
    others blocks of 3k + 7 numbers (:func:`_pair_k`: ties of the normalized distances)."""
    if paper:
        return _Stream(_UNIFORMS, _pair)
    return _Stream(2 * (3 * k + 7) + 1, functools.partial(_pair_k, k=k))


@functools.partial(jax.jit, static_argnames=("kind", "n_circles", "n_robots", "paper"))
def _pairs(key, index: Int[Array, " N"], kind: str, n_circles: int, n_robots: int, paper: bool
           ) -> tuple[Config, Config]:
    dtype = jnp.result_type(float)
    stream = _stream(n_robots, paper)

    def one(i):
        u = jax.random.uniform(jax.random.fold_in(key, i), (stream.size,), dtype)
        return stream.pair(u, kind, n_circles)

    return jax.vmap(one)(index)


def _draw(kind: str, num: int, key, n_circles: int | None, index_offset: int,
          n_robots: int | None, planner: AbstractPlanner | None) -> tuple[Config, Config]:
    if isinstance(n_robots, bool) or not isinstance(n_robots, int | np.integer | None) \
            or (n_robots is not None and n_robots < 1):
        raise ValueError(f"n_robots must be an integer >= 1, got {n_robots!r}")
    if n_circles is not None and n_circles < 2:
        raise ValueError(f"the analyzer's samplers need n_circles >= 2, got {n_circles}")
    p = resolve(planner, n_circles, n_robots)
    if p.track.n_circles < 2:
        raise ValueError(f"the analyzer's samplers need n_circles >= 2, got {p!r}")
    if num < 0:
        raise ValueError(f"the number of pairs must be >= 0, got {num}")
    key = key_of(key)
    index = jnp.arange(index_offset, index_offset + num, dtype=jnp.uint32)
    return _pairs(key, index, kind=kind, n_circles=p.track.n_circles, n_robots=p.robots,
                  paper=paper_planner(p))


def random_pairs(num: int, key, n_circles: int | None = None, index_offset: int = 0,
                 n_robots: int | None = None, *, planner: AbstractPlanner | None = None
                 ) -> tuple[Config, Config]:
    """``num`` pairs uniform over X × X: uniform circles and angles θ ∈ [0, 1) for all robots.

    Sample k is drawn from ``fold_in(key, index_offset + k)`` (``key`` a PRNG key or an int
    seed). A coincident draw (A = B) moves B half a turn, so every pair is valid; for k ≠ 2
    robots a colliding draw is replaced by a fixed valid configuration (probability ~k²·2⁻²³).
    ``n_circles`` (default 3) and ``n_robots`` (k, default 2) are shorthands for the track and
    robots of ``planner`` (which gives both); the pairs are Configs ``(num, k)``, and depend
    on n and k only.
    """
    return _draw("random", num, key, n_circles, index_offset, n_robots, planner)


def targeted_pairs(kind: str, num: int, key, n_circles: int | None = None,
                   index_offset: int = 0, n_robots: int | None = None, *,
                   planner: AbstractPlanner | None = None) -> tuple[Config, Config]:
    """``num`` pairs of one :data:`TARGETS` kind, drawn like :func:`random_pairs`.

    - ``"vertex"``: one endpoint (P_i or P_f, uniform) has exactly one robot at v (the preimage
      of a j-point), the other endpoint is uniform: the predicted discontinuities;
    - ``"cross"``: one endpoint is a cross-center preimage (different circles, α = β > 0, exact
      in floating point): node points predicted removable; for k ≠ 2 robots the preimage of a
      v-empty vertex of G (the two least normalized distances tie exactly; for k = 1 the pole);
    - ``"steep"``: one endpoint has two robots near v (:data:`STEEP_RANGE`, different circles;
      k = 1: the robot): continuous but steep;
    - ``"U"``, ``"V"``, ``"W"``: no endpoint, one endpoint (uniform), both endpoints node points
      (each a j-point or a cross-center preimage with probability ½), i.e. pairs in U', V', W'
      (for k ≠ 2 a uniform endpoint is a node point with positive probability, e.g. three
      robots on one circle all ≥ ¼ from v: the run's domains are measured, not assumed).

    The node points drawn are those of the default planners (a robot at v; for two robots
    α = β on different circles, for k robots a tie of the normalized distances or the pole):
    ``n_circles``, ``n_robots`` and ``planner`` are as for :func:`random_pairs`, and the
    pairs depend on n and k only.
    """
    if kind not in TARGETS:
        raise ValueError(f"kind must be one of {TARGETS}, got {kind!r}")
    return _draw(kind, num, key, n_circles, index_offset, n_robots, planner)
