"""Downstream optimization through the planner: choose robot A's start angle by gradient descent.

Robot A starts on circle 1 at angle θ (the unknown), robot B on circle 1 at 0.7; the goal is
A=3:0.40, B=3:0.90. The cost is the planned path's travelled length plus a placement cost that
pulls A towards a docking angle,

    J(θ) = plan_length(plan((A=1:θ, B=1:0.7), goal)) + w · (θ − θ_dock)²,

differentiated by JAX through the planner (:func:`wedgejax._differentiable.path_cost`) and
minimized by gradient descent (``optax.sgd``). Inside the domain of continuity the plan depends
smoothly on θ, so the optimizer converges to the interior minimum; the script checks it against a
dense scan of J, and saves ``figures/optimize_start.png`` (cost per iteration, θ per iteration,
J over θ with the iterates and the domains).

    python experiments/optimize_start.py
"""

from __future__ import annotations

import argparse
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import optax

from wedgejax import domain
from wedgejax._differentiable import path_cost
from wedgejax._space import Config

ROOT = Path(__file__).resolve().parents[1]
GOAL_CIRCLE, GOAL_ANGLE = jnp.array([2, 2]), jnp.array([0.4, 0.9])
START_CIRCLE, B_ANGLE = jnp.array([0, 0]), 0.7
DOMAIN_NAMES = ("U'", "V'", "W'")


def cost(theta, dock: float, weight: float):
    """J(θ): the plan's length plus the placement cost."""
    start = jnp.stack([theta, jnp.asarray(B_ANGLE, theta.dtype)])
    return path_cost(start, GOAL_ANGLE, START_CIRCLE, GOAL_CIRCLE) + weight * (theta - dock)**2


def domains(theta: np.ndarray) -> np.ndarray:
    angle = np.stack([theta, np.full_like(theta, B_ANGLE)], -1)
    start = Config.of(np.broadcast_to(START_CIRCLE, angle.shape), angle)
    goal = Config.of(np.broadcast_to(GOAL_CIRCLE, angle.shape),
                     np.broadcast_to(GOAL_ANGLE, angle.shape))
    return np.asarray(domain(start, goal, check=False))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--theta0", type=float, default=0.62, help="initial start angle of A")
    parser.add_argument("--dock", type=float, default=0.35)
    parser.add_argument("--weight", type=float, default=2.0)
    parser.add_argument("--steps", type=int, default=40)
    parser.add_argument("--lr", type=float, default=0.1)
    parser.add_argument("--figure", type=Path, default=ROOT / "figures/optimize_start.png")
    args = parser.parse_args()

    value_and_grad = jax.jit(jax.value_and_grad(cost))
    opt = optax.sgd(args.lr)
    theta = jnp.asarray(args.theta0, jnp.float32)
    state = opt.init(theta)
    history = []
    print("| iteration | θ | J(θ) | dJ/dθ | domain |")
    print("|---:|---:|---:|---:|:---:|")
    for k in range(args.steps + 1):
        value, grad = value_and_grad(theta, args.dock, args.weight)
        history.append((float(theta), float(value), float(grad)))
        if k % 5 == 0 or k == args.steps:
            d = DOMAIN_NAMES[int(domains(np.array([float(theta)], np.float32))[0])]
            print(f"| {k} | {float(theta):.5f} | {float(value):.5f} | {float(grad):+.2e} | {d} |")
        if k < args.steps:
            update, state = opt.update(grad, state)
            theta = optax.apply_updates(theta, update)
    thetas, values, grads = (np.array(x) for x in zip(*history, strict=True))

    # Dense scan of J over the circle (A may not start on B: a gap there): the reference minimum.
    scan = np.linspace(0.001, 0.999, 4000, dtype=np.float32)
    scan = scan[np.abs(scan - B_ANGLE) > 1e-3]
    scan_cost = np.asarray(jax.vmap(lambda t: cost(t, args.dock, args.weight))(scan))
    best = int(np.argmin(scan_cost))
    print(f"\ngradient descent: θ = {thetas[-1]:.5f}, J = {values[-1]:.5f}, "
          f"|dJ/dθ| = {abs(grads[-1]):.1e}; dense scan: θ = {scan[best]:.5f}, "
          f"J = {scan_cost[best]:.5f}")
    figure(args, thetas, values, scan, scan_cost, domains(scan))
    print(f"wrote {args.figure}")


def figure(args, thetas, values, scan, scan_cost, scan_domain) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_cost, ax_theta, ax_land) = plt.subplots(1, 3, figsize=(14, 4))
    ax_cost.plot(values, lw=1.5)
    ax_cost.set(xlabel="iteration", ylabel="J(θ) = plan length + placement cost",
                title="cost per iteration")
    ax_theta.plot(thetas, lw=1.5, color="C1")
    ax_theta.axhline(scan[np.argmin(scan_cost)], color="k", ls=":", lw=0.8,
                     label="minimum of the dense scan")
    ax_theta.set(xlabel="iteration", ylabel="start angle θ of robot A",
                 title="trajectory of the start angle")
    ax_theta.legend(fontsize=8)
    broken = np.where(np.abs(scan - B_ANGLE) < 2e-3, np.nan, scan_cost)    # A at B: excluded
    for d in np.unique(scan_domain):
        inside = scan_domain == d
        ax_land.plot(scan[inside], broken[inside], lw=1.5, marker="." if inside.sum() < 5 else "",
                     label=f"J on domain {DOMAIN_NAMES[d]}")
    ax_land.axvline(B_ANGLE, color="k", ls=":", lw=0.8, label="robot B (collision)")
    ax_land.plot(thetas, values, "o", ms=3, color="C3", alpha=0.6, label="iterates")
    ax_land.set(xlabel="θ (robot A on circle 1; B on circle 1 at 0.7)", ylabel="J(θ)",
                title="cost landscape and iterates")
    ax_land.legend(fontsize=8)
    fig.suptitle(f"Gradient descent through the planner: goal A=3:0.40, B=3:0.90, "
                 f"placement cost {args.weight}·(θ − {args.dock})²")
    fig.tight_layout()
    args.figure.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.figure, dpi=130)
    plt.close(fig)


if __name__ == "__main__":
    main()
