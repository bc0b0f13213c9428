"""A small continuity analysis: find the planner's discontinuities from the code alone.

The analyzer moves each pair (P_i, P_f) by a small δ in several directions, measures the largest
distance J(δ) between the planned paths, and calls the pair discontinuous when J does not shrink
like δ between two sizes of δ. On a few hundred random pairs and a few hundred pairs with one
robot at the vertex, it compares its verdict with the predicted set (an endpoint with exactly
one robot at v) and prints precision and recall.

    python examples/analysis.py
"""

import numpy as np

import wedgejax as wj

start, goal = wj.random_pairs(128, key=0)        # uniform over X × X
# The same pairs with robot A of the start moved onto the vertex: predicted discontinuities.
at_v = wj.Config.of(start.circle, np.asarray(start.angle) * np.array([0.0, 1.0]))
both_start = wj.Config.of(np.concatenate([start.circle, at_v.circle]),
                          np.concatenate([start.angle, at_v.angle]))
both_goal = wj.Config.of(np.concatenate([goal.circle, goal.circle]),
                         np.concatenate([goal.angle, goal.angle]))

result = wj.analyze_pairs(both_start, both_goal)
detected = np.asarray(result.discontinuous)
predicted = np.asarray(result.predicted)
true_positives = int(np.sum(detected & predicted))
print(f"{result.size} pairs analyzed at δ = {result.deltas}")
print(f"discontinuous: {int(detected.sum())}, predicted (one robot at v): {int(predicted.sum())}")
precision = true_positives / max(int(detected.sum()), 1)
recall = true_positives / max(int(predicted.sum()), 1)
print(f"precision {precision:.3f}, recall {recall:.3f}")
ratio = np.asarray(result.ratio)[:, -1]
print(f"largest J/δ among continuous pairs: {np.nanmax(ratio[~detected]):.1f}; smallest among "
      f"discontinuous ones: {np.nanmin(ratio[detected]):.1f}")
