"""``funis trajectory``: results, plot, exit codes, and job files refused without tracebacks."""

from __future__ import annotations

import json
from pathlib import Path

from .test_cli import run

PILLAR = "examples/trajectory/pillar.toml"
CLOSE = "examples/trajectory/pillar_close.toml"


def test_a_valid_trajectory_writes_its_result_and_plot(tmp_path) -> None:
    p = run("trajectory", PILLAR, "--out", str(tmp_path), "--json", "--no-progress", check_code=0)
    d = json.loads(p.stdout)
    assert d["verdict"] == "valid" and d["safe_share"] == 1.0 and d["failing"] == [] and d["span"] == [0.0, 12.0]
    saved = json.loads((tmp_path / "trajectory.json").read_text())
    assert saved["fingerprint"] == saved["inputs"]["fingerprint"] and "path" in saved["inputs"]["workspace"]
    assert all(status == "inside" for _, _, status, _ in saved["intervals"])
    assert (tmp_path / "trajectory.png").stat().st_size > 10_000


def test_a_trajectory_that_meets_the_pillar_is_invalid_with_its_time_interval(tmp_path) -> None:
    p = run("trajectory", CLOSE, "--out", str(tmp_path), "--no-progress", "--no-plot", check_code=1)
    assert "INVALID" in p.stdout and "fails platform_obstacle during [" in p.stdout, p.stdout
    assert "proven failing" in p.stdout and not (tmp_path / "trajectory.png").exists()
    d = json.loads((tmp_path / "trajectory.json").read_text())
    (a, b), = d["failing"]
    assert 7.0 < a < b < 9.0 and d["witness"]["constraint"] == "platform_obstacle"
    assert a <= d["witness"]["time"][0] <= d["witness"]["time"][1] <= b
    # A coarser time ε decides less: no interval is proven failing, but a robot within the tolerances
    # is, at a pose within the tracking error of the commanded one.
    coarse = json.loads(run("trajectory", CLOSE, "--out", str(tmp_path), "--json", "--no-progress", "--no-plot",
                            "--eps-time", "0.5", check_code=1).stdout)
    assert coarse["verdict"] == "not_certifiable" and coarse["safe_share"] <= d["safe_share"]
    ce = coarse["counterexample"]
    assert 7.0 < ce["time"] < 9.0 and ce["constraint"] == "platform_obstacle" and len(ce["pose"]) == 6


def test_trajectory_and_analysis_jobs_are_told_apart(tmp_path) -> None:
    p = run("analyze", PILLAR, "--out", str(tmp_path), check_code=2)
    assert "funis trajectory" in p.stderr and "Traceback" not in p.stderr
    p = run("trajectory", "examples/thesis6/sew.toml", "--out", str(tmp_path), check_code=2)
    assert "no [workspace]" in p.stderr and "sew.toml" in p.stderr and "Traceback" not in p.stderr
    bad = tmp_path / "bad.toml"
    bad.write_text(open(PILLAR).read().replace("[4.0, -2.0", "[0.0, -2.0").replace('"../', f'"{Path.cwd()}/examples/'))
    p = run("trajectory", str(bad), check_code=2)
    assert "times must increase" in p.stderr and "bad.toml" in p.stderr
    assert "units" in run("trajectory", "--help", check_code=0).stdout
