"""The words of the analyzer's maps, computed from the run's numbers: headlines, captions,
legend names of the rules, the goal and the detector's rule in plain words."""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from ..analysis import SliceAxes

RULES = ("rule 1 (U'): neither start nor goal is a special point",
         "rule 2 (V'): exactly one of start, goal is a special point",
         "rule 3 (W'): both start and goal are special points")
"""Plain-words names of the planner's domains U', V', W' (legend entries)."""

_NODE_POINT_WORDS = ("A special (node) point: one robot exactly at the junction v, or the two "
                     "robots on different circles at equal distance from v (a cross centre).")
_NODE_POINT_WORDS_K = ("For k robots a special point is one whose retraction r(P) is a vertex of "
              "the graph G: one robot exactly at v, or v empty with the two smallest normalized "
              "distances (m + 1)·min(θ, 1 − θ) to v equal (m the robots on that circle) or "
              "the smallest at least 1.")


def _num(x: float | None) -> str:
    """A fraction in [0, 1] as text, rounded down: "1.0" only when exactly 1."""
    if x is None:
        return "n/a"
    if x == 1:
        return "1.0"
    return f"{math.floor(x * 1e4) / 1e4:.4f}"


def _count(k: int) -> str:
    return "none" if k == 0 else f"{k:,}"


def _times(x: float | None) -> str:
    return "n/a" if x is None else f"{x:.3g}\u00a0×\u00a0δ"      # no line break inside


_SCALING_WORDS = {
    "vertex (A at v)": "robot A exactly at the junction v",
    "cross center (α = β)": "cross centre: A, B equally far from v on different circles",
    "generic": "an ordinary start",
    "near (v, v)": "both robots very close to v",
    "v-empty vertex (d̃₁ = d̃₂)": "two robots' normalized distances to v tie (a v-empty vertex)",
}


_NUMBER_WORDS = {1: "one robot", 2: "two robots", 3: "three robots", 4: "four robots"}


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
    robots = _NUMBER_WORDS.get(k, f"{k} robots")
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
             f"{_NODE_POINT_WORDS if axes is None else _NODE_POINT_WORDS_K} ") if general else ""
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


def _slice_words(axes: SliceAxes | None) -> str:
    """The caption's first sentence for a slice of k ≠ 2 robots ("" for two)."""
    return "" if axes is None else f"This slice: {axes.label}. "
