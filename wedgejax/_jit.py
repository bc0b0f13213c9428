"""``jit`` for the planner's kernels and the analyzer's planning and comparison stages:
``jax.jit`` plus XLA:CPU compiler options.

On CPU the kernels are compiled with XLA's loop emitters instead of its newer fusion emitters and
with 512-bit vectors preferred (:data:`CPU_OPTIONS`). The options change speed only: the paths
are bitwise equal with and without them (``tests/test_jit.py`` checks this; the measured speed-up
is on the Benchmarks page of the docs). They are used only where the default backend is CPU and
the installed XLA accepts them; ``WEDGEJAX_CPU_OPTIONS=0`` turns them off. Inside a user's
``jit``, ``vmap`` or ``grad`` a kernel runs as a plain ``jax.jit`` function, because compiler
options are allowed only on a top-level ``jit``.
"""

from __future__ import annotations

import contextlib
import functools
import inspect
import os
from collections.abc import Callable, Iterator
from typing import Any, ParamSpec, TypeVar

import jax
import numpy as np

__all__ = ["CPU_OPTIONS", "compiler_options", "eager_jit", "is_concrete", "jit", "op_by_op"]

CPU_OPTIONS: dict[str, Any] = {
    "xla_cpu_use_fusion_emitters": False,
    "xla_cpu_prefer_vector_width": 512,
}
"""XLA debug options for the kernels on CPU: loop emitters, 512-bit vectors preferred."""


@functools.cache
def compiler_options() -> dict[str, Any] | None:
    """The compiler options of the kernels in this process.

    Decided once per process, at the first kernel call (not at import, so that importing
    wedgejax does not initialize a backend), by compiling a one-line probe with them.

    Returns:
        A copy of :data:`CPU_OPTIONS` when the default backend is CPU, XLA compiles with them and
        ``WEDGEJAX_CPU_OPTIONS`` is not ``"0"``; otherwise None (plain ``jax.jit``).
    """
    if os.environ.get("WEDGEJAX_CPU_OPTIONS", "1") == "0" or jax.default_backend() != "cpu":
        return None
    try:
        jax.jit(lambda x: x + 1, compiler_options=CPU_OPTIONS).lower(np.float32(0)).compile()
    except Exception:                          # an XLA without these options, or another API
        return None
    return dict(CPU_OPTIONS)


def is_concrete(*trees) -> bool:
    """Whether the call is eager: no leaf of ``trees`` is a JAX tracer.

    Args:
        *trees: pytrees of arguments (arrays, Configs, Python scalars …).

    Returns:
        True outside ``jit``, ``vmap`` and ``grad`` (every leaf concrete), False when any leaf is
        traced.
    """
    return not any(isinstance(x, jax.core.Tracer) for x in jax.tree_util.tree_leaves(trees))


_P = ParamSpec("_P")
_R = TypeVar("_R")


def _is_array_container(x: Any) -> bool:
    return isinstance(x, (list, tuple, dict))


def _compilable(arguments: dict[str, Any]) -> bool:
    """Whether every argument leaf is a concrete array that ``jax.jit`` takes as it is.

    That is a NumPy or JAX array of a numeric dtype that JAX keeps (not, say, int64 with 64-bit
    mode off, which ``jit`` would narrow before the function could check it), held directly by
    the argument or by a pytree node such as :class:`~wedgejax.Config` (not by a list inside
    it). Python scalars are left out: eagerly, arithmetic on them is done in double precision.
    """
    for arg in arguments.values():
        for leaf in jax.tree_util.tree_leaves(arg, is_leaf=_is_array_container):
            if isinstance(leaf, jax.core.Tracer) or not isinstance(leaf, (np.ndarray, jax.Array)):
                return False
            dtype = np.dtype(leaf.dtype)
            if dtype.kind not in "biuf" or jax.dtypes.canonicalize_dtype(dtype) != dtype:
                return False
    return True


_OP_BY_OP = [False]


@contextlib.contextmanager
def op_by_op() -> Iterator[None]:
    """Within this context :func:`eager_jit` functions run their operations one by one, as if
    undecorated (the reference the compiled calls are tested against)."""
    previous, _OP_BY_OP[0] = _OP_BY_OP[0], True
    try:
        yield
    finally:
        _OP_BY_OP[0] = previous


def _hashable(x: Any) -> bool:
    try:
        hash(x)
    except TypeError:
        return False
    return True


def eager_jit(*, static_argnames: tuple[str, ...] = ()) -> Callable[[Callable[_P, _R]],
                                                                    Callable[_P, _R]]:
    """Compile the eager calls of a traceable function; trace it as it is everywhere else.

    Called with concrete arrays (:func:`_compilable`) the function runs as one ``jax.jit``
    dispatch, compiled once per shape, instead of one dispatch and one compilation per
    operation. Called with traced arguments, or with anything else (Python scalars, lists,
    objects it rejects with its own message), it runs as the undecorated function, so a kernel
    that calls it traces the same operations as before. Compiled, the result has the bits of
    the operations run one by one on JAX arrays (tested for every decorated function); on
    NumPy input every operation now runs in XLA, which flushes subnormals to zero on CPU as in
    every kernel.

    Args:
        static_argnames: the arguments that ``jax.jit`` treats as static (hashable Python
            values such as ``n_circles``).

    Returns:
        A decorator keeping the function's name, docstring and signature.
    """

    def decorate(fun: Callable[_P, _R]) -> Callable[_P, _R]:
        jitted = jax.jit(fun, static_argnames=static_argnames)
        signature = inspect.signature(fun)

        @functools.wraps(fun)
        def call(*args: _P.args, **kwargs: _P.kwargs) -> _R:
            if _OP_BY_OP[0]:
                return fun(*args, **kwargs)
            try:
                bound = signature.bind(*args, **kwargs).arguments
            except TypeError:                  # a wrong call: let the function say so
                return fun(*args, **kwargs)
            dynamic = {k: v for k, v in bound.items() if k not in static_argnames}
            static = [v for k, v in bound.items() if k in static_argnames]
            if _compilable(dynamic) and all(_hashable(v) for v in static):
                return jitted(*args, **kwargs)
            return fun(*args, **kwargs)

        return call

    return decorate


class _Kernel:
    """A function jitted with :func:`compiler_options` on its first concrete call.

    Called with traced arguments (inside a user's ``jit``, ``vmap`` or ``grad``) it runs as a
    plain ``jax.jit`` function: compiler options are only allowed on a top-level ``jit``.
    Attributes of the ``jax.jit`` object (``lower``, ``trace`` …) are forwarded to it.
    """

    def __init__(self, fun: Callable, kwargs: dict[str, Any]):
        self._fun, self._kwargs = fun, kwargs
        self._jitted: Any = None
        self.plain = jax.jit(fun, **kwargs)
        functools.update_wrapper(self, fun)

    @property
    def jitted(self):
        if self._jitted is None:
            options = compiler_options()
            self._jitted = self.plain if options is None else jax.jit(
                self._fun, compiler_options=options, **self._kwargs)
        return self._jitted

    def __call__(self, *args, **kwargs):
        return (self.jitted if is_concrete(args, kwargs) else self.plain)(*args, **kwargs)

    def __getattr__(self, name: str):
        if name.startswith("__") or name in ("_fun", "_kwargs", "_jitted", "plain"):
            raise AttributeError(name)
        return getattr(self.jitted, name)


def jit(fun: Callable | None = None, **kwargs) -> Any:
    """``jax.jit(fun, **kwargs)``, compiled with :func:`compiler_options` on eager calls.

    Usable as ``jit(fun, static_argnames=...)`` or as a decorator ``@jit(static_argnames=...)``.
    Called with concrete arguments the function runs compiled with the options; called with traced
    arguments (inside a user's transformation) it runs as ``jax.jit(fun, **kwargs)``. Attributes
    of the ``jax.jit`` object (``lower``, ``trace`` …) are forwarded.

    Args:
        fun: the function to compile; None returns a decorator.
        **kwargs: keyword arguments of ``jax.jit`` (``static_argnames``, ``donate_argnums`` …).

    Returns:
        The compiled callable (with ``fun``'s name, docstring and signature), or a decorator when
        ``fun`` is None.
    """
    if fun is None:
        return functools.partial(jit, **kwargs)
    return _Kernel(fun, kwargs)
