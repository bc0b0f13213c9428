"""Gradient descent through the planner: choose robot A's start angle.

Robot A starts on circle 1 at the unknown angle θ, robot B on circle 1 at 0.7; the goal is
A=3:0.40, B=3:0.90. The loss is the planned path's travelled length plus a placement cost that
pulls A towards θ = 0.35,

    loss(θ) = length(plan((A=1:θ, B=1:0.7) → goal)) + 2 (θ − 0.35)²,

and JAX differentiates it through the planner (`wedgejax.path_cost`). Inside a domain of
continuity the plan depends smoothly on θ, so plain gradient descent lowers the loss.

    python examples/gradient_descent.py
"""

import jax
import jax.numpy as jnp

import wedgejax as wj

start_circle, goal_circle = jnp.array([0, 0]), jnp.array([2, 2])
goal_angle = jnp.array([0.4, 0.9])


def loss(theta):
    start_angle = jnp.stack([theta, jnp.asarray(0.7, theta.dtype)])
    length = wj.path_cost(start_angle, goal_angle, start_circle, goal_circle)
    return length + 2.0 * (theta - 0.35) ** 2


value_and_grad = jax.jit(jax.value_and_grad(loss))
theta = jnp.asarray(0.62, jnp.float32)
history = []
for step in range(25):
    value, grad = value_and_grad(theta)
    history.append(float(value))
    if step % 4 == 0:
        print(f"step {step:2d}   θ = {float(theta):.5f}   loss = {float(value):.5f}   "
              f"dloss/dθ = {float(grad):+.4f}")
    theta = theta - 0.1 * grad
print(f"loss {history[0]:.5f} → {history[-1]:.5f} after {len(history)} steps, θ = "
      f"{float(theta):.5f}")
