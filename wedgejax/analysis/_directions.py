"""Perturbation directions of a pair: axis moves of each robot, then random moves."""

from __future__ import annotations

import dataclasses
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from .._types import Array, Float, Int
from ._options import AXIS_CIRCLES, AnalysisOptions

__all__ = ["Directions", "make_directions", "twins"]


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Directions:
    """Perturbation directions of pairs, per endpoint (P_i, P_f) and robot (A, B, …).

    Attributes:
        step: float ``(*batch, D, 2, k)`` signed length along Γ in units of δ (counterclockwise
            positive), sup-norm 1 over the perturbed entries, 0 elsewhere.
        circle: int32 ``(*batch, D, 2, k)`` circle a robot continues on when it leaves v or
            crosses it (it lands on the side given by the sign of its signed position).
    """

    step: Float[Array, "*batch D 2 k"]
    circle: Int[Array, "*batch D 2 k"]


def twins(options: AnalysisOptions, explicit: Directions | None = None) -> np.ndarray:
    """For each direction of :func:`make_directions`, its twin axis move, or −1.

    The twin of an axis move onto the k-th circle (k > 0) is the move of the same robot with
    the same sign onto the first circle: both land on the same configuration unless the robot
    leaves or crosses v. All −1 for ``explicit`` directions.

    Args:
        options: the analysis options (directions, axis circles, endpoints moved).
        explicit: explicit directions ``(D, 2, k)``, if any.

    Returns:
        int32 ``(D,)`` the index of each direction's twin, −1 where it has none.
    """
    if explicit is not None:
        return np.full(explicit.step.shape[-3], -1, np.int32)
    out = []
    for robot in range(options.n_robots * sum(options.mask)):   # the order of make_directions
        for k in range(options.axis_circles):
            for sign in range(2):
                out.append(2 * options.axis_circles * robot + sign if k else -1)
    return np.asarray(out + [-1] * options.directions, np.int32)


def make_directions(key, num_random: int = 4, n_circles: int = 3,
                    perturb: tuple[bool, bool] = (True, True), dtype: Any = None,
                    axis_circles: int = AXIS_CIRCLES, n_robots: int = 2) -> Directions:
    """Directions for one pair: axis moves of each robot alone, then ``num_random`` random moves.

    Axis moves: each robot of each perturbed endpoint by ±δ, landing (if it leaves or crosses
    v) on each of ``axis_circles`` distinct circles — consecutive from a uniform one. So a robot
    within δ of v is always carried across v onto ``axis_circles`` circles, and a robot at v
    enters each of them on either side. Random moves: u uniform in [−1, 1] for every robot of
    the perturbed endpoints, rescaled to max |u| = 1, circles uniform. One uniform draw of
    ``key``.

    Args:
        key: a PRNG key.
        num_random: the number of random moves.
        n_circles: the number n of circles.
        perturb: which endpoints ``(P_i, P_f)`` move.
        dtype: float dtype of the steps (default: JAX's default float).
        axis_circles: circles per robot of the axis moves.
        n_robots: the number k of robots.

    Returns:
        :class:`Directions` ``(D, 2, k)``,
        ``D = 2·k·axis_circles·(endpoints moved) + num_random``.

    Raises:
        ValueError: ``axis_circles`` outside 1 … ``n_circles``.
    """
    if not 1 <= axis_circles <= n_circles:
        raise ValueError(f"axis_circles must be in 1 … {n_circles}, got {axis_circles}")
    dtype = jnp.result_type(float) if dtype is None else dtype
    k = int(n_robots)
    draw = jax.random.uniform(key, (1 + 2 * num_random, 2, k), dtype)
    circles = jnp.minimum(jnp.floor(draw * n_circles), n_circles - 1).astype(jnp.int32)
    axis_steps, axis_circle = [], []
    for e in range(2):
        if not perturb[e]:
            continue
        for r in range(k):
            for j in range(axis_circles):
                for sign in (1.0, -1.0):
                    axis_steps.append(jnp.zeros((2, k), dtype).at[e, r].set(sign))
                    axis_circle.append(jnp.mod(circles[0] + j, n_circles))
    mask = jnp.asarray(perturb, dtype)[None, :, None]                # (1, endpoint, 1)
    u = (2.0 * draw[1:1 + num_random] - 1.0) * mask
    u = u / jnp.max(jnp.abs(u), axis=(-2, -1), keepdims=True)
    step = jnp.concatenate([jnp.stack(axis_steps), u]) if axis_steps else u
    circle = jnp.concatenate([jnp.stack(axis_circle), circles[1 + num_random:]]) \
        if axis_circle else circles[1 + num_random:]
    return Directions(step=step.astype(dtype), circle=circle)
