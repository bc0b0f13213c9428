"""The analyzer's figures, one per map file: headline, panels, legends and captions laid out
on an Agg canvas (:func:`jump_figure`, :func:`detection_figure`, :func:`domains_figure`,
:func:`scaling_figure`, :func:`proof_figure`)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from ._maps_images import _counts, _slope
from ._maps_layout import _colorbar, _fit, _layout
from ._maps_panels import detection_map, domain_map, jump_map, scaling_plot
from ._maps_text import (
    _JUMP_CAPTION,
    _SCALING_CAPTION,
    _SCALING_WORDS,
    _detection_caption,
    _rule_facts,
    _rules_caption,
    _slice_headline,
    _slice_words,
    _times,
    goal_words,
    headline,
)

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from ..analysis import SliceAxes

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
