"""The computed objects the figures show: the sample plans, their steps, and the homotopy traces.

Everything is computed with the library (``plan``, ``path_at``, ``plan_paths``, ``homotopy``,
``retract``; ``krobots.plan_k`` for the k-robot sample) and cached, so each figure reads the
same numbers.
"""

from __future__ import annotations

import dataclasses
import functools
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .._plan import Plan
    from .._space import Config

__all__ = [
    "SAMPLE_PAIR", "SampleCase", "sample_case", "segment_samples", "traces", "grid_configs",
    "square_grid_lines", "K_SAMPLE_PAIR", "KSampleCase", "k_sample_case", "steps_at",
]

SAMPLE_PAIR = ("A=1:0.20,B=2:0.70", "A=1:0.80,B=1:0.10")
"""The sample case (P_i, P_f) of the paper's s.6 (Figures 32-41 and ``plan.gif``), circles from 1.

P_i has the robots on circles 1 and 2 with B farther from v, so its preliminary trace moves both
robots until B reaches p₂: r(P_i) = (A at θ = ⅓ on circle 1, B at p₂) is a cross state on the
horizontal circle H(1,2), and the first step takes A to p₁, CN_i = CC(1,2). P_f has both robots
on circle 1 and is not antipodal, so its trace spreads them to r(P_f) = (⅔, ⅙), a diagonal state
on D(1); its first step turns both counterclockwise until A reaches v, CN_f = JB(1). The zigzag
circle from CC(1,2) to JB(1) is five moves, through all three circles. (tests/test_render.py
checks each of these claims on the computed plan.)
"""


@dataclasses.dataclass(frozen=True, eq=False)
class SampleCase:
    """The sample plan, unbatched, as NumPy arrays plus the plan itself.

    Attributes:
        start, goal: the configurations P_i, P_f.
        plan: the :class:`~wedgejax.Plan`.
        circle, seg_start, seg_end: ``(S, 2)`` segment tables; ``step``: ``(S,)``.
        t_edges: ``(S + 1,)`` the path parameter t at the segment boundaries (by length).
    """

    start: Config
    goal: Config
    plan: Plan
    circle: np.ndarray
    seg_start: np.ndarray
    seg_end: np.ndarray
    step: np.ndarray
    t_edges: np.ndarray

    def segments(self, step: int) -> list[int]:
        """Indices of the moving segments of one step of the algorithm."""
        moving = np.abs(self.seg_end - self.seg_start).sum(-1) > 0
        return [k for k in range(len(self.step)) if self.step[k] == step and moving[k]]

    def config_at(self, k: int, end: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """(circles, angles) at the start (or end) of segment ``k`` (θ = 1: v reached from
        above, kept so that the flat picture shows the edge the segment reaches)."""
        return self.circle[k], (self.seg_end[k] if end else self.seg_start[k])


@functools.cache
def sample_case(pair: tuple[str, str] = SAMPLE_PAIR) -> SampleCase:
    """Plan the sample pair (cached)."""
    from .._space import Config
    from ..planners import NetworkPlanner, plan

    start, goal = Config.parse(pair[0]), Config.parse(pair[1])
    p = plan(start, goal)
    if not isinstance(p.planner, NetworkPlanner):
        raise ValueError(f"the sample case plans two robots, got {pair}")
    return SampleCase(start, goal, p, np.asarray(p.circle), np.asarray(p.start, float),
                      np.asarray(p.end, float), np.asarray(p.step),
                      _t_edges(np.asarray(p.segment_length, float)))


def _t_edges(lengths: np.ndarray) -> np.ndarray:
    """The path parameter t (by travelled length) at the boundaries of segments of ``lengths``."""
    total = lengths.sum()
    t_edges = np.concatenate([[0.0], np.cumsum(lengths) / total])
    t_edges[-1] = 1.0
    return t_edges


def steps_at(t_edges: np.ndarray, step: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The algorithm step (``step`` of the segment, 0 … 4) at each path parameter ``t``.

    A t on a segment boundary belongs to the segment that starts there (segments of length 0
    are never reported).
    """
    segment = np.clip(np.searchsorted(t_edges, t, side="right") - 1, 0, len(step) - 1)
    return np.asarray(step)[segment]


K_SAMPLE_PAIR = ("A=1:0.20,B=2:0.70,C=3:0.50", "A=3:0.40,B=1:0.90,C=2:0.25")
"""The 3-robot sample pair (P_i, P_f) on Γ = ∨₃ S¹ of ``krobots_plan.gif`` (circles from 1).

Both ends are generic (neither r(P_i) nor r(P_f) is a vertex of G: domain U′), and the route
in G moves every robot through v onto another circle (A: 1 → 3, B: 2 → 1, C: 3 → 2), so the
animation shows each robot passing the junction while the others make room.
(tests/test_render_krobots.py checks these claims on the computed plan.)
"""


@dataclasses.dataclass(frozen=True, eq=False)
class KSampleCase:
    """A k-robot sample plan, unbatched.

    Attributes:
        start, goal: the configurations P_i, P_f (shape ``(k,)``).
        plan: the :class:`~wedgejax.Plan`.
        step: ``(S,)`` the algorithm step of each segment.
        t_edges: ``(S + 1,)`` the path parameter t at the segment boundaries (by length).
    """

    start: Config
    goal: Config
    plan: Plan
    step: np.ndarray
    t_edges: np.ndarray


@functools.cache
def k_sample_case(pair: tuple[str, str] = K_SAMPLE_PAIR, n_circles: int = 3) -> KSampleCase:
    """Plan a k-robot pair given as ``"A=c:θ,B=c:θ,…"`` texts with ``krobots.plan_k`` (cached).

    Raises:
        ValueError: a configuration does not parse, is invalid, or (n = 1) the pair has no path.
    """
    from ..krobots import parse_k, plan_k

    start, goal = parse_k(pair[0]), parse_k(pair[1])
    p = plan_k(start, goal, n_circles=n_circles)
    lengths = np.abs(np.asarray(p.end, float) - np.asarray(p.start, float)).sum(-1)
    return KSampleCase(start, goal, p, np.asarray(p.step), _t_edges(lengths))


def segment_samples(case: SampleCase, k: int, num: int = 48, reverse: bool = False
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Positions along segment ``k`` of the sample path, from ``wedgejax.path_at``.

    Returns ``(circles, angles)`` of shape ``(num, 2)``, from t at the segment's start to its end
    (or backwards with ``reverse``, for the paper's "P_f → P_f*" pictures of the last steps).
    """
    import jax
    import jax.numpy as jnp

    from ..planners import path_at

    t = np.linspace(case.t_edges[k], case.t_edges[k + 1], num)
    if reverse:
        t = t[::-1]
    batched = jax.tree_util.tree_map(lambda x: jnp.broadcast_to(x, (num, *jnp.shape(x))),
                                     case.plan)
    c = path_at(batched, jnp.asarray(t, batched.start.dtype))
    circle, angle = np.asarray(c.circle), np.asarray(c.angle, float)
    # At a segment boundary path_at reports the next segment; keep this segment's circles where
    # a robot is at v there (the same point of Γ).
    circle = np.where(np.mod(angle, 1.0) == 0.0, case.circle[k], circle)
    return circle, angle


def grid_configs(n: int, per_side: int, same_circle: bool = True) -> tuple[np.ndarray, ...]:
    """Start points in every square (i, j): a ``per_side²`` grid of cell centers, minus the
    diagonal in same-circle squares. Returns ``(circles (P, 2), angles (P, 2))``."""
    u = (np.arange(per_side) + 0.5) / per_side
    ta, tb = np.meshgrid(u, u, indexing="ij")
    circles, angles = [], []
    for i in range(n):
        for j in range(n):
            if i == j and not same_circle:
                continue
            keep = np.ones(ta.size, bool) if i != j else (np.abs(ta - tb).ravel() > 1e-9)
            ang = np.stack([ta.ravel(), tb.ravel()], -1)[keep]
            angles.append(ang)
            circles.append(np.broadcast_to([i, j], ang.shape))
    return np.concatenate(circles).astype(np.int32), np.concatenate(angles)


def traces(circles: np.ndarray, angles: np.ndarray, num_t: int = 17) -> np.ndarray:
    """The homotopy traces t ↦ H_t(P), t ∈ [0, 1]: angles ``(num_t, P, 2)`` (circles unchanged)."""
    import jax.numpy as jnp

    from .._space import Config
    from ..planners import homotopy

    cfg = Config.of(circles, angles)
    t = jnp.linspace(0.0, 1.0, num_t)[:, None]
    return np.asarray(homotopy(cfg, t, check=False).angle, float)


def square_grid_lines(i: int, j: int, lines: int = 9, num: int = 161, t: float = 0.0,
                      eps: float = 0.012) -> list[np.ndarray]:
    """Grid lines of square (i, j) (θ_A = const and θ_B = const) moved by H_t: angle polylines.

    Points within ``eps`` of the removed diagonal (same-circle squares) are dropped and the line
    is split there, so every piece lies in X.
    """
    import jax.numpy as jnp

    from .._space import Config
    from ..planners import homotopy

    u = np.linspace(0.0, 1.0, lines + 2)[1:-1]
    s = np.linspace(0.0, 1.0, num)
    ang = np.empty((2, lines, num, 2))
    ang[0, :, :, 0], ang[0, :, :, 1] = u[:, None], s          # θ_A = const
    ang[1, :, :, 0], ang[1, :, :, 1] = s, u[:, None]          # θ_B = const
    flat = ang.reshape(-1, num, 2)                            # (2 * lines, num, 2)
    gap = np.abs(flat[..., 0] - flat[..., 1])
    ok = np.minimum(gap, 1 - gap) > eps if i == j else np.ones(gap.shape, bool)
    cfg = Config.of(np.broadcast_to(np.array([i, j]), flat.shape), np.mod(flat, 1.0))
    moved = np.asarray(homotopy(cfg, jnp.asarray(t), check=False).angle, float)
    moved = np.where(flat == 1.0, 1.0, moved)                 # the far edge stays at θ = 1
    polylines = []
    for line_ok, line in zip(ok, moved, strict=True):
        cuts = np.flatnonzero(np.diff(line_ok.astype(int)) != 0) + 1
        for piece_ok, piece in zip(np.split(line_ok, cuts), np.split(line, cuts), strict=True):
            if piece_ok[0] and len(piece) > 1:
                polylines.append(piece)
    return polylines
