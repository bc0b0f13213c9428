"""Integer seeds as PRNG keys, the whole seed counting whatever the precision mode."""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

__all__ = ["key_of"]

SEED_RANGE = (-2**63, 2**63 - 1)
"""The integer seeds accepted: those of a signed 64-bit integer."""


def key_of(key: Any) -> Any:
    """A PRNG key from ``key``: a key as it is, an integer seed as ``jax.random.PRNGKey`` makes
    it with 64-bit integers on.

    The key of a seed s is the two 32-bit words ``[s >> 32, s mod 2³²]`` (s as a signed 64-bit
    integer), in float32 and float64 mode alike: with 64-bit integers off ``PRNGKey`` keeps only
    the low word, so seeds 0 and 2³² drew the same numbers. For seeds in 0 … 2³² − 1 the key is
    the one ``PRNGKey`` makes in either mode.

    Args:
        key: a PRNG key (passed through) or an integer seed in −2⁶³ … 2⁶³ − 1.

    Returns:
        The key (a uint32 array ``(2,)`` for a seed).

    Raises:
        TypeError: a bool seed.
        ValueError: an integer seed outside −2⁶³ … 2⁶³ − 1.
    """
    if isinstance(key, bool | np.bool_):
        raise TypeError(f"a seed must be an integer, not a bool ({key!r})")
    if not isinstance(key, int | np.integer):
        return key
    seed = int(key)
    if not SEED_RANGE[0] <= seed <= SEED_RANGE[1]:
        raise ValueError(f"seed must be an integer in -2**63 … 2**63 - 1, got {seed}")
    word = seed % 2**64
    return jnp.asarray(np.array([word >> 32, word & 0xFFFFFFFF], np.uint32))
