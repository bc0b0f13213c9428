"""The vocabulary shared by the two-robot and the k-robot planners.

The five steps that label a plan's segments, the sample times t = j/(K − 1) along a path, the
names of the domains of continuity, and an angle in words (for the explanations). It sits below
both planners, so that each may use it without importing the other.
"""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np

from ._types import Array, Float

__all__ = ["PRELIMINARY", "FIRST", "MAIN", "THIRD", "FINAL", "STEP_NAMES", "DOMAIN_NAMES",
           "check_num_samples", "times", "describe_point"]

PRELIMINARY, FIRST, MAIN, THIRD, FINAL = range(5)
STEP_NAMES = ("preliminary", "first", "main", "third", "final")

DOMAIN_NAMES = ("U", "V", "W")
"""Names of the domains of continuity 0, 1, 2 (written U', V', W' in text)."""


def check_num_samples(num_samples: int) -> None:
    """Raise unless ``num_samples`` is an integer K ≥ 2 (TypeError, ValueError)."""
    if not isinstance(num_samples, int | np.integer) or isinstance(num_samples, bool):
        raise TypeError(f"num_samples must be an integer >= 2, got {num_samples!r}")
    if num_samples < 2:
        raise ValueError(f"num_samples must be >= 2, got {num_samples}")


def times(num_samples: int, dtype) -> Float[Array, " K"]:
    """The sampling parameters t = j/(num_samples − 1), j = 0 … num_samples − 1."""
    check_num_samples(num_samples)
    return jnp.linspace(0.0, 1.0, num_samples, dtype=dtype)


def describe_point(angle: float, digits: int = 6) -> str:
    """``"the vertex"``, ``"the pole"`` or ``"θ = 0.25"`` for an angle (a fraction of a turn).

    Args:
        angle: the angle; θ = 1 (v reached from above) is the vertex.
        digits: significant digits of a generic angle.

    Returns:
        The description.
    """
    angle = float(angle) % 1.0
    if angle == 0.0:
        return "the vertex"
    if angle == 0.5:
        return "the pole"
    for more in range(digits, 18):             # a point near v or the pole never reads as it
        text = f"{angle:.{more}g}"
        if float(text) not in (0.0, 0.5, 1.0):
            break
    return f"θ = {text}"
