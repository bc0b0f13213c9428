"""What the analyzer asks the planner's model: validity, node points, domains, the jump set.

The verdict never uses any of this; the scores do (validity, endpoint kinds, domains, the
predicted set) and so do the restricted perturbations. Every question goes to the planner
(an :class:`~wedgejax.AbstractPlanner`), the same way for every planner and number of robots:
validity is :func:`~wedgejax.status`; node points ``planner.is_node_point``; domains
``planner.domain``; the declared jump set ``planner.jump_distance``. A function here that is
given a number of circles instead of a planner uses the default planner of that track and of
the Config's number of robots (:func:`~wedgejax.default_planner`).

Two things the interface does not say are computed here, from the geometry of Γ: the kind of
an endpoint (a robot at v, or another node point) and the ties d̃₁ = d̃₂ of the normalized
distances (:func:`tie`) that a restricted move keeps exactly.
"""

from __future__ import annotations

from typing import NamedTuple

import jax.numpy as jnp
import numpy as np

from .._jit import eager_jit
from .._space import Config, lead, status
from .._types import Array, Bool, Float, Int
from ..planners import AbstractPlanner, NetworkPlanner, default_planner, prepare
from ..tracks import Wedge
from ._options import CROSS_CENTER, GENERIC, JPOINT, AnalysisOptions, given

__all__ = ["robots_of", "planner_of", "resolve", "circles_of", "paper_planner", "status_of",
           "node_point", "endpoint_kind", "domain_of", "jump_distance_of", "tie", "Tie", "parse",
           "text"]


def robots_of(cfg: Config) -> int:
    """k, the number of robots of a Config (its last axis)."""
    return int(np.shape(cfg.angle)[-1])


def planner_of(planner: AbstractPlanner | int, cfg: Config) -> AbstractPlanner:
    """``planner`` itself, or for a number of circles the default planner of that wedge and of
    ``cfg``'s robots."""
    if isinstance(planner, AbstractPlanner):
        return planner
    return default_planner(Wedge(int(planner)), robots_of(cfg))


def resolve(planner: AbstractPlanner | None, n_circles: int | None = None,
            n_robots: int | None = None) -> AbstractPlanner:
    """The planner of a call: ``planner`` (the shorthands given must agree with it), else the
    default planner of n (default 3) and k (default 2) circles and robots.

    Raises:
        TypeError: ``planner`` is not a planner.
        ValueError: shorthands that differ from the planner's, bad sizes.
    """
    return AnalysisOptions(planner=planner, **given(n_circles=n_circles, n_robots=n_robots)
                           ).resolved_planner


def circles_of(planner: AbstractPlanner | None, n_circles: int | None = None,
               n_robots: int | None = None) -> int:
    """n of a call: the planner's (checked against the shorthands), else ``n_circles``
    (default 3), without building a default planner."""
    if planner is None:
        return 3 if n_circles is None else int(n_circles)
    return resolve(planner, n_circles, n_robots).track.n_circles


def paper_planner(planner: AbstractPlanner) -> bool:
    """Whether the analyzer's two-robot examples and draws are ``planner``'s.

    They are the paper's network planner's (and its subclasses'): its node points off v are
    the cross-center preimages α = β that the documented slices (``GENERIC_GOAL``,
    ``NODE_GOAL``), scaling pairs and the two-robot sampler target. Every other planner
    gets the k-robot ones, whose node points off v are the ties of the normalized distances of
    the graph planner. (Knowledge of the planners the interface does not carry.)
    """
    return isinstance(planner, NetworkPlanner)


def status_of(cfg: Config, n_circles: int) -> Int[Array, "*batch"]:
    """The :class:`~wedgejax.Status` code of each configuration (0 = valid), any k."""
    return status(cfg, n_circles)


@eager_jit(static_argnames=("planner",))
def node_point(cfg: Config, planner: AbstractPlanner | int) -> Bool[Array, "*batch"]:
    """``planner.is_node_point``: P lies on the set that separates the planner's domains (False
    for an invalid P)."""
    p = planner_of(planner, cfg)
    (cfg,) = prepare(p, False, cfg=cfg)
    return p.is_node_point(cfg)


@eager_jit(static_argnames=("planner",))
def endpoint_kind(cfg: Config, planner: AbstractPlanner | int) -> Int[Array, "*batch"]:
    """GENERIC, JPOINT (exactly one robot at v) or CROSS_CENTER (a node point otherwise: for
    the paper's planner a cross-center preimage, for the graph planner the preimage of a
    v-empty vertex of G)."""
    one_at_v = jnp.sum(cfg.angle == 0, axis=-1) == 1
    node = node_point(cfg, planner)
    return jnp.where(one_at_v, JPOINT, jnp.where(node, CROSS_CENTER, GENERIC)).astype(jnp.int32)


@eager_jit(static_argnames=("planner",))
def domain_of(start: Config, goal: Config, planner: AbstractPlanner | int
              ) -> Int[Array, "*batch"]:
    """``planner.domain``: the domain of each pair (for n ≥ 2, 0 = U', 1 = V', 2 = W'), −1
    for an invalid pair."""
    p = planner_of(planner, start)
    start, goal = prepare(p, False, start=start, goal=goal)
    return p.domain(start, goal)


def jump_distance_of(start: Config, goal: Config, planner: AbstractPlanner
                     ) -> Float[Array, "*batch 2"]:
    """``planner.jump_distance``: how far P_i (column 0) and P_f (column 1) are from the
    planner's declared jump set."""
    start, goal = prepare(planner, False, start=start, goal=goal)
    return planner.jump_distance(start, goal)


def _occupancy(cfg: Config, n_circles: int):
    """m + 1 per robot, m the robots off v on its circle (as in the normalized distance)."""
    off = cfg.angle > 0
    circles = lead(jnp.arange(n_circles, dtype=cfg.circle.dtype)[:, None], cfg.circle.ndim + 1)
    counts = jnp.sum((cfg.circle[..., None, :] == circles) & off[..., None, :], axis=-1)
    return jnp.take_along_axis(counts, jnp.clip(cfg.circle, 0, n_circles - 1), axis=-1) + 1


class Tie(NamedTuple):
    """The tie of the two least normalized distances of a configuration (:func:`tie`).

    Attributes:
        leader: the robot of least d̃ (lowest label on ties).
        follower: the robot of least d̃ among the others where it ties with the leader, −1
            where there is no tie.
        c_leader, c_follower: the integers c = (m + 1)/gcd of the two occupancies.
        held: bool ``(*batch, k)``, the robots at d̃ = 1 exactly where there is no tie.
    """

    leader: Int[Array, "*batch"]
    follower: Int[Array, "*batch"]
    c_leader: Int[Array, "*batch"]
    c_follower: Int[Array, "*batch"]
    held: Bool[Array, "*batch k"]


def tie(cfg: Config, n_circles: int) -> Tie:
    """The robots whose normalized distances d̃₁ = d̃₂ tie, for the restricted moves.

    d̃ = (m + 1)·min(θ, 1 − θ) for a robot off v on a circle holding m robots off v (0 at v).
    A node point off v of either default planner is such a tie (for two robots the
    cross-center preimages α = β, where B follows A) or, with no tie, has d̃₁ ≥ 1 (for one
    robot the pole); a restricted move keeps a tie exactly and holds the robots at d̃ = 1
    exactly, which any move towards v would take below 1.

    Returns :class:`Tie`, of shape ``(*batch,)`` but ``held``: distances to v
    ``j·c_follower·q`` (leader) and ``j·c_leader·q`` (follower) tie exactly in floating point
    (both d̃ equal (m_l + 1)(m_f + 1)·j·q/gcd).
    """
    k = robots_of(cfg)
    occupancy = _occupancy(cfg, n_circles)
    dist = jnp.minimum(cfg.angle, 1.0 - cfg.angle)
    d = jnp.where(cfg.angle > 0, occupancy.astype(cfg.angle.dtype) * dist, 0.0)
    leader = jnp.argmin(d, axis=-1).astype(jnp.int32)
    others = jnp.where(lead(jnp.arange(k, dtype=jnp.int32), leader.ndim + 1) == leader[..., None],
                       jnp.inf, d)
    follower = jnp.argmin(others, axis=-1).astype(jnp.int32)
    d1 = jnp.take_along_axis(d, leader[..., None], -1)[..., 0]
    d2 = jnp.take_along_axis(others, follower[..., None], -1)[..., 0]
    follower = jnp.where((d1 == d2) & (d1 > 0), follower, -1)
    m_l = jnp.take_along_axis(occupancy, leader[..., None], -1)[..., 0]
    m_f = jnp.take_along_axis(occupancy, jnp.maximum(follower, 0)[..., None], -1)[..., 0]
    g = jnp.gcd(m_l, m_f)
    held = (d == 1.0) & (follower < 0)[..., None]
    return Tie(leader, follower, m_l // g, m_f // g, held)


def parse(text: str) -> Config:
    """A configuration of k robots from text (:meth:`~wedgejax.Config.parse`)."""
    return Config.parse(text)


def text(cfg: Config) -> str:
    """One configuration as text, ``A=c:θ,B=c:θ,…`` with 6 significant digits
    (``str(Config)``)."""
    return str(cfg)
