from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from wedgejax._homology import (
    abrams_complex,
    betti_numbers,
    graph_betti_number,
    tc_of_graph,
    topological_complexity,
)

small = st.integers(min_value=1, max_value=4)
subdivisions = st.integers(min_value=3, max_value=5)


def closure(c: str | tuple[str, str]) -> set[str]:
    return {c} if isinstance(c, str) else set(c)


@pytest.mark.parametrize("n", range(1, 6))
def test_betti_numbers_match_known_answer(n: int) -> None:
    assert betti_numbers(n) == (1, 3 * n * (n - 1) + 1, 0)


@pytest.mark.parametrize("n", range(1, 4))
def test_betti_numbers_subdivision_invariant(n: int) -> None:
    assert betti_numbers(n, subdivision=4) == betti_numbers(n) == (1, 3 * n * (n - 1) + 1, 0)


@settings(deadline=None, max_examples=20)
@given(n=small, m=subdivisions)
def test_euler_characteristic(n: int, m: int) -> None:
    complex_ = abrams_complex(n, m)
    b0, b1, b2 = betti_numbers(n, subdivision=m)
    assert complex_.euler_characteristic == b0 - b1 + b2 == 1 - b1 == -3 * n * (n - 1)


@settings(deadline=None, max_examples=20)
@given(n=small, m=subdivisions)
def test_boundary_squares_to_zero(n: int, m: int) -> None:
    d1, d2 = abrams_complex(n, m).boundary
    assert d1.dtype == d2.dtype == np.int64
    assert not np.any(d1 @ d2)


@settings(deadline=None, max_examples=20)
@given(n=small, m=subdivisions)
def test_cells_have_disjoint_closures_and_right_dimension(n: int, m: int) -> None:
    complex_ = abrams_complex(n, m)
    for k, cells in enumerate(complex_.cells):
        assert len(set(cells)) == len(cells)
        for c1, c2 in cells:
            assert not closure(c1) & closure(c2)
            assert (not isinstance(c1, str)) + (not isinstance(c2, str)) == k


@pytest.mark.parametrize("n", range(1, 4))
def test_modular_rank_matches_float_rank(n: int) -> None:
    complex_ = abrams_complex(n)
    ranks = [np.linalg.matrix_rank(d.astype(float)) for d in complex_.boundary]
    b1 = len(complex_.cells[1]) - ranks[0] - ranks[1]
    assert betti_numbers(n)[1] == b1


def test_hand_count_single_circle() -> None:
    # A circle cut into 3 edges is a triangle: 3 vertices, 3 edges.
    # 0-cells: ordered pairs of distinct vertices, 3 * 2 = 6.
    # 1-cells: (vertex, edge) with the vertex off the edge: each edge misses exactly one vertex,
    #          so 3 pairs, and 3 more with the roles swapped: 6.
    # 2-cells: any two edges of a triangle share a vertex: 0.
    # So D²(G) is a hexagon: chi = 0, b = (1, 1, 0).
    complex_ = abrams_complex(1)
    assert [len(c) for c in complex_.cells] == [6, 6, 0]
    assert complex_.boundary[0].shape == (6, 6)
    assert complex_.boundary[1].shape == (6, 0)
    assert np.all(np.abs(complex_.boundary[0]).sum(axis=0) == 2)


def test_topological_complexity() -> None:
    assert topological_complexity(1) == 2
    assert [topological_complexity(n) for n in range(2, 6)] == [3, 3, 3, 3]
    assert (tc_of_graph(0), tc_of_graph(1), tc_of_graph(5)) == (1, 2, 3)
    assert graph_betti_number(12, 30) == 19
    assert graph_betti_number(4, 2, num_components=2) == 0


@pytest.mark.parametrize(
    ("args", "kwargs"),
    [((0,), {}), ((-1,), {}), ((2.5,), {}), ((True,), {}), ((2,), {"subdivision": 2})],
)
def test_bad_input_raises(args: tuple, kwargs: dict) -> None:
    with pytest.raises(ValueError):
        betti_numbers(*args, **kwargs)
    with pytest.raises(ValueError):
        abrams_complex(*args, **kwargs)


def test_bad_input_raises_for_helpers() -> None:
    with pytest.raises(ValueError):
        topological_complexity(0)
    with pytest.raises(ValueError):
        tc_of_graph(-1)
    with pytest.raises(ValueError):
        graph_betti_number(5, 1)


def test_the_second_argument_is_the_number_of_robots() -> None:
    """``betti_numbers(n, k)`` is k robots' answer for every k (it once read k as the
    subdivision and answered for two robots); the subdivision is a keyword."""
    from wedgejax.krobots import betti_numbers as betti_numbers_k

    assert betti_numbers(3, 3) == betti_numbers_k(3, 3) == (1, 121, 0, 0)
    assert betti_numbers(2, 1) == (1, 2)
    assert betti_numbers(3, 2) == betti_numbers(3) == (1, 19, 0)
    assert betti_numbers(2, 3, subdivision=5) == betti_numbers(2, 3)
    with pytest.raises(TypeError):
        betti_numbers(2, 2, 4)                             # subdivision: keyword only
    for bad in (0, 2.5, True):
        with pytest.raises(ValueError, match="n_robots"):
            betti_numbers(2, bad)
