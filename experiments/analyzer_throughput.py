"""The analyzer's throughput on random pairs against plain planning, in one process.

    python experiments/analyzer_throughput.py OUT_DIR [--pairs 65536] [--repeats 3]
        [--robots 2 3] [--measure auto|exact|sampled]

For k = 2 and k = 3 robots (the default planners on three circles) it measures, on the same
random pairs (``wedgejax.analysis.random_pairs``, seed 0), after one untimed call that
compiles:

- the analyzer at the main job's settings (``analyze_pairs(..., adaptive=True)``, both
  endpoints perturbed, the default measure, chunks of 512 pairs): pairs per second;
- ``plan_paths(num_samples=65)`` (the analyzer's K) on the same pairs: pairs per second;
- their ratio; and, for k = 3, ``plan_paths`` at 10⁶ pairs × 129 samples;
- where the analyzer's time goes: the four stages of its kernel on one chunk of random pairs
  at δ₂ (``wedgejax.analysis._kernel``: the moved pairs, their plans, cutting each plan and
  its base plan into common intervals, the distances and the verdict), timed one by one
  (best and median of 20 calls), with the number of rows a chunk plans.

It prints a table and writes ``analyzer_throughput.json`` into OUT_DIR, which must be a new or
empty folder (it never writes over existing files). Each figure is the median and the minimum
of ``--repeats`` timed calls: on a shared machine quote both.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time

import jax
import numpy as np

import wedgejax as wj
from wedgejax.analysis import analyze_pairs, random_pairs
from wedgejax.analysis._measure import resolve_measure


def _timed(fn, repeats: int) -> list[float]:
    jax.block_until_ready(fn())                      # compile, warm the buffers
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        jax.block_until_ready(fn())
        times.append(time.perf_counter() - t0)
    return times


def _rates(num: int, times: list[float]) -> dict[str, float]:
    return {"median": num / statistics.median(times), "min_time_rate": num / min(times)}


def stage_times(k: int, repeats: int = 20) -> dict:
    """The exact measure's kernel stage by stage on one chunk of random pairs at δ₂ (ms)."""
    from wedgejax.analysis import AnalysisOptions
    from wedgejax.analysis import _kernel as kernel
    from wedgejax.analysis._exact import Columns
    from wedgejax.analysis._runner import RESERVE_PAIRS
    from wedgejax.analysis._seed import key_of

    planner = wj.default_planner(wj.Wedge(3), k)
    opts = AnalysisOptions(planner=planner, adaptive=True).replace(n_robots=k)
    fn, used = resolve_measure(opts, None)
    opts = opts.for_kernel()
    size = opts.chunk_size
    start, goal = random_pairs(size, 0, n_robots=k)
    start, goal = (wj.Config(jax.numpy.asarray(c.circle), jax.numpy.asarray(c.angle))
                   for c in (start, goal))
    deltas = jax.numpy.asarray(opts.deltas)
    smallest = (len(opts.deltas) - 1,)
    layout = kernel.Layout(1, max(1, size // RESERVE_PAIRS), (0,))   # the runner's first one
    planned = jax.numpy.asarray(smallest, jax.numpy.int32)
    index = jax.numpy.arange(size, dtype=jax.numpy.uint32)

    def perturb():                     # as kernel.chunk runs it: the draw, then the moves
        dirs = kernel._directions_jit(index, key_of(1),
                                      **kernel._direction_options(opts, start.angle.dtype))
        return kernel._perturb_jit(start, goal, index, key_of(1), deltas, None,
                                   opts=kernel._perturb_options(opts), layout=layout,
                                   planned=planned, dirs=dirs)

    rows = perturb()
    plan_fn = kernel._jitted(fn)

    def plan():
        return plan_fn(rows.starts, rows.goals)

    tables = plan()
    out = {"k": k, "measure": used, "pairs": size, "rows": int(rows.starts.shape[0])}
    stages = [("perturb", perturb), ("plan", plan)]
    if isinstance(tables, Columns):
        def align():
            return kernel._align_jit(tables, rows.base)

        aligned = align()
        stages.append(("align", align))
    else:
        aligned = tables

    def compare():
        return kernel._compare_jit(start, goal, aligned, rows, deltas, opts=opts)

    stages.append(("compare", compare))
    for name, fn_ in stages:
        times = _timed(fn_, repeats)
        out[name + "_ms"] = {"median": 1e3 * statistics.median(times), "min": 1e3 * min(times)}
    return out


def measure(k: int, pairs: int, repeats: int, how: str = "auto") -> dict:
    planner = wj.default_planner(wj.Wedge(3), k)
    start, goal = random_pairs(pairs, 0, n_robots=k)
    start, goal = (wj.Config(np.asarray(c.circle), np.asarray(c.angle)) for c in (start, goal))
    _, used = resolve_measure(wj.analysis.AnalysisOptions(planner=planner, measure=how), None)

    def analyzer():
        return analyze_pairs(start, goal, key=1, adaptive=True, planner=planner,
                             measure=how).jump

    def paths():
        return wj.plan_paths(start, goal, 65, planner=planner, check=False).angle

    out = {"k": k, "pairs": pairs, "measure": used,
           "analyzer_pairs_per_s": _rates(pairs, _timed(analyzer, repeats)),
           "plan_paths_65_pairs_per_s": _rates(pairs, _timed(paths, repeats))}
    out["ratio"] = (out["analyzer_pairs_per_s"]["median"]
                    / out["plan_paths_65_pairs_per_s"]["median"])
    if k == 3:
        big_s, big_g = random_pairs(10**6, 1, n_robots=k)

        def big():
            return wj.plan_paths(big_s, big_g, 129, planner=planner, check=False).angle

        out["plan_paths_1e6x129_pairs_per_s"] = _rates(10**6, _timed(big, repeats))
    out["stages"] = stage_times(k)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out", help="a new or empty folder for analyzer_throughput.json")
    parser.add_argument("--pairs", type=int, default=65536)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--robots", type=int, nargs="+", default=[2, 3])
    parser.add_argument("--measure", choices=("auto", "exact", "sampled"), default="auto",
                        help="the analyzer's jump measure")
    args = parser.parse_args()
    if os.path.exists(args.out) and os.listdir(args.out):
        parser.error(f"{args.out} is not empty: name a new folder")
    os.makedirs(args.out, exist_ok=True)
    results = {"backend": jax.default_backend(), "devices": len(jax.devices()),
               "cpus": os.cpu_count(), "loadavg_before": os.getloadavg(),
               "runs": [measure(k, args.pairs, args.repeats, args.measure)
                        for k in args.robots]}
    results["loadavg_after"] = os.getloadavg()
    for r in results["runs"]:
        line = (f"k={r['k']} ({r['measure']}): analyzer {r['analyzer_pairs_per_s']['median']:,.0f}"
                f" pairs/s (best {r['analyzer_pairs_per_s']['min_time_rate']:,.0f}), "
                f"plan_paths(K=65) {r['plan_paths_65_pairs_per_s']['median']:,.0f} pairs/s, "
                f"ratio {r['ratio']:.3f}")
        if "plan_paths_1e6x129_pairs_per_s" in r:
            line += (f"; plan_paths 10⁶ × 129: "
                     f"{r['plan_paths_1e6x129_pairs_per_s']['median']:,.0f} pairs/s")
        print(line)
        st = r["stages"]
        parts = ", ".join(f"{name} {st[name + '_ms']['min']:.2f}/{st[name + '_ms']['median']:.2f}"
                          for name in ("perturb", "plan", "align", "compare")
                          if name + "_ms" in st)
        print(f"  one chunk of {st['pairs']} pairs at δ₂ ({st['rows']} rows), ms best/median: "
              f"{parts}")
    path = os.path.join(args.out, "analyzer_throughput.json")
    with open(path, "x", encoding="utf-8") as fh:
        json.dump(results, fh, indent=1)
    print(f"written {path}")


if __name__ == "__main__":
    main()
