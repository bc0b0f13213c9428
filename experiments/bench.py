"""Performance benchmark of wedgejax: one command, every number on the same inputs.

    python experiments/bench.py                    # full run (about 10 minutes on 2 cores)
    python experiments/bench.py --quick            # N = 5·10⁴ only, smaller side runs
    python experiments/bench.py --out out/bench    # the output folder (this is the default)

Measures, and writes to ``bench.json`` (machine, versions, date, load), ``bench.png`` and
``bench_history.jsonl`` in the output folder (never over a file tracked by git):

- ``plan_paths`` throughput (pairs/s) at N = 10⁴, 10⁵, 10⁶ and K = 33, 129, 513 samples:
  wedgejax float32, wedgejax float64 (a subprocess with ``JAX_ENABLE_X64=1``), the NumPy
  implementation, the pure-Python loop (10⁴ pairs); wedgejax and NumPy stream fixed chunks
  of about 17 MB of output per array (:func:`wedgejax.plan_paths_chunked`), and all
  are checked to give the same paths (max |Δθ| mod 1; circles equal where the robot is off v);
- compile time of each public entry point (first call minus steady state, fresh process), and
  the time to the first plan of a fresh process with JAX's persistent compilation cache warm;
- peak memory streaming 10⁷ pairs through the chunked API, next to 10⁶ (bounded: the same);
- the analyzer's throughput (pairs/s) at its defaults, adaptive and full measurement, on one
  CPU device and sharded over two in one process; and the job (``run_analysis``) on one process
  and on two local processes joined by ``jax.distributed``, each after a warm-up run; all with
  :func:`wedgejax.keep_buffers_in_heap` as ``wedgejax analyze`` runs, and one row without it;
- k robots: ``plan_paths`` of k = 3 robots on n = 3 circles (10⁶ pairs × 129 samples; the
  kernel and the timing of :mod:`wedgejax.krobots.bench`);
- the machine's memory-write bandwidth floor (``ndarray.fill`` on touched memory, 1 and 2
  threads) and the ratio of wedgejax's output rate (2 × (int32 + float32) per sample) to it.

The last printed line is the headline: wedgejax / NumPy at N = 10⁶, 129 samples.

    python experiments/bench.py --krobots-only --krobots-pairs 10000 --out /tmp/bench-k
                                                   # the k-robot row alone (krobots.json)
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from bench_planner import (
    ROOT,
    bench_numpy,
    bench_python,
    bench_wedgejax,
    machine,
    maxrss_mib,
    random_pairs,
)

from wedgejax import default_chunk

SIZES, SAMPLES = (10**4, 10**5, 10**6), (33, 129, 513)
ENTRY_POINTS = ("plan", "plan_paths", "sample", "domain", "path_at")
HEADLINE = (10**6, 129)
KROBOTS = {"n_circles": 3, "n_robots": 3, "pairs": 10**6, "num_samples": 129}
"""The k-robot row: k = 3 robots on n = 3 circles."""


def bench_krobots(pairs: int, num_samples: int = 129, repeats: int = 3) -> dict:
    """The k-robot row: compile time and pairs/s of ``plan_paths`` for k = 3, n = 3
    (:func:`wedgejax.krobots.bench.bench`, the kernel the top-level ``plan_paths`` runs)."""
    from wedgejax.krobots.bench import bench

    n, k = KROBOTS["n_circles"], KROBOTS["n_robots"]
    out = bench(n, k, pairs, num_samples, repeats)
    return {"impl": "wedgejax", "robots": k, "circles": n, "pairs": pairs,
            "num_samples": num_samples, **out}


# -- subprocess workers (fresh interpreters: float64 mode, cold compiles, caches, devices) --------

def _worker(task: str, arg: dict) -> dict:
    import jax
    import jax.numpy as jnp
    import numpy as np

    from wedgejax import plan_paths_chunked
    from wedgejax._space import Config

    if task == "float64":
        rows = []
        for n in arg["sizes"]:
            pairs = random_pairs(n)
            for k in arg["samples"]:
                rows.append(bench_wedgejax(pairs, k, default_chunk(k), arg["repeats"],
                                           dtype=np.float64))
        pairs = {k: v[:arg["python_pairs"]] for k, v in random_pairs(arg["check_pairs"]).items()}
        start, goal = (Config(jnp.asarray(pairs[c]), jnp.asarray(pairs[a], jnp.float64))
                       for c, a in (("sc", "sa"), ("gc", "ga")))
        for k in arg["samples"]:
            out = next(plan_paths_chunked(start, goal, k, chunk=len(pairs["sa"]), check=False))
            np.savez(Path(arg["dump"]) / f"f64_{k}.npz", circle=out.circle, angle=out.angle)
        return {"rows": rows, "x64": bool(jax.config.jax_enable_x64)}
    if task == "compile":
        return _compile_times(arg["pairs"], arg["num_samples"])
    if task == "first_plan":
        if arg.get("cache_dir"):
            jax.config.update("jax_compilation_cache_dir", arg["cache_dir"])
            jax.config.update("jax_persistent_cache_min_compile_time_secs", 0)
            jax.config.update("jax_persistent_cache_min_entry_size_bytes", 0)
        pairs = random_pairs(arg["pairs"])
        from wedgejax import plan_paths
        start, goal = (Config(jnp.asarray(pairs[c]), jnp.asarray(pairs[a]))
                       for c, a in (("sc", "sa"), ("gc", "ga")))
        t0 = time.perf_counter()
        jax.block_until_ready(plan_paths(start, goal, arg["num_samples"]))
        return {"first_plan_s": time.perf_counter() - t0}
    if task == "memory":
        pairs = random_pairs(arg["pairs"])
        start, goal = (Config(jnp.asarray(pairs[c]), jnp.asarray(pairs[a]))
                       for c, a in (("sc", "sa"), ("gc", "ga")))
        next(plan_paths_chunked(start, goal, arg["num_samples"], chunk=arg["chunk"],
                                check=False))                 # compile
        before, peak = rss_mib(), 0.0
        t0, checksum, invalid = time.perf_counter(), 0.0, 0
        for c in plan_paths_chunked(start, goal, arg["num_samples"], chunk=arg["chunk"],
                                    check=False):
            last = c.angle[:, -1, 0]                        # touch every chunk
            checksum += float(np.nansum(last))
            invalid += int(np.isnan(last).sum())            # random collisions: NaN paths
            peak = max(peak, rss_mib())
        seconds = time.perf_counter() - t0
        inputs = sum(x.nbytes for x in pairs.values()) / 2**20
        return {"pairs": arg["pairs"], "input_numpy_mib": inputs, "rss_before_mib": before,
                "rss_peak_streaming_mib": peak, "streaming_overhead_mib": peak - before,
                "maxrss_mib": maxrss_mib(), "seconds": seconds,
                "pairs_per_s": arg["pairs"] / seconds, "checksum": checksum,
                "invalid_pairs": invalid}
    if task == "analyzer":
        from wedgejax import keep_buffers_in_heap
        from wedgejax.analysis import analyze_pairs
        if arg.get("heap", True):                          # as ``wedgejax analyze`` does
            keep_buffers_in_heap()
        pairs = random_pairs(arg["pairs"], seed=3)
        start, goal = (Config(jnp.asarray(pairs[c]), jnp.asarray(pairs[a]))
                       for c, a in (("sc", "sa"), ("gc", "ga")))
        t0 = time.perf_counter()
        analyze_pairs(start, goal, adaptive=arg["adaptive"])
        first = time.perf_counter() - t0
        steady = float("inf")
        for _ in range(3):                                 # best of three steady runs
            t0 = time.perf_counter()
            result = analyze_pairs(start, goal, adaptive=arg["adaptive"])
            steady = min(steady, time.perf_counter() - t0)
        return {"devices": len(jax.devices()), "adaptive": arg["adaptive"],
                "heap": arg.get("heap", True), "pairs": arg["pairs"], "first_s": first,
                "steady_s": steady, "pairs_per_s": arg["pairs"] / steady,
                "discontinuous": int(np.sum(np.asarray(result.discontinuous)))}
    if task == "analyzer_job":
        return _analyzer_job(arg)
    raise ValueError(f"unknown worker task {task!r}")


def _analyzer_job(arg: dict) -> dict:
    """``run_analysis`` of ``pairs`` random pairs (no slices, no targeted groups) on this
    process, or on ``processes`` joined through ``coordinator``; after a warm-up run."""
    import jax

    from wedgejax import keep_buffers_in_heap
    from wedgejax.analysis import _distributed, run_analysis

    keep_buffers_in_heap()                                  # as ``wedgejax analyze`` does
    if arg["processes"] > 1:
        _distributed.initialize(arg["coordinator"], arg["processes"], arg["id"])
    small = dict(resolution=1, targeted=0, node_slice=False, progress=False)
    run_analysis(Path(arg["out"]) / "warm", pairs=arg["warm"], **small)
    run = run_analysis(Path(arg["out"]) / "timed", pairs=arg["pairs"], **small)
    if run.summary is None:
        return {}
    t = run.summary["timings"]
    return {"processes": jax.process_count(), "devices": len(jax.devices()),
            "pairs": arg["pairs"], "measured_s": t["measured"],
            "pairs_per_s": arg["pairs"] / t["measured"],
            "discontinuous": run.summary["discontinuous"]}


def analyzer_processes(pairs: int, processes: int, folder: Path) -> dict:
    """:func:`_analyzer_job` on ``processes`` local processes (127.0.0.1, a free port)."""
    import socket

    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    out = tempfile.mkdtemp(prefix=f"analyzer-{processes}-", dir=folder)
    procs = [subprocess.Popen(
        [sys.executable, __file__, "--worker", "analyzer_job", json.dumps(
            {"pairs": pairs, "warm": 4096, "processes": processes, "id": i, "out": out,
             "coordinator": f"127.0.0.1:{port}"})], stdout=subprocess.PIPE,
        stderr=subprocess.PIPE, text=True) for i in range(processes)]
    try:
        outputs = [p.communicate(timeout=1800) for p in procs]
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
    for p, (_, err) in zip(procs, outputs, strict=True):
        if p.returncode != 0:
            raise RuntimeError(f"analyzer_job failed:\n{err[-4000:]}")
    return json.loads(outputs[0][0].strip().splitlines()[-1])


def _targets(folder: Path) -> dict[str, Path]:
    """The output files in ``folder``; refuses to replace a file tracked by git."""
    paths = {"json": folder / "bench.json", "figure": folder / "bench.png",
             "history": folder / "bench_history.jsonl"}
    tracked = subprocess.run(["git", "-C", str(ROOT), "ls-files", "--full-name", "--",
                              *map(str, paths.values())], capture_output=True, text=True,
                             check=False).stdout.split()
    if tracked:
        raise SystemExit(f"bench.py: {folder} holds files tracked by git ({', '.join(tracked)}):"
                         " name another --out")
    return paths


def rss_mib() -> float:
    """Current resident set size of this process (Linux /proc)."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def _compile_times(n: int, num_samples: int) -> dict:
    """First call minus best steady call of each public entry point (fresh process)."""
    import jax
    import jax.numpy as jnp

    from wedgejax import planners as _planner
    from wedgejax._space import Config

    pairs = random_pairs(n)
    start, goal = (Config(jnp.asarray(pairs[c]), jnp.asarray(pairs[a]))
                   for c, a in (("sc", "sa"), ("gc", "ga")))
    plan = []                                        # filled by the first call of plan()

    def plan_once():
        plan[:] = [_planner.plan(start, goal, check=False)]
        return plan[0]

    calls = {
        "plan": plan_once,
        "plan_paths": lambda: _planner.plan_paths(start, goal, num_samples, check=False),
        "sample": lambda: _planner.sample(plan[0], num_samples),
        "domain": lambda: _planner.domain(start, goal, check=False),
        "path_at": lambda: _planner.path_at(plan[0], 0.3),
    }
    out = {}
    for name in ENTRY_POINTS:                        # plan first: the others reuse its Plan
        t0 = time.perf_counter()
        jax.block_until_ready(calls[name]())
        first = time.perf_counter() - t0
        steady = min(_time(calls[name]) for _ in range(5))
        out[name] = {"first_s": first, "steady_s": steady, "compile_s": first - steady}
    return out


def _time(call) -> float:
    import jax
    t0 = time.perf_counter()
    jax.block_until_ready(call())
    return time.perf_counter() - t0


def run_worker(task: str, arg: dict, env: dict | None = None) -> dict:
    """Run :func:`_worker` in a fresh interpreter; returns its JSON result."""
    full_env = {**os.environ, **(env or {})}
    cmd = [sys.executable, __file__, "--worker", task, json.dumps(arg)]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, env=full_env, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"worker {task} failed:\n{proc.stderr[-4000:]}")
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    result["process_s"] = time.perf_counter() - t0
    return result


# -- measurements in this process -----------------------------------------------------------------

def bandwidth_floor(mib: int = 1024, repeats: int = 3) -> dict:
    """``ndarray.fill`` on touched memory: bytes per second with 1 and 2 threads."""
    import numpy as np

    a = np.ones(mib * 2**18, np.float32)
    half = len(a) // 2
    out = {}
    with ThreadPoolExecutor(2) as pool:
        for threads in (1, 2):
            best = float("inf")
            for r in range(repeats):
                t0 = time.perf_counter()
                if threads == 1:
                    a.fill(r)
                else:
                    list(pool.map(lambda x, v=r: x.fill(v), (a[:half], a[half:])))
                best = min(best, time.perf_counter() - t0)
            out[f"{threads}_thread_gb_per_s"] = a.nbytes / best / 1e9
    return out


def agreement(num_samples: int, wj_f64: Path, m_numpy: int, m_python: int) -> dict:
    """Same paths: wedgejax float32 vs NumPy float32, wedgejax float64 vs Python floats.

    The pairs are the first ones of ``random_pairs(m_numpy)``, as in the float64 worker.
    """
    import jax.numpy as jnp
    import numpy as np
    import numpy_planner
    import python_planner

    from wedgejax import plan_paths
    from wedgejax._space import Config

    pairs = random_pairs(m_numpy)

    def compare(c, a, ref_c, ref_a):
        a, ref_a = np.asarray(a, np.float64), np.asarray(ref_a, np.float64)
        d = np.abs(a - ref_a)
        off_v = (a != 0) & (ref_a != 0)
        return {"max_angle_diff": float(np.max(np.minimum(d, 1 - d))),
                "circle_mismatches_off_v": int(np.sum((np.asarray(c) != ref_c) & off_v)),
                "pairs": len(a)}

    sub = {k: v[:m_numpy] for k, v in pairs.items()}
    ref = plan_paths(Config(jnp.asarray(sub["sc"]), jnp.asarray(sub["sa"])),
                     Config(jnp.asarray(sub["gc"]), jnp.asarray(sub["ga"])), num_samples,
                     check=False)
    nc, na = numpy_planner.plan_paths(sub["sc"], sub["sa"], sub["gc"], sub["ga"], num_samples)
    out = {"numpy_f32_vs_wedgejax_f32": compare(nc, na, np.asarray(ref.circle),
                                                np.asarray(ref.angle))}
    if wj_f64.exists():                              # the float64 run covers this K
        f64 = np.load(wj_f64)
        sub = {k: v[:m_python].tolist() for k, v in pairs.items()}
        pc, pa = python_planner.plan_paths(sub["sc"], sub["sa"], sub["gc"], sub["ga"],
                                           num_samples)
        out["python_vs_wedgejax_f64"] = compare(pc, pa, f64["circle"], f64["angle"])
    return out


def plot(result: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = result["throughput"]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.3))
    styles = {("wedgejax", "float32"): ("C0", "o", "wedgejax float32"),
              ("wedgejax", "float64"): ("C1", "s", "wedgejax float64"),
              ("numpy", "float32"): ("C2", "^", "NumPy float32"),
              ("python", "float64 (Python float)"): ("C3", "x", "Python loop")}
    ax = axes[0]
    for (impl, dtype), (color, marker, label) in styles.items():
        sel = [r for r in rows if r["impl"] == impl and r["dtype"] == dtype
               and r["num_samples"] == 129]
        if impl == "python" and sel:                 # per-pair time, extrapolates to any N
            ax.axhline(sel[0]["pairs_per_s"], color=color, ls="--",
                       label=f"{label} ({sel[0]['pairs']} pairs timed)")
        elif sel:
            ax.plot([r["pairs"] for r in sel], [r["pairs_per_s"] for r in sel], marker=marker,
                    color=color, label=label)
    ax.set(xscale="log", yscale="log", xlabel="pairs N", ylabel="pairs / s",
           title="plan_paths throughput, K = 129")
    ax.legend(fontsize=8)
    ax = axes[1]
    n_big = max(r["pairs"] for r in rows if r["impl"] == "wedgejax")
    for (impl, dtype), (color, marker, label) in styles.items():
        sel = [r for r in rows if r["impl"] == impl and r["dtype"] == dtype
               and (impl == "python" or r["pairs"] == n_big)]
        if sel:
            ax.plot([r["num_samples"] for r in sel], [r["pairs_per_s"] for r in sel],
                    marker=marker, color=color, label=label)
    ks = sorted({r["num_samples"] for r in rows})
    ax.set(xscale="log", yscale="log", xlabel="samples K", ylabel="pairs / s",
           title=f"throughput vs K at N = {n_big:.0e}")
    ax.set_xticks(ks, [str(k) for k in ks])
    ax.minorticks_off()
    ax = axes[2]
    comp = result["compile"]
    names = list(comp["entry_points"])
    ax.bar(names, [comp["entry_points"][k]["compile_s"] for k in names], color="C0")
    ax.axhline(comp["first_plan_cold_cache_s"], color="C3", ls="--",
               label=f"first plan, fresh process: {comp['first_plan_cold_cache_s']:.2f} s")
    ax.axhline(comp["first_plan_warm_cache_s"], color="C2", ls="--",
               label=f"first plan, warm cache: {comp['first_plan_warm_cache_s']:.2f} s")
    ax.set(ylabel="seconds", title="compile time per entry point")
    ax.legend(fontsize=8)
    m = result["machine"]
    fig.suptitle(f"wedgejax on {m['cpus']} CPU cores, jax {m['jax']} "
                 f"(load average {m['loadavg_1_5_15'][0]:.1f})")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="reduced sizes, under a minute")
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "bench",
                    help="output folder (default: out/bench, ignored by git)")
    ap.add_argument("--krobots-pairs", type=int, default=None,
                    help=f"pairs of the k-robot row (default {KROBOTS['pairs']:.0e}, 10^5 with "
                    "--quick)")
    ap.add_argument("--krobots-only", action="store_true",
                    help="run the k-robot row alone and write krobots.json")
    args = ap.parse_args(argv)
    targets = _targets(args.out)
    args.out.mkdir(parents=True, exist_ok=True)
    quick = args.quick
    krobots_pairs = args.krobots_pairs or (10**5 if quick else KROBOTS["pairs"])
    if args.krobots_only:
        row = bench_krobots(krobots_pairs, KROBOTS["num_samples"])
        (args.out / "krobots.json").write_text(json.dumps({"machine": machine(), "krobots": row},
                                                          indent=2))
        print(f"k = {row['robots']}, n = {row['circles']}, {row['pairs']} pairs x "
              f"{row['num_samples']} samples: compile {row['compile_s']:.2f} s, "
              f"{row['pairs_per_s']:,.0f} pairs/s (wrote {args.out / 'krobots.json'})")
        return {"krobots": row}
    sizes = (5 * 10**4,) if quick else SIZES
    samples = SAMPLES
    repeats = 2 if quick else 5
    python_pairs = 200 if quick else 10**4
    stream_sizes = (10**5, 10**6) if quick else (10**6, 10**7)
    analyzer_pairs = 4096 if quick else 65536
    t_start = time.perf_counter()
    tmp = Path(tempfile.mkdtemp(prefix="wedgejax-bench-"))

    # 1. throughput, float32 in this process, float64 in a subprocess, NumPy, Python.
    rows = []
    for n in sizes:
        pairs = random_pairs(n)
        for k in samples:
            rows.append(bench_wedgejax(pairs, k, default_chunk(k), repeats))
            rows.append(bench_numpy(pairs, k, default_chunk(k)))
    python_rows = [bench_python(random_pairs(python_pairs), k, python_pairs) for k in samples]
    rows += python_rows
    check_pairs = min(10**4, max(sizes))
    f64_samples = (129,) if quick else samples
    f64 = run_worker("float64", {"sizes": list(sizes), "samples": list(f64_samples),
                                 "repeats": repeats, "check_pairs": check_pairs,
                                 "python_pairs": python_pairs, "dump": str(tmp)},
                     env={"JAX_ENABLE_X64": "1"})
    rows += f64["rows"]
    checks = {k: agreement(k, tmp / f"f64_{k}.npz", check_pairs, python_pairs) for k in samples}

    # 2. compile times (fresh process) and the persistent compilation cache.
    entry_points = run_worker("compile", {"pairs": 4096, "num_samples": 129})
    compile_ = {"process_s": entry_points.pop("process_s"), "entry_points": entry_points}
    cache_dir = tmp / "jax-cache"
    first = {"pairs": 4096, "num_samples": 129}
    cold = run_worker("first_plan", first)
    cached = {**first, "cache_dir": str(cache_dir)}
    run_worker("first_plan", cached)                                 # populates the cache
    warm = run_worker("first_plan", cached)
    compile_.update(first_plan_cold_cache_s=cold["first_plan_s"],
                    first_plan_warm_cache_s=warm["first_plan_s"],
                    process_cold_s=cold["process_s"], process_warm_s=warm["process_s"],
                    cache_entries=len(list(cache_dir.glob("*"))))

    # 3. bounded memory through the chunked API.
    memory = [run_worker("memory", {"pairs": n, "num_samples": 129,
                                    "chunk": default_chunk(129)})
              for n in stream_sizes]

    # 4. the analyzer on one and two CPU devices, and the job on one and two processes.
    analyzer = [run_worker("analyzer", {"pairs": analyzer_pairs, "adaptive": adaptive,
                                        "heap": heap}, env={
        "XLA_FLAGS": f"{os.environ.get('XLA_FLAGS', '')} "
                     f"--xla_force_host_platform_device_count={d}".strip()})
        for d, adaptive, heap in ((1, True, True), (1, True, False), (1, False, True),
                                  (2, True, True), (2, False, True))]
    analyzer_job = [analyzer_processes(analyzer_pairs * 2, p, tmp) for p in (1, 2)]

    # 5. k robots: plan_paths of k = 3 robots on n = 3 circles.
    krobots = bench_krobots(krobots_pairs, KROBOTS["num_samples"], repeats=min(repeats, 3))

    # 6. the write-bandwidth floor and the ratio to it.
    floor = bandwidth_floor(256 if quick else 1024)
    bytes_per_pair = 129 * 2 * (4 + 4)
    headline_n = max(sizes) if quick else HEADLINE[0]
    wj = next(r for r in rows if r["impl"] == "wedgejax" and r["dtype"] == "float32"
              and r["pairs"] == headline_n and r["num_samples"] == 129)
    npy = next(r for r in rows if r["impl"] == "numpy" and r["pairs"] == headline_n
               and r["num_samples"] == 129)
    py = next(r for r in python_rows if r["num_samples"] == 129)
    best_floor = max(floor.values())
    floor.update(bytes_per_pair_129=bytes_per_pair,
                 wedgejax_gb_per_s=wj["pairs_per_s"] * bytes_per_pair / 1e9,
                 pairs_per_s_at_floor=best_floor * 1e9 / bytes_per_pair)
    floor["ratio_to_floor"] = floor["wedgejax_gb_per_s"] / best_floor

    result = {"machine": machine(), "quick": quick,
              "command": "python experiments/bench.py" + (" --quick" if quick else ""),
              "throughput": rows, "agreement": checks, "compile": compile_,
              "chunked_memory": memory, "analyzer": analyzer, "analyzer_job": analyzer_job,
              "krobots": krobots, "bandwidth": floor,
              "headline": {"pairs": headline_n, "num_samples": 129,
                           "wedgejax_over_numpy": wj["pairs_per_s"] / npy["pairs_per_s"],
                           "wedgejax_over_python": wj["pairs_per_s"] / py["pairs_per_s"]},
              "seconds": time.perf_counter() - t_start}
    targets["json"].write_text(json.dumps(result, indent=2))
    if not quick:
        append_history(result, wj, targets["history"])
    plot(result, targets["figure"])
    report(result)
    print(f"wrote {', '.join(str(p) for p in targets.values() if p.exists())} "
          f"({result['seconds']:.0f} s)")
    h = result["headline"]
    print(f"headline: wedgejax / NumPy at N = {h['pairs']:.0e}, K = 129: "
          f"{h['wedgejax_over_numpy']:.1f}x")
    return result


def append_history(result: dict, headline_row: dict, path: Path) -> None:
    """One line per full run (date, commit, load, headline numbers): this machine's throughput
    drifts by tens of percent between runs minutes apart, so single runs are kept side by side."""
    try:
        commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        commit = None
    line = {"date": result["machine"]["date"], "commit": commit,
            "loadavg_1_5_15": result["machine"]["loadavg_1_5_15"],
            "pairs_per_s_1e6_129": headline_row["pairs_per_s"],
            "wedgejax_over_numpy": result["headline"]["wedgejax_over_numpy"],
            "wedgejax_over_python": result["headline"]["wedgejax_over_python"],
            "first_plan_warm_cache_s": result["compile"]["first_plan_warm_cache_s"],
            "analyzer_pairs_per_s": {
                f"{a['devices']}{'' if a['adaptive'] else ' full'}"
                f"{'' if a.get('heap', True) else ' mmap'}": a["pairs_per_s"]
                for a in result["analyzer"]},
            "floor_gb_per_s": result["bandwidth"]["2_thread_gb_per_s"],
            "ratio_to_floor": result["bandwidth"]["ratio_to_floor"]}
    with path.open("a") as f:
        f.write(json.dumps(line) + "\n")


def report(result: dict) -> None:
    from bench_planner import print_rows

    print_rows(sorted(result["throughput"], key=lambda r: (r["num_samples"], r["impl"],
                                                           r["dtype"], r["pairs"])))
    print("\nsame paths (max |Δθ| mod 1, circle mismatches off v):")
    for k, c in result["agreement"].items():
        print(f"  K = {k:3d}: " + "; ".join(f"{name}: {v['max_angle_diff']:.2e}, "
                                           f"{v['circle_mismatches_off_v']}"
                                           for name, v in c.items()))
    comp = result["compile"]
    print("\ncompile time (first call − steady state, fresh process, 4096 pairs, K = 129):")
    print("  " + ", ".join(f"{k} {v['compile_s']:.2f} s" for k, v in comp["entry_points"].items()))
    print(f"  first plan_paths of a fresh process: {comp['first_plan_cold_cache_s']:.2f} s cold, "
          f"{comp['first_plan_warm_cache_s']:.2f} s with a warm persistent cache "
          f"({comp['cache_entries']} entries)")
    print("\nchunked API, K = 129 (RSS before streaming → peak while streaming; inputs):")
    for m in result["chunked_memory"]:
        print(f"  N = {m['pairs']:.0e}: {m['rss_before_mib']:.0f} → "
              f"{m['rss_peak_streaming_mib']:.0f} MiB (+{m['streaming_overhead_mib']:.0f} MiB; "
              f"inputs {m['input_numpy_mib']:.0f} MiB), {m['pairs_per_s'] / 1e6:.2f} M pairs/s")
    print("\nanalyzer at its defaults:")
    for a in result["analyzer"]:
        mode = ("adaptive" if a["adaptive"] else "full") + (
            "" if a.get("heap", True) else ", buffers mapped afresh (no keep_buffers_in_heap)")
        print(f"  {a['devices']} device(s), {mode}: {a['pairs_per_s']:.0f} pairs/s "
              f"({a['pairs']} pairs, {a['steady_s']:.2f} s steady, {a['first_s']:.2f} s first)")
    for a in result["analyzer_job"]:
        print(f"  run_analysis on {a['processes']} process(es), {a['devices']} device(s): "
              f"{a['pairs_per_s']:.0f} pairs/s ({a['pairs']} pairs, {a['measured_s']:.2f} s)")
    kr = result["krobots"]
    print(f"\nk robots: plan_paths of k = {kr['robots']} on n = {kr['circles']} circles, "
          f"{kr['pairs']:.0e} pairs x {kr['num_samples']} samples: {kr['pairs_per_s']:,.0f} "
          f"pairs/s (compile {kr['compile_s']:.2f} s)")
    b = result["bandwidth"]
    print(f"\nwrite bandwidth floor (ndarray.fill): {b['1_thread_gb_per_s']:.1f} GB/s (1 thread), "
          f"{b['2_thread_gb_per_s']:.1f} GB/s (2 threads); wedgejax writes "
          f"{b['wedgejax_gb_per_s']:.2f} GB/s = {b['ratio_to_floor']:.0%} of the floor "
          f"({b['pairs_per_s_at_floor'] / 1e6:.1f} M pairs/s at the floor)")


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        print(json.dumps(_worker(sys.argv[2], json.loads(sys.argv[3]))))
    else:
        main()
