"""k robots on a wedge of circles: the graph G ≃ Conf_k(∨ₙ S¹), its retraction, homology and
a planner with the optimal number of continuous rules."""

from ._config import CYCLIC_ORDER, format_k, parse_k, status_k, validate_k
from ._graph import Graph, count_edges, count_vertices, graph, vertex_index

__all__ = ["Graph", "graph", "vertex_index", "count_vertices", "count_edges",
           "parse_k", "format_k", "status_k", "validate_k", "CYCLIC_ORDER"]
