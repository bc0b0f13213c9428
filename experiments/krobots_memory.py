"""Memory of streaming 10⁶ three-robot pairs through ``plan_paths_chunked`` (RSS before and
at the peak, against the size all paths would take); prints one line."""
import time

import numpy as np

import wedgejax as wj
from wedgejax.analysis import random_pairs


def rss():
    return int(open("/proc/self/statm").read().split()[1]) * 4096 / 2**20
s, g = random_pairs(1_000_000, 0, 3, n_robots=3)
s = wj.Config(np.asarray(s.circle), np.asarray(s.angle)); g = wj.Config(np.asarray(g.circle), np.asarray(g.angle))
it = wj.plan_paths_chunked(s, g, 129, check=False); next(it)
before, peak, n, t0 = rss(), 0.0, 0, time.perf_counter()
for c in wj.plan_paths_chunked(s, g, 129, check=False):
    n += c.angle.shape[0]; peak = max(peak, rss())
dt = time.perf_counter() - t0
print(f"3 robots, n = 3, {n:,} pairs x 129 samples streamed: RSS {before:.0f} -> peak {peak:.0f} MiB "
      f"(inputs {sum(x.nbytes for x in (s.circle, s.angle, g.circle, g.angle))/2**20:.0f} MiB; "
      f"all paths would be {n*129*3*8/2**20:,.0f} MiB), {n/dt:,.0f} pairs/s")
