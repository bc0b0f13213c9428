"""wedgejax: collision-free motion planning for robots on a wedge of circles, in JAX.

The configuration space X = C²(Γ) of two robots on Γ = ∨ₙ S¹ deformation-retracts onto a graph
N ≃ ∨_b S¹ with b = 3n(n−1) + 1, so TC(X) = 3 for n ≥ 2. The planner retracts P to N, moves to a
node, follows a fixed route (the paper's zigzag circle for n = 3) and reverses; it is continuous
on each of three domains U', V', W'. The model and its conventions are written out in the
documentation (``docs/model.md``). Every public function takes k robots, read from the last axis
of its Configs ``(*batch, k)``: k = 2 is the paper's planner, any other k runs
:mod:`wedgejax.krobots` (the graph G onto which Conf_k(Γ) retracts).

Layout: space → retraction → network → planner → domains; the analyzer (:mod:`wedgejax.analysis`)
treats the planner as a black box; drawing lives in :mod:`wedgejax.render`, which the core never
imports.
"""

from importlib import metadata as _metadata

from . import krobots
from ._allocator import keep_buffers_in_heap
from ._differentiable import COSTS, path_cost, plan_length, time_at_unit_speed, travelled_length
from ._explain import DOMAIN_NAMES, explain
from ._geometry import is_regular, lift, path_clearance
from ._homology import betti_numbers, topological_complexity
from ._network import CROSS, DIAGONAL, NODE, ROUTES, Network, Route, network, route_moves, routes
from ._optimal import discretization_bound, optimal_length, optimal_path
from ._planner import (
    FINAL,
    FIRST,
    MAIN,
    PRELIMINARY,
    STEP_NAMES,
    THIRD,
    Plan,
    default_chunk,
    default_route,
    domain,
    is_node_point,
    path_at,
    plan,
    plan_paths,
    plan_paths_chunked,
    sample,
)
from ._refine import Refined, refine
from ._retract import homotopy, retract
from ._space import (
    Config,
    collides,
    config_distance,
    gamma_distance,
    linear_min_separation,
    separation,
    status,
    validate,
    vertex_distance,
)
from ._status import Status
from .analysis import (
    AnalysisResult,
    Directions,
    analyze_pairs,
    jump,
    make_directions,
    random_pairs,
    run_analysis,
    scaling,
    slice_grid,
    summarize,
    targeted_pairs,
)

try:  # the version is set once, in pyproject.toml, and read from the installed metadata
    __version__: str = _metadata.version("wedgejax")
except _metadata.PackageNotFoundError:  # a source tree that was never installed
    __version__ = "0+unknown"

_LAZY = {"FIGURES": "wedgejax.render", "render_figures": "wedgejax.render"}


def __getattr__(name: str):
    """Names of the rendering package, imported on first use (``import wedgejax`` stays light)."""
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'wedgejax' has no attribute {name!r}")

__all__ = [
    "krobots", "keep_buffers_in_heap",
    "Config", "Status", "validate", "status", "collides", "separation", "vertex_distance",
    "gamma_distance", "config_distance", "linear_min_separation",
    "homotopy", "retract",
    "render_figures", "FIGURES",
    "travelled_length", "plan_length", "time_at_unit_speed", "path_cost", "COSTS",
    "refine", "Refined", "path_clearance", "lift", "is_regular",
    "optimal_length", "optimal_path", "discretization_bound", "plan_paths_chunked",
    "default_chunk",
    "jump", "analyze_pairs", "AnalysisResult", "Directions", "make_directions", "run_analysis",
    "scaling", "summarize", "slice_grid", "random_pairs", "targeted_pairs",
    "Network", "network", "Route", "routes", "route_moves", "ROUTES", "NODE", "CROSS", "DIAGONAL",
    "betti_numbers", "topological_complexity", "explain", "DOMAIN_NAMES",
    "Plan", "plan", "sample", "path_at", "plan_paths", "domain", "is_node_point",
    "default_route", "PRELIMINARY", "FIRST", "MAIN", "THIRD", "FINAL", "STEP_NAMES",
]
