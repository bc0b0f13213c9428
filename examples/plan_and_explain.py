"""Plan one motion of the two robots and read it in words.

Robot A starts on circle 1 at θ = 0.2 and robot B on circle 2 at θ = 0.7 (θ is a fraction of a
turn, counterclockwise from the vertex v); both must end on circle 3, A at 0.4 and B at 0.9.

    python examples/plan_and_explain.py
"""

import numpy as np

import wedgejax as wj

start = wj.Config.parse("A=1:0.20,B=2:0.70")     # circles numbered from 1 in text
goal = wj.Config.parse("A=3:0.40,B=3:0.90")

p = wj.plan(start, goal)                          # the segment list of the paper's algorithm
print(f"plan from {start} to {goal}")
print(f"domain {wj.DOMAIN_NAMES[int(wj.domain(start, goal))]}', status {int(p.status)}, "
      f"travelled length {float(p.length):.4f}")
for line in wj.explain(p):
    print("  " + line)

path = wj.plan_paths(start, goal, num_samples=9)  # the path at t = 0, 1/8, …, 1
print("the path at nine times (circles from 1):")
times = np.linspace(0, 1, 9)
for t, c, a in zip(times, np.asarray(path.circle), np.asarray(path.angle), strict=True):
    print(f"  t = {t:.3f}   A on circle {c[0] + 1} at {a[0]:.4f}   B on circle {c[1] + 1} at "
          f"{a[1]:.4f}")
gap = float(np.min(np.asarray(wj.separation(path))))
print(f"smallest distance between the robots along the samples: {gap:.4f} (never 0)")
