"""Where things lie in the three pictures: Γ, the flat picture of X, and the chain C (NumPy).

- Γ: circle k (0-based) is a petal of radius 1 whose far point, the pole p_k, lies in direction
  φ_k = 90° + 360°·k/n from the vertex v at the origin; θ runs counterclockwise from v.
- Flat picture of X: square (i, j) is [i(1+g), i(1+g)+1] × [j(1+g), j(1+g)+1] (gap g between the
  tori), x = θ_A, y = θ_B; a robot at v lies on a square's edge (θ = 0 or θ = 1).
- Chain C (n = 3): the border circles strung in the order of the zigzag circle around a ring, the
  zigzag's semicircle outside, the other inside; the connecting circles D(k) as lenses across the
  ring between JA(k) and JB(k). Every semicircle edge of N becomes one curve of C.

Nothing here imports matplotlib; the figures read these coordinates.
"""

from __future__ import annotations

import dataclasses
import functools

import numpy as np

from .._network import Network, network

__all__ = [
    "GAP", "pole_direction", "gamma_xy", "gamma_arc", "flat_xy", "flat_pieces", "square_origin",
    "edge_flat", "node_flat_points", "locate", "zigzag_edges", "exterior_edges", "ChainLayout",
    "chain_layout", "spanning_tree", "graph_spanning_tree", "segment_labels", "border_circles",
    "connecting_circles",
]

GAP = 0.18
"""Gap between the unit squares of the flat picture (the squares are separate tori)."""


# -- Γ --------------------------------------------------------------------------------------------

def pole_direction(k, n: int) -> np.ndarray:
    """Angle φ_k (radians) of the direction from v to the pole p_k of circle k."""
    return np.pi / 2 + 2 * np.pi * np.asarray(k) / n


def gamma_xy(circle, angle, n: int) -> np.ndarray:
    """Points of Γ in the plane: ``c_k + (cos, sin)(φ_k + π + 2πθ)`` with c_k the circle's center.

    Broadcasts; returns ``(..., 2)``. θ = 0 (and 1) is the vertex at the origin, θ = ½ the pole.
    """
    phi = pole_direction(circle, n)
    turn = phi + np.pi + 2 * np.pi * np.asarray(angle, float)
    return np.stack([np.cos(phi) + np.cos(turn), np.sin(phi) + np.sin(turn)], -1)


def gamma_arc(circle: int, start: float, end: float, n: int, num: int = 60) -> np.ndarray:
    """Points of circle ``circle`` from θ = start to θ = end (linearly in θ): ``(num, 2)``."""
    return gamma_xy(circle, np.linspace(start, end, num), n)


# -- the flat picture of X -------------------------------------------------------------------------

def square_origin(circle, gap: float = GAP) -> np.ndarray:
    """Lower-left corner coordinate of the squares of circle(s) ``circle`` along one axis."""
    return np.asarray(circle) * (1.0 + gap)


def flat_xy(circle, angle, gap: float = GAP) -> np.ndarray:
    """Flat-picture coordinates ``(..., 2)`` of configurations (circles ``(..., 2)``, angles
    ``(..., 2)`` in [0, 1]): x = origin(c_A) + θ_A, y = origin(c_B) + θ_B."""
    return square_origin(circle, gap) + np.asarray(angle, float)


def _vertex_event(a0: float, a1: float, same_label: bool) -> tuple[float, float, float] | None:
    """Where a robot stepping from angle a0 to a1 (both in [0, 1)) passes v, if it does.

    Returns ``(f, old, new)``: the fraction of the step at v, the robot's coordinate in the square
    it leaves (0 or 1) and in the square it enters; None when the step stays inside one square.
    On one circle the step is the short way round (|Δ| ≤ ½) and passes v when it wraps; a change
    of circle means the robot went through v, each side approached from its nearer end.
    """
    if not same_label:
        da, db = min(a0, 1 - a0), min(a1, 1 - a1)
        f = da / (da + db) if da + db > 0 else 0.0
        return f, (1.0 if a0 > 0.5 else 0.0), (1.0 if a1 > 0.5 else 0.0)
    d = (a1 - a0 + 0.5) % 1.0 - 0.5
    if d > 0 and a0 + d >= 1.0:
        return (1.0 - a0) / d, 1.0, 0.0
    if d < 0 and a0 + d <= 0.0:
        return (-a0 / d if a0 > 0 else 0.0), 0.0, 1.0
    return None


def _step_point(a0, a1, d, events: dict, f: float, done: set) -> list[float]:
    """Both robots' coordinates at fraction f of a step from a0 to a1 (wrapped step d): linear
    for a robot without an event ``(fr, old, new)``; else towards the edge ``old`` before its
    event and from the edge ``new`` after it (``done``: robots past their event)."""
    point = []
    for q in range(2):
        if q not in events:
            point.append(a0[q] + f * d[q])
            continue
        fr, old, new = events[q]
        if q not in done:
            point.append(old if fr <= 0 else a0[q] + (f / fr) * (old - a0[q]))
            continue
        last = 1.0 if a1[q] == 0.0 and new == 1.0 else a1[q]
        point.append(last if fr >= 1 else new + (f - fr) / (1 - fr) * (last - new))
    return point


def flat_pieces(circle, angle, gap: float = GAP) -> list[np.ndarray]:
    """A sampled path ``(K, 2)`` circles / angles as polylines of the flat picture.

    A robot passing v leaves its square through an edge (θ = 1 or 0) and enters the next square
    (possibly of another circle) through an edge; the polyline is broken there, both pieces
    reaching the edge (the crossing point is interpolated between the two samples). Pieces of
    zero length are dropped.
    """
    circle = np.asarray(circle)
    angle = np.mod(np.asarray(angle, float), 1.0)
    pieces: list[list[np.ndarray]] = [[flat_xy(circle[0], angle[0], gap)]]
    for k in range(len(angle) - 1):
        a0, a1 = angle[k], angle[k + 1]
        d = np.mod(a1 - a0 + 0.5, 1.0) - 0.5
        events = {}
        for r in range(2):
            hit = _vertex_event(float(a0[r]), float(a1[r]), circle[k, r] == circle[k + 1, r])
            if hit is not None:
                events[r] = hit
        current = circle[k].copy()
        done: set[int] = set()
        for r, (f, _, _) in sorted(events.items(), key=lambda item: item[1][0]):
            pieces[-1].append(flat_xy(current, _step_point(a0, a1, d, events, f, done), gap))
            done.add(r)
            current[r] = circle[k + 1, r]
            pieces.append([flat_xy(current, _step_point(a0, a1, d, events, f, done), gap)])
        pieces[-1].append(flat_xy(current, _step_point(a0, a1, d, events, 1.0, done), gap))
    arrays = [np.array(p) for p in pieces]
    return [p for p in arrays if len(p) > 1 and np.abs(np.diff(p, axis=0)).sum() > 1e-9]


def edge_flat(net: Network, e: int, num: int = 2, gap: float = GAP) -> np.ndarray:
    """The semicircle edge ``e`` of N in the flat picture: a straight segment ``(num, 2)``.

    Each robot moves linearly in θ on one circle without crossing v along an edge, so its image
    in its square is the segment from ``edge_start`` to ``edge_end``.
    """
    s = np.linspace(0.0, 1.0, num)[:, None]
    angle = net.edge_start[e] + s * (net.edge_end[e] - net.edge_start[e])
    return flat_xy(net.edge_circle[e], angle, gap)


def node_flat_points(net: Network, gap: float = GAP) -> list[np.ndarray]:
    """All flat-picture images of each node, ``(k, 2)`` per node, from the edges' endpoints.

    A node with a robot at v has several images (that robot on any circle, at θ = 0 or 1).
    """
    points: list[list[tuple[float, float]]] = [[] for _ in range(net.num_nodes)]
    for e in range(net.num_edges):
        ends = edge_flat(net, e, 2, gap)
        for end, node in zip(ends, net.edge_nodes[e], strict=True):
            xy = (round(float(end[0]), 9), round(float(end[1]), 9))
            if xy not in points[node]:
                points[node].append(xy)
    return [np.array(p) for p in points]


def _circle_gap(a, b):
    d = np.abs(np.mod(a, 1.0) - np.mod(b, 1.0))
    return np.minimum(d, 1.0 - d)


def locate(net: Network, circle, angle, tol: float = 1e-5) -> tuple[np.ndarray, ...]:
    """Where configurations lie on N: ``(node, edge, s)`` per point (batch ``(...,)``).

    ``node`` is the node index (−1 if none); else ``edge`` is the semicircle edge holding the point
    (−1 if the point is off N) and ``s`` ∈ (0, 1) the fraction along it in its ccw orientation.
    A robot at v matches any circle.
    """
    circle = np.asarray(circle)[..., None, :]
    angle = np.asarray(angle, float)[..., None, :]
    at_v = _circle_gap(angle, 0.0) < tol
    # Nodes.
    n_ang, n_cir = net.node_angle, net.node_circle
    same = (_circle_gap(angle, n_ang) < tol) & ((circle == n_cir) | at_v)
    node_hit = same.all(-1)
    node = np.where(node_hit.any(-1), node_hit.argmax(-1), -1)
    # Edges: the fraction from a moving robot, then both robots must match.
    s0, s1 = net.edge_start, net.edge_end
    moving = s0 != s1                                                   # (E, 2)
    r = np.argmax(moving, axis=-1)                                      # first moving robot
    rows = np.arange(net.num_edges)
    theta = np.where(r == 0, angle[..., 0], angle[..., 1])                # (..., E)
    s = (theta - s0[rows, r]) / (s1[rows, r] - s0[rows, r])
    expect = s0 + s[..., None] * (s1 - s0)
    on = ((_circle_gap(angle, expect) < tol) & ((circle == net.edge_circle) | at_v)).all(-1)
    on &= (s > tol) & (s < 1 - tol)
    edge = np.where(on.any(-1) & (node < 0), on.argmax(-1), -1)
    frac = np.take_along_axis(s, np.maximum(edge, 0)[..., None], -1)[..., 0]
    return node, edge, np.where(edge >= 0, frac, 0.0)


# -- circles of N, the zigzag circle, labels -------------------------------------------------------

def connecting_circles(net: Network) -> tuple[str, ...]:
    """Circles of N on which both robots move (the paper's diagonal segments D(k))."""
    both = (net.edge_start != net.edge_end).all(-1)
    return tuple(dict.fromkeys(c for c, b in zip(net.edge_circle_name, both, strict=True) if b))


def border_circles(net: Network) -> tuple[str, ...]:
    """Circles of N on which one robot sits at a pole (the paper's cross segments V, H)."""
    connecting = set(connecting_circles(net))
    return tuple(c for c in net.circles if c not in connecting)


def circle_edges(net: Network, name: str) -> tuple[int, ...]:
    """The semicircle edges of the circle ``name`` of N."""
    return tuple(e for e, c in enumerate(net.edge_circle_name) if c == name)


def zigzag_edges(net: Network) -> tuple[int, ...]:
    """The edges of the zigzag circle, in its order from JA(1), each traversed ccw."""
    cycle = net.zigzag_cycle()
    if cycle is None:
        raise ValueError(f"the wedge of {net.n} circles has no zigzag circle (n = 3 only)")
    edges = []
    for k in range(len(cycle)):
        move = net.edge_between(cycle[k], cycle[(k + 1) % len(cycle)], ccw_only=True)
        if move is None:                # consecutive nodes of the cycle are always joined
            raise ValueError(f"no ccw semicircle from node {cycle[k]} to the next of the cycle")
        edges.append(move // 2)
    return tuple(edges)


def exterior_edges(net: Network) -> frozenset[int]:
    """The exterior semicircles: the zigzag circle's edges (paper s.4.2)."""
    return frozenset(zigzag_edges(net))


def segment_labels(net: Network) -> dict[str, str]:
    """The paper's names for the circles of N (its Figure 12, whose image is missing).

    Convention: S₁ … S₁₂ are the border circles in the order in which the zigzag circle meets
    them, starting from JA(1); the connecting circles D(1), D(2), D(3) are u, v, z, with index 1
    for the first half (θ_A ∈ (0, ½), robot B ahead of A: the triangle x < y) and 2 for the second.
    """
    names = {}
    order = list(dict.fromkeys(net.edge_circle_name[e] for e in zigzag_edges(net)))
    sub = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
    for k, c in enumerate(order):
        names[c] = f"S{k + 1}".translate(sub)
    letters = "uvz" if net.n == 3 else [f"d{k + 1}" for k in range(net.n)]
    for c, letter in zip(connecting_circles(net), letters, strict=True):
        names[c] = letter
        first, second = circle_edges(net, c)
        names[net.edge_names[first]] = f"{letter}₁"
        names[net.edge_names[second]] = f"{letter}₂"
    return names


# -- the chain C -----------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True, eq=False)
class ChainLayout:
    """The chain C drawn in the plane.

    Attributes:
        node_xy: ``(M, 2)`` positions of the nodes of N.
        ring: the border circles in ring order (the zigzag circle's order).
        exterior: the edges drawn outside the ring (the zigzag circle).
        chord: ``(E, 2, 2)`` the two end points of each edge's curve (ccw orientation).
        bulge: ``(E,)`` signed bulge of each edge's curve, to the left of its chord.
    """

    net: Network
    node_xy: np.ndarray
    ring: tuple[str, ...]
    exterior: frozenset[int]
    chord: np.ndarray
    bulge: np.ndarray

    def curve(self, e: int, s) -> np.ndarray:
        """Point(s) of edge ``e`` at fractions ``s`` ∈ [0, 1]: chord + bulge·sin(πs)·normal."""
        s = np.asarray(s, float)[..., None]
        p, q = self.chord[e]
        d = q - p
        normal = np.array([-d[1], d[0]]) / np.linalg.norm(d)
        return p + s * d + self.bulge[e] * np.sin(np.pi * s) * normal

    def circle_center(self, name: str) -> np.ndarray:
        """A point inside the drawn circle ``name`` (its middle), for its label."""
        es = circle_edges(self.net, name)
        return np.mean([self.curve(e, 0.5) for e in es], axis=0)

    def points(self, circle, angle) -> np.ndarray:
        """Positions in C of configurations on N ``(K, 2)``; NaN where a point is off N."""
        node, edge, s = locate(self.net, circle, angle)
        out = np.full((len(node), 2), np.nan)
        out[node >= 0] = self.node_xy[node[node >= 0]]
        on = edge >= 0
        for k in np.flatnonzero(on):
            out[k] = self.curve(int(edge[k]), s[k])
        return out


@functools.cache
def chain_layout(n_circles: int = 3, exterior_bulge: float = 0.42, interior_bulge: float = 0.22,
                 lens: tuple[float, float] = (0.08, 0.30)) -> ChainLayout:
    """Lay out C: the zigzag circle's nodes evenly on a unit ring (counterclockwise), each border
    circle a bead between consecutive nodes (bulges as fractions of its chord), each connecting
    circle a lens from JB(k) to JA(k) whose two halves bulge to the same side (``lens``, absolute).

    Which edges are exterior, which nodes each circle joins and the ring order are all read from
    N and its zigzag circle; nothing is placed by name.
    """
    net = network(n_circles)
    cycle = net.zigzag_cycle()
    if cycle is None:
        raise ValueError(f"the chain C is drawn for n = 3 (got n = {n_circles})")
    m = len(cycle)
    node_xy = np.zeros((net.num_nodes, 2))
    for k, node in enumerate(cycle):
        phi = np.pi / 2 + 2 * np.pi * k / m
        node_xy[node] = (np.cos(phi), np.sin(phi))
    exterior = exterior_edges(net)
    chord = node_xy[net.edge_nodes]                                     # (E, 2, 2)
    bulge = np.zeros(net.num_edges)
    connecting = set(connecting_circles(net))
    for e in range(net.num_edges):
        p, q = chord[e]
        d = q - p
        length = np.linalg.norm(d)
        left = np.array([-d[1], d[0]]) / length
        mid = (p + q) / 2
        if net.edge_circle_name[e] in connecting:
            first = circle_edges(net, net.edge_circle_name[e])[0] == e
            # Both halves of D(k) bulge to the same side of the line JB(k) → JA(k).
            sign = 1.0 if first else -1.0
            bulge[e] = sign * (lens[0] if first else lens[1])
        else:
            outward = 1.0 if np.dot(left, mid) > 0 else -1.0
            size = exterior_bulge if e in exterior else -interior_bulge
            bulge[e] = outward * size * length
    ring = tuple(dict.fromkeys(net.edge_circle_name[e] for e in zigzag_edges(net)))
    return ChainLayout(net, node_xy, ring, exterior, chord, bulge)


# -- the bouquet: a spanning tree of N -------------------------------------------------------------

def spanning_tree(net: Network) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """(tree edges, petal edges) of N: a spanning tree by networkx (Kruskal on the multigraph of
    nodes and semicircle edges, each of weight 1); contracting the tree leaves one petal per other
    edge, so ``len(petals) = E − (M − 1) = b₁(N)``."""
    return graph_spanning_tree(net.num_nodes, net.edge_nodes)


def graph_spanning_tree(num_vertices: int, ends) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """(tree edges, petal edges) of the multigraph with edges ``ends[e] = (u, w)``: a spanning
    forest by networkx (Kruskal, every edge of weight 1) and the other edges. Contracting the
    forest leaves ``len(petals) = E − V + b₀`` loops."""
    import networkx as nx

    graph = nx.MultiGraph()
    graph.add_nodes_from(range(num_vertices))
    for e, (u, w) in enumerate(ends):
        graph.add_edge(int(u), int(w), key=e)
    tree = {k for _, _, k in nx.minimum_spanning_edges(graph, algorithm="kruskal", keys=True,
                                                       data=False)}
    return tuple(sorted(tree)), tuple(e for e in range(len(ends)) if e not in tree)
