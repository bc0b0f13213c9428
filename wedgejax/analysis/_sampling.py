"""Samplers of pairs (P_i, P_f) ∈ X × X for the continuity analyzer.

- :func:`slice_grid`: one endpoint fixed, the other over the flat picture of X (all n² squares,
  ``resolution`` points per square side, θ = k/R, so the vertex lines θ = 0 are sampled exactly);
- :func:`random_pairs`: uniform over X × X (uniform circle, uniform angle per robot);
- :func:`targeted_pairs`: the predicted set and its neighbours — exactly one robot at v, the
  cross-center preimages α = β, pairs near (v, v), and pairs whose endpoints are node points
  (for the perturbations restricted to U', V', W').

Every random sample is a pure function of ``fold_in(key, index)``, so a sample does not depend on
how many samples are drawn with it, on the chunking, or on the device count.
"""

from __future__ import annotations

import functools

import jax
import jax.numpy as jnp
import numpy as np

from .._space import Config, collides
from .._types import Array, Bool, Int

__all__ = ["slice_grid", "random_pairs", "targeted_pairs", "TARGETS", "GENERIC_GOAL",
           "NODE_GOAL", "STEEP_RANGE", "CROSS_RANGE"]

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


def slice_grid(goal: Config, resolution: int = 256, n_circles: int = 3
               ) -> tuple[Config, Config, Bool[np.ndarray, " N"]]:
    """The flat picture of X as starts P_i, with the fixed ``goal`` P_f.

    Square (i, j) holds θ_A = a/R on circle i (x axis) and θ_B = b/R on circle j (y axis),
    a, b = 0 … R−1. Samples are in row-major image order: row ``j·R + b``, column ``i·R + a``
    (``origin="lower"``). Returns ``(start, goal, valid)``: ``valid`` is False at the skipped
    collision points (the diagonal of the squares (i, i) and the corner (v, v) of every square).
    """
    r, n = int(resolution), int(n_circles)
    if r < 1:
        raise ValueError(f"resolution must be >= 1, got {resolution}")
    theta = np.arange(r) / r
    row_circle, row_angle = np.repeat(np.arange(n), r), np.tile(theta, n)     # robot B (y)
    col_circle, col_angle = row_circle, row_angle                             # robot A (x)
    ca, cb = np.meshgrid(col_circle, row_circle)
    ta, tb = np.meshgrid(col_angle, row_angle)
    dtype = jnp.result_type(float)
    start = Config.of(np.stack([ca.ravel(), cb.ravel()], -1),
                      np.stack([ta.ravel(), tb.ravel()], -1).astype(dtype))
    goal = Config.of(goal.circle, jnp.asarray(goal.angle, dtype))
    goal = Config(jnp.broadcast_to(goal.circle, start.circle.shape),
                  jnp.broadcast_to(goal.angle, start.angle.shape))
    return start, goal, ~np.asarray(collides(start))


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
    at_v = jnp.arange(2) == (u[4] < 0.5).astype(jnp.int32)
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


@functools.partial(jax.jit, static_argnames=("kind", "n_circles"))
def _pairs(key, index: Int[Array, " N"], kind: str, n_circles: int) -> tuple[Config, Config]:
    dtype = jnp.result_type(float)

    def one(i):
        u = jax.random.uniform(jax.random.fold_in(key, i), (_UNIFORMS,), dtype)
        return _pair(u, kind, n_circles)

    return jax.vmap(one)(index)


def _draw(kind: str, num: int, key, n_circles: int, index_offset: int) -> tuple[Config, Config]:
    if n_circles < 2:
        raise ValueError(f"the analyzer's samplers need n_circles >= 2, got {n_circles}")
    if num < 0:
        raise ValueError(f"the number of pairs must be >= 0, got {num}")
    key = jax.random.PRNGKey(key) if isinstance(key, int | np.integer) else key
    index = jnp.arange(index_offset, index_offset + num, dtype=jnp.uint32)
    return _pairs(key, index, kind=kind, n_circles=int(n_circles))


def random_pairs(num: int, key, n_circles: int = 3, index_offset: int = 0
                 ) -> tuple[Config, Config]:
    """``num`` pairs uniform over X × X: uniform circles and angles θ ∈ [0, 1) for all robots.

    Sample k is drawn from ``fold_in(key, index_offset + k)`` (``key`` a PRNG key or an int
    seed). A coincident draw (A = B) moves B half a turn, so every pair is valid.
    """
    return _draw("random", num, key, n_circles, index_offset)


def targeted_pairs(kind: str, num: int, key, n_circles: int = 3, index_offset: int = 0
                   ) -> tuple[Config, Config]:
    """``num`` pairs of one :data:`TARGETS` kind, drawn like :func:`random_pairs`.

    - ``"vertex"``: one endpoint (P_i or P_f, uniform) has exactly one robot at v (the preimage
      of a j-point), the other endpoint is uniform: the predicted discontinuities;
    - ``"cross"``: one endpoint is a cross-center preimage (different circles, α = β > 0, exact
      in floating point): node points predicted removable;
    - ``"steep"``: one endpoint has both robots near v (:data:`STEEP_RANGE`): continuous but steep;
    - ``"U"``, ``"V"``, ``"W"``: no endpoint, one endpoint (uniform), both endpoints node points
      (each a j-point or a cross-center preimage with probability ½), i.e. pairs in U', V', W'.
    """
    if kind not in TARGETS:
        raise ValueError(f"kind must be one of {TARGETS}, got {kind!r}")
    return _draw(kind, num, key, n_circles, index_offset)
