"""Ctrl-C that is never lost.

Python raises :class:`KeyboardInterrupt` in whatever Python code runs when SIGINT arrives; if
that is a garbage-collection callback (JAX registers one), the exception is printed as
"ignored" and the program runs on. The command line's handler (:func:`install`) also records
the interrupt, and the long loops call :func:`check` (each progress update, each checkpoint
written), which raises it again there.
"""

from __future__ import annotations

import signal
import sys
import threading

__all__ = ["install", "check", "pending"]

_pending = False


def _handler(signum, frame) -> None:
    global _pending
    _pending = True
    raise KeyboardInterrupt


def install() -> None:
    """Record every SIGINT of this process (main thread, Python's default handler only), and
    keep a swallowed one from printing its traceback ("Exception ignored in …")."""
    if (threading.current_thread() is threading.main_thread()
            and signal.getsignal(signal.SIGINT) is signal.default_int_handler):
        signal.signal(signal.SIGINT, _handler)
        previous = sys.unraisablehook

        def hook(unraisable) -> None:
            if not (_pending and isinstance(unraisable.exc_value, KeyboardInterrupt)):
                previous(unraisable)

        sys.unraisablehook = hook


def pending() -> bool:
    """Whether a SIGINT arrived since :func:`install`."""
    return _pending


def check() -> None:
    """Raise :class:`KeyboardInterrupt` if a SIGINT arrived (and was swallowed somewhere)."""
    if _pending:
        raise KeyboardInterrupt
