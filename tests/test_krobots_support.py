"""Hypothesis strategies and analytic checks for k robots (imported by the k-robot tests)."""

from __future__ import annotations

import jax
import numpy as np
from hypothesis import strategies as st
from strategies import collision, float32_angle

import wedgejax as wj

SPECIAL = (0.0, 0.5, 1e-6, 1 - 1e-6, 0.25, 0.75, 1 / 3, 2 / 3)


@st.composite
def k_configs(draw, n_circles: int, n_robots: int, generic: bool = False):
    """A valid configuration of k robots as ``(circles, angles)`` lists (float32 angles).

    ``generic=True`` keeps every robot at least 0.02 from v and from the others, and the two
    smallest normalized distances apart, so that r(P) is on an open edge.
    """
    circles = draw(st.lists(st.integers(0, n_circles - 1), min_size=n_robots,
                            max_size=n_robots))
    if generic:
        angle = st.floats(0.02, 0.98)
    else:
        angle = st.one_of(st.floats(0, 1, exclude_max=True, width=32, allow_subnormal=False),
                          st.sampled_from(SPECIAL))
    angles = draw(st.lists(angle, min_size=n_robots, max_size=n_robots))
    # Angles within a few float32 ulps of the smallest normal are left out: scaling them (as H
    # does) gives subnormals, which XLA:CPU flushes to the vertex.
    angles = [float32_angle(a) for a in angles]
    angles = [0.0 if 0 < a < 1e-30 else a for a in angles]
    if collision(circles, angles) or (generic and not _generic(circles, angles)):
        # A fixed valid stand-in: robot i on circle i mod n, spread on its circle.
        circles = [i % n_circles for i in range(n_robots)]
        angles = [float(np.float32((1 + i // n_circles) / (2 + (n_robots - 1) // n_circles)
                                   - 0.013 * (i + 1))) for i in range(n_robots)]
    return circles, angles


def _generic(circles, angles) -> bool:
    c, a = np.asarray(circles), np.asarray(angles, np.float64)
    if (np.minimum(a, 1 - a) < 0.02).any():
        return False
    same = c[:, None] == c[None, :]
    gap = np.abs(a[:, None] - a[None, :]) + np.eye(len(a))
    if (same & (gap < 0.02)).any():
        return False
    m = np.array([np.sum(c == x) for x in c])
    d = np.sort((m + 1) * np.minimum(a, 1 - a))
    return len(d) < 2 or (d[1] - d[0] > 0.02 and d[0] < 0.98)


def stack(cfgs) -> wj.Config:
    """Stack ``(circles, angles)`` pairs into one batched Config ``(B, k)``."""
    return wj.Config.of([c for c, _ in cfgs], [a for _, a in cfgs])


def pairwise_clearance(circle, start, end) -> np.ndarray:
    """Exact minimum over a linear move of every pair's separation: ``(*batch, pairs)``.

    Each robot moves linearly in θ from ``start`` to ``end`` on ``circle`` (arrays
    ``(*batch, k)``, moves inside [0, 1]); :func:`wedgejax.linear_min_separation` per pair.
    """
    k = np.shape(circle)[-1]
    i, j = np.triu_indices(k, 1)
    if len(i) == 0:
        return np.full((*np.shape(circle)[:-1], 1), np.inf)
    pick = np.stack([i, j], -1)                       # (pairs, 2)
    c = np.asarray(circle)[..., pick]
    return np.asarray(_clearance(c, np.asarray(start)[..., pick], np.asarray(end)[..., pick]))


_clearance = jax.jit(wj.linear_min_separation)
gamma_distance = jax.jit(wj.gamma_distance)
