"""One plan type for every planner: a fixed-size list of segments per pair (a pytree)."""

from __future__ import annotations

import dataclasses
import typing
from typing import TYPE_CHECKING, Any

import jax
import jax.numpy as jnp

from ._space import Config
from ._status import Status
from ._types import Array, Bool, Float, Int

if TYPE_CHECKING:
    from .planners import AbstractPlanner

__all__ = ["Plan"]


# Not checked by jaxtyping's import hook: JAX rebuilds this pytree through __init__ with
# non-array leaves (vmap axes, tree_map results).
@typing.no_type_check
@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Plan:
    """A batch of planned paths of k robots, each a list of S segments (a pytree).

    Within a segment every robot moves linearly in θ on one circle without crossing v; a
    robot changes circle only at v, between segments. The path is parametrized by travelled
    length (Σ over robots of |Δθ|, summed over segments).

    Attributes:
        circle: int32 ``(*batch, S, k)`` the circle of each robot on each segment.
        start: float ``(*batch, S, k)`` angles at the start of each segment.
        end: float ``(*batch, S, k)`` angles at the end (θ = 1 means v reached from above).
        step: int32 ``(*batch, S)`` the step of the algorithm each segment belongs to
            (``PRELIMINARY`` … ``FINAL``).
        domain: int32 ``(*batch,)`` the planner's domain of continuity of the pair
            (:meth:`AbstractPlanner.domain`), −1 for an invalid pair.
        nodes: int32 ``(*batch, 2)`` where the main step starts and ends: chain nodes
            CN_i, CN_f of the network N (the paper's planner; −1 for one circle) or vertices
            u_i, u_f of the graph G (the graph planner).
        states: int32 ``(*batch, 2)`` what r(P_i) and r(P_f) are: for the paper's planner
            NODE 0, CROSS 1, DIAGONAL 2; for the graph planner 0 a vertex of G, 1 inside an
            edge.
        status: int32 ``(*batch,)`` :class:`Status` code, 0 for a valid pair. An invalid pair
            has NaN angles and samples to NaN angles and circle −1.
        planner: the planner that made the plan (static).
    """

    circle: Int[Array, "*batch S k"]
    start: Float[Array, "*batch S k"]
    end: Float[Array, "*batch S k"]
    step: Int[Array, "*batch S"]
    domain: Int[Array, "*batch"]
    nodes: Int[Array, "*batch 2"]
    states: Int[Array, "*batch 2"]
    status: Int[Array, "*batch"]
    planner: AbstractPlanner = dataclasses.field(metadata={"static": True})

    @property
    def valid(self) -> Bool[Array, "*batch"]:
        """True for a valid pair (``status == 0``)."""
        return self.status == Status.OK

    @property
    def shape(self) -> tuple[int, ...]:
        """The batch shape."""
        return tuple(self.status.shape)

    @property
    def robots(self) -> int:
        """The number k of robots."""
        return self.planner.robots

    @property
    def n_circles(self) -> int:
        """The number of circles of the track."""
        return self.planner.track.n_circles

    @property
    def vertices(self) -> Int[Array, "*batch 2"]:
        """``nodes``, by the graph planner's name for them (u_i, u_f)."""
        return self.nodes

    @property
    def segment_length(self) -> Float[Array, "*batch S"]:
        """Travelled length Σ_robots |Δθ| of each segment."""
        return jnp.sum(jnp.abs(self.end - self.start), axis=-1)

    @property
    def length(self) -> Float[Array, "*batch"]:
        """Total travelled length of the path."""
        return self.planner.length(self)

    @property
    def start_config(self) -> Config:
        """P_i."""
        return Config(self.circle[..., 0, :], self.start[..., 0, :])

    @property
    def goal_config(self) -> Config:
        """P_f."""
        return Config(self.circle[..., -1, :], jnp.mod(self.end[..., -1, :], 1.0))

    def __getitem__(self, index: Any) -> Plan:
        """The plans at ``index`` of the batch (``plan[i]``, ``plan[i, j]``, ``plan[mask]``)."""
        index = index if isinstance(index, tuple) else (index,)
        if len(index) > len(self.shape) and Ellipsis not in index:
            raise IndexError(f"too many indices for a plan of batch shape {self.shape}")
        return jax.tree_util.tree_map(lambda x: x[(*index, Ellipsis)], self)
