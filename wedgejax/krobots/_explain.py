"""A k-robot plan in words: the vertices of G it passes and every robot's move per step."""

from __future__ import annotations

import numpy as np

from .._status import Status
from .._steps import DOMAIN_NAMES, STEP_NAMES, describe_point
from ._config import LETTERS
from ._graph import graph

__all__ = ["explain_k", "describe_vertex"]


def describe_vertex(vertex: int, n_circles: int, n_robots: int) -> str:
    """A vertex of G in words, e.g. ``"C at v; circle 1: A, B; circle 2: empty"``.

    Args:
        vertex: a vertex id of :func:`~wedgejax.krobots.graph`.
        n_circles, n_robots: n and k.

    Returns:
        The robot at v (if any), then each circle's robots in counterclockwise order
        (circles numbered from 1).
    """
    g = graph(n_circles, n_robots)
    circle, angle = g.vertex_circle[vertex], g.vertex_angle[vertex]
    parts = []
    if g.vertex_at_v[vertex] >= 0:
        parts.append(f"{LETTERS[g.vertex_at_v[vertex]]} at v")
    for c in range(n_circles):
        robots = [LETTERS[i] for i in np.argsort(angle) if circle[i] == c]
        parts.append(f"circle {c + 1}: {', '.join(robots) if robots else 'empty'}")
    return "; ".join(parts)


def _move(robot: int, circle: int, a: float, b: float) -> str:
    way = "counterclockwise" if b > a else "clockwise"
    return (f"robot {LETTERS[robot]} moves {way} on circle {circle + 1} from "
            f"{describe_point(a)} to {describe_point(b)}")


def explain_k(p) -> list[str]:
    """One sentence per moving segment of a single k-robot plan, after a header line.

    Args:
        p: an unbatched :class:`~wedgejax.krobots.KPlan`.

    Returns:
        Lines: the domain (for n = 1: whether r(P_i), r(P_f) are antipodal on their cycle of
        G) and the vertices u_i, u_f; then, numbered by step, which robots
        move on which circle from where to where.

    Raises:
        ValueError: for a batched or an invalid plan (the reason in words).
    """
    if p.shape:
        raise ValueError(f"explain_k takes a single plan; index the batch first "
                         f"(shape {p.shape})")
    code = int(p.status)
    if code != Status.OK:
        raise ValueError(f"invalid plan: {Status(code).message}")
    circle, start, end = np.asarray(p.circle), np.asarray(p.start), np.asarray(p.end)
    step = np.asarray(p.step)
    k = circle.shape[-1]
    u_i, u_f = (int(x) for x in np.asarray(p.vertices))
    name = (f"domain {DOMAIN_NAMES[int(p.domain)]}'" if p.n_circles > 1
            else ("not antipodal on its cycle", "antipodal on its cycle")[int(p.domain)])
    lines = [f"{name}: from the vertex "
             f"[{describe_vertex(u_i, p.n_circles, k)}] to the vertex "
             f"[{describe_vertex(u_f, p.n_circles, k)}]"]
    for j in range(len(step)):
        movers = [r for r in range(k) if start[j, r] != end[j, r]]
        if movers:
            words = " while ".join(_move(r, circle[j, r], start[j, r], end[j, r])
                                   for r in movers)
            lines.append(f"{STEP_NAMES[step[j]]} step: {words}")
    if len(lines) == 1:
        lines.append("the robots stay where they are (P_i = P_f)")
    return [lines[0], *(f"  {i}. {line}" for i, line in enumerate(lines[1:], 1))]
