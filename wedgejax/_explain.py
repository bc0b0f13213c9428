"""The plan in words, as in the paper's algorithm in the physical space (paper s.6.2).

Circles are numbered from 1 and angles are fractions of a turn, printed with 6 significant
digits, or more where 6 would make a move's two ends read alike. Each planner words its own
plans (:meth:`~wedgejax.AbstractPlanner.explain`): the paper's planner here
(:func:`explain_network`), the graph planner by :func:`~wedgejax.krobots.explain_k`.
"""

from __future__ import annotations

import numpy as np

from ._network import network
from ._plan import Plan
from ._status import Status, message
from ._steps import DOMAIN_NAMES, STEP_NAMES, describe_point

__all__ = ["explain", "explain_network", "describe_point", "DOMAIN_NAMES"]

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


def explain(p: Plan) -> list[str]:
    """The plan in words: one sentence per moving segment of a single (unbatched) plan.

    The planner that made the plan words it (:meth:`~wedgejax.AbstractPlanner.explain`): a
    first line about the pair, then the moves. The paper's planner (:func:`explain_network`)
    first names the states of r(P_i), r(P_f) and their chain nodes (for n = 1 whether they
    are antipodal on D(1)); the graph planner (:func:`~wedgejax.krobots.explain_k`)
    first names the domain and the vertices u_i, u_f of G, then numbers every move. A plan in
    which nothing moves ends with the line "the robots stay where they are (P_i = P_f)".

    Args:
        p: a :class:`Plan` of batch shape ``()`` (index a batch first: ``plan(s, g)[i]``).

    Returns:
        The sentences, circles numbered from 1, robots lettered A, B, C, ….

    Raises:
        TypeError: ``p`` is not a Plan.
        ValueError: a batched plan, or an invalid one (its status message).
    """
    if not isinstance(p, Plan):
        raise TypeError(f"explain takes a wedgejax.Plan, got {type(p).__name__}")
    if p.shape:
        raise ValueError(f"explain takes a single plan; index the batch first (shape {p.shape})")
    code = int(p.status)
    if code != Status.OK:
        raise ValueError(f"invalid plan: {message(code)}")
    return p.planner.explain(p)


def explain_network(p: Plan) -> list[str]:
    """The words of an unbatched, valid plan of the paper's planner (:func:`explain`)."""
    circle, start, end = np.asarray(p.circle), np.asarray(p.start), np.asarray(p.end)
    step = np.asarray(p.step)
    if p.n_circles > 1:
        net = network(p.n_circles)
        ni, nf = (net.node_names[int(k)] for k in np.asarray(p.nodes))
        si, sf = (STATE_NAMES[int(k)] for k in np.asarray(p.states))
        lines = [f"r(P_i) is {si}, chain node CN_i = {ni}; "
                 f"r(P_f) is {sf}, chain node CN_f = {nf}"]
    else:
        lines = [f"r(P_i), r(P_f) are {('not antipodal', 'antipodal')[int(p.domain)]} on the "
                 f"connecting circle D(1)"]
    moves = [m for k in range(len(step))
             if (m := _move(int(step[k]), circle[k], start[k], end[k])) is not None]
    if not moves:
        moves.append("the robots stay where they are (P_i = P_f)")
    return lines + moves
