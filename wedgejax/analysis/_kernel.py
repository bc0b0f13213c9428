"""The chunk kernel: three jitted stages per chunk of pairs, and the verdict.

Stage 1 (:func:`perturb`) builds the pairs to plan, stage 2 is the planner, stage 3
(:func:`compare`) the jumps. With the exact measure stage 2 gives the planner's segment tables
(batch axis last) and a stage 2b (:func:`~wedgejax.analysis._exact.align`) cuts each row's path
and its base path into their common intervals; with the sampled measure stage 2 is
``paths_fn``, the paths at K samples. Stage outputs are materialized between stages: fused
into their consumers on XLA:CPU they were several times slower to compute.

Repeated pairs are not planned twice. An axis move onto a second circle lands exactly where its
twin on the first circle does (:func:`~wedgejax.analysis.twins`) unless the robot leaves or
crosses v, so each pair plans its base and every direction without a twin in fixed rows, and
only the twin moves that land elsewhere (and count) go, packed, into a reserve (per device
group, so packing needs no communication). With the default directions a generic pair plans 25
paths instead of 41. A chunk that needs more reserve is planned again with room for every twin.
Skipping an exact repeat leaves J unchanged bit for bit: J is a maximum over directions.

Only the sizes δ listed in :attr:`Layout.planned` are planned; the jumps of the others are NaN.
A pair's rows do not depend on which other pairs or sizes share its chunk, so J(δ) of a pair is
the same bit for bit whatever the chunking, the device count or the sizes planned with it.
"""

from __future__ import annotations

import functools
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from .._jit import jit
from .._space import Config, config_distance, lead
from .._status import Status
from .._types import Array, Bool, Float, Int
from ._directions import Directions, make_directions, twins
from ._exact import Aligned, Columns, align, aligned_distance, take_columns
from ._model import domain_of, endpoint_kind, jump_distance_of, status_of, tie
from ._moves import move, restrict
from ._options import CROSS_CENTER, AnalysisOptions

__all__ = ["Layout", "Rows", "perturb", "compare", "judge", "chunk"]


class Layout(NamedTuple):
    """How a chunk is laid out (static): ``groups`` device groups of consecutive pairs,
    ``reserve`` rows per group for the twin moves, the indices of the sizes δ ``planned``."""

    groups: int
    reserve: int
    planned: tuple[int, ...]


class Rows(NamedTuple):
    """Stage 1's output: flat Configs ``starts``, ``goals`` ``(G·rows, k)`` to plan; per group
    ``target`` ``(G, rows)``, the entry ``pair·nd + j`` of J(δ_j) a row's path counts for (−1: a
    base, padding, or a direction that does not count); ``base`` ``(G, rows)`` the row of that
    pair's base path; ``needed`` ``(G,)`` the reserve rows the group needs (more than the
    reserve: plan the chunk again with more); ``ok`` ``(C, nd, D)`` the directions that
    count."""

    starts: Config
    goals: Config
    target: Int[Array, "G rows"]
    base: Int[Array, "G rows"]
    needed: Int[Array, " G"]
    ok: Bool[Array, "C nd D"]


def _restricted_steps(start: Config, goal: Config, step, n: int, planner):
    """The restricted steps (:func:`~wedgejax.analysis._moves.restrict`), the endpoint kinds
    and the ties the moves keep."""
    k = start.angle.shape[-1]
    kinds = jnp.stack([endpoint_kind(start, planner), endpoint_kind(goal, planner)], -1)
    at_v = jnp.stack([start.angle == 0, goal.angle == 0], 1)
    ties = [tie(cfg, n) for cfg in (start, goal)]
    robots = jnp.arange(k, dtype=jnp.int32)
    derived = jnp.stack([robots[None, :] == t.follower[:, None] for t in ties], 1) \
        & (kinds[..., None] == CROSS_CENTER)
    held = jnp.stack([t.held for t in ties], 1)
    return restrict(step, kinds, at_v, derived, held), kinds, ties


def pair_directions(index, key, *, num_random: int, n_circles: int, mask: tuple[bool, bool],
                    axis_circles: int, n_robots: int, dtype) -> Directions:
    """The directions ``(C, D, 2, k)`` of the pairs of a chunk: those of
    :func:`~wedgejax.analysis._directions.make_directions` drawn from ``fold_in(key, index)``."""
    keys = jax.vmap(jax.random.fold_in, (None, 0))(key, index)
    return jax.vmap(functools.partial(make_directions, num_random=num_random,
                                      n_circles=n_circles, perturb=mask, dtype=dtype,
                                      axis_circles=axis_circles, n_robots=n_robots))(keys)


def _direction_options(opts: AnalysisOptions, dtype) -> dict:
    """The static arguments of :func:`pair_directions`: what the draw depends on."""
    return dict(num_random=opts.directions, n_circles=opts.n_circles, mask=opts.mask,
                axis_circles=opts.axis_circles, n_robots=opts.n_robots, dtype=np.dtype(dtype))


def _moves(start: Config, goal: Config, index, key, deltas, explicit, opts: AnalysisOptions,
           dirs: Directions | None = None):
    """Every moved copy ``(C, nd, D)`` of both endpoints, and which count.

    Free moves do not depend on the planner; restricted ones ask it for node points and
    domains. ``dirs``: the pairs' directions, if drawn already (:func:`pair_directions`)."""
    planner = opts.resolved_planner
    dtype, c, n = start.angle.dtype, start.shape[0], opts.n_circles
    if explicit is None:
        dirs = pair_directions(index, key, **_direction_options(opts, dtype)) if dirs is None \
            else dirs
    else:
        dirs = jax.tree_util.tree_map(lambda x: jnp.broadcast_to(x, (c, *x.shape[-3:])),
                                      explicit)
    step, kinds, ties = _restricted_steps(start, goal, dirs.step, n, planner) \
        if opts.restricted else (dirs.step, None, None)
    step = step.astype(dtype) * lead(jnp.asarray(opts.mask, dtype)[:, None], step.ndim)
    q = float(jnp.finfo(dtype).eps)

    def moved(cfg: Config, e: int):
        base = Config(cfg.circle[:, None, None, :], cfg.angle[:, None, None, :])
        t = None if ties is None else tuple(x[:, None, None] for x in ties[e][:4])
        kind = None if kinds is None else kinds[:, None, None, e]
        return move(base, step[:, None, :, e, :], dirs.circle[:, None, :, e, :],
                    deltas[None, :, None], kind, opts.restricted, q, t)

    (ps, leave_s, block_s), (pg, leave_g, block_g) = moved(start, 0), moved(goal, 1)
    ok = (status_of(ps, n) == Status.OK) & (status_of(pg, n) == Status.OK) & ~block_s \
        & ~block_g
    if opts.restricted:
        ok &= ~jnp.any(leave_s | leave_g, axis=-1)
        ok &= domain_of(ps, pg, planner) == domain_of(start, goal, planner)[:, None, None]
    return ps, pg, ok


def _pack(fixed_s: Config, fixed_g: Config, twin_s: Config, twin_g: Config, fixed_target,
          twin_target, *, width: int, reserve: int):
    """One group: its fixed rows, then its planned twin rows packed into the reserve."""
    per_group, k = fixed_target.shape[0], fixed_s.angle.shape[-1]
    flat_target = twin_target.reshape(-1)
    kept = flat_target >= 0
    place = jnp.where(kept, jnp.cumsum(kept) - 1, reserve)            # reserve: dropped
    source = jnp.full((reserve,), -1, jnp.int32).at[place].set(
        jnp.arange(flat_target.size, dtype=jnp.int32), mode="drop")
    take = jnp.maximum(source, 0)                                     # padding: row 0

    def rows(fixed: Config, twin: Config) -> Config:
        return Config(*(jnp.concatenate([f.reshape(-1, k), t.reshape(-1, k)[take]])
                        for f, t in ((fixed.circle, twin.circle), (fixed.angle, twin.angle))))

    target = jnp.concatenate([fixed_target.reshape(-1),
                              jnp.where(source >= 0, flat_target[take], -1)])
    base = jnp.concatenate([jnp.repeat(jnp.arange(per_group, dtype=jnp.int32) * width, width),
                            take // twin_target.shape[-1] * width])
    return rows(fixed_s, twin_s), rows(fixed_g, twin_g), target, base, \
        jnp.sum(kept).astype(jnp.int32)


def perturb(start: Config, goal: Config, index, key, deltas, explicit: Directions | None,
            opts: AnalysisOptions, layout: Layout, planned: Int[Array, " np"] | None = None,
            dirs: Directions | None = None) -> Rows:
    """Stage 1: the pairs to plan — each base pair, then its moved copies at the planned δ.

    The C pairs of the chunk form ``layout.groups`` consecutive groups (one per device). A
    group's rows are its pairs' fixed rows (the base, then the directions without a twin at
    each planned δ), then ``layout.reserve`` rows holding, in order, its twin moves that are
    planned (padded with copies of its first twin move, which count for nothing).

    ``planned``, if given, are the indices of the sizes planned as a traced array (of
    ``len(layout.planned)`` entries, which it replaces): one compilation serves every choice
    of sizes of the same count. ``dirs``, if given, are the pairs' random directions drawn
    already (:func:`pair_directions`, a kernel of its own that every variant of this stage
    shares).
    """
    c, nd, k = start.shape[0], deltas.shape[0], start.angle.shape[-1]
    ps, pg, ok = _moves(start, goal, index, key, deltas.astype(start.angle.dtype),
                        explicit, opts, dirs)
    tw = twins(opts, explicit)
    fixed, twin_moves = np.flatnonzero(tw < 0), np.flatnonzero(tw >= 0)
    twin = tw[twin_moves]
    sel = np.asarray(layout.planned) if planned is None else planned
    ps, pg, okp = (jax.tree_util.tree_map(lambda x: x[:, sel], y) for y in (ps, pg, ok))

    def same(x):                                                      # (C, np, D, k) → (…, T)
        return jnp.all(x[:, :, twin_moves] == x[:, :, twin], -1)

    planned = okp[:, :, twin_moves] & ~(okp[:, :, twin] & same(ps.circle) & same(ps.angle)
                                        & same(pg.circle) & same(pg.angle))
    width = 1 + len(layout.planned) * len(fixed)                      # fixed rows of a pair
    per_group = c // layout.groups
    pair = jnp.arange(c, dtype=jnp.int32) % per_group                 # index in its group
    entry = pair[:, None, None] * nd + jnp.asarray(sel, jnp.int32)[None, :, None]  # (C, np, 1)
    fixed_target = jnp.concatenate([jnp.full((c, 1), -1, jnp.int32),
                                    jnp.where(okp[:, :, fixed], entry, -1).reshape(c, -1)], 1)
    twin_target = jnp.where(planned, entry, -1).reshape(c, -1)        # (C, np·T)

    def fixed_rows(base: Config, moved: Config) -> Config:           # (C, width, k)
        return Config(*(jnp.concatenate([b[:, None], m[:, :, fixed].reshape(c, -1, k)], 1)
                        for b, m in ((base.circle, moved.circle), (base.angle, moved.angle))))

    def twin_rows(moved: Config) -> Config:                          # (C, np·T, k)
        return Config(moved.circle[:, :, twin_moves].reshape(c, -1, k),
                      moved.angle[:, :, twin_moves].reshape(c, -1, k))

    def group(x):
        return x.reshape(layout.groups, per_group, *x.shape[1:])

    s_rows, g_rows, target, base, needed = jax.vmap(functools.partial(
        _pack, width=width, reserve=layout.reserve))(*jax.tree_util.tree_map(group, (
            fixed_rows(start, ps), fixed_rows(goal, pg), twin_rows(ps), twin_rows(pg),
            fixed_target, twin_target)))
    flat: tuple[Config, Config] = jax.tree_util.tree_map(lambda x: x.reshape(-1, k),
                                                         (s_rows, g_rows))
    return Rows(*flat, target, base, needed, ok)


def compare(start: Config, goal: Config, paths: Config | Aligned, rows: Rows, deltas,
            opts: AnalysisOptions) -> dict[str, Array]:
    """Stage 3: J at each δ (NaN where not planned), validity, the predicted set, the domain,
    the endpoint kinds and the directions counted, for a chunk ``(C,)``.

    ``paths`` are stage 2's rows: segment tables cut into the common intervals of each row's
    path and its base path (the exact measure, J the sup over t of their distance,
    :func:`~wedgejax.analysis._exact.aligned_distance`) or paths sampled at K points
    ``(rows, K, k)`` (the sampled measure, J the largest distance over the samples).

    The predicted set is the planner's declared jump set J at the detector's resolution: a
    valid pair whose perturbed endpoint is within δ_2 of J (``planner.jump_distance`` ≤ δ_2;
    an axis move carries a robot that close to v across it). For both default planners on
    n ≥ 2 circles J is "a robot at v": a perturbed endpoint with a robot within δ_2 of v."""
    planner = opts.resolved_planner
    n, c, nd = opts.n_circles, start.shape[0], rows.ok.shape[1]
    groups, width = rows.target.shape
    size = c // groups * nd
    def scatter(dist, target):
        return jnp.full((size,), -jnp.inf, dist.dtype).at[
            jnp.where(target >= 0, target, size)].max(dist, mode="drop")

    if isinstance(paths, Aligned):                            # exact: the sup over t
        dist = aligned_distance(paths)
        jumps = jax.vmap(scatter)(dist.reshape(groups, width), rows.target).reshape(c, nd)
    else:                                                     # at the K samples
        paths = jax.tree_util.tree_map(lambda x: x.reshape(groups, width, *x.shape[1:]),
                                       paths)

        def group_jumps(paths: Config, target, base):
            base_path = Config(paths.circle[base], paths.angle[base])
            return scatter(jnp.max(config_distance(base_path, paths), axis=-1), target)

        jumps = jax.vmap(group_jumps)(paths, rows.target, rows.base).reshape(c, nd)
    jumps = jnp.where(jnp.isneginf(jumps), jnp.nan, jumps)              # NaN propagates
    valid = (status_of(start, n) == Status.OK) & (status_of(goal, n) == Status.OK)
    d2 = deltas.astype(start.angle.dtype)[-1]
    near = jump_distance_of(start, goal, planner) <= d2                 # (C, 2)
    predicted = jnp.any(near & jnp.asarray(opts.mask)[None, :], -1)
    return dict(jump=jumps, predicted=predicted & valid,
                domain=domain_of(start, goal, planner), valid=valid,
                kind=jnp.stack([endpoint_kind(start, planner), endpoint_kind(goal, planner)], -1),
                directions=jnp.sum(rows.ok, -1).astype(jnp.int32))


@functools.partial(jax.jit, static_argnames="kappa")
def judge(jumps: Float[Array, "C nd"], valid: Bool[Array, " C"], deltas, kappa: float
          ) -> Bool[Array, " C"]:
    """The verdict: discontinuous where J(δ_2) ≥ κ·δ_2 and J(δ_2) ≥ √(δ_2/δ_1)·J(δ_1).

    Args:
        jumps: J at each δ ``(C, nd)``, nd ≥ 2.
        valid: the valid pairs ``(C,)``.
        deltas: the sizes δ ``(nd,)``.
        kappa: the threshold κ.

    Returns:
        bool ``(C,)``: False where J(δ_2) < κ·δ_2, whatever J(δ_1) is (NaN included).
    """
    deltas = deltas.astype(jumps.dtype)
    j1, j2 = jumps[:, -2], jumps[:, -1]
    d1, d2 = deltas[-2], deltas[-1]
    return (j2 >= kappa * d2) & (j2 >= jnp.sqrt(d2 / d1) * j1) & valid


def _align(paths: Columns, base: Int[Array, "G rows"]) -> Aligned:
    """Each row's path and its base path cut into their common intervals (the exact
    measure's stage 2b, a kernel of its own: :func:`~wedgejax.analysis._exact.align`)."""
    groups, width = base.shape
    rows_of = jnp.arange(groups, dtype=jnp.int32)[:, None] * width + base
    return align(take_columns(paths, rows_of.reshape(-1)), paths)


_align_jit = jit(_align)

# The perturbation stage ran slower with the XLA:CPU options of ``_jit`` (plain jit).
_perturb_jit = jax.jit(perturb, static_argnames=("opts", "layout"))
# Drawing the directions compiles slowly (the PRNG's rounds): one kernel for every variant of
# the perturbation stage (reserve sizes, restricted moves) of the same draw.
_directions_jit = jax.jit(pair_directions, static_argnames=(
    "num_random", "n_circles", "mask", "axis_circles", "n_robots", "dtype"))
_compare_jit = jit(compare, static_argnames=("opts",))


def _perturb_options(opts: AnalysisOptions) -> AnalysisOptions:
    """The options stage 1 depends on: free moves do not ask the planner, so planners of one
    track and number of robots share its compilation."""
    return opts if opts.restricted else opts.replace(planner=None)


@functools.cache
def _jitted(paths_fn):
    return jit(paths_fn)


def chunk(start: Config, goal: Config, index, key, deltas, explicit, opts: AnalysisOptions,
          layout: Layout, paths_fn) -> tuple[dict[str, Array], Array]:
    """The three stages on a chunk ``(C,)`` (the random directions drawn first, in a kernel of
    their own): per-pair measurements (:func:`compare`), and the reserve rows each group needed
    (above ``layout.reserve``: plan the chunk again with more).
    """
    sizes = layout._replace(planned=tuple(range(len(layout.planned))))  # static: the count
    dirs = None if explicit is not None else _directions_jit(
        index, key, **_direction_options(opts, start.angle.dtype))
    rows = _perturb_jit(start, goal, index, key, deltas, explicit, opts=_perturb_options(opts),
                        layout=sizes, planned=jnp.asarray(layout.planned, jnp.int32),
                        dirs=dirs)
    paths = _jitted(paths_fn)(rows.starts, rows.goals)
    if isinstance(paths, Columns):            # exact: cut each row and its base together
        paths = _align_jit(paths, rows.base)
    return _compare_jit(start, goal, paths, rows, deltas, opts=opts), rows.needed
