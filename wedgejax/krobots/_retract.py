"""The retraction r : X → G and the deformation H from the identity to r, for k robots.

Notation: X = Conf_k(∨ₙ S¹); a robot off v on a circle that holds m robots (itself included)
at angle θ has the *normalized distance* d̃ = (m + 1)·min(θ, 1 − θ) to v (0 at v). At every
vertex of G the first and last robot of each circle have d̃ = 1 and the others d̃ > 1.

r(P): let r* be the robot of least d̃ (the lowest label on ties), d̃₁ its value and d̃₂ the least
value of the others (∞ for k = 1), and s = min(1, max(d̃₁, d̃₁/d̃₂)). r* is first or last on
its circle c (nearest v on its side; last iff θ* > ½). r(P) is the point at parameter s of the
edge "r* at v, the others' type ↔ r* entering c on its side": every robot at
(1 − s)·θ_start + s·θ_end
(:class:`~wedgejax.krobots.Graph` edge tables), so s = 0 is the v-vertex and s = 1 the
v-empty vertex of P's own type. H_t(P) = (1 − t)·P + t·r(P), robot by robot in θ on its own
circle.

*r is continuous.* Within a fixed combinatorial type and a fixed r*, s and the edge are
continuous. r* changes only where d̃₁ = d̃₂, where s = 1 from either side and r(P) is the
v-empty vertex of P's type, the same for both candidates. The type (and the counts m) changes
only when a robot passes v; that robot is r* with d̃₁ → 0, so s → 0 and r(P) tends to the
v-vertex of the others' type, the same from every half-edge.

*r fixes G.* On the edge point e(s) the moving robot has d̃ = s (it is at θ = s/(m + 1) from
v on a circle of m robots) and every other robot has d̃ ≥ 1 (a robot sliding from slot
j/(m) to a slot of m + 1 stays at distance ≥ 1/(m + 1) from v), so r(e(s)) = e(s).

*H is collision-free and keeps every order.* P and r(P) have the same type: the same robots
on each circle in the same order, all off v but r*, which is at v in both or in neither
(s = 0 iff d̃₁ = 0). Moving linearly in θ ∈ (0, 1) between two increasing sequences keeps the
sequence increasing and off v; robots on different circles can only meet at v, which no robot
reaches. H_0 = id, H_1 = r, and H_t fixes G because r does.

For k = 1, d̃ = 2δ, s = min(1, 2δ) and r is the identity: G is Γ itself, with vertices v and
the poles.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp

from .._space import Config, below_one, lead, safe_divide, vertex_distance
from .._types import Array, Float, Int
from ._graph import graph, vertex_index

__all__ = ["locate", "retract_k", "homotopy_k", "normalized_distance"]


def normalized_distance(cfg: Config, n_circles: int) -> Float[Array, "*batch k"]:
    """d̃ = (m + 1)·min(θ, 1 − θ) per robot, m the number of robots off v on its circle.

    Args:
        cfg: Config ``(*batch, k)``.
        n_circles: n (static).

    Returns:
        float ``(*batch, k)``, 0 for a robot at v.
    """
    off = cfg.angle > 0
    circles = jnp.arange(n_circles, dtype=cfg.circle.dtype).reshape(
        (1,) * (cfg.circle.ndim - 1) + (n_circles, 1))
    on = (cfg.circle[..., None, :] == circles) & off[..., None, :]
    counts = jnp.sum(on, axis=-1)                                      # (*b, n)
    m = jnp.take_along_axis(counts, jnp.clip(cfg.circle, 0, n_circles - 1), axis=-1)
    return jnp.where(off, (m + 1).astype(cfg.angle.dtype) * vertex_distance(cfg.angle), 0.0)


def locate(cfg: Config, n_circles: int) -> tuple[Int[Array, "*batch"], Float[Array, "*batch"]]:
    """The edge of G that holds r(P) and the parameter s on it.

    Args:
        cfg: valid Config ``(*batch, k)``.
        n_circles: n (static).

    Returns:
        ``(edge, s)``: int32 edge ids ``(*batch,)`` of :func:`~wedgejax.krobots.graph` and
        s ∈ [0, 1] ``(*batch,)`` (0 = its v-vertex, 1 = its v-empty vertex).
    """
    k = cfg.angle.shape[-1]
    g = graph(n_circles, k)
    d = normalized_distance(cfg, n_circles)
    star = jnp.argmin(d, axis=-1).astype(jnp.int32)
    d1 = jnp.take_along_axis(d, star[..., None], -1)[..., 0]
    is_star = lead(jnp.arange(k, dtype=star.dtype), star.ndim + 1) == star[..., None]
    d2 = jnp.min(jnp.where(is_star, jnp.inf, d), axis=-1)
    # r* at v (d̃₁ = 0): d̃₁/d̃₂ = 0 has no gradient in d̃₂, so d̃₂ is detached there, which keeps
    # 0·∞ out of the backward pass (NaN when another robot is so near v that d̃₂² underflows).
    # Both branches hold d̃₂: the values, and the compiled forward computation, are unchanged.
    d2 = jnp.where(d1 > 0, d2, jax.lax.stop_gradient(d2))
    s = jnp.minimum(1.0, jnp.maximum(d1, safe_divide(d1, d2, default=0.0)))
    circle_star = jnp.take_along_axis(cfg.circle, star[..., None], -1)
    theta_star = jnp.take_along_axis(cfg.angle, star[..., None], -1)[..., 0]
    # r* is last on its circle iff θ* > ½: a robot of that circle nearer v on the same side
    # would have a smaller d̃ (same m), and θ* = ½ leaves room for no other robot there.
    side = (theta_star > 0.5).astype(jnp.int32)
    w = vertex_index(cfg.circle, cfg.angle, star, n_circles, xp=jnp)
    edge = 2 * n_circles * (w - g.num_empty) + 2 * circle_star[..., 0] + side
    return edge.astype(jnp.int32), s.astype(cfg.angle.dtype)


def edge_point(edge: Int[Array, "*batch"], s: Float[Array, "*batch"], n_circles: int,
               n_robots: int, dtype) -> Float[Array, "*batch k"]:
    """Angles of the point at parameter s of ``edge``, lifted (the moving robot in [0, 1]).

    Every robot at (1 − s)·θ_start + s·θ_end, exact at s = 0 and s = 1.
    """
    g = graph(n_circles, n_robots)
    start = jnp.asarray(g.edge_start, dtype)[edge]
    end = jnp.asarray(g.edge_end, dtype)[edge]
    return (1.0 - s[..., None]) * start + s[..., None] * end


def wrap(lifted: Float[Array, "*batch k"], at_v: Array) -> Float[Array, "*batch k"]:
    """Lifted angles in [0, 1] to [0, 1): 1 is v only where ``at_v``; elsewhere a robot that
    rounds up to 1 stays at the largest float below 1."""
    top = below_one(lifted.dtype)
    return jnp.where(lifted >= 1.0, jnp.where(at_v, 0.0, top), lifted).astype(
        lifted.dtype)


def retract_k(cfg: Config, n_circles: int) -> Config:
    """r(P) ∈ G for k robots (module docstring); robots keep their circles.

    Args:
        cfg: valid Config ``(*batch, k)`` (no validation: pure and traceable).
        n_circles: n (static).

    Returns:
        Config ``(*batch, k)``, angles in [0, 1).
    """
    edge, s = locate(cfg, n_circles)
    lifted = edge_point(edge, s, n_circles, cfg.angle.shape[-1], cfg.angle.dtype)
    return Config(cfg.circle, wrap(lifted, (s == 0)[..., None]))


def homotopy_k(cfg: Config, t: Float[Array, "*batch"] | float, n_circles: int) -> Config:
    """H_t(P) = (1 − t)·P + t·r(P) in θ, robot by robot; H_0 = id, H_1 = r.

    Args:
        cfg: valid Config ``(*batch, k)``.
        t: time in [0, 1], broadcast against the batch shape.
        n_circles: n (static).

    Returns:
        Config ``(*batch', k)`` (batch broadcast with ``t``), angles in [0, 1).
    """
    edge, s = locate(cfg, n_circles)
    lifted = edge_point(edge, s, n_circles, cfg.angle.shape[-1], cfg.angle.dtype)
    t, here, lifted, at_v = jnp.broadcast_arrays(jnp.asarray(t, cfg.angle.dtype)[..., None],
                                                 cfg.angle, lifted,
                                                 (s == 0)[..., None] & (cfg.angle == 0))
    moved = jnp.where(t == 1, lifted, (1.0 - t) * here + t * lifted)
    # A robot that r leaves in place stays exactly there: (1 − t)θ + tθ can round below the
    # smallest normal float, which XLA flushes to the vertex.
    moved = jnp.where((t == 0) | (lifted == here), here, moved)
    angle = wrap(moved, at_v)
    return Config(jnp.broadcast_to(cfg.circle, angle.shape), angle)
