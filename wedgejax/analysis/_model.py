"""What the analyzer needs to know of the planner's model, for k robots.

The verdict never uses any of this; the scores do (validity, endpoint kinds, domains) and so do
the restricted perturbations. k = 2 is the paper's planner: its validity
(:func:`~wedgejax.status`), node points (:func:`~wedgejax.is_node_point`) and domains
(:func:`~wedgejax.domain`). Any other k is :mod:`wedgejax.krobots`: validity
:func:`~wedgejax.krobots.status_k`, and an endpoint is a node point when r(P) is a vertex of the
graph G, i.e. when the parameter s of :func:`~wedgejax.krobots.locate` is 0 (a robot at v) or 1
(a v-empty vertex: the two least normalized distances d̃₁ = d̃₂ tie, or d̃₁ ≥ 1). The domain of
a pair counts its node points, as :func:`~wedgejax.krobots.domain_k` does for n ≥ 2, computed
here from ``locate`` alone (without planning).
"""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np

from .._jit import eager_jit
from .._space import Config, status
from .._types import Array, Int
from ..krobots import format_k, locate, parse_k, status_k
from ..planners import domain, is_node_point
from ._options import CROSS_CENTER, GENERIC, JPOINT

__all__ = ["robots_of", "status_of", "node_point", "endpoint_kind", "domain_of", "tie",
           "parse", "text"]


def robots_of(cfg: Config) -> int:
    """k, the number of robots (the last axis)."""
    return int(np.shape(cfg.angle)[-1])


def status_of(cfg: Config, n_circles: int) -> Int[Array, "*batch"]:
    """The :class:`~wedgejax.Status` code of each configuration (0 = valid)."""
    return status(cfg, n_circles) if robots_of(cfg) == 2 else status_k(cfg, n_circles)


@eager_jit(static_argnames=("n_circles",))
def node_point(cfg: Config, n_circles: int):
    """True where r(P) is a node of the planner's graph (module docstring), for valid P."""
    if robots_of(cfg) == 2:
        return is_node_point(cfg, n_circles)
    _, s = locate(cfg, n_circles)
    return (s == 0) | (s == 1)


@eager_jit(static_argnames=("n_circles",))
def endpoint_kind(cfg: Config, n_circles: int) -> Int[Array, "*batch"]:
    """GENERIC, JPOINT (exactly one robot at v) or CROSS_CENTER (a node point otherwise:
    for k = 2 a cross-center preimage, for other k the preimage of a v-empty vertex)."""
    one_at_v = jnp.sum(cfg.angle == 0, axis=-1) == 1
    node = node_point(cfg, n_circles)
    return jnp.where(one_at_v, JPOINT, jnp.where(node, CROSS_CENTER, GENERIC)).astype(jnp.int32)


@eager_jit(static_argnames=("n_circles",))
def domain_of(start: Config, goal: Config, n_circles: int) -> Int[Array, "*batch"]:
    """0 = U', 1 = V', 2 = W' (how many endpoints are node points), −1 for an invalid pair."""
    if robots_of(start) == 2:
        return domain(start, goal, n_circles, check=False)
    ok = (status_k(start, n_circles) == 0) & (status_k(goal, n_circles) == 0)
    count = (node_point(start, n_circles).astype(jnp.int32)
             + node_point(goal, n_circles).astype(jnp.int32))
    return jnp.where(ok, count, -1).astype(jnp.int32)


def _occupancy(cfg: Config, n_circles: int):
    """m + 1 per robot, m the robots off v on its circle (as in the normalized distance)."""
    off = cfg.angle > 0
    circles = jnp.arange(n_circles, dtype=cfg.circle.dtype)[:, None]
    counts = jnp.sum((cfg.circle[..., None, :] == circles) & off[..., None, :], axis=-1)
    return jnp.take_along_axis(counts, jnp.clip(cfg.circle, 0, n_circles - 1), axis=-1) + 1


def tie(cfg: Config, n_circles: int):
    """The robots whose normalized distances d̃₁ = d̃₂ tie (k ≠ 2), for the restricted moves.

    Returns ``(leader, follower, c_leader, c_follower)`` of shape ``(*batch,)``: the robot of
    least d̃ (lowest label on ties), the robot of least d̃ among the others where it ties with
    it (−1 where there is no tie), and the integers c = (m + 1)/gcd of the two occupancies:
    distances to v ``j·c_follower·q`` (leader) and ``j·c_leader·q`` (follower) tie exactly in
    floating point (both d̃ equal (m_l + 1)(m_f + 1)·j·q/gcd).
    """
    k = robots_of(cfg)
    occupancy = _occupancy(cfg, n_circles)
    dist = jnp.minimum(cfg.angle, 1.0 - cfg.angle)
    d = jnp.where(cfg.angle > 0, occupancy.astype(cfg.angle.dtype) * dist, 0.0)
    leader = jnp.argmin(d, axis=-1).astype(jnp.int32)
    others = jnp.where(jnp.arange(k) == leader[..., None], jnp.inf, d)
    follower = jnp.argmin(others, axis=-1).astype(jnp.int32)
    d1 = jnp.take_along_axis(d, leader[..., None], -1)[..., 0]
    d2 = jnp.take_along_axis(others, follower[..., None], -1)[..., 0]
    follower = jnp.where((d1 == d2) & (d1 > 0), follower, -1)
    m_l = jnp.take_along_axis(occupancy, leader[..., None], -1)[..., 0]
    m_f = jnp.take_along_axis(occupancy, jnp.maximum(follower, 0)[..., None], -1)[..., 0]
    g = jnp.gcd(m_l, m_f)
    return leader, follower, m_l // g, m_f // g


def parse(text: str) -> Config:
    """A configuration from text: :meth:`~wedgejax.Config.parse` for two robots, else
    :func:`~wedgejax.krobots.parse_k`."""
    return Config.parse(text) if text.count("=") == 2 else parse_k(text)


def text(cfg: Config) -> str:
    """One configuration as text (``str(Config)`` for two robots, else ``format_k``)."""
    return str(cfg) if robots_of(cfg) == 2 else format_k(cfg, digits=6)
