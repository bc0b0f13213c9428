"""Homology of the two-robot configuration space of a wedge of circles.

Let Γ be the wedge of ``n`` circles joined at one vertex ``v`` and X = C²(Γ) = Γ×Γ \\ Δ the
space of ordered pairs of distinct points on Γ. X is homotopy equivalent to a wedge of
``3n(n-1) + 1`` circles. This module checks that independently: it builds Abrams' discretized
configuration space D²(G) of a subdivision G of Γ and computes its Betti numbers by exact linear
algebra. Pure numpy/stdlib.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ._cells import (
    GraphCell,
    _boundary_chain,
    _check_int,
    _closure,
    _dim,
    _subdivided_wedge,
)

__all__ = [
    "CellComplex",
    "abrams_complex",
    "betti_numbers",
    "graph_betti_number",
    "tc_of_graph",
    "topological_complexity",
]

Cell = tuple[GraphCell, GraphCell]

#: The Mersenne prime 2^31 - 1: residues are < 2^31, so a product of two fits in int64.
PRIME = 2_147_483_647


@dataclass(frozen=True, eq=False)
class CellComplex:
    """A cube complex of dimension ≤ 2 with its integer boundary matrices.

    A cell is a pair ``(c1, c2)`` of closed cells of G (robot A on ``c1``, robot B on ``c2``),
    each a vertex name such as ``"v"`` or ``"w2.1"`` or an edge ``(u, w)`` oriented from ``u`` to
    ``w``.

    Attributes:
        cells: ``cells[k]`` lists the k-cells, k = 0, 1, 2.
        boundary: ``boundary[k - 1]`` is the int64 matrix of ∂_k: C_k → C_{k-1}, of shape
            ``(len(cells[k - 1]), len(cells[k]))`` (rows indexed by ``cells[k - 1]``, columns by
            ``cells[k]``).
    """

    cells: tuple[tuple[Cell, ...], ...]
    boundary: tuple[np.ndarray, ...]

    @property
    def euler_characteristic(self) -> int:
        """χ = Σ_k (-1)^k · #(k-cells)."""
        return sum((-1) ** k * len(cells_k) for k, cells_k in enumerate(self.cells))

    @cached_property
    def betti_numbers(self) -> tuple[int, ...]:
        """b_k = dim C_k - rank ∂_k - rank ∂_{k+1}, with ranks taken modulo :data:`PRIME`."""
        ranks = [0, *(_rank_mod_p(d) for d in self.boundary), 0]
        return tuple(len(c) - ranks[k] - ranks[k + 1] for k, c in enumerate(self.cells))


def abrams_complex(n_circles: int, subdivision: int = 3) -> CellComplex:
    """Abrams' discretized configuration space D²(G) of the wedge of ``n_circles`` circles.

    G cuts each circle into ``subdivision = m`` edges. The cells of D²(G) are the ordered pairs
    (c1, c2) of closed cells of G with disjoint closures, of dimension dim c1 + dim c2, and
    ∂(c1 × c2) = ∂c1 × c2 + (-1)^{dim c1} c1 × ∂c2 (faces of such cells are again such cells).

    Abrams' theorem makes D²(G) a deformation retract of C²(Γ) when every path between distinct
    essential vertices has at least 3 edges and every essential cycle at least 3 edges. Here the
    only essential vertex is v (no path condition) and each cycle has m ≥ 3 edges, so m ≥ 3
    suffices.

    Args:
        n_circles: the number n ≥ 1 of circles of Γ.
        subdivision: the number m ≥ 3 of edges each circle is cut into.

    Returns:
        The :class:`CellComplex`: its k-cells and the integer matrices of ∂₁ and ∂₂, of shapes
        ``(n0, n1)`` and ``(n1, n2)`` with n_k the number of k-cells.

    Raises:
        ValueError: ``n_circles`` or ``subdivision`` is not an integer or is below its minimum.
    """
    n_circles = _check_int("n_circles", n_circles, 1)
    subdivision = _check_int("subdivision", subdivision, 3)
    vertices, edges = _subdivided_wedge(n_circles, subdivision)
    graph_cells: list[GraphCell] = [*vertices, *edges]
    cells: list[list[Cell]] = [[], [], []]
    for c1 in graph_cells:
        for c2 in graph_cells:
            if not _closure(c1) & _closure(c2):
                cells[_dim(c1) + _dim(c2)].append((c1, c2))

    boundary = []
    for k in (1, 2):
        row = {cell: i for i, cell in enumerate(cells[k - 1])}
        d = np.zeros((len(cells[k - 1]), len(cells[k])), dtype=np.int64)
        for j, (c1, c2) in enumerate(cells[k]):
            for sign, face in _boundary_chain(c1):
                d[row[face, c2], j] += sign
            for sign, face in _boundary_chain(c2):
                d[row[c1, face], j] += (-1) ** _dim(c1) * sign
        boundary.append(d)
    return CellComplex(cells=tuple(map(tuple, cells)), boundary=tuple(boundary))


def _rank_mod_p(matrix: np.ndarray, p: int = PRIME) -> int:
    """Rank over Z/p by Gaussian elimination in int64, reducing mod p after every product.

    For an integer matrix of rational rank r this equals r unless p divides every r×r minor,
    which is pathological for these small 0/±1 matrices and p ≈ 2^31.
    """
    a = np.asarray(matrix, dtype=np.int64) % p
    rank = 0
    for col in range(a.shape[1]):
        pivots = np.flatnonzero(a[rank:, col])
        if pivots.size == 0:
            continue
        pivot = rank + pivots[0]
        a[[rank, pivot]] = a[[pivot, rank]]
        a[rank] = a[rank] * pow(int(a[rank, col]), -1, p) % p
        others = a[:, col].copy()
        others[rank] = 0
        a = (a - np.outer(others, a[rank]) % p) % p
        rank += 1
        if rank == a.shape[0]:
            break
    return rank


def betti_numbers(n_circles: int, n_robots: int = 2, *, subdivision: int | None = None
                  ) -> tuple[int, ...]:
    """The Betti numbers (b₀, …, b_k) of C^k(Γ), k robots on the wedge Γ of ``n_circles``
    circles.

    Computed from Abrams' discretized configuration space by exact ranks of its boundary
    matrices: b_i = dim C_i − rank ∂_i − rank ∂_{i+1}. For two robots the complex is D²(G)
    (:func:`abrams_complex`) and the expected answer (1, 3n(n − 1) + 1, 0), which nothing here
    uses; the network N gives the same b₁ independently. For k ≠ 2 robots it is
    :func:`wedgejax.krobots.betti_numbers`.

    Args:
        n_circles: the number n ≥ 1 of circles.
        n_robots: the number k ≥ 1 of robots.
        subdivision: edges per circle of the subdivided graph (default 3 for two robots,
            max(3, k + 1) otherwise; the answer does not depend on it).

    Returns:
        ``(b0, …, bk)`` as Python ints: k + 1 numbers.

    Raises:
        ValueError: ``n_circles``, ``n_robots`` or ``subdivision`` is not an integer or is
            below its minimum.
    """
    k = _check_int("n_robots", n_robots, 1)
    if k != 2:
        from .krobots._homology import betti_numbers as betti_numbers_k

        return betti_numbers_k(n_circles, k, subdivision)
    b0, b1, b2 = abrams_complex(n_circles, 3 if subdivision is None else subdivision
                                ).betti_numbers
    return b0, b1, b2


def graph_betti_number(num_vertices: int, num_edges: int, num_components: int = 1) -> int:
    """The first Betti number b₁ = E − V + c of a graph.

    Args:
        num_vertices: V ≥ 0.
        num_edges: E ≥ 0.
        num_components: c ≥ 0, the number of connected components.

    Returns:
        b₁ as a Python int.

    Raises:
        ValueError: an argument is not an integer or is negative, or E − V + c < 0 (no graph has
            these counts).
    """
    v = _check_int("num_vertices", num_vertices, 0)
    e = _check_int("num_edges", num_edges, 0)
    c = _check_int("num_components", num_components, 0)
    if e - v + c < 0:
        raise ValueError(f"no graph has V={v}, E={e}, c={c}: E - V + c would be negative")
    return e - v + c


def tc_of_graph(b1: int) -> int:
    """Farber's (non-reduced) topological complexity of a connected graph.

    TC = 1 for a tree (b₁ = 0), 2 for a homotopy circle (b₁ = 1), and 3 when b₁ ≥ 2.

    Args:
        b1: the graph's first Betti number, ≥ 0.

    Returns:
        TC as a Python int, 1, 2 or 3.

    Raises:
        ValueError: ``b1`` is not an integer or is negative.
    """
    b1 = _check_int("b1", b1, 0)
    return min(b1 + 1, 3)


def topological_complexity(n_circles: int) -> int:
    """Topological complexity of C²(Γ), Γ the wedge of ``n_circles`` circles (non-reduced).

    C²(Γ) is homotopy equivalent to a connected graph, so its TC is :func:`tc_of_graph` of its
    first Betti number, computed by :func:`betti_numbers`: 2 for n = 1 and 3 for n ≥ 2.

    Args:
        n_circles: the number n ≥ 1 of circles.

    Returns:
        TC as a Python int.

    Raises:
        ValueError: ``n_circles`` is not an integer or is below 1.
        RuntimeError: the computed complex is not connected (b₀ ≠ 1), which would be a bug.
    """
    b0, b1, _ = betti_numbers(n_circles, 2)
    if b0 != 1:
        raise RuntimeError(f"D²(G) should be connected, found b0 = {b0}")
    return tc_of_graph(b1)
