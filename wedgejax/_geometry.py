"""Path geometry of sample lists: the lifted continuous path, its exact clearance, regularity.

A :class:`~wedgejax.Config` ``(*batch, K, k)`` of k robots is read as the path that, between
samples j and j+1 (a *piece*), moves each robot along the geodesic of Γ at constant speed, all
robots on one parameter s ∈ [0, 1]. In *lifted* coordinates u ∈ ℝ (θ = u mod 1) with the
sample's circle label fixed, a robot's piece is

- same label c: the segment u_k → u_{k+1} on circle c (it may pass v and stay on c);
- labels c ≠ c': u_k → m_k on c, then m_k → u_{k+1} on c', where the integer m_k is v. The
  robot changes circle only there, at v.

:func:`lift` chooses u and m_k so that each part is the geodesic (length ≤ ½); the sample list
is *regular* when every part is shorter than ½ (then the geodesic is unique).

Between the *events* (s = 0, 1, a robot at v) each robot sits on one circle and moves linearly
in u. On different circles the separation δ(u_A) + δ(u_B) is then concave; on one circle it is
dist(u_A − u_B, ℤ), zero exactly when u_A − u_B passes an integer. So the minimum over a piece is
the minimum at the events, or 0 if u_A − u_B passes an integer between two events on a common
circle (:func:`path_clearance`). For k robots the clearance of a piece is the least of the
k(k − 1)/2 pairs' (+∞ for one robot).
"""

from __future__ import annotations

from typing import NamedTuple

import jax.numpy as jnp

from ._jit import eager_jit
from ._space import Config, robot_pairs, safe_divide
from ._types import Array, Float, Host

__all__ = ["Lift", "lift", "path_clearance", "is_regular"]


class Lift(NamedTuple):
    """Lifted coordinates of a sample list (see the module docstring).

    u: ``(*b, K, k)`` with u ≡ θ (mod 1); circle: ``(*b, K, k)`` labels; via: ``(*b, K−1, k)`` the
    integer m_j (lifted v) of a switching piece; switch: ``(*b, K−1, k)`` the labels differ.
    """

    u: Array
    circle: Host
    via: Array
    switch: Array


def _wrap(x: Host) -> Host:
    """x − round(x) ∈ [−½, ½]: signed distance from x to the nearest integer."""
    return x - jnp.round(x)


@eager_jit()
def lift(paths: Config) -> Lift:
    """Lift a sample list: geodesic increments, a switching robot through the nearest v.

    Same label: u_{k+1} = u_k + w(θ_{k+1} − θ_k); labels differ: m_k = u_k − w(θ_k),
    u_{k+1} = m_k + w(θ_{k+1}), with w(x) = x − round(x). So u_0 = θ_0 and u is a cumulative sum.

    Args:
        paths: sample lists ``(*batch, K, k)``.

    Returns:
        :class:`Lift` with ``u``, ``circle`` ``(*batch, K, k)`` and ``via``, ``switch``
        ``(*batch, K − 1, k)``.
    """
    theta, circle = paths.angle, paths.circle
    switch = circle[..., 1:, :] != circle[..., :-1, :]
    w0, w1 = _wrap(theta[..., :-1, :]), _wrap(theta[..., 1:, :])
    step = jnp.where(switch, w1 - w0, _wrap(theta[..., 1:, :] - theta[..., :-1, :]))
    u = jnp.concatenate([theta[..., :1, :], theta[..., :1, :] + jnp.cumsum(step, axis=-2)], -2)
    via = jnp.round(u[..., :-1, :] - w0)                    # an integer up to rounding of u
    return Lift(u, circle, via, switch)


def _signed_parts(lf: Lift) -> tuple[Array, Array]:
    """Signed lifted displacement of each robot's parts (first, second): ``(*b, K−1, 2)``."""
    u0, u1 = lf.u[..., :-1, :], lf.u[..., 1:, :]
    q0 = jnp.where(lf.switch, lf.via - u0, u1 - u0)
    q1 = jnp.where(lf.switch, u1 - lf.via, 0.0)
    return q0, q1


def _parts(lf: Lift) -> tuple[Array, Array]:
    """Part lengths (first, second) of each robot's piece: ``(*b, K−1, 2)`` each."""
    q0, q1 = _signed_parts(lf)
    return jnp.abs(q0), jnp.abs(q1)


def _piece_clearance(lf: Lift) -> Float[Array, "*b P"]:
    """Exact minimum separation over each piece (module docstring): ``(*b, K−1)``, the least
    over every pair of robots (+∞ for one robot)."""
    pairs = robot_pairs(lf.u.shape[-1])
    # Each field (..., k) → (P, ..., 2): the pairs on a leading axis, robots (i, j) last.
    by_pair = Lift(*(jnp.moveaxis(jnp.asarray(x)[..., pairs], -2, 0) for x in lf))
    return jnp.min(_pair_clearance(by_pair), axis=0, initial=jnp.inf)


def _pair_clearance(lf: Lift) -> Float[Array, "*b P"]:
    """:func:`_piece_clearance` of two robots."""
    u0, u1 = lf.u[..., :-1, :], lf.u[..., 1:, :]
    c0, c1 = lf.circle[..., :-1, :], lf.circle[..., 1:, :]
    p0, p1 = _parts(lf)
    ell = p0 + p1
    # Each robot is at v at most once inside a piece: a switching robot at s = p0/ℓ, a robot on
    # one circle where u passes the integer nearest its midpoint (its part is at most ½ long).
    s_switch = safe_divide(p0, ell)
    s_cross = safe_divide(jnp.round(0.5 * (u0 + u1)) - u0, u1 - u0)
    crosses = (s_cross >= 0) & (s_cross <= 1)
    s_v = jnp.where(lf.switch, s_switch, jnp.where(crosses, s_cross, 0.0))
    lo, hi = jnp.min(s_v, axis=-1), jnp.max(s_v, axis=-1)
    events = jnp.stack([jnp.zeros_like(lo), lo, hi, jnp.ones_like(lo)], -1)   # (*b, P, 4)
    mids = 0.5 * (events[..., :-1] + events[..., 1:])

    def robot(r: int) -> tuple[Array, Array]:
        """Lifted coordinate at the events and circle on the sub-intervals of robot r."""
        a, b, m, q0 = u0[..., r, None], u1[..., r, None], lf.via[..., r, None], p0[..., r, None]
        sw, first, second = lf.switch[..., r, None], c0[..., r, None], c1[..., r, None]
        d = events * ell[..., r, None]
        bent = jnp.where(d <= q0, a + jnp.sign(m - a) * d, m + jnp.sign(b - m) * (d - q0))
        lifted = jnp.where(sw, bent, a + events * (b - a))
        circle = jnp.where(sw & (mids > s_switch[..., r, None]), second, first)
        return lifted, circle

    (ua, ca), (ub, cb) = robot(0), robot(1)
    gap = ua - ub
    # Circles at the events: the sub-interval's circle after it (the last: before it); a robot
    # at v has both, and both separation formulas agree there.
    same = jnp.concatenate([ca == cb, (ca == cb)[..., -1:]], -1)
    sep = jnp.where(same, jnp.abs(_wrap(gap)), jnp.abs(_wrap(ua)) + jnp.abs(_wrap(ub)))
    passes = (ca == cb) & (jnp.floor(gap[..., :-1]) != jnp.floor(gap[..., 1:]))
    return jnp.where(jnp.any(passes, axis=-1), 0.0, jnp.min(sep, axis=-1))


def path_clearance(paths: Config) -> Float[Array, "*batch P"]:
    """Exact minimum separation of the robots over each piece of a sample list.

    Pieces are geodesic on Γ for each robot (module docstring); for k robots the least
    separation of any two of them (+∞ for one robot).

    Args:
        paths: sample lists ``(*batch, K, k)``.

    Returns:
        float ``(*batch, K − 1)``: the clearance of each piece, 0 where it collides.
    """
    return _piece_clearance(lift(paths))


@eager_jit()
def is_regular(paths: Config) -> Array:
    """True where every robot's every part is shorter than ½ (geodesics unique).

    Args:
        paths: sample lists ``(*batch, K, k)``.

    Returns:
        bool ``(*batch,)``.
    """
    p0, p1 = _parts(lift(paths))
    return jnp.all(jnp.maximum(p0, p1) < 0.5, axis=(-2, -1))
