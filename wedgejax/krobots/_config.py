"""Configurations of k robots on Γ = ∨ₙ S¹: text form, validity codes, eager validation.

A configuration of k robots is a :class:`wedgejax.Config` whose arrays have shape
``(*batch, k)``; robot ``i`` is lettered ``"ABC…"[i]`` in text. A collision is any two robots
at one point of Γ, so at most one robot is at the vertex v (θ = 0, on any circle).
"""

from __future__ import annotations

import re
import string

import jax
import jax.numpy as jnp
import numpy as np

from .._space import Config, gamma_distance
from .._status import Status
from .._types import Array, Int

__all__ = ["LETTERS", "parse_k", "format_k", "status_k", "validate_k", "CYCLIC_ORDER"]

LETTERS = string.ascii_uppercase
"""Robot letters: robot ``i`` is ``LETTERS[i]`` (at most 26 robots in text)."""

CYCLIC_ORDER = Status.CYCLIC_ORDER
"""Status of a pair on one circle (n = 1) whose cyclic orders of the robots differ: the two
configurations lie in different path components of Conf_k(S¹), so no path joins them."""

_ITEM = re.compile(r"\s*([A-Z])\s*=\s*(\d+)\s*:\s*([^,\s]+)\s*")


def parse_k(text: str) -> Config:
    """Parse ``"A=1:0.2,B=2:0.7,C=3:0.5"`` into a Config of shape ``(k,)``.

    Args:
        text: comma-separated ``letter=circle:angle`` items, robots lettered A, B, C, … in
            order with none missing, circles numbered from 1.

    Returns:
        Config with int32 circles (0-based) and float angles, both of shape ``(k,)``.

    Raises:
        ValueError: on a malformed item, a letter out of order, or an angle that is not a number.
    """
    items = text.split(",")
    circles, angles = [], []
    for i, item in enumerate(items):
        match = _ITEM.fullmatch(item)
        if match is None or i >= len(LETTERS) or match.group(1) != LETTERS[i]:
            expected = LETTERS[i] if i < len(LETTERS) else "?"
            raise ValueError(
                f"cannot parse configuration {text!r} at item {i + 1} ({item.strip()!r}); "
                f"expected '{expected}=<circle>:<angle>' (robots lettered A, B, C, … in order, "
                "circles numbered from 1), e.g. 'A=1:0.2,B=2:0.7,C=3:0.5'")
        letter, circle, angle = match.groups()
        try:
            angles.append(float(angle))
        except ValueError:
            raise ValueError(f"angle of robot {letter} in {text!r} must be a number, "
                             f"got {angle!r}") from None
        if int(circle) < 1:
            raise ValueError(f"circle of robot {letter} in {text!r} must be >= 1 "
                             f"(circles are numbered from 1), got {circle}")
        circles.append(int(circle) - 1)
    return Config.of(circles, angles)


def format_k(cfg: Config, digits: int = 4) -> str:
    """One configuration as ``A=c:θ,B=c:θ,…`` text (circles from 1), the inverse of
    :func:`parse_k` up to ``digits`` significant digits.

    Args:
        cfg: an unbatched Config of shape ``(k,)``.
        digits: significant digits of the angles.

    Returns:
        The text.

    Raises:
        ValueError: if ``cfg`` is batched or has more robots than letters.
    """
    circle, angle = np.asarray(cfg.circle), np.asarray(cfg.angle)
    if circle.ndim != 1 or circle.shape != angle.shape or len(circle) > len(LETTERS):
        raise ValueError(f"format_k takes one configuration of shape (k,) with k <= 26, got "
                         f"circle {circle.shape}, angle {angle.shape}")
    return ",".join(f"{LETTERS[i]}={int(c) + 1}:{float(t):.{digits}g}"
                    for i, (c, t) in enumerate(zip(circle, angle, strict=True)))


def pair_indices(k: int) -> tuple[np.ndarray, np.ndarray]:
    """The k(k−1)/2 robot pairs (i < j) as two index arrays."""
    i, j = np.triu_indices(k, 1)
    return i.astype(np.int32), j.astype(np.int32)


def status_k(cfg: Config, n_circles: int) -> Int[Array, "*batch"]:
    """Per-configuration :class:`wedgejax.Status` code for k robots (0 = valid); traceable.

    Args:
        cfg: Config of shape ``(*batch, k)``.
        n_circles: number of circles (static).

    Returns:
        int32 ``(*batch,)``: the first failing check in the order NaN, angle range, circle
        range, collision (any two robots at one point of Γ).
    """
    angle, circle = cfg.angle, cfg.circle
    i, j = pair_indices(angle.shape[-1])
    gap = gamma_distance(circle[..., i], angle[..., i], circle[..., j], angle[..., j])
    code = jnp.where(jnp.any(gap == 0, axis=-1), Status.COLLISION, Status.OK)
    code = jnp.where(jnp.all((circle >= 0) & (circle < n_circles), -1), code,
                     Status.CIRCLE_RANGE)
    code = jnp.where(jnp.all((angle >= 0) & (angle < 1), -1), code, Status.ANGLE_RANGE)
    return jnp.where(jnp.all(jnp.isfinite(angle), -1), code, Status.NAN).astype(jnp.int32)


_status_jit = jax.jit(status_k, static_argnames="n_circles")


def check_container(cfg: Config, name: str, n_robots: int | None = None) -> tuple[int, ...]:
    """Check container, dtypes and shapes of a k-robot Config; return its batch shape.

    Raises:
        TypeError: if ``cfg`` is not a Config.
        ValueError: on a non-integer circle or non-floating angle dtype, mismatched shapes,
            no robot axis, or a number of robots other than ``n_robots``.
    """
    if not isinstance(cfg, Config):
        raise TypeError(f"{name} must be a wedgejax.Config, got {type(cfg).__name__}")
    circle, angle = cfg.circle, cfg.angle
    if not jnp.issubdtype(jnp.result_type(circle), jnp.integer):
        raise ValueError(f"{name}.circle must have an integer dtype, got "
                         f"{jnp.result_type(circle)}")
    if not jnp.issubdtype(jnp.result_type(angle), jnp.floating):
        raise ValueError(f"{name}.angle must have a floating dtype, got "
                         f"{jnp.result_type(angle)}")
    if jnp.ndim(angle) < 1 or jnp.shape(circle) != jnp.shape(angle) or jnp.shape(angle)[-1] < 1:
        raise ValueError(f"{name}.circle and {name}.angle must both have shape (..., k) with "
                         f"k >= 1 robots, got {jnp.shape(circle)} and {jnp.shape(angle)}")
    if n_robots is not None and jnp.shape(angle)[-1] != n_robots:
        raise ValueError(f"{name} has {jnp.shape(angle)[-1]} robots, expected {n_robots}")
    return tuple(jnp.shape(angle)[:-1])


def validate_k(cfg: Config, n_circles: int, name: str = "cfg") -> Config:
    """Check a k-robot configuration eagerly (:func:`check_container`, then :func:`status_k`).

    Args:
        cfg: Config of shape ``(*batch, k)`` (concrete arrays).
        n_circles: number of circles.
        name: the name used in error messages.

    Returns:
        ``cfg`` unchanged.

    Raises:
        ValueError: naming the first invalid batch index, the reason and the entry in
            ``A=c:θ,…`` text; also the errors of :func:`check_container`.
    """
    check_container(cfg, name)
    codes = np.asarray(_status_jit(cfg, n_circles=int(n_circles)))
    bad = np.argwhere(codes != Status.OK)
    if len(bad):
        index = tuple(int(i) for i in bad[0])
        raise_invalid(cfg, index, int(codes[index]), n_circles, name, len(bad))
    return cfg


def raise_invalid(cfg: Config, index: tuple, code: int, n_circles: int, name: str,
                  count: int = 1) -> None:
    """Raise the ``ValueError`` of validation for the entry ``cfg[index]`` with ``code``."""
    where = f"{name}[{', '.join(map(str, index))}]" if index else name
    reason = Status(code).message
    if code == Status.CIRCLE_RANGE:
        reason += (f" (n_circles={n_circles}: circle indices 0 … {n_circles - 1}, written "
                   f"1 … {n_circles} in 'A=c:θ' text)")
    entry = Config(np.asarray(cfg.circle)[index], np.asarray(cfg.angle)[index])
    detail = (f"circle={np.asarray(entry.circle).tolist()}, "
              f"angle={np.asarray(entry.angle).tolist()} ({format_k(entry, digits=6)})")
    more = f" ({count} invalid in total)" if count > 1 else ""
    raise ValueError(f"invalid configuration {where}: {reason}; {detail}{more}")
