"""Homology of Conf_k(∨ₙ S¹): Abrams' complex, the graph G and Gal's χ agree."""

from __future__ import annotations

import math

import pytest

import wedgejax as wj
from wedgejax._homology import (
    abrams_cells,
    betti_numbers,
    gal_euler_characteristics,
    graph_betti_numbers,
    topological_complexity,
    wedge_euler_characteristic,
)
from wedgejax.krobots import graph

FAST = [(n, k) for n in (1, 2, 3) for k in (1, 2, 3)] + [(1, 4), (4, 2)]
SLOW = [(2, 4), (3, 4), (4, 3), (2, 5)]


def check(n, k):
    betti = betti_numbers(n, k)
    b0, b1 = graph_betti_numbers(n, k)
    assert betti == (b0, b1, *([0] * (k - 1)))              # a graph: nothing above b₁
    chi = wedge_euler_characteristic(n, k)
    g = graph(n, k)
    assert chi == g.num_vertices - g.num_edges == b0 - b1
    assert chi == sum((-1) ** i * b for i, b in enumerate(betti))
    assert b0 == (math.factorial(k - 1) if n == 1 else 1)


@pytest.mark.parametrize("n, k", FAST)
def test_abrams_graph_and_gal_agree(n, k):
    check(n, k)


@pytest.mark.slow
@pytest.mark.parametrize("n, k", SLOW)
def test_abrams_graph_and_gal_agree_larger(n, k):
    check(n, k)


def test_two_robots_match_the_two_robot_homology():
    for n in (1, 2, 3):
        assert betti_numbers(n, 2) == wj.betti_numbers(n)
        assert graph_betti_numbers(n, 2)[1] == 3 * n * (n - 1) + 1


def test_gal_formula_on_other_graphs():
    # A circle subdivided into 3 edges: Conf_k(S¹) has χ = 0 for k ≥ 1.
    assert gal_euler_characteristics([2, 2, 2], 3, 5) == [1, 0, 0, 0, 0, 0]
    # The tripod (one vertex of degree 3, three leaves): Conf_2 ≃ S¹, χ = 0; χ(Conf_1) = 1.
    assert gal_euler_characteristics([3, 1, 1, 1], 3, 2) == [1, 1, 0]
    # Subdivision does not change χ.
    for n, k in [(2, 3), (3, 4)]:
        assert wedge_euler_characteristic(n, k, 3) == wedge_euler_characteristic(n, k, 7)


def test_subdivision_must_be_fine_enough():
    with pytest.raises(ValueError, match="subdivision"):
        abrams_cells(2, 3, subdivision=3)
    assert betti_numbers(2, 2, subdivision=5) == betti_numbers(2, 2)


def test_topological_complexity():
    assert topological_complexity(1, 1) == 2                   # S¹
    assert topological_complexity(3, 1) == 3                   # a wedge of 3 circles
    assert topological_complexity(1, 3) == 2                   # each of 2 circles
    assert all(topological_complexity(n, k) == 3 for n in (2, 3, 4) for k in (2, 3, 4))
    assert topological_complexity(3, 2) == wj.topological_complexity(3)
    with pytest.raises(ValueError, match="n_robots"):
        topological_complexity(2, 0)
