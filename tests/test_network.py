"""The network N, its nodes, circles, routes and the classification of r(P)."""

from __future__ import annotations

import heapq

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import wedgejax as wj
from wedgejax._network import classify
from wedgejax._routes import route_moves


def test_network_counts_for_three_circles():
    net = wj.network(3)
    assert net.num_nodes == 12
    assert len(net.circles) == 15
    assert net.num_edges == 30
    assert net.num_components() == 1
    assert net.betti_1 == 19
    assert sum(k == "CC" for k in net.node_kind) == 6


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6])
def test_network_counts_for_any_n(n):
    net = wj.network(n)
    assert net.num_nodes == 2 * n + n * (n - 1)
    assert len(net.circles) == 2 * n * (n - 1) + n
    assert net.num_edges == 2 * len(net.circles)
    assert net.betti_1 == 3 * n * (n - 1) + 1
    assert net.betti_1 == wj.betti_numbers(n)[1] if n <= 4 else True


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_edges_lie_on_network_and_join_their_nodes(n):
    net = wj.network(n)
    moves = net.move_table()
    for e in range(net.num_edges):
        u, w = net.edge_nodes[e]
        start, end = net.edge_start[e], net.edge_end[e]
        np.testing.assert_allclose(np.mod(start, 1), net.node_angle[u])
        np.testing.assert_allclose(np.mod(end, 1), net.node_angle[w])
        # Exactly the robots of the edge's circle move; a robot off v keeps the node's circle.
        for r in range(2):
            if net.node_angle[u][r] != 0:
                assert net.edge_circle[e][r] == net.node_circle[u][r]
        mid = wj.Config.of(net.edge_circle[e], np.mod((start + end) / 2, 1.0))
        assert not bool(wj.collides(mid))
        np.testing.assert_allclose(wj.retract(mid).angle, mid.angle, atol=1e-6)
        # Backward moves are the forward ones reversed.
        np.testing.assert_array_equal(moves["start"][2 * e + 1], end)
        np.testing.assert_array_equal(moves["nodes"][2 * e + 1], [w, u])
        assert np.all(end - start >= 0)                 # stored counterclockwise
    np.testing.assert_array_equal(np.sort(net.edge_length), np.sort(
        [0.5] * (4 * n * (n - 1)) + [1.0] * (2 * n)))


def test_zigzag_circle_matches_spec():
    net = wj.network(3)
    expected = ("JA(1) CC(1,2) JB(2) CC(3,2) JA(3) CC(3,1) JB(1) CC(2,1) JA(2) CC(2,3) JB(3) "
                "CC(1,3)").split()
    cycle = net.zigzag_cycle()
    assert [net.node_names[k] for k in cycle] == expected
    assert sorted(cycle) == list(range(12))             # visits every node once
    for n in (1, 2, 4, 5):
        assert wj.network(n).zigzag_cycle() is None


def test_each_zigzag_move_is_one_ccw_semicircle_of_one_robot():
    net = wj.network(3)
    route = wj.routes(3, "zigzag")
    moves = net.move_table()
    cycle = net.zigzag_cycle()
    for k in range(12):
        a, b = cycle[k], cycle[(k + 1) % 12]
        (move,) = route.moves[a, b, : route.num_moves[a, b]]
        assert route.num_moves[a, b] == 1
        assert tuple(moves["nodes"][move]) == (a, b)
        delta = moves["end"][move] - moves["start"][move]
        assert sorted(delta.tolist()) == [0.0, 0.5]     # one robot, half a turn, ccw
        # Exterior semicircles: the moving robot starts at v into the first half or returns
        # to v through the second half.
        r = int(np.argmax(delta))
        assert (moves["start"][move][r], moves["end"][move][r]) in {(0.0, 0.5), (0.5, 1.0)}
    assert route.max_moves == 11
    idx = {node: k for k, node in enumerate(cycle)}
    for a in range(12):
        for b in range(12):
            assert route.num_moves[a, b] == (idx[b] - idx[a]) % 12


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5])
@pytest.mark.parametrize("policy", wj.ROUTES)
def test_routes_chain_moves_from_node_to_node(n, policy):
    net, route = wj.network(n), wj.routes(n, policy)
    moves = net.move_table()
    m = net.num_nodes
    for a in range(m):
        for b in range(m):
            seq = route.moves[a, b]
            here = a
            for move in seq:
                u, w = moves["nodes"][move]
                assert u == here
                here = w
            assert here == b
            assert route.num_moves[a, b] == (a != b) * route.num_moves[a, b]
            if a == b:
                assert route.num_moves[a, b] == 0
    if policy == "zigzag":
        # Counterclockwise moves only.
        used = route.moves[route.moves < 2 * net.num_edges]
        assert (used % 2 == 0).all()


def test_shortest_routes_are_no_longer_than_zigzag():
    z, s = wj.routes(3, "zigzag"), wj.routes(3, "shortest")
    assert (s.length <= z.length + 1e-12).all()
    assert (s.length < z.length).any()


def test_unknown_route_and_bad_n():
    with pytest.raises(ValueError, match="route"):
        wj.routes(3, "fastest")
    with pytest.raises(ValueError, match="n_circles"):
        wj.network(0)


def test_classify_states_and_nodes():
    net = wj.network(3)
    cases = {
        "A=1:0.50,B=2:0.00": ("NODE", "JA(1)"),
        "A=3:0.00,B=2:0.50": ("NODE", "JB(2)"),
        "A=1:0.50,B=3:0.50": ("NODE", "CC(1,3)"),
        "A=1:0.50,B=2:0.30": ("CROSS", "CC(1,2)"),
        "A=2:0.80,B=1:0.50": ("CROSS", "CC(2,1)"),
        "A=2:0.10,B=2:0.60": ("DIAGONAL", "JA(2)"),   # B reaches v first
        "A=2:0.70,B=2:0.20": ("DIAGONAL", "JB(2)"),   # A reaches v first
    }
    codes = {"NODE": wj.NODE, "CROSS": wj.CROSS, "DIAGONAL": wj.DIAGONAL}
    for text, (state, node) in cases.items():
        cfg = wj.Config.parse(text)
        from wedgejax._retract import same_circle

        s, k, end = classify(wj.retract(cfg), same_circle(cfg), 3)
        assert int(s) == codes[state], text
        assert net.node_names[int(k)] == node, text
        np.testing.assert_allclose(jnp.mod(end, 1.0), net.node_angle[int(k)], err_msg=text)


# -- the closed-form routes against a search per source node ------------------------------------

def _reference_search(net, source, ccw_only):
    """Dijkstra from ``source``; ties broken by the lexicographically smallest move list."""
    adjacency = {u: [] for u in range(net.num_nodes)}
    for move in range(2 * net.num_edges):
        e, backwards = divmod(move, 2)
        if backwards and ccw_only:
            continue
        a, b = net.edge_nodes[e][::-1] if backwards else net.edge_nodes[e]
        adjacency[int(a)].append((move, int(b), float(net.edge_length[e])))
    best, heap = {}, [(0.0, (), source)]
    while heap:
        dist, path, node = heapq.heappop(heap)
        if node in best:
            continue
        best[node] = (dist, path)
        for move, nxt, length in adjacency[node]:
            if nxt not in best:
                heapq.heappush(heap, (dist + length, (*path, move), nxt))
    return best


def _reference_routes(n, policy):
    """The route table as first defined: the zigzag cycle, or one search per source node."""
    net = wj.network(n)
    m = net.num_nodes
    table = [[() for _ in range(m)] for _ in range(m)]
    cycle = net.zigzag_cycle() if policy == "zigzag" else None
    if cycle is not None:
        hops = [net.edge_between(cycle[k], cycle[(k + 1) % m], ccw_only=True) for k in range(m)]
        for a in range(m):
            for b in range(m):
                table[cycle[a]][cycle[b]] = tuple(hops[(a + k) % m] for k in range((b - a) % m))
    else:
        for a in range(m):
            for b, (_, path) in _reference_search(net, a, policy == "zigzag").items():
                table[a][b] = path
    width = max(1, max(len(p) for row in table for p in row))
    moves = np.empty((m, m, width), np.int32)
    counts, lengths = np.zeros((m, m), np.int32), np.zeros((m, m))
    move_len = np.concatenate([np.repeat(net.edge_length, 2), np.zeros(m)])
    for a in range(m):
        for b in range(m):
            path = table[a][b]
            moves[a, b] = list(path) + [2 * net.num_edges + b] * (width - len(path))
            counts[a, b] = len(path)
            lengths[a, b] = move_len[moves[a, b]].sum()
    return moves, counts, lengths


def _assert_same_table(n, policy):
    route = wj.routes(n, policy)
    for got, want in zip((route.moves, route.num_moves, route.length),
                         _reference_routes(n, policy), strict=True):
        assert got.dtype == want.dtype and got.shape == want.shape
        np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6])
@pytest.mark.parametrize("policy", wj.ROUTES)
def test_route_table_equals_search(n, policy):
    _assert_same_table(n, policy)


@pytest.mark.slow
@pytest.mark.parametrize("n", [7, 8, 9, 10, 11])
@pytest.mark.parametrize("policy", wj.ROUTES)
def test_route_table_equals_search_slow(n, policy):
    _assert_same_table(n, policy)


def _assert_rows_match_search(n, policy, sources, table=None):
    net = wj.network(n)
    targets = np.arange(net.num_nodes, dtype=np.int32)
    for source in sources:
        got = route_moves(np.int32(source), targets, n, policy)
        if table is not None:
            np.testing.assert_array_equal(table.moves[source], got)
        best = _reference_search(net, int(source), policy == "zigzag")
        for target, (_, path) in best.items():
            k = len(path)
            assert tuple(got[target, :k]) == path, (source, target)
            np.testing.assert_array_equal(got[target, k:], 2 * net.num_edges + target)


@pytest.mark.parametrize("policy", wj.ROUTES)
def test_route_moves_for_larger_n_match_search_from_some_nodes(policy):
    n = 9
    m = wj.network(n).num_nodes
    # A j-point of each kind, the first and the last cross centre and one in the middle.
    _assert_rows_match_search(n, policy, [0, n - 1, n, 2 * n - 1, 2 * n, m // 2 + 3, m - 1])


@pytest.mark.slow
@pytest.mark.parametrize("n", [20, 40])
@pytest.mark.parametrize("policy", wj.ROUTES)
def test_route_moves_for_large_n_match_search_slow(n, policy):
    rng = np.random.default_rng(n)
    m = wj.network(n).num_nodes
    # n = 40 builds its table with the compiled row kernel.
    _assert_rows_match_search(n, policy, [0, n, 2 * n, m - 1, *rng.integers(0, m, 4)],
                              wj.routes(n, policy))


@pytest.mark.parametrize("n", [2, 3, 5, 33])
@pytest.mark.parametrize("policy", wj.ROUTES)
def test_route_moves_traced_equal_numpy(n, policy):
    m = wj.network(n).num_nodes
    rng = np.random.default_rng(n)
    a, f = (rng.integers(0, m, 500).astype(np.int32) for _ in range(2))
    want = route_moves(a, f, n, policy)
    got = jax.jit(route_moves, static_argnums=(2, 3))(a, f, n, policy)
    assert got.dtype == jnp.int32 and want.dtype == np.int32 and got.shape == want.shape
    np.testing.assert_array_equal(np.asarray(got), want)


def test_route_moves_chain_and_are_shortest_for_many_circles():
    n = 100
    net, moves = wj.network(n), wj.network(100).move_table()
    rng = np.random.default_rng(0)
    a, f = (rng.integers(0, net.num_nodes, 2000).astype(np.int32) for _ in range(2))
    a[:3], f[:3] = [0, n, 2 * n], [n + 1, 1, net.num_nodes - 1]
    seq = route_moves(a, f, n, "shortest")
    here = a.copy()
    for k in range(seq.shape[-1]):
        np.testing.assert_array_equal(moves["nodes"][seq[:, k], 0], here)
        here = moves["nodes"][seq[:, k], 1]
    np.testing.assert_array_equal(here, f)
    # Travelled length 0 (same node), ½ (neighbours) … at most 2 (two cross centres apart).
    length = np.abs(moves["end"] - moves["start"]).sum(-1)[seq].sum(-1)
    assert length.max() <= 2.0
    best = _reference_search(net, 0, False)
    zero = np.flatnonzero(a == 0)
    np.testing.assert_array_equal(length[zero], [best[int(t)][0] for t in f[zero]])


def test_route_moves_refuse_bad_nodes():
    with pytest.raises(ValueError, match=r"node_f\[1\] = 12 is not a node index"):
        route_moves(np.array([0, 1]), np.array([3, 12]), 3)
    with pytest.raises(ValueError, match=r"node_i\[0\] = -1"):
        route_moves(np.array([-1]), np.array([3]), 3, "shortest")
    with pytest.raises(TypeError, match="integer"):
        route_moves(np.array([0.0]), np.array([3]), 3)
    with pytest.raises(ValueError, match="route"):
        route_moves(np.array([0]), np.array([3]), 3, "fastest")
    traced = jax.jit(route_moves, static_argnums=(2, 3))
    out = np.asarray(traced(jnp.array([0, 12, 3]), jnp.array([3, 0, -1]), 3, "shortest"))
    np.testing.assert_array_equal(out[1:], -1)
    assert (out[0] >= 0).all()


@pytest.mark.parametrize("n,policy", [(3, "zigzag"), (4, "shortest"), (4, "zigzag")])
def test_planner_main_step_follows_the_route_table(n, policy):
    net = wj.network(n)
    moves = net.move_table()
    want, _, _ = _reference_routes(n, policy)
    rng = np.random.default_rng(1)
    size = 400
    circle = np.stack([rng.integers(0, n, (size, 2)) for _ in range(2)])
    angle = rng.random((2, size, 2))
    same = circle[:, :, 0] == circle[:, :, 1]
    angle[:, :, 1] = np.where(same, (angle[:, :, 0] + 0.3) % 1.0, angle[:, :, 1])
    node = rng.random(size) < 0.5                   # half the starts on a node JA, JB or CC
    angle[0, node] = np.array([[0.5, 0.0], [0.0, 0.5], [0.5, 0.5]])[rng.integers(0, 3, size)][node]
    circle[0, node, 1] = (circle[0, node, 0] + rng.integers(1, n, size)[node]) % n
    p = wj.plan(wj.Config.of(circle[0], angle[0]), wj.Config.of(circle[1], angle[1]),
                n_circles=n, route=policy)
    assert bool(p.valid.all())
    ids = want[np.asarray(p.nodes[:, 0]), np.asarray(p.nodes[:, 1])]        # (size, L)
    main = slice(2, 2 + want.shape[-1])
    np.testing.assert_array_equal(np.asarray(p.circle[:, main]), moves["circle"][ids])
    np.testing.assert_array_equal(np.asarray(p.start[:, main]), moves["start"][ids])
    np.testing.assert_array_equal(np.asarray(p.end[:, main]), moves["end"][ids])
