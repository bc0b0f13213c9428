"""Steady-state time of ``wedgejax.plan_paths`` on one large batch (default 10⁶ pairs × 129
samples, two robots on three circles), for comparing two versions of the library.

    python experiments/plan_paths_time.py --out out/timing [--pairs 1000000] [--samples 129]

Draws the pairs with NumPy (the same pairs for any version), compiles once, then prints the
median and the minimum of ``--repeats`` timed calls and appends them, with the version, to
``plan_paths_time.jsonl`` in the output folder. Run it under ``farm-bench --vs`` with two
checkouts on ``PYTHONPATH`` to alternate the versions.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import time

import jax
import numpy as np

import wedgejax as wj


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True, help="folder for plan_paths_time.jsonl")
    parser.add_argument("--pairs", type=int, default=1_000_000)
    parser.add_argument("--samples", type=int, default=129)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    rng = np.random.default_rng(0)

    def configs() -> wj.Config:
        circle = rng.integers(0, 3, (args.pairs, 2)).astype(np.int32)
        angle = rng.random((args.pairs, 2), dtype=np.float32)
        angle[:, 1] = np.where((circle[:, 0] == circle[:, 1]) & (angle[:, 0] == angle[:, 1]),
                               (angle[:, 1] + 0.5) % 1.0, angle[:, 1])
        return wj.Config(circle, angle)

    start, goal = jax.device_put(configs()), jax.device_put(configs())
    jax.block_until_ready(wj.plan_paths(start, goal, args.samples, check=False))
    times = []
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        jax.block_until_ready(wj.plan_paths(start, goal, args.samples, check=False))
        times.append(time.perf_counter() - t0)
    where = os.path.dirname(wj.__file__)
    commit = subprocess.run(["git", "-C", where, "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    row = {"version": commit, "path": where, "pairs": args.pairs, "samples": args.samples,
           "median_s": float(np.median(times)), "min_s": min(times),
           "pairs_per_s": args.pairs / float(np.median(times))}
    print(json.dumps(row))
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "plan_paths_time.jsonl"), "a") as fh:
        fh.write(json.dumps(row) + "\n")


if __name__ == "__main__":
    main()
