"""The paper's figures, regenerated headlessly from the library's computed objects.

``render_figures(out, only=None, fmt="png")`` draws the 41 figures of the paper (numbered as in
its ``\\caption`` order) into ``out`` as ``figNN_<slug>.<fmt>``, with the caption as title and
file metadata, plus ``plan.gif`` (the sample plan animated) and the index page ``README.md``,
which states the command that produced it (:func:`figures_command`). matplotlib is imported
only inside the drawing functions (Agg canvas, no pyplot state).
"""

from __future__ import annotations

from ._animate import animate_plan
from ._registry import FIGURES, FigureSpec, figure_spec
from ._render import FORMATS, figures_command, render_figure, render_figures, write_index
from ._scene import SAMPLE_PAIR

__all__ = [
    "render_figures", "render_figure", "write_index", "animate_plan", "FIGURES", "FigureSpec",
    "figure_spec", "figures_command", "FORMATS", "SAMPLE_PAIR",
]
