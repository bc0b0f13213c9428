"""The planner interface: what every planner of k robots on a track implements."""

from __future__ import annotations

import abc
from typing import ClassVar

import jax.numpy as jnp

from .._plan import Plan
from .._space import Config
from .._steps import times
from .._types import Array, Bool, Float, Int
from ..tracks import Wedge

__all__ = ["AbstractPlanner"]


class AbstractPlanner(abc.ABC):
    """A motion planner for ``robots`` robots on ``track``, continuous on finitely many domains.

    A planner is a frozen dataclass (hashable): the public functions (:func:`wedgejax.plan`,
    :func:`wedgejax.plan_paths`, …) take it as a static argument, so ``jit`` compiles once per
    planner. Its methods are pure and traceable; they take Configs that have been through the
    one front door (shapes ``(*batch, k)`` broadcast together, int32 circles, float angles) and
    mark invalid pairs by a :class:`~wedgejax.Status` code instead of raising.

    A subclass implements :meth:`plan` (the segments of each path) and :meth:`domain`, and
    says where it may be discontinuous (:meth:`may_jump`); the others have defaults written
    in terms of these.

    Attributes:
        track: the track the robots move on.
        robots: the number k ≥ 1 of robots.
    """

    track: Wedge
    robots: int

    name: ClassVar[str]
    """A short name for messages and tables."""

    cpu_options: ClassVar[bool] = False
    """Whether eager calls compile this planner's kernels with the XLA:CPU options of
    :mod:`wedgejax._jit` (faster, and bitwise neutral only where a test checks it); otherwise
    plain ``jax.jit``."""

    @property
    @abc.abstractmethod
    def domain_names(self) -> tuple[str, ...]:
        """The names of the domains of continuity, by :meth:`domain` number."""

    # -- what a planner implements -----------------------------------------------------------

    @abc.abstractmethod
    def plan(self, start: Config, goal: Config) -> Plan:
        """The plans from ``start`` to ``goal``: segments, domain, status (traceable)."""

    def domain(self, start: Config, goal: Config) -> Int[Array, "*batch"]:
        """The domain of continuity of each pair (−1 for an invalid pair)."""
        return self.plan(start, goal).domain

    @abc.abstractmethod
    def is_node_point(self, cfg: Config) -> Bool[Array, "*batch"]:
        """True where ``cfg`` lies on the set that separates the domains (False if invalid)."""

    @abc.abstractmethod
    def jump_distance(self, start: Config, goal: Config) -> Float[Array, "*batch 2"]:
        """How far each endpoint is from the declared jump set J ⊂ X × X.

        Column 0: the least distance P_i must move (P_f fixed) to reach J; column 1 the same
        for P_f. 0 on J, ``inf`` where moving that endpoint alone never reaches it. Off J the
        planner promises continuity; the analyzer tests it against J at its resolution δ
        (a pair whose perturbed endpoint is within δ of J may jump).
        """

    def may_jump(self, start: Config, goal: Config) -> Bool[Array, "*batch"]:
        """The declared jump set J: True where the path may be discontinuous in (P_i, P_f)."""
        return jnp.any(self.jump_distance(start, goal) == 0, axis=-1)

    @abc.abstractmethod
    def explain(self, p: Plan) -> list[str]:
        """Sentences describing one (unbatched, valid) plan, step by step."""

    # -- defaults ------------------------------------------------------------------------------

    def evaluate(self, p: Plan, t: Float[Array, "*#batch K"]) -> Config:
        """Positions ``(*batch, K, k)`` at fractions ``t`` of each path's travelled length.

        Exact P_i at t = 0 and P_f at t = 1; NaN angles and circle −1 for an invalid plan.
        """
        from ..krobots._planner import _evaluate

        return _evaluate(p, t)

    def sample(self, p: Plan, num_samples: int) -> Config:
        """The paths sampled at t = j/(K − 1), ``(*batch, K, k)``."""
        t = jnp.broadcast_to(times(num_samples, p.start.dtype), (*p.shape, num_samples))
        return self.evaluate(p, t)

    def paths(self, start: Config, goal: Config, num_samples: int
              ) -> tuple[Config, Int[Array, "*batch"]]:
        """The sampled paths of :meth:`sample` of :meth:`plan`, and the status codes."""
        p = self.plan(start, goal)
        return self.sample(p, num_samples), p.status

    def length(self, p: Plan) -> Float[Array, "*batch"]:
        """The travelled length of each path: Σ over segments and robots of |Δθ|."""
        return jnp.sum(jnp.abs(p.end - p.start), axis=(-2, -1))

    def check_pairs(self, p: Plan, start: Config, goal: Config) -> None:  # noqa: B027
        """Eagerly, after planning valid configurations: raise for a pair the planner refuses
        (for instance start and goal in different components). Default: nothing."""
