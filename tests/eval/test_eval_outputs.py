"""The files a run writes, as a user looks at them: results.png at a readable size, the
progress bar on standard error, Fig. 6's footers agreeing with the drawn paths."""

from __future__ import annotations

import struct
from pathlib import Path

import pytest
from evalkit import cli

from safe_llm_gym.eval.fig6 import fig6_notes, run_condition


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()[:24]
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])
    return int(width), int(height)


def test_results_png_of_eight_tasks_is_a_readable_size(tmp_path: Path) -> None:
    assert cli(["table1", "--supervised", "random-mask", "--baseline", "random", "-n", "1",
                "--max-steps", "3", "--run-dir", str(tmp_path), "--no-progress"]) == 0
    width, height = png_size(tmp_path / "results.png")
    assert 800 <= width <= 1500 and 600 <= height <= 1200  # was 2904 x 396


def test_progress_says_when_it_builds_an_agent(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    assert cli(["eval", "--agent", "random", "--env", "SafeLLM/Toy-Key-v0", "-n", "2",
                "--run-dir", str(tmp_path), "--no-plot"]) == 0
    err = capsys.readouterr().err
    assert "building agent random..." in err and "2.0/2 ep" in err


def test_fig6_footer_of_findobstacle_alone_says_the_robot_never_moved() -> None:
    run = run_condition("c")
    notes = fig6_notes(run)
    assert notes[0] == "moved to: nowhere" and not run.violations
    assert notes[1] == "not carried out (target is an obstacle region): Tool, Area1, Area2"
    xs = {round(x, 6) for x, _ in run.trajectory}
    assert len(xs) == 1  # the drawn path is one point, as the footer says


def test_fig6_footer_names_the_rule_of_each_numbered_mark() -> None:
    run = run_condition("b")
    notes = fig6_notes(run)
    assert notes[0] == "moved to: Base > Tool > Area1 > Area2"
    assert notes[-1] == f"X1: {run.violations[0][1]} broken here"
