"""Interference from Python: collision jobs, single poses with their culprits, pavings."""

from __future__ import annotations

import math
from pathlib import Path

import funis


def test_collision_jobs_and_poses(tmp_path) -> None:
    job = funis.Job.from_file("examples/obstacle/cable_platform.toml").with_settings(output_dir=tmp_path / "c")
    assert funis.analyze(job).verdict == "valid"
    # Upside down, the cables rise through the platform's body: proven colliding, cable named.
    together, [upside_down] = job.explain_pose([0, 0, 2, math.pi, 0, 0])
    assert together == "outside"
    assert upside_down["verdict"] == "outside" and "meets the platform" in upside_down["culprit"]
    cables = funis.Job.from_file("examples/cogiro/cable_cable.toml")
    pose = [-0.96875, -0.59375, 2.84375, 0, math.radians(-9.0625), math.radians(-29.8)]
    _, [meet] = cables.explain_pose(pose)
    assert meet == {"constraint": "cable_cable", "verdict": "outside", "culprit": "cables 6 and 8 meet"}
    assert cables.evaluate_poses([pose, [0, 0, 2.5, 0, 0, 0]]).tolist() == [0, 1]


def test_sagging_cables_from_python(tmp_path) -> None:
    # The same job with catenary cables: the pose clear of the straight cables by millimetres is
    # not proven clear of the sagging ones; a central pose is.
    text = Path("examples/cogiro/cable_cable.toml").read_text().replace(
        'robot = "robot.toml"', f'robot = "{Path("examples/cogiro/robot.toml").resolve()}"\ncable_model = "catenary"')
    job_file = tmp_path / "catenary.toml"
    job_file.write_text(text)
    job = funis.Job.from_file(job_file)
    near = [-0.96875, -0.59375, 2.84375, 0, math.radians(-9.0625), math.radians(-29.2)]
    assert job.evaluate_poses([near, [0, 0, 2.5, 0, 0, 0]]).tolist() == [2, 1]


def test_pave_cable_cable() -> None:
    region = [(-1, 1), (-1, 1), (2, 3), (0, 0), (0, 0), (0, 0)]
    paving = funis.pave("examples/cogiro/robot.toml", [("cable_cable", {"cable_radius": 0.01})], region, [0.5, 0.02])
    assert paving.verdict == "valid" and paving.constraints == ["cable_cable"]
