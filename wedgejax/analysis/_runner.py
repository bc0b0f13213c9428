"""The chunked runner: fixed-size chunks of pairs through the kernel, sharded over local devices.

Chunk i holds the pairs ``i·chunk_size … (i + 1)·chunk_size − 1`` (the last one shorter), padded
to a multiple of the local device count with copies of its last pair. Every random direction is
drawn from ``fold_in(key, index)`` of its pair's index, so a pair's results depend neither on the
chunk size nor on the device or process count.

Every chunk is planned at δ_2 alone first, and the larger sizes in a second pass over the pairs
compacted into chunks of their own (for all pairs, or only those the verdict needs): the same
compiled kernel (its sizes are a traced argument) serves both passes of every run, and a pair's
J(δ) does not depend on the sizes planned with it.

**Adaptive measurement** (``options.adaptive``). The verdict of :func:`~wedgejax.analysis.judge`
is a conjunction whose first term, J(δ_2) ≥ κ·δ_2, involves the smallest size alone. So each
chunk is planned at δ_2 first, and the larger sizes are planned only for the pairs with
J(δ_2) ≥ κ·δ_2 / 2 (or NaN). Every other pair has J(δ_2) < κ·δ_2 / 2 < κ·δ_2 — a margin of a
factor 2 against rounding in the comparison — so the first term is false and the pair is
continuous whatever J(δ_1) is: its verdict is the one of a full measurement. The skipped jumps
are NaN in ``jump`` and False in ``measured``; J(δ_2), the validity, the predicted set, the
domains and the counts of directions are measured for every pair. The pairs measured at δ_1
are planned again, compacted into chunks of their own, each with its own index: its J(δ_1) is
the full measurement's, bit for bit (the rows of a pair do not depend on its neighbours).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Iterable

import jax
import jax.numpy as jnp
import numpy as np
from jax.sharding import Mesh, NamedSharding, PartitionSpec

from .._space import Config
from .._types import Array
from ._directions import Directions, twins
from ._kernel import Layout, chunk, judge
from ._options import AnalysisOptions
from ._result import AnalysisResult

__all__ = ["run_chunks", "num_chunks"]

PairsFn = Callable[[int, int], tuple[Config, Config]]
"""``pairs(lo, hi)``: the pairs of indices lo … hi − 1 as host Configs ``(hi − lo, k)``."""


@functools.cache
def _mesh(devices: tuple) -> Mesh:
    return Mesh(np.asarray(devices, dtype=object), ("batch",))


RESERVE_PAIRS = 16
"""Pairs per row of the first twin reserve. A twin move lands elsewhere than its twin only
where a robot is within δ of v (a few rows in a chunk of random pairs); the stages of pairs
at v overflow it on their first chunk and keep the room for every twin from then on."""


def num_chunks(num: int, chunk_size: int) -> int:
    """The number of chunks of ``num`` pairs (one, padded, when there are none)."""
    return max(1, math.ceil(num / chunk_size))


class _Kernel:
    """The kernel on this process's devices, with the twin reserve it adapts chunk to chunk.

    The reserve is a row for every :data:`RESERVE_PAIRS` pairs, or room for every twin move: a
    chunk that needs more than its reserve is planned again with room for every twin, and the
    next chunks are dispatched with the reserve the last one needed (two compiled shapes at
    most per number of planned sizes).
    """

    def __init__(self, options: AnalysisOptions, key, explicit: Directions | None, paths_fn):
        devices = tuple(jax.local_devices())
        mesh = _mesh(devices)
        self.batch = NamedSharding(mesh, PartitionSpec("batch"))
        replicated = NamedSharding(mesh, PartitionSpec())
        self.groups, self.options, self.paths_fn = len(devices), options, paths_fn
        self.opts = options.for_kernel()
        self.key = jax.device_put(key, replicated)
        self.deltas = jax.device_put(jnp.asarray(options.deltas), replicated)
        self.explicit = None if explicit is None else jax.device_put(explicit, replicated)
        self.twins = int(np.sum(twins(self.opts, explicit) >= 0))
        self.reserve: dict[tuple[int, ...], int] = {}

    def padded(self, size: int) -> int:
        return max(1, math.ceil(size / self.groups)) * self.groups

    def _fitting(self, width: int, needed: int, planned: tuple[int, ...]) -> int:
        per_group = width // self.groups
        small = max(1, per_group // RESERVE_PAIRS) * min(1, self.twins)
        return small if needed <= small else per_group * len(planned) * self.twins

    def dispatch(self, start: Config, goal: Config, index: np.ndarray, width: int,
                 planned: tuple[int, ...]):
        """Start the kernel on up to ``width`` pairs (host arrays), padded to ``width``."""
        n = start.shape[0]
        take = np.minimum(np.arange(width), max(n - 1, 0))
        arrays = [x[take] if n else np.zeros((width, x.shape[-1]), x.dtype)
                  for x in (start.circle, goal.circle, start.angle, goal.angle)]
        index = np.asarray(index, np.uint32)[take] if n else np.zeros(width, np.uint32)
        cs, cg, as_, ag = (jax.device_put(x, self.batch) for x in arrays)
        args = (Config(cs, as_), Config(cg, ag), jax.device_put(index, self.batch))
        reserve = self.reserve.get(planned, self._fitting(width, 0, planned))
        return args, self._run(args, reserve, planned), n, reserve, planned

    def _run(self, args: tuple[Config, Config, Array], reserve: int, planned: tuple[int, ...]):
        layout = Layout(self.groups, reserve, planned)
        return chunk(*args, self.key, self.deltas, self.explicit, self.opts, layout,
                     self.paths_fn)

    def collect(self, handle) -> dict[str, np.ndarray]:
        """Wait for a dispatched chunk; plan it again if its reserve was too small."""
        args, (out, needed), n, reserve, planned = handle
        width = args[2].shape[0]
        needed = int(np.max(np.asarray(needed)))
        if needed > reserve:
            out, _ = self._run(args, self._fitting(width, needed, planned), planned)
        self.reserve[planned] = self._fitting(width, needed, planned)
        return {k: np.asarray(v)[:n].copy() for k, v in out.items()}


def _larger_sizes(kernel: _Kernel, start: Config, goal: Config, index: np.ndarray,
                  out: dict[str, np.ndarray], width: int, adaptive: bool) -> None:
    """Plan the sizes above δ_2, compacted into chunks of ``width``, for the pairs that need
    them (adaptive mode, module docstring) or for all; fill ``out`` in place."""
    options = kernel.options
    j2 = out["jump"][:, -1]
    need = out["valid"] & ~(j2 < 0.5 * options.kappa * options.deltas[-1]) if adaptive \
        else np.ones(j2.shape, bool)
    out["measured"] = np.zeros(out["jump"].shape, bool)
    out["measured"][:, -1] = True
    out["measured"][need, :-1] = True
    picked = np.flatnonzero(need)
    planned = tuple(range(len(options.deltas) - 1))
    pending = None
    for lo in [*range(0, picked.size, width), None]:
        part = None if lo is None else picked[lo:lo + width]
        handle = None if part is None else kernel.dispatch(start[part], goal[part],
                                                           index[part], width, planned)
        if pending is not None:
            out["jump"][pending[0], :-1] = kernel.collect(pending[1])["jump"][:, :-1]
        pending = None if part is None else (part, handle)


def _join(configs: list[Config]) -> Config:
    return Config(np.concatenate([c.circle for c in configs]),
                  np.concatenate([c.angle for c in configs]))


def _result(kernel: _Kernel, start: Config, goal: Config, out: dict[str, np.ndarray]
            ) -> AnalysisResult:
    options = kernel.options
    if "measured" not in out:
        out["measured"] = np.ones(out["jump"].shape, bool)
    if len(options.deltas) >= 2:
        n = out["valid"].shape[0]
        size = 1 << max(0, n - 1).bit_length()          # padded to a power of two: a few
        jumps = np.zeros((size, out["jump"].shape[1]), out["jump"].dtype)   # compiled shapes
        jumps[:n] = out["jump"]
        valid = np.zeros(size, bool)
        valid[:n] = out["valid"]
        out["discontinuous"] = np.asarray(judge(jumps, valid, jnp.asarray(options.deltas),
                                                options.kappa))[:n]
    else:
        out["discontinuous"] = np.zeros(out["valid"].shape, bool)
    n = out["valid"].shape[0]
    return AnalysisResult(
        start=start, goal=goal,
        perturbed=np.broadcast_to(np.asarray(options.mask), (n, 2)).copy(),
        restricted=np.full(n, options.restricted), deltas=options.deltas, **out)


def run_chunks(pairs: PairsFn, num: int, options: AnalysisOptions, key, paths_fn, *,
               explicit: Directions | None = None, index_offset: int = 0,
               todo: Iterable[int] | None = None, update: Callable[[int], None] | None = None
               ) -> AnalysisResult:
    """Measure chunks of pairs (each dispatched before the previous one is collected).

    Args:
        pairs: ``pairs(lo, hi)`` gives the pairs ``lo … hi − 1`` (host Configs).
        num: the number of pairs.
        options: the analysis options.
        key: the PRNG key of the directions; pair k uses ``fold_in(key, index_offset + k)``.
        paths_fn: the planner.
        explicit: explicit directions ``(D, 2, k)`` for every pair, if any.
        index_offset: the index of pair 0.
        todo: the chunks to run (default all), in increasing order.
        update: called with the number of pairs of each chunk measured at δ_2.

    Returns:
        The :class:`AnalysisResult` of the pairs of the chunks ``todo``, in order.
    """
    kernel = _Kernel(options, key, explicit, paths_fn)
    size, nd = options.chunk_size, len(options.deltas)
    first = (nd - 1,)                  # δ_2 first; the larger sizes in a second pass
    width = kernel.padded(size)
    todo = range(num_chunks(num, size)) if todo is None else todo
    parts: list[tuple[Config, Config, np.ndarray, dict[str, np.ndarray]]] = []
    pending = None
    for i in [*todo, None]:
        if i is not None:
            lo, hi = i * size, min(num, (i + 1) * size)
            start, goal = pairs(lo, hi)
            index = np.arange(lo, hi, dtype=np.int64) + index_offset
            handle = kernel.dispatch(start, goal, index, width, first)
        if pending is not None:
            parts.append((*pending[:3], kernel.collect(pending[3])))
            if update is not None:
                update(pending[0].shape[0])
        pending = None if i is None else (start, goal, index, handle)
    start, goal = _join([p[0] for p in parts]), _join([p[1] for p in parts])
    index = np.concatenate([p[2] for p in parts])
    out = {k: np.concatenate([p[3][k] for p in parts]) for k in parts[0][3]}
    if nd >= 2:
        _larger_sizes(kernel, start, goal, index, out, width, options.adaptive)
    return _result(kernel, start, goal, out)
