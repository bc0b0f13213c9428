"""Routes between the nodes of the network N, as strategies.

A route policy is a small frozen object (hashable: planners hold it as a static field) that
gives, for every two nodes of N, a fixed list of moves from one to the other. A fixed route per
pair of nodes is what continuity on each domain U', V', W' of the paper's planner needs: the
path between two nodes depends on the pair of nodes alone. Routes are computed elementwise in
closed form (:func:`route_moves`), so a planner needs no table whose size grows with n;
:func:`routes` builds the whole table for inspection.

- :class:`ShortestRoutes`: least travelled length in N, ties broken by the smallest sequence of
  move ids; optionally with counterclockwise moves only.
- :class:`ZigzagRoutes`: the paper's zigzag circle through every node (it exists for n = 3);
  for other n its ``fallback`` (shortest with counterclockwise moves only).
"""

from __future__ import annotations

import abc
import dataclasses
import functools
from typing import ClassVar

import numpy as np

from ._network import Network, network

__all__ = ["RoutePolicy", "ShortestRoutes", "ZigzagRoutes", "as_route", "default_route",
           "route_moves", "routes", "Route", "ROUTES"]


class RoutePolicy(abc.ABC):
    """A rule giving a fixed move list between every two nodes of N.

    Subclasses are frozen dataclasses with named parameters; they implement
    :meth:`max_moves` (the width L of every move list) and :meth:`moves`.
    """

    name: ClassVar[str]
    """A short name (``"shortest"``, ``"zigzag"``), used in messages and the CLI."""

    @abc.abstractmethod
    def max_moves(self, n_circles: int) -> int:
        """The width L ≥ 1 of the move lists on the network of ``n_circles`` circles."""

    @abc.abstractmethod
    def moves(self, xp, here, goal, net: Network):
        """Move ids ``(*batch, L)`` from nodes ``here`` to nodes ``goal`` (valid int32 indices
        of the same shape), padded with "stay at goal"; ``xp`` is numpy or jax.numpy."""

    def __str__(self) -> str:
        return self.name


@dataclasses.dataclass(frozen=True)
class ShortestRoutes(RoutePolicy):
    """The route of least travelled length in N; of several, the smallest sequence of move ids.

    At each node the route takes the smallest move id that stays on a shortest route to the
    goal (:func:`_next_hops`), so it is a fixed function of its two nodes.

    Attributes:
        counterclockwise_only: traverse edges forwards only (the moving robots' θ increase):
            where two semicircles join the same two nodes the forward move along the second is
            taken instead of the backward move along the first. Same lengths, other paths.
    """

    counterclockwise_only: bool = False
    name: ClassVar[str] = "shortest"

    def max_moves(self, n_circles: int) -> int:
        """n = 1: one move; n = 2: three; n ≥ 3: four. Two nodes are at most 2 apart in N
        (in travelled length) and a move is at least a semicircle of length ½."""
        return {1: 1, 2: 3}.get(n_circles, 4)

    def moves(self, xp, here, goal, net: Network):
        steps = []
        for _ in range(self.max_moves(net.n)):
            move, here = _next_hops(xp, here, goal, net.n, self.counterclockwise_only)
            steps.append(move)
        return xp.stack(steps, -1)


@dataclasses.dataclass(frozen=True)
class ZigzagRoutes(RoutePolicy):
    """Counterclockwise along the zigzag circle of N from the first node to the second.

    The zigzag circle (:meth:`Network.zigzag_cycle`) passes every node once; it closes into one
    cycle for n = 3 only (the paper's planner). On any other wedge the routes are those of
    ``fallback``.

    Attributes:
        fallback: the policy used where no zigzag circle exists.
    """

    fallback: RoutePolicy = ShortestRoutes(counterclockwise_only=True)
    name: ClassVar[str] = "zigzag"

    def max_moves(self, n_circles: int) -> int:
        """One move short of the whole circle (M − 1 moves for M nodes), or the fallback's."""
        net = network(n_circles)
        if net.zigzag_cycle() is None:
            return self.fallback.max_moves(n_circles)
        return net.num_nodes - 1

    def moves(self, xp, here, goal, net: Network):
        if net.zigzag_cycle() is None:
            return self.fallback.moves(xp, here, goal, net)
        return _zigzag_moves(xp, here, goal, net)


_BY_NAME: dict[str, RoutePolicy] = {"zigzag": ZigzagRoutes(), "shortest": ShortestRoutes()}
ROUTES = tuple(_BY_NAME)
"""The names a route may be given by: ``"zigzag"`` (:class:`ZigzagRoutes`) and ``"shortest"``
(:class:`ShortestRoutes`)."""


def default_route(n_circles: int) -> RoutePolicy:
    """The paper's zigzag for n = 3, the shortest routes otherwise.

    Args:
        n_circles: number of circles.

    Returns:
        ``ZigzagRoutes()`` or ``ShortestRoutes()``.
    """
    return ZigzagRoutes() if n_circles == 3 else ShortestRoutes()


def as_route(route: RoutePolicy | str | None, n_circles: int) -> RoutePolicy:
    """A route policy from a policy, one of the names :data:`ROUTES`, or None (the default).

    Raises:
        ValueError: an unknown name, or something that is not a policy.
    """
    if route is None:
        return default_route(n_circles)
    if isinstance(route, RoutePolicy):
        return route
    if isinstance(route, str) and route in _BY_NAME:
        return _BY_NAME[route]
    raise ValueError(f"route must be a RoutePolicy or one of {ROUTES}, got {route!r}")


@dataclasses.dataclass(frozen=True, eq=False)
class Route:
    """A fixed node-to-node route table.

    Attributes:
        policy: the name of the route policy (:attr:`RoutePolicy.name`).
        moves: int ``(M, M, L)`` move ids from node i to node f, padded with "stay at f".
        num_moves: int ``(M, M)`` number of real moves of each route.
        length: float ``(M, M)`` travelled length of each route.
    """

    policy: str
    moves: np.ndarray
    num_moves: np.ndarray
    length: np.ndarray

    @property
    def max_moves(self) -> int:
        """Width L of the table: the most moves of any route (at least 1)."""
        return self.moves.shape[-1]


def _namespace(*arrays):
    """jax.numpy when any argument is a JAX array or tracer, NumPy otherwise."""
    import jax
    import jax.numpy as jnp

    return jnp if any(isinstance(x, jax.Array) for x in arrays) else np



def _next_hops(xp, here, goal, n: int, counterclockwise_only: bool):
    """One step of the route from node ``here`` to node ``goal``: ``(move, next node)``.

    The route of least travelled length whose move ids form the smallest sequence takes, at
    each node, the smallest move id that stays on a shortest route to ``goal``. Distances on N
    (in halves): a semicircle of a border circle is 1, one of D(k) is 2; JA(k) is 2 from every
    JB, 4 from every other JA and 3 from every CC(i, ·) with i ≠ k (through JB of its B
    circle), and symmetrically for JB; CC(i, j) is 3 from JA(k ≠ i) and JB(k ≠ j), 2 from
    CC(i, ·) and CC(·, j) and 4 from the other cross centres. So the first move depends only on
    the kinds of the two nodes and on which of their circles agree. Move ids are those of
    :meth:`Network.move_table`: from JA(k) the border moves come first, by ascending circle of
    B, then D(k) (JB(k) alike, by the circle of A); from CC(i, j) the move to JA(i) comes
    before the one to JB(j). Where two semicircles join the same two nodes the smaller allowed
    id is taken: for CC → JA, CC → JB and JA(k) → JB(k) the backward move along the first
    semicircle (1 mod 4), or with counterclockwise moves only the forward move along the
    second (2 mod 4).
    """
    p = n * (n - 1)
    back = 2 if counterclockwise_only else 1       # move id of a return to a j-point, mod 4
    here_cc, goal_cc = here - 2 * n, goal - 2 * n
    row, col = here_cc // max(n - 1, 1), here_cc % max(n - 1, 1)
    x, y = row, col + (col >= row).astype(np.int32)    # CC(x, y) at ``here``
    g_row, g_col = goal_cc // max(n - 1, 1), goal_cc % max(n - 1, 1)
    gx = xp.where(goal < n, goal, g_row)           # circle of A at ``goal`` (JA, CC)
    gy = xp.where(goal < 2 * n, goal - n, g_col + (g_col >= g_row).astype(np.int32))  # of B
    k = xp.where(here < n, here, here - n)         # the circle of a j-point ``here``
    other = (k == 0).astype(np.int32)              # the smallest circle but k

    def cc(i, j):                                  # CC(i, j) - 2n, for i != j
        return i * (n - 1) + j - (j > i).astype(np.int32)

    # From JA(k): B enters circle y (to reach CC(·, y) or JB(y)), or the smallest other circle
    # (to reach another JA); where y = k, A leaves through D(k) instead.
    j = xp.where(goal < n, other, gy)
    from_ja = xp.where(j == k, 8 * p + 4 * k + back, 4 * cc(k, j))
    to_ja = xp.where(j == k, n + k, 2 * n + cc(k, j))
    # From JB(k), symmetrically for A.
    i = xp.where((goal >= n) & (goal < 2 * n), other, gx)
    from_jb = xp.where(i == k, 8 * p + 4 * k, 4 * p + 4 * cc(i, k))
    to_jb = xp.where(i == k, k, 2 * n + cc(i, k))
    # From CC(x, y): B returns to v (to JB(y)) for JB(y), for a JA(i) with i != x and for a
    # CC(·, y); A returns (to JA(x)) otherwise.
    to_b = (goal == n + y) | ((goal < n) & (gx != x)) | ((goal >= 2 * n) & (gy == y))
    from_cc = to_b.astype(np.int32) * (4 * p) + 4 * cc(x, y) + back
    to_cc = xp.where(to_b, n + y, x)
    move = xp.where(here < n, from_ja, xp.where(here < 2 * n, from_jb, from_cc))
    step = xp.where(here < n, to_ja, xp.where(here < 2 * n, to_jb, to_cc))
    stay = here == goal
    return xp.where(stay, 8 * p + 4 * n + goal, move), xp.where(stay, goal, step)


def _zigzag_moves(xp, node_i, node_f, net: Network):
    """Routes along the zigzag circle: ``(*batch, M - 1)`` moves, padded with stays."""
    cycle = net.zigzag_cycle()
    if cycle is None:
        raise ValueError(f"the zigzag rule does not close into one cycle for n = {net.n}")
    m = net.num_nodes
    hops = np.array([net.edge_between(cycle[k], cycle[(k + 1) % m], ccw_only=True)
                     for k in range(m)], np.int32)
    where = np.argsort(np.array(cycle)).astype(np.int32)        # position of each node
    pos_i, pos_f = xp.asarray(where)[node_i], xp.asarray(where)[node_f]
    steps = (pos_f - pos_i) % m
    k = xp.arange(m - 1, dtype=np.int32).reshape((1,) * pos_i.ndim + (m - 1,))
    hop = xp.asarray(hops)[(pos_i[..., None] + k) % m]
    return xp.where(k < steps[..., None], hop, 2 * net.num_edges + node_f[..., None])


def route_moves(node_i, node_f, n_circles: int, policy: RoutePolicy | str = "zigzag"):
    """The moves of the routes of ``policy`` from nodes ``node_i`` to nodes ``node_f``.

    Computed elementwise in closed form (no table), with NumPy for NumPy input and inside
    ``jit`` for JAX input.

    Args:
        node_i, node_f: integer node indices of :func:`~wedgejax.network` ``(n_circles)``;
            their batch shapes broadcast together.
        n_circles: number of circles (static).
        policy: a :class:`RoutePolicy` or one of the names :data:`ROUTES`.

    Returns:
        int32 ``(*batch, L)`` move ids (:meth:`~wedgejax.Network.move_table`), the route
        followed by "stay at node_f" moves; ``L`` is ``policy.max_moves(n_circles)``. A node
        outside ``[0, num_nodes)`` gives moves −1 (traced input) or raises (concrete input).

    Raises:
        ValueError: unknown policy, bad ``n_circles``, or a concrete node index out of range.
        TypeError: node indices that are not integers.
    """
    net = network(n_circles)
    policy = as_route(policy, net.n)
    xp = _namespace(node_i, node_f)
    node_i, node_f = xp.asarray(node_i), xp.asarray(node_f)
    for name, x in (("node_i", node_i), ("node_f", node_f)):
        if not np.issubdtype(x.dtype, np.integer):
            raise TypeError(f"{name} must hold integer node indices, got dtype {x.dtype}")
        if xp is np and x.size and not ((x >= 0) & (x < net.num_nodes)).all():
            bad = tuple(np.argwhere((x < 0) | (x >= net.num_nodes))[0].tolist())
            where = f"[{', '.join(map(str, bad))}]" if bad else ""
            raise ValueError(f"{name}{where} = {x[bad]} is not a node index in "
                             f"[0, {net.num_nodes})")
    shape = xp.broadcast_shapes(node_i.shape, node_f.shape)
    here = xp.broadcast_to(node_i, shape).astype(np.int32)
    goal = xp.broadcast_to(node_f, shape).astype(np.int32)
    moves = policy.moves(xp, here, goal, net)
    ok = (xp.broadcast_to((node_i >= 0) & (node_i < net.num_nodes), shape)
          & xp.broadcast_to((node_f >= 0) & (node_f < net.num_nodes), shape))
    return xp.where(ok[..., None], moves, -1).astype(np.int32)


def _table_rows(sources, n: int, policy: RoutePolicy):
    """Rows of the route table: moves, number of moves and twice the length of each route."""
    net = network(n)
    xp = _namespace(sources)
    moves = route_moves(sources[:, None], xp.arange(net.num_nodes, dtype=np.int32), n, policy)
    twice = np.concatenate([np.repeat(2 * net.edge_length, 2), np.zeros(net.num_nodes)])
    counts = (moves < 2 * net.num_edges).sum(-1, dtype=np.int32)
    return moves, counts, xp.asarray(twice.astype(np.int32))[moves].sum(-1, dtype=np.int32)


@functools.cache
def _compiled_rows(n: int, policy: RoutePolicy):
    """:func:`_table_rows`, compiled (for large tables)."""
    import jax

    return jax.jit(functools.partial(_table_rows, n=n, policy=policy))


def routes(n_circles: int, policy: RoutePolicy | str = "zigzag") -> Route:
    """The route table of ``policy`` between every two nodes (cached).

    The table holds :func:`route_moves` for all ``M²`` pairs of nodes, so its size grows as
    n⁴; the planner does not build it, it evaluates :func:`route_moves` per pair.

    Args:
        n_circles: number of circles of the wedge, ≥ 1.
        policy: a :class:`RoutePolicy` or one of the names :data:`ROUTES`.

    Returns:
        The :class:`Route` with ``moves`` int32 ``(M, M, L)``, ``num_moves`` int32 ``(M, M)``
        and ``length`` float ``(M, M)``.

    Raises:
        ValueError: unknown policy or bad ``n_circles``.
    """
    net = network(n_circles)
    return _routes(net.n, as_route(policy, net.n))


@functools.cache
def _routes(n: int, policy: RoutePolicy) -> Route:
    net = network(n)
    m = net.num_nodes
    moves = np.empty((m, m, policy.max_moves(n)), np.int32)
    counts, lengths = np.empty((m, m), np.int32), np.empty((m, m))
    big = m * m > 1 << 20                           # large tables: a compiled row kernel
    rows = max(1, (1 << (20 if big else 14)) // m)
    for lo in range(0, m, rows):
        sources = np.arange(lo, lo + rows, dtype=np.int32) % m      # the last block wraps
        block = _compiled_rows(n, policy)(sources) if big else _table_rows(sources, n, policy)
        moves[lo:lo + rows], counts[lo:lo + rows], twice = (np.asarray(x)[:m - lo] for x in block)
        lengths[lo:lo + rows] = twice * 0.5           # lengths are multiples of ½: exact
    return Route(policy.name, moves, counts, lengths)
