"""Trajectories: a time-parametrised path of the platform, checked against an analysis's constraints
by bisecting time (thesis 5.6.3).

A trajectory job is an analysis job whose ``[workspace]`` is replaced by a ``[trajectory]`` table:
waypoints ``(t, x, y, z, roll, pitch, yaw)`` (s, m, degrees by default) in the file or in a CSV file,
their interpolation (``linear``, or ``cubic``: a C¹ cubic Hermite spline, central-difference
velocities, at rest at both ends), the tracking error (half-widths of the box of poses the platform
may take around each commanded pose) and the time resolution ``eps_time`` (see ``docs/FORMAT.md``).
Each time interval stands for every pose within the tracking error of every commanded pose of that
interval, enclosed in interval arithmetic (the interpolation's own enclosure, not the hull of
sampled points), and is proven inside, outside or left undetermined.
"""

from __future__ import annotations

from dataclasses import dataclass
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np

from . import _core
from ._files import write_json_atomically
from .analysis import OUTSIDE, STATUS_NAMES, UNDETERMINED, ProgressCallback, _poses_array, describe_inputs
from .boxes import Boxes
from .robot import Robot


class TrajectoryJob:
    """A trajectory job read from a file.

    Examples
    --------
    >>> import funis
    >>> job = funis.TrajectoryJob.from_file("examples/trajectory/pillar.toml")
    >>> job.span
    (0.0, 12.0)
    >>> job.path_at([8.0])[0][:3].round(3).tolist()
    [-0.8, 0.0, 1.5]
    """

    def __init__(self, native: _core.TrajectoryJob) -> None:
        self._native = native

    @classmethod
    def from_file(cls, path: str | PathLike[str]) -> TrajectoryJob:
        """Read and validate a trajectory job file, the robot file it names and its CSV file of
        waypoints, if any."""
        return cls(_core.read_trajectory_job_file(Path(path)))

    @property
    def name(self) -> str:
        """The job's name."""
        return self._native.name

    @property
    def robot(self) -> Robot:
        """The robot (every parameter an interval)."""
        return Robot(self._native.robot)

    @property
    def output_dir(self) -> Path:
        """The output folder."""
        return Path(self._native.output_dir)

    @property
    def span(self) -> tuple[float, float]:
        """The time span of the path, from the first waypoint to the last (s)."""
        return self._native.span

    def to_dict(self) -> dict[str, Any]:
        """The job as Python objects (robot, path, tracking error, constraints, settings)."""
        return self._native.to_dict()

    def inputs(self) -> dict[str, Any]:
        """What decides the result (:func:`funis.analysis.describe_inputs`), with the path and
        tracking error in place of a workspace."""
        d = self.to_dict()
        task = d["task"]
        return describe_inputs(task["robot"], {"path": task["path"], "tracking_error": task["tracking_error"]},
                               task["constraints"], d["settings"])

    @property
    def waypoints(self) -> tuple[np.ndarray, np.ndarray]:
        """The waypoints' times ``(n,)`` (s) and poses ``(n, 6)`` (m, rad), the middles of their
        enclosures."""
        path = self.to_dict()["task"]["path"]
        mid = lambda x: 0.5 * (x[0] + x[1])
        return (np.array([mid(t) for t in path["times"]]),
                np.array([[mid(x) for x in pose] for pose in path["poses"]]))

    @property
    def tracking_error(self) -> np.ndarray:
        """Half-widths of the tracking error ``(6,)``: m, then rad."""
        return np.array(self.to_dict()["task"]["tracking_error"])

    def with_settings(self, *, eps_time: float | None = None, max_time_s: float | None = None,
                      counterexamples: int | None = None,
                      output_dir: str | PathLike[str] | None = None) -> TrajectoryJob:
        """A copy with other settings: time ε (s), time budget (s), candidates of the
        counterexample search, output folder."""
        return TrajectoryJob(self._native.with_settings(eps_time, max_time_s, counterexamples,
                                                        None if output_dir is None else Path(output_dir)))

    def path_at(self, times: Any) -> np.ndarray:
        """The commanded poses at ``times`` (s): ``(n, 6)``, m and rad (floats: for plots and
        samples, not a proof)."""
        return self._native.path_at([float(t) for t in np.atleast_1d(np.asarray(times, dtype=float))])

    def poses(self, t_lo: float, t_hi: float) -> tuple[np.ndarray, np.ndarray]:
        """The box of poses the platform may take during ``[t_lo, t_hi]`` (s): the enclosure of the
        path widened by the tracking error, ``(lo, hi)`` (m, rad)."""
        lo, hi = self._native.poses(float(t_lo), float(t_hi))
        return np.array(lo), np.array(hi)

    def evaluate_poses(self, poses: Any, *, threads: int = 0) -> np.ndarray:
        """Point-wise verdicts of the job's constraints at float poses ``(n, 6)`` (m, rad), each a
        degenerate box with every tolerance of the robot: 1 inside, 0 outside (proven), 2
        undetermined."""
        return _core.evaluate_trajectory_poses(self._native, _poses_array(poses), threads)


def status_at(lo: np.ndarray, status: np.ndarray, times: np.ndarray) -> np.ndarray:
    """The status of the time interval that holds each of ``times``, of intervals given by their
    starts ``lo`` (s) and status codes, in any order (for pictures)."""
    order = np.argsort(lo)
    starts = np.asarray(lo)[order]
    return np.asarray(status)[order][np.clip(np.searchsorted(starts, times, side="right") - 1, 0, len(starts) - 1)]


def _spans(lo: np.ndarray, hi: np.ndarray) -> list[list[float]]:
    """Time intervals joined where they touch, in time order."""
    out: list[list[float]] = []
    for a, b in sorted(zip(lo.tolist(), hi.tolist(), strict=True)):
        if out and a <= out[-1][1]:
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b])
    return out


@dataclass
class TrajectoryResult:
    """The check of a trajectory.

    Attributes
    ----------
    name : str
        The job's name.
    verdict : str
        ``"valid"`` (proven: at every time, every pose within the tracking error satisfies every
        constraint, for every robot within the tolerances), ``"invalid"`` (a time interval at every
        time of which every such pose fails a constraint, for every robot: the witness),
        ``"not_certifiable"`` (a robot within the tolerances proven to fail at a pose within the
        tracking error of the commanded pose at some time: the counterexample) or
        ``"undetermined"``.
    safe_share : float
        The share of the time span proven safe (0 to 1).
    witness : dict or None
        ``{"time": [lo, hi] (s), "constraint": name, "culprit": text or None, "pose": the
        commanded pose at the middle of the interval (m, rad)}``.
    counterexample : dict or None
        ``{"time": t (s), "pose": [x, y, z, roll, pitch, yaw] (m, rad; within the tracking error of
        the commanded pose at t), "robot": the robot (every parameter a point), "constraint": name,
        "culprit": text or None}``.
    intervals : Boxes
        Every time interval (``lo``, ``hi`` of shape ``(n, 1)``, s) with its status and the
        constraint an outside one violates.
    status, counts, time_s, constraints
        As for :class:`funis.Analysis` (counts of time intervals).
    """

    name: str
    verdict: str
    safe_share: float
    witness: dict[str, Any] | None
    counterexample: dict[str, Any] | None
    intervals: Boxes
    status: str
    counts: dict[str, int]
    time_s: float
    constraints: list[str]
    span: tuple[float, float]

    @classmethod
    def _from_native(cls, native: _core.TrajectoryCheck, job: TrajectoryJob) -> TrajectoryResult:
        s = native.summary()
        lo, hi, status, constraint = native.boxes()
        witness = s["witness"]
        if witness is not None:
            t = witness["region"][0]
            witness = {"time": t, "constraint": witness["constraint"], "culprit": witness["culprit"],
                       "pose": job.path_at([0.5 * (t[0] + t[1])])[0].tolist()}
        ce = s["counterexample"]
        if ce is not None:
            ce = {"time": s["counterexample_time"], **ce}
        return cls(name=job.name, verdict=s["verdict"], safe_share=s["safe_share"], witness=witness,
                   counterexample=ce, intervals=Boxes(lo, hi, status, constraint), status=s["status"],
                   counts=s["counts"], time_s=s["time_s"], constraints=s["constraints"], span=job.span)

    def spans(self, status: int) -> list[list[float]]:
        """The time intervals of ``status`` (``funis.analysis.INSIDE``, ``OUTSIDE``, ``UNDETERMINED``),
        joined where they touch, in time order (s)."""
        keep = self.intervals.status == status
        return _spans(self.intervals.lo[keep, 0], self.intervals.hi[keep, 0])

    def summary(self) -> dict[str, Any]:
        """Everything but the intervals one by one, as JSON-able values."""
        return {
            "name": self.name, "verdict": self.verdict, "status": self.status, "safe_share": self.safe_share,
            "span": list(self.span), "witness": self.witness, "counterexample": self.counterexample,
            "counts": self.counts, "time_s": self.time_s, "constraints": self.constraints,
            "failing": self.spans(OUTSIDE), "undetermined": self.spans(UNDETERMINED),
            "units": {"time": "s", "position": "m", "orientation": "rad"},
        }

    def save(self, result_file: str | PathLike[str], inputs: dict[str, Any] | None = None) -> None:
        """Write the summary and every time interval (``intervals``: ``[lo, hi, status, constraint
        or null]``) as one JSON file, atomically; with ``inputs`` (:meth:`TrajectoryJob.inputs`)
        those and their fingerprint."""
        b = self.intervals
        rows = [[lo, hi, STATUS_NAMES[s], self.constraints[c] if c >= 0 else None]
                for lo, hi, s, c in zip(b.lo[:, 0].tolist(), b.hi[:, 0].tolist(), b.status.tolist(),
                                        b.constraint.tolist(), strict=True)]
        described = {} if inputs is None else {"fingerprint": inputs["fingerprint"], "inputs": inputs}
        write_json_atomically(Path(result_file), {**self.summary(), "intervals": rows, **described})


def check_trajectory(job: TrajectoryJob | str | PathLike[str], *, threads: int = 0,
                     progress: ProgressCallback | None = None) -> TrajectoryResult:
    """Check a trajectory job: is every pose the platform may take along the path valid, for every
    robot within the tolerances?

    Parameters
    ----------
    job : TrajectoryJob or path
        The job, or the path of a trajectory job file.
    threads : int
        Worker threads (0: one per core). Results do not depend on it.
    progress : callable, optional
        Called after every batch of time intervals (see :data:`funis.analysis.ProgressCallback`).

    Examples
    --------
    >>> import funis
    >>> result = funis.check_trajectory("examples/trajectory/pillar.toml")
    >>> result.verdict, result.safe_share
    ('valid', 1.0)
    >>> close = funis.check_trajectory("examples/trajectory/pillar_close.toml")
    >>> close.verdict, close.witness["constraint"]
    ('invalid', 'platform_obstacle')
    """
    if not isinstance(job, TrajectoryJob):
        job = TrajectoryJob.from_file(job)
    return TrajectoryResult._from_native(_core.run_trajectory(job._native, threads, progress), job)
