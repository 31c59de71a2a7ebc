"""``funis synthesize``: outputs, exit codes, resume, and errors without tracebacks."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .test_cli import run

PLANAR = "examples/synthesis/planar.toml"


def test_synthesize_writes_results_a_robot_and_a_plot(tmp_path) -> None:
    out = tmp_path / "out"
    p = run("synthesize", PLANAR, "--out", str(out), "--blame", "--json", "--no-progress", check_code=0)
    d = json.loads(p.stdout)
    assert d["status"] == "complete" and d["counts"]["solution"] > 0 and d["completeness"] > 0.9
    assert [s["design_eps"] for s in d["steps"]] == [[0.2, 0.2], [0.1, 0.1], [0.05, 0.05]]
    assert d["blame"][0]["name"] == "cable_length"
    for name in ("synthesis.json", "design_boxes.npz", "solution_robot.toml", "design.png", "blame.json"):
        assert (out / name).is_file(), name
    with np.load(out / "design_boxes.npz") as boxes:
        assert list(boxes["variable_names"]) == ["a", "b"] and boxes["lo"].shape[1] == 2
        inputs = json.loads(str(boxes["inputs"]))   # issue 19 item 5: the results describe themselves
    saved = json.loads((out / "synthesis.json").read_text())
    assert saved["fingerprint"] == inputs["fingerprint"] and [v["name"] for v in inputs["variables"]] == ["a", "b"]
    text = run("synthesize", PLANAR, "--out", str(out), "--no-progress", check_code=0).stdout
    assert "SOLUTIONS FOUND" in text and "most robust solution" in text and "completeness" in text
    # The solution's robot file re-verifies with `funis check`.
    run("check", str(out / "solution_robot.toml"), check_code=0)


def test_an_interrupted_synthesis_resumes(tmp_path) -> None:
    out = tmp_path / "out"
    # A time budget of almost nothing stops after the first batch.
    p = run("synthesize", PLANAR, "--out", str(out), "--max-time", "1e-9", "--no-progress", "--no-plot")
    assert "--resume" in p.stderr
    first = json.loads((out / "synthesis.json").read_text())
    assert first["status"] == "timed_out"
    d = json.loads(run("synthesize", PLANAR, "--out", str(out), "--resume", "--json", "--no-progress",
                       "--no-plot", check_code=0).stdout)
    full = json.loads(run("synthesize", PLANAR, "--out", str(tmp_path / "full"), "--json", "--no-progress",
                          "--no-plot", check_code=0).stdout)
    assert d["status"] == "complete" and d["counts"] == full["counts"] and d["volumes"] == full["volumes"]
    # Another job's checkpoint is refused, naming what differs.
    other = Path(PLANAR).read_text().replace("min_width = 0.05", "min_width = 0.1", 1)
    (tmp_path / "other.toml").write_text(other.replace('robot = "planar_robot.toml"',
                                                       f'robot = "{Path.cwd() / "examples/synthesis/planar_robot.toml"}"'))
    p = run("synthesize", str(tmp_path / "other.toml"), "--out", str(out), "--resume", check_code=2)
    assert "min_width" in p.stderr and "Traceback" not in p.stderr
    # A finished synthesis refined at a smaller pose ε: the same solutions and more.
    refined = json.loads(run("synthesize", PLANAR, "--out", str(out), "--refine-eps", "0.025,1", "--deg", "--json",
                             "--no-progress", "--no-plot", check_code=0).stdout)
    assert refined["steps"][-1]["pose_eps"][0] == 0.025
    assert refined["volumes"]["solution"] >= full["volumes"]["solution"]
    assert refined["volumes"]["undetermined"] <= full["volumes"]["undetermined"]


def test_bad_synthesis_jobs_are_refused_with_their_line(tmp_path) -> None:
    robot = Path.cwd() / "examples/synthesis/planar_robot.toml"
    text = Path(PLANAR).read_text().replace('robot = "planar_robot.toml"', f'robot = "{robot}"')
    cases = {
        "cable[9].exit_point.x": "cables 1 to 4",
        "cable[1].exit_point.w": "unknown parameter",
        "platform.colour": "unknown parameter",
    }
    for bad, message in cases.items():
        (tmp_path / "bad.toml").write_text(text.replace("cable[3].exit_point.x", bad, 1))
        p = run("synthesize", str(tmp_path / "bad.toml"), check_code=2)
        assert message in p.stderr and "bad.toml:" in p.stderr and "Traceback" not in p.stderr, p.stderr
    (tmp_path / "bad.toml").write_text(text.replace("min_width = 0.05", "min_width = 5.0", 1))
    assert "wider than the range" in run("synthesize", str(tmp_path / "bad.toml"), check_code=2).stderr
    (tmp_path / "bad.toml").write_text(text.replace('"cable[4].exit_point.y", scale = -1.0',
                                                    '"cable[1].exit_point.x"', 1))
    assert "already set by variable `a`" in run("synthesize", str(tmp_path / "bad.toml"), check_code=2).stderr
    # An analysis command given a synthesis job says which command to use.
    p = run("analyze", PLANAR, check_code=2)
    assert "funis synthesize" in p.stderr
