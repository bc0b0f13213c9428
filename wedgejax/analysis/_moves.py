"""Moving configurations along Γ: the perturbation moves of the analyzer and their validity.

A robot's signed position along its circle is θ on the first half and θ − 1 on the second, so
v is at 0 and a move by a signed length changes it linearly. A move whose motion could collide
is *blocked*: close in the metric of X × X, such a pair is not close along X.
"""

from __future__ import annotations

import jax.numpy as jnp

from .._planner import is_node_point
from .._space import Config
from .._types import Array, Int
from ._options import CROSS_CENTER, GENERIC, JPOINT

__all__ = ["endpoint_kind", "restrict", "move"]


def _signed(angle):
    """Signed position along the circle: θ on the first half, θ − 1 on the second (v at 0)."""
    return jnp.where(angle <= 0.5, angle, angle - 1.0)


def endpoint_kind(cfg: Config, n_circles: int) -> Int[Array, "*batch"]:
    """GENERIC, JPOINT (exactly one robot at v) or CROSS_CENTER (a node point otherwise)."""
    at_v = cfg.angle == 0
    one_at_v = at_v[..., 0] ^ at_v[..., 1]
    node = is_node_point(cfg, n_circles)
    return jnp.where(one_at_v, JPOINT, jnp.where(node, CROSS_CENTER, GENERIC)).astype(jnp.int32)


def restrict(step, kinds, at_v):
    """Restricted directions: a robot at v of a j-point preimage stays there; renormalize.

    ``step`` ``(C, D, 2, 2)``, ``kinds`` ``(C, 2)``, ``at_v`` ``(C, 2, 2)``. At a cross-center
    preimage B's step is derived from A's in :func:`move`, so only A's entry counts for the
    sup-norm, which is brought back to 1.
    """
    fixed = (kinds[..., None] == JPOINT) & at_v                       # (C, 2, 2)
    step = jnp.where(fixed[:, None], 0.0, step)
    derived = (kinds[..., None] == CROSS_CENTER) & (jnp.arange(2) == 1)
    norm = jnp.max(jnp.abs(jnp.where(derived[:, None], 0.0, step)), axis=(-2, -1),
                   keepdims=True)
    return step / jnp.where(norm > 0, norm, 1.0)


def move(cfg: Config, step, circle, delta, kind, restricted: bool, q: float):
    """Move each robot by the signed length ``delta·step`` along Γ (a motion of length ≤ δ).

    A robot that leaves v or reaches/crosses it continues on ``circle`` (then θ' = s' mod 1 with
    s' its new signed position). Restricted: at a cross-center preimage B stays on its side
    with |s'_B| = |s'_A|, rounded to a multiple of ``q`` so that α' = β' exactly.

    Returns ``(moved, leaves, blocked)``, ``leaves`` ``(..., 2)`` True where a robot left,
    reached or crossed v, ``blocked`` ``(...)`` True where the motion (both robots at constant
    speed along their moves) may collide, so that the perturbed pair is close in the metric but
    not along X (it is skipped): both robots are at v at some time; on one circle their order
    flips (a swap across the diagonal Δ); or a robot passing v enters or leaves a circle on the
    side where the other robot sits nearer to v.
    """
    s = _signed(cfg.angle)
    s_new = s + delta[..., None] * step
    if restricted:
        a = jnp.round(jnp.abs(s_new[..., 0]) / q) * q
        cc = jnp.stack([jnp.sign(s_new[..., 0]) * a, jnp.sign(s[..., 1]) * a], -1)
        s_new = jnp.where((kind == CROSS_CENTER)[..., None], cc, s_new)
    moved = s_new != s
    leaves = moved & ((s == 0) | (s * s_new <= 0))
    angle = jnp.mod(s_new, 1.0)
    angle = jnp.where(angle >= 1.0, 0.0, angle).astype(cfg.angle.dtype)
    new_circle = jnp.where(leaves, circle, cfg.circle)
    gap = jnp.mod(cfg.angle[..., 1] - cfg.angle[..., 0] + 0.5, 1.0) - 0.5
    gap_new = gap + (s_new[..., 1] - s[..., 1]) - (s_new[..., 0] - s[..., 0])
    one_circle = (cfg.circle[..., 0] == cfg.circle[..., 1]) & jnp.all(
        new_circle == cfg.circle, -1)
    touch = leaves | (s == 0) | (s_new == 0)
    blocked = (one_circle & (gap * gap_new <= 0)) | (touch[..., 0] & touch[..., 1])

    def behind(circ, pos, r):
        """The other robot on robot r's circle, on its side, nearer to v."""
        o = 1 - r
        return (circ[..., o] == circ[..., r]) & (pos[..., o] * pos[..., r] > 0) \
            & (jnp.abs(pos[..., r]) > jnp.abs(pos[..., o]))

    for r in range(2):
        blocked |= leaves[..., r] & (behind(cfg.circle, s, r) | behind(new_circle, s_new, r))
    return Config(new_circle, angle), leaves, blocked
