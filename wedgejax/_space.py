"""The physical space Γ = ∨ₙ S¹ and the configuration space X = Conf_k(Γ) of k robots.

A point of Γ is ``(circle c, angle θ)`` with θ ∈ [0, 1) a fraction of a turn counterclockwise;
θ = 0 is the vertex v shared by all circles and θ = 1/2 the pole p_c. A configuration is a
tuple of k pairwise distinct points (robots A, B, C, …); for the paper's two robots
X = Γ × Γ − Δ. The last axis of every array of a :class:`Config` is the robot axis.
"""

from __future__ import annotations

import dataclasses
import math
import re
import string
import typing
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from ._jit import eager_jit
from ._status import Status
from ._types import Angles, Array, ArrayLike, Circles, Float, Int, Numeric, Scalar

__all__ = [
    "Config",
    "as_config",
    "vertex_distance",
    "gamma_distance",
    "config_distance",
    "collides",
    "separation",
    "linear_min_separation",
    "status",
    "validate",
    "robot_pairs",
    "count_robots",
    "lead",
    "check_int32",
    "entry_name",
]


_INT32_MAX = int(np.iinfo(np.int32).max)
_DTYPE_SENTINEL = int(np.iinfo(np.int32).min)
"""Circle value that marks, inside ``jit``, a configuration given with a wrong dtype."""

_FLOAT16 = (np.dtype(np.float16), np.dtype(jnp.bfloat16))

LETTERS = string.ascii_uppercase
"""Robot letters in text: robot ``i`` is ``LETTERS[i]`` (at most 26 robots in text)."""


# Not checked by jaxtyping's import hook: JAX rebuilds this pytree through __init__ with
# non-array leaves (vmap axes, tree_map results), and a wrong dtype must reach the checks.
@typing.no_type_check
@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Config:
    """A batch of configurations of k robots, P = (a, b, …) ∈ X (k = 2 for the paper).

    Angles are fractions of a turn: θ ∈ [0, 1), counterclockwise, θ = 0 the vertex v and
    θ = ½ the pole. Circles are numbered from 0 in arrays and from 1 in text
    (``"A=1:0.2,B=2:0.7"``, ``"A=1:0.2,B=2:0.7,C=3:0.5"``, :meth:`Config.parse`).

    Attributes:
        circle: int ``(*batch, k)``, circle index (0-based) of robots A, B, C, ….
        angle: float ``(*batch, k)``, angle θ ∈ [0, 1) of robots A, B, C, ….

    Build one from array-likes with :meth:`Config.of`, or from text with :meth:`Config.parse`.
    Every public function checks a Config argument the same way (:func:`as_config`): circles
    of any integer dtype, angles of a float dtype (float16/bfloat16 promoted to float32).
    Subnormal angles (below ~1e-38 in float32) are flushed to zero by XLA on CPU: they count as
    the vertex. With 64-bit mode off, ``jax.jit`` narrows int64 arguments to int32 by wrapping
    (2³² becomes 0) before any function sees them: inside a caller's ``jit`` such a circle
    cannot be detected and is planned as the wrapped value; eagerly it is out of range.
    """

    circle: Circles
    angle: Angles

    @classmethod
    def of(cls, circle: ArrayLike, angle: ArrayLike, dtype: Any = None) -> Config:
        """Build a Config from array-likes, refusing wrong dtypes instead of casting them.

        Args:
            circle: integers ``(*batch, k)`` (Python ints or an integer array of any width).
                Values are range-checked before the conversion to int32, so that 2**32 stays
                out of range instead of wrapping to circle 0 (eagerly; under ``jit`` an int64
                argument arrives narrowed already).
            angle: floats ``(*batch, k)``, fractions of a turn (Python numbers or a float
                array; float16/bfloat16 are promoted).
            dtype: float dtype of the angles, at least 32 bits (default: JAX's default float).

        Returns:
            A Config with int32 circles and ``dtype`` angles.

        Raises:
            TypeError: a float, bool or object circle array, an integer, bool or complex angle
                array, or a ``dtype`` that is not a float of at least 32 bits.
            ValueError: shapes that are not both ``(*batch, k)`` with k ≥ 1.
        """
        if dtype is not None and (not jnp.issubdtype(dtype, jnp.floating)
                                  or np.dtype(dtype).itemsize < 4):
            raise TypeError(f"dtype must be a float dtype of at least 32 bits, got {dtype}")
        dtype = jnp.result_type(float) if dtype is None else dtype
        angles = _as_array(angle, python_float=True)
        if jnp.issubdtype(angles.dtype, jnp.floating):
            angles = angles.astype(dtype)
        return as_config(cls(_as_array(circle), angles), "cfg", robots=None)

    @classmethod
    def parse(cls, text: str, n_circles: int | None = None, robots: int | None = None
              ) -> Config:
        """Parse ``"A=1:0.20,B=2:0.70"`` or ``"A=1:0.2,B=2:0.7,C=3:0.5"``: k robots lettered
        A, B, C, … in order, circles numbered from 1, angles fractions of a turn.

        Args:
            text: ``A=<circle>:<angle>,B=<circle>:<angle>,…``, spaces allowed.
            n_circles: if given, circles must be 1 … ``n_circles``.
            robots: if given, the number of robots k the text must have.

        Returns:
            An unbatched Config of shape ``(k,)`` (circles 0-based).

        Raises:
            ValueError: text that does not match, with a message saying what to change.
        """
        return _parse(cls, text, n_circles, robots)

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


_EXAMPLE = ("e.g. 'A=1:0.20,B=2:0.70' or 'A=1:0.2,B=2:0.7,C=3:0.5' (robots lettered A, B, "
            "C, … in order, circles numbered from 1, angles in fractions of a turn)")
_POINT = re.compile(r"\s*([A-Za-z])\s*=\s*([^:,\s]*)\s*:\s*([^,\s]*)\s*")


def _parse(cls, text: str, n_circles: int | None, robots: int | None) -> Config:
    """:meth:`Config.parse` with one specific message per kind of mistake."""
    items = text.split(",")
    found = [_POINT.fullmatch(item) for item in items]
    if any(m is None for m in found) or len(items) > len(LETTERS):
        first = next((i for i, m in enumerate(found) if m is None), len(LETTERS))
        raise ValueError(f"cannot parse configuration {text!r} at item {first + 1}: expected "
                         f"'A=<circle>:<angle>,B=<circle>:<angle>,…', {_EXAMPLE}")
    groups = [m.groups() for m in found if m is not None]
    _check_letters(text, [g[0] for g in groups])
    if robots is not None and len(groups) != robots:
        raise ValueError(f"{text!r} has {len(groups)} robot{'s' * (len(groups) != 1)}, "
                         f"expected {robots}")
    circles, angles = [], []
    for robot, c, t in groups:
        circles.append(_parse_circle(text, robot, c, n_circles))
        try:
            angles.append(float(t))
        except ValueError:
            raise ValueError(f"angle of robot {robot} in {text!r} must be a number, got "
                             f"{t!r}; {_EXAMPLE}") from None
    return cls.of(circles, angles)


def _check_letters(text: str, letters: list[str]) -> None:
    """The robots must be lettered A, B, C, … in order, in capitals."""
    expected = list(LETTERS[:len(letters)])
    if letters == expected:
        return
    upper = [x.upper() for x in letters]
    if upper == expected:
        raise ValueError(f"in {text!r} write the robot names in capitals: "
                         f"'{'=…,'.join(expected)}=…'")
    if sorted(upper) == expected:
        raise ValueError(f"in {text!r} robot {letters[0]} comes first: write robot A first, "
                         f"then the others in order, '{'=…,'.join(expected)}=…'")
    i = next(i for i, (a, b) in enumerate(zip(letters, expected, strict=True)) if a != b)
    raise ValueError(f"in {text!r} item {i + 1} names robot {letters[i]!r}; expected "
                     f"'{expected[i]}=<circle>:<angle>', {_EXAMPLE}")


def _parse_circle(text: str, robot: str, c: str, n_circles: int | None) -> int:
    """The 0-based circle of ``robot`` from its 1-based text ``c`` (clipped to int32)."""
    if not re.fullmatch(r"\+?\d+", c):
        raise ValueError(f"circle of robot {robot} in {text!r} must be a whole number "
                         f"≥ 1, got {c!r}; {_EXAMPLE}")
    k = int(c)
    if k < 1 or (n_circles is not None and k > n_circles):
        top = f"{n_circles}" if n_circles is not None else "n"
        raise ValueError(f"circle of robot {robot} in {text!r} must be 1 … {top} "
                         f"(circles are numbered from 1), got {c}")
    return min(k - 1, _INT32_MAX)


def _number(x: float | np.floating, digits: int = 6) -> str:
    """A float with ``digits`` significant digits, no float noise (0.3f32 → ``0.3``)."""
    return f"{float(x):.{digits}g}"


def _text(circle, angle, digits: int = 6) -> str:
    """One configuration as ``A=c:θ,B=c:θ,…`` text, circles numbered from 1
    (:meth:`Config.parse`); more than 26 robots have no letters and print as arrays."""
    if len(circle) > len(LETTERS):
        return f"Config(circle={np.asarray(circle).tolist()}, angle={np.asarray(angle).tolist()})"
    return ",".join(f"{LETTERS[i]}={int(c) + 1}:{_number(t, digits)}"
                    for i, (c, t) in enumerate(zip(circle, angle, strict=True)))


def _as_array(x: Any, python_float: bool = False) -> Any:
    """A jax/numpy array or NumPy scalar as it is; anything else through NumPy (Python floats if
    asked). Not yet a checked Config field, hence ``Any``."""
    if isinstance(x, jax.Array | np.ndarray | np.generic):
        return x
    arr = np.asarray(x)
    if python_float and arr.dtype.kind in "iu":
        arr = arr.astype(np.float64)            # Python ints written as angles (0 for v)
    return arr


def _dtype_error(name: str, field: str, dtype) -> TypeError:
    if field == "circle":
        return TypeError(f"{name}.circle must have an integer dtype (circle indices, any "
                         f"width), got {dtype}; convert explicitly if the values are whole")
    return TypeError(f"{name}.angle must have a float dtype (fractions of a turn), got {dtype}")


def as_config(cfg: Any, name: str = "cfg", robots: int | None = 2) -> Config:
    """The one check of a Config argument: container, shapes and dtypes, no value checks.

    Circles of any integer dtype become int32 with their values clipped to [−1, 2³¹ − 1]
    first (an out-of-range circle stays out of range); float16/bfloat16 angles become float32
    (exactly). Under ``jit`` a wrong dtype cannot raise on values, so the configurations are
    marked instead and :func:`status` reports :attr:`Status.DTYPE` for them.

    Args:
        cfg: the argument to check.
        name: its name in messages.
        robots: the number of robots the caller takes (the last axis), or None for any k ≥ 1.

    Returns:
        A Config with int32 circles and float angles, same shapes.

    Raises:
        TypeError: ``cfg`` is not a Config, or (eagerly) has a wrong dtype.
        ValueError: circle and angle shapes are not both ``(*batch, robots)``.
    """
    if not isinstance(cfg, Config):
        raise TypeError(f"{name} must be a wedgejax.Config, got {type(cfg).__name__}")
    circle, angle = _as_array(cfg.circle), _as_array(cfg.angle)
    k = np.shape(angle)[-1] if np.ndim(angle) else 0
    if k < 1 or (robots is not None and k != robots) or np.shape(circle) != np.shape(angle):
        want = (f"(..., {robots}) (robots {', '.join(LETTERS[:robots])})"
                if robots is not None and robots <= len(LETTERS) else f"(..., {robots or 'k'})")
        raise ValueError(f"{name}.circle and {name}.angle must both have shape {want}, "
                         f"got {np.shape(circle)} and {np.shape(angle)}")
    circle_ok = jnp.issubdtype(circle.dtype, jnp.integer)
    angle_ok = jnp.issubdtype(angle.dtype, jnp.floating)
    if not (circle_ok and angle_ok):
        traced = isinstance(circle, jax.core.Tracer) or isinstance(angle, jax.core.Tracer)
        if not traced:
            raise _dtype_error(name, "circle" if not circle_ok else "angle",
                               circle.dtype if not circle_ok else angle.dtype)
        float_dtype = angle.dtype if angle_ok else jnp.result_type(float)
        return Config(jnp.full(np.shape(circle), _DTYPE_SENTINEL, jnp.int32),
                      jnp.full(np.shape(angle), jnp.nan, float_dtype))
    circle = _int32_circles(circle)
    if angle.dtype in _FLOAT16:
        angle = angle.astype(np.float32)
    if circle is cfg.circle and angle is cfg.angle and isinstance(circle, jax.Array) \
            and isinstance(angle, jax.Array):
        return cfg
    return Config(jnp.asarray(circle), jnp.asarray(angle))


def count_robots(**configs: Any) -> int:
    """The number of robots k, the last axis shared by the Config arguments (static).

    Args:
        **configs: the Config arguments by name (``start=…, goal=…``).

    Returns:
        k ≥ 1.

    Raises:
        TypeError: an argument that is not a Config.
        ValueError: circle and angle shapes that are not both ``(*batch, k)`` with k ≥ 1, or
            arguments with different numbers of robots.
    """
    counts = {}
    for name, cfg in configs.items():
        if not isinstance(cfg, Config):
            raise TypeError(f"{name} must be a wedgejax.Config, got {type(cfg).__name__}")
        shape = np.shape(cfg.angle)
        if not shape or shape[-1] < 1 or np.shape(cfg.circle) != shape:
            raise ValueError(f"{name}.circle and {name}.angle must both have shape (..., k) "
                             f"with k >= 1 robots, got {np.shape(cfg.circle)} and {shape}")
        counts[name] = shape[-1]
    if len(set(counts.values())) > 1:
        said = " and ".join(f"{name} has {k} robot{'s' * (k != 1)}"
                            for name, k in counts.items())
        raise ValueError(f"{said}: every configuration must have the same number k of robots "
                         f"(the last axis)")
    return next(iter(counts.values()))


def _int32_circles(circle):
    """Integer circles of any width as int32, clipped to [−1, 2³¹ − 1] before the cast."""
    if circle.dtype == np.int32:
        return circle
    if circle.dtype.itemsize > 4 or (circle.dtype.kind == "u" and circle.dtype.itemsize == 4):
        lib = np if isinstance(circle, np.ndarray | np.generic) else jnp
        circle = lib.minimum(circle, _INT32_MAX) if circle.dtype.kind == "u" \
            else lib.clip(circle, -1, _INT32_MAX)
    return circle.astype(np.int32)


def entry_name(name: str, index: tuple[int, ...]) -> str:
    """How a message names one entry of an argument: ``name[i, j]``, or ``name`` for a
    scalar (``index == ()``)."""
    return f"{name}[{', '.join(map(str, index))}]" if index else name


def check_int32(x: Any, name: str) -> None:
    """Eagerly: refuse integers that do not fit int32 before a ``jit`` boundary narrows them.

    With 64-bit mode off ``jax.jit`` converts an int64 argument to int32 by wrapping (2³² to
    0); a traced ``x`` has been converted already and is not checked.

    Args:
        x: an integer array-like (anything else is left to the caller's checks).
        name: its name in messages.

    Raises:
        ValueError: naming the first entry outside [−2³¹, 2³¹ − 1].
    """
    if isinstance(x, jax.core.Tracer):
        return
    arr = _as_array(x)
    if arr.dtype.kind not in "iu" or np.can_cast(arr.dtype, np.int32):
        return
    values = np.asarray(arr)
    bad = (values < np.iinfo(np.int32).min) | (values > _INT32_MAX)
    if bad.any():
        index = tuple(int(i) for i in np.argwhere(bad)[0])
        raise ValueError(f"{entry_name(name, index)} = {int(values[index])} does not fit in "
                         "int32 (circles are int32 in the kernels, where it would wrap around)")


def as_float(x: Any, name: str, dtype: Any) -> Array:
    """``x`` as a float array of ``dtype``: Python numbers and float arrays only.

    Args:
        x: the value.
        name: its name in messages.
        dtype: the float dtype wanted.

    Returns:
        A jax array of ``dtype``, the shape of ``x``.

    Raises:
        TypeError: an integer, bool, complex or object array.
    """
    arr = _as_array(x, python_float=True)
    if not jnp.issubdtype(arr.dtype, jnp.floating):
        raise TypeError(f"{name} must be a float (or a float array), got dtype {arr.dtype}")
    return jnp.asarray(arr, dtype)


def common_float(*dtypes) -> np.dtype:
    """The float dtype that holds every one of ``dtypes`` exactly (NumPy's promotion of floats),
    as JAX would store it (float64 only with x64 enabled).

    Explicit on purpose: mixing a float32 start with a float64 goal is a decision of the caller
    that the library makes visible, not an implicit promotion inside a kernel.
    """
    return jax.dtypes.canonicalize_dtype(np.result_type(*(np.dtype(d) for d in dtypes)))


def below_one(dtype) -> float:
    """The largest float of ``dtype`` below 1."""
    return float(1.0 - jnp.finfo(dtype).epsneg)


def lead(x: Any, ndim: int) -> Any:
    """``x`` with leading axes of length 1 added up to ``ndim`` axes (NumPy or JAX): explicit
    broadcasting, as ``jax_numpy_rank_promotion="raise"`` asks for."""
    return x.reshape((1,) * (ndim - x.ndim) + tuple(x.shape))


def safe_divide(num, den, default: float = 0.0):
    """``num / den`` where ``den ≠ 0``, else ``default``; the double-where keeps the gradient
    finite (0) on the excluded branch."""
    ok = den != 0
    return jnp.where(ok, num / jnp.where(ok, den, 1.0), default)


@eager_jit()
def vertex_distance(angle: Float[Numeric, "*batch"]) -> Scalar:
    """δ(θ) = min(θ, 1 − θ): geodesic distance from a point at angle θ to the vertex v.

    Args:
        angle: angles θ ``(*batch,)`` in [0, 1].

    Returns:
        float ``(*batch,)``.
    """
    return jnp.minimum(angle, 1.0 - angle)


@eager_jit()
def gamma_distance(circle1: Int[Numeric, "*#b"], angle1: Float[Numeric, "*#b"],
                   circle2: Int[Numeric, "*#b"], angle2: Float[Numeric, "*#b"]) -> Scalar:
    """Geodesic distance on Γ: ``min(|θ−θ'|, 1−|θ−θ'|)`` on one circle, ``δ(θ)+δ(θ')`` otherwise.

    The two formulas agree when either point is the vertex, so circle labels at v do not matter.

    Args:
        circle1: circles of the first points ``(*batch,)``.
        angle1: their angles ``(*batch,)``.
        circle2: circles of the second points ``(*batch,)``.
        angle2: their angles ``(*batch,)``.

    Returns:
        float ``(*batch,)``, at most ½ on one circle and at most 1 across circles.
    """
    circle1, angle1, circle2, angle2 = jnp.broadcast_arrays(circle1, angle1, circle2, angle2)
    diff = jnp.abs(angle1 - angle2)
    same = jnp.minimum(diff, 1.0 - diff)
    return jnp.where(circle1 == circle2, same, vertex_distance(angle1) + vertex_distance(angle2))


def robot_pairs(k: int) -> np.ndarray:
    """The k(k − 1)/2 pairs i < j of k robots, as an int32 array ``(P, 2)``."""
    return np.stack(np.triu_indices(k, 1), -1).astype(np.int32)


def _by_pairs(x, pairs: np.ndarray):
    """``x[..., k]`` → ``x[..., P, 2]``: the entries of every pair of robots."""
    return x[..., pairs]


@eager_jit()
def config_distance(p: Config, q: Config) -> Scalar:
    """Distance on X: the largest of the robots' geodesic distances (product sup metric).

    Args:
        p: configurations ``(*batch, k)``.
        q: configurations broadcast against ``p``.

    Returns:
        float ``(*batch,)``.
    """
    d = gamma_distance(p.circle, p.angle, q.circle, q.angle)
    return jnp.max(d, axis=-1)


@eager_jit()
def separation(cfg: Config) -> Scalar:
    """The least geodesic distance between two robots (0 exactly at a collision).

    For two robots the distance between A and B; for k robots the minimum over the k(k − 1)/2
    pairs; +∞ for one robot (no pair).

    Args:
        cfg: configurations ``(*batch, k)``.

    Returns:
        float ``(*batch,)``.
    """
    pairs = robot_pairs(np.shape(cfg.angle)[-1])
    circle, angle = _by_pairs(cfg.circle, pairs), _by_pairs(cfg.angle, pairs)
    d = gamma_distance(circle[..., 0], angle[..., 0], circle[..., 1], angle[..., 1])
    return jnp.min(d, axis=-1, initial=jnp.inf)


@eager_jit()
def linear_min_separation(circle: Circles, start: Angles, end: Angles) -> Scalar:
    """Exact minimum separation of the robots while each moves linearly in θ on its circle.

    The minimum over every pair of robots of the two-robot value below (+∞ for one robot).

    Each robot goes from ``start`` to ``end`` (angles in [0, 1], not crossing v inside the move;
    θ = 1 is v reached from above), both at proportional speed. On different circles the
    separation δ(θ_A) + δ(θ_B) is concave along the move, so its minimum is at an end. On one
    circle it is the distance of the linear function θ_A − θ_B to the integers, which vanishes
    iff that function crosses an integer and is otherwise smallest at an end.

    Args:
        circle: circles of the robots during the move ``(*batch, k)``.
        start: angles at the start ``(*batch, k)``.
        end: angles at the end ``(*batch, k)``.

    Returns:
        float ``(*batch,)``, 0 where the move collides.
    """
    pairs = robot_pairs(np.shape(start)[-1])
    circle, start, end = (_by_pairs(x, pairs) for x in (circle, start, end))
    ends = jnp.minimum(
        gamma_distance(circle[..., 0], start[..., 0], circle[..., 1], start[..., 1]),
        gamma_distance(circle[..., 0], end[..., 0], circle[..., 1], end[..., 1]),
    )
    # An integer inside [min, max] of θ_A − θ_B (a collision at an end is in ``ends``).
    d0 = start[..., 0] - start[..., 1]
    d1 = end[..., 0] - end[..., 1]
    crosses = jnp.floor(jnp.minimum(d0, d1)) < jnp.floor(jnp.maximum(d0, d1))
    same = circle[..., 0] == circle[..., 1]
    return jnp.min(jnp.where(same & crosses, 0.0, ends), axis=-1, initial=jnp.inf)


@eager_jit()
def collides(cfg: Config) -> Array:
    """True where two robots occupy the same point of Γ (the fat diagonal removed from Γᵏ).

    Args:
        cfg: configurations ``(*batch, k)``.

    Returns:
        bool ``(*batch,)``.
    """
    return separation(cfg) == 0


@eager_jit(static_argnames=("n_circles",))
def status(cfg: Config, n_circles: int | None = 3) -> Int[Array, "*batch"]:
    """Per-configuration :class:`Status` code (0 = valid); traceable, usable inside ``jit``.

    The first failing check wins, in the order dtype, NaN, angle range, circle range,
    collision (any two of the k robots at one point). Circles may have any integer dtype
    (compared without a cast).

    Args:
        cfg: configurations ``(*batch, k)``, k ≥ 1.
        n_circles: circles must be 0 … ``n_circles`` − 1; ``None`` checks only that they are
            ≥ 0.

    Returns:
        int32 ``(*batch,)`` codes.

    Raises:
        TypeError: ``cfg`` is not a Config.
        ValueError: shapes that are not both ``(*batch, k)`` (shapes are static, so this is
            raised under ``jit`` too).
    """
    if not isinstance(cfg, Config):
        raise TypeError(f"cfg must be a wedgejax.Config, got {type(cfg).__name__}")
    angle, circle = _as_array(cfg.angle), _as_array(cfg.circle)
    if np.ndim(angle) < 1 or np.shape(angle)[-1] < 1 or np.shape(circle) != np.shape(angle):
        raise ValueError(f"cfg.circle and cfg.angle must both have shape (..., k) with k >= 1 "
                         f"robots, got {np.shape(circle)} and {np.shape(angle)}")
    if not (jnp.issubdtype(circle.dtype, jnp.integer)
            and jnp.issubdtype(angle.dtype, jnp.floating)):
        return jnp.full(np.shape(angle)[:-1], Status.DTYPE, jnp.int32)
    angle, circle = jnp.asarray(angle), jnp.asarray(_int32_circles(circle))
    cfg = Config(circle, angle)
    finite = jnp.all(jnp.isfinite(angle), axis=-1)
    in_range = jnp.all((angle >= 0) & (angle < 1), axis=-1)
    top = _INT32_MAX if n_circles is None else n_circles
    circle_ok = jnp.all((circle >= 0) & (circle < top), axis=-1)
    code = jnp.where(collides(cfg), Status.COLLISION, Status.OK)
    code = jnp.where(circle_ok, code, Status.CIRCLE_RANGE)
    code = jnp.where(in_range, code, Status.ANGLE_RANGE)
    code = jnp.where(finite, code, Status.NAN)
    if circle.dtype == np.int32:
        code = jnp.where(jnp.any(circle == _DTYPE_SENTINEL, axis=-1), Status.DTYPE, code)
    return code.astype(jnp.int32)


_status_jit = jax.jit(status, static_argnames="n_circles")


def _eager_status(cfg: Config, n_circles: int | None) -> np.ndarray:
    """:func:`status` of every configuration of a checked ``cfg``, on the host.

    The batch is flattened and padded to a power of two with copies of its last entry (the
    codes are per configuration), so one compilation serves every batch size up to it."""
    shape, k = np.shape(cfg.angle)[:-1], np.shape(cfg.angle)[-1]
    n = math.prod(shape)
    if n == 0:
        return np.zeros(shape, np.int32)
    size = 1 << (n - 1).bit_length()

    def padded(x) -> np.ndarray:
        x = np.asarray(x).reshape(n, k)
        return np.concatenate([x, np.repeat(x[-1:], size - n, 0)]) if size > n else x

    codes = _status_jit(Config(padded(cfg.circle), padded(cfg.angle)), n_circles=n_circles)
    return np.asarray(codes)[:n].reshape(shape)


def validate(cfg: Config, n_circles: int | None = 3, name: str = "cfg",
             robots: int | None = None) -> Config:
    """Check ``cfg`` eagerly and return it converted (:func:`as_config`).

    Checks the container, shapes and dtypes (:func:`as_config`), then every configuration
    (:func:`status`); the message names the first bad batch index, the reason and the entry,
    with circles numbered from 1 as in ``A=c:θ,B=c:θ,…`` text.

    Args:
        cfg: configurations ``(*batch, k)``.
        n_circles: number of circles (``None``: circles only need to be ≥ 0).
        name: the argument's name in messages.
        robots: the number of robots k required (``None``: any k ≥ 1).

    Returns:
        ``cfg`` with int32 circles and float angles.

    Raises:
        TypeError: not a Config, or a wrong dtype.
        ValueError: wrong shapes, or an invalid configuration.
    """
    raw_circle = _as_array(getattr(cfg, "circle", None))
    cfg = as_config(cfg, name, robots=robots)
    codes = _eager_status(cfg, None if n_circles is None else int(n_circles))
    bad = np.argwhere(codes != Status.OK)
    if len(bad):
        index = tuple(int(i) for i in bad[0]) if codes.ndim else ()
        raise ValueError(_invalid_message(cfg, np.asarray(raw_circle), codes, index, name,
                                          n_circles, len(bad)))
    return cfg


def _invalid_message(cfg, raw_circle, codes, index, name, n_circles, count) -> str:
    where = entry_name(name, index)
    code = int(codes[index])
    reason = Status(code).message
    circle, angle = raw_circle[index], np.asarray(cfg.angle)[index]
    if code == Status.CIRCLE_RANGE:
        reason += (f": there are {n_circles} circles (n_circles={n_circles}), numbered "
                   f"1 … {n_circles} (0 … {n_circles - 1} in arrays)" if n_circles is not None
                   else ": circle indices must be ≥ 0")
    elif code == Status.COLLISION:
        reason += "; move one robot (a different angle, or a different circle off the vertex)"
    elif code == Status.ANGLE_RANGE:
        reason += "; reduce the angle mod 1 (1.25 turns is 0.25)"
    detail = f"the entry is {_text(circle, angle)} (circles numbered from 1)"
    more = f" ({count} invalid in total)" if count > 1 else ""
    return f"invalid configuration {where}: {reason}; {detail}{more}"
