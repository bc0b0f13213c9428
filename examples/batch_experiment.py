"""A batch experiment: plan every pair of a grid at once and count domains and lengths.

Robot A starts on circle 1 and robot B on circle 2, both angles on a 24 × 24 grid; every start
goes to the same goal. One call plans all 576 pairs (the planner is jit-compiled and batched
over the leading dimensions); the script prints how many pairs fall in each domain of
continuity and a histogram of the travelled lengths.

    python examples/batch_experiment.py
"""

import numpy as np

import wedgejax as wj

m = 24
grid = (np.arange(m) + 0.5) / m                  # angles off the vertex and off the poles
theta_a, theta_b = np.meshgrid(grid, grid, indexing="ij")
angle = np.stack([theta_a, theta_b], axis=-1).reshape(-1, 2)
start = wj.Config.of(circle=np.tile([0, 1], (len(angle), 1)), angle=angle)   # circles from 0
goal = wj.Config.parse("A=3:0.40,B=3:0.90")

p = wj.plan(start, goal)                          # broadcasts the one goal over the batch
lengths = np.asarray(p.length)
domains = np.asarray(wj.domain(start, goal))
print(f"{len(angle)} pairs planned, statuses {sorted(set(np.asarray(p.status).tolist()))}")
for k, name in enumerate(wj.DOMAIN_NAMES):
    print(f"  domain {name}': {int(np.sum(domains == k))} pairs")
counts, edges = np.histogram(lengths, bins=8)
print("travelled length   pairs")
for count, lo, hi in zip(counts, edges[:-1], edges[1:], strict=True):
    print(f"  {lo:5.2f} – {hi:5.2f}   {count:4d} {'#' * int(np.ceil(60 * count / len(lengths)))}")
print(f"shortest {lengths.min():.3f}, median {np.median(lengths):.3f}, longest "
      f"{lengths.max():.3f}")
