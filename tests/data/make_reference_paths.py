"""Write ``reference_paths.npz``: the planner's outputs, bit for bit, on fixed inputs.

Usage, with ``wedgejax`` imported from the tree whose numbers are to be recorded (a clean
checkout of a commit, first on ``PYTHONPATH``)::

    PYTHONPATH=CHECKOUT python tests/data/make_reference_paths.py OUT.npz

The float32 cases are planned in this process with 64-bit mode off; the float64 cases in a
child process started with ``JAX_ENABLE_X64=1`` (64-bit mode on from the import on), whose
arrays are merged into the same file. ``tests/test_reference.py`` replans the stored inputs
and asserts the same bits. The reference holds for JAX's CPU backend and the JAX/jaxlib
versions stored under ``meta__*``; regenerate it only from a tree whose numbers are meant to be
the reference.

Cases (ids as ``float32-k2-n3-zigzag-b40``): k = 1 … 4 robots on n = 1 … 5 circles, two
robots with both routes and the others with no route argument (``default`` in the id), 40
valid pairs each, in float32; also 300 pairs for n = 3 in float32, and 40 pairs for n = 3 in
float64. A case ``ID`` stores, as ``ID__NAME``:

- ``start_circle``, ``start_angle``, ``goal_circle``, ``goal_angle``: the inputs;
- ``paths_circle``, ``paths_angle``: ``plan_paths(start, goal, 33, n_circles=n, route=…)``;
- ``chunked_circle``, ``chunked_angle``: the chunks of ``plan_paths_chunked(…, chunk=16)``
  concatenated;
- ``plan_circle``, ``plan_start``, ``plan_end``, ``plan_step``, ``plan_status``: the fields of
  ``plan(start, goal, n_circles=n, route=…)``;
- ``grad_angle``: the gradient of ``plan(…).length.sum()`` with respect to ``start.angle``.

For n ≥ 2 the pairs come from :func:`wedgejax.random_pairs` (24 or 300 uniform pairs) and,
for the 40-pair cases, :func:`wedgejax.analysis.targeted_pairs` (4 each of ``vertex``,
``cross``, ``steep`` and ``W``). The samplers need n ≥ 2; on one circle the pairs are drawn
here with NumPy: distinct angles (some exactly at v or at the pole), and for k ≥ 3 a goal
with the start's cyclic order (one circle keeps it).
"""

from __future__ import annotations

import os
import platform
import subprocess
import sys
import tempfile

import jax
import jax.numpy as jnp
import numpy as np

import wedgejax as wj
from wedgejax.analysis import targeted_pairs

NUM_SAMPLES = 33
CHUNK = 16
SMALL = 40
LARGE = 300
SEED = 20240601
TARGETED = ("vertex", "cross", "steep", "W")
PER_KIND = 4


def case_id(dtype: str, k: int, n: int, route: str | None, batch: int) -> str:
    """``float32-k2-n3-zigzag-b40``; ``default`` for the default route of k ≠ 2 robots."""
    return f"{dtype}-k{k}-n{n}-{route or 'default'}-b{batch}"


def cases(dtype: str) -> list[tuple[int, int, str | None, int]]:
    """``(k, n, route, batch)`` of every case of one precision."""
    routes = {2: ("zigzag", "shortest")}
    out = []
    for k in (1, 2, 3, 4):
        for route in routes.get(k, (None,)):
            if dtype == "float64":
                out.append((k, 3, route, SMALL))
                continue
            out.extend((k, n, route, SMALL) for n in (1, 2, 3, 4, 5))
            out.append((k, 3, route, LARGE))
    return out


def _concat(*cfgs: wj.Config) -> wj.Config:
    return wj.Config(jnp.concatenate([c.circle for c in cfgs]),
                     jnp.concatenate([c.angle for c in cfgs]))


def _one_circle(num: int, k: int, seed: int) -> tuple[wj.Config, wj.Config]:
    """``num`` valid pairs of k robots on one circle (the samplers need two circles)."""
    rng = np.random.default_rng(seed)
    dtype = jnp.result_type(float)

    def distinct() -> np.ndarray:
        while True:
            theta = rng.random(k).astype(dtype)
            special = rng.random(k) < 0.15                 # some robots exactly at v or the pole
            theta = np.where(special, rng.integers(0, 2, k) * 0.5, theta).astype(dtype)
            if len(np.unique(theta)) == k:
                return theta

    starts, goals = [], []
    for _ in range(num):
        a, b = distinct(), distinct()
        if k >= 3:                                         # b in a's cyclic order, rotated
            order = np.argsort(a, kind="stable")
            shift = rng.integers(k)
            b = np.sort(b)[(np.arange(k) - shift) % k][np.argsort(order)]
        starts.append(a)
        goals.append(b)
    zeros = jnp.zeros((num, k), jnp.int32)
    start = wj.Config(zeros, jnp.asarray(np.stack(starts)))
    goal = wj.Config(zeros, jnp.asarray(np.stack(goals)))
    wj.validate(start, 1)
    wj.validate(goal, 1)
    return start, goal


def pairs(k: int, n: int, batch: int, seed: int) -> tuple[wj.Config, wj.Config]:
    """The fixed start and goal configurations ``(batch, k)`` of one case."""
    # The samplers mix int32 and int64 indices in 64-bit mode: standard promotion to draw.
    with jax.numpy_dtype_promotion("standard"):
        return _pairs(k, n, batch, seed)


def _pairs(k: int, n: int, batch: int, seed: int) -> tuple[wj.Config, wj.Config]:
    if n == 1:
        return _one_circle(batch, k, seed)
    if batch == LARGE:
        return wj.random_pairs(batch, seed, n_circles=n, n_robots=k)
    uniform = wj.random_pairs(batch - PER_KIND * len(TARGETED), seed, n_circles=n, n_robots=k)
    drawn = [uniform] + [targeted_pairs(kind, PER_KIND, seed, n_circles=n, n_robots=k)
                         for kind in TARGETED]
    return _concat(*(s for s, _ in drawn)), _concat(*(g for _, g in drawn))


def outputs(start: wj.Config, goal: wj.Config, n: int, route: str | None
            ) -> dict[str, np.ndarray]:
    """Every stored output of one case (the names of the module docstring)."""
    routed = {} if route is None else {"route": route}     # no route for k != 2 robots
    out: dict[str, np.ndarray] = {}
    paths = wj.plan_paths(start, goal, NUM_SAMPLES, n_circles=n, **routed)
    out["paths_circle"], out["paths_angle"] = np.asarray(paths.circle), np.asarray(paths.angle)
    circles, angles = [], []
    for c in wj.plan_paths_chunked(start, goal, NUM_SAMPLES, n_circles=n, chunk=CHUNK,
                                   **routed):
        circles.append(np.array(c.circle))               # copies: chunk buffers are reused
        angles.append(np.array(c.angle))
    out["chunked_circle"], out["chunked_angle"] = np.concatenate(circles), np.concatenate(angles)
    p = wj.plan(start, goal, n_circles=n, **routed)
    for name in ("circle", "start", "end", "step", "status"):
        out[f"plan_{name}"] = np.asarray(getattr(p, name))

    def length(angle):
        return wj.plan(wj.Config(start.circle, angle), goal, n_circles=n, **routed).length.sum()

    out["grad_angle"] = np.asarray(jax.grad(length)(start.angle))
    return out


def generate(dtype: str) -> dict[str, np.ndarray]:
    """All arrays of the cases of one precision (the active 64-bit mode's)."""
    assert jnp.result_type(float) == np.dtype(dtype), "64-bit mode does not match the dtype"
    arrays: dict[str, np.ndarray] = {}
    for i, (k, n, route, batch) in enumerate(cases(dtype)):
        cid = case_id(dtype, k, n, route, batch)
        start, goal = pairs(k, n, batch, SEED + i)
        assert start.angle.dtype == np.dtype(dtype) and start.shape == (batch,)
        data = {"start_circle": start.circle, "start_angle": start.angle,
                "goal_circle": goal.circle, "goal_angle": goal.angle}
        data = {name: np.asarray(a) for name, a in data.items()}
        data.update(outputs(start, goal, n, route))
        assert (data["plan_status"] == 0).all(), f"{cid}: an invalid pair"
        arrays.update({f"{cid}__{name}": a for name, a in data.items()})
        print(cid, flush=True)
    return arrays


def meta() -> dict[str, np.ndarray]:
    """Where the reference was made (stored as ``meta__*``)."""
    import jaxlib

    info = {"jax": jax.__version__, "jaxlib": jaxlib.__version__, "numpy": np.__version__,
            "backend": jax.default_backend(), "machine": platform.machine(),
            "processor": platform.processor(), "python": platform.python_version()}
    try:
        info["commit"] = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=os.path.dirname(wj.__file__),
            capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        info["commit"] = "unknown"
    return {f"meta__{key}": np.array(value) for key, value in info.items()}


def main(argv: list[str]) -> None:
    jax.config.update("jax_numpy_dtype_promotion", "strict")    # as the tests run
    if len(argv) == 3 and argv[1] == "--float64":            # the child: 64-bit mode on
        np.savez(argv[2], **generate("float64"))
        return
    if len(argv) != 2:
        sys.exit(f"usage: {argv[0]} OUT.npz")
    if jax.config.jax_enable_x64:
        sys.exit("run with 64-bit mode off (the float64 cases run in a child process)")
    print("wedgejax from", wj.__file__, flush=True)
    arrays = meta()
    arrays.update(generate("float32"))
    with tempfile.TemporaryDirectory() as tmp:
        part = os.path.join(tmp, "float64.npz")
        env = dict(os.environ, JAX_ENABLE_X64="1")
        subprocess.run([sys.executable, os.path.abspath(__file__), "--float64", part],
                       env=env, check=True)
        with np.load(part) as f64:
            arrays.update({name: f64[name] for name in f64.files})
    np.savez_compressed(argv[1], **arrays)
    print(f"wrote {len(arrays)} arrays to {argv[1]}")


if __name__ == "__main__":
    main(sys.argv)
