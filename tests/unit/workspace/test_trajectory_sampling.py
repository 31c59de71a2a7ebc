"""Trajectory checks against sampled poses (issue 18, item 1; promise 2): the path of an independent
model (scipy's cubic Hermite spline, numpy's linear interpolation) lies in funis's enclosures; poses
drawn at sampled times within the tracking error are checked point-wise — none fails in a time
interval proven safe, none holds in one proven failing — and the platform against the pillar by a
float model of its own (points of the platform's box in the pillar's)."""

from __future__ import annotations

import funis
import numpy as np
import pytest
from funis.analysis import INSIDE, OUTSIDE
from scipy.interpolate import CubicHermiteSpline

CLOSE = "examples/trajectory/pillar_close.toml"
PROFILE_ERROR = 0.005   # m, on each mesh (the job's)
PILLAR = (np.array([2.25, -0.25, 0.0]), np.array([2.75, 0.25, 4.0]))   # m, after its placement
PLATFORM = (np.array([-0.5, -0.5, -0.1]), np.array([0.5, 0.5, 1.0]))    # m, platform frame


def independent_path(job: funis.TrajectoryJob, interpolation: str):
    times, poses = job.waypoints
    if interpolation == "linear":
        return lambda t: np.stack([np.interp(t, times, poses[:, k]) for k in range(6)], axis=-1)
    slopes = np.zeros_like(poses)
    slopes[1:-1] = (poses[2:] - poses[:-2]) / (times[2:] - times[:-2])[:, None]
    return CubicHermiteSpline(times, poses, slopes)


def rotation(pose: np.ndarray) -> np.ndarray:
    """R = Rz(yaw)·Ry(pitch)·Rx(roll), written out here (not funis's)."""
    r, p, y = pose[3:6]
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


GRID = np.stack(np.meshgrid(*[np.linspace(0, 1, 9)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
PLATFORM_POINTS = PLATFORM[0] + GRID * (PLATFORM[1] - PLATFORM[0])


def platform_in_pillar(pose: np.ndarray, grow: float) -> bool:
    """Whether a point of the platform's box (a 9³ grid) lies in the pillar's box grown by ``grow``."""
    world = PLATFORM_POINTS @ rotation(pose).T + pose[:3]
    inside = np.all((world >= PILLAR[0] - grow) & (world <= PILLAR[1] + grow), axis=1)
    return bool(inside.any())


@pytest.mark.parametrize("interpolation", ["cubic", "linear"])
def test_the_enclosures_hold_the_path_of_an_independent_model(interpolation: str, tmp_path) -> None:
    text = open(CLOSE).read().replace('interpolation = "cubic"', f'interpolation = "{interpolation}"')
    text = text.replace('"../', '"' + str(funis.__file__).rsplit("/python/", 1)[0] + "/examples/")
    (tmp_path / "job.toml").write_text(text)
    job = funis.TrajectoryJob.from_file(tmp_path / "job.toml")
    path = independent_path(job, interpolation)
    rng = np.random.default_rng(18)
    t0, t1 = job.span
    np.testing.assert_allclose(job.path_at(np.linspace(t0, t1, 501)), path(np.linspace(t0, t1, 501)), atol=1e-12)
    e = job.tracking_error
    for _ in range(300):
        a, b = np.sort(rng.uniform(t0, t1, 2))
        b = a + (b - a) * rng.choice([1e-6, 1e-3, 0.1, 1.0])
        lo, hi = job.poses(a, b)
        commanded = path(rng.uniform(a, b, 20))
        assert np.all(commanded - e >= lo - 1e-12) and np.all(commanded + e <= hi + 1e-12), (a, b)


def test_sampled_poses_agree_with_every_decided_time_interval() -> None:
    job = funis.TrajectoryJob.from_file(CLOSE)
    result = funis.check_trajectory(job)
    assert result.verdict == "invalid"
    path = independent_path(job, "cubic")
    e = job.tracking_error
    rng = np.random.default_rng(5)
    b = result.intervals
    checked = {INSIDE: 0, OUTSIDE: 0}
    for lo, hi, status, c in zip(b.lo[:, 0], b.hi[:, 0], b.status, b.constraint, strict=True):
        if status not in checked:
            continue
        t = rng.uniform(lo, hi, 40)
        # Within the tracking error: drawn inside it, and at its corners.
        offsets = rng.uniform(-1, 1, (40, 6))
        offsets[:8] = np.sign(offsets[:8])
        poses = path(t) + offsets * e
        verdicts = job.evaluate_poses(poses)
        if status == INSIDE:
            assert not (verdicts == 0).any(), (lo, hi, poses[verdicts == 0])
            assert not any(platform_in_pillar(p, 2 * PROFILE_ERROR) for p in poses), (lo, hi)
        else:
            assert not (verdicts == 1).any(), (lo, hi, poses[verdicts == 1])
            if result.constraints[c] == "platform_obstacle":
                assert all(platform_in_pillar(p, -2 * PROFILE_ERROR) for p in poses), (lo, hi)
        checked[status] += len(poses)
    assert checked[INSIDE] > 500 and checked[OUTSIDE] > 10, checked
