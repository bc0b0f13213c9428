"""The graph G onto which Conf_k(∨ₙ S¹) deformation-retracts, as tables.

G is Świątkowski's graph of the one essential vertex v of Γ = ∨ₙ S¹:

- a *v-empty vertex* is a combinatorial type with every robot on a circle: on each circle the
  robots in a linear order (by θ ∈ (0, 1)); a circle holding m robots places its j-th robot at
  the canonical slot θ = j/(m + 1), j = 1 … m;
- a *v-vertex* has one robot r at v and the others placed likewise;
- an *edge* leaves the v-vertex (r at v, the others' type σ) into one of the 2n half-edges at v:
  r enters circle c first (small θ, side 0) or last (θ near 1, side 1), and the m robots already
  on c slide from the slots j/(m + 1) to those of m + 1 robots. In X every robot moves linearly
  in θ along an edge; the robots on the other circles stay.

Counts: V = k!·C(k+n−1, n−1) + k·(k−1)!·C(k+n−2, n−1), E = 2n·k·(k−1)!·C(k+n−2, n−1), and
b₁(G) = E − V + b₀. Vertex ids are given by a ranking of the combinatorial type (the Lehmer code
of the robots' order read circle by circle, and the colex rank of the circles' robot counts),
computed from a configuration in O(k²) elementwise operations by :func:`vertex_index`, with
NumPy (building the tables) or JAX (the planner).
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
import math

import jax
import numpy as np

from .._space import lead

__all__ = ["Graph", "graph", "vertex_index", "count_vertices", "count_edges",
           "MAX_VERTICES"]

MAX_VERTICES = 4_000_000
"""The largest graph :func:`graph` builds (its tables take about 100 bytes per vertex and
robot)."""


def count_vertices(n_circles: int, n_robots: int) -> int:
    """V = k!·C(k+n−1, n−1) + k·(k−1)!·C(k+n−2, n−1) (v-empty vertices, then v-vertices)."""
    n, k = n_circles, n_robots
    return math.factorial(k) * math.comb(k + n - 1, n - 1) + _num_v_vertices(n, k)


def _num_v_vertices(n: int, k: int) -> int:
    return k * math.factorial(k - 1) * math.comb(k + n - 2, n - 1)


def count_edges(n_circles: int, n_robots: int) -> int:
    """E = 2n · (number of v-vertices): each v-vertex has one edge per half-edge at v."""
    return 2 * n_circles * _num_v_vertices(n_circles, n_robots)


@dataclasses.dataclass(frozen=True, eq=False)
class Graph:
    """The graph G of k robots on the wedge of n circles (NumPy tables; V vertices, E edges).

    Attributes:
        n_circles, n_robots: n and k.
        vertex_circle: int32 ``(V, k)`` circle of each robot (−1 for the robot at v).
        vertex_angle: float64 ``(V, k)`` canonical angle of each robot (0 at v).
        vertex_at_v: int32 ``(V,)`` the robot at v, or −1 (ids below ``num_empty`` are v-empty).
        edge_vertices: int32 ``(E, 2)`` (v-vertex, v-empty vertex) of each edge; edge
            ``2n·(w − num_empty) + 2c + side`` leaves v-vertex ``w`` into circle ``c``.
        edge_robot, edge_circle, edge_side: int32 ``(E,)`` the robot that leaves v, the circle
            it enters and the side (0 first, 1 last).
        edge_circles: int32 ``(E, k)`` circle of each robot along the edge.
        edge_start, edge_end: float64 ``(E, k)`` angles at the v-vertex end (the moving robot
            at 0 for side 0, at 1.0 = v reached from above for side 1) and at the v-empty end;
            each robot moves linearly in θ between them.
        edge_length: float64 ``(E,)`` travelled length Σ_robots |Δθ|.
        num_components: b₀(G), computed from the edges.
    """

    n_circles: int
    n_robots: int
    vertex_circle: np.ndarray
    vertex_angle: np.ndarray
    vertex_at_v: np.ndarray
    edge_vertices: np.ndarray
    edge_robot: np.ndarray
    edge_circle: np.ndarray
    edge_side: np.ndarray
    edge_circles: np.ndarray
    edge_start: np.ndarray
    edge_end: np.ndarray
    edge_length: np.ndarray
    num_components: int

    @property
    def num_vertices(self) -> int:
        return len(self.vertex_at_v)

    @property
    def num_edges(self) -> int:
        return len(self.edge_robot)

    @property
    def num_empty(self) -> int:
        """Number of v-empty vertices (they come first)."""
        return self.num_vertices - _num_v_vertices(self.n_circles, self.n_robots)

    @property
    def betti_number(self) -> int:
        """b₁(G) = E − V + b₀."""
        return self.num_edges - self.num_vertices + self.num_components


RANK_CAP = int(np.iinfo(np.int32).max)
"""Entries of :func:`rank_tables` saturate here (2³¹ − 1): the entries that a ranking reads are
at most the number of vertices (:data:`MAX_VERTICES`), the others need not be exact."""


@functools.cache
def rank_tables(n_circles: int, n_robots: int) -> tuple[np.ndarray, np.ndarray]:
    """Factorials 0! … k! and binomials C(a, b), a < k + n, b < n, as int64 tables, each
    entry saturated at :data:`RANK_CAP`.

    The colex rank of the circles' counts reads C(a, b) with a − b < k only, each term at most
    the rank itself, below C(k + n − 1, n − 1) ≤ V; the permutation rank reads j! ≤ (k − 1)!
    < V. So the saturated tables rank exactly, fit int32 (the JAX ranking) and never hold
    the binomials beyond 2⁶³ of k + n ≥ 68.
    """
    fact = np.array([min(math.factorial(i), RANK_CAP) for i in range(n_robots + 1)], np.int64)
    binom = np.zeros((n_robots + n_circles, n_circles), np.int64)
    binom[:, 0] = 1
    for a in range(1, n_robots + n_circles):          # Pascal's rule, saturating: exact below
        binom[a, 1:] = np.minimum(binom[a - 1, :-1] + binom[a - 1, 1:], RANK_CAP)
    return fact, binom


def _rank(circle, angle, active, n: int, xp, fact, binom):
    """(Lehmer rank of the active robots' order, colex rank of the circles' counts).

    The order sorts robots by (circle, θ); robots are compared by label among the active ones.
    """
    k = circle.shape[-1]
    ca, cb = circle[..., :, None], circle[..., None, :]
    before = (ca < cb) | ((ca == cb) & (angle[..., :, None] < angle[..., None, :]))
    both = active[..., :, None] & active[..., None, :]
    pos = xp.sum(before & both, axis=-2)                          # position among the active
    count = xp.sum(active, axis=-1)
    lower = np.tril(np.ones((k, k), bool), -1)                     # [a, b]: b < a
    later = pos[..., None, :] > pos[..., :, None]                  # [a, b]: pos_b > pos_a
    lehmer = xp.sum(lead(lower, later.ndim) & later & both, axis=-1)
    weight = fact[xp.clip(count[..., None] - 1 - pos, 0, k)]
    rank_perm = xp.sum(xp.where(active, lehmer * weight, 0), axis=-1)
    circles = lead(np.arange(n)[:, None], circle.ndim + 1)
    on = active[..., None, :] & (circle[..., None, :] == circles)
    prefix = xp.cumsum(xp.sum(on, axis=-1), axis=-1)[..., : n - 1]
    bars = prefix + lead(np.arange(n - 1), prefix.ndim)
    rank_comp = xp.sum(binom[bars, lead(np.arange(1, n), bars.ndim)], axis=-1)
    return rank_perm, rank_comp


def vertex_index(circle, angle, removed, n_circles: int, xp=np):
    """The vertex id of a combinatorial type (NumPy or JAX, batched).

    Args:
        circle: int ``(*batch, k)`` circles; angle: float ``(*batch, k)`` angles in (0, 1)
            (only their order on each circle matters).
        removed: int ``(*batch,)`` the robot at v (its circle and angle are ignored), or −1.
        n_circles: n (static).
        xp: ``numpy`` or ``jax.numpy``.

    Returns:
        int ``(*batch,)`` the id in :func:`graph` of the vertex of that type.

    Raises:
        ValueError: a graph with more than 2³¹ − 1 vertices (its ids do not fit int32).
    """
    n, k = n_circles, circle.shape[-1]
    vertices = count_vertices(n, k)
    if vertices > RANK_CAP:
        raise ValueError(f"the graph of {k} robots on {n} circles has {vertices:,} vertices: "
                         "its vertex ids do not fit int32")
    fact, binom = rank_tables(n, k)
    fact, binom = xp.asarray(fact), xp.asarray(binom)
    if xp is not np:
        fact, binom = fact.astype(xp.int32), binom.astype(xp.int32)
    # Integer ranks only: index tables (int64 in NumPy) meet int32 circles; promoting integers
    # to the wider one is exact, so this one computation allows it under strict promotion.
    with jax.numpy_dtype_promotion("standard"):
        active = lead(np.arange(k), removed.ndim + 1) != removed[..., None]
        rank_perm, rank_comp = _rank(circle, angle, active, n, xp, fact, binom)
        num_empty = math.factorial(k) * math.comb(k + n - 1, n - 1)
        block = math.comb(k + n - 2, n - 1)
        empty_id = rank_perm * math.comb(k + n - 1, n - 1) + rank_comp
        v_id = (num_empty + removed * (math.factorial(k - 1) * block) + rank_perm * block
                + rank_comp)
        ids = xp.where(removed < 0, empty_id, v_id)
    return ids if xp is np else ids.astype(xp.int32)


def _types(labels: tuple[int, ...], n: int, k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every type of the robots ``labels`` on the n circles: (circle, slot, counts).

    Returns int arrays ``(T, k)`` (circle, 1-based slot; −1 and 0 for robots not in
    ``labels``) and ``(T, n)`` robots per circle, T = len(labels)!·C(len + n − 1, n − 1).
    """
    m = len(labels)
    orders = list(itertools.permutations(labels))
    perms = np.array(orders, np.int64).reshape(len(orders), m)
    combos = list(itertools.combinations(range(m + n - 1), n - 1))
    bars = np.array(combos, np.int64).reshape(len(combos), n - 1)
    ends = np.concatenate([bars - np.arange(n - 1), np.full((len(bars), 1), m)], axis=1)
    counts = np.diff(np.concatenate([np.zeros((len(bars), 1), np.int64), ends], 1), axis=1)
    p, c = np.repeat(perms, len(bars), 0), np.tile(counts, (len(perms), 1))
    starts = np.cumsum(c, axis=1) - c                                    # (T, n)
    position = np.arange(m)
    on = np.sum(np.cumsum(c, axis=1)[:, None, :] <= position[None, :, None], axis=-1)
    circle = np.full((len(p), k), -1, np.int64)
    slot = np.zeros((len(p), k), np.int64)
    rows = np.arange(len(p))[:, None]
    circle[rows, p] = on
    slot[rows, p] = position[None, :] - np.take_along_axis(starts, on, axis=1) + 1
    return circle, slot, c


def _angles(circle, slot, counts) -> np.ndarray:
    """Canonical angles j/(m + 1) (0 for a robot at v, circle −1)."""
    m = np.take_along_axis(counts, np.maximum(circle, 0), axis=1)
    return np.where(circle >= 0, slot / (m + 1.0), 0.0)


def _check_sizes(n_circles, n_robots) -> tuple[int, int]:
    for name, value in (("n_circles", n_circles), ("n_robots", n_robots)):
        if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {value!r}")
    size = count_vertices(int(n_circles), int(n_robots))
    if size > MAX_VERTICES:
        raise ValueError(f"the graph of {n_robots} robots on {n_circles} circles has {size:,} "
                         f"vertices, more than MAX_VERTICES = {MAX_VERTICES:,}")
    return int(n_circles), int(n_robots)


def _vertex_tables(n: int, k: int):
    """(circle, slot, counts, at_v) of every vertex, in id order (v-empty first)."""
    parts = [(*_types(tuple(range(k)), n, k), -1)]
    parts += [(*_types(tuple(i for i in range(k) if i != r), n, k), r) for r in range(k)]
    circle = np.concatenate([p[0] for p in parts])
    slot = np.concatenate([p[1] for p in parts])
    counts = np.concatenate([p[2] for p in parts])
    at_v = np.concatenate([np.full(len(p[0]), p[3], np.int64) for p in parts])
    ids = vertex_index(circle, slot.astype(np.float64), at_v, n)
    order = np.empty_like(ids)
    order[ids] = np.arange(len(ids))
    if not np.array_equal(np.sort(ids), np.arange(len(ids))):
        raise AssertionError("vertex ranking is not a bijection")
    return circle[order], slot[order], counts[order], at_v[order]


def graph(n_circles: int, n_robots: int) -> Graph:
    """The graph G of ``n_robots`` robots on the wedge of ``n_circles`` circles (cached).

    Args:
        n_circles: n ≥ 1.
        n_robots: k ≥ 1 (k = 1 gives Γ itself, subdivided at its poles).

    Returns:
        The :class:`Graph`, built vectorized (k = 5, n = 5: 23,520 vertices, 84,000 edges).

    Raises:
        ValueError: for sizes that are not integers ≥ 1, or beyond :data:`MAX_VERTICES`.
    """
    return _graph(*_check_sizes(n_circles, n_robots))


@functools.cache
def _graph(n: int, k: int) -> Graph:
    circle, slot, counts, at_v = _vertex_tables(n, k)
    angle = _angles(circle, slot, counts)
    num_empty = len(at_v) - _num_v_vertices(n, k)
    w = np.repeat(np.arange(num_empty, len(at_v)), 2 * n)
    c = np.tile(np.repeat(np.arange(n), 2), len(at_v) - num_empty)
    side = np.tile(np.arange(2), n * (len(at_v) - num_empty))
    robot = at_v[w]
    rows = np.arange(len(w))
    u_circle, u_slot = circle[w].copy(), slot[w].copy()
    u_counts = counts[w].copy()
    u_slot += ((u_circle == c[:, None]) & (side[:, None] == 0))
    u_slot[rows, robot] = np.where(side == 0, 1, u_counts[rows, c] + 1)
    u_circle[rows, robot] = c
    u_counts[rows, c] += 1
    u = vertex_index(u_circle, u_slot.astype(np.float64), np.full(len(w), -1), n)
    if not np.array_equal(at_v[u], np.full(len(u), -1)):
        raise AssertionError("an edge must end at a v-empty vertex")
    start = angle[w].copy()
    start[rows, robot] = side.astype(np.float64)
    end = _angles(u_circle, u_slot, u_counts)
    return Graph(
        n_circles=n, n_robots=k,
        vertex_circle=circle.astype(np.int32), vertex_angle=angle,
        vertex_at_v=at_v.astype(np.int32),
        edge_vertices=np.stack([w, u], 1).astype(np.int32), edge_robot=robot.astype(np.int32),
        edge_circle=c.astype(np.int32), edge_side=side.astype(np.int32),
        edge_circles=u_circle.astype(np.int32), edge_start=start, edge_end=end,
        edge_length=np.abs(end - start).sum(1), num_components=_components(len(at_v), w, u))


def _components(num_vertices: int, a: np.ndarray, b: np.ndarray) -> int:
    """Number of connected components of the graph with edges a[i] — b[i]."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    adjacency = coo_matrix((np.ones(len(a)), (a, b)), shape=(num_vertices, num_vertices))
    return int(connected_components(adjacency, directed=False)[0])
