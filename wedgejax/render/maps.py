"""Headless maps of the continuity analyzer (``wedgejax analyze``; SPEC s.5).

Each map shows a slice of X × X: P_f fixed, P_i over the flat picture of X (n² unit squares,
x = θ_A on circle i, y = θ_B on circle j, circles numbered from 1). :func:`save_maps` writes

- ``analyzer_jump.png``: the jump J(δ₂) of P_i ↦ path(P_i, P_f), log colour scale;
- ``analyzer_detected.png``: the detected discontinuities, the predicted set drawn over them;
- ``analyzer_domains.png``: the domains U', V', W' (generic P_f and a node-point P_f);
- ``analyzer_scaling.png``: J(δ) against δ for representative pairs (flat = jump, slope 1 =
  continuous);
- ``analyzer_proof.png``: jump, detection and domains side by side, with precision and recall.

matplotlib is imported inside the functions (Agg canvas, no pyplot state).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from .._analyze import AnalysisResult

__all__ = ["slice_images", "jump_map", "detection_map", "domain_map", "scaling_plot",
           "proof_figure", "save_maps", "caption", "DOMAIN_COLORS"]

DOMAIN_COLORS = ("#dbeafe", "#fcd34d", "#dc2626")
"""Colours of U' (neither endpoint a node point), V' (exactly one), W' (both)."""

_DETECTED, _PREDICTED, _MISSED, _EXTRA = "#111827", "#06b6d4", "#2563eb", "#dc2626"


def slice_images(result: AnalysisResult, resolution: int, n_circles: int = 3
                 ) -> dict[str, np.ndarray]:
    """Per-sample arrays of a :func:`~wedgejax._sampling.slice_grid` result as (nR, nR) images.

    Returns ``jump`` (J at the smallest δ, NaN at skipped points), ``detected``, ``predicted``
    (bool) and ``domain`` (float, NaN at skipped points); row = θ_B, column = θ_A.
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


MAX_PIXELS = 512
"""Images wider than this are max-pooled for display, so one-pixel lines (the vertex lines θ = 0
and α = β) stay visible: a shown pixel is the largest jump, any detection, the highest domain
of its block."""


def _pool(image: np.ndarray, max_pixels: int = MAX_PIXELS) -> np.ndarray:
    """Max-pool a square (side, side) image by ⌈side / max_pixels⌉ (NaN only if all NaN)."""
    side = image.shape[0]
    f = -(-side // max_pixels)
    if f == 1:
        return image
    pad = -side % f
    x = image.astype(float)
    x = np.pad(np.where(np.isnan(x), -np.inf, x), ((0, pad), (0, pad)), constant_values=-np.inf)
    x = x.reshape((side + pad) // f, f, (side + pad) // f, f).max(axis=(1, 3))
    return np.where(np.isneginf(x), np.nan, x)


def _frame(ax: Axes, n: int, title: str) -> None:
    """Square labels (i, j) with circles from 1, θ ticks (v, poles), axis labels.

    No square borders are drawn: they are the vertex lines θ = 0, which the data shows.
    """
    for i in range(n):
        for j in range(n):
            ax.text(i + 0.5, j + 0.93, f"({i + 1},{j + 1})", ha="center", va="top", fontsize=7,
                    color="#334155", bbox=dict(boxstyle="round,pad=0.15", fc="white",
                                               ec="none", alpha=0.7))
    ticks = [k + f for k in range(n) for f in (0.0, 0.5)] + [n]
    names = [("v" if f == 0 else f"p{k + 1}") for k in range(n) for f in (0.0, 0.5)] + ["v"]
    ax.set_xticks(ticks, names, fontsize=7)
    ax.set_yticks(ticks, names, fontsize=7)
    ax.set_xlim(0, n)
    ax.set_ylim(0, n)
    ax.set_aspect("equal")
    ax.set_xlabel("robot A: θ_A on circle i", fontsize=8)
    ax.set_ylabel("robot B: θ_B on circle j", fontsize=8)
    ax.set_title(title, fontsize=9)


def jump_map(ax: Axes, images: Mapping[str, np.ndarray], n_circles: int, delta: float,
             title: str | None = None):
    """J(δ) over the slice, log colour scale; returns the image (for a colorbar)."""
    from matplotlib.colors import LogNorm

    jump = images["jump"]
    positive = jump[np.isfinite(jump) & (jump > 0)]
    lo = max(float(positive.min()), delta * 1e-2) if positive.size else delta
    norm = LogNorm(vmin=lo, vmax=max(1.0, lo * 10))
    shown = _pool(np.where(np.isfinite(jump), np.maximum(jump, lo), np.nan))
    im = ax.imshow(shown, origin="lower", extent=(0, n_circles, 0, n_circles), norm=norm,
                   cmap="magma", interpolation="nearest")
    _frame(ax, n_circles, title or f"jump J(δ = {delta:g})")
    return im


def detection_map(ax: Axes, images: Mapping[str, np.ndarray], n_circles: int,
                  title: str | None = None) -> dict[str, int]:
    """Detected set (black) with the predicted set (cyan dots, on θ = 0) drawn over it.

    Disagreements are marked: red crosses where detected but not predicted, blue rings where
    predicted but not detected. Returns the pixel counts.
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.lines import Line2D

    det, pred = images["detected"], images["predicted"]
    side = det.shape[0]
    ax.imshow(_pool(det.astype(float)), origin="lower", extent=(0, n_circles, 0, n_circles),
              cmap=ListedColormap(["white", _DETECTED]), vmin=0, vmax=1,
              interpolation="nearest")
    # The predicted pixels (on the lines θ_A = 0, θ_B = 0), pooled like the image and drawn
    # every other one, so the detected pixels show between them.
    shown = _pool(pred.astype(float)) > 0
    rows, cols = np.nonzero(shown)
    keep = (rows + cols) % 2 == 0
    scale = n_circles / shown.shape[0]
    ax.scatter((cols[keep] + 0.5) * scale, (rows[keep] + 0.5) * scale, s=1.5, marker="s",
               color=_PREDICTED, linewidths=0, zorder=3)
    extra, missed = det & ~pred, pred & ~det
    r, c = np.nonzero(extra)
    ax.scatter((c + 0.5) / side * n_circles, (r + 0.5) / side * n_circles, s=14, marker="x",
               color=_EXTRA, linewidths=0.8, zorder=4)
    r, c = np.nonzero(missed)
    ax.scatter((c + 0.5) / side * n_circles, (r + 0.5) / side * n_circles, s=14, marker="o",
               facecolors="none", edgecolors=_MISSED, linewidths=0.8, zorder=4)
    counts = {"detected": int(det.sum()), "predicted": int(pred.sum()),
              "detected_not_predicted": int(extra.sum()),
              "predicted_not_detected": int(missed.sum())}
    handles = [Line2D([], [], color=_DETECTED, marker="s", ls="", label="detected"),
               Line2D([], [], color=_PREDICTED, marker="s", ls="",
                      label="predicted: exactly one robot at v"),
               Line2D([], [], color=_EXTRA, marker="x", ls="",
                      label=f"detected only ({counts['detected_not_predicted']})"),
               Line2D([], [], color=_MISSED, marker="o", mfc="none", ls="",
                      label=f"predicted only ({counts['predicted_not_detected']})")]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2,
              fontsize=7, frameon=False)
    _frame(ax, n_circles, title or "detected discontinuities, predicted set over them")
    return counts


def domain_map(ax: Axes, images: Mapping[str, np.ndarray], n_circles: int,
               title: str | None = None) -> None:
    """The domains U', V', W' of the slice's pairs (:func:`~wedgejax.domain`)."""
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    ax.imshow(_pool(images["domain"]), origin="lower", extent=(0, n_circles, 0, n_circles),
              cmap=ListedColormap(DOMAIN_COLORS), vmin=-0.5, vmax=2.5, interpolation="nearest")
    present = sorted({int(d) for d in np.unique(images["domain"]) if np.isfinite(d)})
    ax.legend(handles=[Patch(color=DOMAIN_COLORS[d], label=("U'", "V'", "W'")[d])
                       for d in present], loc="upper center", bbox_to_anchor=(0.5, -0.1),
              ncol=3, fontsize=7, frameon=False)
    _frame(ax, n_circles, title or "domains U', V', W'")


def scaling_plot(ax: Axes, scaling: Mapping[str, Any]) -> None:
    """J(δ) against δ, log-log, for the named pairs of the analyzer's scaling sweep."""
    deltas = np.asarray(scaling["deltas"])
    for name, jumps in scaling["jump"].items():
        ax.loglog(deltas, jumps, "o-", ms=3.5, lw=1.2, label=name)
    ax.loglog(deltas, deltas, color="#94a3b8", ls="--", lw=1.0, label="J = δ (slope 1)")
    ax.set_xlabel("perturbation size δ", fontsize=8)
    ax.set_ylabel("jump J(δ)", fontsize=8)
    ax.invert_xaxis()
    ax.grid(True, which="major", color="#e2e8f0", lw=0.6)
    ax.legend(fontsize=7, frameon=False)
    ax.set_title("flat in δ: a discontinuity; slope 1: continuous", fontsize=9)


def _new_figure(size: tuple[float, float]) -> Figure:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _fmt(x: float | None, spec: str = ".4f") -> str:
    return "n/a" if x is None else format(x, spec)


def caption(summary: Mapping[str, Any]) -> str:
    """The proof picture's caption: what was sampled and the precision/recall found."""
    groups = summary.get("groups", {})
    d2 = summary["deltas"][-1]
    counts = ", ".join(f"{name} {g['samples']:,}" for name, g in groups.items()
                       if g["samples"])
    parts = [
        f"Detected set vs predicted set (P_i or P_f with exactly one robot at v, within "
        f"δ₂ = {d2:g}): precision {_fmt(summary['precision'])}, recall "
        f"{_fmt(summary['recall'])} over {summary['samples']:,} pairs"
        + (f" ({counts})" if counts else "") + ".",
        f"The cross-center lines α = β (node points, in V' on the domain map) are no "
        f"discontinuities: there max J/δ = {_fmt(summary['removable_max_ratio'], '.3g')}.",
        "Restricted to U', V', W': max J/δ = "
        + ", ".join(_fmt(summary[k], ".3g") for k in "UVW") + ".",
    ]
    return " ".join(parts)


def proof_figure(images: Mapping[str, np.ndarray], summary: Mapping[str, Any], n_circles: int,
                 goal: str) -> Figure:
    """Jump, detection and domains of the generic slice side by side, with the caption."""
    fig = _new_figure((16.5, 6.6))
    axes = fig.subplots(1, 3)
    d2 = summary["deltas"][-1]
    im = jump_map(axes[0], images, n_circles, d2, f"jump J(δ = {d2:g}) of P_i ↦ path(P_i, P_f)")
    fig.colorbar(im, ax=axes[0], shrink=0.75, label="J (log scale)")
    detection_map(axes[1], images, n_circles, "detected discontinuities (black), predicted set "
                  "(cyan)")
    domain_map(axes[2], images, n_circles, "domains of continuity U', V'")
    fig.suptitle(f"The planner's instability set is exactly the j-point preimages (P_f = {goal})",
                 fontsize=12)
    fig.supxlabel(caption(summary), fontsize=8.5, wrap=True, color="#1e293b")
    return fig


def save_maps(out: str | os.PathLike, slices: Mapping[str, tuple[AnalysisResult, int, str]],
              summary: Mapping[str, Any], n_circles: int = 3, dpi: int = 120) -> list[str]:
    """Write the analyzer's maps into ``out`` (see the module docstring); returns the paths.

    ``slices`` maps a name to ``(result, resolution, P_f text)``; ``"slice"`` (the generic P_f)
    is required, ``"node_slice"`` (a node-point P_f) is added to the domain map when present.
    """
    out = os.fspath(out)
    os.makedirs(out, exist_ok=True)
    images = {name: slice_images(r, res, n_circles) for name, (r, res, _) in slices.items()}
    goals = {name: text for name, (_, _, text) in slices.items()}
    d2 = summary["deltas"][-1]
    files = []

    def save(fig: Figure, name: str) -> None:
        path = os.path.join(out, name)
        fig.savefig(path, dpi=dpi, metadata={"Title": name, "Description": caption(summary)})
        files.append(path)

    fig = _new_figure((7.4, 6.4))
    ax = fig.subplots()
    im = jump_map(ax, images["slice"], n_circles, d2,
                  f"jump J(δ = {d2:g}) of P_i ↦ path(P_i, P_f), P_f = {goals['slice']}")
    fig.colorbar(im, ax=ax, shrink=0.8, label="J (log scale)")
    save(fig, "analyzer_jump.png")

    fig = _new_figure((7.0, 7.4))
    detection_map(fig.subplots(), images["slice"], n_circles,
                  f"detected discontinuities, P_f = {goals['slice']}")
    save(fig, "analyzer_detected.png")

    fig = _new_figure((6.4 * len(images), 7.6))
    axes = np.atleast_1d(fig.subplots(1, len(images)))
    for ax, (name, img) in zip(axes, images.items(), strict=True):
        domain_map(ax, img, n_circles, f"domains, P_f = {goals[name]}")
    save(fig, "analyzer_domains.png")

    if "scaling" in summary:
        fig = _new_figure((6.4, 4.8))
        scaling_plot(fig.subplots(), summary["scaling"])
        save(fig, "analyzer_scaling.png")

    save(proof_figure(images["slice"], summary, n_circles, goals["slice"]), "analyzer_proof.png")
    return files
