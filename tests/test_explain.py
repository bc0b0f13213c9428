"""The plan in words (paper s.6.2) and the ``wedgejax plan`` command line."""

from __future__ import annotations

import subprocess
import sys

import pytest

import wedgejax as wj
from wedgejax._cli import main


def test_explain_names_every_moving_step():
    plan = wj.plan(wj.Config.parse("A=1:0.20,B=2:0.70"), wj.Config.parse("A=3:0.40,B=3:0.90"))
    lines = wj.explain(plan)
    assert "CN_i = CC(1,2)" in lines[0] and "CN_f = JA(3)" in lines[0]
    assert lines[1].startswith("preliminary step: robot A moves counterclockwise on circle 1")
    assert "robot B moves clockwise on circle 2 from θ = 0.7 to the pole" in lines[1]
    assert lines[2] == ("first step: robot A moves counterclockwise on circle 1 from "
                        "θ = 0.333333 to the pole")
    assert lines[3] == ("main step: robot A moves counterclockwise on circle 1 from the pole "
                        "to the vertex")
    assert lines[4] == ("main step: robot A moves counterclockwise on circle 3 from the vertex "
                        "to the pole")
    assert lines[5] == ("main step: robot B moves counterclockwise on circle 2 from the pole "
                        "to the vertex")
    assert lines[6].startswith("third step: robot A moves clockwise on circle 3")
    assert len(lines) == 7


def test_explain_rejects_batches_and_handles_a_standing_plan():
    p = wj.Config.parse("A=1:0.50,B=2:0.50")
    assert wj.explain(wj.plan(p, p))[-1] == "the robots stay where they are (P_i = P_f)"
    batch = wj.plan(wj.Config.of([[0, 1]] * 2, [[0.1, 0.2]] * 2), p)
    with pytest.raises(ValueError, match="single plan"):
        wj.explain(batch)


def test_cli_plan_prints_domain_length_and_steps(capsys):
    code = main(["plan", "--start", "A=1:0.20,B=2:0.70", "--goal", "A=3:0.40,B=3:0.90"])
    out = capsys.readouterr().out
    assert code == 0
    assert "domain: U" in out and "path length: 2.2" in out
    assert "main step: robot B moves counterclockwise on circle 2 from the pole to the vertex" \
        in out


@pytest.mark.parametrize("n", [1, 2, 4])
def test_cli_plan_for_other_numbers_of_circles(capsys, n):
    assert main(["plan", "--circles", str(n), "--start", "A=1:0.20,B=1:0.70",
                 "--goal", f"A={n}:0.00,B=1:0.90"]) == 0
    out = capsys.readouterr().out
    assert "domain:" in out and "step" in out


def test_cli_reports_bad_input_clearly(capsys):
    assert main(["plan", "--start", "A=1:0.20,B=1:0.20", "--goal", "A=3:0.40,B=3:0.90"]) == 2
    assert "collision" in capsys.readouterr().err
    assert main(["plan", "--start", "A=1:0.2", "--goal", "A=3:0.40,B=3:0.90"]) == 2
    assert "has 2 robots, expected 1" in capsys.readouterr().err


@pytest.mark.slow
def test_console_entry_point_runs():
    out = subprocess.run([sys.executable, "-m", "wedgejax", "plan", "--start",
                          "A=1:0.20,B=2:0.70", "--goal", "A=3:0.40,B=3:0.90"],
                         capture_output=True, text=True, check=True).stdout
    assert "domain: U" in out


def test_explain_n1_moving_plan_is_not_called_standing():
    # One circle: no header line, so a single moving step was reported as "stay".
    s, g = wj.Config.of([0, 0], [0.1, 0.6]), wj.Config.of([0, 0], [0.3, 0.8])
    p = wj.plan(s, g, n_circles=1)
    lines = wj.explain(p)
    assert float(p.length) > 0.3
    assert not any("stay where they are" in line for line in lines)
    assert any(line.startswith("main step") for line in lines)


def test_explain_never_prints_a_move_between_equal_looking_angles():
    s, g = wj.Config.of([0, 0], [0.1, 0.6]), wj.Config.of([0, 0], [0.3, 0.8])
    for line in wj.explain(wj.plan(s, g, n_circles=1)):
        for part in line.split(" while "):
            if " from " in part:
                a, b = part.split(" from ", 1)[1].split(" to ", 1)
                assert a != b, line


def test_explain_rejects_what_is_not_a_plan():
    with pytest.raises(TypeError, match="Plan"):
        wj.explain(wj.Config.parse("A=1:0.2,B=2:0.7"))
