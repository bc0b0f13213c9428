"""Eager calls of the traceable helpers: compiled (one dispatch per call) against the same body
run operation by operation, in one process, alternating. Prints a table and writes
``eager_calls.json`` into the folder given with ``--out``.

    python experiments/eager_calls.py --out out/eager
"""

import argparse
import json
import pathlib
import time

import numpy as np

import wedgejax as wj
from wedgejax._jit import op_by_op


def per_call(fun, args, repeats: int) -> float:
    """Median seconds per call (after one warm-up call that compiles)."""
    np.asarray(fun(*args))
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        np.asarray(fun(*args))
        times.append(time.perf_counter() - t)
    return float(np.median(times))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="folder for eager_calls.json")
    parser.add_argument("--batch", type=int, default=1000, help="configurations per call")
    parser.add_argument("--repeats", type=int, default=200)
    a = parser.parse_args()
    rng = np.random.default_rng(0)
    cfg = wj.Config.of(rng.integers(0, 3, (a.batch, 3)), rng.random((a.batch, 3), np.float32))
    cases = {"status": (wj.status, (cfg, 3)), "collides": (wj.collides, (cfg,)),
             "separation": (wj.separation, (cfg,)),
             "config_distance": (wj.config_distance, (cfg, cfg[::-1]))}
    rows = {}
    print(f"{a.batch} configurations of 3 robots, median of {a.repeats} calls")
    print(f"{'function':16s} {'compiled':>12s} {'op by op':>12s}")
    for name, (fun, args) in cases.items():
        compiled = per_call(fun, args, a.repeats)
        with op_by_op():
            one_by_one = per_call(fun, args, a.repeats)
        rows[name] = {"compiled_s": compiled, "op_by_op_s": one_by_one}
        print(f"{name:16s} {compiled * 1e6:10.0f} µs {one_by_one * 1e6:10.0f} µs")
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "eager_calls.json").write_text(json.dumps(
        {"batch": a.batch, "repeats": a.repeats, "calls": rows}, indent=1) + "\n")
    print(f"wrote {out / 'eager_calls.json'}")


if __name__ == "__main__":
    main()
