"""The verdict *not certifiable*: a counterexample robot, checked with an independent float model.

thesis6 with the thesis's tolerances over the region of ``sew_tolerances.toml``: funis cannot
prove SEW on any box, and must name a robot within the tolerances and a pose at which that
robot cannot hold its platform with non-negative tensions. Here the six tensions are solved
for in plain floats (six cables: the wrench matrix is square) and one must be negative.
"""

from __future__ import annotations

import json
from pathlib import Path

import funis
import numpy as np

from ..test_robot import rotation


def point(iv) -> float:
    lo, hi = iv
    assert lo == hi, "a counterexample's parameters are points"
    return lo


def within(value, nominal) -> bool:
    return nominal[0] <= value[0] and value[1] <= nominal[1]


def tensions(robot: dict, pose: list[float]) -> np.ndarray:
    """τ with W·τ + w = 0: columns (u_i, (R b_i) × u_i), u_i the unit vector from B_i to A_i."""
    r = rotation(*pose[3:6])
    a = np.array([[point(x) for x in c["exit_point"]] for c in robot["cables"]])
    b = np.array([[point(x) for x in c["platform_point"]] for c in robot["cables"]]) @ r.T
    u = a - (np.array(pose[:3]) + b)
    u /= np.linalg.norm(u, axis=1)[:, None]
    w = np.vstack([u.T, np.cross(b, u).T])
    weight = point(robot["platform"]["mass"]) * np.array([point(g) for g in robot["gravity"]])
    com = r @ np.array([point(x) for x in robot["platform"]["centre_of_mass"]])
    return np.linalg.solve(w, -np.concatenate([weight, np.cross(com, weight)]))


def test_a_counterexample_fails_sew_in_floats(tmp_path) -> None:
    job = funis.Job.from_file("examples/thesis6/sew_tolerances.toml").with_settings(output_dir=tmp_path / "out")
    result = funis.analyze(job)
    assert result.verdict == "not_certifiable" and result.witness is None
    ce = result.counterexample
    assert ce["constraint"] == "sew" and len(ce["pose"]) == 6
    region = job.to_dict()["task"]["region"]
    assert all(lo <= x <= hi for x, (lo, hi) in zip(ce["pose"], region, strict=True))
    nominal = job.robot.to_dict()
    for c, n in zip(ce["robot"]["cables"], nominal["cables"], strict=True):
        for key in ("exit_point", "platform_point"):
            assert all(within(x, y) for x, y in zip(c[key], n[key], strict=True))
    assert within(ce["robot"]["platform"]["mass"], nominal["platform"]["mass"])
    assert tensions(ce["robot"], ce["pose"]).min() < -1.0  # N: far from rounding
    # The nominal robot holds the platform there: it is the tolerances that fail.
    assert tensions(_nominal_points(nominal), ce["pose"]).min() > 0
    result.save(tmp_path / "result.json", tmp_path / "boxes.npz", robot=job.robot)
    assert json.loads((tmp_path / "result.json").read_text())["counterexample"] == ce


def _nominal_points(robot: dict) -> dict:
    mid = lambda iv: [0.5 * (iv[0] + iv[1])] * 2 if iv is not None else None
    vec = lambda v: [mid(x) for x in v]
    return {
        "cables": [{"exit_point": vec(c["exit_point"]), "platform_point": vec(c["platform_point"])} for c in robot["cables"]],
        "platform": {"mass": mid(robot["platform"]["mass"]), "centre_of_mass": vec(robot["platform"]["centre_of_mass"])},
        "gravity": vec(robot["gravity"]),
    }


def test_no_counterexample_when_asked_for_none(tmp_path) -> None:
    text = Path("examples/thesis6/sew_tolerances.toml").read_text()
    text = text.replace('traversal = "exhaustive"', 'traversal = "exhaustive"\ncounterexamples = 0')
    robot = Path("examples/thesis6/robot.toml").resolve()
    (tmp_path / "job.toml").write_text(text.replace('robot = "robot.toml"', f'robot = "{robot}"'))
    result = funis.analyze(funis.Job.from_file(tmp_path / "job.toml").with_settings(output_dir=tmp_path / "out0"))
    assert result.verdict == "undetermined" and result.counterexample is None
