"""Per-pair results of the analyzer and their summary statistics (mergeable, chunk by chunk)."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import Any

import jax
import numpy as np

from .._space import Config
from .._types import Array, ArrayLike, Bool, Float, Host, Int
from ._model import text
from ._options import CROSS_CENTER, DELTAS

__all__ = ["AnalysisResult", "Tally", "summarize"]


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class AnalysisResult:
    """Per-sample measurements of a batch of pairs (a pytree; leaves are host arrays).

    Attributes:
        start, goal: the pairs, Config ``(N, k)``.
        jump: float ``(N, len(deltas))`` J(δ) at each δ (NaN: an invalid pair, no direction
            left, NaN paths from the planner, or a size not measured).
        discontinuous: bool ``(N,)`` the verdict (:func:`~wedgejax.analysis.judge`).
        predicted: bool ``(N,)`` on the predicted set: a valid pair with a perturbed endpoint
            within δ_2 of the planner's declared jump set (``planner.jump_distance`` ≤ δ_2;
            for the default planners on n ≥ 2 circles, a robot within δ_2 of v: the grid's
            θ = 0 lines exactly).
        domain: int ``(N,)`` the planner's domain (``planner.domain``; n ≥ 2: 0 = U',
            1 = V', 2 = W').
        kind: int ``(N, 2)`` kind of P_i and P_f: GENERIC, JPOINT (exactly one robot at v),
            CROSS_CENTER (another node point of the planner: for the paper's planner a
            cross-center preimage, for the graph planner the preimage of a v-empty vertex
            of G).
        valid: bool ``(N,)`` a valid pair (not a skipped collision point).
        directions: int ``(N, len(deltas))`` directions counted (valid perturbed pairs).
        perturbed: bool ``(N, 2)`` which endpoints were perturbed.
        restricted: bool ``(N,)`` perturbations restricted to the pair's domain.
        measured: bool ``(N, len(deltas))`` the sizes at which J was measured (all, unless
            the measurement was adaptive).
        deltas: the sizes δ (static).
    """

    start: Config
    goal: Config
    jump: Float[Host, "N nd"]
    discontinuous: Bool[Host, " N"]
    predicted: Bool[Host, " N"]
    domain: Int[Host, " N"]
    kind: Int[Host, "N 2"]
    valid: Bool[Host, " N"]
    directions: Int[Host, "N nd"]
    perturbed: Bool[Host, "N 2"]
    restricted: Bool[Host, " N"]
    measured: Bool[Host, "N nd"]
    deltas: tuple[float, ...] = dataclasses.field(metadata={"static": True}, default=DELTAS)

    @property
    def size(self) -> int:
        """The number N of pairs."""
        return int(self.valid.shape[0])

    @property
    def ratio(self) -> Float[Array, "N nd"]:
        """J(δ)/δ at each δ."""
        return self.jump / np.asarray(self.deltas)

    def __getitem__(self, index) -> AnalysisResult:
        return jax.tree_util.tree_map(lambda x: x[index], self)

    @staticmethod
    def concatenate(results: Sequence[AnalysisResult]) -> AnalysisResult:
        """Join results measured with the same δ values.

        Raises:
            ValueError: the results have different δ values.
        """
        if len({r.deltas for r in results}) != 1:
            raise ValueError("results to concatenate must share their deltas")
        return jax.tree_util.tree_map(lambda *xs: np.concatenate(xs), *results)


def _fraction(num: int, den: int) -> float | None:
    return float(num / den) if den else None


def _max(x: ArrayLike) -> float | None:
    x = np.asarray(x)
    x = x[np.isfinite(x)]
    return float(x.max()) if x.size else None


def _max2(a: float | None, b: float | None) -> float | None:
    return b if a is None else a if b is None else max(a, b)


_COUNTS = ("samples", "discontinuous", "predicted", "true_positives", "unmeasured",
           "planner_failures", "removable_samples", "U_samples", "V_samples", "W_samples")


_EXAMPLES = 10
"""The most examples a merged tally keeps."""


@dataclasses.dataclass
class Tally:
    """The sums and maxima :func:`summarize` reports, mergeable: the tally of a concatenation
    is the merge of the tallies, so a run can be summarized chunk by chunk, exactly."""

    deltas: tuple[float, ...]
    counts: dict[str, int]
    maxima: dict[str, list[float | None]]
    measured: list[int]
    false_positives: list[str]
    false_negatives: list[str]

    @staticmethod
    def of(result: AnalysisResult, examples: int = 10) -> Tally:
        """The tally of one result, keeping up to ``examples`` false positives and negatives."""
        nd = len(result.deltas)
        finite = np.all(np.isfinite(result.jump) | ~result.measured, -1)
        generic = result.valid & ~result.restricted
        ok = generic & finite
        det, pred = result.discontinuous & ok, result.predicted & ok
        ratio = result.ratio

        def maxima(mask):
            return [_max(ratio[mask & result.measured[:, k], k]) for k in range(nd)]

        cross = ok & ~pred & np.any((result.kind == CROSS_CENTER) & result.perturbed, -1)
        counts = {"samples": ok.sum(), "discontinuous": det.sum(), "predicted": pred.sum(),
                  "true_positives": np.sum(det & pred),
                  "unmeasured": np.sum(generic & np.any(result.directions == 0, -1)),
                  "planner_failures": np.sum(generic & ~finite & np.all(result.directions > 0,
                                                                        -1)),
                  "removable_samples": cross.sum()}
        restricted = result.valid & result.restricted & finite
        max_ratio = {"removable": maxima(cross)}
        for d, name in enumerate("UVW"):
            mask = restricted & (result.domain == d)
            max_ratio[name] = maxima(mask)
            counts[f"{name}_samples"] = mask.sum()

        def texts(mask):
            return [f"P_i={text(result.start[int(i)])} P_f={text(result.goal[int(i)])}"
                    for i in np.flatnonzero(mask)[:examples]]

        return Tally(tuple(result.deltas), {k: int(counts[k]) for k in _COUNTS}, max_ratio,
                     [int(np.sum(ok & result.measured[:, k])) for k in range(nd)],
                     texts(det & ~pred), texts(pred & ~det))

    def merge(self, other: Tally) -> Tally:
        """The tally of both results (this one's examples first)."""
        if self.deltas != other.deltas:
            raise ValueError("tallies to merge must share their deltas")
        return Tally(self.deltas, {k: self.counts[k] + other.counts[k] for k in _COUNTS},
                     {k: [_max2(a, b) for a, b in zip(v, other.maxima[k], strict=True)]
                      for k, v in self.maxima.items()},
                     [a + b for a, b in zip(self.measured, other.measured, strict=True)],
                     (self.false_positives + other.false_positives)[:_EXAMPLES],
                     (self.false_negatives + other.false_negatives)[:_EXAMPLES])

    def summary(self, examples: int = 10) -> dict[str, Any]:
        """The summary dictionary (:func:`summarize`)."""
        c = self.counts
        out: dict[str, Any] = {k: c[k] for k in ("samples", "discontinuous", "predicted",
                                                 "true_positives")}
        out["precision"] = _fraction(c["true_positives"], c["discontinuous"])
        out["recall"] = _fraction(c["true_positives"], c["predicted"])
        for k in ("unmeasured", "planner_failures", "removable_samples"):
            out[k] = c[k]
        out["removable_max_ratio"] = self.maxima["removable"][-1]
        out["removable_max_ratio_by_delta"] = self.maxima["removable"]
        for name in "UVW":
            out[name] = self.maxima[name][-1]
            out[f"{name}_by_delta"] = self.maxima[name]
            out[f"{name}_samples"] = c[f"{name}_samples"]
        out["false_positives"] = self.false_positives[:examples]
        out["false_negatives"] = self.false_negatives[:examples]
        out["deltas"] = [float(d) for d in self.deltas]
        out["measured_by_delta"] = list(self.measured)
        return out


def summarize(result: AnalysisResult, examples: int = 10) -> dict[str, Any]:
    """Summary statistics of a result (the ``summary.json`` numbers).

    Over the valid samples with generic perturbations: ``samples``, ``discontinuous``,
    ``predicted``, ``precision`` and ``recall`` of the detected set against the predicted set
    (None where undefined), ``unmeasured`` (every perturbed pair skipped at some δ, as near
    (v, v)), ``planner_failures`` (NaN paths of a valid pair), and up to ``examples``
    ``false_positives`` / ``false_negatives`` as text. ``removable_max_ratio``: the largest
    J(δ_2)/δ_2 at cross-center preimages (a perturbed endpoint of that kind, off the predicted
    set; for k ≠ 2 robots the preimages of v-empty vertices). ``U``, ``V``, ``W``: the largest
    J(δ_2)/δ_2 of the restricted perturbations of pairs in that domain. ``*_by_delta`` give
    the same maxima at every δ, over the pairs measured at that δ; ``measured_by_delta``
    counts the samples measured at each δ.

    Args:
        result: the per-pair results.
        examples: the most false positives and negatives listed.

    Returns:
        The summary as a JSON-ready dictionary.
    """
    return Tally.of(result, examples).summary(examples)
