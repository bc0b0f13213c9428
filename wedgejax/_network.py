"""The network N ⊂ X, its nodes, circles and semicircle edges, and node-to-node routes (SPEC s.3).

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
*move* is an edge traversed forwards (ccw) or backwards. Routes are fixed node-to-node move lists,
so the path between two nodes depends on the pair of nodes alone — what continuity on each
domain U', V', W' needs (paper s.6).
"""

from __future__ import annotations

import dataclasses
import functools
import heapq

import numpy as np

__all__ = ["Network", "network", "Route", "routes", "ROUTES"]

ROUTES = ("zigzag", "shortest")
"""Route policies: ``"zigzag"`` follows the paper's zigzag circle (n = 3; for other n, where no
zigzag circle through every node exists, the shortest routes that use counterclockwise moves
only); ``"shortest"`` takes the shortest travelled length in N. Ties are broken by the smallest
sequence of move ids, so each route is a fixed function of its two nodes."""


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
        """Connected components of N (1 for every n ≥ 1), by union-find over the edges."""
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
        """Index of a node by its name, e.g. ``"CC(1,2)"`` (circles from 1)."""
        return self.node_names.index(name.replace(" ", ""))

    # -- indices ---------------------------------------------------------------------------
    def ja(self, i: int) -> int:
        return i

    def jb(self, j: int) -> int:
        return self.n + j

    def cc(self, i: int, j: int) -> int:
        if i == j:
            raise ValueError("CC(i, j) needs i != j")
        return 2 * self.n + i * (self.n - 1) + (j if j < i else j - 1)

    # -- moves: edge e forwards is move 2e, backwards 2e + 1; move 2E + m stays at node m -----
    @property
    def num_moves(self) -> int:
        return 2 * self.num_edges + self.num_nodes

    def move_table(self) -> dict[str, np.ndarray]:
        """Per move: circles ``(·, 2)``, start and end angles ``(·, 2)``, from and to nodes."""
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

        The rule (SPEC s.4): at JA(i) B enters circle next(i); at JB(j) A enters circle next(j);
        at CC(i, j) the robot whose circle follows the other's returns to v through the second
        half. It closes into one cycle through every node only for n = 3.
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
        """The move from node u to node w along one semicircle: ccw first, then lowest id."""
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
    """Build N for the wedge of ``n_circles`` ≥ 1 circles (cached)."""
    n = int(n_circles)
    if n != n_circles or n < 1:
        raise ValueError(f"n_circles must be an integer >= 1, got {n_circles!r}")
    names, kinds, circ, ang = [], [], [], []
    for i in range(n):
        names.append(f"JA({i + 1})"), kinds.append("JA"), circ.append((i, i)), ang.append((.5, 0.))
    for j in range(n):
        names.append(f"JB({j + 1})"), kinds.append("JB"), circ.append((j, j)), ang.append((0., .5))
    for i in range(n):
        for j in range(n):
            if i != j:
                names.append(f"CC({i + 1},{j + 1})"), kinds.append("CC")
                circ.append((i, j)), ang.append((.5, .5))
    proto = Network(n, tuple(names), tuple(kinds), np.array(circ, np.int32).reshape(-1, 2),
                    np.array(ang, float).reshape(-1, 2), (), (), *(np.zeros((0, 2)),) * 4,
                    np.zeros(0))
    e_names, e_circ_names, e_circ, e_start, e_end, e_nodes, e_len = [], [], [], [], [], [], []

    def add(name, circle_name, circles, start, end, nodes):
        e_names.append(name), e_circ_names.append(circle_name), e_circ.append(circles)
        e_start.append(start), e_end.append(end), e_nodes.append(nodes)
        e_len.append(abs(end[0] - start[0]) + abs(end[1] - start[1]))

    for i in range(n):
        for j in range(n):
            if i == j:
                continue
            c, v = f"V({i + 1},{j + 1})", proto.cc(i, j)
            add(f"{c} first half", c, (i, j), (.5, 0.), (.5, .5), (proto.ja(i), v))
            add(f"{c} second half", c, (i, j), (.5, .5), (.5, 1.), (v, proto.ja(i)))
    for i in range(n):
        for j in range(n):
            if i == j:
                continue
            c, v = f"H({i + 1},{j + 1})", proto.cc(i, j)
            add(f"{c} first half", c, (i, j), (0., .5), (.5, .5), (proto.jb(j), v))
            add(f"{c} second half", c, (i, j), (.5, .5), (1., .5), (v, proto.jb(j)))
    for k in range(n):
        c = f"D({k + 1})"
        add(f"{c} first half", c, (k, k), (0., .5), (.5, 1.), (proto.jb(k), proto.ja(k)))
        add(f"{c} second half", c, (k, k), (.5, 0.), (1., .5), (proto.ja(k), proto.jb(k)))
    return dataclasses.replace(
        proto, edge_names=tuple(e_names), edge_circle_name=tuple(e_circ_names),
        edge_circle=np.array(e_circ, np.int32).reshape(-1, 2),
        edge_start=np.array(e_start, float).reshape(-1, 2),
        edge_end=np.array(e_end, float).reshape(-1, 2),
        edge_nodes=np.array(e_nodes, np.int32).reshape(-1, 2), edge_length=np.array(e_len))


@dataclasses.dataclass(frozen=True, eq=False)
class Route:
    """A fixed node-to-node route table.

    Attributes:
        policy: the route policy (one of :data:`ROUTES`).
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
        return self.moves.shape[-1]


def _dijkstra(net: Network, source: int, ccw_only: bool) -> dict[int, tuple[float, tuple]]:
    """Shortest routes from ``source``; ties broken by the lexicographically smallest move list."""
    adjacency: dict[int, list[tuple[int, int, float]]] = {u: [] for u in range(net.num_nodes)}
    for move in range(2 * net.num_edges):
        e, backwards = divmod(move, 2)
        if backwards and ccw_only:
            continue
        a, b = net.edge_nodes[e][::-1] if backwards else net.edge_nodes[e]
        adjacency[int(a)].append((move, int(b), float(net.edge_length[e])))
    best: dict[int, tuple[float, tuple]] = {}
    heap: list[tuple[float, tuple, int]] = [(0.0, (), source)]
    while heap:
        dist, path, node = heapq.heappop(heap)
        if node in best:
            continue
        best[node] = (dist, path)
        for move, nxt, length in adjacency[node]:
            if nxt not in best:
                heapq.heappush(heap, (dist + length, (*path, move), nxt))
    return best


@functools.cache
def routes(n_circles: int, policy: str = "zigzag") -> Route:
    """The route table of ``policy`` for the wedge of ``n_circles`` circles (cached)."""
    if policy not in ROUTES:
        raise ValueError(f"route must be one of {ROUTES}, got {policy!r}")
    net = network(n_circles)
    m = net.num_nodes
    table: list[list[tuple]] = [[() for _ in range(m)] for _ in range(m)]
    cycle = net.zigzag_cycle() if policy == "zigzag" else None
    if cycle is not None:
        hops = [net.edge_between(cycle[k], cycle[(k + 1) % m], ccw_only=True) for k in range(m)]
        for a in range(m):
            for b in range(m):
                steps = (b - a) % m
                table[cycle[a]][cycle[b]] = tuple(hops[(a + k) % m] for k in range(steps))
    else:
        for a in range(m):
            for b, (_, path) in _dijkstra(net, a, ccw_only=policy == "zigzag").items():
                table[a][b] = path
    width = max(1, max(len(p) for row in table for p in row))
    moves = np.empty((m, m, width), np.int32)
    counts = np.zeros((m, m), np.int32)
    lengths = np.zeros((m, m))
    move_len = np.concatenate([np.repeat(net.edge_length, 2), np.zeros(m)])
    for a in range(m):
        for b in range(m):
            path = table[a][b]
            moves[a, b] = list(path) + [2 * net.num_edges + b] * (width - len(path))
            counts[a, b] = len(path)
            lengths[a, b] = move_len[moves[a, b]].sum()
    return Route(policy, moves, counts, lengths)


# -- classification of r(P) (traced) -------------------------------------------------------------

NODE, CROSS, DIAGONAL = 0, 1, 2
"""States of r(P) ∈ N: a node, a cross state (on a border circle), a diagonal state (on D(k))."""


def classify(r, same, n_circles: int):
    """Classify r = r(P) ∈ N and give the paper's first step r(P) → CN(P) (SPEC s.4, step 2).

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
