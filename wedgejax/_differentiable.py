"""Differentiable length functionals of plans and sampled paths (gradient-facing API).

Inside each domain of continuity the planned path depends smoothly on the endpoints'
angles and on t: :func:`~wedgejax.plan`, :func:`~wedgejax.sample`, :func:`~wedgejax.path_at` and
:func:`~wedgejax.plan_paths` compose with ``jax.grad`` with respect to the angles (and t); circle
indices are discrete and carry no gradient. Every functional here is NaN-safe: gradients are
finite for every valid input (``|x|`` and ``max`` at ties have finite one-sided derivatives,
divisions are double-where guarded), and invalid plans give NaN values (failure as data).

- travelled length of a plan: Σ_segments |Δθ_A| + |Δθ_B| (the planner's parameter);
- travelled length of a sampled path: Σ_k d_Γ(a_k, a_{k+1}) + d_Γ(b_k, b_{k+1}) (each robot on
  the geodesic of Γ between consecutive samples; a lower bound of the plan's length that
  converges to it as the sampling is refined);
- time at unit top speed: each robot moves at speed ≤ 1, so a segment on which both move linearly
  takes max(|Δθ_A|, |Δθ_B|); summed over segments (plan) or pieces (sampled path).

Each functional takes k robots: the sums and maxima run over all k robots (a
:class:`~wedgejax.Plan` of any planner, or a Config ``(*batch, K, k)``).
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

import jax
import jax.numpy as jnp
import numpy as np

from ._plan import Plan
from ._space import Config, check_int32, gamma_distance
from ._types import Array, ArrayLike, Float, Scalar, no_type_check

if TYPE_CHECKING:
    from ._routes import RoutePolicy
    from .planners import AbstractPlanner

__all__ = ["travelled_length", "plan_length", "time_at_unit_speed", "path_cost", "COSTS"]

COSTS = ("length", "time")
"""Cost functionals of :func:`path_cost`: travelled length or time at unit top speed."""


def _piece_lengths(paths: Config) -> Float[Array, "*batch P k"]:
    """Each robot's geodesic distance on Γ between consecutive samples: ``(*batch, K−1, k)``."""
    c, a = paths.circle, paths.angle
    return gamma_distance(c[..., :-1, :], a[..., :-1, :], c[..., 1:, :], a[..., 1:, :])


def travelled_length(paths: Config) -> Scalar:
    """Σ_j Σ_robots d_Γ(x_j, x_{j+1}) over a sampled path (for two robots
    Σ_j d_Γ(a_j, a_{j+1}) + d_Γ(b_j, b_{j+1})).

    Args:
        paths: sample lists ``(*batch, K, k)``.

    Returns:
        float ``(*batch,)``; NaN for a path with NaN samples.
    """
    return jnp.sum(_piece_lengths(paths), axis=(-2, -1))


def plan_length(p: Plan) -> Scalar:
    """Exact travelled length of a plan, Σ_segments Σ_robots |Δθ| (|Δθ_A| + |Δθ_B| for two).

    Args:
        p: plans of batch shape ``(*batch,)`` (:class:`~wedgejax.Plan`).

    Returns:
        float ``(*batch,)``; NaN for an invalid plan.
    """
    return p.length


@no_type_check
def time_at_unit_speed(x: Plan | Config) -> Scalar:
    """Duration at unit top speed: Σ max_robots |Δθ| over a plan's segments, or over a
    sampled path's pieces (geodesic distances on Γ).

    Args:
        x: plans of batch shape ``(*batch,)`` (a Plan), or sample lists
            ``(*batch, K, k)``.

    Returns:
        float ``(*batch,)``.

    Raises:
        TypeError: neither a Plan nor a Config.
    """
    if isinstance(x, Plan):
        steps = jnp.abs(x.end - x.start)
    elif isinstance(x, Config):
        steps = _piece_lengths(x)
    else:
        raise TypeError(f"expected a Plan or a Config, got {type(x).__name__}")
    return jnp.sum(jnp.max(steps, axis=-1), axis=-1)


def _broadcast(circle, angle):
    """Circles broadcast to the angles' shape (without a cast: dtype checks come after)."""
    if isinstance(circle, jax.Array):
        return jnp.broadcast_to(circle, jnp.broadcast_shapes(circle.shape, jnp.shape(angle)))
    circle = np.asarray(circle)
    return np.broadcast_to(circle, np.broadcast_shapes(circle.shape, np.shape(angle)))


def path_cost(start_angle: ArrayLike, goal_angle: ArrayLike, start_circle: ArrayLike,
              goal_circle: ArrayLike, n_circles: int | None = None,
              route: RoutePolicy | str | None = None, cost: str = "length", *,
              planner: AbstractPlanner | None = None) -> Scalar:
    """Cost of the plan from (start_circle, start_angle) to (goal_circle, goal_angle).

    Angles first, so ``jax.value_and_grad(path_cost, argnums=(0, 1))`` differentiates with respect
    to both endpoints' angles ``(*batch, k)``; circles are integer ``(*batch, k)`` (no gradient).
    k robots from the last axis, planned as :func:`~wedgejax.plan` plans them. Jit-compiled;
    invalid pairs give NaN. Concrete circles are checked before the kernel's ``jit``, which
    would narrow int64 to int32 with 64-bit mode off; inside a caller's ``jit`` they arrive
    narrowed already (:class:`~wedgejax.Config`).

    Args:
        start_angle: angles of P_i ``(*batch, k)`` (fractions of a turn).
        goal_angle: angles of P_f ``(*batch, k)``.
        start_circle: integer circles of P_i, broadcast against ``start_angle``.
        goal_circle: integer circles of P_f, broadcast against ``goal_angle``.
        n_circles: number of circles (static); default 3.
        route: route policy of the default two-robot planner (static).
        cost: ``"length"`` (:func:`plan_length`) or ``"time"`` (:func:`time_at_unit_speed`).
        planner: the planner (static); default :func:`~wedgejax.default_planner`.

    Returns:
        float ``(*batch,)``.

    Raises:
        ValueError: an unknown ``cost``, a ``route`` for k ≠ 2, start and goal with
            different k; a concrete circle outside int32, naming its entry.
    """
    check_int32(start_circle, "start_circle")
    check_int32(goal_circle, "goal_circle")
    return _path_cost_jit(start_angle, goal_angle, start_circle, goal_circle,
                          n_circles=n_circles, route=route, cost=cost, planner=planner)


@functools.partial(jax.jit, static_argnames=("n_circles", "route", "cost", "planner"))
def _path_cost_jit(start_angle, goal_angle, start_circle, goal_circle, n_circles, route, cost,
                   planner):
    """:func:`path_cost` as one kernel."""
    if cost not in COSTS:
        raise ValueError(f"cost must be one of {COSTS}, got {cost!r}")
    dtype = jnp.result_type(start_angle, goal_angle, float)
    start = Config.of(_broadcast(start_circle, start_angle), start_angle, dtype)
    goal = Config.of(_broadcast(goal_circle, goal_angle), goal_angle, dtype)
    from .planners import plan

    p = plan(start, goal, n_circles=n_circles, route=route, planner=planner)
    return plan_length(p) if cost == "length" else time_at_unit_speed(p)
