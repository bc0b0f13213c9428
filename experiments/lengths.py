"""Lengths of planned and refined paths against the shortest collision-free path.

For random valid pairs (P_i, P_f) on the wedge of 3 circles (deterministic seed) it measures the
travelled length |Δθ_A| + |Δθ_B| of

- the paper's zigzag plan and the shortest-route plan (``route="shortest"``), exactly;
- both plans sampled at K points and refined by :func:`wedgejax._refine.refine`;

and divides by the optimum from the graph search :func:`wedgejax._optimal.optimal_length` at
resolution R (never below the true optimum L*, at most 12/R above it). Prints a markdown table
of the ratios (median, 90th percentile, worst), writes ``experiments/results/lengths.json`` and
``figures/lengths_hist.png``.

    python experiments/lengths.py                 # 10⁴ pairs, R = 128, K = 129
    python experiments/lengths.py --pairs 500     # a quick look
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
from tqdm import tqdm

from wedgejax import Status, plan, plan_paths
from wedgejax._differentiable import plan_length
from wedgejax._optimal import discretization_bound, optimal_length
from wedgejax._refine import refine
from wedgejax._space import Config, status

ROOT = Path(__file__).resolve().parents[1]
ROUTES = ("zigzag", "shortest")
LABELS = {
    "zigzag": "zigzag plan",
    "shortest": "shortest-route plan",
    "refined zigzag": "zigzag, refined",
    "refined shortest": "shortest-route, refined",
}


def random_pairs(n: int, seed: int) -> tuple[Config, Config]:
    """n valid pairs: circles and angles uniform, invalid draws (collisions) rejected."""
    rng = np.random.default_rng(seed)
    starts, goals = [], []
    while sum(len(s) for s in starts) < n:
        c = rng.integers(0, 3, (2 * n, 2, 2)).astype(np.int32)
        a = rng.random((2 * n, 2, 2)).astype(np.float32)
        ok = (np.asarray(status(Config.of(c[:, 0], a[:, 0]))) == 0) \
            & (np.asarray(status(Config.of(c[:, 1], a[:, 1]))) == 0)
        starts.append((c[ok, 0], a[ok, 0]))
        goals.append((c[ok, 1], a[ok, 1]))

    def take(parts):
        c = np.concatenate([p[0] for p in parts])[:n]
        a = np.concatenate([p[1] for p in parts])[:n]
        return Config.of(c, a)

    return take(starts), take(goals)


def refine_all(start: Config, goal: Config, route: str, samples: int, steps: int,
               chunk: int) -> tuple[np.ndarray, np.ndarray]:
    """Refined lengths and statuses, in fixed-size chunks (one compilation)."""
    n = start.shape[0]
    lengths, codes = np.empty(n), np.empty(n, np.int32)
    for lo in tqdm(range(0, n, chunk), desc=f"refine {route}"):
        index = np.minimum(np.arange(lo, lo + chunk), n - 1)     # pad the last chunk
        paths = plan_paths(start[index], goal[index], samples, route=route)
        res = jax.block_until_ready(refine(paths, max_steps=steps))
        keep = slice(0, min(chunk, n - lo))
        lengths[lo:lo + chunk] = np.asarray(res.length)[keep]
        codes[lo:lo + chunk] = np.asarray(res.status)[keep]
    return lengths, codes


def summary(length: np.ndarray, optimum: np.ndarray) -> dict[str, float]:
    """Ratio statistics; ``min_excess`` = min(length − optimum) must stay ≥ −bound."""
    ratio = length / optimum
    return {
        "median": float(np.median(ratio)),
        "p90": float(np.quantile(ratio, 0.9)),
        "worst": float(np.max(ratio)),
        "best": float(np.min(ratio)),
        "mean": float(np.mean(ratio)),
        "within_1pct": float(np.mean(ratio <= 1.01)),
        "min_excess": float(np.min(length - optimum)),
    }


def figure(ratios: dict[str, np.ndarray], path: Path, resolution: int) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, cdf) = plt.subplots(1, 2, figsize=(11, 4.2))
    top = max(float(np.max(r)) for r in ratios.values())
    low = min(float(np.min(r)) for r in ratios.values())
    bins = np.geomspace(low * 0.98, top * 1.05, 80)
    for name, r in ratios.items():
        ax.hist(r, bins=bins, histtype="step", lw=1.6, label=LABELS[name])
        x = np.sort(r)
        cdf.plot(x, np.arange(1, len(x) + 1) / len(x), lw=1.6, label=LABELS[name])
    for a in (ax, cdf):
        a.set_xscale("log")
        a.axvline(1.0, color="k", lw=0.8, ls=":")
        a.set_xlabel(f"length / shortest collision-free length (grid search, R = {resolution})")
    ax.set_ylabel("pairs")
    cdf.set_ylabel("fraction of pairs")
    ax.legend(fontsize=8)
    n = len(next(iter(ratios.values())))
    fig.suptitle(f"Travelled length |Δθ_A| + |Δθ_B| over {n} random pairs (wedge of 3 circles)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=10_000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--resolution", type=int, default=128)
    parser.add_argument("--samples", type=int, default=129)
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--chunk", type=int, default=500)
    parser.add_argument("--json", type=Path, default=ROOT / "experiments/results/lengths.json")
    parser.add_argument("--figure", type=Path, default=ROOT / "figures/lengths_hist.png")
    args = parser.parse_args()

    timings: dict[str, float] = {}
    start, goal = random_pairs(args.pairs, args.seed)
    lengths: dict[str, np.ndarray] = {}
    codes: dict[str, dict[str, int]] = {}
    for route in ROUTES:
        t0 = time.perf_counter()
        lengths[route] = np.asarray(plan_length(plan(start, goal, route=route)), np.float64)
        timings[f"plan {route}"] = time.perf_counter() - t0
    for route in ROUTES:
        t0 = time.perf_counter()
        refined, code = refine_all(start, goal, route, args.samples, args.steps, args.chunk)
        timings[f"refine {route}"] = time.perf_counter() - t0
        lengths[f"refined {route}"] = refined
        codes[route] = {name: int(np.sum(code == value)) for name, value in
                        vars(Status).items() if name.isupper() and name != "MESSAGES"}
    t0 = time.perf_counter()
    upper = np.min(np.stack(list(lengths.values())), axis=0)
    optimum = optimal_length(start, goal, resolution=args.resolution, upper=upper,
                             progress=True)
    timings["optimum"] = time.perf_counter() - t0

    ratios = {name: lengths[name] / optimum for name in LABELS}
    stats = {name: summary(lengths[name], optimum) for name in LABELS}
    bound = discretization_bound(args.resolution)
    print(f"\n{args.pairs} random pairs (seed {args.seed}), optimum by graph search at "
          f"R = {args.resolution} (≥ L*, ≤ L* + {bound:.4f}); refined from K = {args.samples} "
          f"samples, ≤ {args.steps} Adam steps\n")
    print("| path | median | 90th pct | worst | within 1 % of optimum | min(length − optimum) |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, s in stats.items():
        print(f"| {LABELS[name]} | {s['median']:.3f} | {s['p90']:.3f} | {s['worst']:.3f} | "
              f"{100 * s['within_1pct']:.1f} % | {s['min_excess']:+.4f} |")
    print(f"\nmedian optimum {np.median(optimum):.4f}; refine status counts {codes}")
    print("timings [s]: " + ", ".join(f"{k} {v:.1f}" for k, v in timings.items()))

    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps({
        "pairs": args.pairs, "seed": args.seed, "resolution": args.resolution,
        "discretization_bound": bound, "samples": args.samples, "max_steps": args.steps,
        "ratio_to_optimum": stats,
        "optimum": {"median": float(np.median(optimum)), "min": float(np.min(optimum)),
                    "max": float(np.max(optimum))},
        "refine_status": codes, "timings_s": timings,
        "devices": [str(d) for d in jax.devices()], "jax": jax.__version__,
        "x64": bool(jnp.zeros(()).dtype == jnp.float64),
    }, indent=2))
    figure(ratios, args.figure, args.resolution)
    print(f"wrote {args.json} and {args.figure}")


if __name__ == "__main__":
    main()
