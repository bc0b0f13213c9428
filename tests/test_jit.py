"""The kernels' jit: XLA:CPU options that change speed, never results."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from wedgejax import _jit
from wedgejax._planner import _plan_jit, _plan_paths_jit, _sample_jit
from wedgejax._space import Config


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


@pytest.mark.parametrize("num_samples", [33, pytest.param(129, marks=pytest.mark.slow)])
def test_options_leave_paths_bitwise_equal(num_samples: int) -> None:
    start, goal = _pairs()
    kw = dict(num_samples=num_samples, n_circles=3, route="zigzag")
    tuned = _plan_paths_jit.jitted(start, goal, **kw)
    plain = _plan_paths_jit.plain(start, goal, **kw)
    assert np.isnan(np.asarray(tuned.angle)[:2]).all()           # the failure value
    np.testing.assert_array_equal(np.asarray(tuned.circle), np.asarray(plain.circle))
    np.testing.assert_array_equal(np.asarray(tuned.angle), np.asarray(plain.angle))
    p = _plan_jit(start, goal, n_circles=3, route="zigzag")
    np.testing.assert_array_equal(np.asarray(_sample_jit(p, num_samples=num_samples).angle),
                                  np.asarray(_sample_jit.plain(p, num_samples=num_samples).angle))


def test_traced_calls_run_as_plain_jit() -> None:
    """Inside a user's jit the kernel is inlined (options only apply to a top-level jit)."""
    start, goal = _pairs(64)
    kw = dict(num_samples=9, n_circles=3, route="zigzag")
    inside = jax.jit(lambda s, g: _plan_paths_jit(s, g, **kw))(start, goal)
    np.testing.assert_array_equal(np.asarray(inside.angle),
                                  np.asarray(_plan_paths_jit(start, goal, **kw).angle))
    grads = jax.grad(lambda a: jnp.nansum(_plan_paths_jit(
        Config(start.circle, a), goal, **kw).angle))(start.angle)
    assert np.isfinite(np.asarray(grads)).all()


def test_attributes_reach_the_jitted_function() -> None:
    from wedgejax._planner import _plan_paths_impl

    start, goal = _pairs(8)
    kw = dict(num_samples=5, n_circles=3, route="zigzag")
    compiled = _plan_paths_jit.lower(start, goal, **kw).compile()
    np.testing.assert_array_equal(np.asarray(compiled(start, goal).angle),
                                  np.asarray(_plan_paths_jit(start, goal, **kw).angle))
    assert _plan_paths_jit.__wrapped__ is _plan_paths_impl
    assert _plan_paths_jit.__name__ == "_plan_paths_impl"


def test_unknown_option_falls_back(monkeypatch, fresh_options) -> None:
    monkeypatch.setattr(_jit, "CPU_OPTIONS", {"xla_cpu_no_such_option": True})
    assert _jit.compiler_options() is None


def test_environment_turns_options_off(monkeypatch, fresh_options) -> None:
    monkeypatch.setenv("WEDGEJAX_CPU_OPTIONS", "0")
    assert _jit.compiler_options() is None
