"""Moving configurations along Γ: the perturbation moves of the analyzer and their validity.

A robot's signed position along its circle is θ on the first half and θ − 1 on the second, so
v is at 0 and a move by a signed length changes it linearly. A move whose motion could collide
is *blocked*: close in the metric of X × X, such a pair is not close along X.
"""

from __future__ import annotations

import jax.numpy as jnp

from .._space import Config, below_one, lead, robot_pairs
from ._model import endpoint_kind
from ._options import CROSS_CENTER, JPOINT

__all__ = ["endpoint_kind", "restrict", "move"]


def _signed(angle):
    """Signed position along the circle: θ on the first half, θ − 1 on the second (v at 0)."""
    return jnp.where(angle <= 0.5, angle, angle - 1.0)


def _wrap(s, dtype):
    """The angle θ ∈ [0, 1) of a signed position s in ``dtype``. A tiny negative s, whose
    1 + s rounds to 1, becomes the largest float below 1: a move that stops short of v (or
    crosses it) never lands on v by rounding (in float32, θ = 0.99989998 moved by 10⁻⁴)."""
    angle = jnp.mod(s, 1.0).astype(dtype)
    return jnp.where(angle >= 1.0, jnp.asarray(below_one(dtype), dtype), angle)


def restrict(step, kinds, at_v, derived, held=None):
    """Restricted directions: the robots that keep the endpoint's node point stay; renormalize.

    ``step`` ``(C, D, 2, k)``, ``kinds`` ``(C, 2)``, ``at_v`` ``(C, 2, k)``. A robot at v of a
    j-point preimage stays there, and so does a robot of ``held`` ``(C, 2, k)`` (at a node
    point off v without a tie, the robots at d̃ = 1 exactly: for one robot the pole,
    :func:`~wedgejax.analysis._model.tie`). At a cross-center preimage the step of the
    follower of the tie, ``derived`` ``(C, 2, k)``, is derived from the leader's in
    :func:`move` (for two robots, B from A), so it does not count for the sup-norm, which is
    brought back to 1.
    """
    fixed = (kinds[..., None] == JPOINT) & at_v                       # (C, 2, k)
    if held is not None:
        fixed |= (kinds[..., None] == CROSS_CENTER) & held
    step = jnp.where(fixed[:, None], 0.0, step)
    norm = jnp.max(jnp.abs(jnp.where(derived[:, None], 0.0, step)), axis=(-2, -1),
                   keepdims=True)
    return step / jnp.where(norm > 0, norm, 1.0)


def _follow(s, s_new, kind, tie, q: float):
    """Restricted moves at a tie d̃₁ = d̃₂: the follower keeps its side and the tie, exactly
    (distances on the lattice of :func:`~wedgejax.analysis._model.tie`). Its distance to v
    changes (m_l + 1)/(m_f + 1) ≤ (k + 1)/2 times as much as the leader's, so such a move has
    length at most that factor times δ (for two robots at a cross-center preimage, α' = β'
    exactly and the factor is 1)."""
    leader, follower, c_l, c_f = (jnp.asarray(x)[..., None] for x in tie[:4])
    robots = lead(jnp.arange(s.shape[-1], dtype=jnp.int32), leader.ndim)
    lead_new = jnp.take_along_axis(s_new, leader, -1)
    unit_l, unit_f = c_f.astype(s.dtype) * q, c_l.astype(s.dtype) * q
    j = jnp.round(jnp.abs(lead_new) / unit_l)
    side = jnp.sign(jnp.take_along_axis(s, jnp.maximum(follower, 0), -1))
    on = (kind == CROSS_CENTER)[..., None] & (follower >= 0)
    s_new = jnp.where(on & (robots == leader), jnp.sign(lead_new) * j * unit_l, s_new)
    return jnp.where(on & (robots == follower), side * j * unit_f, s_new)


def _blocked(cfg: Config, s, s_new, new_circle, leaves):
    """Per robot pair (i < j): the motion may collide (:func:`move`); any pair blocks."""
    i, j = robot_pairs(s.shape[-1]).T

    def at(x, r):
        return x[..., r]

    gap = jnp.mod(at(cfg.angle, j) - at(cfg.angle, i) + 0.5, 1.0) - 0.5
    gap_new = gap + (at(s_new, j) - at(s, j)) - (at(s_new, i) - at(s, i))
    one_circle = (at(cfg.circle, i) == at(cfg.circle, j)) & (
        at(new_circle, i) == at(cfg.circle, i)) & (at(new_circle, j) == at(cfg.circle, j))
    touch = leaves | (s == 0) | (s_new == 0)
    blocked = (one_circle & (gap * gap_new <= 0)) | (at(touch, i) & at(touch, j))

    def behind(circ, pos, r, o):
        """Robot o on robot r's circle, on its side, nearer to v."""
        return (at(circ, o) == at(circ, r)) & (at(pos, o) * at(pos, r) > 0) \
            & (jnp.abs(at(pos, r)) > jnp.abs(at(pos, o)))

    for r, o in ((i, j), (j, i)):
        blocked |= at(leaves, r) & (behind(cfg.circle, s, r, o) | behind(new_circle, s_new, r, o))
    return jnp.any(blocked, axis=-1)


def move(cfg: Config, step, circle, delta, kind, restricted: bool, q: float, tie=None):
    """Move each robot by the signed length ``delta·step`` along Γ (a motion of length ≤ δ).

    A robot that leaves v or reaches/crosses it continues on ``circle`` (then θ' = s' mod 1 with
    s' its new signed position). Restricted: at a node point off v (``kind`` CROSS_CENTER) the
    follower of ``tie`` (:func:`~wedgejax.analysis._model.tie`, required then) stays on its
    side and keeps the tie d̃₁ = d̃₂ exactly, the distances rounded to multiples of ``q``
    (for two robots at a cross-center preimage: |s'_B| = |s'_A|, so α' = β' exactly).

    Returns ``(moved, leaves, blocked)``, ``leaves`` ``(..., k)`` True where a robot left,
    reached or crossed v, ``blocked`` ``(...)`` True where the motion (every robot at constant
    speed along its move) may collide, so that the perturbed pair is close in the metric but
    not along X (it is skipped). A pair of robots blocks when both are at v at some time; on
    one circle their order flips (a swap across the diagonal Δ); or one passing v enters or
    leaves a circle on the side where the other sits nearer to v.
    """
    s = _signed(cfg.angle)
    s_new = s + delta[..., None] * step
    if restricted:
        s_new = _follow(s, s_new, kind, tie, q)
    moved = s_new != s
    leaves = moved & ((s == 0) | (s * s_new <= 0))
    angle = _wrap(s_new, cfg.angle.dtype)
    new_circle = jnp.where(leaves, circle, cfg.circle)
    return Config(new_circle, angle), leaves, _blocked(cfg, s, s_new, new_circle, leaves)
