"""Hypothesis strategies and helpers for configurations on the wedge (shared by the tests)."""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

import wedgejax as wj
from wedgejax._space import below_one

SPECIAL_ANGLES = (0.0, 0.5, 1e-6, 1 - 1e-6, 0.5 - 1e-6, 0.5 + 1e-6, 0.25, 0.75)


def angles() -> st.SearchStrategy[float]:
    """Angles in [0, 1): generic values and the edge cases (vertex, poles, near them)."""
    # Subnormal angles are flushed to zero by XLA on CPU (they are the vertex there).
    generic = st.floats(0.0, 1.0, exclude_max=True, allow_nan=False, width=32,
                        allow_subnormal=False)
    return st.one_of(generic, st.sampled_from(SPECIAL_ANGLES))


@st.composite
def configs(draw, n_circles: int = 3, generic: bool = False) -> tuple[list[int], list[float]]:
    """A valid configuration as ``(circles, angles)``; includes antipodal and near-collision.

    ``generic=True`` keeps both robots off v and off the node set (no node point), so the
    planner is continuous in a neighbourhood.
    """
    ca, cb = draw(st.integers(0, n_circles - 1)), draw(st.integers(0, n_circles - 1))
    if generic:
        ta = draw(st.floats(0.02, 0.98))
        tb = draw(st.floats(0.02, 0.98))
    else:
        kind = draw(st.sampled_from(["free", "antipodal", "near", "free"]))
        ta = draw(angles())
        if kind == "antipodal":
            cb, tb = ca, (ta + 0.5) % 1.0
        elif kind == "near":
            cb, tb = ca, (ta + draw(st.sampled_from([1e-6, -1e-6, 1e-4]))) % 1.0
        else:
            tb = draw(angles())
    ta, tb = float32_angle(ta), float32_angle(tb)
    if collision([ca, cb], [ta, tb]):
        # Move B off A by a small fixed amount (still an edge case, but valid).
        tb = float32_angle((ta + 1e-3) % 1.0)
    if generic:
        if _close(ca, ta, cb, tb):
            tb = float32_angle(min(max((tb + 0.25) % 1.0, 0.02), 0.98))
        if _close(ca, ta, cb, tb):
            ca, ta, cb, tb = 0, float32_angle(0.2), min(1, n_circles - 1), float32_angle(0.65)
    return [ca, cb], [ta, tb]


def float32_angle(x: float) -> float:
    """``x`` rounded to float32, kept in [0, 1)."""
    return min(float(np.float32(x)), below_one(np.float32))


def collision(circles, angles) -> bool:
    """Two robots at one point of the wedge: both at v, or one circle and one angle."""
    points = [(0, 0.0) if a == 0 else (c, a) for c, a in zip(circles, angles, strict=True)]
    return len(set(points)) < len(points)


def _close(ca: int, ta: float, cb: int, tb: float) -> bool:
    """Within 0.02 of a node point or of each other: on different circles α, β within 0.02
    (α = β is a node point), on one circle θ_A, θ_B within 0.02."""
    if ca == cb:
        return abs(ta - tb) < 0.02
    return abs(min(ta, 1 - ta) - min(tb, 1 - tb)) < 0.02


def to_config(*pairs) -> wj.Config:
    """Stack ``(circles, angles)`` pairs into one batched Config."""
    return wj.Config.of([p[0] for p in pairs], [p[1] for p in pairs])


def sup_distance(p: wj.Config, q: wj.Config) -> np.ndarray:
    """sup over samples of the distance in X between two sampled paths ``(*b, K, 2)``."""
    return np.asarray(wj.config_distance(p, q)).max(axis=-1)


def check_plan(plan: wj.Plan, start: wj.Config, goal: wj.Config) -> None:
    """Assert the planner's guarantees on the segment list, analytically.

    The path starts at P_i and ends at P_f; consecutive segments join; each robot moves inside
    [0, 1] on one circle per segment (never through v inside a segment); a robot changes
    circle only at v; the exact minimum separation of every segment is positive.
    """
    circle = np.asarray(plan.circle)
    a0, a1 = np.asarray(plan.start, np.float64), np.asarray(plan.end, np.float64)
    np.testing.assert_array_equal(np.asarray(plan.status), 0)
    np.testing.assert_array_equal(a0[..., 0, :], np.asarray(start.angle))
    np.testing.assert_array_equal(np.mod(a1[..., -1, :], 1.0), np.asarray(goal.angle))
    np.testing.assert_array_equal(circle[..., 0, :], np.asarray(start.circle))
    np.testing.assert_array_equal(circle[..., -1, :], np.asarray(goal.circle))
    assert ((a0 >= 0) & (a0 <= 1) & (a1 >= 0) & (a1 <= 1)).all(), "a move leaves [0, 1]"
    join = np.asarray(wj.gamma_distance(circle[..., :-1, :], np.mod(a1[..., :-1, :], 1.0),
                                        circle[..., 1:, :], np.mod(a0[..., 1:, :], 1.0)))
    assert join.max() < 1e-6, "consecutive segments do not join"
    changes = circle[..., :-1, :] != circle[..., 1:, :]
    at_v = (np.mod(a1[..., :-1, :], 1.0) == 0) & (np.mod(a0[..., 1:, :], 1.0) == 0)
    assert (at_v | ~changes).all(), "a robot changes circle away from the vertex"
    clearance = np.asarray(wj.linear_min_separation(plan.circle, plan.start, plan.end))
    assert clearance.min() > 0, f"collision on a segment (clearance {clearance.min()})"


def check_samples(paths: wj.Config, plan: wj.Plan, start: wj.Config, goal: wj.Config) -> None:
    """Assert sampled paths start and end exactly at P_i, P_f, stay in X and move slowly."""
    np.testing.assert_array_equal(np.asarray(paths.angle)[..., 0, :], np.asarray(start.angle))
    np.testing.assert_array_equal(np.asarray(paths.angle)[..., -1, :], np.asarray(goal.angle))
    np.testing.assert_array_equal(np.asarray(paths.circle)[..., 0, :], np.asarray(start.circle))
    np.testing.assert_array_equal(np.asarray(paths.circle)[..., -1, :], np.asarray(goal.circle))
    np.testing.assert_array_equal(np.asarray(wj.status(paths, plan.n_circles)), 0)
    k = paths.angle.shape[-2]
    step = np.asarray(wj.gamma_distance(paths.circle[..., :-1, :], paths.angle[..., :-1, :],
                                        paths.circle[..., 1:, :], paths.angle[..., 1:, :]))
    bound = np.asarray(plan.length)[..., None, None] / (k - 1)
    assert (step <= bound + 1e-5).all(), "consecutive samples further apart than Δs"
