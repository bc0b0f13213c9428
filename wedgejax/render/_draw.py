"""Drawing primitives for the three pictures (Γ, the flat picture of X, the chain C).

Each function draws on a matplotlib ``Axes`` it is given; matplotlib itself is imported lazily.
Conventions (the paper's): robot A is a triangle, robot B a square; x axis = robot A, y axis =
robot B; circles numbered 1 … n in labels; counterclockwise arrows where motion is shown. The
k-robot pictures letter robots A, B, C, … in the Okabe–Ito colours (:data:`K_ROBOT_COLOR`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .._network import Network
from . import _geometry as geo

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = [
    "ROBOT_COLOR", "ROBOT_MARKER", "K_ROBOT_COLOR", "K_ROBOT_MARKER", "LETTERS", "KIND_COLOR",
    "STEP_COLOR", "circle_kind", "arrow_along", "arrowheads", "polylines", "trace_lines",
    "gamma", "robots", "letter_offset", "gamma_trail", "highlight_arc", "flat", "network_flat",
    "nodes_flat", "flat_path", "chain", "chain_path", "petal", "subscript",
]

ROBOT_COLOR = ("#1d4ed8", "#dc2626")
ROBOT_MARKER = ("^", "s")
K_ROBOT_COLOR = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000")
"""Colours of robots A, B, C, … in the k-robot pictures (Okabe–Ito, colour-blind safe)."""
K_ROBOT_MARKER = ("^", "s", "o", "D", "v", "P", "X")
"""Markers of robots A, B, C, … in the k-robot pictures."""
LETTERS = "ABCDEFG"
"""Robot letters of the pictures (as ``wedgejax.krobots`` letters robots in text)."""
KIND_COLOR = {"V": "#15803d", "H": "#7e22ce", "D": "#ea580c", "zigzag": "#e11d48",
              "node": "#111827", "faint": "#cbd5e1"}
STEP_COLOR = ("#475569", "#0891b2", "#e11d48", "#7c3aed", "#d97706")
"""Colors of the steps preliminary, first, main, third, final."""

_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def subscript(k: int) -> str:
    """``k`` in Unicode subscript digits."""
    return str(k).translate(_SUB)


def circle_kind(net: Network, e: int) -> str:
    """"V", "H" or "D": the kind of circle of N that edge ``e`` lies on."""
    return net.edge_circle_name[e][0]


def arrow_along(ax: Axes, points: np.ndarray, color: str, at: float = 1.0, size: float = 11,
                lw: float = 1.4, zorder: float = 5) -> None:
    """An arrowhead on a polyline at fraction ``at`` of its points, pointing along it."""
    points = np.asarray(points, float)
    if len(points) < 2:
        return
    k = int(np.clip(round(at * (len(points) - 1)), 1, len(points) - 1))
    tail, head = points[k - 1], points[k]
    if np.allclose(tail, head):
        return
    ax.annotate("", xy=head, xytext=tail, zorder=zorder,
                arrowprops=dict(arrowstyle="-|>", color=color, lw=lw, mutation_scale=size,
                                shrinkA=0, shrinkB=0))


def arrowheads(ax: Axes, tails, heads, color: str, length: float = 0.05, width: float = 0.5,
               zorder: float = 5) -> None:
    """Many arrowheads in one collection: a triangle of ``length`` (data units, equal aspect) at
    each head, pointing from its tail."""
    from matplotlib.collections import PolyCollection

    tails, heads = np.asarray(tails, float), np.asarray(heads, float)
    d = heads - tails
    norm = np.linalg.norm(d, axis=-1, keepdims=True)
    keep = norm[:, 0] > 1e-12
    u = d[keep] / norm[keep]
    nrm = np.stack([-u[:, 1], u[:, 0]], -1)
    tip = heads[keep]
    base = tip - length * u
    tris = np.stack([tip, base + width * length * nrm, base - width * length * nrm], 1)
    # The stub asks for a sequence of polygons; PolyCollection takes (P, 3, 2) arrays directly.
    ax.add_collection(PolyCollection(tris, facecolors=color,  # type: ignore[arg-type]
                                     edgecolors=color, linewidths=0.3, zorder=zorder))


def polylines(ax: Axes, lines, color: str, lw: float = 0.8, zorder: float = 5,
              alpha: float = 1.0) -> None:
    """Many polylines in one collection."""
    from matplotlib.collections import LineCollection

    ax.add_collection(LineCollection(list(lines), colors=color, linewidths=lw, zorder=zorder,
                                     alpha=alpha))


def trace_lines(ax: Axes, xy: np.ndarray, color: str = "#334155", lw: float = 0.8,
                head: float = 0.035, dots: bool = True, zorder: float = 5) -> None:
    """Traces ``(T, P, 2)`` (one polyline per start point) with an arrowhead at each end."""
    lines = np.moveaxis(xy, 1, 0)
    polylines(ax, lines, color, lw, zorder)
    arrowheads(ax, lines[:, -2], lines[:, -1], color, head, zorder=zorder)
    if dots:
        ax.plot(lines[:, 0, 0], lines[:, 0, 1], "o", ms=1.8, color=color, zorder=zorder, ls="none")


# -- Γ --------------------------------------------------------------------------------------------

def gamma(ax: Axes, n: int = 3, arrows: bool = True, labels: bool = True, color: str = "#334155",
          lw: float = 1.6, thetas: bool = False) -> None:
    """Γ = ∨ₙ S¹: the circles, the vertex v, the poles p_k, circle numbers and ccw arrows."""
    for k in range(n):
        pts = geo.gamma_arc(k, 0.0, 1.0, n, 181)
        ax.plot(pts[:, 0], pts[:, 1], color=color, lw=lw, zorder=1)
        if arrows:
            ends = geo.gamma_xy(k, np.array([0.23, 0.25, 0.73, 0.75]), n)
            arrowheads(ax, ends[::2], ends[1::2], color, length=0.1, zorder=2)
        pole = geo.gamma_xy(k, 0.5, n)
        ax.plot(*pole, "o", ms=4.5, color=color, zorder=3)
        if labels:
            phi = geo.pole_direction(k, n)
            center = np.array([np.cos(phi), np.sin(phi)])
            x, y = center * 1.0
            ax.text(float(x), float(y), str(k + 1), ha="center", va="center", fontsize=13,
                    color="#64748b", fontweight="bold")
            x, y = pole + 0.22 * center
            ax.text(float(x), float(y), f"p{subscript(k + 1)}", ha="center", va="center",
                    fontsize=10, color=color)
        if thetas and k == 0:
            for th, name in ((0.25, "θ = ¼"), (0.75, "θ = ¾")):
                xy = geo.gamma_xy(k, th, n)
                x, y = xy + 0.3 * (xy - _center(k, n))
                ax.text(float(x), float(y), name, fontsize=7, ha="center", va="center",
                        color="#64748b")
    ax.plot(0, 0, "o", ms=6, color="black", zorder=4)
    if labels:
        ax.text(0.13, -0.16, "v", fontsize=11, ha="left", va="top")
    ax.set_aspect("equal")
    ax.set_xlim(-2.2, 2.2)
    ax.set_ylim(-1.75, 2.45)
    ax.axis("off")


def _center(k: int, n: int) -> np.ndarray:
    phi = geo.pole_direction(k, n)
    return np.array([np.cos(phi), np.sin(phi)])


def robots(ax: Axes, circle, angle, n: int = 3, alpha: float = 1.0, size: float = 11,
           labels: bool = True, suffix: str = "", colors=ROBOT_COLOR, markers=ROBOT_MARKER,
           fontsize: float = 9, spacing: float = 0.26) -> None:
    """Robots at a configuration (circles, angles ``(k,)``): by default A (triangle) and B
    (square); ``colors`` and ``markers`` (e.g. :data:`K_ROBOT_COLOR`) style robot r, its letter
    goes ``spacing`` towards the circle's center."""
    for r in range(len(circle)):
        xy = geo.gamma_xy(int(circle[r]), float(angle[r]) % 1.0, n)
        ax.plot(*xy, markers[r], ms=size, color=colors[r], alpha=alpha, zorder=8,
                markeredgecolor="white", markeredgewidth=0.8)
        if labels:
            x, y = xy + letter_offset(xy, int(circle[r]), r, n, spacing)
            ax.text(float(x), float(y), LETTERS[r] + suffix, fontsize=fontsize, color=colors[r],
                    ha="center", va="center", alpha=alpha, zorder=9, fontweight="bold")


def letter_offset(xy: np.ndarray, circle: int, robot: int, n: int = 3, spacing: float = 0.26
                  ) -> np.ndarray:
    """Where a robot's letter goes from its point ``xy`` of Γ: ``spacing`` towards the center
    of its circle, or beside v (A to the left, the others to the right) for a robot at v."""
    inward = _center(circle, n) - xy
    offset = spacing * inward / max(np.linalg.norm(inward), 1e-9)
    if np.linalg.norm(xy) < 1e-9:
        offset = np.array([-0.28, 0.02]) if robot == 0 else np.array([0.28, 0.02])
    return offset


def gamma_trail(ax: Axes, circle, angle, robot: int, n: int = 3, color: str | None = None,
                lw: float = 2.6, arrow: bool = True, offset: float = 0.0) -> None:
    """One robot's motion in Γ along sampled (circles, angles) ``(K, 2)``, with an arrowhead.

    ``offset`` draws the trail slightly off the circle (outwards), so two robots on one circle
    stay visible. The trail is continuous through v (a robot changes circle only there).
    """
    circle, angle = np.asarray(circle), np.asarray(angle, float)
    xy = geo.gamma_xy(circle[:, robot], angle[:, robot] % 1.0, n)
    if offset:
        centers = np.stack([_center(int(c), n) for c in circle[:, robot]])
        radial = xy - centers
        xy = xy + offset * radial / np.maximum(np.linalg.norm(radial, axis=-1, keepdims=True),
                                               1e-9)
    color = ROBOT_COLOR[robot] if color is None else color
    if np.abs(np.diff(xy, axis=0)).sum() < 1e-9:
        return
    ax.plot(xy[:, 0], xy[:, 1], color=color, lw=lw, alpha=0.55, solid_capstyle="round",
            zorder=6)
    if arrow:
        arrow_along(ax, xy, color, size=14, lw=1.6, zorder=7)


def highlight_arc(ax: Axes, circle: int, start: float, end: float, n: int = 3,
                  color: str = "#f59e0b", lw: float = 7.0, alpha: float = 0.45) -> None:
    """A thick translucent band over an arc of Γ (e.g. an allowed semicircle)."""
    pts = geo.gamma_arc(circle, start, end, n, 60)
    ax.plot(pts[:, 0], pts[:, 1], color=color, lw=lw, alpha=alpha, solid_capstyle="butt",
            zorder=0)


# -- the flat picture of X -------------------------------------------------------------------------

def flat(ax: Axes, n: int = 3, removed: bool = True, shade: bool = True, ticks: bool = True,
         gap: float = geo.GAP, labels: bool = True, squares=None) -> None:
    """The flat picture: n² unit squares (x = θ_A of robot A, y = θ_B of robot B).

    With ``removed``: the diagonal of each same-circle square is removed (dashed), and every
    corner (both robots at v) is an open circle. ``squares`` restricts to some (i, j).
    """
    from matplotlib.patches import Polygon, Rectangle

    squares = [(i, j) for i in range(n) for j in range(n)] if squares is None else squares
    for i, j in squares:
        x0, y0 = float(geo.square_origin(i, gap)), float(geo.square_origin(j, gap))
        if shade:
            if i == j and removed:
                ax.add_patch(Polygon([(x0, y0), (x0, y0 + 1), (x0 + 1, y0 + 1)],
                                     color="#fff7ed", zorder=0, lw=0))
                ax.add_patch(Polygon([(x0, y0), (x0 + 1, y0), (x0 + 1, y0 + 1)],
                                     color="#fef3c7", zorder=0, lw=0))
            else:
                ax.add_patch(Rectangle((x0, y0), 1, 1, color="#f1f5f9", zorder=0, lw=0))
        ax.add_patch(Rectangle((x0, y0), 1, 1, fill=False, ec="#94a3b8", lw=0.9, zorder=1))
        if removed:
            if i == j:
                ax.plot([x0, x0 + 1], [y0, y0 + 1], color="white", lw=2.6, zorder=2)
                ax.plot([x0, x0 + 1], [y0, y0 + 1], color="#94a3b8", lw=0.9, ls=(0, (3, 2)),
                        zorder=2)
            for cx in (x0, x0 + 1):
                for cy in (y0, y0 + 1):
                    ax.plot(cx, cy, "o", ms=4.5, mfc="white", mec="#64748b", mew=0.9, zorder=3)
    ax.set_aspect("equal")
    cols = sorted({i for i, _ in squares})
    rows = sorted({j for _, j in squares})
    ax.set_xlim(float(geo.square_origin(cols[0], gap)) - 0.08,
                float(geo.square_origin(cols[-1], gap)) + 1.08)
    ax.set_ylim(float(geo.square_origin(rows[0], gap)) - 0.08,
                float(geo.square_origin(rows[-1], gap)) + 1.08)
    if ticks:
        for axis, idx in (("x", cols), ("y", rows)):
            pos, names = [], []
            for k in idx:
                o = geo.square_origin(k, gap)
                pos += [o, o + 0.5, o + 1]
                names += ["v", f"p{subscript(k + 1)}", "v"]
            getattr(ax, f"set_{axis}ticks")(pos)
            getattr(ax, f"set_{axis}ticklabels")(names, fontsize=7)
        ax.tick_params(length=2, pad=1.5)
        for side in ("top", "right"):
            ax.spines[side].set_visible(False)
        if labels:
            ax.set_xlabel("robot A ▲   (circle " + ", ".join(str(k + 1) for k in cols) + ")",
                          fontsize=9)
            ax.set_ylabel("robot B ■   (circle " + ", ".join(str(k + 1) for k in rows) + ")",
                          fontsize=9)
    else:
        ax.axis("off")


def network_flat(ax: Axes, net: Network, edges=None, color: str | None = None, lw: float = 2.0,
                 alpha: float = 1.0, arrows: bool = False, zorder: float = 4,
                 gap: float = geo.GAP) -> None:
    """Edges of N in the flat picture (default all, colored by circle kind V / H / D)."""
    edges = range(net.num_edges) if edges is None else edges
    for e in edges:
        seg = geo.edge_flat(net, e, 2, gap)
        c = KIND_COLOR[circle_kind(net, e)] if color is None else color
        ax.plot(seg[:, 0], seg[:, 1], color=c, lw=lw, alpha=alpha, zorder=zorder,
                solid_capstyle="butt")
        if arrows:
            arrow_along(ax, geo.edge_flat(net, e, 11, gap), c, at=0.6, size=10, lw=1.0,
                        zorder=zorder + 0.5)


def nodes_flat(ax: Axes, net: Network, labels: bool = True, nodes=None, size: float = 5.0,
               color: str = KIND_COLOR["node"], fontsize: float = 6.5, gap: float = geo.GAP,
               numbers: dict[int, str] | None = None, at_edges=None) -> None:
    """Node images in the flat picture; each node is labeled once, in its own square, or (with
    ``at_edges``) at every image that is an end of one of those edges.

    ``numbers`` replaces a node's label (e.g. its position along the zigzag circle).
    """
    ends = [geo.edge_flat(net, e, 2, gap) for e in (at_edges or ())]
    images = geo.node_flat_points(net, gap)
    nodes = range(net.num_nodes) if nodes is None else nodes
    for m in nodes:
        pts = images[m]
        kind = net.node_kind[m]
        ax.plot(pts[:, 0], pts[:, 1], "o" if kind != "CC" else "D", ms=size if kind != "CC"
                else size * 0.9, color=color, mfc=color if kind != "CC" else "white", mew=1.1,
                zorder=6, ls="none")
        if labels or numbers:
            origin = geo.flat_xy(net.node_circle[m], np.zeros(2), gap)
            own = [p for p in pts if np.all(p >= origin - 1e-9) and np.all(p <= origin + 1 + 1e-9)]
            spots = [own[0] if own else pts[0]]
            if ends:
                spots = [p for p in pts if any(np.allclose(p, q) for seg in ends for q in seg)]
            text = numbers.get(m, "") if numbers else net.node_names[m]
            for p in spots if text else ():
                ax.text(p[0] + 0.035, p[1] + 0.035, text, fontsize=fontsize, zorder=7,
                        color=color, bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none",
                                               alpha=0.75))


def flat_path(ax: Axes, circle, angle, color: str = "#e11d48", lw: float = 2.4,
              arrow: bool = True, gap: float = geo.GAP, zorder: float = 7,
              alpha: float = 1.0) -> None:
    """A sampled path in the flat picture, broken where a robot passes v (see flat_pieces)."""
    pieces = geo.flat_pieces(circle, angle, gap)
    for k, piece in enumerate(pieces):
        ax.plot(piece[:, 0], piece[:, 1], color=color, lw=lw, zorder=zorder, alpha=alpha,
                solid_capstyle="round")
        if arrow:   # at the end of the path, midway along the pieces before it
            arrow_along(ax, piece, color, at=1.0 if k == len(pieces) - 1 else 0.6, size=12,
                        lw=1.2, zorder=zorder + 0.5)


# -- the chain C -----------------------------------------------------------------------------------

def chain(ax: Axes, layout: geo.ChainLayout, edges=None, colors=None, lw: float = 2.0,
          alpha: float = 1.0, arrows: bool = False, node_labels: bool = True,
          circle_labels: dict[str, str] | None = None, faint_others: bool = False,
          numbers: dict[int, str] | None = None) -> None:
    """The chain C: every semicircle edge of N as a curve, and the nodes.

    ``edges`` (default all) are drawn in ``colors[e]`` (default by circle kind); with
    ``faint_others`` the rest are drawn faint. ``circle_labels`` names circles at their middle.
    """
    net = layout.net
    chosen = set(range(net.num_edges)) if edges is None else set(edges)
    s = np.linspace(0.0, 1.0, 61)
    for e in range(net.num_edges):
        pts = layout.curve(e, s)
        if e in chosen:
            c = (colors or {}).get(e, KIND_COLOR[circle_kind(net, e)])
            ax.plot(pts[:, 0], pts[:, 1], color=c, lw=lw, alpha=alpha, zorder=3)
            if arrows:
                arrow_along(ax, pts, c, at=0.55, size=10, lw=1.0, zorder=4)
        elif faint_others:
            ax.plot(pts[:, 0], pts[:, 1], color=KIND_COLOR["faint"], lw=1.0, zorder=2)
    for m in range(net.num_nodes):
        kind = net.node_kind[m]
        xy = layout.node_xy[m]
        ax.plot(*xy, "o" if kind != "CC" else "D", ms=5.5 if kind != "CC" else 5,
                color=KIND_COLOR["node"], mfc=KIND_COLOR["node"] if kind != "CC" else "white",
                mew=1.1, zorder=6)
        text = numbers.get(m, "") if numbers is not None else (net.node_names[m] if node_labels
                                                                else "")
        if text:
            side = "left" if xy[0] > 0.3 else ("right" if xy[0] < -0.3 else "center")
            x, y = xy * 1.1
            ax.text(float(x), float(y), text, fontsize=6.5, ha=side, va="center", zorder=7,
                    color="#334155")
    if circle_labels:
        for name, text in circle_labels.items():
            if name in net.circles:
                x, y = layout.circle_center(name)
                ax.text(float(x), float(y), text, fontsize=8, ha="center", va="center",
                        color="#0f172a", zorder=7)
    ax.set_aspect("equal")
    ax.set_xlim(-1.45, 1.45)
    ax.set_ylim(-1.45, 1.45)
    ax.axis("off")


def chain_path(ax: Axes, layout: geo.ChainLayout, circle, angle, color: str = "#e11d48",
               lw: float = 3.0, arrow: bool = True, zorder: float = 8) -> np.ndarray:
    """A sampled path that runs in N, drawn in C (points off N are skipped). Returns the points."""
    pts = layout.points(circle, angle)
    ok = ~np.isnan(pts[:, 0])
    cuts = np.flatnonzero(np.diff(ok.astype(int)) != 0) + 1
    for piece_ok, piece in zip(np.split(ok, cuts), np.split(pts, cuts), strict=True):
        if piece_ok[0] and len(piece) > 1:
            ax.plot(piece[:, 0], piece[:, 1], color=color, lw=lw, zorder=zorder, alpha=0.9,
                    solid_capstyle="round")
            if arrow:
                arrow_along(ax, piece, color, size=12, lw=1.2, zorder=zorder + 0.5)
    return pts


# -- petals (teardrops) ----------------------------------------------------------------------------

def petal(center, direction: float, length: float = 1.0, width: float = 0.35,
          num: int = 80) -> np.ndarray:
    """A teardrop loop from ``center`` out along ``direction`` (radians) and back: ``(num, 2)``.

    In local coordinates (along, across) = (L·sin πu, W·sin 2πu / 2), u ∈ [0, 1].
    """
    u = np.linspace(0.0, 1.0, num)
    along = length * np.sin(np.pi * u)
    across = width * np.sin(2 * np.pi * u) / 2
    d = np.array([np.cos(direction), np.sin(direction)])
    nrm = np.array([-d[1], d[0]])
    return np.asarray(center, float) + along[:, None] * d + across[:, None] * nrm
