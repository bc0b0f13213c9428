"""The continuity analyzer (SPEC s.5): measure where the planner's path map jumps.

The planner is a map s : X × X → P(X), (P_i, P_f) ↦ path, given to the analyzer as a function
``paths_fn(start, goal) → Config (..., K, 2)`` sampling each path at t_k = k/(K − 1). For a
pair and a size δ the **jump** is

    J(δ) = max_d max_k d_X( s(P_i, P_f)(t_k), s(P_i', P_f')(t_k) ),

where (P_i', P_f') is the pair moved by δ along direction d (distance δ in the sup metric of
X × X) and d_X is :func:`~wedgejax.config_distance`. A direction moves each robot of each
perturbed endpoint by a signed length δ·u along Γ (|u| ≤ 1, max |u| = 1); a robot that sits at
v or crosses it continues on a chosen circle, on the side given by the sign (:class:`Directions`,
:func:`make_directions`: axis moves ±δ of each robot, a robot at v entering one circle on either
side, plus random moves onto random circles; :func:`jump` also takes explicit directions, e.g.
onto every circle). A move whose motion could collide (:func:`_move`) is skipped: close in the
metric, such a pair is not close along X.

**Verdict.** With δ_1 > δ_2 the two smallest sizes, a pair is *discontinuous* when

    J(δ_2) ≥ κ·δ_2   and   J(δ_2) ≥ √(δ_2/δ_1) · J(δ_1),

i.e. the jump is well above the δ scale and does not shrink like δ (its scaling exponent
log(J(δ_1)/J(δ_2)) / log(δ_1/δ_2) is below ½: 0 for a jump, 1 for a Lipschitz map). A single
threshold on J cannot work: near (v, v) the map is continuous but steep (λ = ½/max(α, β) blows
up), so J(δ) is large there but still shrinks linearly with δ.

**Restricted perturbations** (``restricted=True``) stay inside the pair's domain U', V', W'
(paper s.6): a robot at v of a j-point preimage stays at v; at a cross-center preimage B follows
A at the same distance to v (α = β kept exactly); no robot reaches or crosses v; directions that
leave the domain anyway are discarded.

**Predicted set** (for precision and recall only): a perturbed endpoint with exactly one robot
within δ_2 of v — the detector's resolution, since an axis move carries a robot that close across
v; on the slice grids this is exactly θ = 0.

Kernels are ``jit`` + ``vmap`` over fixed-size chunks (the last one padded), sharded over all JAX
devices along the batch axis; every random direction is drawn from ``fold_in(key, index)`` of
its sample, so results do not depend on the chunk size or the device count.
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
import json
import math
import os
import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from jax.sharding import Mesh, NamedSharding, PartitionSpec

from . import _sampling
from ._jit import jit
from ._planner import domain, is_node_point, plan_paths
from ._space import Config, Status, config_distance, status, vertex_distance
from ._types import Array, Bool, Float, Int

__all__ = [
    "Directions", "AnalysisResult", "make_directions", "jump", "analyze_pairs", "summarize",
    "run_analysis", "scaling", "default_paths_fn", "DELTAS", "KAPPA", "NUM_SAMPLES",
    "AXIS_CIRCLES", "CHUNK_SIZE", "SCALING_PAIRS",
    "GENERIC", "JPOINT", "CROSS_CENTER",
]

PathsFn = Callable[[Config, Config], Config]

DELTAS = (1e-3, 1e-4)
"""Default perturbation sizes δ (decreasing): the verdict compares the last two."""

KAPPA = 10.0
"""A discontinuity needs J(δ_2) ≥ κ·δ_2: well above the δ scale (and above rounding noise)."""

NUM_SAMPLES = 65
"""Default samples K per path for the analyzer's planner."""

CHUNK_SIZE = 256
"""Default pairs per chunk (rounded up to a multiple of the device count). With 20 directions
and 2 sizes a chunk of generic pairs plans 26 × 256 paths (41 × 256 at most): 7–11 MB of
sampled paths at K = 65. Measured on 2 cores, 256 ran 1.3–1.4× faster than 1024 when a chunk
planned 41 paths a pair (44 MB): output buffers above glibc's 32 MB mmap threshold are mapped
afresh, and page-faulted in, on every call."""

GENERIC, JPOINT, CROSS_CENTER = 0, 1, 2
"""Kinds of an endpoint: not a node point, a j-point preimage (exactly one robot at v), a
cross-center preimage (different circles, α = β > 0)."""

@functools.cache
def default_paths_fn(num_samples: int = NUM_SAMPLES, n_circles: int = 3) -> PathsFn:
    """The library's planner as a ``paths_fn``: :func:`~wedgejax.plan_paths` without checks.

    Cached, so repeated analyses reuse one compiled kernel.
    """
    return functools.partial(plan_paths, num_samples=num_samples, n_circles=n_circles,
                             route=None, check=False)


# -- directions ----------------------------------------------------------------------------------

@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Directions:
    """Perturbation directions of pairs, per endpoint (P_i, P_f) and robot (A, B).

    Attributes:
        step: float ``(*batch, D, 2, 2)`` signed length along Γ in units of δ (counterclockwise
            positive), sup-norm 1 over the perturbed entries, 0 elsewhere.
        circle: int32 ``(*batch, D, 2, 2)`` circle a robot continues on when it leaves v or
            crosses it (it lands on the side given by the sign of its signed position).
    """

    step: Float[Array, "*batch D 2 2"]
    circle: Int[Array, "*batch D 2 2"]


AXIS_CIRCLES = 2
"""Circles per robot for the axis moves (consecutive from a uniform one; n gives every circle)."""


def _num_directions(num_random: int, perturb: tuple[bool, bool], axis_circles: int) -> int:
    return 4 * axis_circles * sum(perturb) + num_random


def _twins(num_random: int, perturb: tuple[bool, bool], axis_circles: int,
           explicit: Directions | None = None) -> np.ndarray:
    """For each direction of :func:`make_directions`, the axis move that differs from it only
    in its circle (the same robot and sign, on the first circle), or −1; all −1 for
    ``explicit`` directions.

    Such a move lands on the same configuration unless the robot leaves or crosses v.
    """
    if explicit is not None:
        return np.full(explicit.step.shape[-3], -1, np.int32)
    twins = []
    for robot in range(2 * sum(perturb)):                   # the order of make_directions
        for k in range(axis_circles):
            for sign in range(2):
                twins.append(2 * axis_circles * robot + sign if k else -1)
    return np.asarray(twins + [-1] * num_random, np.int32)


def make_directions(key, num_random: int = 4, n_circles: int = 3,
                    perturb: tuple[bool, bool] = (True, True), dtype: Any = None,
                    axis_circles: int = AXIS_CIRCLES) -> Directions:
    """Directions for one pair: axis moves of each robot alone, then ``num_random`` random moves.

    Axis moves: each robot of each perturbed endpoint by ±δ, landing (if it leaves or crosses
    v) on each of ``axis_circles`` distinct circles — consecutive from a uniform one. So a robot
    within δ of v is always carried across v onto ``axis_circles`` circles, and a robot at v
    enters each of them on either side. Random moves: u uniform in [−1, 1] for every robot of
    the perturbed endpoints, rescaled to max |u| = 1, circles uniform.
    ``D = 4·axis_circles·(number perturbed) + num_random``; one uniform draw of ``key``.
    """
    if not 1 <= axis_circles <= n_circles:
        raise ValueError(f"axis_circles must be in 1 … {n_circles}, got {axis_circles}")
    dtype = jnp.result_type(float) if dtype is None else dtype
    draw = jax.random.uniform(key, (1 + 2 * num_random, 2, 2), dtype)
    circles = jnp.minimum(jnp.floor(draw * n_circles), n_circles - 1).astype(jnp.int32)
    axis_steps, axis_circle = [], []
    for e in range(2):
        if not perturb[e]:
            continue
        for r in range(2):
            for k in range(axis_circles):
                for sign in (1.0, -1.0):
                    axis_steps.append(jnp.zeros((2, 2), dtype).at[e, r].set(sign))
                    axis_circle.append(jnp.mod(circles[0] + k, n_circles))
    mask = jnp.asarray(perturb, dtype)[:, None]                      # (endpoint, 1)
    u = (2.0 * draw[1:1 + num_random] - 1.0) * mask
    u = u / jnp.max(jnp.abs(u), axis=(-2, -1), keepdims=True)
    step = jnp.concatenate([jnp.stack(axis_steps), u]) if axis_steps else u
    circle = jnp.concatenate([jnp.stack(axis_circle), circles[1 + num_random:]]) \
        if axis_circle else circles[1 + num_random:]
    return Directions(step=step.astype(dtype), circle=circle)


# -- moving configurations along Γ ---------------------------------------------------------------

def _signed(angle):
    """Signed position along the circle: θ on the first half, θ − 1 on the second (v at 0)."""
    return jnp.where(angle <= 0.5, angle, angle - 1.0)


def _endpoint_kind(cfg: Config, n_circles: int) -> Int[Array, "*batch"]:
    at_v = cfg.angle == 0
    one_at_v = at_v[..., 0] ^ at_v[..., 1]
    node = is_node_point(cfg, n_circles)
    return jnp.where(one_at_v, JPOINT, jnp.where(node, CROSS_CENTER, GENERIC)).astype(jnp.int32)


def _restrict(step, kinds, at_v):
    """Restricted directions: a robot at v of a j-point preimage stays there; renormalize.

    ``step`` ``(C, D, 2, 2)``, ``kinds`` ``(C, 2)``, ``at_v`` ``(C, 2, 2)``. At a cross-center
    preimage B's step is derived from A's in :func:`_move`, so only A's entry counts for the
    sup-norm, which is brought back to 1.
    """
    fixed = (kinds[..., None] == JPOINT) & at_v                       # (C, 2, 2)
    step = jnp.where(fixed[:, None], 0.0, step)
    derived = (kinds[..., None] == CROSS_CENTER) & (jnp.arange(2) == 1)
    norm = jnp.max(jnp.abs(jnp.where(derived[:, None], 0.0, step)), axis=(-2, -1),
                   keepdims=True)
    return step / jnp.where(norm > 0, norm, 1.0)


def _move(cfg: Config, step, circle, delta, kind, restricted: bool, q: float):
    """Move each robot by the signed length ``delta·step`` along Γ (a motion of length ≤ δ).

    A robot that leaves v or reaches/crosses it continues on ``circle`` (then θ' = s' mod 1 with
    s' its new signed position). Restricted: at a cross-center preimage B stays on its side
    with |s'_B| = |s'_A|, rounded to a multiple of ``q`` so that α' = β' exactly.

    Returns ``(moved, leaves, blocked)``, ``leaves`` ``(..., 2)`` True where a robot left,
    reached or crossed v, ``blocked`` ``(...)`` True where the motion (both robots at constant
    speed along their moves) may collide, so that the perturbed pair is close in the metric but
    not along X (it is skipped): both robots are at v at some time; on one circle their order
    flips (a swap across the diagonal Δ); or a robot passing v enters or leaves a circle on the
    side where the other robot sits nearer to v.
    """
    s = _signed(cfg.angle)
    s_new = s + delta[..., None] * step
    if restricted:
        a = jnp.round(jnp.abs(s_new[..., 0]) / q) * q
        cc = jnp.stack([jnp.sign(s_new[..., 0]) * a, jnp.sign(s[..., 1]) * a], -1)
        s_new = jnp.where((kind == CROSS_CENTER)[..., None], cc, s_new)
    moved = s_new != s
    leaves = moved & ((s == 0) | (s * s_new <= 0))
    angle = jnp.mod(s_new, 1.0)
    angle = jnp.where(angle >= 1.0, 0.0, angle).astype(cfg.angle.dtype)
    new_circle = jnp.where(leaves, circle, cfg.circle)
    gap = jnp.mod(cfg.angle[..., 1] - cfg.angle[..., 0] + 0.5, 1.0) - 0.5
    gap_new = gap + (s_new[..., 1] - s[..., 1]) - (s_new[..., 0] - s[..., 0])
    one_circle = (cfg.circle[..., 0] == cfg.circle[..., 1]) & jnp.all(
        new_circle == cfg.circle, -1)
    touch = leaves | (s == 0) | (s_new == 0)
    blocked = (one_circle & (gap * gap_new <= 0)) | (touch[..., 0] & touch[..., 1])

    def behind(circ, pos, r):
        """The other robot on robot r's circle, on its side, nearer to v."""
        o = 1 - r
        return (circ[..., o] == circ[..., r]) & (pos[..., o] * pos[..., r] > 0) \
            & (jnp.abs(pos[..., r]) > jnp.abs(pos[..., o]))

    for r in range(2):
        blocked |= leaves[..., r] & (behind(cfg.circle, s, r) | behind(new_circle, s_new, r))
    return Config(new_circle, angle), leaves, blocked


# -- the kernel ----------------------------------------------------------------------------------
# Three jitted stages per chunk: perturb (the pairs to plan), plan (``paths_fn``), compare (jumps
# and verdicts). The planner's sampled paths are materialized between stages: fused into its
# consumers on XLA:CPU they were several times slower to compute.
#
# Repeated pairs are not planned twice. An axis move onto a second circle lands exactly where
# its twin on the first circle does (:func:`_twins`) unless the robot leaves or crosses v, so
# each pair plans its base and every direction without a twin in fixed rows, and only the twin
# moves that land elsewhere (and count) go, packed, into a reserve of one row a pair (per device
# group, so packing needs no communication). With the default directions a generic pair plans
# 25 paths instead of 41. A chunk that needs more reserve is planned again with room for every
# twin. Skipping an exact repeat leaves J unchanged bit for bit: J is a maximum over directions.

def _perturb(start: Config, goal: Config, index, key, deltas, explicit: Directions | None, *,
             num_random: int, perturb: tuple[bool, bool], restricted: bool, n_circles: int,
             axis_circles: int, groups: int, reserve: int):
    """Stage 1: the pairs to plan — each base pair, then its moved copies ``(nd, D)``.

    The C pairs of the chunk form ``groups`` consecutive groups (one per device). A group's
    rows are its pairs' fixed rows (the base, then the directions without a twin at each δ),
    then ``reserve`` rows holding, in order, its twin moves that are planned (padded with
    copies of its first twin move, which count for nothing).

    Returns ``(starts, goals, target, base, needed, ok, kinds)``: flat Configs ``(G·rows, 2)``
    to plan; per group ``target`` ``(G, rows)``, the entry ``pair·nd + j`` of J(δ_j) a row's
    path counts for (−1: a base, padding, or a direction that does not count); ``base``
    ``(G, rows)`` the row of that pair's base path; ``needed`` ``(G,)`` the reserve rows the
    group needs (more than ``reserve``: plan the chunk again with more); ``ok`` ``(C, nd, D)``
    the directions that count, ``kinds`` ``(C, 2)``.
    """
    dtype = start.angle.dtype
    c = start.shape[0]
    deltas = deltas.astype(dtype)
    if explicit is None:
        keys = jax.vmap(jax.random.fold_in, (None, 0))(key, index)
        dirs = jax.vmap(functools.partial(make_directions, num_random=num_random,
                                          n_circles=n_circles, perturb=perturb, dtype=dtype,
                                          axis_circles=axis_circles))(keys)
    else:
        dirs = jax.tree_util.tree_map(lambda x: jnp.broadcast_to(x, (c, *x.shape[-3:])),
                                      explicit)
    twins = _twins(num_random, perturb, axis_circles, explicit)
    kinds = jnp.stack([_endpoint_kind(start, n_circles), _endpoint_kind(goal, n_circles)], -1)
    at_v = jnp.stack([start.angle == 0, goal.angle == 0], 1)
    step = _restrict(dirs.step, kinds, at_v) if restricted else dirs.step
    step = step.astype(dtype) * jnp.asarray(perturb, dtype)[:, None]
    nd = deltas.shape[0]
    q = float(jnp.finfo(dtype).eps)

    def move(cfg: Config, e: int):
        base = Config(cfg.circle[:, None, None, :], cfg.angle[:, None, None, :])
        return _move(base, step[:, None, :, e, :], dirs.circle[:, None, :, e, :],
                     deltas[None, :, None], kinds[:, None, None, e], restricted, q)

    (ps, leave_s, block_s), (pg, leave_g, block_g) = move(start, 0), move(goal, 1)
    ok = (status(ps, n_circles) == Status.OK) & (status(pg, n_circles) == Status.OK)
    ok &= ~block_s & ~block_g
    if restricted:
        ok &= ~jnp.any(leave_s | leave_g, axis=-1)
        ok &= domain(ps, pg, n_circles, check=False) \
            == domain(start, goal, n_circles, check=False)[:, None, None]

    fixed, twin_moves = np.flatnonzero(twins < 0), np.flatnonzero(twins >= 0)
    twin = twins[twin_moves]

    def same(x):                                                      # (C, nd, D, 2) → (…, T)
        return jnp.all(x[:, :, twin_moves] == x[:, :, twin], -1)

    planned = ok[:, :, twin_moves] & ~(ok[:, :, twin] & same(ps.circle) & same(ps.angle)
                                       & same(pg.circle) & same(pg.angle))
    width = 1 + nd * len(fixed)                                       # fixed rows of a pair
    per_group = c // groups
    pair = jnp.arange(c, dtype=jnp.int32) % per_group                 # index in its group
    entry = pair[:, None, None] * nd + jnp.arange(nd, dtype=jnp.int32)[:, None]  # (C, nd, 1)
    fixed_target = jnp.concatenate([jnp.full((c, 1), -1, jnp.int32),
                                    jnp.where(ok[:, :, fixed], entry, -1).reshape(c, -1)], 1)
    twin_target = jnp.where(planned, entry, -1).reshape(c, -1)        # (C, nd·T)

    def fixed_rows(base: Config, moved: Config) -> Config:           # (C, width, 2)
        return Config(*(jnp.concatenate([b[:, None], m[:, :, fixed].reshape(c, -1, 2)], 1)
                        for b, m in ((base.circle, moved.circle), (base.angle, moved.angle))))

    def twin_rows(moved: Config) -> Config:                          # (C, nd·T, 2)
        return Config(moved.circle[:, :, twin_moves].reshape(c, -1, 2),
                      moved.angle[:, :, twin_moves].reshape(c, -1, 2))

    def pack(fixed_s: Config, fixed_g: Config, twin_s: Config, twin_g: Config, fixed_target,
             twin_target):
        """One group: its fixed rows, then its planned twin rows packed into the reserve."""
        flat_target = twin_target.reshape(-1)
        kept = flat_target >= 0
        place = jnp.where(kept, jnp.cumsum(kept) - 1, reserve)        # reserve: dropped
        source = jnp.full((reserve,), -1, jnp.int32).at[place].set(
            jnp.arange(flat_target.size, dtype=jnp.int32), mode="drop")
        take = jnp.maximum(source, 0)                                 # padding: row 0

        def rows(fixed: Config, twin: Config) -> Config:
            return Config(*(jnp.concatenate([f.reshape(-1, 2), t.reshape(-1, 2)[take]])
                            for f, t in ((fixed.circle, twin.circle),
                                         (fixed.angle, twin.angle))))

        target = jnp.concatenate([fixed_target.reshape(-1),
                                  jnp.where(source >= 0, flat_target[take], -1)])
        base = jnp.concatenate([jnp.repeat(jnp.arange(per_group, dtype=jnp.int32) * width,
                                           width),
                                take // twin_target.shape[-1] * width])
        return rows(fixed_s, twin_s), rows(fixed_g, twin_g), target, base, \
            jnp.sum(kept).astype(jnp.int32)

    def group(x):
        return x.reshape(groups, per_group, *x.shape[1:])

    s_rows, g_rows, target, base, needed = jax.vmap(pack)(*jax.tree_util.tree_map(group, (
        fixed_rows(start, ps), fixed_rows(goal, pg), twin_rows(ps), twin_rows(pg), fixed_target,
        twin_target)))
    flat = jax.tree_util.tree_map(lambda x: x.reshape(-1, 2), (s_rows, g_rows))
    return (*flat, target, base, needed, ok, kinds)


def _compare(start: Config, goal: Config, paths: Config, target, base, ok, kinds, deltas, *,
             perturb: tuple[bool, bool], n_circles: int) -> dict[str, Array]:
    """Stage 3: J at each δ, the verdict and the predicted set for a chunk ``(C,)``."""
    c, nd = start.shape[0], ok.shape[1]
    groups, rows = target.shape
    deltas = deltas.astype(start.angle.dtype)
    k = paths.angle.shape[-2]
    paths = Config(paths.circle.reshape(groups, rows, k, 2),
                   paths.angle.reshape(groups, rows, k, 2))
    size = c // groups * nd

    def group_jumps(paths: Config, target, base):
        base_path = Config(paths.circle[base], paths.angle[base])
        dist = jnp.max(config_distance(base_path, paths), axis=-1)      # (rows,)
        return jnp.full((size,), -jnp.inf, dist.dtype).at[
            jnp.where(target >= 0, target, size)].max(dist, mode="drop")

    jumps = jax.vmap(group_jumps)(paths, target, base).reshape(c, nd)  # NaN propagates
    jumps = jnp.where(jnp.isneginf(jumps), jnp.nan, jumps)
    valid = (status(start, n_circles) == Status.OK) & (status(goal, n_circles) == Status.OK)
    j1, j2 = jumps[:, -2], jumps[:, -1]
    d1, d2 = deltas[-2], deltas[-1]
    discontinuous = (j2 >= KAPPA * d2) & (j2 >= jnp.sqrt(d2 / d1) * j1)
    # Predicted (SPEC s.5): a perturbed endpoint with exactly one robot at v, at the resolution
    # δ_2 of the detector (a robot within δ_2 of v is moved across v by an axis direction).
    near_v = jnp.stack([vertex_distance(start.angle), vertex_distance(goal.angle)], 1) <= d2
    predicted = jnp.any((jnp.sum(near_v, -1) == 1) & jnp.asarray(perturb), -1)
    return dict(jump=jumps, discontinuous=discontinuous & valid, predicted=predicted & valid,
                domain=domain(start, goal, n_circles, check=False), kind=kinds, valid=valid,
                directions=jnp.sum(ok, -1).astype(jnp.int32))


# The perturbation stage ran 15–20% slower with the XLA:CPU options of ``_jit`` (plain jit).
_perturb_jit = jax.jit(_perturb, static_argnames=("num_random", "perturb", "restricted",
                                                   "n_circles", "axis_circles", "groups",
                                                   "reserve"))
_compare_jit = jit(_compare, static_argnames=("perturb", "n_circles"))


@functools.cache
def _jitted(paths_fn: PathsFn) -> PathsFn:
    return jit(paths_fn)


def _chunk(start: Config, goal: Config, index, key, deltas, explicit, *, num_random, perturb,
           restricted, paths_fn, n_circles, axis_circles, groups, reserve
           ) -> tuple[dict[str, Array], Array]:
    """Per-sample jumps and verdicts of a chunk ``(C,)`` of pairs (the module docstring), and
    the reserve rows each group needed (above ``reserve``: plan the chunk again with more)."""
    starts, goals, target, base, needed, ok, kinds = _perturb_jit(
        start, goal, index, key, deltas, explicit, num_random=num_random, perturb=perturb,
        restricted=restricted, n_circles=n_circles, axis_circles=axis_circles, groups=groups,
        reserve=reserve)
    paths = _jitted(paths_fn)(starts, goals)
    return _compare_jit(start, goal, paths, target, base, ok, kinds, deltas, perturb=perturb,
                        n_circles=n_circles), needed


@functools.cache
def _mesh(devices: tuple) -> Mesh:
    return Mesh(np.asarray(devices, dtype=object), ("batch",))


def _run_chunks(start: Config, goal: Config, *, key, deltas, explicit, num_random, perturb,
                restricted, paths_fn, n_circles, axis_circles, chunk_size, index_offset,
                progress, desc) -> dict[str, np.ndarray]:
    """Run :func:`_chunk` over fixed-size chunks (last one padded), sharded over all devices.

    The reserve for twin moves (the kernel notes above) is one row a pair; a chunk that needs
    more is planned again with room for all its twin moves, and the next chunks are dispatched
    with the reserve the last one needed (two compiled shapes at most).
    """
    devices = tuple(jax.devices())
    mesh = _mesh(devices)
    batch, replicated = NamedSharding(mesh, PartitionSpec("batch")), NamedSharding(
        mesh, PartitionSpec())
    groups = len(devices)
    chunk = max(1, math.ceil(chunk_size / groups)) * groups
    n = start.shape[0]
    circles = np.asarray(start.circle), np.asarray(goal.circle)
    angles = np.asarray(start.angle), np.asarray(goal.angle)
    # Reserve rows per group for the twin moves that land elsewhere: one a pair, or all.
    twins = int(np.sum(_twins(num_random, perturb, axis_circles, explicit) >= 0))
    per_group = chunk // groups
    small, large = per_group * min(1, twins), per_group * len(deltas) * twins

    def fitting(needed: int) -> int:
        return small if needed <= small else large

    reserve = small
    key = jax.device_put(key, replicated)
    deltas = jax.device_put(jnp.asarray(deltas), replicated)
    explicit = None if explicit is None else jax.device_put(explicit, replicated)
    num_chunks = max(1, math.ceil(n / chunk))
    bar = None
    if progress or (progress is None and num_chunks > 8):
        from tqdm.auto import tqdm

        bar = tqdm(total=n, desc=desc, unit="pair", leave=False)
    outputs: list[dict[str, np.ndarray]] = []
    pending = None

    def run(args, reserve):
        return _chunk(*args, key, deltas, explicit, num_random=num_random, perturb=perturb,
                      restricted=restricted, paths_fn=paths_fn, n_circles=n_circles,
                      axis_circles=axis_circles, groups=groups, reserve=reserve)

    def collect(args, result, size, rows):
        nonlocal reserve
        out, needed = result
        needed = int(np.max(np.asarray(needed)))
        if needed > rows:                             # did not fit: plan it again
            out, _ = run(args, fitting(needed))
        reserve = fitting(needed)
        outputs.append({k: np.asarray(v)[:size] for k, v in out.items()})
        if bar is not None:
            bar.update(size)

    for i in range(num_chunks):
        lo, hi = i * chunk, min(n, (i + 1) * chunk)
        take = np.minimum(np.arange(lo, lo + chunk), max(hi - 1, 0))   # pad with the last pair
        arrays = [x[take] if n else np.zeros((chunk, 2), x.dtype) for x in (*circles, *angles)]
        index = np.arange(lo, lo + chunk, dtype=np.uint32) + np.uint32(index_offset)
        cs, cg, as_, ag = (jax.device_put(x, batch) for x in arrays)
        args = (Config(cs, as_), Config(cg, ag), jax.device_put(index, batch))
        dispatched = (args, run(args, reserve), hi - lo, reserve)
        if pending is not None:
            collect(*pending)
        pending = dispatched
    collect(*pending)
    if bar is not None:
        bar.close()
    return {k: np.concatenate([o[k] for o in outputs]) for k in outputs[0]}


_PERTURB = {"both": (True, True), "start": (True, False), "goal": (False, True)}


def _common(start, goal, deltas, perturb, n_circles, paths_fn, num_samples, key):
    if not isinstance(start, Config) or not isinstance(goal, Config):
        raise TypeError("start and goal must be wedgejax.Config")
    if perturb not in _PERTURB:
        raise ValueError(f"perturb must be one of {tuple(_PERTURB)}, got {perturb!r}")
    if not isinstance(n_circles, int | np.integer) or n_circles < 2:
        raise ValueError(f"the analyzer needs n_circles >= 2, got {n_circles!r}")
    deltas = tuple(float(d) for d in np.atleast_1d(deltas))
    if any(not d > 0 for d in deltas) or list(deltas) != sorted(deltas, reverse=True):
        raise ValueError(f"deltas must be positive and decreasing, got {deltas}")
    batch = jnp.broadcast_shapes(start.shape, goal.shape)

    def flat(c: Config) -> Config:
        angle = jnp.asarray(c.angle)
        angle = angle if jnp.issubdtype(angle.dtype, jnp.floating) else angle.astype(float)
        return Config(jnp.broadcast_to(jnp.asarray(c.circle, jnp.int32), (*batch, 2)
                                       ).reshape(-1, 2),
                      jnp.broadcast_to(angle, (*batch, 2)).reshape(-1, 2))

    paths_fn = default_paths_fn(num_samples, int(n_circles)) if paths_fn is None else paths_fn
    key = jax.random.PRNGKey(key) if isinstance(key, int | np.integer) else key
    return flat(start), flat(goal), batch, deltas, _PERTURB[perturb], paths_fn, key


def jump(start: Config, goal: Config, delta: float | Sequence[float] = DELTAS,
         directions: int | Directions = 4, key=0, paths_fn: PathsFn | None = None,
         n_circles: int = 3, *, num_samples: int = NUM_SAMPLES, perturb: str = "both",
         restricted: bool = False, axis_circles: int = AXIS_CIRCLES, chunk_size: int = CHUNK_SIZE
         ) -> Float[Array, "*batch"]:
    """J(δ) = max over directions and path samples of d_X(s(P_i, P_f)(t_k), s(P_i', P_f')(t_k)).

    Args:
        start, goal: the pairs (batch shapes broadcast).
        delta: one size δ (result ``(*batch,)``) or a decreasing sequence (``(*batch, len)``).
        directions: the number of random directions on top of the axis moves of
            :func:`make_directions` (over ``axis_circles`` circles), or explicit
            :class:`Directions` ``(D, 2, 2)`` for all pairs.
        key: PRNG key or int seed; sample k uses ``fold_in(key, k)``.
        paths_fn: the planner, ``(start, goal) → Config (..., K, 2)`` over a 1-D batch; default
            :func:`default_paths_fn` ``(num_samples, n_circles)``.
        perturb: ``"both"``, ``"start"`` or ``"goal"``: which endpoints move.
        restricted: keep the perturbed pair in its domain U', V', W' (module docstring).

    Directions whose perturbed pair is invalid, or whose motion could collide (:func:`_move`),
    are skipped; NaN where none is left.
    """
    scalar = np.ndim(delta) == 0
    s, g, batch, deltas, mask, paths_fn, key = _common(start, goal, delta, perturb, n_circles,
                                                       paths_fn, num_samples, key)
    explicit = directions if isinstance(directions, Directions) else None
    num_random = 0 if explicit is not None else int(directions)
    out = _run_chunks(s, g, key=key, deltas=deltas, explicit=explicit, num_random=num_random,
                      perturb=mask, restricted=restricted, paths_fn=paths_fn,
                      n_circles=int(n_circles), axis_circles=axis_circles,
                      chunk_size=chunk_size, index_offset=0, progress=False, desc="jump")
    jumps = jnp.asarray(out["jump"]).reshape(*batch, len(deltas))
    return jumps[..., 0] if scalar else jumps


# -- results -------------------------------------------------------------------------------------

@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class AnalysisResult:
    """Per-sample measurements of a batch of pairs (a pytree; leaves are host arrays).

    Attributes:
        start, goal: the pairs, Config ``(N, 2)``.
        jump: float ``(N, len(deltas))`` J(δ) at each δ (NaN: an invalid pair, no direction
            left, or NaN paths from the planner).
        discontinuous: bool ``(N,)`` the verdict (module docstring).
        predicted: bool ``(N,)`` on the predicted set: a perturbed endpoint has exactly one robot
            within δ_2 of v (SPEC s.5; the grid's θ = 0 lines exactly).
        domain: int ``(N,)`` 0 = U', 1 = V', 2 = W' (:func:`~wedgejax.domain`).
        kind: int ``(N, 2)`` kind of P_i and P_f: GENERIC, JPOINT, CROSS_CENTER.
        valid: bool ``(N,)`` a valid pair (not a skipped collision point).
        directions: int ``(N, len(deltas))`` directions counted (valid perturbed pairs).
        perturbed: bool ``(N, 2)`` which endpoints were perturbed.
        restricted: bool ``(N,)`` perturbations restricted to the pair's domain.
        deltas: the sizes δ (static).
    """

    start: Config
    goal: Config
    jump: Float[Array, "N nd"]
    discontinuous: Bool[Array, " N"]
    predicted: Bool[Array, " N"]
    domain: Int[Array, " N"]
    kind: Int[Array, "N 2"]
    valid: Bool[Array, " N"]
    directions: Int[Array, "N nd"]
    perturbed: Bool[Array, "N 2"]
    restricted: Bool[Array, " N"]
    deltas: tuple[float, ...] = dataclasses.field(metadata={"static": True}, default=DELTAS)

    @property
    def size(self) -> int:
        return int(self.valid.shape[0])

    @property
    def ratio(self) -> Float[Array, "N nd"]:
        """J(δ)/δ at each δ."""
        return self.jump / np.asarray(self.deltas)

    def __getitem__(self, index) -> AnalysisResult:
        return jax.tree_util.tree_map(lambda x: x[index], self)

    @staticmethod
    def concatenate(results: Sequence[AnalysisResult]) -> AnalysisResult:
        """Join results measured with the same δ values."""
        if len({r.deltas for r in results}) != 1:
            raise ValueError("results to concatenate must share their deltas")
        return jax.tree_util.tree_map(lambda *xs: np.concatenate(xs), *results)


def analyze_pairs(start: Config, goal: Config, *, deltas: Sequence[float] = DELTAS,
                  directions: int = 4, key=0, paths_fn: PathsFn | None = None,
                  n_circles: int = 3, num_samples: int = NUM_SAMPLES, perturb: str = "both",
                  restricted: bool = False, axis_circles: int = AXIS_CIRCLES,
                  chunk_size: int = CHUNK_SIZE, index_offset: int = 0, progress: bool | None = None,
                  desc: str = "analyze") -> AnalysisResult:
    """Measure J at each δ and judge every pair (:class:`AnalysisResult`); see :func:`jump`.

    ``deltas`` needs at least two decreasing sizes. Sample k draws its directions from
    ``fold_in(key, index_offset + k)``: splitting a batch into runs with matching offsets gives
    the same result. A tqdm bar shows on runs of more than 8 chunks (``progress`` forces it).
    """
    s, g, _, deltas, mask, paths_fn, key = _common(start, goal, deltas, perturb, n_circles,
                                                   paths_fn, num_samples, key)
    if len(deltas) < 2:
        raise ValueError("the verdict compares two sizes: pass at least two deltas")
    out = _run_chunks(s, g, key=key, deltas=deltas, explicit=None, num_random=int(directions),
                      perturb=mask, restricted=restricted, paths_fn=paths_fn,
                      n_circles=int(n_circles), axis_circles=axis_circles,
                      chunk_size=chunk_size, index_offset=index_offset, progress=progress,
                      desc=desc)
    n = s.shape[0]
    return AnalysisResult(
        start=Config(np.asarray(s.circle), np.asarray(s.angle)),
        goal=Config(np.asarray(g.circle), np.asarray(g.angle)),
        perturbed=np.broadcast_to(np.asarray(mask), (n, 2)).copy(),
        restricted=np.full(n, bool(restricted)), deltas=deltas, **out)


# -- summary -------------------------------------------------------------------------------------

def _fraction(num: int, den: int) -> float | None:
    return float(num / den) if den else None


def _max(x: np.ndarray) -> float | None:
    x = x[np.isfinite(x)]
    return float(x.max()) if x.size else None


def _pair_text(r: AnalysisResult, i: int) -> str:
    return f"P_i={r.start[i]} P_f={r.goal[i]}"


def summarize(result: AnalysisResult, examples: int = 10) -> dict[str, Any]:
    """Summary statistics of a result (the ``summary.json`` numbers).

    Over the valid samples with generic perturbations: ``samples``, ``discontinuous``,
    ``predicted``, ``precision`` and ``recall`` of the detected set against the predicted set
    (None where undefined), ``unmeasured`` (every perturbed pair skipped at some δ, as near
    (v, v)), ``planner_failures`` (NaN paths of a valid pair), and up to
    ``examples`` ``false_positives`` / ``false_negatives`` as text. ``removable_max_ratio``:
    the largest J(δ_2)/δ_2 at cross-center preimages (a perturbed endpoint of that kind, off the
    predicted set). ``U``, ``V``, ``W``: the largest J(δ_2)/δ_2 of the restricted perturbations
    of pairs in that domain. ``*_by_delta`` give the same maxima at every δ: bounded ratios that
    agree across δ mean the jump shrinks linearly.
    """
    deltas = np.asarray(result.deltas)
    finite = np.all(np.isfinite(result.jump), -1)
    generic = result.valid & ~result.restricted
    ok = generic & finite
    det, pred = result.discontinuous & ok, result.predicted & ok
    tp = int(np.sum(det & pred))
    ratio = result.ratio

    def maxima(mask):
        return [_max(ratio[mask, k]) for k in range(len(deltas))]

    cross = ok & ~pred & np.any((result.kind == CROSS_CENTER) & result.perturbed, -1)
    summary: dict[str, Any] = {
        "samples": int(ok.sum()),
        "discontinuous": int(det.sum()),
        "predicted": int(pred.sum()),
        "true_positives": tp,
        "precision": _fraction(tp, int(det.sum())),
        "recall": _fraction(tp, int(pred.sum())),
        "unmeasured": int(np.sum(generic & np.any(result.directions == 0, -1))),
        "planner_failures": int(np.sum(generic & ~finite & np.all(result.directions > 0, -1))),
        "removable_samples": int(cross.sum()),
        "removable_max_ratio": maxima(cross)[-1],
        "removable_max_ratio_by_delta": maxima(cross),
    }
    restricted = result.valid & result.restricted & finite
    for d, name in enumerate("UVW"):
        mask = restricted & (result.domain == d)
        summary[name] = maxima(mask)[-1]
        summary[f"{name}_by_delta"] = maxima(mask)
        summary[f"{name}_samples"] = int(mask.sum())
    summary["false_positives"] = [_pair_text(result, int(i))
                                  for i in np.flatnonzero(det & ~pred)[:examples]]
    summary["false_negatives"] = [_pair_text(result, int(i))
                                  for i in np.flatnonzero(pred & ~det)[:examples]]
    summary["deltas"] = [float(d) for d in deltas]
    return summary


# -- the main job --------------------------------------------------------------------------------

SCALING_PAIRS = {
    "vertex (A at v)": ("A=1:0,B=2:0.3", "A=2:0.6,B=1:0.2"),
    "cross center (α = β)": ("A=1:0.3,B=2:0.3", "A=2:0.6,B=1:0.2"),
    "generic": ("A=1:0.2,B=2:0.7", "A=2:0.4,B=2:0.9"),
    "near (v, v)": ("A=1:0.001,B=2:0.002", "A=2:0.6,B=1:0.2"),
}
"""Representative pairs of the scaling figure, J(δ) over a sweep of δ (circles 1, 2: any n)."""

SCALING_DELTAS = tuple(10.0 ** -k for k in range(1, 7))


def _stack(texts: Sequence[str]) -> Config:
    cfgs = [Config.parse(t) for t in texts]
    return Config.of(np.stack([c.circle for c in cfgs]), np.stack([c.angle for c in cfgs]))


def scaling(pairs: Mapping[str, tuple[str, str]] | None = None,
            deltas: Sequence[float] = SCALING_DELTAS, **kwargs) -> dict[str, Any]:
    """J(δ) of a few named pairs over a sweep of δ (default :data:`SCALING_PAIRS`).

    The sweep is measured two sizes per call of :func:`jump` (the kernel of
    :func:`analyze_pairs` is reused); ``kwargs`` go to :func:`jump`. Returns ``{"deltas": [...],
    "jump": {name: [...]}}``: a jump flat in δ is a discontinuity, slope 1 is continuity.
    """
    pairs = SCALING_PAIRS if pairs is None else pairs
    start = _stack([a for a, _ in pairs.values()])
    goal = _stack([b for _, b in pairs.values()])
    deltas = [float(d) for d in deltas]
    if len(deltas) % 2:
        raise ValueError("the sweep is measured two sizes at a time: pass an even number")
    jumps = np.concatenate([np.asarray(jump(start, goal, (d1, d2), **kwargs))
                            for d1, d2 in zip(deltas[::2], deltas[1::2], strict=True)], -1)
    return {"deltas": deltas,
            "jump": {name: [float(x) for x in row]
                     for name, row in zip(pairs, jumps, strict=True)}}


def _groups(resolution, pairs, targeted, n, node_slice, key):
    """The sample groups of :func:`run_analysis`: name → (start, goal, perturb, restricted)."""
    k_random, k_target = jax.random.split(key)
    groups = {}
    slices = {"slice": (_sampling.GENERIC_GOAL, resolution)}
    if node_slice:
        slices["node_slice"] = (_sampling.NODE_GOAL, max(1, resolution // 2))
    for name, (text, res) in slices.items():
        s, g, _ = _sampling.slice_grid(Config.parse(text), res, n)
        groups[name] = (s, g, "start", False)
    groups["random"] = (*_sampling.random_pairs(pairs, k_random, n), "both", False)
    for t, kind in enumerate(_sampling.TARGETS):
        s, g = _sampling.targeted_pairs(kind, targeted, jax.random.fold_in(k_target, t), n)
        groups[kind] = (s, g, "both", kind in ("U", "V", "W"))
    return groups, slices


def run_analysis(out: str | os.PathLike, resolution: int = 256, pairs: int = 10**6,
                 seed: int = 0, n_circles: int = 3, *, targeted: int = 8192,
                 deltas: Sequence[float] = DELTAS, directions: int = 4,
                 axis_circles: int = AXIS_CIRCLES, num_samples: int = NUM_SAMPLES,
                 paths_fn: PathsFn | None = None,
                 chunk_size: int = CHUNK_SIZE, node_slice: bool = True, maps: bool = True,
                 progress: bool | None = True) -> dict[str, Any]:
    """The analyzer's main job: sample, measure, judge, summarize, draw (``wedgejax analyze``).

    Sample groups (each judged by :func:`analyze_pairs`):

    - ``slice``: P_i over the flat picture of X at ``resolution`` per square side, P_f =
      :data:`~wedgejax._sampling.GENERIC_GOAL`, P_i perturbed; ``node_slice``: the same at half
      the resolution with the node point P_f = :data:`~wedgejax._sampling.NODE_GOAL` (W');
    - ``random``: ``pairs`` uniform pairs over X × X, both endpoints perturbed;
    - ``vertex``, ``cross``, ``steep``: ``targeted`` pairs each (:func:`targeted_pairs`);
    - ``U``, ``V``, ``W``: ``targeted`` pairs each, perturbations restricted to the domain.

    Writes ``summary.json`` (:func:`summarize` of all samples; per-group summaries; δ values,
    direction counts, K, seed, n, timings, pairs/second; the :func:`scaling` sweep) and, with
    ``maps``, the PNG maps of :mod:`wedgejax.render.maps` into ``out``. Returns the summary.
    """
    out = os.fspath(out)
    n = int(n_circles)
    paths_fn = default_paths_fn(num_samples, n) if paths_fn is None else paths_fn
    probe = Config.of([0, 1 % n], [0.25, 0.75])
    k = int(jax.eval_shape(paths_fn, probe, probe).angle.shape[-2])
    key = jax.random.PRNGKey(seed)
    k_samples, k_dirs = jax.random.split(key)
    groups, slices = _groups(resolution, pairs, targeted, n, node_slice, k_samples)
    os.makedirs(out, exist_ok=True)
    results: dict[str, AnalysisResult] = {}
    timings: dict[str, float] = {}
    t_start, cpu_start = time.perf_counter(), time.process_time()
    for g, (name, (s, f, perturb, restricted)) in enumerate(groups.items()):
        t0 = time.perf_counter()
        results[name] = analyze_pairs(s, f, deltas=deltas, directions=directions,
                                      key=jax.random.fold_in(k_dirs, g), paths_fn=paths_fn,
                                      n_circles=n, perturb=perturb, restricted=restricted,
                                      axis_circles=axis_circles, chunk_size=chunk_size,
                                      progress=progress, desc=name)
        timings[name] = time.perf_counter() - t0
    t0 = time.perf_counter()
    sweep = scaling(directions=directions, key=jax.random.fold_in(k_dirs, len(groups)),
                    paths_fn=paths_fn, n_circles=n, axis_circles=axis_circles,
                    chunk_size=chunk_size)
    timings["scaling"] = time.perf_counter() - t0
    seconds = time.perf_counter() - t_start
    total = sum(r.size for r in results.values())
    summary = summarize(AnalysisResult.concatenate(list(results.values())))
    num_dirs = {name: _num_directions(directions, _PERTURB[p], axis_circles)
                for name, (_, _, p, _) in groups.items()}
    summary.update({
        "directions": num_dirs, "random_directions": directions,
        "axis_circles": axis_circles, "num_samples": k,
        "seed": seed, "n_circles": n, "resolution": resolution, "pairs": pairs,
        "targeted": targeted, "kappa": KAPPA, "chunk_size": chunk_size,
        "devices": len(jax.devices()), "backend": jax.default_backend(),
        "dtype": str(results["random"].start.angle.dtype),
        "slice_goals": {name: text for name, (text, _) in slices.items()},
        "total_pairs": total,
        "pairs_per_second": total / seconds,
        "random_pairs_per_second": pairs / timings["random"],
        "random_directions_per_second": pairs * len(deltas) * num_dirs["random"]
        / timings["random"],
        "groups": {name: {key: v for key, v in summarize(r, examples=3).items()
                          if key != "deltas"} for name, r in results.items()},
        "scaling": sweep,
    })
    if maps:
        t0 = time.perf_counter()
        render = importlib.import_module("wedgejax.render.maps")
        files = render.save_maps(out, {name: (results[name], res, text)
                                       for name, (text, res) in slices.items()},
                                 summary, n_circles=n)
        timings["maps"] = time.perf_counter() - t0
        summary["maps"] = [os.path.basename(f) for f in files]
    timings["total"] = time.perf_counter() - t_start
    timings["cpu_total"] = time.process_time() - cpu_start
    summary["timings"] = {name: round(v, 3) for name, v in timings.items()}
    with open(os.path.join(out, "summary.json"), "w") as fh:
        json.dump(summary, fh, indent=2)
    return summary
