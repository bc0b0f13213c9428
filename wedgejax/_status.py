"""One status model: the failure codes of every kernel, a message each, and an opt-in raise.

Kernels report failure as data: an int32 array of :class:`Status` codes next to their result,
0 where the result is valid. Under ``jit`` nothing can raise by default, so a caller reads the
code (``Status(code).message`` for a concrete one). With ``throw=True`` a kernel also raises at
run time, inside a user's ``jit`` too (:func:`error_if`), in the manner of diffrax's
``throw=`` option.
"""

from __future__ import annotations

import enum
import functools
from typing import ClassVar

import jax
import jax.numpy as jnp
import numpy as np

__all__ = ["Status", "error_if", "message"]


class Status(enum.IntEnum):
    """Failure codes shared by the planner, the retraction, refine and the analyzer.

    ``OK`` (0) means valid. The input codes 1–5 describe a configuration (checked in this
    order, the first failing check wins); 6–8 are outcomes of :func:`~wedgejax.refine`; 9
    marks a pair of k-robot configurations on one circle whose cyclic orders differ (no path
    joins them).
    Members are ints, so they compare with code arrays directly (``plan.status == Status.OK``).
    """

    OK = 0
    NAN = 1
    ANGLE_RANGE = 2
    CIRCLE_RANGE = 3
    COLLISION = 4
    DTYPE = 5
    MAX_STEPS = 6
    KEPT_INPUT = 7
    INVALID_INPUT = 8
    CYCLIC_ORDER = 9
    CONVERGED = 0                       # refine: the alias of OK (the objective stopped falling)
    MESSAGES: ClassVar[dict[int, str]]  # set below the class: ``{code: message}``

    @property
    def message(self) -> str:
        """A sentence saying what the code means."""
        return _MESSAGES[self]


_MESSAGES = {
    Status.OK: "valid",
    Status.NAN: "angle is NaN or infinite",
    Status.ANGLE_RANGE: "angle outside [0, 1) (angles are fractions of a turn)",
    Status.CIRCLE_RANGE: "circle index out of range",
    Status.COLLISION: "collision: two robots at the same point",
    Status.DTYPE: "circles must have an integer dtype and angles a float dtype",
    Status.MAX_STEPS: "refine stopped at max_steps",
    Status.KEPT_INPUT: "refine found no shorter collision-free path; the input is returned",
    Status.INVALID_INPUT: "refine input invalid (NaN, out of range, colliding, or a robot's "
                          "geodesic between two samples ambiguous: 1/2 long); the input is "
                          "returned",
    Status.CYCLIC_ORDER: "the robots' cyclic orders on the circle differ (different path "
                         "components of the configuration space: no collision-free path)",
}

Status.MESSAGES = {int(k): v for k, v in _MESSAGES.items()}
"""``{code: message}`` for every code (also ``Status(code).message``)."""


def message(code: int) -> str:
    """The message of one concrete code; an unknown code says so instead of raising."""
    try:
        return Status(int(code)).message
    except ValueError:
        return f"unknown status code {int(code)}"


def raise_on_failure(code, what: str) -> None:
    """Raise ``ValueError`` naming the first failing code of a concrete code array."""
    code = np.asarray(code)
    bad = np.flatnonzero(code.reshape(-1) != Status.OK)
    if len(bad):
        first = int(code.reshape(-1)[bad[0]])
        where = f" at flat batch index {bad[0]}" if code.ndim else ""
        raise ValueError(f"{what} failed{where}: {message(first)} (status {first}; "
                         f"{len(bad)} failing in total)")


def error_if(code: jax.Array, what: str) -> None:
    """Raise ``ValueError`` at run time if any entry of the traced ``code`` is not ``OK``.

    Works eagerly and inside ``jit``/``vmap`` (a host callback, as ``equinox.error_if`` does);
    under ``jit`` JAX re-raises it as its runtime error whose text holds this message.

    Args:
        code: int ``(*batch,)`` :class:`Status` codes.
        what: the operation named in the message, e.g. ``"plan"``.

    Raises:
        ValueError: (at run time) where some ``code != 0``.
    """
    jax.debug.callback(functools.partial(raise_on_failure, what=what), jnp.asarray(code))
