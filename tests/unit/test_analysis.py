"""The analysis process from Python: verdicts, saving, resuming and refining."""

from __future__ import annotations

import json

import funis
import numpy as np
import pytest


def job_in(tmp_path, name: str = "point_mass/analysis.toml") -> funis.Job:
    return funis.Job.from_file(f"examples/{name}").with_settings(output_dir=tmp_path / "out")


def test_verdicts_of_the_examples(tmp_path) -> None:
    assert funis.analyze(job_in(tmp_path, "thesis6/analysis.toml")).verdict == "valid"
    assert funis.analyze(job_in(tmp_path, "thesis6/analysis_small.toml")).verdict == "valid"
    point_mass = funis.analyze(job_in(tmp_path))
    assert point_mass.verdict == "invalid"
    assert point_mass.witness["constraint"] in ("cable_length", "inclination")
    assert len(point_mass.witness["region"]) == 6


def test_statics_jobs(tmp_path) -> None:
    sew = funis.analyze(job_in(tmp_path, "cogiro/sew.toml"))
    assert sew.verdict == "valid" and sew.constraints == ["cable_length", "sew"]
    grid = funis.evaluate_poses("examples/ipanema2/robot.toml", ["wcw"], [[0, 0, 3, 0, 0, 0], [0, 0, 3, 0.1, 0, 0]])
    assert grid.tolist() == [1, 1]
    above = funis.evaluate_poses("examples/cogiro/robot.toml", "sew", [[0, 0, 8, 0, 0, 0], [0, 0, 2, 0, 0, 0]])
    assert above.tolist() == [0, 1]


def test_margins_of_the_inside_boxes(tmp_path) -> None:
    # thesis6's SEW: a bound per inside box, saved with the boxes (NaN elsewhere).
    job = job_in(tmp_path, "thesis6/sew.toml")
    r = funis.analyze(job)
    (m,) = r.margins
    assert m["constraint"] == "sew" and m["unit"] == "N" and 0 <= m["min"] <= m["median"]
    values = r.inside_margins["sew"]
    assert len(values) == r.counts["inside"] and values.min() == m["min"]
    r.save(tmp_path / "r.json", tmp_path / "b.npz")
    data = funis.load_boxes(tmp_path / "b.npz")
    inside = data["status"] == funis.analysis.INSIDE
    np.testing.assert_array_equal(data["margin_sew"][inside], values)
    assert np.isnan(data["margin_sew"][~inside]).all()
    assert funis.analyze(job.with_settings(margins=False)).margins == []


def test_volumes_partition_the_workspace(tmp_path) -> None:
    r = funis.analyze(job_in(tmp_path))
    v = r.volumes
    assert v["inside"] + v["outside"] + v["undetermined"] + v["pending"] == pytest.approx(v["total"], rel=1e-9)
    assert v["total"] == pytest.approx(4 * 3 * 2.5)
    assert len(r.boxes) == sum(r.counts[k] for k in ("inside", "outside", "undetermined", "pending"))


def test_save_writes_json_and_npz(tmp_path) -> None:
    job = job_in(tmp_path)
    r = funis.analyze(job)
    r.save(tmp_path / "r.json", tmp_path / "b.npz", robot=job.robot)
    summary = json.loads((tmp_path / "r.json").read_text())
    assert summary["verdict"] == "invalid" and summary["boxes_file"].endswith("b.npz")
    data = funis.load_boxes(tmp_path / "r.json")
    np.testing.assert_array_equal(data["status"], r.boxes.status)
    assert data["exit_points"].shape == (4, 3)


def test_budget_resume_and_refine(tmp_path) -> None:
    job = job_in(tmp_path).with_settings(max_boxes=2000)
    partial = funis.analyze(job)
    assert partial.status == "box_budget_exhausted" and partial.counts["pending"] > 0
    assert job.checkpoint.is_file()
    resumed = funis.analyze(job.with_settings(max_boxes=10**9), resume=True)
    full = funis.analyze(job_in(tmp_path / "full"))
    assert resumed.status == "complete"
    assert resumed.counts == full.counts
    finer = job.with_settings(max_boxes=10**9, eps_position=0.025)
    refined = funis.analyze(finer, refine=True)
    assert refined.volumes["undetermined"] < 0.7 * full.volumes["undetermined"]
    assert refined.counts["inside"] >= full.counts["inside"]


def test_resume_without_checkpoint_is_a_clean_error(tmp_path) -> None:
    with pytest.raises(funis.InvalidArgumentError, match="no checkpoint"):
        funis.analyze(job_in(tmp_path / "nothing"), resume=True)


def test_progress_callback_can_stop_the_run(tmp_path) -> None:
    seen = []

    def progress(evaluated, fraction, inside, outside, undetermined) -> bool:
        seen.append(fraction)
        return len(seen) < 3

    r = funis.analyze(job_in(tmp_path).with_settings(traversal="exhaustive"), progress=progress)
    assert r.status == "interrupted" and len(seen) == 3
    assert all(0 <= f <= 1 for f in seen) and seen == sorted(seen)


def test_pave_rejects_bad_arguments() -> None:
    robot = funis.Robot.from_file("examples/point_mass/robot.toml")
    with pytest.raises(funis.InvalidArgumentError, match="unknown constraint"):
        funis.pave(robot, "nonsense", [(0, 1)] * 3 + [(0, 0)] * 3, eps=[0.1, 0.1])
    with pytest.raises(funis.InvalidArgumentError, match=r"6 .lo, hi. pairs"):
        funis.pave(robot, "cable_length", [(0, 1)] * 3, eps=[0.1, 0.1])
    with pytest.raises(funis.InvalidArgumentError, match="max_deg"):
        funis.pave(robot, ("inclination", {}), [(0, 1)] * 3 + [(0, 0)] * 3, eps=[0.1, 0.1])
