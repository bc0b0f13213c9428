"""Homology of Conf_k(Γ), k robots on the wedge Γ = ∨ₙ S¹, for every k, and its TC.

1. Abrams' discretized configuration space D_k(Γ'): Γ' cuts each circle into
   m ≥ max(3, k + 1) edges, enough for Abrams' theorem (every cycle has at least k + 1 edges and
   there is only one essential vertex), so D_k(Γ') is a deformation retract of Conf_k(Γ). Its
   cells are the k-tuples of closed cells of Γ' with pairwise disjoint closures; the Betti
   numbers come from exact ranks of the boundary matrices over Z/p, by sparse elimination, for
   two primes (they agree with the rational rank unless a prime divides every maximal nonzero
   minor; the two results are checked against each other). For two robots this is D²(G) and
   the answer (1, 3n(n − 1) + 1, 0), which nothing here uses.
2. The graph G onto which Conf_k(Γ) retracts (:func:`~wedgejax.krobots.graph`): b₀(G) and
   b₁ = E − V + b₀, an independent check, and the TC.
3. Gal's generating function Σₖ χ(Conf_k Γ) tᵏ/k! = Π_v (1 + (1 − d(v)) t) / (1 − t)^|E|,
   for any finite graph given by its vertex degrees and number of edges (exact fractions).

Pure numpy and the standard library.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property

import numpy as np

from .tracks import Wedge

__all__ = [
    "CellComplex", "abrams_complex", "abrams_cells", "betti_numbers", "graph_betti_number",
    "graph_betti_numbers", "gal_euler_characteristics", "wedge_euler_characteristic",
    "tc_of_graph", "topological_complexity", "PRIMES", "Vertex", "Edge", "GraphCell",
]

# -- cells of the subdivided wedge ----------------------------------------------------------------

Vertex = str
Edge = tuple[Vertex, Vertex]
GraphCell = Vertex | Edge


def _check_int(name: str, value: object, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    if value < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {value}")
    return int(value)


def _circles(track: int | Wedge) -> int:
    """The number of circles of a track given as a Wedge or as a number."""
    return track.n_circles if isinstance(track, Wedge) else track


def _subdivided_wedge(n_circles: int, subdivision: int) -> tuple[list[Vertex], list[Edge]]:
    """G: loop k is the cycle v - wk.1 - ... - wk.(m-1) - v of ``m = subdivision`` edges."""
    vertices: list[Vertex] = ["v"]
    edges: list[Edge] = []
    for k in range(1, n_circles + 1):
        loop = ["v", *(f"w{k}.{j}" for j in range(1, subdivision)), "v"]
        vertices.extend(loop[1:-1])
        edges.extend(zip(loop[:-1], loop[1:], strict=True))
    return vertices, edges


def _closure(c: GraphCell) -> set[Vertex]:
    return {c} if isinstance(c, str) else set(c)


def _dim(c: GraphCell) -> int:
    return 0 if isinstance(c, str) else 1


def _boundary_chain(c: GraphCell) -> list[tuple[int, Vertex]]:
    """∂ of a cell of G as (sign, vertex) terms: ∂[u, w] = w - u, ∂(vertex) = 0."""
    return [] if isinstance(c, str) else [(-1, c[0]), (1, c[1])]


# -- Abrams' discretized configuration spaces ----------------------------------------------------

PRIMES = (2_147_483_647, 1_000_000_007)
"""The two primes of the exact ranks (residues < 2³¹, so a product of two fits in int64)."""

Cell = tuple
"""A cell of D_k(Γ'): a k-tuple of closed cells of Γ'."""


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


def betti_numbers(n_circles: int | Wedge, n_robots: int = 2, *,
                  subdivision: int | None = None) -> tuple[int, ...]:
    """The Betti numbers (b₀, …, b_k) of Conf_k(Γ), k robots on the wedge Γ of ``n_circles``
    circles, from Abrams' discretized configuration space.

    b_i = dim C_i − rank ∂_i − rank ∂_{i+1}, with exact ranks (module docstring).
    ``betti_numbers(3)`` = (1, 19, 0); ``betti_numbers(3, 3)`` = (1, 121, 0, 0).

    Args:
        n_circles: the number n ≥ 1 of circles, or the track (a :class:`~wedgejax.Wedge`).
        n_robots: the number k ≥ 1 of robots.
        subdivision: edges per circle of the subdivided graph (default max(3, k + 1); the
            answer does not depend on it).

    Returns:
        ``(b0, …, bk)`` as Python ints: k + 1 numbers.

    Raises:
        ValueError: ``n_circles``, ``n_robots`` or ``subdivision`` is not an integer or is
            below its minimum.
        ArithmeticError: if the ranks modulo the two :data:`PRIMES` differ.
    """
    cells = abrams_cells(_circles(n_circles), n_robots, subdivision)
    columns = [_boundary_columns(cells, d) for d in range(1, len(cells))]
    ranks = [[_rank(c, p) for c in columns] for p in PRIMES]
    if ranks[0] != ranks[1]:
        raise ArithmeticError(f"ranks modulo {PRIMES} differ: {ranks}")
    r = [0, *ranks[0], 0]
    return tuple(len(c) - r[d] - r[d + 1] for d, c in enumerate(cells))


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
        """b_k = dim C_k - rank ∂_k - rank ∂_{k+1}, ranks modulo the first of :data:`PRIMES`."""
        columns = [[{int(i): int(d[i, j]) for i in np.flatnonzero(d[:, j])}
                    for j in range(d.shape[1])] for d in self.boundary]
        ranks = [0, *(_rank(c, PRIMES[0]) for c in columns), 0]
        return tuple(len(c) - ranks[k] - ranks[k + 1] for k, c in enumerate(self.cells))


def abrams_complex(n_circles: int, subdivision: int = 3) -> CellComplex:
    """Abrams' discretized configuration space D²(G) of two robots, as matrices.

    The cells of :func:`abrams_cells` for k = 2 (ordered pairs (c1, c2) of closed cells of G
    with disjoint closures, of dimension dim c1 + dim c2), with the dense integer matrices of
    ∂(c1 × c2) = ∂c1 × c2 + (-1)^{dim c1} c1 × ∂c2. A subdivision m ≥ 3 suffices for two robots.

    Args:
        n_circles: the number n ≥ 1 of circles of Γ.
        subdivision: the number m ≥ 3 of edges each circle is cut into.

    Returns:
        The :class:`CellComplex`: its k-cells and the integer matrices of ∂₁ and ∂₂, of shapes
        ``(n0, n1)`` and ``(n1, n2)`` with n_k the number of k-cells.

    Raises:
        ValueError: ``n_circles`` or ``subdivision`` is not an integer or is below its minimum.
    """
    cells = abrams_cells(n_circles, 2, subdivision)
    boundary = []
    for dim in (1, 2):
        d = np.zeros((len(cells[dim - 1]), len(cells[dim])), dtype=np.int64)
        for j, column in enumerate(_boundary_columns(cells, dim)):
            for i, value in column.items():
                d[i, j] = value
        boundary.append(d)
    return CellComplex(cells=tuple(map(tuple, cells)), boundary=tuple(boundary))


# -- graphs, Euler characteristics and TC ---------------------------------------------------------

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


def graph_betti_numbers(n_circles: int, n_robots: int) -> tuple[int, int]:
    """(b₀, b₁) of the graph G ≃ Conf_k(∨ₙ S¹): components and E − V + b₀.

    Raises:
        ValueError: as :func:`~wedgejax.krobots.graph`.
    """
    from .krobots._graph import graph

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


def topological_complexity(n_circles: int | Wedge, n_robots: int = 2) -> int:
    """Farber's (non-reduced) TC of Conf_k(∨ₙ S¹), of each path component.

    Conf_k(Γ) is homotopy equivalent to the graph G, whose components have b₁ = b₁(G)/b₀(G).
    A connected graph has TC = 1 (a tree), 2 (b₁ = 1) or 3 (b₁ ≥ 2) (:func:`tc_of_graph`;
    Farber, "Topological complexity of motion planning", 2003). So TC = 3 for n ≥ 2 — for
    k ≥ 2 this is Farber's conjecture for configuration spaces of graphs with one essential
    vertex, proved in general by Knudsen ("Farber's conjecture for planar graphs" and "The
    topological complexity of pure graph braid groups is stably maximal", 2021–22) — and
    TC = 2 for n = 1, where Conf_k(S¹) is (k − 1)! circles (for k ≥ 3 pairs in different
    components have no path at all, so the value is that of each component).

    Args:
        n_circles: n ≥ 1, or the track (a :class:`~wedgejax.Wedge`).
        n_robots: k ≥ 1.

    Returns:
        1, 2 or 3.

    Raises:
        ValueError: for sizes that are not integers ≥ 1.
    """
    b0, b1 = graph_betti_numbers(_circles(n_circles), n_robots)
    return tc_of_graph(b1 // b0)
