"""The two-robot planner (docs/model.md) in plain vectorized NumPy: reference and baseline.

Same algorithm and conventions as :func:`wedgejax.plan_paths` (retract, first step, route,
reverse; samples at t = k/(K − 1) by travelled length), written the way one would in NumPy:
whole-array operations over a batch of pairs, ``cumsum`` and ``take_along_axis`` for the
sampling. Only the network's node/move/route tables (plain NumPy data) come from wedgejax.
Arithmetic is done in the dtype of the angles, so float32 inputs agree with wedgejax's float32
results to rounding. Batches are processed in chunks so that the (chunk, K, ·) temporaries
stay bounded.
"""

from __future__ import annotations

import numpy as np

from wedgejax._network import network
from wedgejax._routes import routes

__all__ = ["plan_paths", "plan_paths_chunks", "segments"]

OK, NAN, ANGLE_RANGE, CIRCLE_RANGE, COLLISION = range(5)
ANTIPODAL_TOL = 1e-6
"""n = 1: θ_A of r(P_i), r(P_f) differing by ½ within this tolerance count as antipodal."""


def _status(circle: np.ndarray, angle: np.ndarray, n: int) -> np.ndarray:
    """Per-configuration status code, first failing check wins (NaN, range, circle, collision)."""
    ta, tb = angle[:, 0], angle[:, 1]
    diff = np.abs(ta - tb)
    same = np.minimum(diff, 1 - diff)
    other = np.minimum(ta, 1 - ta) + np.minimum(tb, 1 - tb)
    sep = np.where(circle[:, 0] == circle[:, 1], same, other)
    code = np.where(sep == 0, COLLISION, OK)
    code = np.where(((circle >= 0) & (circle < n)).all(1), code, CIRCLE_RANGE)
    code = np.where(((angle >= 0) & (angle < 1)).all(1), code, ANGLE_RANGE)
    return np.where(np.isfinite(angle).all(1), code, NAN)


def _retract(circle: np.ndarray, angle: np.ndarray):
    """r(P) = H_1(P) and the same-circle flag."""
    ta, tb = angle[:, 0], angle[:, 1]
    same = (circle[:, 0] == circle[:, 1]) & (ta > 0) & (tb > 0)
    below = ta < tb
    alpha = np.where(same, np.where(below, ta, 1 - ta), np.minimum(ta, 1 - ta))
    beta = np.where(same, np.where(below, 1 - tb, tb), np.minimum(tb, 1 - tb))
    denom = np.where(same, alpha + beta, np.maximum(alpha, beta))
    with np.errstate(divide="ignore", invalid="ignore"):
        lam = np.where(denom > 0, 0.5 / denom, 1).astype(angle.dtype)
    a_first = np.where(same, below, ta <= 0.5)
    b_first = np.where(same, ~below, tb <= 0.5)
    a, b = alpha * lam, beta * lam
    a = np.where(~same & (alpha >= beta), 0.5, a)
    b = np.where(~same & (beta >= alpha), 0.5, b)
    below_one = np.nextafter(angle.dtype.type(1), angle.dtype.type(0))   # off v stays off v
    ra = np.where(a_first, a, np.minimum(1 - a, below_one))
    rb = np.where(b_first, b, np.minimum(1 - b, below_one))
    antipode = np.where(b_first, ra - 0.5, ra + 0.5)
    rb = np.where(same & (antipode > 0) & (antipode < 1), antipode, rb)
    return np.stack([ra, rb], 1).astype(angle.dtype), same


def _classify(circle: np.ndarray, r: np.ndarray, same: np.ndarray, n: int):
    """(node CN(P), end of the first step r(P) → CN(P)) (the first step of the planner)."""
    ca, cb = circle[:, 0], circle[:, 1]
    ta, tb = r[:, 0], r[:, 1]
    a_v, b_v, a_p, b_p = ta == 0, tb == 0, ta == 0.5, tb == 0.5
    cc = 2 * n + ca * (n - 1) + np.where(cb < ca, cb, cb - 1)
    node_diff = np.where(b_v, ca, np.where(a_v, n + cb, cc))
    is_node = a_v | b_v | (a_p & b_p)
    shift = 1 - np.maximum(ta, tb)
    node = np.where(same, np.where(ta > tb, n + ca, ca), node_diff)
    end_a = np.where(same, ta + shift, np.where(is_node | a_p, ta, 0.5))
    end_b = np.where(same, tb + shift, np.where(is_node | b_p, tb, 0.5))
    return node, np.stack([end_a, end_b], 1).astype(r.dtype)


def _d1_main(phi_i: np.ndarray, phi_f: np.ndarray, circle: np.ndarray):
    """n = 1: the move on D(1) from θ_A = φ_i to φ_f as two pieces that do not cross v."""
    d = np.mod(phi_f - phi_i, 1)
    delta = np.where((np.abs(d - 0.5) <= ANTIPODAL_TOL) | (d < 0.5), d, d - 1)
    up = np.floor(2 * phi_i) / 2 + 0.5
    down = np.ceil(2 * phi_i) / 2 - 0.5
    cut = np.where(delta > 0, np.minimum(up, phi_i + delta), np.maximum(down, phi_i + delta))
    pieces = []
    for a0, a1 in ((phi_i, cut), (cut, phi_i + delta)):
        b0, b1 = a0 + 0.5, a1 + 0.5
        base_a, base_b = np.floor(np.minimum(a0, a1)), np.floor(np.minimum(b0, b1))
        pieces.append((circle, np.stack([a0 - base_a, b0 - base_b], 1),
                       np.stack([a1 - base_a, b1 - base_b], 1)))
    return pieces


def segments(start_circle, start_angle, goal_circle, goal_angle, n_circles: int = 3,
             route: str | None = None):
    """The plans' S segments as arrays ``circle (N, S, 2)``, ``start``, ``end`` and the status.

    Invalid pairs are planned from a fixed valid stand-in; their status is nonzero.
    """
    n = n_circles
    route = ("zigzag" if n == 3 else "shortest") if route is None else route
    dtype = np.result_type(start_angle.dtype, goal_angle.dtype)
    sc, gc = np.asarray(start_circle, np.int32), np.asarray(goal_circle, np.int32)
    sa, ga = np.asarray(start_angle, dtype), np.asarray(goal_angle, dtype)
    code = np.maximum(_status(sc, sa, n), _status(gc, ga, n))
    ok = (code == OK)[:, None]
    safe_c, safe_a = np.array([0, min(1, n - 1)], np.int32), np.array([0.25, 0.75], dtype)
    sc, gc = np.where(ok, sc, safe_c), np.where(ok, gc, safe_c)
    sa, ga = np.where(ok, sa, safe_a), np.where(ok, ga, safe_a)
    (r_i, same_i), (r_f, same_f) = _retract(sc, sa), _retract(gc, ga)
    node_i, first_i = _classify(sc, r_i, same_i, n)
    node_f, first_f = _classify(gc, r_f, same_f, n)
    if n == 1:
        head = [(sc, sa, r_i), (sc, r_i, r_i)]
        tail = [(gc, r_f, r_f), (gc, r_f, ga)]
        main = _d1_main(r_i[:, 0], r_f[:, 0], sc)
    else:
        head = [(sc, sa, r_i), (sc, r_i, first_i)]
        tail = [(gc, first_f, r_f), (gc, r_f, ga)]
        moves = network(n).move_table()
        ids = routes(n, route).moves[node_i, node_f]                        # (N, L)
        main = [(moves["circle"][ids[:, k]], moves["start"][ids[:, k]].astype(dtype),
                 moves["end"][ids[:, k]].astype(dtype)) for k in range(ids.shape[1])]
    circle, seg_start, seg_end = (np.stack(x, 1) for x in zip(*(head + main + tail), strict=True))
    return circle.astype(np.int32), seg_start.astype(dtype), seg_end.astype(dtype), code


def _sample(circle, seg_start, seg_end, code, num_samples: int):
    """Sample the paths at t = k/(K − 1) by travelled length: ``(N, K, 2)`` circles, angles."""
    lengths = np.abs(seg_end - seg_start).sum(-1)                            # (N, S)
    cum_end = np.cumsum(lengths, -1)
    t = (np.arange(num_samples) / (num_samples - 1)).astype(seg_start.dtype)
    s = t * cum_end[:, -1:]                                                   # (N, K)
    idx = np.zeros(s.shape, np.intp)
    for j in range(lengths.shape[1] - 1):           # segments (but the last) ending ≤ s
        idx += cum_end[:, j:j + 1] <= s
    seg_len = np.take_along_axis(lengths, idx, 1)
    seg_begin = np.take_along_axis(cum_end - lengths, idx, 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = np.where(seg_len > 0, (s - seg_begin) / seg_len, 0)
    frac = np.clip(frac, 0, 1).astype(seg_start.dtype)[..., None]
    a0 = np.take_along_axis(seg_start, idx[..., None], 1)
    a1 = np.take_along_axis(seg_end, idx[..., None], 1)
    angle = np.mod(a0 + frac * (a1 - a0), 1)
    out_circle = np.take_along_axis(circle, idx[..., None], 1)
    angle[:, 0], angle[:, -1] = seg_start[:, 0], np.mod(seg_end[:, -1], 1)
    out_circle[:, 0], out_circle[:, -1] = circle[:, 0], circle[:, -1]
    bad = code != OK
    angle[bad], out_circle[bad] = np.nan, -1
    return out_circle, angle


def plan_paths_chunks(start_circle, start_angle, goal_circle, goal_angle, num_samples: int = 129,
                      n_circles: int = 3, route: str | None = None, chunk: int = 16384):
    """Yield ``(circle, angle)`` of the planned paths for consecutive chunks of the pairs."""
    if num_samples < 2:
        raise ValueError(f"num_samples must be >= 2, got {num_samples}")
    for lo in range(0, len(start_angle), chunk):
        part = slice(lo, lo + chunk)
        yield _sample(*segments(start_circle[part], start_angle[part], goal_circle[part],
                                goal_angle[part], n_circles, route), num_samples)


def plan_paths(start_circle, start_angle, goal_circle, goal_angle, num_samples: int = 129,
               n_circles: int = 3, route: str | None = None, chunk: int = 16384):
    """Planned paths sampled at t = k/(K − 1): ``circle int32 (N, K, 2)``, ``angle (N, K, 2)``.

    The inputs are ``(N, 2)`` arrays of circles and angles of P_i and P_f. Invalid pairs give
    circle −1 and NaN angles, as in wedgejax.
    """
    chunks = list(plan_paths_chunks(start_circle, start_angle, goal_circle, goal_angle,
                                    num_samples, n_circles, route, chunk))
    if not chunks:
        dtype = np.result_type(start_angle.dtype, goal_angle.dtype)
        return (np.empty((0, num_samples, 2), np.int32), np.empty((0, num_samples, 2), dtype))
    return tuple(np.concatenate(x) for x in zip(*chunks, strict=True))
