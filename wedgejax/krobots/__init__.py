"""k robots on a wedge of circles Γ = ∨ₙ S¹.

Conf_k(Γ) deformation-retracts onto a graph G (:func:`graph`, :func:`retract_k`,
:func:`homotopy_k`), so its homology is that of G (:func:`betti_numbers` computes it
independently) and TC = 3 for n ≥ 2. The planner (:func:`plan_k`) retracts to G, moves to a
vertex, follows a fixed route and reverses: continuous on three domains U', V', W'.

The planner is :class:`wedgejax.GraphPlanner`, the default of :func:`wedgejax.plan` for k ≠ 2;
``plan_k`` and the other ``*_k`` functions run it for every k, two robots included.
"""

from .._homology import (
    betti_numbers,
    gal_euler_characteristics,
    graph_betti_numbers,
    topological_complexity,
    wedge_euler_characteristic,
)
from ._api import KPlan, domain_k, is_vertex_k, path_at_k, plan_k, plan_paths_k, sample_k
from ._config import CYCLIC_ORDER, format_k, parse_k, status_k, validate_k
from ._explain import describe_vertex, explain_k
from ._graph import Graph, count_edges, count_vertices, graph, vertex_index
from ._retract import homotopy_k, locate, normalized_distance, retract_k
from ._routes import ROUTE_TABLE_MAX_VERTICES, Routes, route_tables

__all__ = [
    "Graph", "graph", "vertex_index", "count_vertices", "count_edges",
    "parse_k", "format_k", "status_k", "validate_k", "CYCLIC_ORDER",
    "retract_k", "homotopy_k", "locate", "normalized_distance",
    "betti_numbers", "graph_betti_numbers", "gal_euler_characteristics",
    "wedge_euler_characteristic", "topological_complexity",
    "Routes", "route_tables", "ROUTE_TABLE_MAX_VERTICES",
    "explain_k", "describe_vertex",
    "KPlan", "plan_k", "sample_k", "path_at_k", "plan_paths_k", "domain_k", "is_vertex_k",
]
