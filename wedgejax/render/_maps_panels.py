"""The panels of the analyzer's maps, each drawn on a given axes: the jump map, the detection
map (with its magnified window), the rule map and the scaling plot, in the frame of the flat
picture of X (:func:`_frame`)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from ._maps_images import _display, _slope
from ._maps_layout import _legend, _title_room, _wrap
from ._maps_style import (
    _BLACK,
    _BLUE,
    _COLLISION,
    _GREEN,
    _GREY,
    _LABEL_PT,
    _LEGEND_PT,
    _MISMATCH,
    _ORANGE,
    _PANEL_PT,
    _PREDICTED_BAND,
    _PURPLE,
    _SKY,
    _TICK_PT,
    _VERMILLION,
    DOMAIN_COLORS,
)
from ._maps_text import _SCALING_WORDS, RULES, _count

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..analysis import SliceAxes

_LETTERS = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"


ZOOM_SAMPLES = 15
"""Side of the magnified window of the detection map, in samples (a window on a vertex line)."""


def _frame(ax: Axes, n: int, title: str, axes: SliceAxes | None = None) -> None:
    """Axes of the flat picture: angles 0, ½, 1 below and left, circles above and right.

    A square's edges 0 and 1 are both the junction v; between two squares the tick reads "1|0"
    (the end of one circle, the start of the next). ``axes`` (k ≠ 2 robots): the robots on x
    and y, and a second title line saying which robots vary and where the others are fixed
    (two lines where one would pass the room beside the panel, :func:`_title_room`).
    """
    x, y = ("A", "B") if axes is None else (_LETTERS[r] for r in axes.robots)
    ticks = [k + f for k in range(n) for f in (0.0, 0.5)] + [n]
    names = ["0" if k == 0 else "1|0" for k in range(n)]
    names = [x for k in range(n) for x in (names[k], "½")] + ["1"]
    ax.set_xticks(ticks, names, fontsize=_TICK_PT)
    ax.set_yticks(ticks, names, fontsize=_TICK_PT)
    ax.set_xlim(0, n)
    ax.set_ylim(0, n)
    ax.set_aspect("equal")
    centres = [k + 0.5 for k in range(n)]
    top = ax.secondary_xaxis("top")
    top.set_xticks(centres, [f"{x} on circle {k + 1}" for k in range(n)], fontsize=_TICK_PT)
    right = ax.secondary_yaxis("right")
    right.set_yticks(centres, [f"{y} on circle {k + 1}" for k in range(n)], fontsize=_TICK_PT,
                     rotation=90, va="center")
    for axis in (top, right):
        axis.tick_params(length=0)
    for spine in [*ax.spines.values(), *top.spines.values(), *right.spines.values()]:
        spine.set_color(_GREY)
        spine.set_linewidth(0.6)
    ax.set_xlabel(f"robot {x}: turns from the junction v (0 and 1 are both v)",
                  fontsize=_LABEL_PT)
    ax.set_ylabel(f"robot {y}: turns from v (0 and 1 are both v)", fontsize=_LABEL_PT)
    if axes is not None:
        room = _title_room(ax)
        label = _wrap(axes.label, room, _PANEL_PT, bold=True)
        if "\n" in label:          # too wide: the robots that vary, then those fixed
            label = "\n".join(_wrap(part, room, _PANEL_PT, bold=True)
                              for part in axes.label.split("; "))
        title = f"{title}\n{label}"
    ax.set_title(title, fontsize=_PANEL_PT, weight="bold")


def jump_map(ax: Axes, images: Mapping[str, np.ndarray], n_circles: int, delta: float,
             title: str | None = None, axes: SliceAxes | None = None):
    """J(δ) over the slice, log colour scale, thin lines widened, collisions grey.

    The legend names the bright (jump) and dark (continuous) ends with the measured values.

    Args:
        ax: the axes to draw on.
        images: the slice's images (:func:`slice_images`), each ``(nR, nR)``.
        n_circles: n.
        delta: the δ of ``images["jump"]``.
        title: the panel's title (a default says what is shown).
        axes: for k ≠ 2 robots, the robots the slice varies and those it fixes (labels).

    Returns:
        The image artist, for a colorbar.
    """
    from matplotlib.colors import LogNorm
    from matplotlib.patches import Patch

    jump, det = images["jump"], images["detected"]
    finite = np.isfinite(jump)
    positive = jump[finite & (jump > 0)]
    lo = max(float(positive.min()), delta * 1e-2) if positive.size else delta
    norm = LogNorm(vmin=lo, vmax=max(1.0, lo * 10))
    shown, extent = _display(np.where(finite, np.maximum(jump, lo), np.nan), n_circles, grow=1)
    im = ax.imshow(shown, origin="lower", extent=extent, norm=norm, cmap="magma",
                   interpolation="nearest")
    cmap = im.get_cmap()
    handles = []
    on, off = jump[finite & det], jump[finite & ~det]
    if on.size:
        handles.append(Patch(color=cmap(norm(float(on.min()))), label=(
            f"bright: the path jumps, J ≥ {on.min():.2g} at every detected point")))
    if off.size:
        handles.append(Patch(color=cmap(norm(max(float(np.median(off)), lo))), label=(
            f"dark: the path moves little (median J = {np.median(off):.2g}, "
            f"largest {off.max():.2g} = {off.max() / delta:.3g} × δ)")))
        handles.append(Patch(color=cmap(norm(max(float(np.quantile(off, 0.999)), lo))), label=(
            "purple glow at the square corners: both robots near v. The path is steep there "
            "(a small nudge moves it more) but still continuous: its move shrinks with δ")))
    _layer(ax, np.isnan(images["domain"]), n_circles, _GREY, grow=1, zorder=3)
    handles.append(Patch(fc=_GREY, ec=_GREY,
                         label="grey diagonal: collision, both robots at the same point "
                               "(not allowed, skipped)"))
    _legend(ax, handles)
    _frame(ax, n_circles, title or f"How far the path moves when the start moves by δ = {delta:g}",
           axes)
    return im


def _layer(ax: Axes, mask: np.ndarray, n: int, color: str, grow: int, alpha: float = 1.0,
           zorder: float = 2) -> None:
    """A boolean image drawn in one colour where True (transparent elsewhere)."""
    from matplotlib.colors import ListedColormap

    shown, extent = _display(mask, n, grow=grow)
    ax.imshow(np.where(shown > 0, 1.0, np.nan), origin="lower", extent=extent,
              cmap=ListedColormap([color]), alpha=alpha, interpolation="nearest", zorder=zorder)


def _mark(ax: Axes, mask: np.ndarray, n: int, marker: str, **style: Any) -> None:
    """Loud markers at the display blocks of ``mask`` (a ring for "o", a cross otherwise)."""
    shown, (lo, hi, _, _) = _display(mask, n)
    r, c = np.nonzero(shown > 0)
    step = (hi - lo) / shown.shape[0]
    colors: dict[str, Any] = ({"facecolors": "none", "edgecolors": _MISMATCH["color"]}
                              if marker == "o" else {"color": _MISMATCH["color"]})
    ax.scatter(lo + (c + 0.5) * step, lo + (r + 0.5) * step, marker=marker, s=_MISMATCH["s"],
               linewidths=_MISMATCH["linewidths"], zorder=_MISMATCH["zorder"], **colors,
               **style)


def _zoom(ax: Axes, images: Mapping[str, np.ndarray], n: int) -> bool:
    """Magnify a window on the vertex line x = 1 (A at v), y ≈ 0.3: every sample as a dot.

    Predicted samples get a wide blue disc, detected ones a black dot on top, the others a small
    grey dot; mismatches a vermillion ring. Drawn only when a square has at least 4 windows'
    worth of samples (R ≥ 4 · ZOOM_SAMPLES) and n ≥ 2. Returns whether it was drawn.
    """
    side = images["detected"].shape[0]
    r = side // n
    if n < 2 or r < 4 * ZOOM_SAMPLES:
        return False
    h = ZOOM_SAMPLES // 2
    cols = np.arange(r - h, r + h + 1)
    rows = np.arange(int(0.3 * r) - h, int(0.3 * r) + h + 1)
    det = images["detected"][np.ix_(rows, cols)]
    pred = images["predicted"][np.ix_(rows, cols)]
    valid = np.isfinite(images["domain"][np.ix_(rows, cols)])
    x, y = np.meshgrid(cols * n / side, rows * n / side)
    inset = ax.inset_axes((1.13, 0.04, 0.72, 0.72), transform=ax.transData, label="magnified")
    inset.scatter(x[pred], y[pred], s=150, color=_SKY, alpha=_PREDICTED_BAND["alpha"],
                  linewidths=0)
    inset.scatter(x[valid & ~det], y[valid & ~det], s=3, color=_GREY, linewidths=0)
    inset.scatter(x[det], y[det], s=14, color=_BLACK, linewidths=0, zorder=3)
    bad = det != pred
    inset.scatter(x[bad], y[bad], s=60, facecolors="none", edgecolors=_VERMILLION,
                  linewidths=1.8, zorder=4)
    pad = 0.6 * n / side
    inset.set_xlim(x.min() - pad, x.max() + pad)
    inset.set_ylim(y.min() - pad, y.max() + pad)
    inset.set_xticks([])
    inset.set_yticks([])
    inset.set_title("magnified:\none dot per start", fontsize=_LEGEND_PT - 1, pad=2,
                    linespacing=1.0)
    for spine in inset.spines.values():
        spine.set_color(_GREY)
    ax.indicate_inset_zoom(inset, edgecolor=_GREY, alpha=1.0, lw=1.0)
    return True


def detection_map(ax: Axes, images: Mapping[str, np.ndarray], n_circles: int,
                  title: str | None = None, axes: SliceAxes | None = None) -> dict[str, int]:
    """Predicted set as a wide translucent band, detected samples as black marks over it.

    Disagreements are loud vermillion marks: crosses where detected but not predicted, rings
    where predicted but not detected; their legend entries are there even when empty ("none").
    A magnified window shows the samples one by one (when R ≥ 4 · :data:`ZOOM_SAMPLES`).

    Args:
        ax: the axes to draw on.
        images: the slice's images (:func:`slice_images`), each ``(nR, nR)``.
        n_circles: n.
        title: the panel's title.
        axes: for k ≠ 2 robots, the robots the slice varies and those it fixes (labels).

    Returns:
        Sample counts: ``detected``, ``predicted``, ``detected_not_predicted``,
        ``predicted_not_detected``.
    """
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    det, pred = images["detected"], images["predicted"]
    extra, missed = det & ~pred, pred & ~det
    _layer(ax, pred, n_circles, _SKY, grow=4, alpha=_PREDICTED_BAND["alpha"])
    _layer(ax, det, n_circles, _BLACK, grow=1, zorder=3)
    _mark(ax, extra, n_circles, "x")
    _mark(ax, missed, n_circles, "o")
    counts = {"detected": int(det.sum()), "predicted": int(pred.sum()),
              "detected_not_predicted": int(extra.sum()),
              "predicted_not_detected": int(missed.sum())}
    starts = int(np.isfinite(images["domain"]).sum())
    handles = [
        Patch(**_PREDICTED_BAND, label=f"predicted jumps: one robot exactly at v "
                                       f"({counts['predicted']:,} starts)"),
        Line2D([], [], color=_BLACK, lw=3, marker="o", ms=4,
               label=f"detected jumps: {counts['detected']:,} of the {starts:,} grid starts "
                     "shown here, goal fixed"),
        Line2D([], [], color=_VERMILLION, marker="x", ms=9, mew=2.2, ls="",
               label=f"mismatch, detected but not predicted: "
                     f"{_count(counts['detected_not_predicted'])}"),
        Line2D([], [], color=_VERMILLION, marker="o", mfc="none", ms=9, mew=2.2, ls="",
               label=f"mismatch, predicted but not detected: "
                     f"{_count(counts['predicted_not_detected'])}")]
    if _zoom(ax, images, n_circles):
        handles.append(Line2D([], [], color=_GREY, marker="o", ms=3, ls="",
                              label="magnified: a sampled start without a jump"))
    _legend(ax, handles)
    _frame(ax, n_circles, title or "Where the path jumps: detected (black) vs predicted (blue)",
           axes)
    return counts


def domain_map(ax: Axes, images: Mapping[str, np.ndarray], n_circles: int,
               title: str | None = None, elsewhere: str = "", axes: SliceAxes | None = None
               ) -> None:
    """The planner's rules U', V', W' over the slice (:func:`~wedgejax.domain`), collisions white.

    Rule boundaries (one sample wide) are widened by the max-pooling and one dilation, higher
    rule on top; the skipped collision points are drawn over them. Every rule has a legend
    entry; one absent from the slice says why (and ``elsewhere``, e.g. where it is shown).

    Args:
        ax: the axes to draw on.
        images: the slice's images (:func:`slice_images`), each ``(nR, nR)``.
        n_circles: n.
        title: the panel's title.
        elsewhere: text appended to the entry of a rule absent from the slice.
        axes: for k ≠ 2 robots, the robots the slice varies and those it fixes (labels).
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    dom = images["domain"]
    shown, extent = _display(dom, n_circles, grow=1)
    ax.imshow(shown, origin="lower", extent=extent, cmap=ListedColormap(DOMAIN_COLORS),
              vmin=-0.5, vmax=2.5, interpolation="nearest")
    _layer(ax, np.isnan(dom), n_circles, _COLLISION, grow=1, zorder=3)
    present = {int(d) for d in np.unique(dom) if np.isfinite(d)}
    why = {0: "it needs an ordinary goal", 1: "it needs exactly one of start, goal special",
           2: "it needs a special goal"}
    handles = [Patch(fc=DOMAIN_COLORS[d], ec=_GREY, lw=0.5,
                     label=RULES[d] if d in present else
                     f"{RULES[d]} (not in this slice: {why[d]}{elsewhere})") for d in range(3)]
    handles.append(Patch(fc=_COLLISION, ec=_GREY, lw=0.5,
                         label="white: collision, both robots at the same point (not allowed)"))
    _legend(ax, handles)
    _frame(ax, n_circles, title or "Which rule of the planner applies", axes)


def scaling_plot(ax: Axes, scaling: Mapping[str, Any]) -> list[tuple[str, float]]:
    """J(δ) against δ, log-log, for the named pairs of the analyzer's scaling sweep.

    Each pair's legend entry says what it is in plain words and its slope between the two
    smallest δ (about 0: a jump, about 1: continuous).

    Args:
        ax: the axes to draw on.
        scaling: ``{"deltas": [...], "jump": {name: [J per δ]}}``
            (:func:`~wedgejax.analysis.scaling`).

    Returns:
        ``[(name, slope), ...]``.
    """
    deltas = np.asarray(scaling["deltas"], float)
    styles = [(_VERMILLION, "o", "-"), (_BLUE, "s", "-"), (_GREEN, "^", "-"),
              (_PURPLE, "D", "-."), (_ORANGE, "v", ":"), (_SKY, "P", "--")]
    slopes = []
    for k, (name, jumps) in enumerate(scaling["jump"].items()):
        jumps = np.asarray(jumps, float)
        slope = _slope(deltas, jumps)
        slopes.append((name, slope))
        color, marker, ls = styles[k % len(styles)]
        verdict = "jumps" if slope < 0.5 else "continuous"
        ax.loglog(deltas, jumps, marker=marker, ls=ls, ms=6, lw=2.2, color=color,
                  label=f"{_SCALING_WORDS.get(name, name)}: slope {slope:.2f}, {verdict}")
    ax.loglog(deltas, deltas, color=_GREY, ls="--", lw=1.6, label="J = δ: slope 1 (continuous)")
    ax.set_xlabel("size δ of the nudge to the start (shrinking →)", fontsize=_LABEL_PT)
    ax.set_ylabel("how far the path moves, J(δ)", fontsize=_LABEL_PT)
    ax.invert_xaxis()
    ax.grid(True, which="major", color="#E5E5E5", lw=0.8)
    _legend(ax, ax.get_legend_handles_labels()[0])
    ax.set_title("Flat line: a jump; slope 1: continuous", fontsize=_PANEL_PT, weight="bold")
    return slopes
