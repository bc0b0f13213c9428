"""The two-robot planner (docs/model.md) as a pure-Python loop over pairs: reference, baseline.

One pair at a time, scalar Python arithmetic (floats are IEEE doubles), no NumPy inside the
loop: retract, classify, route, segments, then the samples at t = k/(K − 1) by travelled
length, found by walking along the segments once per path (O(K + S)). Only the network's
node/move/route tables come from wedgejax, converted to Python lists once.
"""

from __future__ import annotations

import functools
import itertools
import math

from wedgejax._network import network
from wedgejax._routes import routes

__all__ = ["plan_path", "plan_paths"]

ANTIPODAL_TOL = 1e-6
"""n = 1: θ_A of r(P_i), r(P_f) differing by ½ within this tolerance count as antipodal."""


@functools.cache
def _tables(n: int, route: str):
    moves = network(n).move_table()
    move_list = [(tuple(map(int, c)), tuple(map(float, a)), tuple(map(float, b)))
                 for c, a, b in zip(moves["circle"], moves["start"], moves["end"],
                                    strict=True)]
    return move_list, routes(n, route).moves.tolist()


def _valid(c: tuple[int, int], a: tuple[float, float], n: int) -> bool:
    if not all(math.isfinite(x) and 0 <= x < 1 for x in a):
        return False
    if not all(0 <= k < n for k in c):
        return False
    if c[0] == c[1]:
        d = abs(a[0] - a[1])
        return min(d, 1 - d) > 0
    return min(a[0], 1 - a[0]) + min(a[1], 1 - a[1]) > 0


def _below_one(x: float) -> float:
    """θ = 1 − dist for a robot off v: never rounds onto v from above."""
    return min(x, math.nextafter(1.0, 0.0))


def _retract(c: tuple[int, int], a: tuple[float, float]):
    """r(P) = H_1(P) and whether P has both robots on one circle, off v."""
    ta, tb = a
    same = c[0] == c[1] and ta > 0 and tb > 0
    if same:
        below = ta < tb
        alpha, beta = (ta, 1 - tb) if below else (1 - ta, tb)
        lam = 0.5 / (alpha + beta)
        a_first, b_first = below, not below
    else:
        alpha, beta = min(ta, 1 - ta), min(tb, 1 - tb)
        lam = 0.5 / max(alpha, beta)
        a_first, b_first = ta <= 0.5, tb <= 0.5
    da, db = alpha * lam, beta * lam
    if not same:
        da = 0.5 if alpha >= beta else da
        db = 0.5 if beta >= alpha else db
    ra = da if a_first else _below_one(1 - da)
    rb = db if b_first else _below_one(1 - db)
    if same:
        antipode = ra - 0.5 if b_first else ra + 0.5
        rb = antipode if 0 < antipode < 1 else rb
    return (ra, rb), same


def _classify(c: tuple[int, int], r: tuple[float, float], same: bool, n: int):
    """(node CN(P), end of the first step r(P) → CN(P)) (the first step of the planner)."""
    ca, cb = c
    ta, tb = r
    if same:
        shift = 1 - max(ta, tb)
        return (n + ca if ta > tb else ca), (ta + shift, tb + shift)
    if tb == 0:
        return ca, r
    if ta == 0:
        return n + cb, r
    node = 2 * n + ca * (n - 1) + (cb if cb < ca else cb - 1)
    if ta == 0.5 and tb == 0.5:
        return node, r
    return node, (ta if ta == 0.5 else 0.5, tb if tb == 0.5 else 0.5)


def _d1_main(phi_i: float, phi_f: float, c: tuple[int, int]):
    """n = 1: the move on D(1) from θ_A = φ_i to φ_f as two pieces that do not cross v."""
    d = (phi_f - phi_i) % 1.0
    delta = d if abs(d - 0.5) <= ANTIPODAL_TOL or d < 0.5 else d - 1
    if delta > 0:
        cut = min(math.floor(2 * phi_i) / 2 + 0.5, phi_i + delta)
    else:
        cut = max(math.ceil(2 * phi_i) / 2 - 0.5, phi_i + delta)
    pieces = []
    for a0, a1 in ((phi_i, cut), (cut, phi_i + delta)):
        base_a = math.floor(min(a0, a1))
        base_b = math.floor(min(a0, a1) + 0.5)
        pieces.append((c, (a0 - base_a, a0 + 0.5 - base_b), (a1 - base_a, a1 + 0.5 - base_b)))
    return pieces


def _segments(sc, sa, gc, ga, n: int, route: str):
    r_i, same_i = _retract(sc, sa)
    r_f, same_f = _retract(gc, ga)
    if n == 1:
        return [(sc, sa, r_i), (sc, r_i, r_i), *_d1_main(r_i[0], r_f[0], sc),
                (gc, r_f, r_f), (gc, r_f, ga)]
    node_i, first_i = _classify(sc, r_i, same_i, n)
    node_f, first_f = _classify(gc, r_f, same_f, n)
    move_list, table = _tables(n, route)
    main = [move_list[m] for m in table[node_i][node_f]]
    return [(sc, sa, r_i), (sc, r_i, first_i), *main, (gc, first_f, r_f), (gc, r_f, ga)]


def plan_path(start_circle, start_angle, goal_circle, goal_angle, num_samples: int = 129,
              n_circles: int = 3, route: str | None = None):
    """One planned path sampled at t = k/(K − 1): lists of K (circle_A, circle_B) and angles.

    An invalid pair gives circles (−1, −1) and NaN angles at every sample.
    """
    n = n_circles
    route = ("zigzag" if n == 3 else "shortest") if route is None else route
    sc, gc = tuple(map(int, start_circle)), tuple(map(int, goal_circle))
    sa, ga = tuple(map(float, start_angle)), tuple(map(float, goal_angle))
    if not (_valid(sc, sa, n) and _valid(gc, ga, n)):
        return [(-1, -1)] * num_samples, [(math.nan, math.nan)] * num_samples
    segs = _segments(sc, sa, gc, ga, n, route)
    lengths = [abs(e[0] - s[0]) + abs(e[1] - s[1]) for _, s, e in segs]
    cum_end = list(itertools.accumulate(lengths))
    circles, angles = [sc], [sa]
    j = 0
    for k in range(1, num_samples - 1):
        s = k / (num_samples - 1) * cum_end[-1]
        # Advance to the segment holding s (zero-length segments are skipped).
        while j < len(segs) - 1 and cum_end[j] <= s:
            j += 1
        c, a0, a1 = segs[j]
        begin = cum_end[j] - lengths[j]
        frac = min(max((s - begin) / lengths[j], 0.0), 1.0) if lengths[j] > 0 else 0.0
        circles.append(c)
        angles.append(tuple((x + frac * (y - x)) % 1.0 for x, y in zip(a0, a1, strict=True)))
    circles.append(gc)
    angles.append(ga)
    return circles, angles


def plan_paths(start_circle, start_angle, goal_circle, goal_angle, num_samples: int = 129,
               n_circles: int = 3, route: str | None = None):
    """:func:`plan_path` for each pair of the ``(N, 2)`` sequences; lists of per-path lists."""
    out = [plan_path(sc, sa, gc, ga, num_samples, n_circles, route)
           for sc, sa, gc, ga in zip(start_circle, start_angle, goal_circle, goal_angle,
                                      strict=True)]
    return [c for c, _ in out], [a for _, a in out]
