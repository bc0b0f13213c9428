"""The analysis in other processes: killed with SIGKILL and resumed, and over two processes
joined by ``jax.distributed`` on 127.0.0.1; both give the summary of one uninterrupted run."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import textwrap
import time

import jax
import pytest
from test_analysis_checkpoint import SMALL, stable

from wedgejax.analysis import run_analysis

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

_CHILD = textwrap.dedent("""
    import json, sys, time
    args = json.loads(sys.argv[1])
    from wedgejax.analysis import _checkpoint, _distributed, run_analysis
    if args["processes"] > 1:
        _distributed.initialize(args["coordinator"], args["processes"], args["id"], timeout=120)
    if args["pause"]:
        write = _checkpoint.RunFolder.write
        def slow(self, *a):
            write(self, *a)
            time.sleep(args["pause"])
        _checkpoint.RunFolder.write = slow
    run = run_analysis(args["out"], **args["small"])
    print("state", run.state, flush=True)
""")


def child(out, processes: int = 1, pid: int = 0, coordinator: str = "", pause: float = 0.0
          ) -> subprocess.Popen:
    env = dict(os.environ, JAX_PLATFORMS="cpu", JAX_ENABLE_X64=str(jax.config.jax_enable_x64))
    env["PYTHONPATH"] = ROOT + os.pathsep + env.get("PYTHONPATH", "")
    env.pop("XLA_FLAGS", None)
    args = dict(out=str(out), processes=processes, id=pid, coordinator=coordinator,
                pause=pause, small=SMALL)
    return subprocess.Popen([sys.executable, "-c", _CHILD, json.dumps(args)], env=env, cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def segments(out) -> int:
    chunks = os.path.join(out, "chunks")
    if not os.path.isdir(chunks):
        return 0
    return sum(len([f for f in os.listdir(os.path.join(chunks, g)) if f.endswith(".npz")])
               for g in os.listdir(chunks))


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> dict:
    return run_analysis(tmp_path_factory.mktemp("reference"), **SMALL).summary


@pytest.mark.slow
def test_sigkill_then_resume_equals_one_run(tmp_path, reference) -> None:
    proc = child(tmp_path, pause=0.5)
    try:
        deadline = time.monotonic() + 300
        while segments(tmp_path) < 3:
            assert proc.poll() is None, proc.stdout.read()
            assert time.monotonic() < deadline, "no checkpoint within 300 s"
            time.sleep(0.05)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == -signal.SIGKILL
    done = segments(tmp_path)
    assert 3 <= done and not (tmp_path / "summary.json").exists()
    with pytest.raises(ValueError, match="other options"):
        run_analysis(tmp_path, **{**SMALL, "targeted": 32})
    run = run_analysis(tmp_path, **SMALL)
    assert run.state == "resume"
    assert stable(run.summary) == stable(reference)


@pytest.mark.slow
def test_two_processes_equal_one(tmp_path, reference) -> None:
    coordinator = f"127.0.0.1:{free_port()}"
    procs = [child(tmp_path, 2, pid, coordinator) for pid in range(2)]
    try:
        outputs = [p.communicate(timeout=400)[0] for p in procs]
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
    for p, text in zip(procs, outputs, strict=True):
        assert p.returncode == 0, text[-3000:]
    with open(tmp_path / "summary.json") as fh:
        summary = json.load(fh)
    assert summary["processes"] == 2 and summary["devices"] == 2
    strip = ("processes", "devices")
    assert {k: v for k, v in stable(summary).items() if k not in strip} == \
        {k: v for k, v in stable(reference).items() if k not in strip}


@pytest.mark.slow
def test_a_process_that_never_joins_is_one_line_after_the_timeout(tmp_path) -> None:
    env = dict(os.environ, JAX_PLATFORMS="cpu")
    env.pop("XLA_FLAGS", None)
    t0 = time.monotonic()
    out = subprocess.run([sys.executable, "-m", "wedgejax", "analyze", "--out", str(tmp_path),
                          "--coordinator", f"127.0.0.1:{free_port()}", "--num-processes", "2",
                          "--process-id", "0", "--init-timeout", "5"], env=env, cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 2, (out.returncode, out.stderr[-2000:])
    lines = [ln for ln in out.stderr.splitlines() if not ln.startswith("WARNING: Location")]
    assert lines[-1].startswith("wedgejax analyze: error: not every process joined the run at "
                                "127.0.0.1:") and "within 5 s" in lines[-1], lines[-3:]
    assert "Traceback" not in out.stderr and time.monotonic() - t0 < 60
    assert not list(tmp_path.glob("core*"))


@pytest.mark.slow
def test_two_processes_from_the_command_line_keep_gloo_out_of_the_output(tmp_path) -> None:
    """The native collectives' transport messages stay out of stdout; the results are there."""
    env = dict(os.environ, JAX_PLATFORMS="cpu")
    env.pop("XLA_FLAGS", None)
    coordinator = f"127.0.0.1:{free_port()}"
    procs = [subprocess.Popen([sys.executable, "-m", "wedgejax", "analyze", "--out",
                               str(tmp_path), "--resolution", "4", "--pairs", "200",
                               "--targeted", "64", "--chunk-size", "32", "--coordinator",
                               coordinator, "--num-processes", "2", "--process-id", str(pid)],
                              env=env, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True) for pid in range(2)]
    try:
        outputs = [p.communicate(timeout=400) for p in procs]
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
    for p, (out, err) in zip(procs, outputs, strict=True):
        assert p.returncode == 0, err[-3000:]
        assert "Gloo" not in out and "Traceback" not in err, out[-2000:]
    assert "pairs analyzed" in outputs[0][0] and "summary.json" in outputs[0][0]
    assert outputs[1][0] == ""
