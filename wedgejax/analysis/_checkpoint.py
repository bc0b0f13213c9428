"""The output folder of an analysis: manifest, per-segment results, summary; atomic writes.

Layout of a folder:

- ``manifest.json``: everything the results depend on (options, sizes, seed, planner); a run
  continues only in a folder whose manifest is its own;
- ``chunks/<group>/<segment>.npz``: the per-pair results of one segment (consecutive chunks of
  one sample group), every :class:`AnalysisResult` field;
- ``summary.json``: written last, so its presence means the run is complete.

Every file is written beside its final name, flushed to disk (``fsync``) and renamed over it
(``os.replace`` is atomic on POSIX file systems), with the mode the umask gives a new file: a
killed run, or a machine that loses power, leaves whole files or none. Each segment has a
``<segment>.npz.sha256`` beside it, written after the segment: a rerun resumes from the segments
whose checksum matches and measures the others again (a segment without one, or with a wrong
one, is removed first). One process writes a folder at a time, per process index of a
multi-process run (:meth:`RunFolder.lock`, an OS file lock that the OS releases if the process
dies).
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import io
import json
import os
import re
import shutil
import uuid
from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np

from .._interrupt import check as check_interrupt
from .._space import Config
from ._result import AnalysisResult

__all__ = ["RunFolder", "FolderLocked", "atomic_write", "MANIFEST", "SUMMARY", "CHUNKS"]

MANIFEST, SUMMARY, CHUNKS = "manifest.json", "summary.json", "chunks"
_SEGMENT = re.compile(r"^(\d{8})\.npz$")


def atomic_write(path: str, write) -> str:
    """Call ``write(file)`` on an in-memory file, write its bytes beside ``path``, flush them to
    disk and rename them to ``path``; the new file gets the mode the umask gives (0644 under
    umask 022).

    Returns:
        The SHA-256 of the bytes written, as hex.
    """
    buffer = io.BytesIO()
    write(buffer)
    data = buffer.getvalue()
    folder, name = os.path.split(path)
    tmp = os.path.join(folder, f".{name}.{uuid.uuid4().hex}.tmp")
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.remove(tmp)
        raise
    _fsync_folder(folder or ".")
    return hashlib.sha256(data).hexdigest()


def _fsync_folder(folder: str) -> None:
    """Flush a rename in ``folder`` to disk (where the platform can open a folder)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _sha256(path: str) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


_HELD: set[str] = set()
"""The lock files this process holds (:meth:`RunFolder.lock` is re-entrant)."""


class FolderLocked(ValueError):
    """Another process is writing the output folder (with the same process index)."""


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
        entries = self._entries()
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

    def _entries(self) -> list[str]:
        """The folder's entries (lock files aside), after checking that it is a folder that
        is new, empty or holds an analysis."""
        if os.path.exists(self.out) and not os.path.isdir(self.out):
            raise ValueError(f"--out {self.out} is an existing file: name a folder")
        entries = [e for e in (os.listdir(self.out) if os.path.isdir(self.out) else [])
                   if not e.startswith(".lock-")]
        if entries and MANIFEST not in entries:
            raise ValueError(f"{self.out} holds other files ({', '.join(sorted(entries)[:3])}"
                             f"{', …' if len(entries) > 3 else ''}) and no analysis: name an "
                             "empty or new folder")
        return entries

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

    @contextlib.contextmanager
    def lock(self, process_index: int = 0) -> Iterator[None]:
        """Hold the folder's write lock for ``process_index`` (one writer per folder and index).

        Raises:
            FolderLocked: another process holds it; the message names the folder and that
                process.
            ValueError: ``out`` is a file, or a folder of other files.
        """
        import fcntl

        self._entries()                        # no lock file in a folder that is refused
        os.makedirs(self.out, exist_ok=True)
        path = os.path.realpath(self.path(f".lock-{int(process_index)}"))
        if path in _HELD:                      # held by this process already: re-entered
            yield
            return
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
        try:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as err:
                if err.errno not in (errno.EAGAIN, errno.EACCES):
                    raise
                other = os.pread(fd, 200, 0).decode(errors="replace").strip() or "another process"
                raise FolderLocked(
                    f"{self.out} is being written by {other}: wait for it to finish, stop it, "
                    "or name another folder with --out") from None
            os.ftruncate(fd, 0)
            os.pwrite(fd, f"process {os.getpid()} on {os.uname().nodename}\n".encode(), 0)
            _HELD.add(path)
            try:
                yield
            finally:
                _HELD.discard(path)
        finally:
            os.close(fd)                       # closing the descriptor releases the lock

    def prune(self, keep: Iterable[str]) -> None:
        """Remove the segments of every group but ``keep`` (a finished run needs only those)."""
        folder = self.path(CHUNKS)
        for group in os.listdir(folder) if os.path.isdir(folder) else []:
            if group not in set(keep):
                shutil.rmtree(os.path.join(folder, group), ignore_errors=True)

    def done(self, group: str) -> set[int]:
        """The segments of ``group`` written with their checksum."""
        folder = self.path(CHUNKS, group)
        names = set(os.listdir(folder)) if os.path.isdir(folder) else set()
        return {int(m.group(1)) for m in map(_SEGMENT.match, names)
                if m and f"{m.group(0)}.sha256" in names}

    def verify(self, group: str, segments: Iterable[int]) -> list[int]:
        """Check the written ``segments`` of ``group`` against their checksums; remove each one
        that has no checksum or a wrong one, so that it is measured again.

        Returns:
            The segments removed, in order.
        """
        bad = []
        for j in sorted(segments):
            path = self._segment(group, j)
            if not os.path.exists(path):
                continue
            try:
                with open(f"{path}.sha256") as fh:
                    ok = fh.read().split()[0] == _sha256(path)
            except (OSError, IndexError):
                ok = False
            if not ok:
                bad.append(j)
                for name in (path, f"{path}.sha256"):
                    with contextlib.suppress(FileNotFoundError):
                        os.remove(name)
        return bad

    def _segment(self, group: str, j: int) -> str:
        return self.path(CHUNKS, group, f"{j:08d}.npz")

    def write(self, group: str, j: int, result: AnalysisResult) -> None:
        """Write segment ``j`` of ``group`` atomically, then its checksum."""
        check_interrupt()
        os.makedirs(self.path(CHUNKS, group), exist_ok=True)
        arrays: dict[str, Any] = {k: np.asarray(v) for k, v in vars(result).items() if k not in
                  ("start", "goal", "deltas")}
        arrays.update(start_circle=result.start.circle, start_angle=result.start.angle,
                      goal_circle=result.goal.circle, goal_angle=result.goal.angle,
                      deltas=np.asarray(result.deltas))
        path = self._segment(group, j)
        digest = atomic_write(path, lambda fh: np.savez(fh, **arrays))
        atomic_write(f"{path}.sha256",
                     lambda fh: fh.write(f"{digest}  {os.path.basename(path)}\n".encode()))

    def read(self, group: str, j: int) -> AnalysisResult:
        """Segment ``j`` of ``group``.

        Raises:
            ValueError: the segment does not match its checksum (changed since it was written).
        """
        path = self._segment(group, j)
        with open(f"{path}.sha256") as fh:
            expected = fh.read().split()[0]
        with open(path, "rb") as fh:
            data = fh.read()
        if hashlib.sha256(data).hexdigest() != expected:
            raise ValueError(f"{path} does not match its checksum: run again to measure it anew")
        with np.load(io.BytesIO(data)) as z:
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
