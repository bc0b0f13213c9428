"""The cells of a subdivided wedge of circles, the building blocks of the discretized
configuration spaces (:mod:`wedgejax._homology` for two robots, :mod:`wedgejax.krobots` for k):
vertex names, oriented edges, closures, dimensions and boundaries. Pure stdlib."""

from __future__ import annotations

import numbers

__all__ = ["Vertex", "Edge", "GraphCell"]

Vertex = str
Edge = tuple[Vertex, Vertex]
GraphCell = Vertex | Edge


def _check_int(name: str, value: object, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    if value < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {value}")
    return int(value)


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
