"""The output folder of an analysis: manifest, per-segment results, summary; atomic writes.

Layout of a folder:

- ``manifest.json``: everything the results depend on (options, sizes, seed, planner); a run
  continues only in a folder whose manifest is its own;
- ``chunks/<group>/<segment>.npz``: the per-pair results of one segment (consecutive chunks of
  one sample group), every :class:`AnalysisResult` field;
- ``summary.json``: written last, so its presence means the run is complete.

Every file is written beside its final name and renamed over it (``os.replace`` is atomic on
POSIX file systems): a killed run leaves whole files or none, and a rerun resumes from them.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
from typing import Any

import numpy as np

from .._space import Config
from ._result import AnalysisResult

__all__ = ["RunFolder", "atomic_write", "MANIFEST", "SUMMARY", "CHUNKS"]

MANIFEST, SUMMARY, CHUNKS = "manifest.json", "summary.json", "chunks"
_SEGMENT = re.compile(r"^(\d{8})\.npz$")


def atomic_write(path: str, write) -> None:
    """Call ``write(file)`` on a temporary file beside ``path``, then rename it to ``path``."""
    folder, name = os.path.split(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".tmp", dir=folder or ".")
    try:
        with os.fdopen(fd, "wb") as fh:
            write(fh)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def _json_bytes(obj: Any) -> bytes:
    return (json.dumps(obj, indent=2) + "\n").encode()


def _differences(old: dict, new: dict, prefix: str = "") -> list[str]:
    out = []
    for k in sorted(set(old) | set(new)):
        a, b = old.get(k), new.get(k)
        if isinstance(a, dict) and isinstance(b, dict):
            out += _differences(a, b, f"{prefix}{k}.")
        elif a != b:
            out.append(f"{prefix}{k}: {a!r} there, {b!r} now")
    return out


class RunFolder:
    """An analysis output folder (module docstring).

    Args:
        out: the folder.
        manifest: what this run's results depend on (JSON values).
    """

    def __init__(self, out: str | os.PathLike, manifest: dict[str, Any]):
        self.out = os.fspath(out)
        self.manifest = json.loads(json.dumps(manifest))       # as read back from JSON
        if not self.out:
            raise ValueError("--out is empty: name an output folder")

    def path(self, *parts: str) -> str:
        return os.path.join(self.out, *parts)

    def prepare(self, restart: bool = False) -> str:
        """Check the folder and start or continue a run in it.

        Returns:
            ``"new"``, ``"resume"`` or ``"done"`` (a complete run with this manifest).

        Raises:
            ValueError: ``out`` is a file; holds files of something else; or holds a run with
                other options and ``restart`` is False (the message lists the differences).
            OSError: the folder cannot be created or written.
        """
        if os.path.exists(self.out) and not os.path.isdir(self.out):
            raise ValueError(f"--out {self.out} is an existing file: name a folder")
        entries = os.listdir(self.out) if os.path.isdir(self.out) else []
        if entries and MANIFEST not in entries:
            raise ValueError(f"{self.out} holds other files ({', '.join(sorted(entries)[:3])}"
                             f"{', …' if len(entries) > 3 else ''}) and no analysis: name an "
                             "empty or new folder")
        state = "new"
        if MANIFEST in entries:
            diff = _differences(self.read_manifest(), self.manifest)
            if diff and not restart:
                raise ValueError(f"{self.out} holds an analysis with other options ("
                                 + "; ".join(diff[:4]) + "): pass --restart to discard it, "
                                 "or name another folder")
            if diff:
                self.clear()
            else:
                state = "done" if os.path.exists(self.path(SUMMARY)) else "resume"
        os.makedirs(self.path(CHUNKS), exist_ok=True)
        if state == "new":
            atomic_write(self.path(MANIFEST), lambda fh: fh.write(_json_bytes(self.manifest)))
        return state

    def read_manifest(self) -> dict[str, Any]:
        with open(self.path(MANIFEST)) as fh:
            return json.load(fh)

    def clear(self) -> None:
        """Remove this folder's analysis: its manifest, segments, summary and listed files."""
        summary = self.read_summary() if os.path.exists(self.path(SUMMARY)) else {}
        for name in [*summary.get("files", []), *summary.get("maps", []), SUMMARY, MANIFEST]:
            if os.path.isfile(self.path(os.path.basename(name))):
                os.remove(self.path(os.path.basename(name)))
        shutil.rmtree(self.path(CHUNKS), ignore_errors=True)

    def done(self, group: str) -> set[int]:
        """The segments of ``group`` already written."""
        folder = self.path(CHUNKS, group)
        names = os.listdir(folder) if os.path.isdir(folder) else []
        return {int(m.group(1)) for m in map(_SEGMENT.match, names) if m}

    def _segment(self, group: str, j: int) -> str:
        return self.path(CHUNKS, group, f"{j:08d}.npz")

    def write(self, group: str, j: int, result: AnalysisResult) -> None:
        """Write segment ``j`` of ``group`` atomically."""
        os.makedirs(self.path(CHUNKS, group), exist_ok=True)
        arrays: dict[str, Any] = {k: np.asarray(v) for k, v in vars(result).items() if k not in
                  ("start", "goal", "deltas")}
        arrays.update(start_circle=result.start.circle, start_angle=result.start.angle,
                      goal_circle=result.goal.circle, goal_angle=result.goal.angle,
                      deltas=np.asarray(result.deltas))
        atomic_write(self._segment(group, j), lambda fh: np.savez(fh, **arrays))

    def read(self, group: str, j: int) -> AnalysisResult:
        """Segment ``j`` of ``group``."""
        with np.load(self._segment(group, j)) as z:
            a = {k: z[k] for k in z.files}
        return AnalysisResult(start=Config(a.pop("start_circle"), a.pop("start_angle")),
                              goal=Config(a.pop("goal_circle"), a.pop("goal_angle")),
                              deltas=tuple(float(d) for d in a.pop("deltas")), **a)

    def read_summary(self) -> dict[str, Any]:
        with open(self.path(SUMMARY)) as fh:
            return json.load(fh)

    def write_summary(self, summary: dict[str, Any]) -> None:
        """Write ``summary.json`` atomically (the mark of a complete run)."""
        atomic_write(self.path(SUMMARY), lambda fh: fh.write(_json_bytes(summary)))
