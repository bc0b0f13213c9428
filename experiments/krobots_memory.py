"""Memory of streaming 10⁶ three-robot pairs through ``plan_paths_chunked``: resident memory
before and at the peak, against the size all the paths would take. Prints one line."""

import time

import numpy as np

import wedgejax as wj
from wedgejax.analysis import random_pairs


def rss_mib() -> float:
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * 4096 / 2**20


def main(pairs: int = 1_000_000, num_samples: int = 129) -> None:
    s, g = random_pairs(pairs, 0, 3, n_robots=3)
    start = wj.Config(np.asarray(s.circle), np.asarray(s.angle))
    goal = wj.Config(np.asarray(g.circle), np.asarray(g.angle))
    next(wj.plan_paths_chunked(start, goal, num_samples, check=False))          # compile
    before, peak, done, t0 = rss_mib(), 0.0, 0, time.perf_counter()
    for chunk in wj.plan_paths_chunked(start, goal, num_samples, check=False):
        done += chunk.angle.shape[0]
        peak = max(peak, rss_mib())
    seconds = time.perf_counter() - t0
    inputs = sum(x.nbytes for x in (start.circle, start.angle, goal.circle, goal.angle))
    print(f"3 robots, n = 3, {done:,} pairs x {num_samples} samples streamed: RSS {before:.0f} "
          f"-> peak {peak:.0f} MiB (inputs {inputs / 2**20:.0f} MiB; all paths would be "
          f"{done * num_samples * 3 * 8 / 2**20:,.0f} MiB), {done / seconds:,.0f} pairs/s")


if __name__ == "__main__":
    main()
