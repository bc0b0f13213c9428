"""The physical space Γ, distances, collisions and validation."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import angles, configs, to_config

import wedgejax as wj


def test_config_is_a_pytree_and_parses():
    cfg = wj.Config.parse("A=1:0.20,B=2:0.70")
    np.testing.assert_array_equal(cfg.circle, [0, 1])
    np.testing.assert_allclose(cfg.angle, [0.2, 0.7])
    leaves = jax.tree_util.tree_leaves(cfg)
    assert len(leaves) == 2 and cfg.circle.dtype == jnp.int32
    doubled = jax.tree_util.tree_map(lambda x: x * 2, cfg)
    np.testing.assert_allclose(doubled.angle, [0.4, 1.4])
    assert str(cfg) == "A=1:0.2,B=2:0.7"


@pytest.mark.parametrize("text", ["A=1:0.2,B", "A=x:0.2,B=1:0.3", "A=1:abc,B=2:0.3", ""])
def test_parse_rejects_bad_text(text):
    with pytest.raises(ValueError, match="parse|number"):
        wj.Config.parse(text)


def test_vertex_and_gamma_distance():
    assert float(wj.vertex_distance(0.3)) == pytest.approx(0.3)
    assert float(wj.vertex_distance(0.8)) == pytest.approx(0.2)
    # Same circle: the shorter way round; different circles: through v.
    assert float(wj.gamma_distance(0, 0.1, 0, 0.9)) == pytest.approx(0.2)
    assert float(wj.gamma_distance(0, 0.1, 1, 0.9)) == pytest.approx(0.2)
    assert float(wj.gamma_distance(0, 0.3, 1, 0.4)) == pytest.approx(0.7)


@given(angles(), angles(), st.integers(0, 2), st.integers(0, 2))
def test_gamma_distance_at_vertex_ignores_circle_label(t, _, c1, c2):
    # The vertex belongs to every circle: its distance to a point does not depend on its label.
    d1 = float(wj.gamma_distance(c1, 0.0, c2, t))
    d2 = float(wj.gamma_distance(c2, 0.0, c2, t))
    assert d1 == pytest.approx(d2, abs=1e-7)
    assert d1 == pytest.approx(min(t, 1 - t), abs=1e-7)


@given(angles(), angles(), angles(), st.integers(0, 2), st.integers(0, 2), st.integers(0, 2))
def test_gamma_distance_is_a_metric(t1, t2, t3, c1, c2, c3):
    d = lambda a, b, c, e: float(wj.gamma_distance(a, b, c, e))  # noqa: E731
    assert d(c1, t1, c2, t2) == pytest.approx(d(c2, t2, c1, t1), abs=1e-7)
    assert d(c1, t1, c3, t3) <= d(c1, t1, c2, t2) + d(c2, t2, c3, t3) + 1e-6
    assert d(c1, t1, c1, t1) == 0


def test_collision_detection():
    cfg = wj.Config.of([[0, 0], [0, 1], [2, 1], [0, 0]], [[0.3, 0.3], [0.0, 0.0], [0.0, 0.2],
                                                         [0.3, 0.3 + 1e-6]])
    np.testing.assert_array_equal(wj.collides(cfg), [True, True, False, False])


@pytest.mark.parametrize(
    ("circle", "angle", "code", "message"),
    [
        ([0, 1], [0.2, float("nan")], wj.Status.NAN, "angle is NaN"),
        ([0, 1], [0.2, float("inf")], wj.Status.NAN, "angle is NaN or infinite"),
        ([0, 1], [0.2, 1.0], wj.Status.ANGLE_RANGE, r"angle outside \[0, 1\)"),
        ([0, 1], [-0.1, 0.3], wj.Status.ANGLE_RANGE, r"angle outside \[0, 1\)"),
        ([0, 3], [0.2, 0.3], wj.Status.CIRCLE_RANGE, "circle index out of range"),
        ([-1, 0], [0.2, 0.3], wj.Status.CIRCLE_RANGE, "circle index out of range"),
        ([1, 1], [0.4, 0.4], wj.Status.COLLISION, "collision"),
        ([0, 2], [0.0, 0.0], wj.Status.COLLISION, "collision"),
    ],
)
def test_status_and_validate_name_the_reason_and_index(circle, angle, code, message):
    good = ([0, 1], [0.1, 0.2])
    cfg = wj.Config.of([good[0], good[0], circle], [good[1], good[1], angle])
    np.testing.assert_array_equal(wj.status(cfg), [0, 0, code])
    with pytest.raises(ValueError, match=rf"cfg\[2\]: {message}"):
        wj.validate(cfg)
    with pytest.raises(ValueError, match=message):       # unbatched: no index
        wj.validate(wj.Config.of(circle, angle))


def test_validate_message_also_writes_the_entry_as_text():
    # Circle indices count from 0 in arrays and from 1 in 'A=c:θ' text (the CLI's input).
    with pytest.raises(ValueError, match=r"entry is A=1:0\.1,B=4:0\.2 \(circles numbered") as err:
        wj.validate(wj.Config.of([0, 3], [0.1, 0.2]), 3, "goal")
    assert "numbered 1 … 3 (0 … 2 in arrays)" in str(err.value)


def test_validate_checks_container_dtype_and_shape():
    with pytest.raises(TypeError, match="Config"):
        wj.validate((0, 1))
    with pytest.raises(TypeError, match="integer dtype"):
        wj.validate(wj.Config(jnp.array([0.0, 1.0]), jnp.array([0.1, 0.2])))
    with pytest.raises(TypeError, match="float dtype"):
        wj.validate(wj.Config(jnp.array([0, 1]), jnp.array([0, 1])))
    with pytest.raises(ValueError, match="shape"):
        wj.validate(wj.Config.of([0, 1, 2], [0.1, 0.2, 0.3]), robots=2)
    with pytest.raises(ValueError, match="shape"):
        wj.validate(wj.Config(jnp.array([[0, 1]]), jnp.array([0.1, 0.2])))
    valid = wj.Config.of([[0, 1]] * 4, [[0.1, 0.2]] * 4)
    assert wj.validate(valid) is valid


def test_eager_checks_compile_once_per_power_of_two_and_name_the_right_entry():
    """validate pads the batch to a power of two: batches of 5 to 8 pairs share one compiled
    check, and the entry a message names is still the one of the caller's batch."""
    from wedgejax._space import _status_jit

    good = ([0, 1], [0.1, 0.2])
    wj.validate(wj.Config.of([good[0]] * 8, [good[1]] * 8))      # compiles the size 8
    before = _status_jit._cache_size()
    for n in (5, 6, 7):
        wj.validate(wj.Config.of([good[0]] * n, [good[1]] * n))
        bad = wj.Config.of([good[0]] * (n - 1) + [[1, 1]], [good[1]] * (n - 1) + [[0.4, 0.4]])
        with pytest.raises(ValueError, match=rf"cfg\[{n - 1}\]: collision"):
            wj.validate(bad)
    shaped = wj.Config.of(np.zeros((2, 3, 2), np.int32) + [0, 1],
                          np.zeros((2, 3, 2), np.float32) + [0.1, 0.2])
    wj.validate(shaped)                                             # 6 configurations
    assert _status_jit._cache_size() == before
    with pytest.raises(ValueError, match=r"cfg\[1, 2\]: angle outside"):
        wj.validate(wj.Config(shaped.circle, shaped.angle.at[1, 2, 0].set(1.5)))


def test_status_is_traceable():
    cfg = wj.Config.of([[0, 1], [1, 1]], [[0.1, 0.2], [0.3, 0.3]])
    np.testing.assert_array_equal(jax.jit(wj.status)(cfg), [0, wj.Status.COLLISION])


@given(angles(), angles(), angles(), angles(), st.integers(0, 2), st.integers(0, 2))
def test_linear_min_separation_is_exact(a0, a1, b0, b1, ca, cb):
    # Compare with dense sampling of the linear motion (the exact value is a lower bound and
    # the sampled minimum approaches it).
    circle = jnp.array([ca, cb])
    start, end = jnp.array([a0, b0]), jnp.array([a1, b1])
    exact = float(wj.linear_min_separation(circle, start, end))
    s = jnp.linspace(0, 1, 20001)[:, None]
    path = start[None] + s * (end - start)[None]
    sampled = wj.gamma_distance(ca, path[:, 0], cb, path[:, 1])
    assert exact <= float(sampled.min()) + 1e-6
    assert float(sampled.min()) <= exact + 2 * float(jnp.abs(end - start).max()) / 20000 + 1e-6


@settings(max_examples=3)
@given(st.lists(configs(), min_size=64, max_size=64),
       st.lists(configs(generic=True), min_size=64, max_size=64))
def test_drawn_configurations_are_valid_and_generic_ones_avoid_node_points(edge, generic):
    """The test strategies check collisions in plain Python: the library agrees."""
    for drawn in (edge, generic):
        np.testing.assert_array_equal(wj.status(to_config(*drawn)), 0)
    assert not np.asarray(wj.is_node_point(to_config(*generic))).any()
