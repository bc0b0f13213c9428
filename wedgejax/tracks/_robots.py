"""k robots on a graph track: configurations, their status, collisions, sampling and text.

A configuration of k robots is a pair of arrays ``edge`` (integer) and ``position`` (float),
both of shape ``(*batch, k)``: robot i is on edge ``edge[..., i]`` at distance
``position[..., i]`` ∈ [0, ℓ(e)] from the edge's tail. Position 0 is the tail vertex and ℓ(e)
the head vertex, so positions on different edges can be one point of Γ. On the wedge
(:meth:`~wedgejax.tracks.Wedge.as_graph`) edge c and position θ are circle c and angle θ
(position 1 is v again, where the wedge's angles stop below 1).

The status codes have the values of :class:`wedgejax.Status` (``POSITION_RANGE`` is its
``ANGLE_RANGE``, ``EDGE_RANGE`` its ``CIRCLE_RANGE``). The functions of arrays are jnp, jit and
vmap friendly, with the track as a static argument.
"""

from __future__ import annotations

import functools
import re
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from .._jit import eager_jit
from ._graph import GraphTrack, as_graph
from ._wedge import Wedge

__all__ = [
    "OK", "NAN", "POSITION_RANGE", "EDGE_RANGE", "COLLISION", "DTYPE", "MESSAGES",
    "config_status", "config_collides", "random_configs", "check_configs", "parse_configs",
    "explain_configs", "point_vertex", "vertex_distances", "track_distance",
    "config_track_distance", "move_along",
]

OK, NAN, POSITION_RANGE, EDGE_RANGE, COLLISION, DTYPE = 0, 1, 2, 3, 4, 5
MESSAGES = {
    OK: "valid",
    NAN: "position is NaN or infinite",
    POSITION_RANGE: "position outside [0, length of its edge]",
    EDGE_RANGE: "edge index out of range",
    COLLISION: "collision: two robots at the same point",
    DTYPE: "edges must have an integer dtype and positions a float dtype",
}
"""``{code: message}`` of the status codes (the values of :class:`wedgejax.Status`)."""

LETTERS = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"


def _tables(track: GraphTrack | Wedge) -> tuple[Any, Any, Any]:
    g = as_graph(track)
    tails = jnp.asarray([u for u, _ in g.edges], jnp.int32)
    heads = jnp.asarray([w for _, w in g.edges], jnp.int32)
    return tails, heads, np.asarray(g.lengths)


@eager_jit(static_argnames=("track",))
def point_vertex(track: GraphTrack | Wedge, edge: Any, position: Any) -> jax.Array:
    """The vertex a point is at (its edge's tail at 0, head at ℓ(e)), or −1 inside an edge.

    Args:
        track: the track (static).
        edge: int ``(*batch,)`` edge indices, in range.
        position: float ``(*batch,)`` positions.

    Returns:
        int32 ``(*batch,)``.
    """
    tails, heads, lengths = _tables(track)
    e = jnp.clip(jnp.asarray(edge), 0, len(lengths) - 1)
    position = jnp.asarray(position)
    length = jnp.asarray(lengths, position.dtype)[e]
    inside = jnp.full(jnp.shape(e), -1, jnp.int32)
    return jnp.where(position == 0, tails[e], jnp.where(position == length, heads[e], inside))


@functools.cache
def vertex_distances(track: GraphTrack | Wedge) -> np.ndarray:
    """The shortest-path distances between the vertices of Γ (Floyd–Warshall on the edge
    lengths; a loop never shortens a path).

    Returns:
        float64 ``(|V|, |V|)``, symmetric, 0 on the diagonal.
    """
    g = as_graph(track)
    d = np.full((g.num_vertices, g.num_vertices), np.inf)
    np.fill_diagonal(d, 0.0)
    for (u, w), length in zip(g.edges, g.lengths, strict=True):
        d[u, w] = d[w, u] = min(d[u, w], length) if u != w else 0.0
    for m in range(g.num_vertices):
        d = np.minimum(d, d[:, m:m + 1] + d[m:m + 1, :])
    return d


@eager_jit(static_argnames=("track",))
def track_distance(track: GraphTrack | Wedge, edge_a: Any, position_a: Any, edge_b: Any,
                   position_b: Any) -> jax.Array:
    """The distance along Γ between two points, elementwise: the shortest of the direct way
    inside a shared edge and the ways out through an end of each edge,

        d = min( |x_a − x_b| if e_a = e_b,  min over ends a', b' of d(x_a, a') + D(a', b')
                 + d(b', x_b) ),

    with D the vertex distances (:func:`vertex_distances`); traceable.

    Args:
        track: the track (static).
        edge_a, position_a, edge_b, position_b: the points, int and float arrays that
            broadcast together (edges in range).

    Returns:
        float ``(*batch,)`` in the positions' dtype.
    """
    tails, heads, lengths = _tables(track)
    position_a, position_b = jnp.asarray(position_a), jnp.asarray(position_b)
    dtype = jnp.result_type(position_a, position_b)
    d = jnp.asarray(vertex_distances(track), dtype)
    length = jnp.asarray(lengths, dtype)
    ea, xa, eb, xb = jnp.broadcast_arrays(jnp.asarray(edge_a), position_a.astype(dtype),
                                          jnp.asarray(edge_b), position_b.astype(dtype))
    to_a = ((tails[ea], xa), (heads[ea], length[ea] - xa))
    to_b = ((tails[eb], xb), (heads[eb], length[eb] - xb))
    best = functools.reduce(jnp.minimum, [ra + d[va, vb] + rb for va, ra in to_a
                                          for vb, rb in to_b])
    return jnp.where(ea == eb, jnp.minimum(jnp.abs(xa - xb), best), best)


@eager_jit(static_argnames=("track",))
def config_track_distance(track: GraphTrack | Wedge, a_edge: Any, a_position: Any,
                          b_edge: Any, b_position: Any) -> jax.Array:
    """The sup metric of Γᵏ: max over robots i of the distance along Γ between robot i of
    configuration a and robot i of b; traceable.

    Args:
        track: the track (static).
        a_edge, a_position, b_edge, b_position: ``(*batch, k)`` arrays that broadcast.

    Returns:
        float ``(*batch,)``.
    """
    return jnp.max(track_distance(track, a_edge, a_position, b_edge, b_position), axis=-1)


@functools.cache
def _ends_at(track: GraphTrack | Wedge) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per vertex the edge ends there, padded: ``edge (|V|, D)``, ``end (|V|, D)`` (0 tail,
    1 head) and the degree ``(|V|,)``."""
    g = as_graph(track)
    ends: list[list[tuple[int, int]]] = [[] for _ in range(g.num_vertices)]
    for i, (u, w) in enumerate(g.edges):
        ends[u].append((i, 0))
        ends[w].append((i, 1))
    width = max(len(x) for x in ends)
    edge = np.zeros((g.num_vertices, width), np.int32)
    end = np.zeros((g.num_vertices, width), np.int32)
    for v, row in enumerate(ends):
        for j, (i, t) in enumerate(row):
            edge[v, j], end[v, j] = i, t
    return edge, end, np.asarray([len(x) for x in ends], np.int32)


@eager_jit(static_argnames=("track",))
def move_along(track: GraphTrack | Wedge, edge: Any, position: Any, step: Any, choice: Any
               ) -> tuple[jax.Array, jax.Array]:
    """Move points a signed length ``step`` along Γ: forwards (towards the head) for a
    positive step; a point that passes an end of its edge goes on into another edge at that
    vertex, the ``choice``-th of the other edge ends there (taken modulo their number), and
    stops at a leaf. A step must be shorter than every edge (at most one vertex is crossed);
    traceable.

    Args:
        track: the track (static).
        edge, position: the points (int, float), broadcasting with ``step`` (float) and
            ``choice`` (a non-negative int).

    Returns:
        ``(edge, position)`` after the move.
    """
    tails, heads, lengths = _tables(track)
    ends_edge, ends_end, degree = _ends_at(track)
    position = jnp.asarray(position)
    dtype = position.dtype
    length = jnp.asarray(lengths, dtype)
    e = jnp.asarray(edge)
    x = position + jnp.asarray(step, dtype)
    over, under = x > length[e], x < 0
    vertex = jnp.where(over, heads[e], tails[e])
    rest = jnp.where(over, x - length[e], -x)
    came = jnp.where(over, 1, 0)
    deg = jnp.asarray(degree)[vertex]
    # the ends at the vertex other than the one arrived by: skip its slot in the list
    slot = jnp.argmax((jnp.asarray(ends_edge)[vertex] == e[..., None])
                      & (jnp.asarray(ends_end)[vertex] == came[..., None]), axis=-1)
    j = jnp.mod(jnp.asarray(choice), jnp.maximum(deg - 1, 1))
    j = jnp.where(j >= slot, j + 1, j)
    e2 = jnp.asarray(ends_edge)[vertex, j]
    at_head = jnp.asarray(ends_end)[vertex, j] == 1
    r = jnp.minimum(rest, length[e2])
    x2 = jnp.where(at_head, length[e2] - r, r)
    leaf = deg == 1
    cross = (over | under) & ~leaf
    x_leaf = jnp.clip(x, 0, length[e])
    new_e = jnp.where(cross, e2, e).astype(jnp.int32)
    new_x = jnp.where(cross, x2, jnp.where(over | under, x_leaf, x))
    return new_e, new_x.astype(dtype)


@functools.partial(jax.jit, static_argnames="track")
def config_collides(track: GraphTrack | Wedge, edge: Any, position: Any) -> jax.Array:
    """True where two robots are at one point of Γ: the same vertex (whatever edges they are
    on), or the same edge and position inside it.

    Args:
        track: the track (static).
        edge: int ``(*batch, k)``.
        position: float ``(*batch, k)``.

    Returns:
        bool ``(*batch,)``.
    """
    vertex = point_vertex(track, edge, position)
    k = vertex.shape[-1]
    i, j = np.triu_indices(k, 1)
    same_vertex = (vertex[..., i] == vertex[..., j]) & (vertex[..., i] >= 0)
    same_inside = ((vertex[..., i] < 0) & (vertex[..., j] < 0)
                   & (edge[..., i] == edge[..., j]) & (position[..., i] == position[..., j]))
    return jnp.any(same_vertex | same_inside, axis=-1)


@functools.partial(jax.jit, static_argnames="track")
def config_status(track: GraphTrack | Wedge, edge: Any, position: Any) -> jax.Array:
    """The status code of each configuration (0 valid); traceable.

    The first failing check wins, in the order dtype, NaN, edge range, position range,
    collision.

    Args:
        track: the track (static).
        edge: int ``(*batch, k)``.
        position: float ``(*batch, k)``.

    Returns:
        int32 ``(*batch,)``.
    """
    edge, position = jnp.asarray(edge), jnp.asarray(position)
    if not (jnp.issubdtype(edge.dtype, jnp.integer)
            and jnp.issubdtype(position.dtype, jnp.floating)) or edge.dtype == jnp.bool_:
        return jnp.full(position.shape[:-1], DTYPE, jnp.int32)
    _, _, lengths = _tables(track)
    e = jnp.clip(edge, 0, len(lengths) - 1)
    length = jnp.asarray(lengths, position.dtype)[e]
    code = jnp.where(config_collides(track, e, position), COLLISION, OK)
    code = jnp.where(jnp.all((position >= 0) & (position <= length), axis=-1), code,
                     POSITION_RANGE)
    code = jnp.where(jnp.all((edge >= 0) & (edge < len(lengths)), axis=-1), code, EDGE_RANGE)
    code = jnp.where(jnp.all(jnp.isfinite(position), axis=-1), code, NAN)
    return code.astype(jnp.int32)


@functools.partial(jax.jit, static_argnames=("track", "k", "shape", "dtype"))
def random_configs(key: jax.Array, track: GraphTrack | Wedge, k: int,
                   shape: tuple[int, ...] = (), dtype: Any = None) -> tuple[jax.Array, jax.Array]:
    """k robots placed independently and uniformly by length on Γ; traceable and vmappable
    over ``key``.

    A point is drawn as u ~ U[0, L), L the total length, and found on the edges laid end to
    end: edge e with probability ℓ(e)/L, position uniform on [0, ℓ(e)). Two robots coincide
    with probability 0 (``config_status`` says so if they do).

    Args:
        key: a JAX PRNG key.
        track: the track (static, as are ``k``, ``shape`` and ``dtype``).
        k: the number of robots ≥ 1.
        shape: the batch shape, a tuple.
        dtype: the float dtype (default JAX's default float).

    Returns:
        ``(edge, position)``: int32 and float arrays of shape ``(*shape, k)``.
    """
    g = as_graph(track)
    dtype = jnp.zeros(0).dtype if dtype is None else dtype
    ends = np.cumsum(g.lengths)
    u = jax.random.uniform(key, (*shape, k), dtype, 0.0, float(ends[-1]))
    edge = jnp.clip(jnp.searchsorted(jnp.asarray(ends, dtype), u, side="right"), 0,
                    g.num_edges - 1).astype(jnp.int32)
    start = jnp.asarray(np.concatenate([[0.0], ends[:-1]]), dtype)[edge]
    length = jnp.asarray(g.lengths, dtype)[edge]
    position = jnp.clip(u - start, jnp.zeros((), dtype), length)
    return edge, position


def _entry(name: str, index: tuple[int, ...]) -> str:
    return f"{name}[{', '.join(map(str, index))}]"


def check_configs(track: GraphTrack | Wedge, edge: Any, position: Any,
                  name: str = "") -> tuple[jax.Array, jax.Array]:
    """Check configurations eagerly and return them as arrays (int32 edges, float positions).

    Args:
        track: the track.
        edge: integer ``(*batch, k)``; a float or bool dtype is refused, never cast.
        position: float ``(*batch, k)``; an integer dtype is refused, never cast.
        name: a prefix for messages (e.g. ``start.``).

    Returns:
        ``(edge, position)`` as jnp arrays.

    Raises:
        TypeError: a wrong dtype.
        ValueError: shapes that differ or have no robot axis, or an invalid entry, named
            (``edge[2]``, ``position[0, 1]``, or the two colliding robots).
    """
    g = as_graph(track)
    e, x = np.asarray(edge), np.asarray(position)
    if not np.issubdtype(e.dtype, np.integer):
        raise TypeError(f"{name}edge must have an integer dtype, got {e.dtype}")
    if not np.issubdtype(x.dtype, np.floating):
        raise TypeError(f"{name}position must have a float dtype, got {x.dtype}")
    if e.ndim < 1 or e.shape[-1] < 1 or e.shape != x.shape:
        raise ValueError(f"{name}edge and {name}position must both have shape (..., k), k >= 1, "
                         f"got {e.shape} and {x.shape}")
    for index in map(tuple, np.argwhere(~np.isfinite(x))):
        raise ValueError(f"{_entry(name + 'position', index)} = {x[index]}: {MESSAGES[NAN]}")
    for index in map(tuple, np.argwhere((e < 0) | (e >= g.num_edges))):
        raise ValueError(f"{_entry(name + 'edge', index)} = {e[index]}: {MESSAGES[EDGE_RANGE]}"
                         f" (the track has {g.num_edges} edges, 0 … {g.num_edges - 1})")
    lengths = np.asarray(g.lengths)[e]
    for index in map(tuple, np.argwhere((x < 0) | (x > lengths))):
        raise ValueError(f"{_entry(name + 'position', index)} = {x[index]}: position outside "
                         f"[0, {lengths[index]:g}], the length of edge "
                         f"{g.edge_names[e[index]]!r}")
    e32 = jnp.asarray(e.astype(np.int32))
    xj = jnp.asarray(x)
    hits = np.asarray(config_collides(g, e32, xj))
    for index in map(tuple, np.argwhere(hits)):
        a, b = _colliding_pair(g, e[index], x[index])
        where = f"{name}configuration{[int(i) for i in index] if index else ''}"
        raise ValueError(f"{where}: {MESSAGES[COLLISION]} (robots {LETTERS[a]} and "
                         f"{LETTERS[b]})")
    return e32, xj


def _colliding_pair(g: GraphTrack, edge: np.ndarray, position: np.ndarray) -> tuple[int, int]:
    points = [_point(g, int(e), float(x)) for e, x in zip(edge, position, strict=True)]
    for a in range(len(points)):
        for b in range(a + 1, len(points)):
            if points[a] == points[b]:
                return a, b
    raise AssertionError("no colliding pair")


def _point(g: GraphTrack, e: int, x: float) -> tuple:
    if x == 0:
        return ("v", g.edges[e][0])
    if x == g.lengths[e]:
        return ("v", g.edges[e][1])
    return ("e", e, x)


_ITEM = re.compile(r"\s*(?:([A-Za-z])\s*=\s*)?([^:,\s]+)\s*:\s*([^,\s]+)\s*")


def parse_configs(track: GraphTrack | Wedge, text: str) -> tuple[jax.Array, jax.Array]:
    """One configuration from text: ``"e0:0.5, e2:1.0"``, one ``edge:position`` per robot
    (robots A, B, … in order; an optional ``A=`` prefix is checked). An edge is ``e<i>``
    (0-based) or one of the track's edge names.

    Args:
        track: the track.
        text: the configuration.

    Returns:
        ``(edge, position)``: int32 and float ``(k,)``, checked by :func:`check_configs`.

    Raises:
        ValueError: unreadable text, an unknown edge, or an invalid configuration.
    """
    g = as_graph(track)
    names = {n: i for i, n in enumerate(g.edge_names)}
    edges, positions = [], []
    for j, item in enumerate(text.split(",")):
        m = _ITEM.fullmatch(item)
        if not m:
            raise ValueError(f"robot {j + 1} of {text!r}: {item.strip()!r} is not "
                             "edge:position (e.g. 'e0:0.5, e2:1.0')")
        letter, e, x = m.groups()
        if letter is not None and letter.upper() != LETTERS[j]:
            raise ValueError(f"item {j + 1} of {text!r} is robot {letter!r}; robots are "
                             f"lettered in order, expected {LETTERS[j]}")
        if e in names:
            edges.append(names[e])
        elif re.fullmatch(r"e\d+", e) and int(e[1:]) < g.num_edges:
            edges.append(int(e[1:]))
        else:
            raise ValueError(f"robot {LETTERS[j]} of {text!r}: unknown edge {e!r} (edges are "
                             f"e0 … e{g.num_edges - 1} or {', '.join(g.edge_names)})")
        try:
            positions.append(float(x))
        except ValueError:
            raise ValueError(f"robot {LETTERS[j]} of {text!r}: {x!r} is not a number") from None
    dtype = jnp.zeros(0).dtype
    return check_configs(g, np.asarray(edges, np.int32), np.asarray(positions, dtype))


def explain_configs(track: GraphTrack | Wedge, edge: Any, position: Any) -> list[str]:
    """One configuration in words, a sentence per robot, in the track's own names.

    Args:
        track: the track.
        edge: int ``(k,)``.
        position: float ``(k,)``.

    Returns:
        ``["A is at vertex v (end of edge c1)", "B is on edge c2 (v–v) at 0.25 of 1", …]``.

    Raises:
        TypeError, ValueError: as :func:`check_configs`; a batch is refused.
    """
    g = as_graph(track)
    e, x = check_configs(g, edge, position)
    if e.ndim != 1:
        raise ValueError(f"explain_configs takes one configuration (k,), got shape {e.shape}")
    lines = []
    for i, (ei, xi) in enumerate(zip(np.asarray(e).tolist(), np.asarray(x).tolist(),
                                     strict=True)):
        u, w = (g.vertex_names[v] for v in g.edges[ei])
        kind, *rest = _point(g, ei, xi)
        if kind == "v":
            end = "start" if xi == 0 else "end"
            lines.append(f"{LETTERS[i]} is at vertex {g.vertex_names[rest[0]]} ({end} of edge "
                         f"{g.edge_names[ei]})")
        else:
            lines.append(f"{LETTERS[i]} is on edge {g.edge_names[ei]} ({u}–{w}) at {xi:g} of "
                         f"{g.lengths[ei]:g} from {u}")
    return lines
