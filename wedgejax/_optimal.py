"""Reference shortest collision-free paths in X by graph search (Dijkstra on a fine grid).

Metric: travelled length |Δθ_A| + |Δθ_B| (each robot's arc length on Γ, summed), the planner's
metric. The discretization Γ_R of Γ has the vertex v and the points (c, q/R),
q = 1 … R−1, of every circle c; its edges join neighbours on a circle (v is the neighbour of q = 1
and q = R−1 of every circle, the identifications at θ = 0 / 1 where a robot may switch circle).
The graph on X:

- vertices: pairs (a, b) of distinct points of Γ_R (the removed diagonal, (v, v) included, is
  deleted) — the n² squares of the flat picture, R × R grid each, glued at θ = 0 / 1;
- edges: each robot moves along one edge of Γ_R or stays, not both stay (8 neighbours inside a
  square), cost = the number of moving robots / R, i.e. |Δθ_A| + |Δθ_B|;
- an edge is removed when it ends on the diagonal or swaps the robots along one edge of Γ_R
  (they would meet halfway); no other linear move between grid points meets the diagonal.

The exact endpoints are joined to the 4 grid corners of their cell (each robot to either end of
the edge of Γ_R it lies on), and to each other by one geodesic piece, wherever that straight move
is collision-free (checked exactly by :func:`~wedgejax._geometry.path_clearance`). Every edge is
therefore a collision-free path in X: ``optimal_length`` is the length of a real path, never
below the infimum L* of the lengths of paths from P_i to P_f.

**Discretization error** (:func:`discretization_bound`, checked by the tests): in the L1 metric a
path that is monotone per robot between grid points costs on the grid exactly what it costs in X
(8-neighbour moves of cost |Δx| + |Δy| are exact for monotone pieces), so the grid loses only
(i) at each endpoint, where a robot may first have to reach the corner on the wrong side of its
cell (≤ 2/R per robot and endpoint, 8/R in all), and (ii) in each manoeuvre where a robot steps
off v by ε → 0 to let the other pass (the swap (A=1:θ, B=2:θ) → (A=2:θ, B=1:θ) needs one; on the
grid ε = 1/R, costing 2/R). Allowing two such manoeuvres gives L* ≤ ``optimal_length`` ≤
L* + 12/R. This is an argument, not a proof for every pair; the tests compare it against a
finer grid.
"""

from __future__ import annotations

import dataclasses
import functools

import jax
import jax.numpy as jnp
import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from ._differentiable import travelled_length
from ._geometry import is_regular, path_clearance
from ._space import Config, count_robots, validate
from ._types import Array, ArrayLike

__all__ = ["optimal_length", "optimal_path", "discretization_bound", "Grid", "grid"]


_UNUSED = 1e9
"""Cost of a link slot that is not an edge (no real path comes near it)."""


def discretization_bound(resolution: int) -> float:
    """The bound 12/R on ``optimal_length − L*`` (module docstring).

    Args:
        resolution: grid points per circle R.

    Returns:
        12 / R.
    """
    return 12.0 / resolution


@dataclasses.dataclass(frozen=True, eq=False)
class Grid:
    """The graph on X at resolution R (module docstring), as NumPy/SciPy data.

    Attributes:
        n, resolution: number of circles, grid points per circle (R).
        circle, angle: ``(G,)`` circle and angle of each point of Γ_R (index 0 is v).
        graph: CSR ``(G² + 1) × (G² + 1)`` edge costs; vertex a·G + b is the pair (a, b); the last
            vertex is the source of every query, its row the 4 links to the start's corners
            (overwritten in place by each query).
    """

    n: int
    resolution: int
    circle: np.ndarray
    angle: np.ndarray
    graph: sp.csr_matrix

    @property
    def size(self) -> int:
        return len(self.angle)

    def point(self, circle: np.ndarray, q: np.ndarray) -> np.ndarray:
        """Index in Γ_R of the point q/R on ``circle`` (q = 0 or R is v)."""
        r = self.resolution
        q = np.asarray(q)
        return np.where((q % r) == 0, 0, 1 + np.asarray(circle) * (r - 1) + q - 1)


@functools.lru_cache(maxsize=4)
def grid(n_circles: int = 3, resolution: int = 64) -> Grid:
    """Build (cached) the graph on X for ``n_circles`` circles at ``resolution`` R ≥ 2.

    Args:
        n_circles: number of circles n ≥ 1.
        resolution: grid points per circle R ≥ 2.

    Returns:
        The :class:`Grid` (G = 1 + n(R − 1) points of Γ_R).

    Raises:
        ValueError: n < 1 or R < 2.
    """
    n, r = int(n_circles), int(resolution)
    if n < 1 or r < 2:
        raise ValueError(f"need n_circles >= 1 and resolution >= 2, got {n_circles}, {resolution}")
    size = 1 + n * (r - 1)
    circle = np.concatenate([[0], np.repeat(np.arange(n), r - 1)])
    angle = np.concatenate([[0.0], np.tile(np.arange(1, r) / r, n)])
    proto = Grid(n, r, circle, angle, sp.csr_matrix((1, 1)))
    # Moves of one robot on Γ_R: along the edge q → q ± 1 of a circle (both directions), or stay.
    c, q = np.repeat(np.arange(n), r), np.tile(np.arange(r), n)
    lo, hi = proto.point(c, q), proto.point(c, q + 1)
    frm = np.concatenate([lo, hi, np.arange(size)])
    to = np.concatenate([hi, lo, np.arange(size)])
    cost = np.concatenate([np.full(2 * n * r, 1.0 / r), np.zeros(size)])
    # Both robots at once: every pair of single-robot moves.
    fa, fb = np.meshgrid(frm, frm, indexing="ij")
    ta, tb = np.meshgrid(to, to, indexing="ij")
    w = (cost[:, None] + cost[None, :]).ravel()
    fa, fb, ta, tb = fa.ravel(), fb.ravel(), ta.ravel(), tb.ravel()
    keep = (w > 0) & (fa != fb) & (ta != tb) & ~((ta == fb) & (tb == fa))
    rows, cols = fa[keep] * size + fb[keep], ta[keep] * size + tb[keep]
    source = size * size
    # The source's row: 4 link slots, written by each query (placeholders until then).
    rows = np.concatenate([rows, np.full(4, source)])
    cols = np.concatenate([cols, np.arange(4)])
    weights = np.concatenate([w[keep], np.full(4, _UNUSED)])
    graph = sp.csr_matrix((weights, (rows, cols)), shape=(source + 1, source + 1))
    return dataclasses.replace(proto, graph=graph)


def _corners(g: Grid, cfg: Config) -> tuple[np.ndarray, np.ndarray, Config]:
    """The 4 grid corners of each configuration's cell (each robot at either end of its edge of
    Γ_R): vertex ids ``(*b, 4)``, whether the corner is off the diagonal, and the corner
    configurations ``Config (*b, 4, 2)`` (the robots' circles kept)."""
    r = g.resolution
    angle, circle = np.asarray(cfg.angle, np.float64), np.asarray(cfg.circle)
    q = np.floor(angle * r).astype(np.int64)                           # (*b, 2)
    ia, ib = np.meshgrid([0, 1], [0, 1], indexing="ij")
    qa, qb = q[..., 0, None] + ia.ravel(), q[..., 1, None] + ib.ravel()   # (*b, 4)
    pa, pb = g.point(circle[..., 0, None], qa), g.point(circle[..., 1, None], qb)
    corner_angle = np.mod(np.stack([qa, qb], -1) / r, 1.0)
    corner = Config(np.broadcast_to(circle[..., None, :], corner_angle.shape), corner_angle)
    return pa * g.size + pb, pa != pb, corner


@jax.jit
def _piece(start: Config, end: Config) -> tuple[Array, Array]:
    """Length and feasibility (collision-free, regular) of the geodesic piece start → end."""
    pair = Config(jnp.stack([start.circle, end.circle], -2),
                  jnp.stack([start.angle, end.angle], -2))
    return travelled_length(pair), (path_clearance(pair)[..., 0] > 0) & is_regular(pair)


def _links(pairs: list[tuple[Config, Config]]) -> list[tuple[np.ndarray, np.ndarray]]:
    """:func:`_piece` in float64 for NumPy (start, end) configurations that broadcast together.

    All pairs go through one call, padded to a power of two, so that few shapes are compiled.
    """
    shapes = [np.broadcast_shapes(np.shape(a.angle), np.shape(b.angle)) for a, b in pairs]
    sizes = [int(np.prod(shape[:-1])) for shape in shapes]
    total = sum(sizes)
    padded = max(64, 1 << (total - 1).bit_length())

    def flat(index: int, field: str) -> np.ndarray:
        return np.concatenate([
            np.broadcast_to(getattr(pair[index], field), shape).reshape(-1, 2)
            for pair, shape in zip(pairs, shapes, strict=True)]
            + [np.broadcast_to(getattr(pairs[0][index], field).reshape(-1, 2)[:1],
                               (padded - total, 2))])

    ends = [Config(flat(i, "circle").astype(np.int32), flat(i, "angle").astype(np.float64))
            for i in (0, 1)]
    with jax.enable_x64(True):
        length, ok = (np.asarray(x) for x in _piece(*ends))
    cuts = np.cumsum([0, *sizes])
    return [(length[lo:hi].reshape(shape[:-1]), ok[lo:hi].reshape(shape[:-1]))
            for lo, hi, shape in zip(cuts[:-1], cuts[1:], shapes, strict=True)]


@dataclasses.dataclass(frozen=True)
class _Links:
    """The links of each pair's exact endpoints: to the start's corners (``src``), from the
    goal's corners (``dst``), and the direct piece; ids, lengths, feasibility ``(B, 4)``, ``(B,)``.
    """

    src: np.ndarray
    src_len: np.ndarray
    src_ok: np.ndarray
    dst: np.ndarray
    dst_len: np.ndarray
    dst_ok: np.ndarray
    direct_len: np.ndarray
    direct_ok: np.ndarray


def _endpoint_links(g: Grid, start: Config, goal: Config) -> _Links:
    """Links for flat batches ``(B, 2)`` of starts and goals, computed all at once."""
    src, src_off, src_corner = _corners(g, start)
    dst, dst_off, dst_corner = _corners(g, goal)

    def one(c: Config) -> Config:
        return Config(c.circle[:, None], c.angle[:, None])

    (src_len, src_ok), (dst_len, dst_ok), (direct_len, direct_ok) = _links(
        [(one(start), src_corner), (dst_corner, one(goal)), (start, goal)])
    return _Links(src, src_len, src_ok & src_off, dst, dst_len, dst_ok & dst_off,
                  direct_len, direct_ok)


def _search(g: Grid, links: _Links, i: int, want_path: bool, upper: float = np.inf):
    """Shortest path for pair ``i``: ``(length, vertex ids or None)``.

    Dijkstra from the source vertex, whose row holds the start's 4 links with an offset of 1
    (subtracted after; a link of length 0 stays an edge, infeasible links cost ``_UNUSED``).
    The search stops at the direct piece's length (only shorter grid paths matter) and at
    ``upper`` + :func:`discretization_bound`, beyond which the grid optimum cannot lie when
    ``upper`` ≥ L*; if nothing at all is found within that, it runs again in full.
    """
    best = float(links.direct_len[i]) if links.direct_ok[i] else np.inf
    graph = g.graph
    source = graph.shape[0] - 1
    graph.data[-4:] = np.where(links.src_ok[i], links.src_len[i] + 1.0, _UNUSED)
    graph.indices[-4:] = links.src[i]
    limit = 1.0 + min(best, upper + discretization_bound(g.resolution))
    for bound in (limit, np.inf) if np.isfinite(limit) else (np.inf,):
        found = dijkstra(graph, indices=source, return_predecessors=want_path, limit=bound)
        dist, pred = found if want_path else (found, None)
        total = np.where(links.dst_ok[i], dist[links.dst[i]] - 1.0 + links.dst_len[i], np.inf)
        total = np.where(total < _UNUSED / 2, total, np.inf)
        k = int(np.argmin(total))
        if np.isfinite(total[k]) or np.isfinite(best):
            break
    if not total[k] < best:
        return best, None
    chain = []
    if want_path:
        assert pred is not None
        node = int(links.dst[i][k])
        while node != source:
            chain.append(node)
            node = int(pred[node])
    return float(total[k]), chain[::-1]


def _as_pairs(start: Config, goal: Config, n_circles: int) -> tuple[Config, Config, tuple]:
    """Validate and broadcast to flat NumPy batches ``(B, 2)``; also the batch shape."""
    k = count_robots(start=start, goal=goal)
    if k != 2:
        raise ValueError(f"the grid optimum (optimal_length, optimal_path) is built for two "
                         f"robots (a graph on Γ_R × Γ_R), got {k} robots; for k robots compare "
                         f"with the planned length (wedgejax.plan_length) instead")
    start, goal = validate(start, n_circles, "start", 2), validate(goal, n_circles, "goal", 2)
    shape = np.broadcast_shapes(np.shape(start.angle), np.shape(goal.angle))

    def flat(c: Config) -> Config:
        return Config(np.broadcast_to(np.asarray(c.circle), shape).reshape(-1, 2),
                      np.broadcast_to(np.asarray(c.angle, np.float64), shape).reshape(-1, 2))

    return flat(start), flat(goal), shape[:-1]


def optimal_length(start: Config, goal: Config, n_circles: int = 3, resolution: int = 64, *,
                   upper: ArrayLike | None = None, progress: bool = False) -> np.ndarray:
    """Length of the shortest grid path in X from ``start`` to ``goal`` (travelled length).

    One Dijkstra per pair (SciPy) on the graph of :func:`grid`; never below the true optimum and
    within :func:`discretization_bound` ``(resolution)`` of it.

    Args:
        start: configurations P_i ``(*batch_i, 2)``.
        goal: configurations P_f, broadcast against ``start``.
        n_circles: number of circles.
        resolution: grid points per circle R ≥ 2.
        upper: optional lengths of known collision-free paths (e.g. planned ones), broadcast
            over the batch; they only prune the search and do not change the result.
        progress: show a tqdm bar.

    Returns:
        NumPy float64 ``(*batch,)``.

    Raises:
        TypeError: not a Config, or a wrong dtype.
        ValueError: an invalid configuration, a bad ``n_circles`` / ``resolution``, or a
            number of robots other than two (the grid is built for two).
    """
    start, goal, shape = _as_pairs(start, goal, n_circles)
    g = grid(n_circles, resolution)
    links = _endpoint_links(g, start, goal)
    bounds = np.broadcast_to(np.inf if upper is None else np.asarray(upper, np.float64),
                             shape).reshape(-1)
    indices = range(start.angle.shape[0])
    if progress:
        from tqdm import tqdm

        indices = tqdm(indices, desc=f"dijkstra R={resolution}")
    return np.array([_search(g, links, i, False, bounds[i])[0] for i in indices]).reshape(shape)


def optimal_path(start: Config, goal: Config, n_circles: int = 3, resolution: int = 64
                 ) -> tuple[float, Config]:
    """The shortest grid path for one pair.

    The samples are P_i, the grid vertices visited, P_f; between consecutive samples each robot
    moves along a geodesic of Γ (as everywhere in wedgejax), so the path can be fed to
    :func:`~wedgejax.refine` or checked by :func:`~wedgejax.path_clearance`. Its travelled
    length is the returned length. A robot at v is labelled with the circle of its next sample
    off v.

    Args:
        start: one configuration P_i ``(2,)``.
        goal: one configuration P_f ``(2,)``.
        n_circles: number of circles.
        resolution: grid points per circle R ≥ 2.

    Returns:
        ``(length, path)`` with ``path`` a Config ``(K, 2)``.

    Raises:
        TypeError: not a Config, or a wrong dtype.
        ValueError: an invalid or batched configuration, or a number of robots other than two.
    """
    start, goal, shape = _as_pairs(start, goal, n_circles)
    if shape != ():
        raise ValueError("optimal_path takes one pair of configurations of shape (2,)")
    g = grid(n_circles, resolution)
    length, chain = _search(g, _endpoint_links(g, start, goal), 0, True)
    a, b = np.divmod(np.asarray(chain or [], np.int64), g.size)
    circle = np.concatenate([start.circle, np.stack([g.circle[a], g.circle[b]], -1),
                             goal.circle]).astype(np.int32)
    angle = np.concatenate([start.angle, np.stack([g.angle[a], g.angle[b]], -1), goal.angle])
    for k in range(len(circle) - 2, 0, -1):
        circle[k] = np.where(angle[k] == 0, circle[k + 1], circle[k])
    return length, Config(jnp.asarray(circle), jnp.asarray(angle))
