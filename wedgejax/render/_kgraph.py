"""The graph G of k robots on Γ = ∨ₙ S¹ (``krobots.graph``) as a picture, and as a bouquet.

Layout (NumPy): a vertex's *group* is its occupancy (m₁, …, mₙ), the number of robots on each
circle (the robot at v on none). A group sits at Σ_c m_c·corner_c / k, the corners of a regular
n-gon in the directions of Γ's poles (circle 1 up). For n = 3 the v-empty groups (Σ m = k) are
the points of a triangular lattice, and the groups with a robot at v (Σ m = k − 1) the centers
of its upward triangles: the robot at v entering circle c adds one to m_c, so every edge joins a
group to one of the three around it. Inside a group the vertices sit on a small ring.

The bouquet: contracting a spanning tree of G (:func:`geo.graph_spanning_tree`) leaves one loop
per other edge, b₁ = E − V + b₀ loops at one point.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from . import _draw as draw
from . import _geometry as geo

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ..krobots import Graph

__all__ = ["occupancy", "group_centers", "layout", "edge_curves", "krobots_graph",
           "INSET_VERTICES"]

INSET_VERTICES = (
    ("circle 1: A, B, C; circle 2: empty; circle 3: empty", (0.0, 0.52)),
    ("circle 1: A; circle 2: B; circle 3: C", (0.8, 0.52)),
    ("C at v; circle 1: empty; circle 2: A, B; circle 3: empty", (0.0, 0.0)),
    ("B at v; circle 1: A; circle 2: empty; circle 3: C", (0.8, 0.0)),
)
"""The vertices of G(3 robots, 3 circles) pictured in insets (``describe_vertex`` text) and
where each inset goes (lower-left corner, axes fraction)."""

_EMPTY_STYLE: dict[str, Any] = dict(marker="o", color="white", mec="#000000", mew=1.0)
_SIDE_STYLE = ("-", (0, (2.2, 1.4)))
"""Line styles of edges into the first (θ near 0) and the last (θ near 1) place of a circle."""
_TREE_COLOR = "#BBBBBB"
_FONT = 9.0


def occupancy(g: Graph) -> np.ndarray:
    """int ``(V, n)``: the number of robots on each circle at each vertex (v not counted)."""
    return np.stack([np.sum(g.vertex_circle == c, -1) for c in range(g.n_circles)], -1)


def group_centers(g: Graph, radius: float = 3.0) -> np.ndarray:
    """``(V, 2)``: each vertex's group center Σ_c m_c·corner_c / k (corners at ``radius``)."""
    phi = geo.pole_direction(np.arange(g.n_circles), g.n_circles)
    corners = radius * np.stack([np.cos(phi), np.sin(phi)], -1)
    return occupancy(g) @ corners / g.n_robots


def layout(g: Graph, radius: float = 3.0, ring: float = 0.36) -> np.ndarray:
    """``(V, 2)`` vertex positions: each group's vertices on a ring of radius ``ring`` around
    its center, in id order (for the groups with a robot at v: A at v first, then B, …)."""
    centers = group_centers(g, radius)
    keys = [tuple(row) for row in np.round(centers, 9)]
    xy = centers.copy()
    for key in dict.fromkeys(keys):
        members = [v for v in range(g.num_vertices) if keys[v] == key]
        members.sort(key=lambda v: (int(g.vertex_at_v[v]), v))
        turn = np.pi / 2 + 2 * np.pi * np.arange(len(members)) / len(members)
        xy[members] += ring * np.stack([np.cos(turn), np.sin(turn)], -1)
    return xy


def edge_curves(g: Graph, xy: np.ndarray, bend: float = 0.12, num: int = 9) -> np.ndarray:
    """``(E, num, 2)``: each edge as a quadratic Bézier curve between its ends, bent to the left
    (entering the first place of a circle, side 0) or to the right (the last place, side 1) by
    ``bend`` times its length, so the two edges between the same two vertices stay apart."""
    a, b = xy[g.edge_vertices[:, 0]], xy[g.edge_vertices[:, 1]]
    d = b - a
    normal = np.stack([-d[:, 1], d[:, 0]], -1) * np.where(g.edge_side == 0, 1.0, -1.0)[:, None]
    control = (a + b) / 2 + bend * normal
    s = np.linspace(0.0, 1.0, num)[None, :, None]
    return ((1 - s) ** 2 * a[:, None] + 2 * s * (1 - s) * control[:, None]
            + s ** 2 * b[:, None])


def _vertex_handles(g: Graph) -> tuple[list, list[str]]:
    from matplotlib.lines import Line2D

    k, empty = g.n_robots, g.num_empty
    handles = [Line2D([], [], ls="none", ms=7, **_EMPTY_STYLE)]
    labels = [f"vertex, v empty: all {k} robots on circles ({empty})"]
    for r in range(k):
        count = int(np.sum(g.vertex_at_v == r))
        handles.append(Line2D([], [], ls="none", marker=draw.K_ROBOT_MARKER[r], ms=7,
                              color=draw.K_ROBOT_COLOR[r], mec="white"))
        labels.append(f"vertex, robot {draw.LETTERS[r]} at v ({count})")
    return handles, labels


def _edge_handles(g: Graph, tree_count: int | None) -> tuple[list, list[str]]:
    from matplotlib.lines import Line2D

    handles, labels = [], []
    for r in range(g.n_robots):
        count = int(np.sum(g.edge_robot == r))
        handles.append(Line2D([], [], color=draw.K_ROBOT_COLOR[r], lw=1.6))
        labels.append(f"edge: robot {draw.LETTERS[r]} passes v ({count})")
    for side, words in enumerate(("into the first place of a circle (θ near 0)",
                                  "into the last place (θ near 1)")):
        handles.append(Line2D([], [], color="#555555", lw=1.4, ls=_SIDE_STYLE[side]))
        labels.append(("solid: " if side == 0 else "dashed: ") + words)
    if tree_count is not None:
        handles.append(Line2D([], [], color=_TREE_COLOR, lw=5))
        labels.append(f"spanning tree ({tree_count} edges, contracted on the right)")
    return handles, labels


def _edges(ax: Axes, g: Graph, curves: np.ndarray, tree, lw: float = 0.9) -> None:
    """Edges coloured by the robot passing v, solid or dashed by the side; the tree beneath."""
    from matplotlib.collections import LineCollection

    under = LineCollection(list(curves[list(tree)]), colors=_TREE_COLOR, linewidths=4.0,
                           zorder=1, capstyle="round")
    under.set_gid("tree")
    ax.add_collection(under)
    for r in range(g.n_robots):
        for side in (0, 1):
            pick = (g.edge_robot == r) & (g.edge_side == side)
            lines = LineCollection(list(curves[pick]), colors=draw.K_ROBOT_COLOR[r],
                                   linewidths=lw, linestyles=[_SIDE_STYLE[side]], zorder=2)
            lines.set_gid("edges")
            ax.add_collection(lines)


def _vertices(ax: Axes, g: Graph, xy: np.ndarray, size: float = 5.5) -> None:
    empty = g.vertex_at_v < 0
    ax.plot(xy[empty, 0], xy[empty, 1], ls="none", ms=size, zorder=4, gid="vertices",
            **_EMPTY_STYLE)
    for r in range(g.n_robots):
        at = g.vertex_at_v == r
        ax.plot(xy[at, 0], xy[at, 1], ls="none", marker=draw.K_ROBOT_MARKER[r], ms=size + 0.5,
                color=draw.K_ROBOT_COLOR[r], mec="white", mew=0.6, zorder=4, gid="vertices")


def _group_labels(ax: Axes, g: Graph) -> None:
    """Each v-empty group's occupancy (m₁, …, mₙ) at its center."""
    centers, counts = group_centers(g), occupancy(g)
    seen = set()
    for v in range(g.num_empty):
        key = tuple(int(m) for m in counts[v])
        if key not in seen:
            seen.add(key)
            x, y = centers[v]
            ax.text(float(x), float(y), "".join(map(str, key)), fontsize=7, ha="center",
                    va="center", color="#333333", zorder=6,
                    bbox=dict(boxstyle="round,pad=0.12", fc="white", ec="none", alpha=0.85))


def _inset(ax: Axes, g: Graph, vertex: int, xy: np.ndarray, corner) -> None:
    """A small Γ with the robots of ``vertex`` at their canonical places, joined to the vertex."""
    from ..krobots import describe_vertex

    inset = ax.inset_axes((corner[0], corner[1], 0.2, 0.3))
    inset.set_label("vertex inset")
    draw.gamma(inset, g.n_circles, arrows=False, labels=False, lw=1.0)
    # The robot at v has circle −1 and angle 0 in the tables: any circle at θ = 0 is v.
    draw.robots(inset, np.maximum(g.vertex_circle[vertex], 0), g.vertex_angle[vertex],
                g.n_circles, size=7, colors=draw.K_ROBOT_COLOR, markers=draw.K_ROBOT_MARKER,
                fontsize=7.5, spacing=0.45)
    inset.set_xlim(-2.1, 2.1)
    inset.set_ylim(-1.7, 2.2)
    parts = describe_vertex(vertex, g.n_circles, g.n_robots).split("; ")
    inset.set_title("\n".join("; ".join(parts[i:i + 2]) for i in range(0, len(parts), 2)),
                    fontsize=_FONT - 1, pad=1, linespacing=1.05)
    ax.annotate("", xy=xy[vertex], xytext=(corner[0] + 0.1, corner[1] + 0.15),
                textcoords="axes fraction", zorder=0,
                arrowprops=dict(arrowstyle="-", color="#777777", lw=0.8, shrinkA=28, shrinkB=4))
    ax.plot(*xy[vertex], "o", ms=12, mfc="none", mec="#000000", mew=1.2, zorder=5)


def _graph_panel(ax: Axes, g: Graph, tree) -> None:
    xy = layout(g)
    _edges(ax, g, edge_curves(g, xy), tree)
    _vertices(ax, g, xy)
    _group_labels(ax, g)
    from ..krobots import describe_vertex

    words = [describe_vertex(v, g.n_circles, g.n_robots) for v in range(g.num_vertices)]
    for text, corner in INSET_VERTICES if (g.n_circles, g.n_robots) == (3, 3) else ():
        _inset(ax, g, words.index(text), xy, corner)
    ax.set_aspect("equal")
    ax.set_xlim(-5.0, 5.0)
    ax.set_ylim(-2.1, 3.5)
    ax.axis("off")
    ax.set_title(f"G: V = {g.num_vertices} vertices, E = {g.num_edges} edges, "
                 f"b₀ = {g.num_components} component\nvertices grouped by the robots on "
                 f"circles 1, 2, 3 (the digits m₁m₂m₃)", fontsize=_FONT + 1)
    handles, labels = _vertex_handles(g)
    more, more_labels = _edge_handles(g, len(tree))
    ax.legend(handles + more, labels + more_labels, loc="upper center", ncol=2,
              bbox_to_anchor=(0.5, 0.0), fontsize=_FONT, frameon=False, handlelength=2.6,
              columnspacing=1.2, labelspacing=0.3)


def _bouquet_panel(ax: Axes, g: Graph, petals) -> None:
    """One loop per edge outside the tree, grouped by the robot passing v and the side."""
    from matplotlib.collections import LineCollection

    order = sorted(petals, key=lambda e: (int(g.edge_robot[e]), int(g.edge_side[e]), e))
    turn = np.pi / 2 + 2 * np.pi * np.arange(len(order)) / max(len(order), 1)
    loops: list[np.ndarray] = [draw.petal((0, 0), a, 1.0, 0.07) for a in turn]
    for r in range(g.n_robots):
        for side in (0, 1):
            pick = [j for j, e in enumerate(order)
                    if g.edge_robot[e] == r and g.edge_side[e] == side]
            lines = LineCollection([loops[j] for j in pick], colors=draw.K_ROBOT_COLOR[r],
                                   linewidths=0.9, linestyles=[_SIDE_STYLE[side]])
            lines.set_gid("petals")
            ax.add_collection(lines)
    ax.plot(0, 0, "o", color="black", ms=5, zorder=3)
    ax.set_aspect("equal")
    ax.set_xlim(-1.12, 1.12)
    ax.set_ylim(-1.12, 1.12)
    ax.axis("off")
    ax.set_title(f"G ≃ a bouquet of b₁ = E − V + b₀ = {g.num_edges} − {g.num_vertices} + "
                 f"{g.num_components} = {len(petals)} circles:\nevery edge outside the spanning "
                 "tree is one loop", fontsize=_FONT + 1)
    handles, labels = [], []
    from matplotlib.lines import Line2D

    for r in range(g.n_robots):
        count = sum(int(g.edge_robot[e] == r) for e in petals)
        handles.append(Line2D([], [], color=draw.K_ROBOT_COLOR[r], lw=1.6))
        labels.append(f"loop: robot {draw.LETTERS[r]} passes v ({count})")
    for side, words in enumerate(("first place", "last place")):
        handles.append(Line2D([], [], color="#555555", lw=1.4, ls=_SIDE_STYLE[side]))
        labels.append(("solid: " if side == 0 else "dashed: ") + "into the " + words)
    ax.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=2,
              fontsize=_FONT, frameon=False, handlelength=2.6, labelspacing=0.3)


def krobots_graph(fig: Figure, n_circles: int = 3, n_robots: int = 3) -> str:
    """Draw G for ``n_robots`` on ``n_circles`` (left) and its bouquet (right); return the note.

    The note states the counts and b₁ of ``krobots.betti_numbers``, computed independently
    (Abrams' discretized configuration space) and checked equal to E − V + b₀ here.

    Raises:
        AssertionError: the two first Betti numbers differ.
    """
    from ..krobots import betti_numbers, graph

    g = graph(n_circles, n_robots)
    tree, petals = geo.graph_spanning_tree(g.num_vertices, g.edge_vertices)
    ax_g, ax_b = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=(2.0, 1)))
    _graph_panel(ax_g, g, tree)
    _bouquet_panel(ax_b, g, petals)
    betti = betti_numbers(n_circles, n_robots)
    if betti[1] != len(petals) or betti[0] != g.num_components:
        raise AssertionError(f"b₁ of the graph ({len(petals)}) and of the discretized "
                             f"configuration space ({betti[1]}) differ")
    fig.suptitle(f"The graph G of k = {n_robots} robots on Γ = ∨{draw.subscript(n_circles)} S¹ "
                 f"(Conf{draw.subscript(n_robots)}(Γ) retracts onto it): V = {g.num_vertices}, "
                 f"E = {g.num_edges}, b₀ = {g.num_components}, b₁ = {len(petals)}",
                 fontsize=12)
    return (f"krobots.graph({n_circles}, {n_robots}): {g.num_empty} vertices with v empty + "
            f"{g.num_vertices - g.num_empty} with a robot at v, {g.num_edges} edges; spanning "
            f"tree of {len(tree)} edges, {len(petals)} loops = b₁ = "
            f"krobots.betti_numbers({n_circles}, {n_robots})[1] = {betti[1]} (Abrams' "
            f"discretized model, computed independently)")
