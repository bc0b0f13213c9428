"""Benchmark of the planner: wedgejax next to plain NumPy and a pure-Python loop.

    python experiments/bench_planner.py [--sizes 10000 100000 1000000] [--num-samples 129]
                                        [--python-pairs 1000] [--chunk 16384]

Times :func:`wedgejax.plan_paths` on N random pairs (uniform circles, uniform float32 angles)
in chunks of fixed size (:func:`wedgejax.plan_paths_chunked`: one compiled kernel,
memory bounded by one chunk), next to the NumPy implementation (``numpy_planner``, same
chunking) and the pure-Python per-pair loop (``python_planner``) on a subsample whose time per
pair is extrapolated to N (labelled as such). Prints pairs per second, compile time (first
call minus steady state), peak memory (tracemalloc for NumPy; ru_maxrss for the process), and
writes ``experiments/results/bench_planner.json``.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import resource
import sys
import time
import tracemalloc
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402
import numpy as np  # noqa: E402
import numpy_planner  # noqa: E402
import python_planner  # noqa: E402

from wedgejax import plan_paths, plan_paths_chunked  # noqa: E402
from wedgejax._space import Config  # noqa: E402

RESULTS = ROOT / "experiments" / "results"


def random_pairs(n: int, seed: int = 0, n_circles: int = 3) -> dict[str, np.ndarray]:
    """``n`` uniform random pairs: circles int32, angles float32 in [0, 1) (valid w.p. 1)."""
    rng = np.random.default_rng(seed)
    return {"sc": rng.integers(0, n_circles, (n, 2), dtype=np.int32),
            "sa": rng.random((n, 2), dtype=np.float32),
            "gc": rng.integers(0, n_circles, (n, 2), dtype=np.int32),
            "ga": rng.random((n, 2), dtype=np.float32)}


def as_configs(pairs: dict[str, np.ndarray], dtype=None) -> tuple[Config, Config]:
    def cast(a):
        return jnp.asarray(a if dtype is None else a.astype(dtype))
    return (Config(jnp.asarray(pairs["sc"]), cast(pairs["sa"])),
            Config(jnp.asarray(pairs["gc"]), cast(pairs["ga"])))


def maxrss_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def faults() -> int:
    return resource.getrusage(resource.RUSAGE_SELF).ru_minflt


def _drain(chunks) -> int:
    """Consume a stream of chunks (each already computed when yielded); return the pair count."""
    return sum(len(c[1] if isinstance(c, tuple) else c.angle) for c in chunks)


def _timed(run, repeats: int) -> dict:
    """First call and best of ``repeats`` further calls of ``run()``, with page-fault counts."""
    f0, t0 = faults(), time.perf_counter()
    run()
    first = time.perf_counter() - t0
    best, best_faults = float("inf"), 0
    for _ in range(repeats):
        f1, t1 = faults(), time.perf_counter()
        run()
        elapsed = time.perf_counter() - t1
        if elapsed < best:
            best, best_faults = elapsed, faults() - f1
    return {"first_s": first, "steady_s": best, "compile_s": max(first - best, 0.0),
            "first_faults": faults() - f0, "steady_faults": best_faults}


def bench_wedgejax(pairs, num_samples: int, chunk: int, repeats: int, dtype=None) -> dict:
    """wedgejax streamed in fixed-size chunks (one kernel, donated output buffers)."""
    start, goal = as_configs(pairs, dtype)
    n = len(pairs["sa"])

    def run():
        _drain(plan_paths_chunked(start, goal, num_samples, chunk=chunk, check=False))

    r = _timed(run, repeats)
    r.update(impl="wedgejax", mode=f"chunked ({min(chunk, n)} pairs)", pairs=n,
             num_samples=num_samples, pairs_per_s=n / r["steady_s"], maxrss_mib=maxrss_mib(),
             dtype=str(start.angle.dtype))
    return r


def bench_wedgejax_single(pairs, num_samples: int, repeats: int, dtype=None) -> dict:
    """One :func:`plan_paths` call on the whole batch (a fresh output array each call)."""
    start, goal = as_configs(pairs, dtype)
    n = len(pairs["sa"])

    def run():
        jax.block_until_ready(plan_paths(start, goal, num_samples, check=False))

    r = _timed(run, repeats)
    r.update(impl="wedgejax", mode="single call", pairs=n, num_samples=num_samples,
             pairs_per_s=n / r["steady_s"], maxrss_mib=maxrss_mib(),
             dtype=str(start.angle.dtype))
    return r


def bench_numpy(pairs, num_samples: int, chunk: int, dtype=np.float32) -> dict:
    """The NumPy planner streamed in the same chunks; peak memory by tracemalloc."""
    sa, ga = pairs["sa"].astype(dtype), pairs["ga"].astype(dtype)
    n = len(sa)
    tracemalloc.start()
    t0 = time.perf_counter()
    _drain(numpy_planner.plan_paths_chunks(pairs["sc"], sa, pairs["gc"], ga, num_samples,
                                           chunk=chunk))
    elapsed = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return {"impl": "numpy", "mode": f"chunked ({min(chunk, n)} pairs)", "pairs": n,
            "num_samples": num_samples, "steady_s": elapsed, "pairs_per_s": n / elapsed,
            "peak_traced_mib": peak / 2**20, "dtype": str(np.dtype(dtype))}


def bench_python(pairs, num_samples: int, subsample: int) -> dict:
    """The pure-Python loop on the first ``subsample`` pairs; per-pair time extrapolates."""
    m = min(subsample, len(pairs["sa"]))
    args = [pairs[k][:m].tolist() for k in ("sc", "sa", "gc", "ga")]
    t0 = time.perf_counter()
    python_planner.plan_paths(*args, num_samples)
    elapsed = time.perf_counter() - t0
    return {"impl": "python", "mode": f"per-pair loop, {m} pairs timed", "pairs": m,
            "num_samples": num_samples, "steady_s": elapsed, "pairs_per_s": m / elapsed,
            "dtype": "float64 (Python float)"}


def agreement(pairs, num_samples: int, m: int = 2000) -> dict:
    """Max |Δθ| mod 1 of wedgejax float32 against NumPy float32 and against Python (float64),
    and the number of circle mismatches where the robot is off v."""
    sub = {k: v[:m] for k, v in pairs.items()}
    start, goal = as_configs(sub)
    ref = plan_paths(start, goal, num_samples, check=False)
    wc, wa = np.asarray(ref.circle), np.asarray(ref.angle).astype(np.float64)
    nc, na = numpy_planner.plan_paths(sub["sc"], sub["sa"], sub["gc"], sub["ga"], num_samples)
    pc, pa = python_planner.plan_paths(*[sub[k].tolist() for k in ("sc", "sa", "gc", "ga")],
                                       num_samples)
    out = {}
    for name, c, a in (("numpy", nc, na), ("python", np.array(pc), np.array(pa))):
        d = np.abs(np.asarray(a, np.float64) - wa)
        off_v = (wa != 0) & (np.asarray(a) != 0)
        out[name] = {"max_angle_diff": float(np.max(np.minimum(d, 1 - d))),
                     "circle_mismatches_off_v": int(np.sum((c != wc) & off_v))}
    return out


def machine() -> dict:
    return {"platform": platform.platform(), "processor": platform.processor(),
            "cpus": os.cpu_count(), "python": platform.python_version(),
            "jax": jax.__version__, "numpy": np.__version__,
            "devices": [str(d) for d in jax.devices()],
            "date": datetime.datetime.now().isoformat(timespec="seconds"),
            "loadavg_1_5_15": os.getloadavg()}


def fmt_rate(x: float) -> str:
    return f"{x / 1e6:8.3f} M" if x >= 1e5 else f"{x / 1e3:8.2f} k"


def print_rows(rows) -> None:
    print(f"{'impl':9s} {'dtype':8s} {'mode':30s} {'N':>9s} {'K':>4s} {'pairs/s':>11s} "
          f"{'steady s':>9s} {'compile s':>9s} {'faults':>8s} {'memory':>16s}")
    for r in rows:
        mem = (f"{r['peak_traced_mib']:.0f} MiB traced" if "peak_traced_mib" in r
               else f"{r['maxrss_mib']:.0f} MiB maxrss" if "maxrss_mib" in r else "")
        compile_s = f"{r['compile_s']:9.2f}" if "compile_s" in r else " " * 9
        fl = f"{r['steady_faults']:8d}" if "steady_faults" in r else " " * 8
        print(f"{r['impl']:9s} {r['dtype'][:8]:8s} {r['mode'][:30]:30s} {r['pairs']:9d} "
              f"{r['num_samples']:4d} {fmt_rate(r['pairs_per_s']):>11s} {r['steady_s']:9.3f} "
              f"{compile_s} {fl} {mem:>16s}")


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[10**4, 10**5, 10**6])
    ap.add_argument("--num-samples", type=int, default=129)
    ap.add_argument("--python-pairs", type=int, default=1000)
    ap.add_argument("--chunk", type=int, default=16384)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", type=Path, default=RESULTS / "bench_planner.json")
    args = ap.parse_args(argv)
    k = args.num_samples
    rows = []
    for n in args.sizes:
        pairs = random_pairs(n)
        rows.append(bench_wedgejax(pairs, k, args.chunk, args.repeats))
        rows.append(bench_numpy(pairs, k, args.chunk))
    python_row = bench_python(random_pairs(args.python_pairs, seed=1), k, args.python_pairs)
    rows.append(python_row)
    print_rows(rows)
    big = max(args.sizes)
    wj = next(r for r in rows if r["impl"] == "wedgejax" and r["pairs"] == big)
    npy = next(r for r in rows if r["impl"] == "numpy" and r["pairs"] == big)
    check = agreement(random_pairs(2000, seed=2), k)
    print(f"agreement with wedgejax float32 on 2000 pairs: {check}")
    print(f"Python loop extrapolated to N = {big}: {big / python_row['pairs_per_s']:.0f} s")
    print(f"speed-up at N = {big}, K = {k}: wedgejax / NumPy = "
          f"{wj['pairs_per_s'] / npy['pairs_per_s']:.1f}x, wedgejax / Python = "
          f"{wj['pairs_per_s'] / python_row['pairs_per_s']:.0f}x")
    result = {"machine": machine(), "command": "python experiments/bench_planner.py "
              + " ".join(argv if argv is not None else sys.argv[1:]),
              "rows": rows, "agreement": check}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2))
    print(f"wrote {args.out}")
    return result


if __name__ == "__main__":
    main()
