"""The plan in words, as in the paper's algorithm in the physical space (paper s.6.2)."""

from __future__ import annotations

import numpy as np

from ._network import network
from ._planner import STEP_NAMES, Plan
from ._space import Status

__all__ = ["explain", "describe_point", "DOMAIN_NAMES"]

DOMAIN_NAMES = ("U", "V", "W")
STATE_NAMES = ("a node", "a cross state", "a diagonal state")


def describe_point(angle: float) -> str:
    """"the vertex", "the pole" or "θ = 0.25" for a point on a circle."""
    angle = float(angle) % 1.0
    if angle == 0.0:
        return "the vertex"
    if angle == 0.5:
        return "the pole"
    return f"θ = {angle:.4g}"


def explain(p: Plan) -> list[str]:
    """One sentence per moving segment of a single (unbatched) plan, numbered by step.

    Circles are numbered from 1 as in the paper. Raises ``ValueError`` for a batched plan or an
    invalid one.
    """
    if p.shape:
        raise ValueError(f"explain takes a single plan; index the batch first (shape {p.shape})")
    code = int(p.status)
    if code != Status.OK:
        raise ValueError(f"invalid plan: {Status.MESSAGES[code]}")
    circle, start, end = np.asarray(p.circle), np.asarray(p.start), np.asarray(p.end)
    step = np.asarray(p.step)
    lines = []
    if p.n_circles > 1:
        net = network(p.n_circles)
        ni, nf = (net.node_names[int(k)] for k in np.asarray(p.nodes))
        si, sf = (STATE_NAMES[int(k)] for k in np.asarray(p.states))
        lines.append(f"r(P_i) is {si}, chain node CN_i = {ni}; "
                     f"r(P_f) is {sf}, chain node CN_f = {nf}")
    for k in range(len(step)):
        delta = end[k] - start[k]
        movers = [r for r in range(2) if delta[r] != 0]
        if not movers:
            continue
        parts = []
        for r in movers:
            way = "counterclockwise" if delta[r] > 0 else "clockwise"
            parts.append(f"robot {'AB'[r]} moves {way} on circle {circle[k, r] + 1} "
                         f"from {describe_point(start[k, r])} to {describe_point(end[k, r])}")
        lines.append(f"{STEP_NAMES[step[k]]} step: " + (" while ".join(parts)))
    if len(lines) <= 1:
        lines.append("the robots stay where they are (P_i = P_f)")
    return lines
