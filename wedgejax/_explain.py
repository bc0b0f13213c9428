"""The plan in words, as in the paper's algorithm in the physical space (paper s.6.2).

Circles are numbered from 1 and angles are fractions of a turn, printed with 6 significant
digits, or more where 6 would make a move's two ends read alike. A k-robot plan
(:class:`~wedgejax.krobots.KPlan`) is worded by :func:`~wedgejax.krobots.explain_k`.
"""

from __future__ import annotations

import numpy as np

from ._network import network
from ._planner import Plan
from ._status import Status, message
from ._steps import DOMAIN_NAMES, STEP_NAMES, describe_point
from .krobots._explain import explain_k
from .krobots._planner import KPlan

__all__ = ["explain", "describe_point", "DOMAIN_NAMES"]

STATE_NAMES = ("a node", "a cross state", "a diagonal state")


def _ends(a: float, b: float) -> tuple[str, str]:
    """Both ends of a move, with the fewest digits (≥ 6) that tell them apart."""
    for digits in range(6, 18):
        ends = describe_point(a, digits), describe_point(b, digits)
        if ends[0] != ends[1]:
            return ends
    return describe_point(a, 17), describe_point(b, 17)


def _move(step: int, circle, start, end) -> str | None:
    delta = end - start
    parts = []
    for r in (r for r in range(2) if delta[r] != 0):
        way = "counterclockwise" if delta[r] > 0 else "clockwise"
        a, b = _ends(start[r], end[r])
        if a == b:                      # a whole turn (never planned) reads as one
            b = f"{b} (a whole turn)"
        parts.append(f"robot {'AB'[r]} moves {way} on circle {circle[r] + 1} from {a} to {b}")
    return f"{STEP_NAMES[step]} step: " + " while ".join(parts) if parts else None


def explain(p: Plan | KPlan) -> list[str]:
    """One sentence per moving segment of a single (unbatched) plan, numbered by step.

    For n ≥ 2 a first line names the states of r(P_i), r(P_f) and their chain nodes. A plan
    in which nothing moves ends with the line "the robots stay where they are (P_i = P_f)".
    A k-robot plan is :func:`~wedgejax.krobots.explain_k`: a first line with its domain and
    the vertices u_i, u_f of G, then every robot's move, numbered, step by step.

    Args:
        p: a :class:`Plan` or a :class:`~wedgejax.krobots.KPlan` of batch shape ``()``.

    Returns:
        The sentences, circles numbered from 1, robots lettered A, B, C, ….

    Raises:
        TypeError: ``p`` is neither a Plan nor a KPlan.
        ValueError: a batched plan, or an invalid one (its status message).
    """
    if isinstance(p, KPlan):
        return explain_k(p)
    if not isinstance(p, Plan):
        raise TypeError(f"explain takes a wedgejax.Plan or a wedgejax.krobots.KPlan, got "
                        f"{type(p).__name__}")
    if p.shape:
        raise ValueError(f"explain takes a single plan; index the batch first (shape {p.shape})")
    code = int(p.status)
    if code != Status.OK:
        raise ValueError(f"invalid plan: {message(code)}")
    circle, start, end = np.asarray(p.circle), np.asarray(p.start), np.asarray(p.end)
    step = np.asarray(p.step)
    lines = []
    if p.n_circles > 1:
        net = network(p.n_circles)
        ni, nf = (net.node_names[int(k)] for k in np.asarray(p.nodes))
        si, sf = (STATE_NAMES[int(k)] for k in np.asarray(p.states))
        lines.append(f"r(P_i) is {si}, chain node CN_i = {ni}; "
                     f"r(P_f) is {sf}, chain node CN_f = {nf}")
    moves = [m for k in range(len(step))
             if (m := _move(int(step[k]), circle[k], start[k], end[k])) is not None]
    if not moves:
        moves.append("the robots stay where they are (P_i = P_f)")
    return lines + moves
