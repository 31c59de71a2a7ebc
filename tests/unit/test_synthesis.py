"""Design synthesis checked by sampling, with float models written here independently of the core.

A reduced version of ``examples/synthesis/thesis6_frame.toml`` (the same constraints over a part of
its design space where solutions, rejections and not certifiable boxes meet): designs drawn in
solution boxes, each robot drawn within its tolerances about the design, hold every constraint at
every sampled pose of the workspace (≥ 10⁴ poses in all); designs drawn in rejected boxes fail the
rejecting constraint at poses of the witness pose box; not certifiable designs fail as their
counterexample says.
"""

from __future__ import annotations

import math
from pathlib import Path

import funis
import numpy as np
import pytest

from .test_robot import rotation

EXAMPLES = Path("examples/synthesis")
G = 9.81
MU0 = 0.064  # kg/m, robot_surveyed.toml
PILLAR = (np.array([-9.15, 5.75, -4.0]), np.array([-8.65, 6.25, 0.0]))  # the mesh's box, placed
RADIUS = 0.002  # m, half the cables' diameter
POSES = 10_000


def reduced_job(tmp_path: Path) -> funis.SynthesisJob:
    text = (EXAMPLES / "thesis6_frame.toml").read_text()
    text = (text.replace("range = [9.6, 10.4]", "range = [10.0, 10.4]")
            .replace("range = [7.1, 7.9]", "range = [7.1, 7.5]")
            .replace("range = [-0.4, 0.4]", "range = [-0.2, 0.2]")
            .replace('"../thesis6/', f'"{Path.cwd() / "examples/thesis6"}/')
            .replace('"../obstacle/', f'"{Path.cwd() / "examples/obstacle"}/'))
    (tmp_path / "job.toml").write_text(text)
    return funis.SynthesisJob.from_file(tmp_path / "job.toml").with_settings(output_dir=tmp_path / "out")


def draw(iv, rng: np.random.Generator) -> float:
    lo, hi = (float(x) for x in iv)
    return float(rng.uniform(lo, hi)) if hi > lo else lo


def sample_robot(robot: funis.Robot, rng: np.random.Generator) -> dict:
    d = robot.to_dict()
    return {
        "a": np.array([[draw(x, rng) for x in c["exit_point"]] for c in d["cables"]]),
        "b": np.array([[draw(x, rng) for x in c["platform_point"]] for c in d["cables"]]),
        "lmin": np.array([draw(c["length_min"], rng) for c in d["cables"]]),
        "lmax": np.array([draw(c["length_max"], rng) for c in d["cables"]]),
        "mass": draw(d["platform"]["mass"], rng),
        "com": np.array([draw(x, rng) for x in d["platform"]["centre_of_mass"]]),
    }


def segment_box_distance(p: np.ndarray, q: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> float:
    t = np.linspace(0.0, 1.0, 4001)[:, None]
    points = p + t * (q - p)
    gap = np.maximum(np.maximum(lo - points, points - hi), 0.0)
    return float(np.min(np.linalg.norm(gap, axis=1)))


def failures(robot: dict, pose: np.ndarray) -> set[str]:
    """The constraints of the job the robot fails at the pose (float model)."""
    r = rotation(*pose[3:6])
    b = robot["b"] @ r.T
    tips = pose[:3] + b
    chord = tips - robot["a"]
    length = np.linalg.norm(chord, axis=1)
    out = set()
    if np.any(length < robot["lmin"]) or np.any(length > robot["lmax"]):
        out.add("cable_length")
    if np.any(np.arccos(-chord[:, 2] / length) > math.radians(41.3)):
        out.add("inclination")
    if any(segment_box_distance(a, t, *PILLAR) <= RADIUS for a, t in zip(robot["a"], tips, strict=True)):
        out.add("cable_obstacle")
    u = -chord / length[:, None]
    w = np.vstack([u.T, np.cross(b, u).T])
    weight = np.array([0.0, 0.0, -robot["mass"] * G])
    moment = np.cross(r @ robot["com"], weight)
    for fz in (-50.0, 50.0):
        tau = np.linalg.solve(w, -np.concatenate([weight + [0.0, 0.0, fz], moment]))
        if np.any(tau < MU0 * G * length):
            out.add("wfw")
    return out


@pytest.fixture(scope="module")
def synthesis(tmp_path_factory) -> tuple[funis.SynthesisJob, funis.SynthesisResult]:
    job = reduced_job(tmp_path_factory.mktemp("synthesis"))
    return job, funis.synthesize(job)


def test_solutions_hold_everywhere_in_floats(synthesis) -> None:
    job, result = synthesis
    rng = np.random.default_rng(15)
    bx = result.boxes
    solutions = np.flatnonzero(bx.status == funis.synthesis.INSIDE)
    assert len(solutions) > 10
    workspace = np.array(job.to_dict()["problem"]["task"]["region"], dtype=float)
    for k in range(POSES // 20):
        i = solutions[k % len(solutions)]
        design = rng.uniform(bx.lo[i], bx.hi[i])
        robot = sample_robot(job.robot_for(design, design), rng)
        for _ in range(20):
            pose = rng.uniform(workspace[:, 0], workspace[:, 1])
            assert not failures(robot, pose), f"design {design} of solution box {i} fails at {pose}"


def test_rejected_designs_fail_at_their_witness(synthesis) -> None:
    job, result = synthesis
    rng = np.random.default_rng(16)
    rejected = [r for r in result.state["rejected"] if r["clash"] is None]
    assert rejected
    for r in rejected:
        box = np.array(r["region"], dtype=float)
        pose_box = np.array(r["pose"], dtype=float)
        name = result.constraints[r["constraint"]]
        for _ in range(20):
            design = rng.uniform(box[:, 0], box[:, 1])
            robot = sample_robot(job.robot_for(design, design), rng)
            pose = rng.uniform(pose_box[:, 0], pose_box[:, 1])
            assert name in failures(robot, pose), f"design {design} holds {name} at {pose}"


def test_not_certifiable_designs_fail_as_their_counterexample_says(synthesis) -> None:
    _, result = synthesis
    found = result.state["not_certifiable"]
    assert found
    for n in found:
        ce = n["counterexample"]
        c = ce["robot"]
        robot = {"a": np.array([[x[0] for x in cable["exit_point"]] for cable in c["cables"]]),
                 "b": np.array([[x[0] for x in cable["platform_point"]] for cable in c["cables"]]),
                 "lmin": np.array([cable["length_min"][0] for cable in c["cables"]]),
                 "lmax": np.array([cable["length_max"][1] for cable in c["cables"]]),
                 "mass": c["platform"]["mass"][0], "com": np.array([x[0] for x in c["platform"]["centre_of_mass"]])}
        box = np.array(n["region"], dtype=float)
        assert np.all((box[:, 0] <= n["design"]) & (np.array(n["design"]) <= box[:, 1]))
        assert result.constraints[ce["constraint"]] in failures(robot, np.array(ce["pose"]))


def test_threads_do_not_change_the_synthesis(tmp_path) -> None:
    job = funis.SynthesisJob.from_file(EXAMPLES / "planar.toml")
    runs = [funis.synthesize(job.with_settings(output_dir=tmp_path / str(t)), threads=t) for t in (1, 2)]
    for a, b in zip(runs[0].boxes.__dict__.values(), runs[1].boxes.__dict__.values(), strict=True):
        np.testing.assert_array_equal(a, b)


def test_the_solution_robot_file_reverifies(tmp_path) -> None:
    job = funis.SynthesisJob.from_file(EXAMPLES / "planar.toml").with_settings(output_dir=tmp_path / "s")
    result = funis.synthesize(job)
    path = funis.synthesis.write_solution_robot(job, result, tmp_path / "robot.toml")
    analysis_job = (EXAMPLES / "planar.toml").read_text().split("[[variable]]")[0]
    analysis_job = analysis_job.replace('robot = "planar_robot.toml"', f'robot = "{path}"')
    (tmp_path / "check.toml").write_text(analysis_job + f'\n[output]\ndir = "{tmp_path / "a"}"\n')
    assert funis.analyze(tmp_path / "check.toml").verdict == "valid"
