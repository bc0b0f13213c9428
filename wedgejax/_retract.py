"""The deformation retraction H : X × [0, 1] → X onto the network N (paper s.4.1).

Each robot keeps its circle and its side of the vertex; both distances to the vertex are scaled
by one common factor ``(1 − t) + t·λ``:

- different circles (or exactly one robot at v): α = δ(θ_A), β = δ(θ_B), λ = ½ / max(α, β);
- same circle, both off v: α, β are the distances to v along the arc that contains v,
  λ = ½ / (α + β), so that r(P) = H_1(P) is antipodal.

The formulas agree where exactly one robot is at v, so H is continuous on X. ``retract`` snaps
the end state exactly onto N (the farther robot to θ = ½, the antipode as θ_A ± ½).

These are the formulas, unchecked; :func:`wedgejax.retract` and :func:`wedgejax.homotopy` are the
checked public functions, for every planner (:meth:`~wedgejax.NetworkPlanner.retract` is this
one).
"""

from __future__ import annotations

import jax
import jax.numpy as jnp

from ._space import (
    Config,
    below_one,
    safe_divide,
    vertex_distance,
)
from ._types import Array, Bool

__all__ = ["homotopy_unchecked", "retract_unchecked", "same_circle"]


def same_circle(cfg: Config) -> Bool[Array, "*batch"]:
    """True where both robots are on one circle and neither is at the vertex."""
    angle = cfg.angle
    return (cfg.circle[..., 0] == cfg.circle[..., 1]) & (angle[..., 0] > 0) & (angle[..., 1] > 0)


def _arms(cfg: Config, retracting: bool = False) -> tuple[Array, Array, Array, Array, Array]:
    """(α, β, λ, a_first, b_first): distances to v, scale factor, and which side each robot is on.

    ``a_first`` is True when robot A's distance is measured from θ = 0 upwards (θ_A = α), False
    when from θ = 1 downwards (θ_A = 1 − α); likewise ``b_first``.

    ``retracting``: λ for r alone, which with one robot at v multiplies that robot's distance 0
    and snaps the other robot to its pole, so λ carries no gradient there; its denominator is
    then detached from the gradient, which keeps 0·(−½/denom²) out of the backward pass (NaN
    when the other robot is so near v that denom² underflows). Values are unchanged.
    """
    ta, tb = cfg.angle[..., 0], cfg.angle[..., 1]
    same = same_circle(cfg)
    a_below = ta < tb
    # Same circle: the arc containing v; A is on its θ-low side iff θ_A < θ_B.
    alpha_same = jnp.where(a_below, ta, 1.0 - ta)
    beta_same = jnp.where(a_below, 1.0 - tb, tb)
    alpha_diff, beta_diff = vertex_distance(ta), vertex_distance(tb)
    alpha = jnp.where(same, alpha_same, alpha_diff)
    beta = jnp.where(same, beta_same, beta_diff)
    denom = jnp.where(same, alpha + beta, jnp.maximum(alpha, beta))
    if retracting:
        one_at_v = (alpha == 0) | (beta == 0)
        denom = jnp.where(one_at_v, jax.lax.stop_gradient(denom), denom)
    # Valid configurations have denom > 0 (distances to v); at denom = 0, λ = 1 (no scaling).
    lam = safe_divide(0.5, denom, default=1.0)
    a_first = jnp.where(same, a_below, ta <= 0.5)
    b_first = jnp.where(same, ~a_below, tb <= 0.5)
    return alpha, beta, lam, a_first, b_first


def _side(dist, first, dtype):
    """θ from a distance to v and a side; a robot off v never rounds onto v from above."""
    return jnp.where(first, dist, jnp.minimum(1.0 - dist, below_one(dtype)))


def homotopy_unchecked(cfg: Config, t) -> Config:
    """:func:`homotopy` without validation or masking (the formula itself, for any input)."""
    dtype = cfg.angle.dtype
    t, alpha, beta, lam, a_first, b_first = jnp.broadcast_arrays(t, *_arms(cfg))
    scale = (1.0 - t) + t * lam
    ta = _side(alpha * scale, a_first, dtype)
    tb = _side(beta * scale, b_first, dtype)
    angle = jnp.stack(jnp.broadcast_arrays(ta, tb), axis=-1).astype(dtype)
    circle = jnp.broadcast_to(cfg.circle, angle.shape)
    return Config(circle=circle, angle=angle)


def retract_unchecked(cfg: Config) -> Config:
    """:func:`retract` without validation or masking (the formula itself, for any input).

    Different circles: the farther robot exactly at θ = ½. Same circle: B exactly at θ_A ± ½,
    unless rounding would put it on v (within an ulp of a j-point preimage), where it keeps its
    own scaled distance. Angles stay in [0, 1) and a robot off v stays off v.
    """
    dtype = cfg.angle.dtype
    alpha, beta, lam, a_first, b_first = _arms(cfg, retracting=True)
    same = same_circle(cfg)
    a, b = alpha * lam, beta * lam
    # Different circles: the farther robot sits exactly at its pole.
    a = jnp.where(~same & (alpha >= beta), 0.5, a)
    b = jnp.where(~same & (beta >= alpha), 0.5, b)
    ta, tb = _side(a, a_first, dtype), _side(b, b_first, dtype)
    # Same circle: B exactly antipodal to A, on B's own side.
    antipode = jnp.where(b_first, ta - 0.5, ta + 0.5)
    snap = same & (antipode > 0) & (antipode < 1)
    tb = jnp.where(snap, antipode, tb)
    angle = jnp.stack([ta, tb], axis=-1).astype(dtype)
    return Config(circle=cfg.circle, angle=angle)
