"""Headless maps of the continuity analyzer (``wedgejax analyze``), readable without the paper.

Each map shows a slice of X × X: the goal P_f fixed, the start P_i over the flat picture of X
(n² unit squares; x = robot A's angle on circle i, y = robot B's angle on circle j, both as a
fraction of a turn from the junction v; circles numbered from 1). :func:`save_maps` writes

- ``analyzer_jump.png``: the jump J(δ) of P_i ↦ path(P_i, P_f), log colour scale;
- ``analyzer_detected.png``: the detected discontinuities on the predicted set;
- ``analyzer_domains.png``: the planner's three rules U', V', W' (generic and node-point P_f);
- ``analyzer_scaling.png``: J(δ) against δ for representative pairs (flat = jump, slope 1 =
  continuous);
- ``analyzer_proof.png``: jump, detection and rules side by side under the verdict;
- ``index.html``: every map with one paragraph.

Every map has a headline computed from the summary, a plain-words caption under each panel and
a legend for every colour and line style; the captions say in words what the goal is, how the
detector decides (:func:`detector_rule`) and where the run's samples come from
(:func:`sample_groups`). Type is sized to stay legible at about 900 px wide. The palette is
Okabe–Ito (colour-blind safe); sets of measure zero (lines of samples) are max-pooled and
widened by a few display pixels, so they survive downscaling. matplotlib is imported inside
the functions (Agg canvas, no pyplot state).
"""

from __future__ import annotations

import html
import math
import os
import re
import textwrap
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ..analysis import AnalysisResult, SliceAxes

_LETTERS = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"

__all__ = ["slice_images", "jump_map", "detection_map", "domain_map", "scaling_plot",
           "jump_figure", "detection_figure", "domains_figure", "scaling_figure",
           "proof_figure", "headline", "caption", "save_maps", "sample_groups", "goal_words",
           "detector_rule", "DOMAIN_COLORS", "RULES"]

# Okabe–Ito colours.
_BLACK, _ORANGE, _SKY, _GREEN = "#000000", "#E69F00", "#56B4E9", "#009E73"
_BLUE, _VERMILLION, _PURPLE, _GREY = "#0072B2", "#D55E00", "#CC79A7", "#7F7F7F"

DOMAIN_COLORS = ("#D9D9D9", _ORANGE, _BLUE)
"""Colours of U' (neither endpoint a node point), V' (exactly one), W' (both)."""

RULES = ("rule 1 (U'): neither start nor goal is a special point",
         "rule 2 (V'): exactly one of start, goal is a special point",
         "rule 3 (W'): both start and goal are special points")
"""Plain-words names of the planner's domains U', V', W' (legend entries)."""

_SPECIAL = ("A special (node) point: one robot exactly at the junction v, or the two robots on "
            "different circles at equal distance from v (a cross centre).")
_SPECIAL_K = ("For k robots a special point is one whose retraction r(P) is a vertex of the "
              "graph G: one robot exactly at v, or v empty with the two smallest normalized "
              "distances (m + 1)·min(θ, 1 − θ) to v equal (m the robots on that circle) or "
              "the smallest at least 1.")
_PREDICTED_BAND: dict[str, Any] = dict(color=_SKY, alpha=0.6)
_MISMATCH: dict[str, Any] = dict(color=_VERMILLION, s=90, linewidths=2.2, zorder=6)
_COLLISION = "#FFFFFF"

# Font sizes (points): readable when the 1600 px proof picture is shown about 900 px wide.
_TICK_PT, _LABEL_PT, _LEGEND_PT, _CAPTION_PT, _PANEL_PT = 10, 10.5, 10.5, 11.5, 12.5
_HEAD_PT, _SUB_PT = 17, 12.5
_BELOW_IN = 0.75
"""Inches under a flat picture taken by its tick labels and x label (the legend starts there)."""

MAX_PIXELS = 320
"""Images wider than this are max-pooled for display, so one-sample lines (the vertex lines
θ = 0, the cross-centre diagonals) stay visible: a shown pixel is the largest jump, any
detection, the highest domain of its block."""


def slice_images(result: AnalysisResult, resolution: int, n_circles: int = 3
                 ) -> dict[str, np.ndarray]:
    """Per-sample arrays of a :func:`~wedgejax.analysis.slice_grid` result as images.

    Args:
        result: the analysis of the slice's nR · nR starts, in the grid's order.
        resolution: R, samples per square side.
        n_circles: n.

    Returns:
        ``jump`` (J at the smallest δ, NaN at skipped points), ``detected``, ``predicted``
        (bool) and ``domain`` (float, NaN at skipped points), each ``(nR, nR)``; row = θ_B,
        column = θ_A.

    Raises:
        ValueError: ``result`` does not have (nR)² samples.
    """
    side = int(n_circles) * int(resolution)
    if result.size != side * side:
        raise ValueError(f"a slice of n={n_circles}, R={resolution} has {side * side} samples, "
                         f"got {result.size}")
    valid = np.asarray(result.valid)

    def image(x, fill):
        return np.where(valid, x, fill).reshape(side, side)

    return {"jump": image(np.asarray(result.jump)[:, -1], np.nan),
            "detected": image(np.asarray(result.discontinuous), False),
            "predicted": image(np.asarray(result.predicted), False),
            "domain": image(np.asarray(result.domain).astype(float), np.nan)}


# -- display helpers -----------------------------------------------------------------------------

def _display(image: np.ndarray, n: int, grow: int = 0, max_pixels: int = MAX_PIXELS
             ) -> tuple[np.ndarray, tuple[float, float, float, float]]:
    """A square image ready for ``imshow``: torus closed, max-pooled, widened; with its extent.

    θ = 1 is v again, so row and column 0 (a robot at v) are repeated after the last ones. The
    image is max-pooled by f = ⌈side / max_pixels⌉ (blocks centred on the samples θ = 0 when f
    divides R) and then dilated ``grow`` times by a 3×3 maximum. NaN only where all is NaN.
    """
    side = image.shape[0]
    x = np.asarray(image, float)
    x = np.where(np.isnan(x), -np.inf, x)
    x = np.concatenate([x, x[:1]], 0)
    x = np.concatenate([x, x[:, :1]], 1)
    f = -(-side // max_pixels)
    lead = f // 2
    pad = -(side + 1 + lead) % f
    x = np.pad(x, ((lead, pad), (lead, pad)), constant_values=-np.inf)
    m = x.shape[0] // f
    x = x.reshape(m, f, m, f).max(axis=(1, 3))
    for _ in range(grow):
        p = np.pad(x, 1, constant_values=-np.inf)
        x = np.max([p[1 + a: 1 + a + m, 1 + b: 1 + b + m]
                    for a in (-1, 0, 1) for b in (-1, 0, 1)], axis=0)
    unit = n / side
    lo = (-lead - 0.5) * unit
    hi = lo + m * f * unit
    return np.where(np.isneginf(x), np.nan, x), (lo, hi, lo, hi)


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


def _num(x: float | None) -> str:
    """A fraction in [0, 1] as text, rounded down: "1.0" only when exactly 1."""
    if x is None:
        return "n/a"
    if x == 1:
        return "1.0"
    return f"{math.floor(x * 1e4) / 1e4:.4f}"


def _count(k: int) -> str:
    return "none" if k == 0 else f"{k:,}"


# -- the panels ----------------------------------------------------------------------------------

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


ZOOM_SAMPLES = 15
"""Side of the magnified window of the detection map, in samples (a window on a vertex line)."""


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


_SCALING_WORDS = {
    "vertex (A at v)": "robot A exactly at the junction v",
    "cross center (α = β)": "cross centre: A, B equally far from v on different circles",
    "generic": "an ordinary start",
    "near (v, v)": "both robots very close to v",
    "v-empty vertex (d̃₁ = d̃₂)": "two robots' normalized distances to v tie (a v-empty vertex)",
}


def _slope(deltas: np.ndarray, jumps: np.ndarray) -> float:
    """Log-log slope of J(δ) between the two smallest δ (1: continuous, 0: a jump).

    A path that does not move at the smallest δ (J = 0) has slope +inf (continuous); NaN where
    J is NaN.
    """
    if jumps[-1] == 0:
        return math.inf
    with np.errstate(divide="ignore"):
        return float(np.log(jumps[-2] / jumps[-1]) / np.log(deltas[-2] / deltas[-1]))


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


# -- headlines and captions ----------------------------------------------------------------------

def headline(summary: Mapping[str, Any]) -> tuple[str, str]:
    """The verdict of a run as (headline, sub-line), computed from :func:`summarize`'s numbers.

    The headline counts the detected discontinuities on the predicted set with precision and
    recall (rounded down: "1.0" only when exact); the sub-line says in plain words whether the
    two sets agree and, with per-group summaries, where the samples come from.

    Args:
        summary: ``samples``, ``discontinuous``, ``predicted``, ``true_positives``,
            ``precision``, ``recall`` (None: undefined) and optionally ``n_circles`` and
            ``groups`` (name → its summary with ``samples``; see :func:`sample_groups`).

    Returns:
        ``(headline, sub_line)``.
    """
    tp, det, pred = summary["true_positives"], summary["discontinuous"], summary["predicted"]
    line = (f"{tp:,} of {det:,} detected discontinuities lie on the predicted set; "
            f"precision {_num(summary['precision'])}, recall {_num(summary['recall'])}")
    n, k = summary.get("n_circles"), summary.get("n_robots", 2)
    robots = "two robots" if k == 2 else f"{k} robots" if k != 1 else "one robot"
    who = f"{robots} on {n} circles" if n else f"{robots} on circles"
    pairs = f"Over {summary['samples']:,} start/goal pairs of {who} joined at one point v"
    fp, fn = det - tp, pred - tp
    if fp == fn == 0 and det:
        sub = (f"{pairs}, the planned path jumps exactly where one robot sits at v "
               f"({pred:,} predicted, all found) and nowhere else.")
    else:
        sub = (f"{pairs}: jumps where none is predicted: {_count(fp)}; predicted jumps not "
               f"found: {_count(fn)}.")
    groups = sample_groups(summary)
    if groups:
        parts = [f"{k:,} {_GROUP_WORDS[name]}" for name, k in groups.items() if k]
        sub += f" The {summary['samples']:,} pairs: {', '.join(parts)}."
    return line, sub


_GROUP_WORDS = {"slices": "on grid slices (one shown below)",
                "random": "random start/goal pairs anywhere",
                "targeted": "targeted pairs near the special points"}


def sample_groups(summary: Mapping[str, Any]) -> dict[str, int]:
    """Where the judged samples of a run come from: grid slices, random, targeted pairs.

    Args:
        summary: a run's summary with ``groups`` (name → summary with ``samples``): the names
            ``slice`` and ``node_slice`` are grid slices, ``random`` the random pairs, all
            others targeted pairs.

    Returns:
        ``{"slices": k, "random": k, "targeted": k}``, summing to ``summary["samples"]``; empty
        without ``groups``.

    Raises:
        ValueError: the groups do not add up to ``summary["samples"]``.
    """
    if "groups" not in summary:
        return {}
    out = {"slices": 0, "random": 0, "targeted": 0}
    for name, group in summary["groups"].items():
        kind = ("slices" if name in ("slice", "node_slice") else
                "random" if name == "random" else "targeted")
        out[kind] += int(group["samples"])
    if sum(out.values()) != summary["samples"]:
        raise ValueError(f"the groups hold {sum(out.values()):,} samples, the summary "
                         f"{summary['samples']:,}")
    return out


def goal_words(goal: str) -> str:
    """A configuration written ``A=2:0.35,B=3:0.80`` (or with more robots, C, D, …) in words.

    Args:
        goal: the text of :meth:`~wedgejax.Config.parse` (robot=circle:fraction of a turn).

    Returns:
        ``"A on circle 2 at 0.35 turn, B on circle 3 at 0.80 turn"``; ``goal`` itself when it
        is not of that form.
    """
    matches = [re.fullmatch(r"\s*([A-Z])\s*=\s*(\d+)\s*:\s*([0-9.eE+-]+)\s*", p)
               for p in goal.split(",")]
    parts = [m for m in matches if m is not None]
    if not parts or len(parts) != len(matches):
        return goal
    return ", ".join(f"{m[1]} on circle {m[2]} at {m[3]} turn" for m in parts)


def _goal_text(goal: str) -> str:
    return f"{goal_words(goal)} (written {goal})"


def detector_rule(summary: Mapping[str, Any]) -> str:
    """The detector's rule in plain words, with the run's δ values and κ.

    A start is a jump when J(δ₂) ≥ κ·δ₂ and J(δ₂) ≥ √(δ₂/δ₁)·J(δ₁) (δ₁ > δ₂ the last two
    nudge sizes): the move is well above the nudge and does not shrink in proportion with it.

    Args:
        summary: ``deltas`` and optionally ``kappa`` (default: the analyzer's κ).

    Returns:
        One or two sentences.
    """
    d1, d2 = summary["deltas"][-2:]
    kappa = summary.get("kappa")
    if kappa is None:
        from ..analysis import KAPPA as kappa
    r = d1 / d2
    return (f"The analyzer nudges each start by δ₁ = {d1:g} and δ₂ = {d2:g} in several "
            f"directions. A start counts as a jump when, at δ₂, the path moves by at least "
            f"{kappa:g} × δ₂ and that move shrinks less than {math.sqrt(r):.2g} times when the "
            f"nudge shrinks {r:g} times: a continuous path's move shrinks {r:g} times too.")


_BLACK_BOX = ("The analyzer treats the planner as a black box: it only plans nudged pairs and "
              "measures how far the paths move. The prediction comes from the mathematics (a "
              "jump exactly where one robot sits at v), not from the planner's code.")


def _times(x: float | None) -> str:
    return "n/a" if x is None else f"{x:.3g}\u00a0×\u00a0δ"      # no line break inside


def caption(summary: Mapping[str, Any]) -> str:
    """The verdict in full: the headline, cross centres, and each rule's largest J/δ.

    Args:
        summary: the :func:`headline` numbers, ``deltas``, ``removable_max_ratio``, ``U``,
            ``V``, ``W``.

    Returns:
        A paragraph of plain text.
    """
    line, sub = headline(summary)
    return f"{line}. {sub} {_details(summary)}"


def _details(summary: Mapping[str, Any]) -> str:
    d2 = summary["deltas"][-1]
    return (f"Predicted: a start or goal with a robot within "
            f"δ = {d2:g} of v. {detector_rule(summary)} Cross centres (A and B on different "
            f"circles, equally far from v) "
            f"lie on a rule boundary but are no jump: there the path moves by at most "
            f"{_times(summary['removable_max_ratio'])}. Within one rule of the planner the path "
            f"moves by at most {_times(summary['U'])}, {_times(summary['V'])}, "
            f"{_times(summary['W'])} (rules 1, 2, 3): each rule is continuous. {_PROPORTIONAL} "
            f"{_BLACK_BOX}")


_PROPORTIONAL = ("\"At most c × δ\" means the path moves in proportion to the nudge: it "
                 "shrinks to nothing with δ, so it is continuous, however steep (large c); a jump "
                 "moves by a fixed amount whatever δ.")


_JUMP_CAPTION = (
    "The planner computes a collision-free motion of both robots from a start to a goal. "
    "Each point is a start: robot A at x, robot B at y (see the axes); the goal is fixed. "
    "Ticks count turns from the junction v on each circle: 0 and 1 are both v. "
    "Colour: J, how far the whole planned path moves (its worst point, in turns along the "
    "circles) when the start is nudged by δ\u00a0=\u00a0{delta:g} in several directions; log "
    "scale. "
    "Bright lines are jumps; thin lines are drawn a few pixels wide so they stay visible. "
    "Near the square corners both robots are close to v: the path is steep there (a nudge "
    "moves it more) but continuous.")

_SCALING_CAPTION = (
    "Each line is one start/goal pair; the start is nudged by δ (x axis, shrinking to the "
    "right) and J is how far the whole path moves. A line that stays flat is a jump; one "
    "parallel to the grey line shrinks with the nudge. Slopes are measured between the two "
    "smallest δ. Close to v the path is steep but continuous: it moves a lot until δ is "
    "smaller than the robots' distance to v.")


def _agreement(counts: Mapping[str, int]) -> str:
    fp, fn = counts["detected_not_predicted"], counts["predicted_not_detected"]
    if fp == fn == 0:
        return ("Every black mark lies inside the blue band and the band carries black all "
                "along: detected = predicted.")
    return (f"Vermillion marks are disagreements: jumps outside the band (crosses): "
            f"{_count(fp)}; band samples without a jump (rings): {_count(fn)}.")


def _detection_caption(counts: Mapping[str, int], goal: str,
                       summary: Mapping[str, Any] | None = None) -> str:
    rule = f" {detector_rule(summary)}" if summary is not None else ""
    return ("Each point is a start: robot A at x, robot B at y (see the axes); the goal is "
            f"fixed: {_goal_text(goal)}. Blue band: where the theory predicts a jump, one robot "
            "exactly at the junction v (the edges of the squares). Black: where the analyzer "
            f"measured one, a move of the path that does not shrink with the nudge.{rule} "
            + _agreement(counts) + " " + _BLACK_BOX)


def _rules_caption(images: Mapping[str, np.ndarray], goal: str, general: bool = True,
                   axes: SliceAxes | None = None) -> str:
    """What the rule map of a slice shows; ``general`` starts with what the rules are."""
    dom = images["domain"]
    special = bool(np.any(dom[np.isfinite(dom)] == 2))
    rules = ("The planner follows one of three rules, chosen by whether start and goal are "
             f"special (U', V', W' are the paper's names for their domains). "
             f"{_SPECIAL if axes is None else _SPECIAL_K} ") if general else ""
    where = ("" if special else " Rule 3 needs a special goal: it appears in the second panel "
             "of analyzer_domains.png.")
    return (f"{rules}The goal ({goal_words(goal)}) is {'a' if special else 'not a'} special "
            f"point, so the start decides between rules {'2 and 3' if special else '1 and 2'}."
            f"{where if general else ''} The rule "
            + ("changes on the square edges (a robot at v: a real jump) and on the diagonals of "
               "the squares with A, B on different circles (cross centres: the rule changes, "
               "the path does not jump)." if axes is None else
               "changes on the square edges (a robot at v: a real jump) and where two robots' "
               "normalized distances to v tie (a v-empty vertex: the rule changes, the path "
               "does not jump)."))


# -- figures -------------------------------------------------------------------------------------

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


def _rule_facts(summary: Mapping[str, Any]) -> str:
    return (f"Measured over the whole run: at cross centres the path moves by at most "
            f"{_times(summary['removable_max_ratio'])}; within one rule by at most "
            f"{_times(summary['U'])}, {_times(summary['V'])}, {_times(summary['W'])} "
            f"(rules 1, 2, 3). {_PROPORTIONAL}")


def _slice_headline(counts: Mapping[str, int], goal: str) -> tuple[str, str]:
    det, pred = counts["detected"], counts["predicted"]
    tp = det - counts["detected_not_predicted"]
    precision = tp / det if det else None
    recall = tp / pred if pred else None
    return (f"{tp:,} of {det:,} detected discontinuities lie on the predicted set",
            f"One slice: every start over the flat picture, goal {goal_words(goal)}; precision "
            f"{_num(precision)}, recall {_num(recall)} ({pred:,} samples predicted).")


def _counts(images: Mapping[str, np.ndarray]) -> dict[str, int]:
    det, pred = images["detected"], images["predicted"]
    return {"detected": int(det.sum()), "predicted": int(pred.sum()),
            "detected_not_predicted": int((det & ~pred).sum()),
            "predicted_not_detected": int((pred & ~det).sum())}


def _slice_words(axes: SliceAxes | None) -> str:
    """The caption's first sentence for a slice of k ≠ 2 robots ("" for two)."""
    return "" if axes is None else f"This slice: {axes.label}. "


def jump_figure(images: Mapping[str, np.ndarray], summary: Mapping[str, Any], n_circles: int,
                goal: str, axes: SliceAxes | None = None) -> Figure:
    """``analyzer_jump.png``: the jump map of one slice, headline from its measured values.

    Args:
        images: the slice's images (:func:`slice_images`).
        summary: the run's summary (``deltas`` and the :func:`caption` numbers).
        n_circles: n.
        goal: the slice's P_f as text.
        axes: for k ≠ 2 robots, the robots the slice varies and those it fixes (labels and
            a sentence in the caption).

    Returns:
        A matplotlib Figure on an Agg canvas; its label is the headline.
    """
    jump, det = images["jump"], images["detected"]
    finite = np.isfinite(jump)
    on, off = jump[finite & det], jump[finite & ~det]
    d2 = summary["deltas"][-1]
    title = (f"The path jumps by at least {on.min():.2g} at the {on.size:,} detected samples"
             if on.size else "No detected jump in this slice",
             (f"Elsewhere it moves by at most {off.max():.2g} when the start is nudged by "
              f"δ\u00a0=\u00a0{d2:g} (goal: {goal_words(goal)}): a jump does not shrink with "
              "δ.") if off.size
             else f"Goal {goal}, start nudged by δ = {d2:g}.")
    fig, [ax] = _layout(7.2, title, [_slice_words(axes) + _JUMP_CAPTION.format(delta=d2)],
                        legend_lines=3)
    im = jump_map(ax, images, n_circles, d2, axes=axes)
    _colorbar(ax, im)
    return _fit(fig)


def detection_figure(images: Mapping[str, np.ndarray], n_circles: int, goal: str,
                     summary: Mapping[str, Any] | None = None, axes: SliceAxes | None = None
                     ) -> Figure:
    """``analyzer_detected.png``: detected vs predicted in one slice, headline from its counts.

    Args:
        images: the slice's images (:func:`slice_images`).
        n_circles: n.
        goal: the slice's P_f as text.
        summary: the run's summary; with it the caption states the detector's rule
            (:func:`detector_rule`).
        axes: for k ≠ 2 robots, the robots the slice varies and those it fixes (labels and
            a sentence in the caption).

    Returns:
        A matplotlib Figure on an Agg canvas; its label is the headline.
    """
    counts = _counts(images)
    fig, [ax] = _layout(6.4, _slice_headline(counts, goal),
                        [_slice_words(axes) + _detection_caption(counts, goal, summary)],
                        legend_lines=6)
    detection_map(ax, images, n_circles, axes=axes)
    return _fit(fig)


def domains_figure(images: Mapping[str, Mapping[str, np.ndarray]], goals: Mapping[str, str],
                   summary: Mapping[str, Any], n_circles: int, axes: SliceAxes | None = None
                   ) -> Figure:
    """``analyzer_domains.png``: the planner's rules in each slice, headline from the summary.

    Args:
        images: slice name → its images (:func:`slice_images`), one panel each.
        goals: slice name → its P_f as text.
        summary: the run's summary (``U``, ``V``, ``W``).
        n_circles: n.
        axes: for k ≠ 2 robots, the robots the slice varies and those it fixes (labels and
            a sentence in the caption).

    Returns:
        A matplotlib Figure on an Agg canvas; its label is the headline.
    """
    title = (f"Three rules, each continuous: within rule 1, 2, 3 a nudge δ moves the path by "
             f"at most {_times(summary['U'])}, {_times(summary['V'])}, {_times(summary['W'])}",
             "A rule is chosen by whether start and goal are special: one robot exactly at v, "
             "or the robots on different circles equally far from v (a cross centre). U', V', "
             "W' are the paper's names for the rules' domains.")
    fig, panels = _layout(6.4, title, [_slice_words(axes) + _rules_caption(
        img, goals[name], general=False, axes=axes) for name, img in images.items()],
        legend_lines=3)
    for ax, (name, img) in zip(panels, images.items(), strict=True):
        domain_map(ax, img, n_circles, f"Which rule applies, goal {goals[name]}", axes=axes)
    return _fit(fig)


def scaling_figure(summary: Mapping[str, Any]) -> Figure:
    """``analyzer_scaling.png``: J(δ) of the sweep's pairs, headline from their slopes.

    Args:
        summary: the run's summary with ``scaling`` (see :func:`scaling_plot`).

    Returns:
        A matplotlib Figure on an Agg canvas; its label is the headline.
    """
    sweep = summary["scaling"]
    slopes = [(name, _slope(np.asarray(sweep["deltas"], float), np.asarray(j, float)))
              for name, j in sweep["jump"].items()]
    jumping = [_SCALING_WORDS.get(name, name) for name, s in slopes if s < 0.5]
    others = [s for _, s in slopes if s >= 0.5]
    title = (f"{len(jumping)} of {len(slopes)} pairs {'keeps' if len(jumping) == 1 else 'keep'}"
             " jumping as the nudge shrinks" + (f": {', '.join(jumping)}" if jumping else ""),
             f"The other {len(others)} shrink with the nudge (slopes {min(others):.2f} to "
             f"{max(others):.2f}; 1 means J proportional to δ): continuous." if others else
             "None shrinks with the nudge.")
    fig, [ax] = _layout(7.2, title, [_SCALING_CAPTION], legend_lines=len(slopes) + 1)
    scaling_plot(ax, sweep)
    return _fit(fig)


def proof_figure(images: Mapping[str, np.ndarray], summary: Mapping[str, Any], n_circles: int,
                 goal: str, axes: SliceAxes | None = None) -> Figure:
    """``analyzer_proof.png``: jump, detection and rules of one slice under the run's verdict.

    Args:
        images: the slice's images (:func:`slice_images`).
        summary: the run's summary (``deltas`` and the :func:`caption` numbers).
        n_circles: n.
        goal: the slice's P_f as text.
        axes: for k ≠ 2 robots, the robots the slice varies and those it fixes (labels and
            a sentence in the caption).

    Returns:
        A matplotlib Figure on an Agg canvas; its label is the headline.
    """
    d2 = summary["deltas"][-1]
    captions = [_slice_words(axes) + _JUMP_CAPTION.format(delta=d2),
                _detection_caption(_counts(images), goal, summary),
                _rules_caption(images, goal, axes=axes) + " " + _rule_facts(summary)]
    fig, (a0, a1, a2) = _layout((5.8, 5.1, 5.1), headline(summary), captions, side=3.9,
                                legend_lines=8)
    im = jump_map(a0, images, n_circles, d2, "1. How far the path moves if the start is nudged",
                  axes)
    _colorbar(a0, im)
    detection_map(a1, images, n_circles, "2. Jumps in this slice: measured (black), "
                  "predicted (blue)", axes)
    domain_map(a2, images, n_circles, "3. Which rule of the planner applies",
               elsewhere="; shown in analyzer_domains.png", axes=axes)
    return _fit(fig)


# -- the output folder ---------------------------------------------------------------------------

def _index_html(entries: Sequence[tuple[str, str, str]], summary: Mapping[str, Any]) -> str:
    """``index.html`` of the output folder: the verdict, then each (file, title, paragraph)."""
    line, sub = headline(summary)
    parts = ["<!doctype html>", '<html lang="en"><head><meta charset="utf-8">',
             "<title>wedgejax analyzer maps</title>",
             "<style>body{font-family:sans-serif;max-width:70em;margin:2em auto;line-height:1.45}"
             "img{max-width:100%;border:1px solid #ddd}</style></head><body>",
             f"<h1>{html.escape(line)}</h1>", f"<p>{html.escape(sub)}</p>"]
    for name, title, text in entries:
        parts += [f'<h2 id="{html.escape(name)}">{html.escape(title)}</h2>',
                  f"<p>{html.escape(text)}</p>",
                  f'<p><a href="{html.escape(name)}"><img src="{html.escape(name)}" '
                  f'alt="{html.escape(title)}"></a></p>']
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


_ABOUT = {
    "analyzer_proof.png": ("The proof picture", (
        "The three maps below side by side for one slice (the goal fixed, every start), under "
        "the verdict of the whole run.")),
    "analyzer_jump.png": ("How far the path moves", (
        "Colour is how far the whole planned path moves when the start is nudged a little. "
        "Bright lines are jumps: the path changes by a fixed amount however small the nudge.")),
    "analyzer_detected.png": ("Detected and predicted jumps", (
        "The jumps the analyzer measured (black) over the set where the theory predicts them "
        "(blue band: one robot exactly at the junction v); disagreements are vermillion crosses "
        "and rings.")),
    "analyzer_domains.png": ("The planner's three rules", (
        "The planner uses three rules, each continuous on its own; the rule changes where the "
        "start or the goal is a special point.")),
    "analyzer_scaling.png": ("Jump against nudge size", (
        "How the jump J depends on the size δ of the nudge for a few start/goal pairs: flat "
        "means a jump, slope 1 means continuous.")),
}


def save_maps(out: str | os.PathLike, slices: Mapping[str, tuple[Any, ...]],
              summary: Mapping[str, Any], n_circles: int = 3, dpi: int = 100) -> list[str]:
    """Write the analyzer's maps and ``index.html`` into ``out``; returns the paths written.

    Args:
        out: the output folder (created if missing).
        slices: name → ``(result, resolution, P_f text)``, for k ≠ 2 robots
            ``(result, resolution, P_f text, axes)`` with the
            :class:`~wedgejax.analysis.SliceAxes` of the slice (every map then says which
            robots vary and where the others are fixed); ``"slice"`` (a generic P_f) is
            required, ``"node_slice"`` (a node-point P_f) joins the domain map when present.
        summary: the run's summary (:func:`~wedgejax.analysis.summarize` numbers, with
            ``"scaling"`` for the scaling map).
        n_circles: n, the number of circles.
        dpi: resolution of the PNGs.

    Returns:
        The paths of the PNGs (see the module docstring), then ``index.html``.
    """
    out = os.fspath(out)
    os.makedirs(out, exist_ok=True)
    images = {name: slice_images(v[0], v[1], n_circles) for name, v in slices.items()}
    goals = {name: v[2] for name, v in slices.items()}
    axes = slices["slice"][3] if len(slices["slice"]) > 3 else None
    figures = {
        "analyzer_jump.png": lambda: jump_figure(images["slice"], summary, n_circles,
                                                 goals["slice"], axes),
        "analyzer_detected.png": lambda: detection_figure(images["slice"], n_circles,
                                                          goals["slice"], summary, axes),
        "analyzer_domains.png": lambda: domains_figure(images, goals, summary, n_circles,
                                                       axes),
        "analyzer_scaling.png": lambda: scaling_figure(summary),
        "analyzer_proof.png": lambda: proof_figure(images["slice"], summary, n_circles,
                                                   goals["slice"], axes),
    }
    if "scaling" not in summary:
        del figures["analyzer_scaling.png"]
    files, entries = [], []
    for name, build in figures.items():
        fig = build()
        path = os.path.join(out, name)
        fig.savefig(path, dpi=dpi, metadata={"Title": name, "Description": fig.get_label()})
        files.append(path)
        heading, about = _ABOUT[name]
        facts = _details(summary) if name == "analyzer_proof.png" else fig.get_label()
        entries.append((name, heading, f"{about} {facts}"))
    entries.insert(0, entries.pop())                  # the proof picture first
    path = os.path.join(out, "index.html")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(_index_html(entries, summary))
    return [*files, path]
