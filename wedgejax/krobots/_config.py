"""Configurations of k robots on Γ = ∨ₙ S¹: text form, validity codes, eager validation.

A configuration of k robots is a :class:`wedgejax.Config` whose arrays have shape
``(*batch, k)``; robot ``i`` is lettered ``"ABC…"[i]`` in text. A collision is any two robots
at one point of Γ, so at most one robot is at the vertex v (θ = 0, on any circle). Text,
validity codes and validation are those of :mod:`wedgejax._space`, which take any k; the names
here are their k-robot spellings.
"""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np

from .._space import LETTERS, Config, _text, status, validate
from .._status import Status
from .._types import Array, Int

__all__ = ["LETTERS", "parse_k", "format_k", "status_k", "validate_k", "CYCLIC_ORDER"]

CYCLIC_ORDER = Status.CYCLIC_ORDER
"""Status of a pair on one circle (n = 1) whose cyclic orders of the robots differ: the two
configurations lie in different path components of Conf_k(S¹), so no path joins them."""


def parse_k(text: str) -> Config:
    """Parse ``"A=1:0.2,B=2:0.7,C=3:0.5"`` into a Config of shape ``(k,)``
    (:meth:`wedgejax.Config.parse`).

    Args:
        text: comma-separated ``letter=circle:angle`` items, robots lettered A, B, C, … in
            order with none missing, circles numbered from 1.

    Returns:
        Config with int32 circles (0-based) and float angles, both of shape ``(k,)``.

    Raises:
        ValueError: on a malformed item, a letter out of order, or an angle that is not a number.
    """
    return Config.parse(text)


def format_k(cfg: Config, digits: int = 4) -> str:
    """One configuration as ``A=c:θ,B=c:θ,…`` text (circles from 1), the inverse of
    :func:`parse_k` up to ``digits`` significant digits (``str(cfg)`` prints 6).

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
    return _text(circle, angle, digits)


def status_k(cfg: Config, n_circles: int) -> Int[Array, "*batch"]:
    """Per-configuration :class:`wedgejax.Status` code for k robots (0 = valid); traceable
    (:func:`wedgejax.status`).

    Args:
        cfg: Config of shape ``(*batch, k)``.
        n_circles: number of circles (static).

    Returns:
        int32 ``(*batch,)``: the first failing check in the order NaN, angle range, circle
        range, collision (any two robots at one point of Γ).
    """
    return status(cfg, n_circles)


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
    """Check a k-robot configuration eagerly (:func:`check_container`, then
    :func:`wedgejax.validate`).

    Args:
        cfg: Config of shape ``(*batch, k)`` (concrete arrays).
        n_circles: number of circles.
        name: the name used in error messages.

    Returns:
        ``cfg`` with int32 circles.

    Raises:
        ValueError: naming the first invalid batch index, the reason and the entry in
            ``A=c:θ,…`` text; also the errors of :func:`check_container`.
    """
    check_container(cfg, name)
    return validate(cfg, int(n_circles), name)


def raise_invalid(cfg: Config, index: tuple, code: int, name: str, count: int = 1) -> None:
    """Raise the ``ValueError`` of validation for the entry ``cfg[index]`` with ``code``."""
    where = f"{name}[{', '.join(map(str, index))}]" if index else name
    reason = Status(code).message
    circle, angle = np.asarray(cfg.circle)[index], np.asarray(cfg.angle)[index]
    detail = f"the entry is {_text(circle, angle)} (circles numbered from 1)"
    more = f" ({count} invalid in total)" if count > 1 else ""
    raise ValueError(f"invalid configuration {where}: {reason}; {detail}{more}")
