"""``jit`` for the planner's kernels and the analyzer's planning and comparison stages:
``jax.jit`` plus XLA:CPU options.

Measured on the 2-core development machine (AVX-512, jax 0.10.2, ``plan_paths`` on 16,384
random pairs, the variants alternated in one process, 21 rounds): compiling with XLA's loop
emitters instead of its newer fusion emitters and with 512-bit vectors preferred ran the
kernel 1.1–1.4× faster at 33, 65 and 129 samples, in float32 and float64, with bitwise equal
paths (``tests/test_jit.py`` checks the equality). The options are used only where the default
backend is CPU and this XLA accepts them, and ``WEDGEJAX_CPU_OPTIONS=0`` turns them off.
"""

from __future__ import annotations

import functools
import os
from collections.abc import Callable
from typing import Any

import jax
import numpy as np

__all__ = ["CPU_OPTIONS", "compiler_options", "is_concrete", "jit"]

CPU_OPTIONS: dict[str, Any] = {
    "xla_cpu_use_fusion_emitters": False,
    "xla_cpu_prefer_vector_width": 512,
}
"""XLA debug options for the kernels on CPU (module docstring)."""


@functools.cache
def compiler_options() -> dict[str, Any] | None:
    """:data:`CPU_OPTIONS` if the default backend is CPU and XLA compiles with them, else None.

    Decided once per process, at the first kernel call (not at import, so that importing
    wedgejax does not initialize a backend).
    """
    if os.environ.get("WEDGEJAX_CPU_OPTIONS", "1") == "0" or jax.default_backend() != "cpu":
        return None
    try:
        jax.jit(lambda x: x + 1, compiler_options=CPU_OPTIONS).lower(np.float32(0)).compile()
    except Exception:                          # an XLA without these options, or another API
        return None
    return dict(CPU_OPTIONS)


def is_concrete(*trees) -> bool:
    """True when no leaf of ``trees`` is a tracer (an eager call, not inside jit/vmap/grad)."""
    return not any(isinstance(x, jax.core.Tracer) for x in jax.tree_util.tree_leaves(trees))


class _Kernel:
    """A function jitted with :func:`compiler_options` on its first concrete call.

    Called with traced arguments (inside a user's ``jit``, ``vmap`` or ``grad``) it runs as a
    plain ``jax.jit`` function: compiler options are only allowed on a top-level ``jit``.
    Attributes of the ``jax.jit`` object (``lower``, ``trace`` …) are forwarded to it.
    """

    def __init__(self, fun: Callable, kwargs: dict[str, Any]):
        self._fun, self._kwargs, self._jitted = fun, kwargs, None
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
    """``jax.jit(fun, **kwargs)`` compiled with :func:`compiler_options` (also a decorator:
    ``@jit(static_argnames=...)``)."""
    if fun is None:
        return functools.partial(jit, **kwargs)
    return _Kernel(fun, kwargs)
