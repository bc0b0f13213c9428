"""Array shape annotations used across wedgejax (documentation only, not checked at runtime).

Conventions: the last axis of size 2 is the robot axis (index 0 = robot A, 1 = robot B);
``S`` is the number of segments of a plan, ``K`` the number of samples along a path.
"""

from __future__ import annotations

from jaxtyping import Array, ArrayLike, Bool, Float, Int

__all__ = ["Array", "ArrayLike", "Bool", "Float", "Int", "Angles", "Circles", "Scalar"]

Angles = Float[Array, "*batch 2"]
"""Angles θ ∈ [0, 1) of robots A and B (fraction of a turn, counterclockwise)."""

Circles = Int[Array, "*batch 2"]
"""Circle indices 0 … n-1 of robots A and B (irrelevant for a robot at the vertex)."""

Scalar = Float[Array, "*batch"]
