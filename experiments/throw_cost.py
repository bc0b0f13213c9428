"""What ``throw=True`` costs: ``plan`` and ``plan_paths`` under ``jax.vmap`` inside ``jax.jit``,
with and without ``throw``, on valid random pairs (two and three robots).

    python experiments/throw_cost.py --out out/throw            # 2,000 and 10⁶ pairs
    python experiments/throw_cost.py --out out/throw --sizes 2000

Prints one line per case (median of ``--repeats`` timed calls after a warm-up) and writes them
to ``throw_cost.json`` in the output folder.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import jax
import numpy as np

import wedgejax as wj
from wedgejax.analysis import random_pairs


def _time(fn, *args, repeats: int) -> float:
    jax.block_until_ready(fn(*args))                          # compile and warm up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        jax.block_until_ready(fn(*args))
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True, help="folder for throw_cost.json")
    parser.add_argument("--sizes", default="2000,1000000", help="pairs, comma-separated")
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for robots in (2, 3):
        for size in (int(s) for s in args.sizes.split(",")):
            start, goal = random_pairs(size, 0, n_robots=robots)
            for name, call in (("plan", lambda s, g, t: wj.plan(s, g, throw=t).length),
                               ("plan_paths", lambda s, g, t: wj.plan_paths(
                                   s, g, num_samples=33, throw=t).angle)):
                times = {}
                for throw in (False, True):
                    fn = jax.jit(jax.vmap(lambda s, g, c=call, t=throw: c(s, g, t)))
                    times[throw] = _time(fn, start, goal, repeats=args.repeats)
                row = dict(robots=robots, pairs=size, call=name, seconds_throw_false=times[False],
                           seconds_throw_true=times[True], ratio=times[True] / times[False])
                rows.append(row)
                print(f"k={robots} {name:10s} {size:>9,} pairs: throw=False "
                      f"{1e3 * times[False]:9.2f} ms, throw=True {1e3 * times[True]:9.2f} ms, "
                      f"ratio {row['ratio']:.2f}", flush=True)
    meta = dict(jax=jax.__version__, wedgejax=wj.__version__, device=str(jax.devices()[0]),
                cpus=os.cpu_count(), date=time.strftime("%Y-%m-%d %H:%M:%S"))
    with open(os.path.join(args.out, "throw_cost.json"), "w") as fh:
        json.dump(dict(meta=meta, rows=rows), fh, indent=1)


if __name__ == "__main__":
    main()
