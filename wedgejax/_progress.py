"""Progress of a job of several stages: one bar per stage, or plain log lines off a terminal;
and of a list of steps (:class:`Steps`): a bar on a terminal, one plain line per step elsewhere.

Each stage is titled "stage k of N: name". The bar starts after the stage's first update, so the
time spent compiling before it does not enter its rate or ETA; a terminal gets a tqdm bar, any
other stream a few plain lines (start, every tenth, end). Given the job's size
(:meth:`Stages.expect`), one line estimates its time from the first chunks measured after the
first stage's compilation.
"""

from __future__ import annotations

import sys
import time
from typing import IO, Any

from ._interrupt import check as _check_interrupt

__all__ = ["Stages", "Steps"]


class _Stage:
    def __init__(self, stages: Stages, k: int, name: str, total: int):
        self.title = f"stage {k} of {stages.count}: {name}"
        self.total, self.done, self.stages = int(total), 0, stages
        self.bar: Any = None
        self.t0 = time.perf_counter()
        self.next_line = 0.1
        stages.line(f"{self.title}: {self.total:,} pairs"
                    + (" (compiling first)" if stages.tty and total else ""))

    def update(self, n: int) -> None:
        """Count ``n`` more pairs done."""
        _check_interrupt()
        self.done += int(n)
        self.stages._observe(self, int(n))
        if self.stages.tty:
            if self.bar is None:
                from tqdm.auto import tqdm

                self.bar = tqdm(total=self.total, initial=self.done, desc=self.title,
                                unit="pair", leave=False, file=self.stages.stream)
            else:
                self.bar.update(int(n))
        elif self.total and self.done / self.total >= self.next_line and self.done < self.total:
            self.stages.line(f"{self.title}: {self.done:,} of {self.total:,} pairs")
            self.next_line = (int(10 * self.done / self.total) + 1) / 10

    def close(self) -> None:
        """End the stage with a line saying its time."""
        if self.bar is not None:
            self.bar.close()
        self.stages.line(f"{self.title}: done, {self.done:,} pairs in "
                         f"{time.perf_counter() - self.t0:.1f} s")

    def __enter__(self) -> _Stage:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def duration(seconds: float) -> str:
    """A duration in words: ``"45 s"``, ``"12 min"``, ``"3.5 h"``, ``"41 days"``."""
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    if seconds < 172800:
        return f"{seconds / 3600:.1f} h"
    return f"{seconds / 86400:,.0f} days"


class Stages:
    """The stages of a job, shown on ``stream`` (default stderr) when ``enabled``.

    Args:
        count: the number N of stages.
        enabled: False shows nothing.
        stream: where to write; a terminal gets bars, anything else plain lines.
    """

    def __init__(self, count: int, enabled: bool = True, stream: IO[str] | None = None):
        self.count, self.enabled = int(count), bool(enabled)
        self.stream = sys.stderr if stream is None else stream
        self.tty = self.enabled and bool(getattr(self.stream, "isatty", lambda: False)())
        self.k = 0
        self._expected: tuple[int, int, float] | None = None
        self._seen: tuple[_Stage, int, float, int, int] | None = None

    def line(self, text: str, bar: Any = None) -> None:
        """Write one line (when enabled), above ``bar`` if one is shown."""
        _check_interrupt()
        if self.enabled:
            if bar is not None:
                bar.write(text, file=self.stream)
            else:
                print(text, file=self.stream, flush=True)

    def expect(self, pairs: int, processes: int = 1, after: float = 5.0) -> None:
        """Estimate the job's time, once, for ``pairs`` pairs measured by ``processes``
        processes at the rate of the first stage that runs ``after`` seconds (and three
        updates) past its second update: the first waits for the compilation, the second
        may wait for a recompilation. A job too short for that gets no estimate."""
        self._expected = (int(pairs), max(1, int(processes)), float(after))
        self._seen = None

    def _observe(self, stage: _Stage, n: int) -> None:
        expected = self._expected
        if expected is None:
            return
        pairs, processes, after = expected
        now = time.perf_counter()
        if self._seen is None or self._seen[0] is not stage:
            self._seen = (stage, 1, now, 0, 0)
            return
        _, updates, t_start, counted, steps = self._seen
        if updates == 1:                               # the second update starts the clock
            self._seen = (stage, 2, now, 0, 0)
            return
        counted, steps = counted + n, steps + 1
        self._seen = (stage, updates + 1, t_start, counted, steps)
        if steps < 3 or now - t_start < after:
            return
        rate = counted / (now - t_start) * processes
        self._expected = None
        self.line(f"estimated time: about {duration(pairs / rate)} for {pairs:,} pairs at "
                  f"{rate:,.0f} pairs/s (from the first chunks; compiling not included)",
                  stage.bar)

    def stage(self, name: str, total: int) -> _Stage:
        """Start the next stage, of ``total`` pairs; use as a context manager."""
        self.k += 1
        return _Stage(self, self.k, name, total)


class Steps:
    """Progress over ``total`` named steps: a tqdm bar on a terminal, one plain line per step
    (``desc: k of N: label``) on any other stream, nothing when not ``enabled``.

    Args:
        total: the number N of steps.
        desc: what the steps are (``"figures"``).
        enabled: False shows nothing.
        stream: where to write (default stderr).
    """

    def __init__(self, total: int, desc: str, enabled: bool = True,
                 stream: IO[str] | None = None):
        self.total, self.desc, self.enabled, self.done = int(total), desc, bool(enabled), 0
        self.stream = sys.stderr if stream is None else stream
        self.tty = self.enabled and bool(getattr(self.stream, "isatty", lambda: False)())
        self.bar: Any = None
        if self.tty:
            from tqdm.auto import tqdm

            self.bar = tqdm(total=self.total, desc=desc, file=self.stream, leave=True)

    def start(self, label: str) -> None:
        """Say which step runs now (on a terminal, beside the bar)."""
        if self.bar is not None:
            self.bar.set_postfix_str(label)

    def update(self, label: str) -> None:
        """Count step ``label`` done."""
        _check_interrupt()
        self.done += 1
        if self.bar is not None:
            self.bar.update()
        elif self.enabled:
            print(f"{self.desc}: {self.done} of {self.total}: {label}", file=self.stream,
                  flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()

    def __enter__(self) -> Steps:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
