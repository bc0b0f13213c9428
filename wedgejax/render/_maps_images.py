"""The numbers the analyzer's maps show: a slice's per-sample arrays as images, their
display form (torus closed, max-pooled, widened; :func:`_display`), sample counts and log-log
slopes. numpy only."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..analysis import AnalysisResult

MAX_PIXELS = 320
"""Images wider than this are max-pooled for display, so one-sample lines (the vertex lines
θ = 0, the cross-centre diagonals) stay visible: a shown pixel is the largest jump, any
detection, the highest domain of its block."""


def slice_images(result: AnalysisResult, resolution: int, n_circles: int = 3
                 ) -> dict[str, np.ndarray]:
    """Per-sample arrays of a :func:`~wedgejax.analysis.slice_grid` result as images.

    Args:
        result: the analysis of the slice's nR · nR starts, in the grid's order.
        resolution: R, samples per square side.
        n_circles: n.

    Returns:
        ``jump`` (J at the smallest δ, NaN at skipped points), ``detected``, ``predicted``
        (bool) and ``domain`` (float, NaN at skipped points), each ``(nR, nR)``; row = θ_B,
        column = θ_A.

    Raises:
        ValueError: ``result`` does not have (nR)² samples.
    """
    side = int(n_circles) * int(resolution)
    if result.size != side * side:
        raise ValueError(f"a slice of n={n_circles}, R={resolution} has {side * side} samples, "
                         f"got {result.size}")
    valid = np.asarray(result.valid)

    def image(x, fill):
        return np.where(valid, x, fill).reshape(side, side)

    return {"jump": image(np.asarray(result.jump)[:, -1], np.nan),
            "detected": image(np.asarray(result.discontinuous), False),
            "predicted": image(np.asarray(result.predicted), False),
            "domain": image(np.asarray(result.domain).astype(float), np.nan)}


def _display(image: np.ndarray, n: int, grow: int = 0, max_pixels: int = MAX_PIXELS
             ) -> tuple[np.ndarray, tuple[float, float, float, float]]:
    """A square image ready for ``imshow``: torus closed, max-pooled, widened; with its extent.

    θ = 1 is v again, so row and column 0 (a robot at v) are repeated after the last ones. The
    image is max-pooled by f = ⌈side / max_pixels⌉ (blocks centred on the samples θ = 0 when f
    divides R) and then dilated ``grow`` times by a 3×3 maximum. NaN only where all is NaN.
    """
    side = image.shape[0]
    x = np.asarray(image, float)
    x = np.where(np.isnan(x), -np.inf, x)
    x = np.concatenate([x, x[:1]], 0)
    x = np.concatenate([x, x[:, :1]], 1)
    f = -(-side // max_pixels)
    lead = f // 2
    pad = -(side + 1 + lead) % f
    x = np.pad(x, ((lead, pad), (lead, pad)), constant_values=-np.inf)
    m = x.shape[0] // f
    x = x.reshape(m, f, m, f).max(axis=(1, 3))
    for _ in range(grow):
        p = np.pad(x, 1, constant_values=-np.inf)
        x = np.max([p[1 + a: 1 + a + m, 1 + b: 1 + b + m]
                    for a in (-1, 0, 1) for b in (-1, 0, 1)], axis=0)
    unit = n / side
    lo = (-lead - 0.5) * unit
    hi = lo + m * f * unit
    return np.where(np.isneginf(x), np.nan, x), (lo, hi, lo, hi)


def _counts(images: Mapping[str, np.ndarray]) -> dict[str, int]:
    det, pred = images["detected"], images["predicted"]
    return {"detected": int(det.sum()), "predicted": int(pred.sum()),
            "detected_not_predicted": int((det & ~pred).sum()),
            "predicted_not_detected": int((pred & ~det).sum())}


def _slope(deltas: np.ndarray, jumps: np.ndarray) -> float:
    """Log-log slope of J(δ) between the two smallest δ (1: continuous, 0: a jump).

    A path that does not move at the smallest δ (J = 0) has slope +inf (continuous); NaN where
    J is NaN.
    """
    if jumps[-1] == 0:
        return math.inf
    with np.errstate(divide="ignore"):
        return float(np.log(jumps[-2] / jumps[-1]) / np.log(deltas[-2] / deltas[-1]))
