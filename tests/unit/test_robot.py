"""Robots from the Python API: loading, the resolved parameters, point-wise inverse kinematics."""

from __future__ import annotations

import math

import funis
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st


def rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll), written independently of the core."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def test_examples_load(examples) -> None:
    for name, n in [("thesis6", 6), ("cogiro", 8), ("point_mass", 4)]:
        robot = funis.Robot.from_file(examples / name / "robot.toml")
        assert robot.n_cables == n
        assert robot.name == name


def test_resolved_parameters_are_intervals(examples) -> None:
    d = funis.Robot.from_file(examples / "cogiro" / "robot.toml").to_dict()
    lo, hi = d["cables"][0]["exit_point"][0]
    assert lo <= -7.1775 <= hi and hi - lo < 1e-14
    assert d["cables"][0]["axial_stiffness"][0] <= 139486.7
    assert d["platform"]["mass"][0] <= 91.058 <= d["platform"]["mass"][1]


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-0.5, 0.5), min_size=6, max_size=6))
def test_inverse_kinematics_matches_an_independent_computation(p) -> None:
    robot = funis.Robot.from_file("examples/thesis6/robot.toml")
    pose = [p[0] * 6, p[1] * 3, -21 + p[2] * 6, p[3], p[4], p[5]]
    ik = robot.inverse_kinematics(pose)
    a, b = robot.nominal_points()
    world_b = pose[:3] + b @ rotation(*pose[3:]).T
    chords = world_b - a
    np.testing.assert_allclose(ik.chords, chords, rtol=0, atol=1e-12)
    np.testing.assert_allclose(ik.lengths, np.linalg.norm(chords, axis=1), rtol=1e-14)
    np.testing.assert_allclose(ik.unit_vectors, -chords / np.linalg.norm(chords, axis=1)[:, None], atol=1e-14)


def test_bad_pose_is_a_clean_error() -> None:
    robot = funis.Robot.from_file("examples/thesis6/robot.toml")
    with pytest.raises(funis.InvalidArgumentError):
        robot.inverse_kinematics([0, 0, 0])


NAN = float("nan")


@pytest.mark.parametrize("call", [
    # Each panicked, looped forever (ignoring Ctrl-C) or returned NaN silently (issue 19).
    lambda r, j: r.inverse_kinematics([NAN] * 6),
    lambda r, j: r.inverse_kinematics([1e308, 0, 1.5, 0, 0, 0]),
    lambda r, j: r.tension_distribution([NAN] * 6),
    lambda r, j: r.tension_distribution([0, 0, 1.5, 0, 0, 0], wrench=[NAN] * 6),
    lambda r, j: r.catenary_inverse([NAN, 0, 1.5, 0, 0, 0]),
    lambda r, j: r.catenary_inverse([float("inf"), 0, 1.5, 0, 0, 0]),
    lambda r, j: j.explain_pose([NAN] * 6),
    lambda r, j: j.evaluate_poses([[0, 0, 1.5, 0, 0, 0], [NAN] * 6]),
    lambda r, j: j.evaluate_poses([[1e308, 0, 1.5, 0, 0, 0]]),
])
def test_non_finite_and_overflowing_poses_are_clean_errors(call) -> None:
    robot = funis.Robot.from_file("examples/cogiro/robot.toml")
    job = funis.Job.from_file("examples/obstacle/pillar.toml")
    with pytest.raises(funis.InvalidArgumentError, match=r"finite number|beyond"):
        call(robot, job)


def test_file_errors_are_input_file_errors(tmp_path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text("[platform]\nmass = 1\n[[cable]]\nexit_point = [0, 0]\nplatform_point = [0,0,0]\nlength_max = 1\n")
    with pytest.raises(funis.InputFileError) as e:
        funis.Robot.from_file(bad)
    assert e.value.line == "4" and e.value.key == "cable[0].exit_point"
    assert isinstance(e.value, ValueError) and "expected three coordinates" in str(e.value)
    with pytest.raises(funis.InputFileError, match="cannot read"):
        funis.Robot.from_file(tmp_path / "missing.toml")


def test_cable_models(tmp_path) -> None:
    text = ("cable_model = \"{}\"\n[platform]\nmass = 1\n[[cable]]\nexit_point = [0, 0, 1]\n"
            "platform_point = [0, 0, 0]\nlength_max = 2\n{}")
    for model, extra in (("segment", ""), ("elastic", "axial_stiffness = 1e5\n"),
                         ("catenary", "linear_mass = 0.1\n")):
        path = tmp_path / f"{model}.toml"
        path.write_text(text.format(model, extra))
        assert funis.Robot.from_file(path).cable_model == model
    path = tmp_path / "bad.toml"
    path.write_text(text.format("catenary", ""))
    with pytest.raises(funis.InputFileError, match="linear_mass") as e:
        funis.Robot.from_file(path)
    assert e.value.key == "cable_model"
    path.write_text(text.format("rope", ""))
    with pytest.raises(funis.InputFileError, match="use \"segment\", \"elastic\" or \"catenary\""):
        funis.Robot.from_file(path)
    robot = funis.Robot.from_file("examples/cogiro/robot.toml")
    assert robot.cable_model == "segment" and robot.with_cable_model("elastic").cable_model == "elastic"
    with pytest.raises(funis.InvalidArgumentError):
        robot.with_cable_model("rope")
    # Massless elastic cables: shorter than their chords by the stretch τ/ES.
    pose = [0.0, 0.0, 2.0, 0.0, 0.0, 0.0]
    eq = robot.with_cable_model("elastic").catenary_inverse(pose)
    chords = robot.inverse_kinematics(pose).lengths
    assert np.all(eq.unstretched_lengths < chords) and np.allclose(eq.max_sag, 0.0, atol=1e-12)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.floats(-0.8, 0.8), min_size=3, max_size=3), st.lists(st.floats(-0.2, 0.2), min_size=3, max_size=3))
def test_tension_distributions_balance_the_weight(p, angles) -> None:
    """Every feasible distribution balances the weight (checked here with NumPy) within the limits."""
    robot = funis.Robot.from_file("examples/ipanema2/robot.toml")
    pose = [p[0] * 3, p[1] * 2, 3 + p[2] * 1.5, *angles]
    a, b = robot.nominal_points()
    rot = rotation(*pose[3:])
    qb = b @ rot.T
    u = a - (pose[:3] + qb)
    u /= np.linalg.norm(u, axis=1)[:, None]
    w = np.vstack([u.T, np.cross(qb, u).T])
    weight = np.array([0, 0, -10 * 9.81])
    wrench = np.concatenate([weight, np.cross(rot @ np.array([0, 0, 0.5]), weight)])
    results = {m: robot.tension_distribution(pose, method=m) for m in ("closed-form", "lp-sum", "lp-max", "min-norm")}
    for m, d in results.items():
        if d.feasible:
            assert np.abs(w @ d.tensions + wrench).max() < 1e-6, m
            assert d.tensions.min() >= -1e-6 and d.tensions.max() <= 200 + 1e-6, m
    if results["closed-form"].feasible:
        assert results["lp-sum"].feasible, "the LP decides feasibility exactly: it must find one too"
        assert results["lp-sum"].tensions.sum() <= results["closed-form"].tensions.sum() + 1e-6
