"""Pavings from the Python API checked by sampling poses and parameter values (plain floats, NumPy).

The float constraint is written here independently of the core: in inside boxes it
holds for every sampled robot within the tolerances, in outside boxes it fails.
"""

from __future__ import annotations

import math

import funis
import numpy as np

from ..test_robot import rotation

SAMPLES = 10_000


def sample_robot(resolved: dict, rng: np.random.Generator):
    cables = resolved["cables"]
    pick = lambda iv: rng.uniform(iv[0], iv[1]) if iv[1] > iv[0] else iv[0]
    a = np.array([[pick(c) for c in cable["exit_point"]] for cable in cables])
    b = np.array([[pick(c) for c in cable["platform_point"]] for cable in cables])
    lmin = np.array([pick(cable["length_min"]) for cable in cables])
    lmax = np.array([pick(cable["length_max"]) for cable in cables])
    return a, b, lmin, lmax


def chords(robot, pose):
    a, b, _, _ = robot
    return pose[:3] + b @ rotation(*pose[3:]).T - a


def cable_length_holds(robot, pose) -> bool:
    lengths = np.linalg.norm(chords(robot, pose), axis=1)
    return bool(np.all((robot[2] <= lengths) & (lengths <= robot[3])))


def inclination_holds(robot, pose, max_rad: float) -> bool:
    c = chords(robot, pose)
    angles = np.arccos(-c[:, 2] / np.linalg.norm(c, axis=1))
    return bool(np.all(angles <= max_rad))


def check(paving: funis.Analysis, resolved: dict, holds, seed: int) -> None:
    rng = np.random.default_rng(seed)
    bx = paving.boxes
    inside = np.flatnonzero(bx.status == 1)
    outside = np.flatnonzero(bx.status == 0)
    assert len(inside) and len(outside)
    for k in range(SAMPLES):
        robot = sample_robot(resolved, rng)
        i = rng.choice(inside if k % 2 == 0 else outside)
        pose = rng.uniform(bx.lo[i], bx.hi[i])
        assert holds(robot, pose) == (k % 2 == 0), f"box {i} ({bx.status[i]}) at pose {pose}"


def test_geometric_workspace_of_thesis6(tmp_path) -> None:
    text = open("examples/thesis6/robot.toml").read().replace("length_max = 28.72", "length_max = 26.0")
    (tmp_path / "robot.toml").write_text(text)
    robot = funis.Robot.from_file(tmp_path / "robot.toml")
    region = [(-3, 3), (-2, -0.5), (-24, -18)] + [(math.radians(a), math.radians(b)) for a, b in [(-1, 16), (-11, 11), (-1, 11)]]
    paving = funis.pave(robot, "cable_length", region, eps=[0.5, math.radians(8)])
    assert paving.status == "complete"
    check(paving, robot.to_dict(), cable_length_holds, 11)


def test_inclinations_of_the_point_mass() -> None:
    robot = funis.Robot.from_file("examples/point_mass/robot.toml")
    paving = funis.pave(robot, ("inclination", {"max_deg": 50}), [(-1, 5), (-1, 4), (-1, 2.9), (0, 0), (0, 0), (0, 0)],
                        eps=[0.1, 0.1])
    check(paving, robot.to_dict(), lambda r, p: inclination_holds(r, p, math.radians(50)), 12)


def test_threads_do_not_change_the_paving() -> None:
    robot = funis.Robot.from_file("examples/point_mass/robot.toml")
    region = [(-1, 5), (-1, 4), (-1, 2.9), (0, 0), (0, 0), (0, 0)]
    one = funis.pave(robot, ["cable_length", ("inclination", {"max_deg": 50})], region, eps=[0.1, 0.1], threads=1)
    two = funis.pave(robot, ["cable_length", ("inclination", {"max_deg": 50})], region, eps=[0.1, 0.1], threads=2)
    assert one.counts == two.counts
    for a, b in zip((one.boxes.lo, one.boxes.hi, one.boxes.status, one.boxes.constraint),
                    (two.boxes.lo, two.boxes.hi, two.boxes.status, two.boxes.constraint), strict=True):
        np.testing.assert_array_equal(a, b)
