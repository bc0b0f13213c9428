"""Draw the layers of wedgejax: docs/images/architecture.png (docs/architecture.md).

    python docs/_draw_architecture.py

The picture is drawn from the data below alone (it imports nothing of the package): each box is
a layer with its modules, every layer imports only layers below it, and the arrows name the
main imports between them.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch  # noqa: E402

OUT = Path(__file__).resolve().parent / "images" / "architecture.png"

# Colours by role: the data and the common vocabulary, the two-robot and k-robot mathematics, the
# planners, the front door, and what is built on the planners.
COLOURS = {
    "base": "#eceff1", "two": "#e3f2fd", "k": "#e8f5e9", "planner": "#ede7f6",
    "door": "#c5cae9", "client": "#fff8e1", "outside": "#fce4ec",
}
EDGES = {"door": "#283593"}

# (key, x, y, width, height, colour, title, modules, what it is for); x, y in percent.
BOXES = [
    ("cli", 65, 91, 30, 9, "outside", "command line", "_cli, analysis/_command",
     "wedgejax plan | analyze | figures"),
    ("render", 5, 91, 58, 9, "outside", "render/", "figures, animations, analyzer maps",
     "matplotlib; never imported by the core"),
    ("analysis", 5, 78, 29, 10, "client", "analysis/", "jump, analyze_pairs, run_analysis",
     "a planner as a black box: (P_i, P_f) ↦ paths"),
    ("diff", 36, 78, 29, 10, "client", "differentiable",
     "_differentiable, _refine,\n_optimal, _geometry", "lengths, gradients, refinement"),
    ("kapi", 67, 78, 28, 10, "client", "krobots (names)", "plan_k, sample_k, …",
     "the front door with GraphPlanner"),
    ("door", 5, 64, 90, 10, "door", "front door: planners/_api, planners/_deform",
     "plan  sample  path_at  plan_paths  plan_paths_chunked  domain  is_node_point  retract  "
     "homotopy",
     "resolve_planner → prepare (validate eagerly, else Status codes) → jit, planner static"),
    ("planners", 5, 50, 90, 10, "planner", "planners/",
     "AbstractPlanner   NetworkPlanner   GraphPlanner   your planner   default_planner",
     "frozen, hashable; plan, is_node_point, jump_distance, explain: pure and traceable"),
    ("words2", 5, 38, 43, 8, "two", "words", "_explain", "a plan of N in sentences"),
    ("kernels", 52, 38, 43, 8, "k", "kernels and words", "krobots/_planner, _circle, _explain",
     "the plan through G; one circle; sentences"),
    ("retract2", 5, 26, 43, 8, "two", "retraction onto N", "_retract", "H_t and r for two robots"),
    ("retractk", 52, 26, 43, 8, "k", "retraction onto G", "krobots/_retract, _config",
     "r : Conf_k(Γ) → G, k robots in text"),
    ("network", 5, 14, 43, 8, "two", "network N and routes", "_network, _routes",
     "nodes, semicircles; ZigzagRoutes, ShortestRoutes"),
    ("graph", 52, 14, 28, 8, "k", "graph G and routes", "krobots/_graph, _routes",
     "vertices, edges, fixed routes"),
    ("homology", 82, 14, 13, 8, "base", "topology", "_homology", "b_i, TC"),
    ("tracks", 5, 2, 20, 8, "base", "tracks/", "Wedge(n)", "the track Γ"),
    ("space", 27, 2, 36, 8, "base", "space", "_space, _plan", "Config, status, distances; Plan"),
    ("base", 65, 2, 30, 8, "base", "foundations", "_status, _jit, _steps, _types",
     "Status, error_if, jit, step names"),
]

# (from, to, where on the source's bottom edge, where on the target's top edge): A imports B.
ARROWS = [
    ("cli", "door", 1 / 30, 61 / 90), ("render", "door", 30 / 58, 30 / 90),
    ("analysis", "door", 0.5, 0.17), ("diff", "door", 0.5, 0.5), ("kapi", "door", 0.5, 0.83),
    ("door", "planners", 0.5, 0.5),
    ("planners", "words2", 0.2, 0.5), ("planners", "kernels", 0.8, 0.5),
    ("words2", "retract2", 0.5, 0.5), ("kernels", "retractk", 0.5, 0.5),
    ("retract2", "network", 0.5, 0.5), ("retractk", "graph", 0.3, 0.5),
]


def _box(ax, x, y, w, h, colour, title, modules, what) -> None:
    edge = EDGES.get(colour, "#78909c")
    ax.add_patch(FancyBboxPatch((x, y), w, h, boxstyle="round,pad=0,rounding_size=0.8",
                                facecolor=COLOURS[colour], edgecolor=edge,
                                linewidth=2.0 if colour == "door" else 1.0))
    ax.text(x + 1, y + h - 1.2, title, ha="left", va="top", fontsize=10.5, fontweight="bold",
            color="#1a237e" if colour == "door" else "#263238")
    ax.text(x + 1, y + h - 3.6, modules, ha="left", va="top", fontsize=8.6,
            family="DejaVu Sans Mono", color="#37474f", linespacing=1.15)
    ax.text(x + 1, y + 1.0, what, ha="left", va="bottom", fontsize=8.6, color="#455a64",
            style="italic")


def draw(out: Path = OUT) -> Path:
    """Draw the picture into ``out`` (PNG) and return the path."""
    fig = plt.figure(figsize=(11, 9.7), dpi=110)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(0, 100)
    ax.set_ylim(0, 105)
    ax.axis("off")
    boxes = {key: (x, y, w, h) for key, x, y, w, h, *_ in BOXES}
    for _, *box in BOXES:
        _box(ax, *box)
    for source, target, at_source, at_target in ARROWS:
        sx, sy, sw, _ = boxes[source]
        tx, ty, tw, th = boxes[target]
        ax.add_patch(FancyArrowPatch((sx + at_source * sw, sy), (tx + at_target * tw, ty + th),
                                     arrowstyle="-|>", mutation_scale=12, color="#546e7a",
                                     linewidth=1.1, shrinkA=1, shrinkB=1))
    ax.text(5, 102.6, "Every layer imports only layers below it (arrows: the main imports)",
            ha="left", va="center", fontsize=11, color="#263238")
    for x, colour, label in ((70, "two", "two robots: N"), (84, "k", "k robots: G")):
        ax.add_patch(FancyBboxPatch((x, 101.7), 2.2, 1.8, boxstyle="square,pad=0",
                                    facecolor=COLOURS[colour], edgecolor="#78909c",
                                    linewidth=0.8))
        ax.text(x + 3, 102.6, label, ha="left", va="center", fontsize=9, color="#263238")
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, metadata={"Software": None})
    plt.close(fig)
    return out


if __name__ == "__main__":
    print(draw())
