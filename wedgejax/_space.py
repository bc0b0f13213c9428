"""The physical space Γ = ∨ₙ S¹ and the configuration space X = C²(Γ) (SPEC s.1).

A point of Γ is ``(circle k, angle θ)`` with θ ∈ [0, 1) a fraction of a turn counterclockwise;
θ = 0 is the vertex v shared by all circles and θ = 1/2 the pole p_k. A configuration is a pair
of distinct points (robot A, robot B); X = Γ × Γ − Δ.
"""

from __future__ import annotations

import dataclasses
import re
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from ._types import Angles, Array, ArrayLike, Circles, Int, Scalar

__all__ = [
    "Config",
    "Status",
    "vertex_distance",
    "gamma_distance",
    "config_distance",
    "collides",
    "separation",
    "linear_min_separation",
    "status",
    "validate",
]


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Config:
    """A batch of configurations P = (a, b) ∈ X.

    Attributes:
        circle: int32 ``(*batch, 2)``, circle index (0-based) of robots A and B.
        angle: float ``(*batch, 2)``, angle θ ∈ [0, 1) of robots A and B.

    Build one from array-likes with :meth:`Config.of`, or from text with :meth:`Config.parse`.
    Subnormal angles (below ~1e-38 in float32) are flushed to zero by XLA on CPU: they count as
    the vertex.
    """

    circle: Circles
    angle: Angles

    @classmethod
    def of(cls, circle: ArrayLike, angle: ArrayLike, dtype: Any = None) -> Config:
        """Convert array-likes: circles to int32, angles to ``dtype`` (default float dtype)."""
        circle = jnp.asarray(circle, dtype=jnp.int32)
        angle = jnp.asarray(angle, dtype=dtype if dtype is not None else jnp.result_type(float))
        return cls(circle=circle, angle=angle)

    @classmethod
    def parse(cls, text: str) -> Config:
        """Parse ``"A=1:0.20,B=2:0.70"`` (circles numbered from 1, as in the paper)."""
        pattern = r"\s*A\s*=\s*(\d+)\s*:\s*([^,\s]+)\s*,\s*B\s*=\s*(\d+)\s*:\s*([^,\s]+)\s*"
        match = re.fullmatch(pattern, text)
        if match is None:
            raise ValueError(
                f"cannot parse configuration {text!r}; expected 'A=<circle>:<angle>,"
                "B=<circle>:<angle>' with circles numbered from 1, e.g. 'A=1:0.20,B=2:0.70'"
            )
        ca, ta, cb, tb = match.groups()
        try:
            angles = [float(ta), float(tb)]
        except ValueError:
            raise ValueError(f"angles in {text!r} must be numbers") from None
        return cls.of([int(ca) - 1, int(cb) - 1], angles)

    @property
    def shape(self) -> tuple[int, ...]:
        """The batch shape (all axes but the robot axis)."""
        return tuple(jnp.shape(self.angle)[:-1])

    def __getitem__(self, index: Any) -> Config:
        """Index the batch axes: ``cfg[3]``, ``cfg[:, 0]``."""
        index = index if isinstance(index, tuple) else (index,)
        return Config(self.circle[(*index, Ellipsis, slice(None))],
                      self.angle[(*index, Ellipsis, slice(None))])

    def __str__(self) -> str:
        if self.shape:
            return f"Config(batch shape {self.shape})"
        return _text(np.asarray(self.circle), np.asarray(self.angle))


def _text(circle, angle, digits: int = 4) -> str:
    """One configuration as ``A=c:θ,B=c:θ`` text, circles numbered from 1 (:meth:`Config.parse`)."""
    (ca, cb), (ta, tb) = circle, angle
    return f"A={ca + 1}:{ta:.{digits}g},B={cb + 1}:{tb:.{digits}g}"


def safe_divide(num, den, default: float = 0.0):
    """``num / den`` where ``den ≠ 0``, else ``default``; the double-where keeps the gradient
    finite (0) on the excluded branch."""
    ok = den != 0
    return jnp.where(ok, num / jnp.where(ok, den, 1.0), default)


def vertex_distance(angle: Scalar) -> Scalar:
    """δ(θ) = min(θ, 1 − θ): geodesic distance from a point at angle θ to the vertex v."""
    return jnp.minimum(angle, 1.0 - angle)


def gamma_distance(circle1: Int[Array, "*b"], angle1: Scalar, circle2: Int[Array, "*b"],
                   angle2: Scalar) -> Scalar:
    """Geodesic distance on Γ: ``min(|θ−θ'|, 1−|θ−θ'|)`` on one circle, ``δ(θ)+δ(θ')`` otherwise.

    The two formulas agree when either point is the vertex, so circle labels at v do not matter.
    """
    diff = jnp.abs(angle1 - angle2)
    same = jnp.minimum(diff, 1.0 - diff)
    return jnp.where(circle1 == circle2, same, vertex_distance(angle1) + vertex_distance(angle2))


def config_distance(p: Config, q: Config) -> Scalar:
    """Distance on X: the larger of the two robots' geodesic distances (product sup metric)."""
    d = gamma_distance(p.circle, p.angle, q.circle, q.angle)
    return jnp.max(d, axis=-1)


def separation(cfg: Config) -> Scalar:
    """Geodesic distance between robot A and robot B (0 exactly at a collision)."""
    return gamma_distance(cfg.circle[..., 0], cfg.angle[..., 0],
                          cfg.circle[..., 1], cfg.angle[..., 1])


def linear_min_separation(circle: Circles, start: Angles, end: Angles) -> Scalar:
    """Exact minimum separation of A and B while each moves linearly in θ on its circle.

    Each robot goes from ``start`` to ``end`` (angles in [0, 1], not crossing v inside the move;
    θ = 1 is v reached from above), both at proportional speed. On different circles the
    separation δ(θ_A) + δ(θ_B) is concave along the move, so its minimum is at an end. On one
    circle it is the distance of the linear function θ_A − θ_B to the integers, which vanishes
    iff that function crosses an integer and is otherwise smallest at an end.
    """
    ends = jnp.minimum(
        gamma_distance(circle[..., 0], start[..., 0], circle[..., 1], start[..., 1]),
        gamma_distance(circle[..., 0], end[..., 0], circle[..., 1], end[..., 1]),
    )
    # An integer inside [min, max] of θ_A − θ_B (a collision at an end is in ``ends``).
    d0 = start[..., 0] - start[..., 1]
    d1 = end[..., 0] - end[..., 1]
    crosses = jnp.floor(jnp.minimum(d0, d1)) < jnp.floor(jnp.maximum(d0, d1))
    same = circle[..., 0] == circle[..., 1]
    return jnp.where(same & crosses, 0.0, ends)


def collides(cfg: Config) -> Array:
    """True where A and B occupy the same point of Γ (the diagonal Δ removed from Γ × Γ)."""
    return separation(cfg) == 0


class Status:
    """Validity codes carried by plans (failure as data). ``OK`` is 0; the rest name the reason."""

    OK = 0
    NAN = 1
    ANGLE_RANGE = 2
    CIRCLE_RANGE = 3
    COLLISION = 4

    MESSAGES = {
        OK: "valid",
        NAN: "angle is NaN or infinite",
        ANGLE_RANGE: "angle outside [0, 1)",
        CIRCLE_RANGE: "circle index out of range",
        COLLISION: "collision: both robots at the same point",
    }


def status(cfg: Config, n_circles: int = 3) -> Int[Array, "*batch"]:
    """Per-configuration :class:`Status` code (0 = valid); traceable, usable inside ``jit``.

    The first failing check wins, in the order NaN, angle range, circle range, collision.
    """
    angle, circle = cfg.angle, cfg.circle
    finite = jnp.all(jnp.isfinite(angle), axis=-1)
    in_range = jnp.all((angle >= 0) & (angle < 1), axis=-1)
    circle_ok = jnp.all((circle >= 0) & (circle < n_circles), axis=-1)
    code = jnp.where(collides(cfg), Status.COLLISION, Status.OK)
    code = jnp.where(circle_ok, code, Status.CIRCLE_RANGE)
    code = jnp.where(in_range, code, Status.ANGLE_RANGE)
    return jnp.where(finite, code, Status.NAN).astype(jnp.int32)


_status_jit = jax.jit(status, static_argnames="n_circles")


def validate(cfg: Config, n_circles: int = 3, name: str = "cfg") -> Config:
    """Check ``cfg`` eagerly; raise ``ValueError`` naming the first bad batch index and reason.

    Checks the container (a :class:`Config`), dtypes (integer circles, floating angles), shapes
    (both ``(*batch, 2)``, equal), then each configuration (:func:`status`). Returns ``cfg``.
    """
    if not isinstance(cfg, Config):
        raise TypeError(f"{name} must be a wedgejax.Config, got {type(cfg).__name__}")
    circle, angle = np.asarray(cfg.circle), np.asarray(cfg.angle)
    if not np.issubdtype(circle.dtype, np.integer):
        raise ValueError(f"{name}.circle must have an integer dtype, got {circle.dtype}")
    if not np.issubdtype(angle.dtype, np.floating):
        raise ValueError(f"{name}.angle must have a floating dtype, got {angle.dtype}")
    if angle.ndim < 1 or angle.shape[-1] != 2 or circle.shape != angle.shape:
        raise ValueError(
            f"{name}.circle and {name}.angle must both have shape (..., 2) (robots A, B), "
            f"got {circle.shape} and {angle.shape}"
        )
    # One compiled kernel (cached, also by the persistent compilation cache), not op by op.
    codes = np.asarray(_status_jit(Config(circle, angle), n_circles=int(n_circles)))
    bad = np.argwhere(codes != Status.OK)
    if len(bad):
        index = tuple(int(i) for i in bad[0]) if codes.ndim else ()
        where = f"{name}[{', '.join(map(str, index))}]" if index else name
        reason = Status.MESSAGES[int(codes[index])]
        if codes[index] == Status.CIRCLE_RANGE:
            reason += (f" (n_circles={n_circles}: circle indices 0 … {n_circles - 1}, "
                       f"written 1 … {n_circles} in 'A=c:θ' text)")
        detail = (f"circle={circle[index].tolist()}, angle={angle[index].tolist()} "
                  f"({_text(circle[index], angle[index], digits=6)})")
        more = f" ({len(bad)} invalid in total)" if len(bad) > 1 else ""
        raise ValueError(f"invalid configuration {where}: {reason}; {detail}{more}")
    return cfg
