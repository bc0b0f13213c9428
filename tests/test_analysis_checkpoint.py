"""The analysis output folder: checkpoints, resume, refusals, atomic files; adaptive = full."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from wedgejax._space import Config
from wedgejax.analysis import (
    AnalysisResult,
    Tally,
    _checkpoint,
    analyze_pairs,
    random_pairs,
    run_analysis,
    summarize,
    targeted_pairs,
)

SMALL = dict(resolution=4, pairs=200, targeted=64, chunk_size=32, segment_chunks=1,
             node_slice=False, progress=False)
VOLATILE = ("timings", "pairs_per_second", "random_pairs_per_second",
            "random_directions_per_second")


def stable(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in VOLATILE}


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> dict:
    return run_analysis(tmp_path_factory.mktemp("reference"), **SMALL).summary


class Crash(Exception):
    pass


def crash_after(monkeypatch, count: int) -> list:
    """Make the count+1-th segment write raise, as a killed run would stop."""
    written = []
    write = _checkpoint.RunFolder.write

    def limited(self, group, j, result):
        if len(written) >= count:
            raise Crash
        write(self, group, j, result)
        written.append((group, j))

    monkeypatch.setattr(_checkpoint.RunFolder, "write", limited)
    return written


@pytest.mark.slow
def test_resume_after_a_crash_equals_one_run(tmp_path, monkeypatch, reference) -> None:
    written = crash_after(monkeypatch, 5)
    with pytest.raises(Crash):
        run_analysis(tmp_path, **SMALL)
    assert len(written) == 5 and not (tmp_path / "summary.json").exists()
    monkeypatch.undo()
    again = crash_after(monkeypatch, 10**6)
    run = run_analysis(tmp_path, **SMALL)
    assert run.state == "resume"
    assert not set(written) & set(again)                       # nothing measured twice
    total = sum(len(os.listdir(tmp_path / "chunks" / g)) for g in os.listdir(tmp_path / "chunks"))
    assert total == len(written) + len(again)
    assert stable(run.summary) == stable(reference)
    with open(tmp_path / "summary.json") as fh:
        assert stable(json.load(fh)) == stable(reference)


@pytest.mark.slow
def test_finished_run_is_a_no_op(tmp_path, monkeypatch, reference) -> None:
    first = run_analysis(tmp_path, **SMALL)
    assert first.state == "new"
    crash_after(monkeypatch, 0)                                # any write would fail
    again = run_analysis(tmp_path, **SMALL)
    assert again.state == "done" and again.summary == first.summary
    assert set(again.slices) == {"slice"} and again.slices["slice"][0].size == 144


@pytest.mark.slow
def test_other_options_are_refused_unless_restart(tmp_path, reference) -> None:
    run_analysis(tmp_path, **SMALL)
    with pytest.raises(ValueError, match=r"other options \(.*seed: 0 there, 1 now"):
        run_analysis(tmp_path, **{**SMALL, "seed": 1})
    with pytest.raises(ValueError, match="other options"):
        run_analysis(tmp_path, **SMALL, kappa=5.0)
    run = run_analysis(tmp_path, **SMALL, restart=True, seed=1)
    assert run.state == "new" and run.summary["seed"] == 1
    assert stable(run.summary) != stable(reference)


def test_foreign_folders_and_files_are_refused(tmp_path) -> None:
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="holds other files"):
        run_analysis(tmp_path, **SMALL)
    assert os.listdir(tmp_path) == ["notes.txt"]
    with pytest.raises(ValueError, match="existing file"):
        run_analysis(tmp_path / "notes.txt", **SMALL)
    with pytest.raises(ValueError, match="empty"):
        run_analysis("", **SMALL)


def test_atomic_write_leaves_old_file_on_failure(tmp_path) -> None:
    path = str(tmp_path / "f.json")
    _checkpoint.atomic_write(path, lambda fh: fh.write(b"old"))

    def broken(fh):
        fh.write(b"partial")
        raise Crash

    with pytest.raises(Crash):
        _checkpoint.atomic_write(path, broken)
    assert open(path, "rb").read() == b"old" and os.listdir(tmp_path) == ["f.json"]


@pytest.fixture(scope="module")
def mixed() -> tuple[Config, Config]:
    parts = [random_pairs(96, 3), targeted_pairs("vertex", 32, 4), targeted_pairs("steep", 32, 5),
             targeted_pairs("cross", 32, 6)]
    return tuple(Config(np.concatenate([p[e].circle for p in parts]),
                        np.concatenate([p[e].angle for p in parts])) for e in (0, 1))


def test_adaptive_measurement_keeps_every_verdict(mixed) -> None:
    s, g = mixed
    full = analyze_pairs(s, g, chunk_size=64, key=2)
    fast = analyze_pairs(s, g, chunk_size=64, key=2, adaptive=True)
    np.testing.assert_array_equal(fast.discontinuous, full.discontinuous)
    assert full.discontinuous.any() and not full.discontinuous.all()
    np.testing.assert_array_equal(fast.jump[:, -1], full.jump[:, -1])
    m = fast.measured[:, 0]
    assert fast.measured[:, 1].all() and 0 < m.sum() < m.size
    np.testing.assert_array_equal(fast.jump[m, 0], full.jump[m, 0])
    assert np.isnan(fast.jump[~m, 0]).all()
    # Skipped pairs are those whose J(δ_2) is below half the threshold: continuous anyway.
    assert np.all(full.jump[~m, 1] < 0.5 * 10.0 * 1e-4)
    for key in ("samples", "discontinuous", "predicted", "precision", "recall", "U", "V", "W",
                "removable_max_ratio", "planner_failures", "unmeasured"):
        assert summarize(fast)[key] == summarize(full)[key], key


@pytest.fixture(scope="module")
def measured(mixed) -> AnalysisResult:
    return analyze_pairs(*mixed, chunk_size=64, key=2, adaptive=True)


@settings(max_examples=20, deadline=None)
@given(cuts=st.lists(st.integers(0, 192), min_size=1, max_size=4))
def test_tallies_merge_to_the_summary(measured, cuts) -> None:
    r = measured
    edges = [0, *sorted(cuts), r.size]
    parts = [r[a:b] for a, b in zip(edges[:-1], edges[1:], strict=True)]
    merged = Tally.of(parts[0])
    for p in parts[1:]:
        merged = merged.merge(Tally.of(p))
    assert merged.summary() == summarize(AnalysisResult.concatenate(parts)) == summarize(r)
