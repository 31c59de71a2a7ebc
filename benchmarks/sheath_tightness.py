"""Cables against an obstacle at point poses with every tolerance (issue 14): the share of poses
proven free, proven colliding or undetermined, by their true clearance.

The robot is CoGiRo with exit points in ±10 mm cubes and attachment points in ±5 mm cubes; the
obstacle the pillar of `examples/obstacle` (0.5 m × 0.5 m × 4 m at x = 2.5 m, 5 mm profile error),
cables of 2 mm radius. Poses are drawn in x ∈ [−3, 1.5] m, y ∈ [−1, 1] m, z ∈ [1, 2] m, ±2° per angle,
kept when a nominal cable passes within 4 cm of the pillar's clearance zone without crossing it. True
clearance of a pose: the smallest, over its cables, distance between the pillar and the hull of the
cable's exit-point cube and its rotated attachment-point cube (every cable of every robot within the
tolerances lies in it, and the hull is exactly their union), minus the radius and the profile error;
computed in floats (SLSQP on the hull's weights), independently of funis. A negative clearance means
some robots within the tolerances touch the pillar there and others do not (undetermined is then
the honest answer for the pose), or that every one does.
"""

from __future__ import annotations

import itertools
import json
import math
import subprocess
from pathlib import Path

import funis
import numpy as np
from scipy.optimize import minimize

from .truth import _rotation

ROOT = Path(__file__).resolve().parent.parent
PILLAR = np.array(list(itertools.product([2.25, 2.75], [-0.25, 0.25], [0.0, 4.0])))
REACH = 0.002 + 0.005  # cable radius + profile error, m
LO = np.array([-3.0, -1.0, 1.0] + [-math.radians(2)] * 3)
HI = np.array([1.5, 1.0, 2.0] + [math.radians(2)] * 3)
BINS_MM = [(-1000, 0), (0, 1), (1, 2), (2, 5), (5, 10), (10, 30), (30, 1000)]


def write_job(folder: Path) -> Path:
    """The tolerant CoGiRo robot and the pillar job, written into `folder`."""
    text = (ROOT / "examples" / "cogiro" / "robot.toml").read_text()
    text = text.replace("[cable_defaults]\n",
                        "[cable_defaults]\nexit_point_tolerance = 0.01\nplatform_point_tolerance = 0.005\n", 1)
    (folder / "sheath-robot.toml").write_text(text)
    job = folder / "sheath-pillar.toml"
    job.write_text(f"""name = "sheath-pillar"
robot = "sheath-robot.toml"
[workspace]
position = [[-3.0, 1.5], [-1.0, 1.0], [1.0, 2.0]]
orientation_deg = [[-2, 2], [-2, 2], [-2, 2]]
[[constraint]]
kind = "cable_obstacle"
obstacle_mesh = "{ROOT / 'examples' / 'obstacle' / 'pillar.stl'}"
obstacle_translation = [2.5, 0.0, 0.0]
profile_error = 0.005
cable_radius = 0.002
[output]
dir = "{folder / 'out-sheath'}"
""")
    return job


def _corners(box: list) -> np.ndarray:
    box = box if isinstance(box[0], list) else [[v, v] for v in box]
    return np.array(list(itertools.product(*box)))


def _hull_distance(v: np.ndarray, w: np.ndarray = PILLAR) -> float:
    """Distance between the hulls of the points `v` and `w`."""
    k, m = len(v), len(w)

    def gap(z: np.ndarray) -> np.ndarray:
        return z[:k] @ v - z[k:] @ w

    def f(z: np.ndarray) -> float:
        d = gap(z)
        return float(d @ d)

    def grad(z: np.ndarray) -> np.ndarray:
        d = gap(z)
        return np.concatenate([2 * v @ d, -2 * w @ d])

    sums = [{"type": "eq", "fun": lambda z: z[:k].sum() - 1, "jac": lambda z: np.r_[np.ones(k), np.zeros(m)]},
            {"type": "eq", "fun": lambda z: z[k:].sum() - 1, "jac": lambda z: np.r_[np.zeros(k), np.ones(m)]}]
    r = minimize(f, np.r_[np.full(k, 1 / k), np.full(m, 1 / m)], jac=grad, bounds=[(0, 1)] * (k + m),
                 constraints=sums, method="SLSQP", options={"ftol": 1e-16, "maxiter": 500})
    return math.sqrt(max(float(r.fun), 0.0))


def _chord_distance(p: np.ndarray, q: np.ndarray) -> float:
    """Distance between the segment p–q and the pillar, on 2 001 points (a screen)."""
    x = p + np.linspace(0, 1, 2001)[:, None] * (q - p)
    lo, hi = PILLAR.min(0), PILLAR.max(0)
    return float(np.linalg.norm(np.maximum(0, np.maximum(lo - x, x - hi)), axis=1).min())


def sampled_poses(job: funis.Job, n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """`n` poses near the pillar and their true clearances (m)."""
    cables = job.to_dict()["task"]["robot"]["cables"]
    a = [_corners(c["exit_point"]) for c in cables]
    b = [_corners(c["platform_point"]) for c in cables]
    am, bm = [x.mean(axis=0) for x in a], [x.mean(axis=0) for x in b]
    rng = np.random.default_rng(seed)
    poses, clearances = [], []
    while len(poses) < n:
        pose = LO + rng.random(6) * (HI - LO)
        r = _rotation(*pose[3:])
        near = min(_chord_distance(am[i], pose[:3] + r @ bm[i]) for i in range(len(cables)))
        if not 0.0 < near <= 0.04 + REACH:
            continue
        poses.append(pose)
        clearances.append(min(_hull_distance(np.vstack([a[i], pose[:3] + b[i] @ r.T]))
                              for i in range(len(cables))) - REACH)
    return np.array(poses), np.array(clearances)


def _baseline_verdicts(python: str, job: Path, poses: np.ndarray) -> np.ndarray:
    code = ("import json, sys, numpy as np, funis; j = funis.Job.from_file(sys.argv[1]); "
            "print(json.dumps(j.evaluate_poses(np.array(json.loads(sys.argv[2]))).tolist()))")
    p = subprocess.run([python, "-c", code, str(job), json.dumps(poses.tolist())], capture_output=True, text=True,
                       check=True)
    return np.array(json.loads(p.stdout.strip().splitlines()[-1]))


def _row(label: str, clearance: np.ndarray, verdicts: np.ndarray) -> str:
    cells = []
    for lo, hi in BINS_MM:
        s = (clearance > lo / 1e3) & (clearance <= hi / 1e3)
        cells.append("" if not s.any() else
                     f"{100 * np.mean(verdicts[s] == 1):.0f} / {100 * np.mean(verdicts[s] == 0):.0f} / "
                     f"{100 * np.mean(verdicts[s] == 2):.0f}")
    free = clearance[verdicts == 1]
    smallest = f"{1e3 * free.min():.2f} mm" if free.size else "none"
    return f"| {label} | " + " | ".join(cells) + f" | {smallest} |"


def sheath_tightness_benchmark(folder: Path, baseline: str | None = None, n: int = 600) -> list[str]:
    """The section of docs/BENCHMARKS.md (module documentation); with `baseline` (another install's
    Python) its verdicts at the same poses beside this build's."""
    path = write_job(folder)
    job = funis.Job.from_file(path)
    poses, clearance = sampled_poses(job, n)
    verdicts = job.evaluate_poses(poses)
    wrong = int(np.sum((verdicts == 1) & (clearance <= 0)))
    header = " | ".join(f"{f'{lo} – ' if lo > -1000 else '≤ '}{hi} mm "
                        f"(n = {np.sum((clearance > lo / 1e3) & (clearance <= hi / 1e3))})" for lo, hi in BINS_MM)
    rows = [_row("this build", clearance, verdicts)]
    if baseline:
        rows.append(_row(f"baseline (`{baseline}`)", clearance, _baseline_verdicts(baseline, path, poses)))
    return ["## Cables against an obstacle at point poses, with every tolerance", "",
            (__doc__ or "").split("\n\n", 1)[1].replace("\n", " ").strip(), "",
            f"Percent of the poses of each true-clearance band proven free / proven colliding / undetermined "
            f"({n} poses; free proven where the clearance is not positive: {wrong}):", "",
            f"| run | {header} | smallest clearance proven free |",
            "|---|" + "---|" * (len(BINS_MM) + 1), *rows, ""]
