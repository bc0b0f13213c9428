"""The network N, its nodes, circles, routes and the classification of r(P) (SPEC s.3-4)."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

import wedgejax as wj
from wedgejax._network import classify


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
