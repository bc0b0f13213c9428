"""The graph G of k robots on a wedge of circles: counts, ranking, edge motions."""

from __future__ import annotations

import functools
import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from test_krobots_support import pairwise_clearance

import wedgejax as wj
from wedgejax.krobots import count_edges, count_vertices, graph, vertex_index

SIZES = [(n, k) for n in range(1, 5) for k in range(1, 5)]
JAX_SIZES = [(1, 4), (2, 1), (3, 3), (4, 4)]


def test_two_robots_three_circles_matches_the_network():
    g = graph(3, 2)
    assert (g.num_vertices, g.num_edges, g.betti_number) == (18, 36, 19)
    for n in (2, 3, 4):
        net = wj.network(n)
        assert graph(n, 2).betti_number == net.num_edges - net.num_nodes + 1


def test_five_robots_five_circles_size():
    g = graph(5, 5)
    assert g.num_vertices == 23_520
    assert g.num_edges == 84_000
    assert g.num_components == 1


@pytest.mark.parametrize("n, k", SIZES)
def test_counts_and_components(n, k):
    g = graph(n, k)
    assert g.num_vertices == count_vertices(n, k)
    assert g.num_edges == count_edges(n, k)
    # Conf_k(S¹) has (k − 1)! components; for n ≥ 2 the space is connected.
    assert g.num_components == (math.factorial(k - 1) if n == 1 else 1)
    assert g.num_empty == math.factorial(k) * math.comb(k + n - 1, n - 1)
    assert (g.vertex_at_v[: g.num_empty] == -1).all()
    assert (g.vertex_at_v[g.num_empty:] >= 0).all()


@pytest.mark.parametrize("n, k", SIZES)
def test_ranking_is_the_vertex_id(n, k):
    g = graph(n, k)
    ids = np.arange(g.num_vertices)
    circle, angle = np.maximum(g.vertex_circle, 0), g.vertex_angle
    np.testing.assert_array_equal(vertex_index(circle, angle, g.vertex_at_v, n), ids)
    if (n, k) in JAX_SIZES:
        rank = jax.jit(functools.partial(vertex_index, n_circles=n, xp=jnp))
        got = rank(jnp.asarray(circle), jnp.asarray(angle, jnp.float32),
                   jnp.asarray(g.vertex_at_v))
        np.testing.assert_array_equal(np.asarray(got), ids)
    # Slots are j/(m + 1) in order: distinct robots of a circle at distinct canonical slots.
    for c in range(n):
        on = g.vertex_circle == c
        m = on.sum(1, keepdims=True)
        slots = np.where(on, g.vertex_angle * (m + 1), 0)
        np.testing.assert_allclose(np.sort(slots, 1)[:, k - m.max():].sum(1),
                                   m[:, 0] * (m[:, 0] + 1) / 2, atol=1e-9)


@pytest.mark.parametrize("n, k", SIZES)
def test_edges_join_their_vertices_without_collision(n, k):
    g = graph(n, k)
    w, u = g.edge_vertices.T
    r = g.edge_robot
    rows = np.arange(g.num_edges)
    assert (g.vertex_at_v[w] == r).all() and (g.vertex_at_v[u] == -1).all()
    assert (g.edge_start[rows, r] == g.edge_side).all()            # at v, from the side
    start = g.edge_start.copy()
    start[rows, r] = 0.0
    np.testing.assert_array_equal(start, g.vertex_angle[w])
    np.testing.assert_array_equal(g.edge_end, g.vertex_angle[u])
    np.testing.assert_array_equal(g.edge_circles, g.vertex_circle[u])
    assert (g.edge_circles[rows, r] == g.edge_circle).all()
    # Robots on other circles do not move; the moving robot ends first or last on its circle.
    other = g.edge_circles != g.edge_circle[:, None]
    assert (g.edge_start[other] == g.edge_end[other]).all()
    on = g.edge_circles == g.edge_circle[:, None]
    end = np.where(on, g.edge_end, np.nan)
    first = g.edge_end[rows, r] == np.nanmin(end, 1)
    last = g.edge_end[rows, r] == np.nanmax(end, 1)
    assert (np.where(g.edge_side == 0, first, last)).all()
    clearance = pairwise_clearance(g.edge_circles, g.edge_start, g.edge_end)
    assert clearance.min() > 0
    np.testing.assert_allclose(g.edge_length, np.abs(g.edge_end - g.edge_start).sum(1))


def test_bad_sizes_are_refused():
    for bad in (0, -1, 1.5, True):
        with pytest.raises(ValueError, match="n_circles"):
            graph(bad, 2)
        with pytest.raises(ValueError, match="n_robots"):
            graph(2, bad)
    with pytest.raises(ValueError, match="MAX_VERTICES"):
        graph(6, 8)
