"""The analyzer's static options: one frozen, hashable object, and the defaults it starts from."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

__all__ = ["AnalysisOptions", "DELTAS", "KAPPA", "NUM_SAMPLES", "CHUNK_SIZE", "AXIS_CIRCLES",
           "GENERIC", "JPOINT", "CROSS_CENTER", "PERTURB"]

DELTAS = (1e-3, 1e-4)
"""Default perturbation sizes δ (decreasing): the verdict compares the last two."""

KAPPA = 10.0
"""A discontinuity needs J(δ_2) ≥ κ·δ_2: well above the δ scale (and above rounding noise)."""

NUM_SAMPLES = 65
"""Default samples K per path for the analyzer's planner."""

CHUNK_SIZE = 512
"""Default pairs per chunk (padded to a multiple of the local device count). Chunks this small
keep every output buffer of a chunk under glibc's mmap threshold (32 MB) even when every
direction is planned (41 paths a pair), so no buffer is mapped afresh and page-faulted in on
every call."""

AXIS_CIRCLES = 2
"""Circles per robot for the axis moves (consecutive from a uniform one; n gives every circle)."""

GENERIC, JPOINT, CROSS_CENTER = 0, 1, 2
"""Kinds of an endpoint: not a node point, a j-point preimage (exactly one robot at v), a
cross-center preimage (different circles, α = β > 0)."""

PERTURB = {"both": (True, True), "start": (True, False), "goal": (False, True)}
"""Which endpoints (P_i, P_f) a perturbation moves, by name."""


def _is_int(x: Any) -> bool:
    return isinstance(x, int | np.integer) and not isinstance(x, bool)


@dataclasses.dataclass(frozen=True)
class AnalysisOptions:
    """Everything static about a measurement: hashable, so it can be a ``jit`` static argument.

    Attributes:
        deltas: the sizes δ, positive and decreasing (the verdict compares the last two).
        directions: random directions on top of the axis moves (:func:`make_directions`).
        axis_circles: circles per robot of the axis moves, 1 … ``n_circles``.
        n_circles: the number n of circles of Γ (at least 2).
        n_robots: the number k of robots (at least 1): the last axis of every Config. k = 2 is
            the paper's planner and its domains; any other k the planner and domains of
            :mod:`wedgejax.krobots`.
        num_samples: samples K per path of the default planner.
        chunk_size: pairs per chunk (at least 1).
        perturb: ``"both"``, ``"start"`` or ``"goal"``: which endpoints move.
        restricted: keep each perturbed pair inside its domain U', V', W'.
        kappa: the verdict's threshold κ of J(δ_2) ≥ κ·δ_2.
        adaptive: measure J(δ_2) first and J(δ_1) only where J(δ_2) ≥ κ·δ_2 / 2
            (:func:`~wedgejax.analysis.analyze_pairs`); the verdict is the same.

    Raises:
        ValueError: an entry out of its range (the message names it).
        TypeError: an integer entry of another type.
    """

    deltas: tuple[float, ...] = DELTAS
    directions: int = 4
    axis_circles: int = AXIS_CIRCLES
    n_circles: int = 3
    n_robots: int = 2
    num_samples: int = NUM_SAMPLES
    chunk_size: int = CHUNK_SIZE
    perturb: str = "both"
    restricted: bool = False
    kappa: float = KAPPA
    adaptive: bool = False

    def __post_init__(self) -> None:
        deltas = tuple(float(d) for d in np.atleast_1d(np.asarray(self.deltas, float)))
        if not deltas or any(not d > 0 for d in deltas) or list(deltas) != sorted(
                deltas, reverse=True) or len(set(deltas)) != len(deltas):
            raise ValueError(f"deltas must be positive and decreasing, got {self.deltas}")
        object.__setattr__(self, "deltas", deltas)
        for name in ("directions", "axis_circles", "n_circles", "n_robots", "num_samples",
                     "chunk_size"):
            if not _is_int(getattr(self, name)):
                raise TypeError(f"{name} must be an int, got {getattr(self, name)!r}")
            object.__setattr__(self, name, int(getattr(self, name)))
        if self.n_circles < 2:
            raise ValueError(f"the analyzer needs n_circles >= 2, got {self.n_circles}")
        if not 1 <= self.axis_circles <= self.n_circles:
            raise ValueError(f"axis_circles must be in 1 … {self.n_circles}, "
                             f"got {self.axis_circles}")
        for name, low in (("directions", 0), ("n_robots", 1), ("num_samples", 2),
                          ("chunk_size", 1)):
            if getattr(self, name) < low:
                raise ValueError(f"{name} must be >= {low}, got {getattr(self, name)}")
        if self.perturb not in PERTURB:
            raise ValueError(f"perturb must be one of {tuple(PERTURB)}, got {self.perturb!r}")
        if not float(self.kappa) > 0:
            raise ValueError(f"kappa must be positive, got {self.kappa}")
        object.__setattr__(self, "kappa", float(self.kappa))
        object.__setattr__(self, "restricted", bool(self.restricted))
        object.__setattr__(self, "adaptive", bool(self.adaptive))

    @property
    def mask(self) -> tuple[bool, bool]:
        """Which endpoints move, as ``(P_i, P_f)`` flags."""
        return PERTURB[self.perturb]

    @property
    def num_directions(self) -> int:
        """D, the directions of one pair: ``2·k·axis_circles·(endpoints moved) + directions``."""
        return 2 * self.n_robots * self.axis_circles * sum(self.mask) + self.directions

    def for_kernel(self) -> AnalysisOptions:
        """The options the kernel depends on, the others at their defaults (one compilation
        serves every δ, chunk size and verdict threshold)."""
        return AnalysisOptions(directions=self.directions, axis_circles=self.axis_circles,
                               n_circles=self.n_circles, n_robots=self.n_robots,
                               perturb=self.perturb, restricted=self.restricted)

    def replace(self, **changes: Any) -> AnalysisOptions:
        """A copy with ``changes`` (validated again)."""
        return dataclasses.replace(self, **changes)

    def to_json(self) -> dict[str, Any]:
        """The options as JSON values (the manifest of a checkpointed run).

        ``n_robots`` is left out when it is 2, so two-robot manifests are those of runs made
        before k robots were supported (and such a run resumes); any other k is listed, so a
        run is never resumed with another number of robots.
        """
        return {f.name: (list(v) if isinstance(v := getattr(self, f.name), tuple) else v)
                for f in dataclasses.fields(self)
                if not (f.name == "n_robots" and self.n_robots == 2)}
