"""The geometry of the analyzer's figures: columns of square plot, legend and caption under a
headline (:func:`_layout`), room made for the drawn legends (:func:`_fit`), legends, colorbars
and text wrapped to a width in inches. Agg canvas, no pyplot state."""

from __future__ import annotations

import textwrap
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ._maps_style import _CAPTION_PT, _HEAD_PT, _LABEL_PT, _LEGEND_PT, _SUB_PT, _TICK_PT

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

_BELOW_IN = 0.75
"""Inches under a flat picture taken by its tick labels and x label (the legend starts there)."""


def _figure_of(ax: Axes) -> Figure:
    """The figure ``ax`` is drawn on (a top-level Figure: the layout reads its size)."""
    from matplotlib.figure import Figure

    fig = ax.get_figure()
    if not isinstance(fig, Figure):
        raise TypeError(f"the axes must belong to a top-level Figure, got {type(fig).__name__}")
    return fig


def _new_figure(size: tuple[float, float]) -> Figure:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=size)
    FigureCanvasAgg(fig)
    return fig


def _wrap(text: str, width_in: float, size: float, bold: bool = False) -> str:
    """``text`` wrapped to about ``width_in`` inches at font ``size`` (points)."""
    per_char = size / 72 * (0.64 if bold else 0.56)
    return textwrap.fill(text, max(30, int(width_in / per_char)))


def _title_room(ax: Axes) -> float:
    """The width in inches a title centred over ``ax`` may take: twice the distance from the
    axes' centre to the figure's nearer side or halfway to the next panel beside it (colorbars
    aside), less a margin."""
    fig = _figure_of(ax)
    w, _ = fig.get_size_inches()
    box = ax.get_position()
    centre = (box.x0 + box.x1) / 2 * w
    half = min(centre, w - centre)
    for other in fig.axes:
        b = other.get_position()
        beside = b.y0 < box.y1 and box.y0 < b.y1 and (b.x1 <= box.x0 or box.x1 <= b.x0)
        if beside and other.get_label() != "<colorbar>":
            half = min(half, abs((b.x0 + b.x1) / 2 * w - centre) / 2)
    return 2 * half - 0.2


def _legend(ax: Axes, handles: Sequence[Any]) -> None:
    """The legend under the axes, past the tick labels and x label; long labels wrapped."""
    w, h = _figure_of(ax).get_size_inches()
    box = ax.get_position()
    for handle in handles:
        handle.set_label(_wrap(handle.get_label(), box.width * w + 0.1, _LEGEND_PT))
    ax.legend(handles=list(handles), loc="upper left",
              bbox_to_anchor=(-0.02, -_BELOW_IN / (box.height * h)), fontsize=_LEGEND_PT,
              frameon=False, handlelength=2.2, borderaxespad=0.0)


def _colorbar(ax: Axes, im: Any) -> None:
    """A slim colorbar right of a flat picture (past its circle labels)."""
    fig = _figure_of(ax)
    box = ax.get_position()
    w, _ = fig.get_size_inches()
    cax = fig.add_axes((box.x1 + 0.42 / w, box.y0 + 0.1 * box.height, 0.14 / w, 0.8 * box.height),
                       label="<colorbar>")
    bar = fig.colorbar(im, cax=cax)
    bar.set_label("J (log scale)", fontsize=_LABEL_PT)
    bar.ax.tick_params(labelsize=_TICK_PT)


def _layout(col_in: float | Sequence[float], title: tuple[str, str], captions: Sequence[str],
            side: float = 4.5, legend_lines: int = 4) -> tuple[Figure, list[Axes]]:
    """A figure with a headline and one column per caption: square plot, legend, caption.

    ``col_in``: the width of every column, or of each, in inches. Heights in inches: headline,
    title and top labels (1.0), the plot (``side``), ticks and x label (:data:`_BELOW_IN`),
    legend (``legend_lines`` lines; :func:`_fit` makes room if the drawn legends need more),
    caption. The headline is also the figure's label (``fig.get_label()``), used by
    :func:`save_maps` and the index.
    """
    cols = [float(c) for c in np.broadcast_to(col_in, (len(captions),))]
    starts = np.concatenate([[0.0], np.cumsum(cols)])
    width = float(starts[-1])
    head = _wrap(title[0], width - 0.4, _HEAD_PT, bold=True)
    sub = _wrap(title[1], width - 0.6, _SUB_PT)
    nh, ns = head.count("\n") + 1, sub.count("\n") + 1
    texts = [_wrap(c, w - 0.45, _CAPTION_PT) for c, w in zip(captions, cols, strict=True)]
    line_in = _CAPTION_PT * 1.25 / 72
    caption_in = line_in * max(t.count("\n") + 1 for t in texts) + 0.25
    legend_in = _LEGEND_PT * 1.6 / 72 * legend_lines + 0.15
    head_pt = 1.3 * (_HEAD_PT * nh + _SUB_PT * ns) / 72
    head_in = 0.2 + head_pt + 0.2
    height = head_in + 1.0 + side + _BELOW_IN + legend_in + caption_in
    fig = _new_figure((width, height))
    fig.set_label(f"{title[0]}. {title[1]}")
    fig.text(0.5, 1 - 0.2 / height, head, ha="center", va="top", fontsize=_HEAD_PT,
             weight="bold")
    fig.text(0.5, 1 - (0.25 + 1.3 * _HEAD_PT * nh / 72) / height, sub, ha="center", va="top",
             fontsize=_SUB_PT, color="#333333")
    axes = []
    bottom = _BELOW_IN + legend_in + caption_in
    for start, text in zip(starts, texts, strict=False):
        axes.append(fig.add_axes(((start + 0.85) / width, bottom / height, side / width,
                                  side / height)))
        fig.text((start + 0.25) / width, caption_in / height, text, ha="left", va="top",
                 fontsize=_CAPTION_PT, color="#222222", label="<caption>")
    return fig, axes


def _fit(fig: Figure, gap_in: float = 0.15) -> Figure:
    """Make room between the drawn legends and the captions: the figure grows, never overlaps.

    Everything above the captions' top moves up by the missing height (axes in inches kept, so
    the legends move with their axes).
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = fig.canvas
    if not isinstance(canvas, FigureCanvasAgg):
        raise TypeError(f"the figure needs an Agg canvas, got {type(canvas).__name__}")
    renderer = canvas.get_renderer()
    w, h = fig.get_size_inches()
    dpi = fig.dpi
    captions = [t for t in fig.texts if t.get_label() == "<caption>"]
    if not captions:
        return fig
    top = max(t.get_position()[1] for t in captions) * h              # inches from the bottom
    legends = [lg for ax in fig.axes if (lg := ax.get_legend()) is not None]
    low = min((lg.get_window_extent(renderer).y0 / dpi for lg in legends), default=top + gap_in)
    extra = top + gap_in - low
    if extra <= 0:
        return fig
    new_h = h + extra
    for ax in fig.axes:
        box = ax.get_position()
        if box.y0 * h >= top:
            ax.set_position((box.x0, (box.y0 * h + extra) / new_h, box.width,
                             box.height * h / new_h))
    for t in fig.texts:
        x, y = t.get_position()
        y_in = y * h + (extra if y * h > top else 0.0)
        t.set_position((x, y_in / new_h))
    fig.set_size_inches(w, new_h)
    return fig
