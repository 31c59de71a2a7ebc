"""The sampled truth of a statics job, by a float model independent of funis's Rust core (numpy and
scipy's HiGHS LPs): the share of poses drawn uniformly in the job's box at which the *nominal* robot
(every tolerance at its midpoint) satisfies every constraint of the job. It is what a sampling tool
would report, with no guarantee; funis's inside / outside volumes are measured against it in
`docs/BENCHMARKS.md` (issue 14, item 5).

Models (segment cables, unit wrench matrix `W`, columns `[u_i; QB_i × u_i]`, moments about the
platform origin): SEW `W·τ = −w_weight, τ ≥ 0`; WFW the same for every vertex of the wrench box with
`max(τ_min, μ0·g·ρ) ≤ τ ≤ τ_max`; WCW rank 6 and `W·τ = 0` with `τ > 0`; SECW WCW with the weight's
column appended; cable_length `ρ_min ≤ ρ ≤ ρ_max`.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np
from scipy.optimize import linprog


def _mid(x: Any) -> Any:
    if isinstance(x, list) and len(x) == 2 and all(isinstance(v, (int, float)) for v in x):
        return 0.5 * (float(x[0]) + float(x[1]))
    if isinstance(x, list):
        return [_mid(v) for v in x]
    return x


def _rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


class NominalRobot:
    """The nominal robot of a job's `to_dict()["task"]["robot"]`."""

    def __init__(self, robot: dict[str, Any]) -> None:
        cables = robot["cables"]
        self.a = np.array([_mid(c["exit_point"]) for c in cables])
        self.b = np.array([_mid(c["platform_point"]) for c in cables])
        self.length = [(_mid(c["length_min"]), _mid(c["length_max"])) for c in cables]
        self.t_min = [_mid(c["tension_min"]) if c.get("tension_min") else 0.0 for c in cables]
        self.t_max = [_mid(c["tension_max"]) if c.get("tension_max") else math.inf for c in cables]
        self.mu = [_mid(c["linear_mass"]) if c.get("linear_mass") else 0.0 for c in cables]
        g = np.array(_mid(robot["gravity"]))
        self.g = g
        self.mass = _mid(robot["platform"]["mass"])
        self.com = np.array(_mid(robot["platform"]["centre_of_mass"]))

    def statics(self, pose: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Unit wrench matrix, cable lengths, weight wrench and the weight's unit-mass column."""
        r = _rotation(*pose[3:])
        qb = self.b @ r.T
        d = self.a - pose[:3] - qb
        rho = np.linalg.norm(d, axis=1)
        u = d / rho[:, None]
        w = np.vstack([u.T, np.cross(qb, u).T])
        qg = r @ self.com
        column = np.concatenate([self.g, np.cross(qg, self.g)])
        return w, rho, self.mass * column, column


def _feasible(w: np.ndarray, b: np.ndarray, lo: list[float], hi: list[float]) -> bool:
    bounds = [(lo_i, None if math.isinf(hi_i) else hi_i) for lo_i, hi_i in zip(lo, hi, strict=True)]
    res = linprog(np.zeros(w.shape[1]), A_eq=w, b_eq=b, bounds=bounds, method="highs")
    return bool(res.status == 0)


def _wrench_closure(w: np.ndarray) -> bool:
    s = np.linalg.svd(w, compute_uv=False)
    if w.shape[1] <= 6 or s.min() <= 1e-9 * s.max():
        return False
    m = w.shape[1]
    # max t subject to W·τ = 0, t ≤ τ ≤ 1.
    c = np.zeros(m + 1)
    c[-1] = -1.0
    a_ub = np.hstack([-np.eye(m), np.ones((m, 1))])
    res = linprog(c, A_ub=a_ub, b_ub=np.zeros(m), A_eq=np.hstack([w, np.zeros((6, 1))]),
                  b_eq=np.zeros(6), bounds=[(0, 1)] * m + [(None, None)], method="highs")
    return bool(res.status == 0 and -res.fun > 1e-9)


def holds(robot: NominalRobot, constraints: list[dict[str, Any]], pose: np.ndarray) -> bool:
    """Whether the nominal robot satisfies every constraint at a float pose."""
    w, rho, weight, column = robot.statics(pose)
    gravity = float(np.linalg.norm(robot.g))
    for spec in constraints:
        kind = spec["kind"]
        if kind == "cable_length":
            if not all(lo <= r <= hi for r, (lo, hi) in zip(rho, robot.length, strict=True)):
                return False
        elif kind == "sew":
            if not _feasible(w, -weight, [0.0] * len(rho), [math.inf] * len(rho)):
                return False
        elif kind == "wfw":
            lo = [max(t, mu * gravity * r) for t, mu, r in zip(robot.t_min, robot.mu, rho, strict=True)]
            box = [tuple(sorted({float(x[0]), float(x[1])})) for x in spec["wrench"]]
            if not all(_feasible(w, -(weight + np.array(v)), lo, robot.t_max) for v in itertools.product(*box)):
                return False
        elif kind == "wcw":
            if not _wrench_closure(w):
                return False
        elif kind == "secw":
            if not _wrench_closure(np.hstack([w, column[:, None]])):
                return False
        else:
            raise ValueError(f"no float model for the constraint kind {kind!r}")
    return True


def sampled_truth(task: dict[str, Any], n: int, seed: int = 0) -> float:
    """The share of `n` poses drawn uniformly in the task's box at which the nominal robot satisfies
    every constraint of the task."""
    robot = NominalRobot(task["robot"])
    region = np.array(task["region"], dtype=float)[:6]
    rng = np.random.default_rng(seed)
    poses = region[:, 0] + rng.uniform(0.0, 1.0, (n, 6)) * (region[:, 1] - region[:, 0])
    return float(np.mean([holds(robot, task["constraints"], p) for p in poses]))
