"""The analyzer's output folder: every map as a PNG (title and headline in its metadata) and
``index.html``, the verdict and one paragraph per map (:func:`save_maps`)."""

from __future__ import annotations

import html
import os
from collections.abc import Mapping, Sequence
from typing import Any

from ._maps_figures import (
    detection_figure,
    domains_figure,
    jump_figure,
    proof_figure,
    scaling_figure,
)
from ._maps_images import slice_images
from ._maps_text import _details, headline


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
