"""The kernels' jit: XLA:CPU options that change speed, never results; eager calls of the
traceable functions compiled once per shape, with the same bits as running them op by op."""

from __future__ import annotations

import logging

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import wedgejax as wj
from wedgejax import GraphPlanner, NetworkPlanner, Wedge, _jit
from wedgejax._space import Config
from wedgejax.analysis._model import domain_of, endpoint_kind, node_point
from wedgejax.planners._api import _paths_jit, _plan_jit, _sample_jit

ZIGZAG = NetworkPlanner(Wedge(3), "zigzag")


def _pairs(n: int = 4096, seed: int = 0) -> tuple[Config, Config]:
    rng = np.random.default_rng(seed)
    dtype = jnp.result_type(float)

    def cfg():
        return Config(jnp.asarray(rng.integers(0, 3, (n, 2), dtype=np.int32)),
                      jnp.asarray(rng.random((n, 2)).astype(dtype)))

    start, goal = cfg(), cfg()
    # a few invalid pairs: a collision and an angle out of range give the NaN failure value
    start = Config(start.circle.at[0].set(1), start.angle.at[0].set(0.5))
    goal = Config(goal.circle, goal.angle.at[1, 0].set(1.5))
    return start, goal


@pytest.fixture
def fresh_options():
    """Let a test decide the options anew, and restore the process-wide decision after it."""
    _jit.compiler_options.cache_clear()
    yield
    _jit.compiler_options.cache_clear()


def test_cpu_options_are_used_on_cpu() -> None:
    if jax.default_backend() != "cpu":
        pytest.skip("the options are for XLA:CPU")
    assert _jit.compiler_options() == _jit.CPU_OPTIONS


@pytest.mark.slow
@pytest.mark.parametrize("num_samples", [33, 129])
def test_options_leave_paths_bitwise_equal(num_samples: int) -> None:
    start, goal = _pairs()
    kw = dict(num_samples=num_samples, planner=ZIGZAG)
    tuned = _paths_jit.jitted(start, goal, **kw)[0]
    plain = _paths_jit.plain(start, goal, **kw)[0]
    assert np.isnan(np.asarray(tuned.angle)[:2]).all()           # the failure value
    np.testing.assert_array_equal(np.asarray(tuned.circle), np.asarray(plain.circle))
    np.testing.assert_array_equal(np.asarray(tuned.angle), np.asarray(plain.angle))
    p = _plan_jit(start, goal, planner=ZIGZAG)
    np.testing.assert_array_equal(np.asarray(_sample_jit(p, num_samples=num_samples).angle),
                                  np.asarray(_sample_jit.plain(p, num_samples=num_samples).angle))


@pytest.mark.slow
def test_a_planner_without_cpu_options_runs_plain_jit() -> None:
    """The options reassociate the graph planner's sums (its bits would change): it opts out."""
    start, goal = wj.random_pairs(300, key=3, n_circles=3, n_robots=3)
    planner = GraphPlanner(Wedge(3), 3)
    assert not planner.cpu_options and ZIGZAG.cpu_options
    plain = _paths_jit.plain(start, goal, num_samples=17, planner=planner)[0]
    public = wj.plan_paths(start, goal, 17, planner=planner)
    np.testing.assert_array_equal(np.asarray(public.circle), np.asarray(plain.circle))
    np.testing.assert_array_equal(np.asarray(public.angle), np.asarray(plain.angle))


@pytest.mark.slow
def test_traced_calls_run_as_plain_jit() -> None:
    """Inside a user's jit the kernel is inlined (options only apply to a top-level jit)."""
    start, goal = _pairs(64)
    kw = dict(num_samples=9, planner=ZIGZAG)
    inside = jax.jit(lambda s, g: _paths_jit(s, g, **kw)[0])(start, goal)
    np.testing.assert_array_equal(np.asarray(inside.angle),
                                  np.asarray(_paths_jit(start, goal, **kw)[0].angle))
    grads = jax.grad(lambda a: jnp.nansum(_paths_jit(
        Config(start.circle, a), goal, **kw)[0].angle))(start.angle)
    assert np.isfinite(np.asarray(grads)).all()


def test_attributes_reach_the_jitted_function() -> None:
    start, goal = _pairs(8)
    kw = dict(num_samples=5, planner=ZIGZAG)
    compiled = _paths_jit.lower(start, goal, **kw).compile()
    np.testing.assert_array_equal(np.asarray(compiled(start, goal)[0].angle),
                                  np.asarray(_paths_jit(start, goal, **kw)[0].angle))
    assert _paths_jit.__name__ == "_paths_jit"
    assert callable(_paths_jit.__wrapped__)


def test_unknown_option_falls_back(monkeypatch, fresh_options) -> None:
    monkeypatch.setattr(_jit, "CPU_OPTIONS", {"xla_cpu_no_such_option": True})
    assert _jit.compiler_options() is None


def test_environment_turns_options_off(monkeypatch, fresh_options) -> None:
    monkeypatch.setenv("WEDGEJAX_CPU_OPTIONS", "0")
    assert _jit.compiler_options() is None


# -- eager_jit -------------------------------------------------------------------------------------

def _edge_configs(k: int, n: int, dtype) -> Config:
    """64 configurations of k robots: random, at v, at the poles, near v, a NaN, a circle out of
    range and (k > 1) a collision."""
    rng = np.random.default_rng(10 * k + n)
    special = np.array([0, 0.5, 1e-6, 1 - 1e-6, 0.25, 1 / 3, 0.99989998, 1e-38], dtype)
    circle = rng.integers(0, n, (64, k)).astype(np.int32)
    angle = rng.random((64, k)).astype(dtype)
    angle[::3] = rng.choice(special, (len(angle[::3]), k))
    angle[5, 0], circle[7, 0] = np.nan, n
    if k > 1:
        angle[9], circle[9] = angle[9, 0], circle[9, 0]
    return Config.of(circle, angle)


def _bitwise_equal(a, b) -> None:
    for x, y in zip(jax.tree_util.tree_leaves(a), jax.tree_util.tree_leaves(b), strict=True):
        x, y = np.asarray(x), np.asarray(y)
        assert x.dtype == y.dtype and x.shape == y.shape
        np.testing.assert_array_equal(x.view(np.uint8) if x.dtype.kind == "f" else x,
                                      y.view(np.uint8) if y.dtype.kind == "f" else y)


def _eager_calls(cfg: Config, n: int):
    """(decorated function, arguments) of every function compiled on eager calls."""
    c, a = cfg.circle, cfg.angle
    ends = jnp.nan_to_num(a)
    calls = [(wj.status, (cfg, n)), (wj.collides, (cfg,)), (wj.separation, (cfg,)),
             (wj.vertex_distance, (a,)), (wj.config_distance, (cfg, cfg[::-1])),
             (wj.linear_min_separation, (c, ends, jnp.clip(ends + 0.01, 0, 1))),
             (wj.gamma_distance, (c[:, 0], a[:, 0], c[:, -1], a[:, -1]))]
    valid = np.asarray(wj.status(cfg, n)) == 0
    good = Config(c[valid], a[valid])
    half = len(good.angle) // 2
    paths = wj.plan_paths(good[:half], good[half:2 * half], 9, n)
    calls += [(wj.lift, (paths,)), (wj.is_regular, (paths,))]
    if n > 1:
        calls += [(node_point, (good, n)), (endpoint_kind, (good, n)),
                  (domain_of, (good[:half], good[half:2 * half], n))]
    return calls


@pytest.mark.slow
@pytest.mark.parametrize("k", [2, 3])
def test_eager_calls_are_bitwise_the_op_by_op_body(k: int) -> None:
    """Compiled eagerly, each function returns the bits its undecorated body gives op by op
    on JAX arrays. (On NumPy arrays the body ran some operations in NumPy, which keeps
    subnormals; compiled, XLA:CPU flushes them to zero as in every kernel.)"""
    cfg = _edge_configs(k, 3, jnp.result_type(float))
    for fun, args in _eager_calls(cfg, 3):
        with _jit.op_by_op():
            reference = fun(*args)
        _bitwise_equal(fun(*args), reference)


def _track_calls(dtype):
    """(decorated function, arguments) of the track functions compiled on eager calls: points
    of the lollipop T(1, 1), at its vertices, inside edges and at their ends."""
    from wedgejax import tracks

    track = tracks.junction(1, 1)
    rng = np.random.default_rng(3)
    lengths = np.asarray(track.lengths, dtype)
    e = rng.integers(0, len(lengths), (2, 64)).astype(np.int32)
    x = (rng.random((2, 64)) * lengths[e]).astype(dtype)
    x[:, ::4], x[:, 1::4] = 0, lengths[e[:, 1::4]]
    step = ((rng.random(64) - 0.5) * 0.8 * lengths.min()).astype(dtype)
    a, b = (jnp.asarray(v) for v in (e, x))
    return [(tracks.point_vertex, (track, a[0], b[0])),
            (tracks.track_distance, (track, a[0], b[0], a[1], b[1])),
            (tracks.config_track_distance, (track, a.T, b.T, a[::-1].T, b[::-1].T)),
            (tracks.move_along, (track, a[0], b[0], jnp.asarray(step),
                                 jnp.asarray(rng.integers(0, 5, 64), jnp.int32)))]


@pytest.mark.slow
def test_eager_track_calls_are_bitwise_the_op_by_op_body() -> None:
    for fun, args in _track_calls(jnp.result_type(float)):
        with _jit.op_by_op():
            reference = fun(*args)
        _bitwise_equal(fun(*args), reference)


@pytest.mark.slow
def test_eager_calls_in_float64_are_bitwise_the_op_by_op_body(x64) -> None:
    cfg = _edge_configs(2, 3, np.float64)
    for fun, args in _eager_calls(cfg, 3):
        with _jit.op_by_op():
            reference = fun(*args)
        _bitwise_equal(fun(*args), reference)


def test_eager_call_compiles_once_per_shape(caplog) -> None:
    cfg = _edge_configs(2, 3, jnp.result_type(float))
    shape = (11, 5, 2)                                        # a shape no other test uses
    one = Config.of(np.resize(cfg.circle, shape), np.resize(cfg.angle, shape))
    two = Config(one.circle[::-1], one.angle[::-1])
    wj.collides(one)
    with jax.log_compiles(True), caplog.at_level(logging.DEBUG):
        caplog.clear()
        np.testing.assert_array_equal(wj.collides(two), wj.collides.__wrapped__(two))
        compiled = [r.getMessage() for r in caplog.records if "Compiling" in r.getMessage()]
    assert not [m for m in compiled if "jit(collides)" in m], compiled


def test_traced_calls_inline_the_body() -> None:
    """Inside a user's jit the body is traced in place: no nested jit, the kernel unchanged."""
    cfg = _edge_configs(2, 3, jnp.result_type(float))
    jaxpr = jax.make_jaxpr(lambda c: wj.status(c, 3))(cfg)
    assert not [e for e in jaxpr.eqns if e.primitive.name in ("pjit", "jit")
                and "status" in str(e.params.get("name", ""))]
    np.testing.assert_array_equal(jax.jit(lambda c: wj.status(c, 3))(cfg), wj.status(cfg, 3))


def test_other_arguments_run_the_body_unchanged() -> None:
    """Python scalars, lists and arrays that jit would narrow are not compiled: the body runs
    as it is (so int64 circles past int32 are not wrapped to valid ones)."""
    assert not _jit._compilable({"x": 0.3}) and not _jit._compilable({"x": [0.3]})
    assert _jit._compilable({"x": np.float32([0.3])}) and _jit._compilable({"x": None})
    assert float(wj.vertex_distance(0.8)) == float(wj.vertex_distance.__wrapped__(0.8))
    big = Config(np.array([[2**32, 0]], np.int64), np.array([[0.2, 0.7]], np.float32))
    if not jax.config.jax_enable_x64:
        assert not _jit._compilable({"cfg": big})
    assert int(wj.status(big, 3)[0]) != wj.Status.OK
    assert int(wj.status(Config(big.circle % 2**32, big.angle), 3)[0]) == wj.Status.OK
    with pytest.raises(TypeError, match="Config"):
        wj.status("A=1:0.2,B=2:0.7")
