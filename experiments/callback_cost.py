"""What a host callback under ``lax.cond`` costs a small batch: ``jax.jit(jax.vmap(...))`` of
``plan(...).length`` at 2,000 pairs, with no check, with the ``lax.cond`` alone, and with a
``jax.debug.callback`` or a ``jax.pure_callback`` under it (the branch never runs: the pairs are
valid).

    python experiments/callback_cost.py --out out/callback [--pairs 2000] [--repeats 41]

Prints the median time of each variant and writes them to ``callback_cost.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import jax
import jax.numpy as jnp
import numpy as np

import wedgejax as wj
from wedgejax._status import _unvmap_min, unvmap_any


def _raise(_):
    raise ValueError("some pair failed")


def _pure_fail(code):
    raise ValueError(f"some pair failed: {code}")


def variants():
    def base(s, g):
        return wj.plan(s, g).length

    def cond_only(s, g):
        p = wj.plan(s, g)
        z = jax.lax.cond(unvmap_any(p.status != 0), lambda c: c + 1, lambda c: c,
                         _unvmap_min(p.status))
        return p.length + z.astype(p.length.dtype) * 0

    def debug(s, g):
        p = wj.plan(s, g)
        jax.lax.cond(unvmap_any(p.status != 0), lambda c: jax.debug.callback(_raise, c),
                     lambda c: None, _unvmap_min(p.status))
        return p.length

    def pure(s, g):
        p = wj.plan(s, g)

        def bad(c):
            return jax.pure_callback(_pure_fail, jax.ShapeDtypeStruct((), jnp.int32), c)

        z = jax.lax.cond(unvmap_any(p.status != 0), bad, lambda c: jnp.int32(0),
                         _unvmap_min(p.status))
        return p.length + z.astype(p.length.dtype)

    return {"none": base, "cond only": cond_only, "cond + debug.callback": debug,
            "cond + pure_callback": pure}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True, help="folder for callback_cost.json")
    parser.add_argument("--pairs", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=41)
    args = parser.parse_args()
    start, goal = wj.random_pairs(args.pairs, 0)
    rows = {}
    for name, fn in variants().items():
        f = jax.jit(jax.vmap(fn))
        jax.block_until_ready(f(start, goal))
        times = []
        for _ in range(args.repeats):
            t0 = time.perf_counter()
            jax.block_until_ready(f(start, goal))
            times.append(time.perf_counter() - t0)
        rows[name] = float(np.median(times))
        print(f"{name:22s} {1e3 * rows[name]:8.3f} ms", flush=True)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "callback_cost.json"), "w") as fh:
        json.dump(dict(pairs=args.pairs, repeats=args.repeats, median_s=rows), fh, indent=1)


if __name__ == "__main__":
    main()
