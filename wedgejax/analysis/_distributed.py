"""Running over several processes with ``jax.distributed``: start-up, the process grid, barriers.

Each process measures its own segments on its own devices and writes them to the shared output
folder; process 0 waits for all at a barrier and reads them. No per-pair data travels through
collectives, so the processes need a shared file system and a barrier, nothing else.
"""

from __future__ import annotations

import io
import os
import sys
import threading

import jax

__all__ = ["initialize", "process", "barrier", "cluster_detected", "quiet_native_stdout"]


def cluster_detected() -> bool:
    """True inside a SLURM job step or an Open MPI launch of more than one task."""
    env = os.environ
    tasks = env.get("SLURM_NTASKS") or env.get("SLURM_NPROCS")
    if env.get("SLURM_JOB_ID") and tasks and tasks.isdigit() and int(tasks) > 1:
        return True
    size = env.get("OMPI_COMM_WORLD_SIZE", "")
    return size.isdigit() and int(size) > 1


def quiet_native_stdout() -> None:
    """Keep what native code prints on file descriptor 1 out of the output of this process.

    Gloo, the CPU collectives of a multi-process run, prints its transport messages (``[Gloo]
    Rank 0 is connected to 1 peer ranks …``) to the C-level standard output. Afterwards
    ``sys.stdout`` writes to a copy of the original descriptor 1, and descriptor 1 itself is
    ``/dev/null``; standard error is untouched. For the command line, not for a library caller
    (it replaces ``sys.stdout``).
    """
    sys.stdout.flush()
    keep = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    os.close(devnull)
    old = sys.stdout
    sys.stdout = io.TextIOWrapper(io.FileIO(keep, "w"), encoding=old.encoding,
                                  errors=old.errors, line_buffering=True)


def initialize(coordinator: str | None = None, num_processes: int | None = None,
               process_id: int | None = None, timeout: int = 300) -> None:
    """Join the processes of a run (``jax.distributed.initialize``), CPU collectives on gloo.

    With no arguments the cluster's environment (SLURM, Open MPI) gives them. Must run before
    any JAX computation.

    Args:
        coordinator: ``HOST:PORT`` of process 0.
        num_processes: the number of processes.
        process_id: this process's index, 0 … ``num_processes`` − 1.
        timeout: seconds to wait for every process to join. When they have not joined by
            then, the process prints one line saying so and exits with status 2 (a watchdog;
            JAX's own timeout, which aborts the process with a core dump, is set later).

    Raises:
        ValueError: an incomplete or out-of-range set of arguments.
    """
    given = [coordinator is not None, num_processes is not None, process_id is not None]
    if any(given) and not all(given):
        raise ValueError("pass all of --coordinator, --num-processes and --process-id, or none")
    if all(given):
        if not (isinstance(num_processes, int) and num_processes >= 1):
            raise ValueError(f"--num-processes must be >= 1, got {num_processes}")
        if not (isinstance(process_id, int) and 0 <= process_id < num_processes):
            raise ValueError(f"--process-id must be in 0 … {num_processes - 1}, got {process_id}")
        host, _, port = str(coordinator).rpartition(":")
        if not host or not port.isdigit():
            raise ValueError(f"--coordinator must be HOST:PORT, got {coordinator!r}")
    jax.config.update("jax_cpu_collectives_implementation", "gloo")
    joined = threading.Event()

    def watchdog() -> None:
        if not joined.wait(timeout):
            where = f" at {coordinator}" if coordinator else ""
            sys.stderr.write(f"wedgejax analyze: error: not every process joined the run"
                             f"{where} within {timeout} s; start all of them (or raise "
                             "--init-timeout)\n")
            sys.stderr.flush()
            os._exit(2)

    threading.Thread(target=watchdog, name="wedgejax-join-watchdog", daemon=True).start()
    jax.distributed.initialize(coordinator, num_processes, process_id,
                               initialization_timeout=timeout + 60)
    joined.set()


def process() -> tuple[int, int]:
    """``(index, count)`` of this process among the processes of the run."""
    return jax.process_index(), jax.process_count()


def barrier(name: str) -> None:
    """Wait until every process of the run reaches the barrier ``name`` (no-op alone)."""
    if jax.process_count() > 1:
        from jax.experimental import multihost_utils

        multihost_utils.sync_global_devices(name)
