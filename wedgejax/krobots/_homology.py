"""Homology of Conf_k(∨ₙ S¹) two ways, Gal's Euler characteristics, and TC.

1. From Abrams' discretized configuration space D_k(Γ'): Γ' subdivides each circle into
   max(3, k + 1) edges, enough for Abrams' theorem (every cycle has at least k + 1 edges and
   there is only one essential vertex), so D_k(Γ') is a deformation retract of Conf_k(Γ). Its
   cells are the k-tuples of closed cells of Γ' with pairwise disjoint closures; ranks of the
   boundary matrices are exact ranks over Z/p by sparse elimination, for two primes (they agree
   with the rational rank unless a prime divides every maximal nonzero minor; the two results
   are checked against each other).
2. From the graph G (:func:`~wedgejax.krobots.graph`): b₀(G) and b₁ = E − V + b₀.
3. Gal's generating function Σₖ χ(Conf_k Γ) tᵏ/k! = Π_v (1 + (1 − d(v)) t) / (1 − t)^|E|,
   for any finite graph given by its vertex degrees and number of edges (exact fractions).
"""

from __future__ import annotations

import math
from fractions import Fraction

from .._cells import (
    GraphCell,
    _boundary_chain,
    _check_int,
    _closure,
    _dim,
    _subdivided_wedge,
)
from ._graph import graph

__all__ = ["abrams_cells", "betti_numbers", "graph_betti_numbers", "gal_euler_characteristics",
           "wedge_euler_characteristic", "topological_complexity", "PRIMES"]

PRIMES = (2_147_483_647, 1_000_000_007)
"""The two primes of the exact ranks."""


def abrams_cells(n_circles: int, n_robots: int, subdivision: int | None = None):
    """The cells of D_k(Γ') by dimension: tuples of k closed cells with disjoint closures.

    Args:
        n_circles: n ≥ 1.
        n_robots: k ≥ 1.
        subdivision: edges per circle (default max(3, k + 1); at least that many).

    Returns:
        A list (dimension 0 … k) of lists of cells; a cell is a tuple of k cells of Γ' (a
        vertex name or an edge ``(u, w)``).

    Raises:
        ValueError: for sizes that are not integers ≥ 1 or a subdivision that is too coarse.
    """
    n = _check_int("n_circles", n_circles, 1)
    k = _check_int("n_robots", n_robots, 1)
    least = max(3, k + 1)
    m = least if subdivision is None else _check_int("subdivision", subdivision, least)
    vertices, edges = _subdivided_wedge(n, m)
    graph_cells: list[GraphCell] = [*vertices, *edges]
    pieces = [(c, _closure(c)) for c in graph_cells]
    cells: list[list[tuple]] = [[] for _ in range(k + 1)]

    def extend(prefix: tuple, used: set, dim: int) -> None:
        if len(prefix) == k:
            cells[dim].append(prefix)
            return
        for c, closure in pieces:
            if not closure & used:
                extend((*prefix, c), used | closure, dim + _dim(c))

    extend((), set(), 0)
    return cells


def _boundary_columns(cells: list[list[tuple]], dim: int) -> list[dict[int, int]]:
    """∂ of each ``dim``-cell as {row index among the (dim − 1)-cells: coefficient}.

    ∂(c₁ × … × c_k) = Σᵢ (−1)^(dim c₁ + … + dim c_{i−1}) c₁ × … × ∂cᵢ × … × c_k.
    """
    row = {cell: i for i, cell in enumerate(cells[dim - 1])}
    columns = []
    for cell in cells[dim]:
        column: dict[int, int] = {}
        before = 0
        for i, c in enumerate(cell):
            for sign, face in _boundary_chain(c):
                key = row[(*cell[:i], face, *cell[i + 1:])]
                column[key] = column.get(key, 0) + (-1) ** before * sign
            before += _dim(c)
        columns.append({r: v for r, v in column.items() if v})
    return columns


def _rank(columns: list[dict[int, int]], p: int) -> int:
    """Rank over Z/p of a sparse matrix given by columns (column reduction by lowest row)."""
    pivots: dict[int, dict[int, int]] = {}
    for column in columns:
        col = {r: v % p for r, v in column.items() if v % p}
        while col:
            low = max(col)
            other = pivots.get(low)
            if other is None:
                inverse = pow(col[low], -1, p)
                pivots[low] = {r: v * inverse % p for r, v in col.items()}
                break
            factor = col[low]
            for r, v in other.items():
                x = (col.get(r, 0) - factor * v) % p
                if x:
                    col[r] = x
                else:
                    col.pop(r, None)
    return len(pivots)


def betti_numbers(n_circles: int, n_robots: int,
                  subdivision: int | None = None) -> tuple[int, ...]:
    """(b₀, …, b_k) of Conf_k(∨ₙ S¹) from Abrams' discretized configuration space.

    Args:
        n_circles: n ≥ 1.
        n_robots: k ≥ 1.
        subdivision: edges per circle of Γ' (default max(3, k + 1)).

    Returns:
        The k + 1 Betti numbers over the rationals (b_i = dim C_i − rank ∂_i − rank ∂_{i+1}).

    Raises:
        ValueError: for bad sizes (:func:`abrams_cells`).
        ArithmeticError: if the ranks modulo the two :data:`PRIMES` differ.
    """
    cells = abrams_cells(n_circles, n_robots, subdivision)
    columns = [_boundary_columns(cells, d) for d in range(1, len(cells))]
    ranks = [[_rank(c, p) for c in columns] for p in PRIMES]
    if ranks[0] != ranks[1]:
        raise ArithmeticError(f"ranks modulo {PRIMES} differ: {ranks}")
    r = [0, *ranks[0], 0]
    return tuple(len(c) - r[d] - r[d + 1] for d, c in enumerate(cells))


def graph_betti_numbers(n_circles: int, n_robots: int) -> tuple[int, int]:
    """(b₀, b₁) of the graph G ≃ Conf_k(∨ₙ S¹): components and E − V + b₀.

    Raises:
        ValueError: as :func:`~wedgejax.krobots.graph`.
    """
    g = graph(n_circles, n_robots)
    return g.num_components, g.betti_number


def gal_euler_characteristics(degrees: list[int], num_edges: int, k_max: int) -> list[int]:
    """χ(Conf_k Γ) for k = 0 … k_max from Gal's generating function.

    Σₖ χ(Conf_k Γ) tᵏ/k! = Π_v (1 + (1 − d(v)) t) / (1 − t)^|E|, expanded exactly.

    Args:
        degrees: the degree d(v) of every vertex of the graph Γ (a loop counts twice).
        num_edges: |E|.
        k_max: the largest k.

    Returns:
        ``[χ₀, …, χ_{k_max}]`` as integers.

    Raises:
        ValueError: if a coefficient times k! is not an integer (the input is not a graph).
    """
    series = [Fraction(math.comb(num_edges + j - 1, j)) for j in range(k_max + 1)]
    for d in degrees:
        series = [series[j] + (1 - d) * (series[j - 1] if j else 0) for j in range(k_max + 1)]
    chis = [series[j] * math.factorial(j) for j in range(k_max + 1)]
    if any(x.denominator != 1 for x in chis):
        raise ValueError(f"non-integral Euler characteristics {chis}: not a graph")
    return [int(x) for x in chis]


def wedge_euler_characteristic(n_circles: int, n_robots: int,
                               subdivision: int = 3) -> int:
    """χ(Conf_k(∨ₙ S¹)) by :func:`gal_euler_characteristics` on the simplicial subdivision
    (v of degree 2n, n·(m − 1) vertices of degree 2, n·m edges, m = ``subdivision``)."""
    n = _check_int("n_circles", n_circles, 1)
    k = _check_int("n_robots", n_robots, 0)
    m = _check_int("subdivision", subdivision, 3)
    return gal_euler_characteristics([2 * n] + [2] * (n * (m - 1)), n * m, k)[k]


def topological_complexity(n_circles: int, n_robots: int) -> int:
    """Farber's (non-reduced) TC of Conf_k(∨ₙ S¹), of each path component.

    Conf_k(Γ) is homotopy equivalent to the graph G, whose components have b₁ = b₁(G)/b₀(G).
    A connected graph has TC = 1 (a tree), 2 (b₁ = 1) or 3 (b₁ ≥ 2) (Farber, "Topological
    complexity of motion planning", 2003). So TC = 3 for n ≥ 2 — for k ≥ 2 this is Farber's
    conjecture for configuration spaces of graphs with one essential vertex, proved in general
    by Knudsen ("Farber's conjecture for planar graphs" and "The topological complexity of
    pure graph braid groups is stably maximal", 2021–22) — and TC = 2 for n = 1, where
    Conf_k(S¹) is (k − 1)! circles (for k ≥ 3 pairs in different components have no path at
    all, so the value is that of each component).

    Args:
        n_circles: n ≥ 1.
        n_robots: k ≥ 1.

    Returns:
        1, 2 or 3.

    Raises:
        ValueError: for sizes that are not integers ≥ 1.
    """
    b0, b1 = graph_betti_numbers(n_circles, n_robots)
    per_component = b1 // b0
    return min(per_component + 1, 3)
