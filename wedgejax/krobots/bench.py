"""A quick benchmark of the k-robot planner: ``python -m wedgejax.krobots.bench``.

Plans ``--pairs`` random valid pairs of k robots on n circles, sampled at ``--samples``
points, and prints the compile time of the first call and the best steady throughput.
"""

from __future__ import annotations

import argparse
import time

import jax
import numpy as np

from .._space import Config
from ..planners import GraphPlanner
from ..planners._api import _paths_jit
from ..tracks import Wedge


def random_pairs(n_circles: int, n_robots: int, size: int, seed: int = 0):
    """``size`` random pairs (uniform circles and angles; collisions have probability 0)."""
    rng = np.random.default_rng(seed)

    def one():
        circle = rng.integers(0, n_circles, (size, n_robots)).astype(np.int32)
        return Config(circle, rng.random((size, n_robots), dtype=np.float32))

    return one(), one()


def bench(n_circles: int = 3, n_robots: int = 3, pairs: int = 100_000, samples: int = 129,
          repeats: int = 3) -> dict:
    """Compile time (s) and pairs per second of the jitted planner + sampler.

    Args:
        n_circles, n_robots: n and k.
        pairs: batch size.
        samples: samples per path.
        repeats: steady calls; the best is reported.

    Returns:
        ``{"compile_s": …, "pairs_per_s": …}``.
    """
    start, goal = random_pairs(n_circles, n_robots, pairs)
    start, goal = jax.device_put((start, goal))
    kwargs = {"num_samples": samples, "planner": GraphPlanner(Wedge(n_circles), n_robots)}
    t0 = time.perf_counter()
    compiled = _paths_jit.lower(start, goal, **kwargs).compile()
    compile_s = time.perf_counter() - t0
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        jax.block_until_ready(compiled(start, goal))
        best = min(best, time.perf_counter() - t0)
    return {"compile_s": compile_s, "pairs_per_s": pairs / best}


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--circles", type=int, default=3)
    parser.add_argument("--robots", type=int, default=3)
    parser.add_argument("--pairs", type=int, default=100_000)
    parser.add_argument("--samples", type=int, default=129)
    args = parser.parse_args(argv)
    result = bench(args.circles, args.robots, args.pairs, args.samples)
    print(f"n = {args.circles}, k = {args.robots}, {args.pairs} pairs x {args.samples} "
          f"samples: compile {result['compile_s']:.2f} s, {result['pairs_per_s']:,.0f} pairs/s")


if __name__ == "__main__":
    main()
