"""k-robot plans in words."""

from __future__ import annotations

import re

import numpy as np
import pytest

import wedgejax as wj
from wedgejax.krobots import describe_vertex, explain_k, graph, parse_k, plan_k


def test_every_moving_segment_is_worded():
    start, goal = parse_k("A=1:0.2,B=2:0.7,C=3:0.5"), parse_k("A=3:0.4,B=3:0.9,C=1:0.1")
    p = plan_k(start, goal, 3)
    lines = explain_k(p)
    moving = np.any(np.asarray(p.start) != np.asarray(p.end), axis=-1).sum()
    assert len(lines) == 1 + moving
    assert lines[0].startswith("domain U'")
    movers = np.asarray(p.start) != np.asarray(p.end)
    for line, row in zip(lines[1:], movers[movers.any(-1)], strict=True):
        assert sorted(re.findall(r"robot ([A-Z])", line)) == [
            "ABC"[r] for r in np.flatnonzero(row)]
    assert "final step" in lines[-1] and "θ = 0.9" in lines[-1]


@pytest.mark.slow
def test_vertices_and_errors():
    g = graph(2, 3)
    text = describe_vertex(g.num_empty, 2, 3)
    assert text.startswith(f"{'ABC'[g.vertex_at_v[g.num_empty]]} at v")
    assert describe_vertex(0, 2, 3).count("circle") == 2
    start = wj.Config.of([[0, 1, 0]] * 2, [[0.2, 0.5, 0.6]] * 2)
    with pytest.raises(ValueError, match="single plan"):
        explain_k(plan_k(start, start, 2))
    bad = wj.Config.of([0, 1, 0], [0.2, 0.5, 0.2])
    with pytest.raises(ValueError, match="collision"):
        explain_k(plan_k(bad, bad, 2, check=False))
