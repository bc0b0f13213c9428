"""The CI contract: the lock file pins every dependency that CI installs, inside the ranges of
``pyproject.toml``, and ``.ci/run`` runs README's test command in its own environment."""

from __future__ import annotations

import pathlib
import re
import subprocess
import tomllib

import pytest
from packaging.markers import Marker
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

ROOT = pathlib.Path(__file__).resolve().parent.parent
LOCK = ROOT / ".ci" / "constraints.txt"
RUN = ROOT / ".ci" / "run"


def _pins(text: str) -> dict[str, list[tuple[str, Marker | None]]]:
    """Name → [(version, marker)] of every ``name==version [; marker]`` line of a lock file."""
    pins: dict[str, list[tuple[str, Marker | None]]] = {}
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        req = Requirement(line)
        (spec,) = req.specifier
        assert spec.operator == "==", f"{LOCK.name}: '{line}' is not pinned with =="
        pins.setdefault(canonicalize_name(req.name), []).append((spec.version, req.marker))
    return pins


def _requirements() -> list[Requirement]:
    """Every requirement of the project, its extras and .ci/tools.in (the project itself aside)."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    lines = [*project["dependencies"], *(r for group in project["optional-dependencies"].values()
                                         for r in group)]
    tools = (ROOT / ".ci" / "tools.in").read_text(encoding="utf-8").splitlines()
    lines += [t.split("#", 1)[0].strip() for t in tools if t.split("#", 1)[0].strip()]
    reqs = [Requirement(r) for r in lines]
    return [r for r in reqs if canonicalize_name(r.name) != "wedgejax"]


def test_lock_pins_every_requirement_inside_its_range() -> None:
    pins = _pins(LOCK.read_text(encoding="utf-8"))
    env = {"python_version": "3.11", "python_full_version": "3.11.7", "sys_platform": "linux",
           "platform_machine": "x86_64", "platform_system": "Linux",
           "platform_python_implementation": "CPython", "implementation_name": "cpython",
           "os_name": "posix"}
    for req in _requirements():
        name = canonicalize_name(req.name)
        assert name in pins, f"{req} is not pinned in {LOCK.name}"
        versions = [v for v, m in pins[name] if m is None or m.evaluate(env)]
        assert len(versions) == 1, f"{name}: {len(versions)} pins apply on CI's Python 3.11"
        assert req.specifier.contains(versions[0], prereleases=True), (
            f"{name}=={versions[0]} is outside pyproject's range '{req.specifier}'")


def test_lock_check_catches_a_missing_and_a_loose_pin() -> None:
    text = LOCK.read_text(encoding="utf-8")
    with pytest.raises(AssertionError, match="not pinned with =="):
        _pins(text + "\nruff>=0.5\n")
    assert "mypy" in _pins(text)
    assert "mypy" not in _pins(re.sub(r"(?m)^mypy==.*$", "", text))


def test_pyproject_keeps_ranges_for_users() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    pinned = [r for r in project["dependencies"] if "==" in r]
    assert not pinned, f"runtime dependencies pinned for users: {pinned}"


def test_ci_runs_readmes_test_command() -> None:
    script = RUN.read_text(encoding="utf-8")
    pattern = re.search(r"grep -m1 -E '([^']+)' README.md", script)
    assert pattern, "CI no longer reads its test command from README.md"
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    lines = [ln for ln in readme.splitlines() if re.search(pattern[1], ln)]
    assert len(lines) == 1, f"README.md has {len(lines)} quick-start test lines"
    assert lines[0].startswith('pip install -e ".[test]" && python -m pytest '), lines[0]


def test_ci_scripts_parse_and_refuse_an_unknown_argument() -> None:
    for script in ("run", "latest", "wheel_check"):
        subprocess.run(["bash", "-n", str(ROOT / ".ci" / script)], check=True)
    out = subprocess.run(["bash", str(RUN), "--nonsense"], capture_output=True, text=True)
    assert out.returncode == 2 and "unknown argument '--nonsense'" in out.stderr
