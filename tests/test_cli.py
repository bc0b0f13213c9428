"""The command line: every malformed input is exit code 2 with one useful line, no traceback."""

from __future__ import annotations

import subprocess
import sys

import pytest

from wedgejax._cli import main

GOOD = ["--start", "A=1:0.20,B=2:0.70", "--goal", "A=3:0.40,B=3:0.90"]


def run(capsys, argv):
    try:
        code = main(argv)
    except SystemExit as exit_:                        # --help / --version
        code = exit_.code
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    return code, out, err


def one_line_error(capsys, argv, *needles):
    code, out, err = run(capsys, argv)
    assert code == 2, (argv, out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    for needle in needles:
        assert needle in lines[0], (needle, lines[0])
    return lines[0]


@pytest.mark.parametrize(("start", "needles"), [
    ("A=99999999999:0.2,B=2:0.7", ("--start", "1 … 3", "99999999999")),
    (f"A={2**32 + 1}:0.2,B=2:0.7", ("--start", "1 … 3")),
    ("A=0:0.2,B=2:0.7", ("numbered from 1",)),
    ("B=2:0.7,A=1:0.2", ("robot A first",)),
    ("a=1:0.2,b=2:0.7", ("capitals",)),
    ("A=1:0.2,B", ("cannot parse", "A=1:0.20,B=2:0.70")),
    ("A=1:0.2", ("--goal", "has 2 robots, expected 1")),
    ("A=1:x,B=2:0.7", ("angle of robot A", "number")),
    ("A=1:1.25,B=2:0.7", ("fractions of a turn", "mod 1")),
    ("A=1:0.2,B=1:0.2", ("collision", "move one robot")),
])
def test_plan_bad_configurations(capsys, start, needles):
    one_line_error(capsys, ["plan", "--start", start, "--goal", "A=3:0.40,B=3:0.90"], *needles)


def test_plan_misspelled_flag_is_named(capsys):
    line = one_line_error(capsys, ["plan", "--strat", "A=1:0.2,B=2:0.7", "--goal", "A=3:0.4,"
                                   "B=3:0.9"], "--strat", "did you mean --start")
    assert "required" not in line


@pytest.mark.parametrize(("argv", "needles"), [
    (["analize"], ("unknown command 'analize'", "did you mean 'analyze'")),
    (["analize", "--out", "x"], ("unknown command 'analize'", "did you mean 'analyze'")),
    (["plann", *GOOD], ("unknown command 'plann'", "did you mean 'plan'")),
    (["xyz"], ("unknown command 'xyz'", "analyze, figures, plan")),
])
def test_misspelled_command_is_named_with_the_closest_one(capsys, argv, needles):
    line = one_line_error(capsys, argv, *needles)
    assert "unknown option" not in line and "invalid choice" not in line


@pytest.mark.parametrize("argv", [
    ["plan", *GOOD, "--circles", "0"],
    ["plan", *GOOD, "--circles", "x"],
    ["plan", *GOOD, "--circles", "100000"],
    ["plan", *GOOD, "--route", "scenic"],
    ["plan", "--goal", "A=3:0.40,B=3:0.90"],
    ["nonsense"],
    [],
])
def test_plan_bad_options(capsys, argv):
    one_line_error(capsys, argv)


def test_figures_bad_output_folders(capsys, tmp_path):
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")
    one_line_error(capsys, ["figures", "--out", str(a_file), "--only", "9"], "existing file")
    one_line_error(capsys, ["figures", "--out", "", "--only", "9"], "--out is empty")
    one_line_error(capsys, ["figures", "--out", "/proc/x", "--only", "9"], "/proc/x")


@pytest.mark.parametrize("only", ["9,x", "0", "42", "9,,13"])
def test_figures_bad_only(capsys, tmp_path, only):
    one_line_error(capsys, ["figures", "--out", str(tmp_path), "--only", only], "--only",
                   "figure number")


def test_analyze_user_errors_are_one_line(capsys, tmp_path, monkeypatch):
    import wedgejax.analysis._job as analyze

    def boom(*args, **kwargs):
        raise ZeroDivisionError("division by zero")

    monkeypatch.setattr(analyze, "run_analysis", boom)
    one_line_error(capsys, ["analyze", "--out", str(tmp_path)], "division")
    one_line_error(capsys, ["analyze", "--out", str(tmp_path), "--circles", "0"], "--circles")
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")

    def exists(out, *args, **kwargs):
        raise FileExistsError(17, "File exists", out)

    monkeypatch.setattr(analyze, "run_analysis", exists)
    one_line_error(capsys, ["analyze", "--out", str(tmp_path / "new")], "File exists")
    one_line_error(capsys, ["analyze", "--out", str(a_file)], "is an existing file")
    one_line_error(capsys, ["analyze", "--out", str(tmp_path), "--strat", "1"], "--strat")


def test_keyboard_interrupt_exits_130_with_a_line(capsys, tmp_path, monkeypatch):
    import wedgejax.analysis._job as analyze

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(analyze, "run_analysis", interrupt)
    code, _, err = run(capsys, ["analyze", "--out", str(tmp_path)])
    assert code == 130 and "interrupted" in err


def test_version_and_help(capsys):
    from importlib import metadata

    code, out, _ = run(capsys, ["--version"])
    assert code == 0 and out.strip() == f"wedgejax {metadata.version('wedgejax')}"
    code, out, _ = run(capsys, ["--help"])
    assert code == 0 and "``" not in out and "fractions of a turn" in out
    for command in ("plan", "figures", "analyze"):
        code, out, _ = run(capsys, [command, "--help"])
        assert code == 0 and "``" not in out
    code, out, _ = run(capsys, ["plan", "--help"])
    out = " ".join(out.split())
    assert "(default: 3)" in out and "default: zigzag for n = 3" in out
    code, out, _ = run(capsys, ["figures", "--help"])
    out = " ".join(out.split())
    assert "(default: png)" in out and "default: all" in out


def test_plan_prints_the_users_digits_and_domain_with_prime(capsys):
    code, out, _ = run(capsys, ["plan", "--start", "A=1:0.3,B=2:0.70", "--goal",
                                "A=3:0.40,B=3:0.90"])
    assert code == 0
    assert "P_i = A=1:0.3,B=2:0.70" in out and "domain: U'" in out
    assert "0.30000001" not in out and "fractions of a turn" in out


def test_plan_never_prints_a_point_beside_the_pole_as_the_pole(capsys):
    code, out, _ = run(capsys, ["plan", "--start", "A=1:0.3,B=2:0.70", "--goal",
                                "A=3:0.40,B=3:0.90"])
    assert code == 0 and "θ = 0.5 " not in out and "θ = 0.5\n" not in out


def test_compilation_cache_folder_follows_the_environment(monkeypatch, tmp_path) -> None:
    from wedgejax._cli import compilation_cache_dir

    for name in ("WEDGEJAX_CACHE", "WEDGEJAX_CACHE_DIR", "JAX_COMPILATION_CACHE_DIR"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert compilation_cache_dir() == str(tmp_path / "wedgejax" / "jax")
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert compilation_cache_dir() == str(tmp_path / "home" / ".cache" / "wedgejax" / "jax")
    monkeypatch.setenv("WEDGEJAX_CACHE_DIR", str(tmp_path / "mine"))
    assert compilation_cache_dir() == str(tmp_path / "mine")
    monkeypatch.setenv("JAX_COMPILATION_CACHE_DIR", str(tmp_path / "jax's"))
    assert compilation_cache_dir() is None                    # JAX's own setting is kept
    monkeypatch.delenv("JAX_COMPILATION_CACHE_DIR")
    monkeypatch.setenv("WEDGEJAX_CACHE", "0")
    assert compilation_cache_dir() is None


@pytest.mark.slow
def test_plan_fills_the_cache_and_prints_the_same_from_it(tmp_path, subprocess_env) -> None:
    env = {k: v for k, v in subprocess_env.items()
           if not k.startswith("JAX_") and k != "WEDGEJAX_CACHE"}
    cmd = [sys.executable, "-m", "wedgejax", "plan", *GOOD]
    runs = [subprocess.run(cmd, env={**env, "WEDGEJAX_CACHE_DIR": str(tmp_path / "c")},
                           capture_output=True, text=True, check=True) for _ in range(2)]
    assert any((tmp_path / "c").iterdir()), "nothing was cached"
    off = subprocess.run(cmd, env={**env, "WEDGEJAX_CACHE": "0"}, capture_output=True,
                         text=True, check=True)
    assert runs[0].stdout == runs[1].stdout == off.stdout
