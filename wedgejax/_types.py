"""Array shape annotations used across wedgejax (jaxtyping; checked at run time in the tests).

Conventions: the last axis of a configuration is the robot axis of size ``k`` (``k = 2`` for the
paper's planner: index 0 = robot A, 1 = robot B); ``S`` is the number of segments of a plan,
``K`` the number of samples along a path. A :class:`~wedgejax.Config` may hold JAX or NumPy
arrays (the analyzer keeps its results on the host).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, TypeVar

import numpy as np
from jaxtyping import Array, Bool, Float, Int
from jaxtyping import ArrayLike as _ArrayLike

__all__ = ["Array", "ArrayLike", "Bool", "Float", "Int", "Angles", "Circles", "Scalar", "Host",
           "Numeric", "no_type_check"]

ArrayLike = _ArrayLike | Sequence[Any]
"""Anything :func:`jax.numpy.asarray` takes: arrays, scalars and (nested) lists or tuples."""

Host = Array | np.ndarray
"""A JAX array or a NumPy array."""

Numeric = Array | np.ndarray | np.number | float | int
"""A JAX or NumPy array or a number (Python or NumPy), no lists: ``Float[Numeric, "*b"]``
takes a Python float as a 0-d float array, ``Int[Numeric, "*b"]`` a Python int."""

Angles = Float[Host, "*batch k"]
"""Angles θ ∈ [0, 1) of the k robots (fraction of a turn, counterclockwise)."""

Circles = Int[Host, "*batch k"]
"""Circle indices 0 … n-1 of the k robots (irrelevant for a robot at the vertex)."""

Scalar = Float[Array, "*batch"]

_F = TypeVar("_F", bound=Callable[..., Any])


def no_type_check(fn: _F) -> _F:
    """The identity, for an entry point that validates an argument's type itself (its documented
    error for a wrong type is part of its contract, and tested). jaxtyping's import hook, which
    the tests install, recognises the name and leaves such a function unchecked at run time;
    static checkers still see its full signature."""
    return fn
