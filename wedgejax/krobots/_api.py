"""The k-robot names of the planning functions: the front door with the graph planner.

``plan_k(start, goal, n)`` is ``wedgejax.plan(start, goal, planner=GraphPlanner(Wedge(n), k))``
with k read from the Configs; the others alike. They run the graph planner for every k, two
robots included.
"""

from __future__ import annotations

from .._plan import Plan
from .._space import Config, count_robots
from .._types import Array, Bool, Float, Int

__all__ = ["KPlan", "plan_k", "sample_k", "path_at_k", "plan_paths_k", "domain_k",
           "is_vertex_k"]

KPlan = Plan
"""The plan type of every planner (:class:`wedgejax.Plan`), by its k-robot name."""


def _planner(n_circles: int, **configs: Config):
    from ..planners import GraphPlanner
    from ..tracks import Wedge

    return GraphPlanner(Wedge(n_circles), count_robots(**configs))


def plan_k(start: Config, goal: Config, n_circles: int = 3, *, check: bool = True,
           throw: bool = False) -> Plan:
    """:func:`wedgejax.plan` with the :class:`~wedgejax.GraphPlanner` of k robots.

    Args:
        start, goal: Configs ``(*batch, k)`` (batch shapes broadcast; k ≥ 1 from the last
            axis, the same for both).
        n_circles: n (static).
        check: validate concrete inputs eagerly.
        throw: also raise when some pair is invalid, inside ``jit`` too.

    Returns:
        A :class:`~wedgejax.Plan` of batch shape ``(*batch,)``.

    Raises:
        TypeError, ValueError: as :func:`wedgejax.plan`.
    """
    from ..planners import plan

    return plan(start, goal, planner=_planner(n_circles, start=start, goal=goal), check=check,
                throw=throw)


def sample_k(p: Plan, num_samples: int = 129) -> Config:
    """:func:`wedgejax.sample`."""
    from ..planners import sample

    return sample(p, num_samples)


def path_at_k(p: Plan, t: Float[Array, "*batch"] | float) -> Config:
    """:func:`wedgejax.path_at`."""
    from ..planners import path_at

    return path_at(p, t)


def plan_paths_k(start: Config, goal: Config, num_samples: int = 129, n_circles: int = 3, *,
                 check: bool = True, throw: bool = False) -> Config:
    """:func:`wedgejax.plan_paths` with the :class:`~wedgejax.GraphPlanner` of k robots."""
    from ..planners import plan_paths

    return plan_paths(start, goal, num_samples,
                      planner=_planner(n_circles, start=start, goal=goal), check=check,
                      throw=throw)


def domain_k(start: Config, goal: Config, n_circles: int = 3, *, check: bool = True
             ) -> Int[Array, "*batch"]:
    """:func:`wedgejax.domain` with the :class:`~wedgejax.GraphPlanner` of k robots."""
    from ..planners import domain

    return domain(start, goal, planner=_planner(n_circles, start=start, goal=goal),
                  check=check)


def is_vertex_k(cfg: Config, n_circles: int = 3, *, check: bool = True) -> Bool[Array, "*batch"]:
    """True where r(P) is a vertex of G: :func:`wedgejax.is_node_point` with the graph
    planner."""
    from ..planners import is_node_point

    return is_node_point(cfg, planner=_planner(n_circles, cfg=cfg), check=check)
