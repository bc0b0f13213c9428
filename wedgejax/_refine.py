"""Trajectory refinement: shorten and smooth a sampled path inside its homotopy class in X.

**The continuous path of a sample list.** A :class:`~wedgejax.Config` ``(*batch, K, 2)`` is read
as the path that, between samples k and k+1 (a *piece*), moves each robot along the geodesic of Γ
at constant speed, both robots on one parameter s ∈ [0, 1]. In *lifted* coordinates u ∈ ℝ
(θ = u mod 1) with the sample's circle label fixed, a robot's piece is

- same label c: the segment u_k → u_{k+1} on circle c (it may pass v and stay on c);
- labels c ≠ c': u_k → m_k on c, then m_k → u_{k+1} on c', where the integer m_k is v. The
  robot changes circle only there, at v.

:func:`lift` chooses u and m_k so that each part is the geodesic (length ≤ ½); the sample list is
*regular* when every part is shorter than ½ (then the geodesic is unique). The travelled length of
a piece is the sum of its part lengths, as in :func:`~wedgejax._differentiable.travelled_length`.

**Exact clearance of a piece.** Between the *events* (s = 0, 1, a robot at v — a label switch or a
crossing of v on its own circle) each robot sits on one circle and moves linearly in u. With the
two robots on different circles the separation δ(u_A) + δ(u_B) is then concave (δ = distance to
the nearest integer has no minimum inside); on one circle it is dist(u_A − u_B, ℤ), zero exactly
when u_A − u_B passes an integer. So the minimum over the piece is the minimum at the events,
or 0 if u_A − u_B passes an integer between two events on a common circle (:func:`path_clearance`).

**Refinement** (:func:`refine`) moves the lifted angles of the interior samples, labels and m_k
fixed, minimizing ``length + smoothing · energy`` with energy = (K − 1) Σ ℓ² (ℓ = a robot's length
on a piece; for a fixed route it is least when both robots move straight and uniformly); the
optimizer sees each part's |Δ| smoothed to √(Δ² + ε²) − ε, ε = 10⁻³. Adam (optax) runs on the
coefficients of the interior displacement in the orthonormal sine basis (DST-I), which
diagonalizes the energy's second differences with fixed endpoints.

**Homotopy guarantee.** At every point of a piece, each robot's position is 1-Lipschitz (in Γ)
in its two lifted sample coordinates (sup norm), so a piece's separation changes by at most the
sum of the two robots' moves, and each part length by at most twice a robot's move. Each step
clips the move of every coordinate of sample k to 0.45 · min(room_{k−1}, room_k), room_j =
min(c_j − f_j, ½ − λ_j) (c_j the exact clearance of piece j, λ_j its longest part, f_j =
min(``margin``, c_j⁽⁰⁾/2) a floor set from the input). Along the straight line between two
iterates every piece therefore keeps clearance > f_j > 0 and stays regular: that line is a
homotopy with fixed endpoints through collision-free paths. By induction the result is homotopic
in X, rel endpoints, to the input path (read as above). Labels and m_k never change, so no robot
ever jumps between circles: each circle change stays on its piece of the input, at v.

The result is the iterate of least objective among those shorter than the input (by more than
the rounding of the length, K·eps relative), and the input itself (status ``KEPT_INPUT``) if there
is none: ``refine`` never lengthens a path.

**k robots.** All of this holds robot by robot and pair by pair: sample lists
``(*batch, K, k)`` are refined the same way, the clearance of a piece being the least over the
k(k − 1)/2 pairs of robots (:func:`~wedgejax.path_clearance`).
"""

from __future__ import annotations

import dataclasses
import functools
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
import optax

from ._differentiable import travelled_length
from ._geometry import Lift, _piece_clearance, _signed_parts, is_regular, lift, path_clearance
from ._space import Config, as_config, status
from ._status import Status
from ._types import Array, Float, Int

__all__ = ["Refined", "refine"]


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Refined:
    """Result of :func:`refine` (a pytree).

    Attributes:
        paths: the refined sample lists ``(*batch, K, k)``, endpoints and circle labels unchanged.
        length: travelled length of each result; never above ``initial_length``.
        initial_length: travelled length of each input.
        clearance: min separation over all pieces of the result (exact, > 0 for a valid input).
        steps: optimizer steps run.
        status: :class:`~wedgejax.Status` code (``CONVERGED`` = 0, ``MAX_STEPS``,
            ``KEPT_INPUT``, ``INVALID_INPUT``).
    """

    paths: Config
    length: Float[Array, "*batch"]
    initial_length: Float[Array, "*batch"]
    clearance: Float[Array, "*batch"]
    steps: Int[Array, "*batch"]
    status: Int[Array, "*batch"]


# -- the optimizer -------------------------------------------------------------------------------

class _State(NamedTuple):
    u: Array
    opt: optax.OptState
    best_u: Array
    best_obj: Array
    window_obj: Array
    converged: Array
    step: Array


_WARMUP = 50
"""Steps of linear learning-rate warm-up: Adam's first steps are ± the learning rate on every
coefficient, which would first make the path jagged."""

_SMOOTH_ABS = 1e-3
"""ε of the smoothed length √(Δ² + ε²) − ε that the optimizer sees; a robot standing still
(Δ = 0, common: the planner moves one robot at a time) then pulls with no force instead of ±1."""


def _sine_basis(num: int, dtype) -> Array:
    """Orthonormal DST-I matrix of size K − 2 (symmetric, its own inverse).

    It diagonalizes the second difference with fixed endpoints, i.e. the energy's Hessian on a
    straight piece, so Adam on these coefficients sees a well-conditioned problem.
    """
    i = np.arange(1, num - 1)
    basis = np.sin(np.pi * np.outer(i, i) / (num - 1)) * np.sqrt(2.0 / (num - 1))
    return jnp.asarray(basis, dtype)


def _objective(lf0: Lift, smoothing):
    """The refined objective of the lifted samples u: smoothed length + ``smoothing`` · energy.

    Returns ``(value, (length, longest move))`` for :func:`jax.value_and_grad` with ``has_aux``.
    """
    num = lf0.u.shape[0]

    def objective(u):
        q0, q1 = _signed_parts(lf0._replace(u=u))
        p0, p1 = jnp.abs(q0), jnp.abs(q1)
        ell = p0 + p1
        eps = _SMOOTH_ABS
        smooth = jnp.sum(jnp.sqrt(q0**2 + eps**2) + jnp.sqrt(q1**2 + eps**2) - 2 * eps)
        energy = (num - 1) * jnp.sum(ell**2)
        return smooth + smoothing * energy, (jnp.sum(ell), jnp.max(jnp.maximum(p0, p1), -1))

    return objective


def _refine_one(paths: Config, max_steps: int, learning_rate, smoothing, margin, tol,
                patience: int, n_circles: int) -> Refined:
    """Refine one sample list ``(K, k)`` (vmapped by :func:`refine`)."""
    lf0 = lift(paths)
    num = paths.angle.shape[-2]
    basis = _sine_basis(num, paths.angle.dtype)
    clear0 = _piece_clearance(lf0)
    floor = jnp.minimum(margin, 0.5 * clear0)       # every piece keeps clearance above this
    objective = _objective(lf0, smoothing)
    valid = (jnp.all(status(paths, n_circles) == Status.OK) & jnp.all(clear0 > 0)
             & is_regular(paths))
    warmup = max(1, min(_WARMUP, max_steps // 4))
    opt = optax.adam(optax.warmup_exponential_decay_schedule(
        0.0, learning_rate, warmup, max(1, max_steps - warmup), 1e-2))
    obj0, (len0, _) = objective(lf0.u)
    # Shorter means by more than the rounding of a length summed over the pieces.
    shorter = len0 - num * jnp.finfo(paths.angle.dtype).eps * len0
    inf = jnp.asarray(jnp.inf, obj0.dtype)
    with jax.numpy_dtype_promotion("standard"):     # optax mixes int step counts and floats
        opt_state = opt.init(lf0.u[1:-1])
    state = _State(lf0.u, opt_state, lf0.u, inf, obj0, jnp.asarray(False), jnp.asarray(0))

    def cond(s: _State):
        return valid & (s.step < max_steps) & ~s.converged

    def body(s: _State):
        (obj, (length, longest)), grad = jax.value_and_grad(objective, has_aux=True)(s.u)
        better = (length < shorter) & (obj < s.best_obj)
        # After warm-up, every `patience` steps: converged if the objective fell by less than
        # a relative `tol` over the window.
        check = (s.step >= warmup) & ((s.step - warmup) % patience == 0)
        stalled = check & (s.step > warmup) & (obj > s.window_obj - tol * jnp.abs(s.window_obj))
        # Adam on the sine coefficients; the step, mapped back, is clipped sample by sample.
        with jax.numpy_dtype_promotion("standard"):
            coeff_step, opt_state = opt.update(basis @ grad[1:-1], s.opt)
        room = jnp.minimum(_piece_clearance(lf0._replace(u=s.u)) - floor, 0.5 - longest)
        cap = 0.45 * jnp.maximum(jnp.minimum(room[:-1], room[1:]), 0.0)[:, None]
        u = s.u.at[1:-1].add(jnp.clip(basis @ coeff_step, -cap, cap))
        return _State(u, opt_state, jnp.where(better, s.u, s.best_u),
                      jnp.where(better, obj, s.best_obj), jnp.where(check, obj, s.window_obj),
                      stalled, s.step + 1)

    state = jax.lax.while_loop(cond, body, state)
    return _outcome(paths, state, objective, valid, shorter, clear0)


def _outcome(paths: Config, state: _State, objective, valid, shorter, clear0) -> Refined:
    """The best iterate of a refinement, accepted only if shorter, collision-free and regular."""
    obj, (length, _) = objective(state.u)               # the last iterate is a candidate too
    better = (length < shorter) & (obj < state.best_obj)
    best_u = jnp.where(better, state.u, state.best_u)
    found = jnp.isfinite(state.best_obj) | better

    angle = jnp.mod(best_u, 1.0)
    angle = jnp.where(angle >= 1.0, 0.0, angle).astype(paths.angle.dtype)
    angle = angle.at[0].set(paths.angle[0]).at[-1].set(paths.angle[-1])
    out = Config(paths.circle, angle)
    len_in, len_out = travelled_length(paths), travelled_length(out)
    clear_out = jnp.min(path_clearance(out))
    accept = valid & found & (len_out < shorter) & (clear_out > 0) & is_regular(out)
    code = jnp.where(state.converged, Status.CONVERGED, Status.MAX_STEPS)
    code = jnp.where(accept, code, Status.KEPT_INPUT)
    code = jnp.where(valid, code, Status.INVALID_INPUT)
    return Refined(
        paths=Config(paths.circle, jnp.where(accept, out.angle, paths.angle)),
        length=jnp.where(accept, len_out, len_in),
        initial_length=len_in,
        clearance=jnp.where(accept, clear_out, jnp.min(clear0)),
        steps=state.step,
        status=code.astype(jnp.int32),
    )


@functools.partial(jax.jit, static_argnames=("max_steps", "patience", "n_circles"))
def _refine_jit(paths, max_steps, learning_rate, smoothing, margin, tol, patience, n_circles):
    batch = paths.shape[:-1]
    flat = Config(paths.circle.reshape(-1, *paths.circle.shape[-2:]),
                  paths.angle.reshape(-1, *paths.angle.shape[-2:]))
    one = functools.partial(_refine_one, max_steps=max_steps, learning_rate=learning_rate,
                            smoothing=smoothing, margin=margin, tol=tol, patience=patience,
                            n_circles=n_circles)
    res = jax.vmap(one)(flat)
    return jax.tree_util.tree_map(lambda x: x.reshape(*batch, *x.shape[1:]), res)


def refine(paths: Config, *, max_steps: int = 1000, learning_rate: float = 0.03,
           smoothing: float = 0.3, margin: float = 1e-3, tol: float = 1e-6,
           patience: int = 100, n_circles: int = 3) -> Refined:
    """Shorten and smooth sample lists ``(*batch, K ≥ 3, k)``; endpoints, labels, homotopy kept.

    Adam (learning rate warmed up over 50 steps, then decaying to 1/100 of ``learning_rate`` at
    ``max_steps``) on the sine coefficients of the interior samples' lifted angles, minimizing
    ``length + smoothing · energy``; each step is clipped so that the straight line to the next
    iterate stays collision-free and every piece keeps clearance above min(``margin``, half its
    initial clearance) (module docstring). ``CONVERGED``: the objective fell by less than a
    relative ``tol`` over ``patience`` steps; ``MAX_STEPS``: stopped at ``max_steps``. Batched by
    ``vmap`` under ``jit`` (all paths run until the last one stops; finished ones are frozen).
    A path that is already shortest (within rounding) comes back as ``KEPT_INPUT``, an invalid
    one unchanged as ``INVALID_INPUT``; the result is never longer than the input.

    Args:
        paths: sample lists ``(*batch, K, k)`` of k robots, K ≥ 3 (e.g. from
            :func:`~wedgejax.plan_paths`).
        max_steps: optimizer steps at most (static).
        learning_rate: Adam's peak learning rate.
        smoothing: weight of the energy term.
        margin: clearance floor kept by every piece (at most half its initial clearance).
        tol: relative decrease of the objective below which the run has converged.
        patience: steps per convergence window (static).
        n_circles: number of circles, for the validity check of the input (static).

    Returns:
        :class:`Refined` of batch shape ``(*batch,)``, its ``status`` a
        :class:`~wedgejax.Status` code per path.

    Raises:
        TypeError: not a Config, or a wrong dtype.
        ValueError: shapes other than ``(*batch, K, k)`` with K ≥ 3.
    """
    paths = as_config(paths, "paths", robots=None)
    if paths.angle.ndim < 2:
        raise ValueError(f"paths must have shape (..., K, k), got {paths.angle.shape}")
    if paths.angle.shape[-2] < 3:
        raise ValueError(f"paths need K >= 3 samples (an interior one to move), got "
                         f"{paths.angle.shape[-2]}")
    return _refine_jit(paths, max_steps=int(max_steps), learning_rate=learning_rate,
                       smoothing=smoothing, margin=margin, tol=tol, patience=int(patience),
                       n_circles=int(n_circles))
