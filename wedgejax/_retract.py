"""The deformation retraction H : X × [0, 1] → X onto the network N (paper s.4.1).

Each robot keeps its circle and its side of the vertex; both distances to the vertex are scaled
by one common factor ``(1 − t) + t·λ``:

- different circles (or exactly one robot at v): α = δ(θ_A), β = δ(θ_B), λ = ½ / max(α, β);
- same circle, both off v: α, β are the distances to v along the arc that contains v,
  λ = ½ / (α + β), so that r(P) = H_1(P) is antipodal.

The formulas agree where exactly one robot is at v, so H is continuous on X. ``retract`` snaps
the end state exactly onto N (the farther robot to θ = ½, the antipode as θ_A ± ½).

``retract`` and ``homotopy`` take k robots (the last axis of the Config): for k ≠ 2 they are
r : Conf_k(Γ) → G and its deformation (:func:`~wedgejax.krobots.retract_k`,
:func:`~wedgejax.krobots.homotopy_k`), checked and masked as here.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np

from ._jit import is_concrete
from ._space import (
    Config,
    as_config,
    below_one,
    count_robots,
    entry_name,
    safe_divide,
    status,
    validate,
    vertex_distance,
)
from ._status import Status
from ._types import Array, Bool, Float
from .krobots._retract import homotopy_k, retract_k

__all__ = ["homotopy", "retract"]


def same_circle(cfg: Config) -> Bool[Array, "*batch"]:
    """True where both robots are on one circle and neither is at the vertex."""
    angle = cfg.angle
    return (cfg.circle[..., 0] == cfg.circle[..., 1]) & (angle[..., 0] > 0) & (angle[..., 1] > 0)


def _arms(cfg: Config, retracting: bool = False) -> tuple[Array, Array, Array, Array, Array]:
    """(α, β, λ, a_first, b_first): distances to v, scale factor, and which side each robot is on.

    ``a_first`` is True when robot A's distance is measured from θ = 0 upwards (θ_A = α), False
    when from θ = 1 downwards (θ_A = 1 − α); likewise ``b_first``.

    ``retracting``: λ for r alone, which with one robot at v multiplies that robot's distance 0
    and snaps the other robot to its pole, so λ carries no gradient there; its denominator is
    then detached from the gradient, which keeps 0·(−½/denom²) out of the backward pass (NaN
    when the other robot is so near v that denom² underflows). Values are unchanged.
    """
    ta, tb = cfg.angle[..., 0], cfg.angle[..., 1]
    same = same_circle(cfg)
    a_below = ta < tb
    # Same circle: the arc containing v; A is on its θ-low side iff θ_A < θ_B.
    alpha_same = jnp.where(a_below, ta, 1.0 - ta)
    beta_same = jnp.where(a_below, 1.0 - tb, tb)
    alpha_diff, beta_diff = vertex_distance(ta), vertex_distance(tb)
    alpha = jnp.where(same, alpha_same, alpha_diff)
    beta = jnp.where(same, beta_same, beta_diff)
    denom = jnp.where(same, alpha + beta, jnp.maximum(alpha, beta))
    if retracting:
        one_at_v = (alpha == 0) | (beta == 0)
        denom = jnp.where(one_at_v, jax.lax.stop_gradient(denom), denom)
    # Valid configurations have denom > 0 (distances to v); at denom = 0, λ = 1 (no scaling).
    lam = safe_divide(0.5, denom, default=1.0)
    a_first = jnp.where(same, a_below, ta <= 0.5)
    b_first = jnp.where(same, ~a_below, tb <= 0.5)
    return alpha, beta, lam, a_first, b_first


def _side(dist, first, dtype):
    """θ from a distance to v and a side; a robot off v never rounds onto v from above."""
    return jnp.where(first, dist, jnp.minimum(1.0 - dist, below_one(dtype)))


def homotopy_unchecked(cfg: Config, t) -> Config:
    """:func:`homotopy` without validation or masking (the formula itself, for any input)."""
    dtype = cfg.angle.dtype
    alpha, beta, lam, a_first, b_first = _arms(cfg)
    scale = (1.0 - t) + t * lam
    ta = _side(alpha * scale, a_first, dtype)
    tb = _side(beta * scale, b_first, dtype)
    angle = jnp.stack(jnp.broadcast_arrays(ta, tb), axis=-1).astype(dtype)
    circle = jnp.broadcast_to(cfg.circle, angle.shape)
    return Config(circle=circle, angle=angle)


def retract_unchecked(cfg: Config) -> Config:
    """:func:`retract` without validation or masking (the formula itself, for any input).

    Different circles: the farther robot exactly at θ = ½. Same circle: B exactly at θ_A ± ½,
    unless rounding would put it on v (within an ulp of a j-point preimage), where it keeps its
    own scaled distance. Angles stay in [0, 1) and a robot off v stays off v.
    """
    dtype = cfg.angle.dtype
    alpha, beta, lam, a_first, b_first = _arms(cfg, retracting=True)
    same = same_circle(cfg)
    a, b = alpha * lam, beta * lam
    # Different circles: the farther robot sits exactly at its pole.
    a = jnp.where(~same & (alpha >= beta), 0.5, a)
    b = jnp.where(~same & (beta >= alpha), 0.5, b)
    ta, tb = _side(a, a_first, dtype), _side(b, b_first, dtype)
    # Same circle: B exactly antipodal to A, on B's own side.
    antipode = jnp.where(b_first, ta - 0.5, ta + 0.5)
    snap = same & (antipode > 0) & (antipode < 1)
    tb = jnp.where(snap, antipode, tb)
    angle = jnp.stack([ta, tb], axis=-1).astype(dtype)
    return Config(circle=cfg.circle, angle=angle)


def _robots(cfg, n_circles: int | None) -> int:
    """k of ``cfg``; for k ≠ 2 the graph G depends on n, so ``n_circles`` is required."""
    k = count_robots(cfg=cfg)
    if k != 2 and n_circles is None:
        raise ValueError(f"n_circles is required for {k} robots (the retraction onto the graph "
                         f"G counts the robots on each of the n circles)")
    return k


def _formula(cfg: Config, n_circles: int | None, t=None) -> Config:
    """r (``t`` None) or H_t of two or of k robots, unmasked (:func:`_robots` checked k, n)."""
    if n_circles is None or count_robots(cfg=cfg) == 2:
        return retract_unchecked(cfg) if t is None else homotopy_unchecked(cfg, t)
    return retract_k(cfg, n_circles) if t is None else homotopy_k(cfg, t, n_circles)


def _checked(cfg, n_circles, check: bool, *others):
    """(config, status) of a public argument: validated eagerly (when ``cfg`` and ``others``
    are all concrete), else converted."""
    if check and is_concrete(cfg, *others):
        cfg = validate(cfg, n_circles, "cfg")
    else:
        cfg = as_config(cfg, "cfg", robots=None)
    return cfg, status(cfg, n_circles)


def _check_time(t) -> None:
    """Eagerly: a ``ValueError`` for a homotopy time that is NaN or outside [0, 1]."""
    if not is_concrete(t):
        return
    values = np.asarray(t)
    bad = ~((values >= 0) & (values <= 1))                          # NaN fails both
    if bad.any():
        index = tuple(int(i) for i in np.argwhere(bad)[0])
        where = entry_name("t", index)
        more = f" ({int(bad.sum())} in total)" if bad.sum() > 1 else ""
        raise ValueError(f"{where} must be in [0, 1] (the homotopy time: H_0 = id, H_1 = r), "
                         f"got {float(values[index]):.6g}{more}")


def _mask(out: Config, code) -> Config:
    """Circle −1 and NaN angles where ``code`` is not OK (the failure value inside jit)."""
    bad = (code != Status.OK)[..., None]
    return Config(jnp.where(bad, -1, out.circle), jnp.where(bad, jnp.nan, out.angle))


def homotopy(cfg: Config, t: Float[Array, "*batch"] | float, n_circles: int | None = None, *,
             check: bool = True) -> Config:
    """H_t(P): both distances to the vertex scaled by ``(1 − t) + t·λ``; H_0 = id, H_1 = r.

    For k ≠ 2 robots H_t = (1 − t)·P + t·r(P) robot by robot
    (:func:`~wedgejax.krobots.homotopy_k`).

    Args:
        cfg: configurations ``(*batch, k)``.
        t: homotopy time in [0, 1], broadcast against the batch shape.
        n_circles: number of circles for the circle-range check (``None``: circles ≥ 0;
            required for k ≠ 2).
        check: validate concrete input eagerly. With ``check=False`` nothing is validated or
            masked: the formula is evaluated as it is, for any input and any ``t``.

    Returns:
        Config ``(*broadcast(batch, t), k)``; circle −1 and NaN angles for an invalid
        configuration or a ``t`` that is NaN or outside [0, 1] (under ``jit``, where nothing
        can raise).

    Raises:
        TypeError: not a Config, or a wrong dtype (eagerly).
        ValueError: an invalid configuration (eagerly), naming the first bad batch index; a
            concrete ``t`` that is NaN or outside [0, 1], naming its first bad entry;
            ``n_circles`` missing for k ≠ 2.
    """
    _robots(cfg, n_circles)
    if not check:
        return _formula(cfg, n_circles, t)
    _check_time(t)
    cfg, code = _checked(cfg, n_circles, check, t)
    out = _formula(cfg, n_circles, t)
    t_ok = (t >= 0) & (t <= 1)                                      # NaN fails both
    code = jnp.where(t_ok, code, Status.ANGLE_RANGE)
    return _mask(out, jnp.broadcast_to(code, out.shape))


def retract(cfg: Config, n_circles: int | None = None, *, check: bool = True) -> Config:
    """r(P) = H_1(P) ∈ N, snapped exactly onto the network.

    Different circles: the farther robot exactly at θ = ½. Same circle: B exactly at θ_A ± ½,
    unless rounding would put it on v, where it keeps its own scaled distance. Angles stay in
    [0, 1) and a robot off v stays off v.

    For k ≠ 2 robots r : Conf_k(Γ) → G (:func:`~wedgejax.krobots.retract_k`).

    Args:
        cfg: configurations ``(*batch, k)``.
        n_circles: number of circles for the circle-range check (``None``: circles ≥ 0;
            required for k ≠ 2).
        check: validate concrete input eagerly; ``False`` evaluates the formula unmasked.

    Returns:
        Config ``(*batch, k)``; circle −1 and NaN angles for an invalid configuration (under
        ``jit``).

    Raises:
        TypeError: not a Config, or a wrong dtype (eagerly).
        ValueError: an invalid configuration (eagerly), naming the first bad batch index;
            ``n_circles`` missing for k ≠ 2.
    """
    _robots(cfg, n_circles)
    if not check:
        return _formula(cfg, n_circles)
    cfg, code = _checked(cfg, n_circles, check)
    return _mask(_formula(cfg, n_circles), code)
