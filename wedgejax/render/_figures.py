"""The paper's 41 figures, each drawn from the library's computed objects (paper s.2-s.6).

Every ``fig*`` function draws into a fresh matplotlib ``Figure`` and returns a one-line note of
what it computed (shown under the figure and stored in the file's description), so a figure is
also evidence: the counts in the notes come from the same functions the pictures use.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .._network import network
from . import _draw as draw
from . import _geometry as geo
from ._scene import (
    SAMPLE_PAIR,
    grid_configs,
    sample_case,
    segment_samples,
    square_grid_lines,
    traces,
)

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

N_CIRCLES = 3
CIRCLE_COLOR = ("#0284c7", "#16a34a", "#ea580c")
"""Colors of circles 1, 2, 3 where a figure tells them apart."""


def _net():
    return network(N_CIRCLES)


def _legend(ax: Axes, entries: list[tuple[str, dict]], **kw) -> None:
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], **style) for _, style in entries]
    ax.legend(handles, [name for name, _ in entries], fontsize=7.5, frameon=False, **kw)


_KIND_LEGEND = [
    ("vertical circles V(i,j): A at pole pᵢ", dict(color=draw.KIND_COLOR["V"], lw=2)),
    ("horizontal circles H(i,j): B at pole pⱼ", dict(color=draw.KIND_COLOR["H"], lw=2)),
    ("connecting circles D(k): antipodal", dict(color=draw.KIND_COLOR["D"], lw=2)),
]


def _mark_flat(ax: Axes, circle, angle, text: str, color: str = "black", marker: str = "*",
               offset=(0.04, 0.04), size: float = 11) -> None:
    """Mark a configuration in the flat picture (θ = 1 stays on the far edge); a node's other
    images are marked hollow."""
    circle, angle = np.asarray(circle), np.asarray(angle, float)
    node, _, _ = geo.locate(_net(), circle[None], np.mod(angle, 1.0)[None])
    if node[0] >= 0:
        others = geo.node_flat_points(_net())[node[0]]
        ax.plot(others[:, 0], others[:, 1], marker, ms=size * 0.8, mfc="none", mec=color,
                mew=0.9, zorder=9, ls="none")
    xy = geo.flat_xy(circle, angle)
    ax.plot(*xy, marker, ms=size, color=color, mec="white", mew=0.6, zorder=9)
    if text:
        ax.text(xy[0] + offset[0], xy[1] + offset[1], text, fontsize=8, color=color, zorder=10,
                fontweight="bold",
                bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.8))


def _mark_chain(ax: Axes, layout: geo.ChainLayout, circle, angle, text: str,
                color: str = "black", marker: str = "*", offset=(0.05, 0.05),
                size: float = 12) -> None:
    xy = layout.points(np.asarray(circle)[None], np.asarray(angle, float)[None])[0]
    ax.plot(*xy, marker, ms=size, color=color, mec="white", mew=0.6, zorder=9)
    if text:
        ax.text(xy[0] + offset[0], xy[1] + offset[1], text, fontsize=8, color=color, zorder=10,
                fontweight="bold",
                bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.8))


def _node_config(m: int) -> tuple[np.ndarray, np.ndarray]:
    net = _net()
    return net.node_circle[m], net.node_angle[m]


def _edge_point(e: int, s: float) -> tuple[np.ndarray, np.ndarray]:
    net = _net()
    return net.edge_circle[e], net.edge_start[e] + s * (net.edge_end[e] - net.edge_start[e])


def _flat_with_network(ax: Axes, faint: bool = False, labels: bool = False) -> None:
    net = _net()
    draw.flat(ax, N_CIRCLES)
    if faint:
        draw.network_flat(ax, net, color=draw.KIND_COLOR["faint"], lw=1.6, zorder=3)
        draw.nodes_flat(ax, net, labels=labels, color="#94a3b8", size=3.5)
    else:
        draw.network_flat(ax, net)
        draw.nodes_flat(ax, net, labels=labels)


def _chain(ax: Axes) -> geo.ChainLayout:
    """C drawn faint (a background for states and paths), nodes named."""
    layout = geo.chain_layout(N_CIRCLES)
    draw.chain(ax, layout, edges=(), faint_others=True)
    return layout


def _tex_config(circle, angle) -> str:
    """``A=1:0.333, B=2:p`` style text for a configuration (circles from 1)."""
    parts = []
    for r in range(2):
        a = float(angle[r]) % 1.0
        where = "v" if a == 0 else (f"p{draw.subscript(int(circle[r]) + 1)}" if a == 0.5 else
                                    f"{int(circle[r]) + 1}:{a:.3g}")
        parts.append(f"{'AB'[r]}={where}")
    return ", ".join(parts)


# -- s.2: the physical space and the configuration space -------------------------------------------

def fig01_gamma(fig: Figure) -> str:
    """Γ with its vertex, poles, numbered circles, ccw arrows, and robots A ▲, B ■ at P_i."""
    ax = fig.subplots()
    draw.gamma(ax, N_CIRCLES, thetas=True)
    case = sample_case()
    draw.robots(ax, *case.config_at(0))
    _legend(ax, [("robot A", dict(marker="^", color=draw.ROBOT_COLOR[0], ls="none", ms=8)),
                 ("robot B", dict(marker="s", color=draw.ROBOT_COLOR[1], ls="none", ms=8))],
            loc="upper left")
    return (f"vertex v at θ = 0, pole p_k at θ = ½, θ counterclockwise; robots at "
            f"P_i = {SAMPLE_PAIR[0]}")


def _torus(ax, center, radius, tube, offset=(0.0, 0.0), num=(48, 24), **kw) -> None:
    """A torus with axis z about ``center`` (its tube circle shifted by ``offset`` in (ρ, z))."""
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, num[0]), np.linspace(0, 2 * np.pi, num[1]))
    rho = radius + offset[0] + tube * np.cos(v)
    z = offset[1] + tube * np.sin(v)
    ax.plot_surface(center[0] + rho * np.cos(u), center[1] + rho * np.sin(u), center[2] + z,
                    rstride=1, cstride=1, linewidth=0, antialiased=False, shade=True, **kw)


def _fan_torus(psi: float, radius: float, tube: float, u, v) -> np.ndarray:
    """The torus through the tube circle {y = 0, x² + z² = tube²}, turned by ψ about the y axis:
    c + (R + r cos v)(cos u e₁ + sin u e₂) + r sin v a, with e₁ = (cos ψ, 0, sin ψ),
    a = (−sin ψ, 0, cos ψ), e₂ = (0, 1, 0), c = −R e₁ (so u = 0 is the shared circle)."""
    e1 = np.array([np.cos(psi), 0.0, np.sin(psi)])
    a = np.array([-np.sin(psi), 0.0, np.cos(psi)])
    e2 = np.array([0.0, 1.0, 0.0])
    u, v = np.asarray(u)[..., None], np.asarray(v)[..., None]
    return -radius * e1 + (radius + tube * np.cos(v)) * (np.cos(u) * e1 + np.sin(u) * e2) \
        + tube * np.sin(v) * a


def fig02_product(fig: Figure) -> str:
    """Γ × Γ: the three groups S_i × Γ, each three tori T(i, 1), T(i, 2), T(i, 3) fanned around
    their common circle S_i × {v} (black); the circles {v} × S_j (colored) through the point
    (v, v) are the same in every group, so the groups are glued along the wedge {v} × Γ."""
    radius, tube = 1.6, 0.75
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 44), np.linspace(0, 2 * np.pi, 22))
    w = np.linspace(0, 2 * np.pi, 120)
    for i in range(N_CIRCLES):
        ax = fig.add_subplot(1, N_CIRCLES, i + 1, projection="3d")
        for j in range(N_CIRCLES):
            psi = np.pi / 2 + 2 * np.pi * j / N_CIRCLES
            xyz = _fan_torus(psi, radius, tube, u, v)
            ax.plot_surface(*np.moveaxis(xyz, -1, 0), color=CIRCLE_COLOR[j], alpha=0.16,
                            linewidth=0, antialiased=False, shade=True)
            # (v, v) is the top point (0, 0, tube) of the shared circle: v = π/2 − ψ there.
            meridian = _fan_torus(psi, radius, tube, w, np.full_like(w, np.pi / 2 - psi))
            ax.plot(*meridian.T, color=CIRCLE_COLOR[j], lw=2.2)
        ax.plot(tube * np.cos(w), 0 * w, tube * np.sin(w), color="black", lw=2.6)
        ax.scatter([0], [0], [tube], color="black", s=28, depthshade=False)
        ax.set_title(f"S{draw.subscript(i + 1)} × Γ (A on circle {i + 1})", fontsize=9)
        lim = 2 * radius + tube
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_zlim(-lim, lim)
        ax.set_box_aspect((1, 1, 1), zoom=1.25)
        ax.view_init(elev=8, azim=-22)
        ax.axis("off")
    _legend(fig.axes[0], [("Sᵢ × {v}: B at v, common to the group", dict(color="black", lw=2.4))]
            + [(f"{{v}} × S{draw.subscript(j + 1)}: A at v, torus T(i,{j + 1}), the same circle "
                "in every group", dict(color=CIRCLE_COLOR[j], lw=2.2)) for j in range(N_CIRCLES)],
            loc="upper left", bbox_to_anchor=(0.0, 0.12))
    return (f"{N_CIRCLES ** 2} tori T(i,j) = S_i × S_j (schematic: Γ × Γ does not embed in R³); "
            "the black point is (v, v)")


def fig03_identifications(fig: Figure) -> str:
    """An interval with its ends identified is a circle; a square with opposite edges
    identified is a torus."""
    grid = fig.add_gridspec(2, 3, width_ratios=(1, 0.25, 1))
    for row in (0, 1):
        _arrow_panel(fig.add_subplot(grid[row, 1]))
    ax = fig.add_subplot(grid[0, 0])
    ax.plot([0, 1], [0, 0], color="#334155", lw=2)
    for x, name in ((0, "0"), (1, "1")):
        ax.plot(x, 0, "o", color=CIRCLE_COLOR[0], ms=7)
        ax.text(x, -0.12, name, ha="center", va="top", fontsize=10)
    ax.text(0.5, 0.12, "θ ∈ [0, 1],  0 ~ 1", ha="center", fontsize=9)
    ax.set_xlim(-0.2, 1.2)
    ax.set_ylim(-0.6, 0.6)
    ax.axis("off")
    ax = fig.add_subplot(grid[0, 2])
    draw.gamma(ax, 1, labels=False)
    ax.text(0.15, -0.15, "v: 0 = 1", fontsize=9, va="top")
    ax.plot(0, 0, "o", color=CIRCLE_COLOR[0], ms=7, zorder=5)
    ax.set_xlim(-1.6, 1.6)
    ax.set_ylim(-0.5, 2.3)
    ax = fig.add_subplot(grid[1, 0])
    draw.flat(ax, 1, removed=False, ticks=False, squares=[(0, 0)])
    _identify_edges(ax, 0, 0, colors=CIRCLE_COLOR[:2])
    ax.text(0.5, 0.5, "S¹ × S¹", ha="center", va="center", fontsize=10)
    ax = fig.add_subplot(grid[1, 2], projection="3d")
    _torus(ax, (0, 0, 0), 2.0, 0.8, color="#94a3b8", alpha=0.35)
    u = np.linspace(0, 2 * np.pi, 100)
    ax.plot(2.8 * np.cos(u), 2.8 * np.sin(u), 0 * u, color=CIRCLE_COLOR[0], lw=2.2)
    ax.plot(2 + 0.8 * np.cos(u), 0 * u, 0.8 * np.sin(u), color=CIRCLE_COLOR[1], lw=2.2)
    ax.set_xlim(-3, 3)
    ax.set_ylim(-3, 3)
    ax.set_zlim(-3, 3)
    ax.view_init(elev=28, azim=-60)
    ax.axis("off")
    return "edges with the same color and arrow are glued: bottom ~ top, left ~ right"


def _arrow_panel(ax: Axes) -> None:
    """An empty panel holding a big arrow (one picture turns into the next)."""
    ax.annotate("", xy=(0.9, 0.5), xytext=(0.1, 0.5), xycoords="axes fraction",
                arrowprops=dict(arrowstyle="-|>", lw=2.0, color="black", mutation_scale=22))
    ax.axis("off")


def _identify_edges(ax: Axes, i: int, j: int, colors=None) -> None:
    """Arrows on the edges of square (i, j): single on bottom/top (B at v: the circle S_i of A),
    double on left/right (A at v: the circle S_j of B), colored by circle."""
    x0, y0 = geo.square_origin(i), geo.square_origin(j)
    ca = CIRCLE_COLOR[i] if colors is None else colors[0]
    cb = CIRCLE_COLOR[j] if colors is None else colors[1]
    for y in (y0, y0 + 1):
        ax.plot([x0, x0 + 1], [y, y], color=ca, lw=1.6, zorder=2)
    for x in (x0, x0 + 1):
        ax.plot([x, x], [y0, y0 + 1], color=cb, lw=1.6, zorder=2)
    heads = np.array([[x0 + 0.55, y0], [x0 + 0.55, y0 + 1]])
    draw.arrowheads(ax, heads - (0.1, 0), heads, ca, length=0.07, zorder=3)
    heads = np.array([[x, y0 + dy] for x in (x0, x0 + 1) for dy in (0.5, 0.6)])
    draw.arrowheads(ax, heads - (0, 0.1), heads, cb, length=0.07, zorder=3)


def fig04_flat_product(fig: Figure) -> str:
    """The flat picture of Γ × Γ: the square (i, j) is the torus S_i × S_j."""
    ax = fig.subplots()
    draw.flat(ax, N_CIRCLES, removed=False)
    for i in range(N_CIRCLES):
        for j in range(N_CIRCLES):
            _identify_edges(ax, i, j)
            x0, y0 = float(geo.square_origin(i)), float(geo.square_origin(j))
            ax.text(x0 + 0.5, y0 + 0.5, f"T({i + 1},{j + 1})", ha="center", va="center",
                    fontsize=9, color="#334155")
    return ("x = θ_A, y = θ_B; edges of one color and arrow are one circle: bottom/top of "
            "column i = S_i × {v}, left/right of row j = {v} × S_j; all corners are (v, v)")


def fig05_flat_space(fig: Figure) -> str:
    """The flat picture of X = Γ × Γ − Δ: squares i ≠ j minus the corner, squares i = i cut along
    the removed diagonal into two triangles."""
    ax = fig.subplots()
    draw.flat(ax, N_CIRCLES, removed=True)
    for i in range(N_CIRCLES):
        for j in range(N_CIRCLES):
            _identify_edges(ax, i, j)
            x0, y0 = float(geo.square_origin(i)), float(geo.square_origin(j))
            if i == j:
                ax.text(x0 + 0.28, y0 + 0.72, r"$\theta_A<\theta_B$", ha="center", va="center",
                        fontsize=7)
                ax.text(x0 + 0.72, y0 + 0.28, r"$\theta_A>\theta_B$", ha="center", va="center",
                        fontsize=7)
            else:
                ax.text(x0 + 0.5, y0 + 0.5, "torus − pt", ha="center", va="center",
                        fontsize=7.5, color="#334155")
    squares = sum(i != j for i in range(N_CIRCLES) for j in range(N_CIRCLES))
    return (f"{squares} punctured squares (robots on different circles), {N_CIRCLES} pairs of "
            "triangles (same circle); the dashed diagonal and the open corners are removed")


# -- s.4.1: the network N and the homotopy H ------------------------------------------------------

def fig06_network(fig: Figure) -> str:
    """N in the flat picture, from the edge tables of ``wedgejax.network(3)``."""
    net = _net()
    ax = fig.subplots()
    _flat_with_network(ax, labels=True)
    _legend(ax, _KIND_LEGEND, loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=1)
    return (f"{net.num_nodes} nodes, {net.num_edges} semicircle edges, "
            f"{len(geo.border_circles(net))} cross segments (border circles) + "
            f"{len(geo.connecting_circles(net))} diagonal segments; b₁(N) = {net.betti_1}")


def _deformation(fig: Figure, i: int, j: int) -> None:
    net = _net()
    ts = (0.0, 1 / 3, 2 / 3, 1.0)
    axes = fig.subplots(1, len(ts))
    mine = [e for e in range(net.num_edges) if tuple(net.edge_circle[e]) == (i, j)]
    for ax, t in zip(axes, ts, strict=True):
        draw.flat(ax, N_CIRCLES, squares=[(i, j)], labels=False)
        for line in square_grid_lines(i, j, t=t):
            xy = geo.flat_xy(np.array([i, j]), line)
            ax.plot(xy[:, 0], xy[:, 1], color="#0369a1", lw=0.8, alpha=0.8, zorder=3)
        if t == 1.0:
            draw.network_flat(ax, net, edges=mine, lw=2.6)
        ax.set_title(f"$H_t$, t = {t:.2g}", fontsize=9)


def fig07_cross(fig: Figure) -> str:
    """The square (1, 2) deformed by H_t onto its cross V(1,2) ∪ H(1,2)."""
    _deformation(fig, 0, 1)
    return "grid lines of the square moved by wedgejax.homotopy; at t = 1 they lie on the cross"


def fig08_diagonal(fig: Figure) -> str:
    """The two triangles of square (1, 1) deformed by H_t onto the antipodal segments D(1)."""
    _deformation(fig, 0, 0)
    return ("grid lines of both triangles moved by wedgejax.homotopy; at t = 1 they lie on the "
            "antipodal segments θ_B = θ_A ± ½")


def fig09_traces(fig: Figure) -> str:
    """Traces t ↦ H_t(P) from a grid of start points in all nine squares."""
    net = _net()
    ax = fig.subplots()
    _flat_with_network(ax, faint=False)
    circles, angles = grid_configs(N_CIRCLES, 6)
    path = traces(circles, angles)
    draw.trace_lines(ax, geo.flat_xy(circles, path))
    node, edge, _ = geo.locate(net, circles, path[-1])
    on = int(np.sum((node >= 0) | (edge >= 0)))
    return (f"{len(circles)} traces computed by wedgejax.homotopy; {on} of {len(circles)} end on "
            "N (located on its nodes and edges)")


def fig10_figure_eight(fig: Figure) -> str:
    """The torus T(1,2) minus (v, v) retracts onto the figure eight V(1,2) ∪ H(1,2)."""
    net = _net()
    grid = fig.add_gridspec(1, 5, width_ratios=(1.2, 0.22, 1, 0.22, 1.2))
    ax = fig.add_subplot(grid[0], projection="3d")
    _torus(ax, (0, 0, 0), 2.0, 0.8, color="#94a3b8", alpha=0.3)
    rho, az = 2.0 + 0.8 * np.cos(np.pi / 3), -np.pi / 4
    hole = (rho * np.cos(az), rho * np.sin(az), 0.8 * np.sin(np.pi / 3))
    ax.scatter(*[[c] for c in hole], s=70, facecolors="white", edgecolors="black", zorder=8,
               depthshade=False)
    ax.text(hole[0] + 0.4, hole[1], hole[2] + 0.6, "(v, v) removed", fontsize=7, zorder=9)
    ax.set_xlim(-2.9, 2.9)
    ax.set_ylim(-2.9, 2.9)
    ax.set_zlim(-1.5, 1.5)
    ax.set_box_aspect((1, 1, 0.5), zoom=1.3)
    ax.view_init(elev=35, azim=-45)
    ax.axis("off")
    _arrow_panel(fig.add_subplot(grid[1]))
    _arrow_panel(fig.add_subplot(grid[3]))
    ax = fig.add_subplot(grid[2])
    draw.flat(ax, N_CIRCLES, squares=[(0, 1)], labels=False)
    circles, angles = grid_configs(N_CIRCLES, 8)
    keep = np.all(circles == (0, 1), axis=1)
    path = traces(circles[keep], angles[keep])
    draw.trace_lines(ax, geo.flat_xy(np.array([0, 1]), path), lw=0.7, head=0.03, dots=False)
    mine = [e for e in range(net.num_edges) if tuple(net.edge_circle[e]) == (0, 1)]
    draw.network_flat(ax, net, edges=mine, lw=2.6)
    _figure_eight(fig.add_subplot(grid[4]), net)
    return "traces from wedgejax.homotopy; the cross of the square is V(1,2) ∪ H(1,2), one node"


def _figure_eight(ax: Axes, net) -> None:
    cc = net.cc(0, 1)
    for sign, name, other in ((-1, "V(1,2)", net.ja(0)), (1, "H(1,2)", net.jb(1))):
        u = np.linspace(0, 2 * np.pi, 120)
        ax.plot(sign * (1 - np.cos(u)), np.sin(u),
                color=draw.KIND_COLOR[name[0]], lw=2.4)
        ax.plot(sign * 2, 0, "o", color="black", ms=5)
        ax.text(sign * 2.15, 0.0, net.node_names[other], ha="left" if sign > 0 else "right",
                va="center", fontsize=8)
        ax.text(sign * 1.0, 1.2, name, ha="center", fontsize=9, color=draw.KIND_COLOR[name[0]])
    ax.plot(0, 0, "D", color="black", mfc="white", ms=6)
    ax.text(0, -1.2, net.node_names[cc], ha="center", va="top", fontsize=8)
    ax.annotate("", xy=(0, -0.1), xytext=(0, -1.15), arrowprops=dict(arrowstyle="-", lw=0.6))
    ax.set_aspect("equal")
    ax.set_xlim(-3.2, 3.2)
    ax.set_ylim(-1.8, 1.8)
    ax.axis("off")


def fig11_cylinder(fig: Figure) -> str:
    """Square (1, 1) minus the diagonal: the triangles glued into a parallelogram, a cylinder,
    which retracts onto the connecting circle D(1)."""
    net = _net()
    axes = fig.subplots(1, 4, gridspec_kw=dict(width_ratios=(1, 1, 1.1, 0.9)))
    ax = axes[0]
    draw.flat(ax, N_CIRCLES, squares=[(0, 0)], labels=False)
    _identify_edges(ax, 0, 0)
    ax.set_title("two triangles", fontsize=9)
    ax = axes[1]
    # The lower triangle θ_A > θ_B moved up by one turn of θ_B: the parallelogram θ_A < y < θ_A+1.
    ax.fill([0, 0, 1, 1], [0, 1, 2, 1], color="#fff7ed", lw=0)
    ax.fill([0, 1, 1], [1, 2, 1], color="#fef3c7", lw=0)
    for xs, ys in (([0, 1], [0, 1]), ([0, 1], [1, 2])):
        ax.plot(xs, ys, color="#94a3b8", lw=0.9, ls=(0, (3, 2)))
    for xs, ys, c in (([0, 0], [0, 1], CIRCLE_COLOR[0]), ([1, 1], [1, 2], CIRCLE_COLOR[0])):
        ax.plot(xs, ys, color=c, lw=1.8)
        draw.arrow_along(ax, np.array([[xs[0], ys[0] + 0.45], [xs[0], ys[0] + 0.55]]), c,
                         size=11)
    circles, angles = grid_configs(N_CIRCLES, 8)
    keep = np.all(circles == (0, 0), axis=1)
    path = traces(circles[keep], angles[keep])
    lift = (angles[keep][:, 0] > angles[keep][:, 1]).astype(float)
    lifted = path + np.stack([np.zeros_like(lift), lift], -1)
    draw.trace_lines(ax, lifted, lw=0.7, head=0.03, dots=False)
    for e in geo.circle_edges(net, "D(1)"):
        seg = geo.edge_flat(net, e) + np.array([0.0, 1.0 if net.edge_start[e][0] >= 0.5 else 0])
        ax.plot(seg[:, 0], seg[:, 1], color=draw.KIND_COLOR["D"], lw=2.6)
    ax.set_aspect("equal")
    ax.set_xlim(-0.1, 1.1)
    ax.set_ylim(-0.1, 2.1)
    ax.axis("off")
    ax.set_title("parallelogram", fontsize=9)
    axes[2].remove()
    ax = fig.add_subplot(1, 4, 3, projection="3d")
    u, z = np.meshgrid(np.linspace(0, 2 * np.pi, 60), np.linspace(-1, 1, 12))
    ax.plot_surface(np.cos(u), np.sin(u), z, color="#fde68a", alpha=0.4, linewidth=0)
    w = np.linspace(0, 2 * np.pi, 100)
    ax.plot(np.cos(w), np.sin(w), 0 * w, color=draw.KIND_COLOR["D"], lw=2.6)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=25, azim=-60)
    ax.axis("off")
    ax.set_title("cylinder", fontsize=9)
    ax = axes[3]
    ax.plot(np.cos(w), np.sin(w), color=draw.KIND_COLOR["D"], lw=2.6)
    for m in (net.jb(0), net.ja(0)):
        angle = net.node_angle[m][0]
        xy = (np.cos(2 * np.pi * angle), np.sin(2 * np.pi * angle))
        ax.plot(*xy, "o", color="black", ms=5)
        ax.text(xy[0] * 1.25, xy[1] * 1.25 - 0.2, net.node_names[m], ha="center", fontsize=8)
    ax.set_aspect("equal")
    ax.set_xlim(-1.6, 1.6)
    ax.set_ylim(-1.6, 1.6)
    ax.axis("off")
    ax.set_title("circle D(1)", fontsize=9)
    return ("the core line θ_B = θ_A + ½ of the parallelogram is D(1) (both halves, from N's "
            "edge table); traces from wedgejax.homotopy")


# -- s.4.2: the chain C ----------------------------------------------------------------------------

def fig12_labels(fig: Figure) -> str:
    """Names of the segments of N. The paper's image is missing; the convention used here:
    S₁ … S₁₂ are the cross segments (border circles) in the order in which the zigzag circle
    meets them starting from JA(1): S₁ = V(1,2), S₂ = H(1,2), S₃ = H(3,2), …; the diagonal
    segments u, v, z are D(1), D(2), D(3), index 1 for the first half (θ_A ∈ (0, ½), the upper
    triangle θ_A < θ_B) and index 2 for the second half (the lower triangle)."""
    net = _net()
    labels = geo.segment_labels(net)
    ax = fig.subplots()
    _flat_with_network(ax, labels=False)
    for e in range(net.num_edges):
        name = net.edge_circle_name[e]
        if name in geo.border_circles(net):
            if not net.edge_names[e].endswith("second half"):
                continue
            text = labels[name]
        else:
            text = labels[net.edge_names[e]]
        mid = geo.edge_flat(net, e, 3)[1]
        ax.text(mid[0] + 0.02, mid[1] + 0.02, text, fontsize=9.5, zorder=8,
                color=draw.KIND_COLOR[draw.circle_kind(net, e)], fontweight="bold",
                bbox=dict(boxstyle="round,pad=0.08", fc="white", ec="none", alpha=0.8))
    order = ", ".join(f"{labels[c]} = {c}" for c in geo.chain_layout(N_CIRCLES).ring[:4])
    return (f"S_k in zigzag order from JA(1): {order}, …; u, v, z = D(1), D(2), D(3), index 1 = "
            "first half (upper triangle), 2 = second half")


def fig13_chain(fig: Figure) -> str:
    """The chain C computed from N: border circles strung in the zigzag order, connecting
    circles across."""
    net = _net()
    layout = geo.chain_layout(N_CIRCLES)
    ax = fig.subplots()
    labels = {c: t for c, t in geo.segment_labels(net).items() if c in net.circles}
    draw.chain(ax, layout, circle_labels=labels)
    _legend(ax, _KIND_LEGEND, loc="lower center", bbox_to_anchor=(0.5, -0.12))
    return (f"{len(net.circles)} circles of N = {len(geo.border_circles(net))} border + "
            f"{len(geo.connecting_circles(net))} connecting, joined at {net.num_nodes} nodes "
            "(crossings of the lenses are not nodes)")


def fig14_exterior_chain(fig: Figure) -> str:
    """The exterior semicircles (the zigzag circle's edges) in C."""
    net = _net()
    layout = geo.chain_layout(N_CIRCLES)
    ax = fig.subplots()
    ext = sorted(layout.exterior)
    draw.chain(ax, layout, edges=ext, colors={e: draw.KIND_COLOR["zigzag"] for e in ext},
               lw=3.0, faint_others=True)
    return f"{len(ext)} exterior semicircles of {len(geo.border_circles(net))} border circles"


def fig15_exterior_network(fig: Figure) -> str:
    """The exterior semicircles in the flat picture of N."""
    net = _net()
    ax = fig.subplots()
    _flat_with_network(ax, faint=True)
    ext = sorted(geo.exterior_edges(net))
    draw.network_flat(ax, net, edges=ext, color=draw.KIND_COLOR["zigzag"], lw=3.0, zorder=5)
    draw.nodes_flat(ax, net, labels=True)
    return ", ".join(net.edge_names[e].replace(" half", "") for e in ext[:4]) + ", … (the " \
        f"{len(ext)} edges of the zigzag circle)"


def fig16_horizontal_vertical(fig: Figure) -> str:
    """Vertical (V, A at a pole) and horizontal (H, B at a pole) circles in C."""
    net = _net()
    layout = geo.chain_layout(N_CIRCLES)
    ax = fig.subplots()
    colors = {e: draw.KIND_COLOR["faint"] for e in range(net.num_edges)
              if draw.circle_kind(net, e) == "D"}
    draw.chain(ax, layout, colors=colors, lw=2.4)
    _legend(ax, _KIND_LEGEND[:2], loc="lower center", bbox_to_anchor=(0.5, -0.08))
    kinds = [c[0] for c in geo.border_circles(net)]
    return f"{kinds.count('V')} vertical and {kinds.count('H')} horizontal circles"


# -- s.4.3: the bouquet B --------------------------------------------------------------------------

def _teardrop(ax: Axes, w: float, c: float = 1.3, h: float = 1.1, label: bool = True) -> None:
    u = np.linspace(0, 1, 120)
    ax.plot(-np.cos(np.pi * u) * (w + c * np.sin(np.pi * u)), h * np.sin(np.pi * u),
            color=draw.KIND_COLOR["zigzag"], lw=2.4)
    if w > 0:
        ax.plot(-w * np.cos(np.pi * u), -0.9 * w * np.sin(np.pi * u), color="#64748b", lw=1.6,
                ls=(0, (3, 2)))
    for x in {-w, w}:
        ax.plot(x, 0, "o", color="black", ms=5, zorder=5)
    if label:
        ax.text(0, -0.25 - 0.9 * w, "x = y" if w == 0 else "", ha="center", va="top", fontsize=8)
        if w > 0:
            ax.text(-w - 0.1, 0.05, "x", ha="right", fontsize=9)
            ax.text(w + 0.1, 0.05, "y", ha="left", fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlim(-1.9, 1.9)
    ax.set_ylim(-1.2, 1.4)
    ax.axis("off")


def fig17_teardrop(fig: Figure) -> str:
    """A circle with two distinguished points x, y: contracting its interior semicircle (dashed)
    joins x and y, and the exterior semicircle becomes a teardrop."""
    widths = (1.0, 0.6, 0.25, 0.0)
    for ax, w in zip(fig.subplots(1, len(widths)), widths, strict=True):
        _teardrop(ax, w)
    return "the interior semicircle (dashed) shrinks to the point x = y"


def _collapsed_ring(ax: Axes, k: int) -> int:
    """The ring of border circles with the interior semicircles of the first ``k`` contracted.

    Returns the number of loops drawn as teardrops.
    """
    layout = geo.chain_layout(N_CIRCLES)
    net = layout.net
    beads = layout.ring
    m = len(beads)
    width = np.where(np.arange(m) < k, 0.0, 2 * np.pi / max(m - k, 1))
    phi = np.pi / 2 + np.concatenate([[0.0], np.cumsum(width)])
    nodes = np.stack([np.cos(phi), np.sin(phi)], -1)
    merged = nodes[0] if k < m - 1 else np.zeros(2)
    loops = k + (2 if k == m - 1 else 0)
    spread = np.linspace(-1.0, 1.0, loops) * (np.pi * (1 - 1 / loops) if k == m - 1 else 1.1)
    drops = iter(np.pi / 2 + spread)
    s = np.linspace(0, 1, 61)
    for b, name in enumerate(beads):
        ext = [e for e in geo.circle_edges(net, name) if e in layout.exterior]
        kind_color = draw.KIND_COLOR[name[0]]
        if b < k or k == m - 1:
            ax.plot(*draw.petal(merged, next(drops), 0.75, 0.32).T, color=kind_color, lw=2)
            if k == m - 1 and b == m - 1:
                ax.plot(*draw.petal(merged, next(drops), 0.75, 0.32).T, color=kind_color, lw=2,
                        ls=(0, (3, 2)))
            continue
        p, q = nodes[b], nodes[b + 1]
        d = q - p
        left = np.array([-d[1], d[0]]) / np.linalg.norm(d)
        out = 1.0 if np.dot(left, (p + q) / 2) > 0 else -1.0
        for e, size, style in ((ext[0], 0.42, "-"), (None, -0.22, (0, (3, 2)))):
            pts = p + s[:, None] * d + out * size * np.linalg.norm(d) * np.sin(np.pi * s)[:, None] \
                * left
            ax.plot(pts[:, 0], pts[:, 1], color=kind_color if e is not None else "#64748b",
                    lw=2 if e is not None else 1.3, ls=style)
    ax.plot(*merged, "o", color="black", ms=4.5, zorder=5)
    if k < m - 1:
        ax.plot(*nodes[k + 1: m].T, "o", color="black", ms=3.5, zorder=5)
    ax.set_aspect("equal")
    ax.set_xlim(-1.5, 1.5)
    ax.set_ylim(-1.5, 1.9)
    ax.axis("off")
    return loops


def fig18_teardrops(fig: Figure) -> str:
    """The ring of border circles: contracting interior semicircles one by one (dashed) makes
    teardrops; after the last circle 11 + 2 = 13 teardrops remain."""
    net = _net()
    m = len(geo.border_circles(net))
    axes = fig.subplots(1, 3)
    counts = []
    for ax, k in zip(axes, (0, m // 2, m - 1), strict=True):
        counts.append(_collapsed_ring(ax, k))
        ax.set_title(f"{k} interior semicircles contracted", fontsize=9)
    border_edges = sum(1 for c in net.edge_circle_name if c in geo.border_circles(net))
    return (f"{counts[-1]} teardrops = b₁ of the border circles = {border_edges} semicircles − "
            f"{m} nodes + 1")


def fig19_bouquet(fig: Figure) -> str:
    """X ≃ N ≃ ∨₁₉ S¹: contract a spanning tree of N (networkx); each other edge is a petal."""
    net = _net()
    tree, petals = geo.spanning_tree(net)
    axes = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=(1, 1.15)))
    ax = axes[0]
    _flat_with_network(ax, faint=True)
    draw.network_flat(ax, net, edges=petals, lw=1.6, alpha=0.9)
    draw.network_flat(ax, net, edges=tree, color="black", lw=3.4, zorder=5)
    ax.set_title(f"spanning tree of N ({len(tree)} edges, black)", fontsize=9)
    ax = axes[1]
    for k, e in enumerate(petals):
        direction = np.pi / 2 + 2 * np.pi * k / len(petals)
        pts = draw.petal((0, 0), direction, 1.0, 0.26)
        ax.plot(pts[:, 0], pts[:, 1], color=draw.KIND_COLOR[draw.circle_kind(net, e)], lw=1.8)
        name = net.edge_names[e].replace(" first half", "¹").replace(" second half", "²")
        ax.text(1.2 * np.cos(direction), 1.2 * np.sin(direction), name, fontsize=6,
                ha="center", va="center")
    ax.plot(0, 0, "o", color="black", ms=5)
    ax.set_aspect("equal")
    ax.set_xlim(-1.45, 1.45)
    ax.set_ylim(-1.45, 1.45)
    ax.axis("off")
    ax.set_title(f"bouquet of {len(petals)} circles (¹/² = first/second half)", fontsize=9)
    return (f"{net.num_edges} edges − {len(tree)} tree edges = {len(petals)} petals = "
            f"b₁(N) = {net.betti_1}")


# -- s.6: states in N, C and Γ ---------------------------------------------------------------------

def _example_cross() -> list[tuple[np.ndarray, np.ndarray, str]]:
    """Two cross states: r(P_i) of the sample case (on a horizontal circle) and a point of the
    second semicircle of V(2,3) (on a vertical circle)."""
    case = sample_case()
    net = _net()
    e = net.edge_names.index("V(2,3) second half")
    return [(*case.config_at(1), "r(P_i)"), (*_edge_point(e, 0.4), "")]


def _states_figure(fig: Figure, states, highlight_edges=None) -> None:
    net = _net()
    ax_n, ax_c = fig.subplots(1, 2)
    _flat_with_network(ax_n, faint=True)
    layout = _chain(ax_c)
    if highlight_edges:
        draw.network_flat(ax_n, net, edges=highlight_edges, lw=2.6)
        draw.chain(ax_c, layout, edges=highlight_edges, lw=2.6, node_labels=False)
    for circle, angle, text in states:
        _mark_flat(ax_n, circle, angle, text)
        node, _, _ = geo.locate(net, np.asarray(circle)[None], np.asarray(angle)[None])
        _mark_chain(ax_c, layout, circle, angle, "" if node[0] >= 0 else text)
    ax_n.set_title("in N", fontsize=10)
    ax_c.set_title("in C", fontsize=10)


def _gamma_states(fig: Figure, states) -> None:
    axes = np.atleast_1d(fig.subplots(1, len(states)))
    for ax, (circle, angle, text) in zip(axes, states, strict=True):
        draw.gamma(ax, N_CIRCLES)
        draw.robots(ax, circle, angle)
        ax.set_title(text or _tex_config(circle, angle), fontsize=9)


def _state_note(states) -> str:
    from .._network import classify
    from .._retract import same_circle
    from .._space import Config

    names = ("node", "cross state", "diagonal state")
    out = []
    for circle, angle, _ in states:
        cfg = Config.of(circle, np.mod(angle, 1.0))
        state, _, _ = classify(cfg, same_circle(cfg), N_CIRCLES)
        out.append(f"{_tex_config(circle, angle)}: {names[int(state)]}")
    return "classified by the planner: " + "; ".join(out)


def fig20_cross_states(fig: Figure) -> str:
    """Cross states (on a border circle, not a node) in N and C."""
    net = _net()
    states = _example_cross()
    edges = [e for e in range(net.num_edges)
             if net.edge_circle_name[e] in ("H(1,2)", "V(2,3)")]
    _states_figure(fig, states, edges)
    return _state_note(states)


def fig21_cross_gamma(fig: Figure) -> str:
    """A cross state in Γ: one robot at a pole, the other on another circle, not at v or a pole."""
    states = _example_cross()[:1]
    _gamma_states(fig, states)
    return _state_note(states)


def _cc_states():
    net = _net()
    return [(*_node_config(m), net.node_names[m]) for m in range(net.num_nodes)
            if net.node_kind[m] == "CC"]


def fig22_cross_center(fig: Figure) -> str:
    """The cross centers CC(i, j) (both robots at poles) in N and C."""
    states = _cc_states()
    _states_figure(fig, states)
    return f"{len(states)} cross centers (nodes where a vertical and a horizontal circle meet)"


def fig23_cross_center_gamma(fig: Figure) -> str:
    """A cross center in Γ: the pole-pole position CC(1,2)."""
    states = _cc_states()[:1]
    _gamma_states(fig, states)
    return _state_note(states)


def _diagonal_states():
    case = sample_case()
    k = len(case.step) - 1
    return [(case.circle[k], np.mod(case.seg_start[k], 1.0), "r(P_f)")]


def fig24_diagonal_states(fig: Figure) -> str:
    """Diagonal states (on a connecting circle, not a node) in N and C."""
    net = _net()
    states = _diagonal_states()
    edges = [e for e in range(net.num_edges) if draw.circle_kind(net, e) == "D"]
    _states_figure(fig, states, edges)
    return _state_note(states)


def fig25_diagonal_gamma(fig: Figure) -> str:
    """A diagonal state in Γ: both robots on one circle, antipodal, neither at v."""
    states = _diagonal_states()
    _gamma_states(fig, states)
    return _state_note(states)


def _j_states():
    net = _net()
    return [(*_node_config(m), net.node_names[m]) for m in range(net.num_nodes)
            if net.node_kind[m] in ("JA", "JB")]


def fig26_j_states(fig: Figure) -> str:
    """The j-states JA(i) (vertical: B at v) and JB(j) (horizontal: A at v) in N and C.

    The paper's caption names N and Γ; its figure 27 shows Γ, so this one shows N and C.
    """
    states = _j_states()
    _states_figure(fig, states)
    return (f"{len(states)} j-points, each on three circles; in the flat picture a j-point has "
            "an image on every square edge where the robot at v may lie")


def fig27_j_gamma(fig: Figure) -> str:
    """A vertical j-state JA(1) and a horizontal j-state JB(2) in Γ (pole-vertex positions)."""
    net = _net()
    states = [s for s in _j_states() if s[2] in (net.node_names[net.ja(0)],
                                                   net.node_names[net.jb(1)])]
    _gamma_states(fig, states)
    return _state_note(states)


def fig28_ccw_network(fig: Figure) -> str:
    """The counterclockwise orientation of every edge of N (θ increasing: rightwards, upwards) and
    of C."""
    net = _net()
    ax_n, ax_c = fig.subplots(1, 2)
    draw.flat(ax_n, N_CIRCLES)
    draw.network_flat(ax_n, net, arrows=True)
    draw.nodes_flat(ax_n, net, labels=False)
    draw.chain(ax_c, geo.chain_layout(N_CIRCLES), arrows=True, node_labels=False)
    ax_n.set_title("in N", fontsize=10)
    ax_c.set_title("in C", fontsize=10)
    return "every edge stored in its ccw orientation (the moving robots' θ increase)"


def fig29_ccw_gamma(fig: Figure) -> str:
    """Counterclockwise direction in Γ: θ increases from v through the pole back to v."""
    ax = fig.subplots()
    draw.gamma(ax, N_CIRCLES, thetas=True)
    return "θ = 0 at v, ¼, ½ at the pole, ¾, back to v"


# -- s.6.1: the zigzag circle ----------------------------------------------------------------------

def zigzag_numbers() -> dict[int, str]:
    """Node → its position 1 … 12 along the zigzag circle (from JA(1))."""
    cycle = _net().zigzag_cycle()
    return {m: str(k + 1) for k, m in enumerate(cycle)}


def fig30_zigzag(fig: Figure) -> str:
    """The zigzag circle, counterclockwise, in N and in C; nodes numbered in its order."""
    net = _net()
    edges = geo.zigzag_edges(net)
    numbers = zigzag_numbers()
    ax_n, ax_c = fig.subplots(1, 2)
    _flat_with_network(ax_n, faint=True)
    draw.network_flat(ax_n, net, edges=edges, color=draw.KIND_COLOR["zigzag"], lw=2.8,
                      arrows=True, zorder=5)
    draw.nodes_flat(ax_n, net, numbers=numbers, fontsize=7.5)
    layout = geo.chain_layout(N_CIRCLES)
    draw.chain(ax_c, layout, edges=edges, colors={e: draw.KIND_COLOR["zigzag"] for e in edges},
               lw=2.8, arrows=True, faint_others=True,
               numbers={m: f"{numbers[m]} {net.node_names[m]}" for m in numbers})
    ax_n.set_title("in N", fontsize=10)
    ax_c.set_title("in C", fontsize=10)
    names = " → ".join(net.node_names[m] for m in net.zigzag_cycle()[:4])
    return f"{len(edges)} moves through all {len(numbers)} nodes: {names} → …"


def fig31_zigzag_gamma(fig: Figure) -> str:
    """Positions along the first six moves of the zigzag circle in Γ: the robot at a pole stays,
    the other moves counterclockwise on the allowed semicircles (shaded): the two semicircles
    that the zigzag circle lets it use while the first robot sits at that pole."""
    net = _net()
    edges = geo.zigzag_edges(net)
    axes = fig.subplots(2, 3).ravel()
    for ax, e in zip(axes, edges[: len(axes)], strict=True):
        draw.gamma(ax, N_CIRCLES, labels=False)
        still = int(np.argmin(np.abs(net.edge_end[e] - net.edge_start[e])))
        pole_circle = net.edge_circle[e][still]
        allowed = [f for f in edges if net.edge_start[f][still] == net.edge_end[f][still] == 0.5
                   and net.edge_circle[f][still] == pole_circle]
        for f in allowed:
            mover = 1 - still
            draw.highlight_arc(ax, int(net.edge_circle[f][mover]), net.edge_start[f][mover],
                               net.edge_end[f][mover], N_CIRCLES)
        circle, angle = _edge_point(e, 0.5)
        s = np.linspace(0.05, 0.95, 20)[:, None]
        path = net.edge_start[e] + s * (net.edge_end[e] - net.edge_start[e])
        draw.gamma_trail(ax, np.broadcast_to(circle, path.shape), path, 1 - still, N_CIRCLES)
        draw.robots(ax, circle, angle)
        a, b = (net.node_names[m] for m in net.edge_nodes[e])
        ax.set_title(f"{a} → {b}", fontsize=9)
    return "allowed semicircles computed from the zigzag edges with the same robot at that pole"


# -- s.6.3: the sample case ------------------------------------------------------------------------

def _full_path(num: int = 401) -> tuple[np.ndarray, np.ndarray]:
    from ..planners import plan_paths

    case = sample_case()
    c = plan_paths(case.start, case.goal, num_samples=num)
    return np.asarray(c.circle), np.asarray(c.angle, float)


def _sample_flat(ax: Axes, faint_path: bool = True) -> None:
    _flat_with_network(ax, faint=True)
    if faint_path:
        draw.flat_path(ax, *_full_path(), color="#fda4af", lw=1.3, arrow=False, zorder=4)


def _endpoint_labels(k: int, end: bool) -> str:
    """The paper's name of the configuration at the start/end of segment ``k`` of the sample."""
    net = _net()
    case = sample_case()
    s = len(case.step)
    nodes = [net.node_names[int(m)] for m in np.asarray(case.plan.nodes)]
    names = {(0, False): "$P_i$", (0, True): "$P_i^*$", (1, False): "$P_i^*$",
             (1, True): f"${{CN}}_i$ = {nodes[0]}", (s - 2, False): f"${{CN}}_f$ = {nodes[1]}",
             (s - 2, True): "$P_f^*$", (s - 1, False): "$P_f^*$", (s - 1, True): "$P_f$"}
    return names.get((k, end), "")


def _step_in_flat(ax: Axes, k: int, reverse: bool, color: str) -> None:
    case = sample_case()
    circle, angle = segment_samples(case, k, reverse=reverse)
    draw.flat_path(ax, circle, angle, color=color, lw=2.8)
    for end in (False, True):
        label = _endpoint_labels(k, end)
        offset = (0.04, -0.11) if label.startswith("${CN}") else (0.04, 0.04)
        _mark_flat(ax, *case.config_at(k, end), label, color=color, offset=offset)


def _step_in_chain(ax: Axes, layout, k: int, reverse: bool, color: str) -> None:
    case = sample_case()
    circle, angle = segment_samples(case, k, reverse=reverse)
    draw.chain_path(ax, layout, circle, angle, color=color)
    for end in (False, True):
        config = case.config_at(k, end)
        if not np.isnan(layout.points(config[0][None], config[1][None])[0, 0]):
            _mark_chain(ax, layout, *config, _endpoint_labels(k, end), color=color)


def _step_in_gamma(fig: Figure, parts: list[tuple[int, bool, str]], cols: int | None = None
                   ) -> None:
    """One Γ panel per (segment, reversed, title): ghost robots at the start, trails, robots at
    the end."""
    case = sample_case()
    cols = len(parts) if cols is None else cols
    rows = -(-len(parts) // cols)
    axes = np.atleast_1d(fig.subplots(rows, cols)).ravel()
    for ax, (k, reverse, title) in zip(axes, parts, strict=False):
        circle, angle = segment_samples(case, k, reverse=reverse)
        draw.gamma(ax, N_CIRCLES, arrows=False)
        draw.robots(ax, circle[0], angle[0], alpha=0.3, labels=False)
        same = circle[0, 0] == circle[0, 1]
        for r in range(2):
            draw.gamma_trail(ax, circle, angle, r, N_CIRCLES, offset=0.12 * r if same else 0.0)
        draw.robots(ax, circle[-1], angle[-1])
        ax.set_title(title, fontsize=9)
    for ax in axes[len(parts):]:
        ax.remove()


def fig32_preliminary_x(fig: Figure) -> str:
    """Preliminary step in X: P_i and P_f move along the traces of H onto N."""
    case = sample_case()
    ax = fig.subplots()
    _sample_flat(ax)
    _step_in_flat(ax, 0, False, draw.STEP_COLOR[0])
    _step_in_flat(ax, len(case.step) - 1, True, draw.STEP_COLOR[0])
    return f"P_i = {SAMPLE_PAIR[0]}, P_f = {SAMPLE_PAIR[1]}; the whole planned path in pink"


def fig33_preliminary_gamma(fig: Figure) -> str:
    """Preliminary step in Γ: on different circles the robots move until one is at its pole; on
    one circle they move apart until antipodal."""
    case = sample_case()
    _step_in_gamma(fig, [(0, False, r"$P_i \to P_i^*$"),
                         (len(case.step) - 1, True, r"$P_f \to P_f^*$")])
    return "faded: start; arrows: the motion along H"


def _first_third(fig: Figure, parts) -> None:
    ax_n, ax_c = fig.subplots(1, 2)
    _sample_flat(ax_n)
    layout = _chain(ax_c)
    for k, reverse, color in parts:
        _step_in_flat(ax_n, k, reverse, color)
        _step_in_chain(ax_c, layout, k, reverse, color)
    ax_n.set_title("in N", fontsize=10)
    ax_c.set_title("in C", fontsize=10)


def _states_note() -> str:
    case = sample_case()
    names = ("node", "cross state", "diagonal state")
    si, sf = (names[int(s)] for s in np.asarray(case.plan.states))
    ni, nf = (_net().node_names[int(m)] for m in np.asarray(case.plan.nodes))
    return f"r(P_i) is a {si} → CN_i = {ni}; r(P_f) is a {sf} → CN_f = {nf}"


def fig34_first_nc(fig: Figure) -> str:
    """First step in N and C: P_i* to CN_i, and P_f* to CN_f (the third step reversed)."""
    case = sample_case()
    _first_third(fig, [(1, False, draw.STEP_COLOR[1]), (len(case.step) - 2, True,
                                                        draw.STEP_COLOR[1])])
    return _states_note()


def fig35_first_gamma(fig: Figure) -> str:
    """First step in Γ: the robot off its pole goes to it (cross state); on one circle both turn
    counterclockwise until one reaches v (diagonal state)."""
    case = sample_case()
    _step_in_gamma(fig, [(1, False, r"$P_i^* \to {CN}_i$"),
                         (len(case.step) - 2, True, r"$P_f^* \to {CN}_f$")])
    return _states_note()


def fig36_second_nc(fig: Figure) -> str:
    """Second step in N and C: the moves along the zigzag circle from CN_i to CN_f, numbered."""
    case = sample_case()
    moves = case.segments(2)
    ax_n, ax_c = fig.subplots(1, 2)
    _sample_flat(ax_n, faint_path=False)
    layout = _chain(ax_c)
    for number, k in enumerate(moves, 1):
        circle, angle = segment_samples(case, k)
        draw.flat_path(ax_n, circle, angle, color=draw.STEP_COLOR[2], lw=2.8)
        pts = draw.chain_path(ax_c, layout, circle, angle, color=draw.STEP_COLOR[2])
        # The move's number: beside the straight move in N, on the curved one in C (beside
        # it, the first number would cover the label of the node CC(1,2)).
        for ax, xy, (dx, ha) in ((ax_n, geo.flat_pieces(circle, angle)[0], (0.04, "left")),
                                 (ax_c, pts, (0.0, "center"))):
            mid = xy[len(xy) // 2]
            ax.text(mid[0] + dx, mid[1] + dx, str(number), fontsize=9, fontweight="bold",
                    ha=ha, va="baseline" if dx else "center", color=draw.STEP_COLOR[2], zorder=11,
                    bbox=dict(boxstyle="circle,pad=0.15", fc="white", ec=draw.STEP_COLOR[2]))
    for k, end in ((moves[0], False), (moves[-1], True)):
        text = _endpoint_labels(1, True) if not end else _endpoint_labels(len(case.step) - 2,
                                                                           False)
        _mark_flat(ax_n, *case.config_at(k, end), text, color="black", offset=(0.04, -0.11))
        _mark_chain(ax_c, layout, *case.config_at(k, end), text, color="black")
    ax_n.set_title("in N", fontsize=10)
    ax_c.set_title("in C", fontsize=10)
    return f"{len(moves)} counterclockwise moves along the zigzag circle (wedgejax.plan)"


def fig37_second_gamma(fig: Figure) -> str:
    """Second step in Γ, one panel per zigzag move: each move turns one robot counterclockwise
    between pole-vertex and pole-pole positions."""
    case = sample_case()
    moves = case.segments(2)
    net = _net()
    parts = []
    for number, k in enumerate(moves, 1):
        a, b = (net.node_names[m] for m in net.edge_nodes[_edge_of(k)])
        parts.append((k, False, f"move {number}: {a} → {b}"))
    _step_in_gamma(fig, parts, cols=3)
    return f"{len(moves)} moves; the robot that moves changes circle only at v"


def _edge_of(k: int) -> int:
    """The edge of N that main segment ``k`` of the sample runs along."""
    case = sample_case()
    circle, angle = segment_samples(case, k, num=3)
    _, edge, _ = geo.locate(_net(), circle[1:2], angle[1:2])
    return int(edge[0])


def fig38_third_nc(fig: Figure) -> str:
    """Third step in N and C: CN_f to P_f*, the first step of P_f reversed."""
    case = sample_case()
    _first_third(fig, [(len(case.step) - 2, False, draw.STEP_COLOR[3])])
    return _states_note()


def fig39_third_gamma(fig: Figure) -> str:
    """Third step in Γ: both robots turn clockwise on one circle back to the antipodal r(P_f)."""
    case = sample_case()
    _step_in_gamma(fig, [(len(case.step) - 2, False, r"${CN}_f \to P_f^*$")])
    return "the first step of P_f, reversed"


def fig40_final_nc(fig: Figure) -> str:
    """Final step: P_f* back to P_f along the trace of H reversed. (The paper's caption repeats
    "in N and C: CN_f → P_f*"; the final step leaves N, so it is drawn in X, and in C the point
    P_f* where the path leaves C.)"""
    case = sample_case()
    k = len(case.step) - 1
    ax_n, ax_c = fig.subplots(1, 2)
    _sample_flat(ax_n)
    _step_in_flat(ax_n, k, False, draw.STEP_COLOR[4])
    layout = _chain(ax_c)
    _mark_chain(ax_c, layout, *case.config_at(k), "P_f*", color=draw.STEP_COLOR[4])
    ax_n.set_title("in X", fontsize=10)
    ax_c.set_title(r"in C (the path leaves C at $P_f^*$)", fontsize=10)
    return "the preliminary step of P_f, reversed"


def fig41_final_gamma(fig: Figure) -> str:
    """Final step in Γ: the robots leave the network position for P_f."""
    case = sample_case()
    _step_in_gamma(fig, [(len(case.step) - 1, False, r"$P_f^* \to P_f$")])
    return f"P_f = {SAMPLE_PAIR[1]}"
