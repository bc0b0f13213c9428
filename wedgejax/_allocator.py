"""Host memory: keep XLA:CPU's large buffers in the malloc heap instead of fresh mappings.

XLA:CPU allocates its buffers with the C library's ``malloc``. glibc serves a request above its
mmap threshold with a new memory mapping, which the kernel hands out zeroed and page by page, and
unmaps it again on ``free``. A loop that runs one kernel after another on buffers of a few MB (the
analyzer's chunks) then spends much of its time in page faults. Raising the threshold (and the
trim threshold, so that freed memory is kept for the next chunk) serves the same buffers again
from the heap. Results do not change: only where the bytes live.

This is process-wide, so the library never does it behind the caller's back: ``wedgejax analyze``
calls :func:`keep_buffers_in_heap` before its run, and a Python caller may do the same (or set
``MALLOC_MMAP_THRESHOLD_`` and ``MALLOC_TRIM_THRESHOLD_`` in the environment).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import functools
import platform

__all__ = ["keep_buffers_in_heap", "MMAP_THRESHOLD", "TRIM_THRESHOLD"]

MMAP_THRESHOLD = 256 * 2**20
"""Requests up to this many bytes come from the heap (glibc's own maximum is 32 MB on 64 bits
when it adapts the threshold by itself)."""

TRIM_THRESHOLD = 512 * 2**20
"""Free memory at the top of the heap kept for reuse before it is given back to the system."""

_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3          # glibc's mallopt parameters


@functools.cache
def _libc() -> ctypes.CDLL | None:
    if platform.system() != "Linux" or platform.libc_ver()[0] != "glibc":
        return None
    name = ctypes.util.find_library("c")
    return None if name is None else ctypes.CDLL(name)


def keep_buffers_in_heap(mmap_threshold: int = MMAP_THRESHOLD,
                         trim_threshold: int = TRIM_THRESHOLD) -> bool:
    """Set glibc's mmap and trim thresholds for this process (``mallopt``).

    Args:
        mmap_threshold: bytes; larger requests are still mapped afresh.
        trim_threshold: bytes of free heap top kept before trimming.

    Returns:
        True where both were set; False where the C library is not glibc (nothing changes).

    Raises:
        ValueError: a threshold that is not a positive integer below 2³¹.
    """
    for name, value in (("mmap_threshold", mmap_threshold), ("trim_threshold", trim_threshold)):
        if not isinstance(value, int) or isinstance(value, bool) or not 0 < value < 2**31:
            raise ValueError(f"{name} must be a positive integer below 2**31, got {value!r}")
    libc = _libc()
    if libc is None:
        return False
    return bool(libc.mallopt(_M_MMAP_THRESHOLD, mmap_threshold)) and bool(
        libc.mallopt(_M_TRIM_THRESHOLD, trim_threshold))
