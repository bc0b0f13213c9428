"""The network N ⊂ X: its nodes, circles and semicircle edges, and the states of r(P) on it.

N = {different circles, at least one robot at a pole} ∪ {same circle, antipodal}. Everything is
built from ``n`` as data (NumPy, at trace time), so the planner works for a wedge of any number
of circles:

- nodes: ``JA(i)`` (A at p_i, B at v), ``JB(j)`` (A at v, B at p_j), ``CC(i, j)`` (i ≠ j, A at
  p_i, B at p_j);
- border circles ``V(i, j)`` (A at p_i, B on circle j) and ``H(i, j)`` (B at p_j, A on circle i),
  each two semicircles of length ½ between a j-point and ``CC(i, j)``;
- connecting circles ``D(k)`` (both on circle k, antipodal), two semicircles of travelled length 1
  between ``JB(k)`` (θ_A = 0) and ``JA(k)`` (θ_A = ½).

Every edge is stored in its counterclockwise orientation (the moving robots' θ increase); a
*move* is an edge traversed forwards (ccw) or backwards. The routes between nodes are strategies
of their own (:mod:`wedgejax._routes`).
"""

from __future__ import annotations

import dataclasses
import functools

import numpy as np

__all__ = ["Network", "network", "classify", "NODE", "CROSS", "DIAGONAL"]


@dataclasses.dataclass(frozen=True, eq=False)
class Network:
    """The network N of the wedge of ``n`` circles, as NumPy tables.

    Attributes:
        n: number of circles.
        node_names: ``("JA(1)", …)``, circles numbered from 1 as in the paper.
        node_circle: int ``(M, 2)`` circles of A and B at each node.
        node_angle: float ``(M, 2)`` angles of A and B at each node.
        node_kind: ``"JA"``, ``"JB"`` or ``"CC"`` per node.
        edge_names: e.g. ``"V(1,2) first half"``; ``edge_circle`` int ``(E, 2)``;
        edge_start / edge_end: float ``(E, 2)`` angles at the two ends (ccw orientation, an end
            at v written as 1.0 when the robot arrives there from above);
        edge_nodes: int ``(E, 2)`` (from node, to node) in ccw orientation;
        edge_length: float ``(E,)`` travelled length |Δθ_A| + |Δθ_B|;
        edge_circle_name: the circle of N each edge lies on (``"V(1,2)"``, ``"H(2,1)"``,
            ``"D(3)"``).
    """

    n: int
    node_names: tuple[str, ...]
    node_kind: tuple[str, ...]
    node_circle: np.ndarray
    node_angle: np.ndarray
    edge_names: tuple[str, ...]
    edge_circle_name: tuple[str, ...]
    edge_circle: np.ndarray
    edge_start: np.ndarray
    edge_end: np.ndarray
    edge_nodes: np.ndarray
    edge_length: np.ndarray

    @property
    def num_nodes(self) -> int:
        """Number of nodes M = 2n + n(n − 1)."""
        return len(self.node_names)

    @property
    def num_edges(self) -> int:
        """Number of semicircle edges (the graph N has these as its edges)."""
        return len(self.edge_names)

    @property
    def circles(self) -> tuple[str, ...]:
        """Names of the circles of N: border circles V, H, then connecting circles D."""
        return tuple(dict.fromkeys(self.edge_circle_name))

    @property
    def betti_1(self) -> int:
        """b₁(N) = E − V + 1 (N is connected), computed from the graph."""
        from ._homology import graph_betti_number

        return graph_betti_number(self.num_nodes, self.num_edges, self.num_components())

    def num_components(self) -> int:
        """Connected components of N (1 for every n ≥ 1), by union-find over the edges.

        Returns:
            The number of components.
        """
        parent = list(range(self.num_nodes))

        def find(x: int) -> int:
            while parent[x] != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x

        for u, w in self.edge_nodes:
            parent[find(int(u))] = find(int(w))
        return len({find(x) for x in range(self.num_nodes)})

    def node_index(self, name: str) -> int:
        """Index of a node by its name.

        Args:
            name: e.g. ``"CC(1,2)"`` (circles numbered from 1; spaces are ignored).

        Returns:
            The node's index in ``node_names``.

        Raises:
            ValueError: no node has that name.
        """
        return self.node_names.index(name.replace(" ", ""))

    # -- indices ---------------------------------------------------------------------------
    def ja(self, i: int) -> int:
        """Index of JA(i) (circles from 0): ``i``."""
        return i

    def jb(self, j: int) -> int:
        """Index of JB(j) (circles from 0): ``n + j``."""
        return self.n + j

    def cc(self, i: int, j: int) -> int:
        """Index of CC(i, j) (circles from 0): ``2n + i(n − 1) + j``, less 1 where j > i.

        Raises:
            ValueError: ``i == j``.
        """
        if i == j:
            raise ValueError("CC(i, j) needs i != j")
        return 2 * self.n + i * (self.n - 1) + (j if j < i else j - 1)

    # -- moves: edge e forwards is move 2e, backwards 2e + 1; move 2E + m stays at node m -----
    @property
    def num_moves(self) -> int:
        """Number of move ids: 2E edge traversals and M stays."""
        return 2 * self.num_edges + self.num_nodes

    def move_table(self) -> dict[str, np.ndarray]:
        """The moves as arrays indexed by move id.

        Returns:
            A dict of ``"circle"`` int32 ``(num_moves, 2)``, ``"start"`` and ``"end"`` float
            ``(num_moves, 2)`` angles of A and B, and ``"nodes"`` int32 ``(num_moves, 2)``
            (from node, to node).
        """
        fwd_back = np.stack([self.edge_start, self.edge_end], 1)          # (E, 2 ends, 2)
        start = np.stack([fwd_back[:, 0], fwd_back[:, 1]], 1).reshape(-1, 2)
        end = np.stack([fwd_back[:, 1], fwd_back[:, 0]], 1).reshape(-1, 2)
        nodes = np.stack([self.edge_nodes, self.edge_nodes[:, ::-1]], 1).reshape(-1, 2)
        circle = np.repeat(self.edge_circle, 2, axis=0)
        stay = np.arange(self.num_nodes)
        return {
            "circle": np.concatenate([circle, self.node_circle]).astype(np.int32),
            "start": np.concatenate([start, self.node_angle]),
            "end": np.concatenate([end, self.node_angle]),
            "nodes": np.concatenate([nodes, np.stack([stay, stay], 1)]).astype(np.int32),
        }

    def zigzag_cycle(self) -> tuple[int, ...] | None:
        """The paper's zigzag circle as a node sequence starting at JA(1), or None.

        The rule: at JA(i) B enters circle next(i); at JB(j) A enters circle next(j); at
        CC(i, j) the robot whose circle follows the other's returns to v through the second
        half. It closes into one cycle through every node only for n = 3.

        Returns:
            The M node indices in the order of the cycle, or None where the rule does not
            close into one cycle through every node.
        """
        n = self.n
        if n < 2:
            return None
        succ: dict[int, int] = {}
        for i in range(n):
            succ[self.ja(i)] = self.cc(i, (i + 1) % n)
            succ[self.jb(i)] = self.cc((i + 1) % n, i)
        for i in range(n):
            for j in range(n):
                if i == j:
                    continue
                forward, backward = j == (i + 1) % n, i == (j + 1) % n
                if forward == backward:            # neither (n > 3) or both (n = 2): no rule
                    return None
                succ[self.cc(i, j)] = self.jb(j) if forward else self.ja(i)
        cycle, node = [self.ja(0)], succ[self.ja(0)]
        while node != self.ja(0) and len(cycle) <= self.num_nodes:
            cycle.append(node)
            node = succ[node]
        return tuple(cycle) if len(cycle) == self.num_nodes else None

    def edge_between(self, u: int, w: int, ccw_only: bool = False) -> int | None:
        """The move from node u to node w along one semicircle: ccw first, then lowest id.

        Args:
            u, w: node indices.
            ccw_only: allow forward (counterclockwise) moves only.

        Returns:
            The move id, or None where no semicircle joins u to w.
        """
        for move in range(2 * self.num_edges):
            e, backwards = divmod(move, 2)
            if backwards and ccw_only:
                continue
            a, b = self.edge_nodes[e][::-1] if backwards else self.edge_nodes[e]
            if (a, b) == (u, w):
                return move
        return None


@functools.cache
def network(n_circles: int) -> Network:
    """Build N for the wedge of ``n_circles`` circles (cached).

    Args:
        n_circles: number of circles, an integer ≥ 1.

    Returns:
        The :class:`Network`.

    Raises:
        ValueError: ``n_circles`` is not an integer ≥ 1.
    """
    n = int(n_circles)
    if n != n_circles or n < 1:
        raise ValueError(f"n_circles must be an integer >= 1, got {n_circles!r}")
    return _with_edges(_nodes(n))


_NodeRow = tuple[str, str, tuple[int, int], tuple[float, float]]
_EdgeRow = tuple[str, str, tuple[int, int], tuple[float, float], tuple[float, float],
                 tuple[int, int]]


def _nodes(n: int) -> Network:
    """N with its nodes only: JA(1..n), JB(1..n), then CC(i, j) for i != j, row-major."""
    rows: list[_NodeRow] = [(f"JA({i + 1})", "JA", (i, i), (.5, 0.)) for i in range(n)]
    rows += [(f"JB({j + 1})", "JB", (j, j), (0., .5)) for j in range(n)]
    rows += [(f"CC({i + 1},{j + 1})", "CC", (i, j), (.5, .5))
             for i in range(n) for j in range(n) if i != j]
    return Network(n, tuple(r[0] for r in rows), tuple(r[1] for r in rows),
                   np.array([r[2] for r in rows], np.int32).reshape(-1, 2),
                   np.array([r[3] for r in rows], float).reshape(-1, 2), (), (),
                   *(np.zeros((0, 2)),) * 4, np.zeros(0))


def _with_edges(proto: Network) -> Network:
    """``proto`` with its semicircle edges, two halves per circle: V(i, j) and H(i, j) for
    i != j, then D(k); each half as (name, circle, circles, start, end, (node, node))."""
    n = proto.n
    rows: list[_EdgeRow] = []
    for i in range(n):
        for j in range(n):
            if i == j:
                continue
            c, v = f"V({i + 1},{j + 1})", proto.cc(i, j)
            rows.append((f"{c} first half", c, (i, j), (.5, 0.), (.5, .5), (proto.ja(i), v)))
            rows.append((f"{c} second half", c, (i, j), (.5, .5), (.5, 1.), (v, proto.ja(i))))
    for i in range(n):
        for j in range(n):
            if i == j:
                continue
            c, v = f"H({i + 1},{j + 1})", proto.cc(i, j)
            rows.append((f"{c} first half", c, (i, j), (0., .5), (.5, .5), (proto.jb(j), v)))
            rows.append((f"{c} second half", c, (i, j), (.5, .5), (1., .5), (v, proto.jb(j))))
    for k in range(n):
        c, a, b = f"D({k + 1})", proto.ja(k), proto.jb(k)
        rows.append((f"{c} first half", c, (k, k), (0., .5), (.5, 1.), (b, a)))
        rows.append((f"{c} second half", c, (k, k), (.5, 0.), (1., .5), (a, b)))
    return dataclasses.replace(
        proto, edge_names=tuple(r[0] for r in rows), edge_circle_name=tuple(r[1] for r in rows),
        edge_circle=np.array([r[2] for r in rows], np.int32).reshape(-1, 2),
        edge_start=np.array([r[3] for r in rows], float).reshape(-1, 2),
        edge_end=np.array([r[4] for r in rows], float).reshape(-1, 2),
        edge_nodes=np.array([r[5] for r in rows], np.int32).reshape(-1, 2),
        edge_length=np.array([abs(r[4][0] - r[3][0]) + abs(r[4][1] - r[3][1]) for r in rows]))


# -- classification of r(P) (traced) -------------------------------------------------------------

NODE, CROSS, DIAGONAL = 0, 1, 2
"""States of r(P) ∈ N: a node, a cross state (on a border circle), a diagonal state (on D(k))."""


def classify(r, same, n_circles: int):
    """Classify r = r(P) ∈ N and give the paper's first step r(P) → CN(P).

    Args:
        r: the retracted :class:`~wedgejax.Config` (exactly on N).
        same: True where P has both robots on one circle, off v (then r(P) is a diagonal state).
        n_circles: static number of circles.

    Returns:
        ``(state, node, first_end)``: the state code (NODE, CROSS, DIAGONAL), the index of the
        chain node CN(P) in :func:`network` ``(n_circles)``, and the angles at the end of the
        first step (a robot arriving at v from above is written at θ = 1).
    """
    import jax.numpy as jnp

    n = n_circles
    ca, cb = r.circle[..., 0], r.circle[..., 1]
    ta, tb = r.angle[..., 0], r.angle[..., 1]
    a_v, b_v, a_p, b_p = ta == 0, tb == 0, ta == 0.5, tb == 0.5
    cc = 2 * n + ca * (n - 1) + jnp.where(cb < ca, cb, cb - 1)
    # Different circles: a j-point, a cross center, or a cross state whose free robot goes to
    # its pole along its current semicircle (never through v).
    node_diff = jnp.where(b_v, ca, jnp.where(a_v, n + cb, cc))
    is_node_diff = a_v | b_v | (a_p & b_p)
    # Same circle: both robots ccw until one reaches v (JB(k) if A does, JA(k) if B does).
    a_first_to_v = ta > tb
    shift = 1.0 - jnp.maximum(ta, tb)
    node_same = jnp.where(a_first_to_v, n + ca, ca)
    state = jnp.where(same, DIAGONAL, jnp.where(is_node_diff, NODE, CROSS))
    node = jnp.where(same, node_same, node_diff)
    end_a = jnp.where(same, ta + shift, jnp.where(is_node_diff | a_p, ta, 0.5))
    end_b = jnp.where(same, tb + shift, jnp.where(is_node_diff | b_p, tb, 0.5))
    return state.astype(jnp.int32), node.astype(jnp.int32), jnp.stack([end_a, end_b], -1)
