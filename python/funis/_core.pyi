"""Type stub of the native module funis._core (checked against the built module by the tests)."""

from typing import Any, Callable, Sequence

import numpy as np
import numpy.typing as npt

__version__: str

ProgressCallback = Callable[[int, float, int, int, int], bool]

class Robot:
    @property
    def name(self) -> str: ...
    @property
    def n_cables(self) -> int: ...
    def to_json(self) -> str: ...
    def nominal_points(self) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def inverse_kinematics(self, pose: list[float]) -> dict[str, npt.NDArray[np.float64]]: ...
    def tension_distribution(self, pose: list[float], applied: list[float], method: str) -> str: ...
    def catenary_inverse(self, pose: list[float], applied: list[float]) -> dict[str, Any]: ...
    def catenary_forward(self, lengths: list[float], start: list[float], applied: list[float]) -> dict[str, Any]: ...
    def catenary_box_model(
        self, lo: list[float], hi: list[float], applied_lo: list[float], applied_hi: list[float]
    ) -> str: ...
    @property
    def cable_model(self) -> str: ...
    def with_cable_model(self, name: str) -> Robot: ...

class Job:
    @property
    def name(self) -> str: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def output_dir(self) -> str: ...
    @property
    def checkpoint(self) -> str | None: ...
    def to_json(self) -> str: ...
    def with_settings(
        self,
        eps_position: float | None = None,
        eps_orientation: float | None = None,
        max_boxes: int | None = None,
        max_time_s: float | None = None,
        traversal: str | None = None,
        output_dir: str | None = None,
    ) -> Job: ...

class Analysis:
    def summary_json(self) -> str: ...
    def boxes(
        self,
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.int8], npt.NDArray[np.int16]]: ...

def read_robot(path: str) -> Robot: ...
def read_job(path: str) -> Job: ...
def run_analysis(
    job: Job,
    resume: str | None = None,
    refine: bool = False,
    threads: int = 0,
    progress: ProgressCallback | None = None,
) -> Analysis: ...
def pave(
    robot: Robot,
    constraints: list[tuple[str, list[tuple[str, float]]]],
    lo: list[float],
    hi: list[float],
    eps: list[float],
    bisection: str = "largest-first",
    traversal: str = "exhaustive",
    max_boxes: int | None = None,
    max_time_s: float | None = None,
    checkpoint: str | None = None,
    threads: int = 0,
    progress: ProgressCallback | None = None,
) -> Analysis: ...
def evaluate_poses(
    robot: Robot,
    constraints: list[tuple[str, list[tuple[str, float]]]],
    poses: npt.NDArray[np.float64],
    threads: int = 0,
) -> npt.NDArray[np.int8]: ...
def catenary_end_forces(
    dx: npt.NDArray[np.float64],
    dz: npt.NDArray[np.float64],
    unstretched_length: npt.NDArray[np.float64],
    axial_stiffness: npt.NDArray[np.float64],
    weight_per_length: npt.NDArray[np.float64],
    strict: bool,
) -> tuple[
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    npt.NDArray[np.bool_],
]: ...
def catenary_profile(
    horizontal: float,
    vertical: float,
    unstretched_length: float,
    axial_stiffness: float,
    weight_per_length: float,
    n: int,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def catenary_length(
    dx: float,
    dz: float,
    axial_stiffness: float,
    weight_per_length: float,
    horizontal_force: float | None = None,
    tension: float | None = None,
) -> tuple[float, float, float]: ...
def evaluate_job_poses(job: Job, poses: npt.NDArray[np.float64], threads: int = 0) -> npt.NDArray[np.int8]: ...
def explain_job_pose(job: Job, pose: Sequence[float]) -> list[tuple[str, int, str | None]]: ...
def interval_op(op: str, args: list[tuple[float, float]]) -> tuple[float, float] | None: ...
