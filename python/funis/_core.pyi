"""Type stub of the native module funis._core (its names and parameters are checked against the
built module by tests/unit/test_stub.py). Conversions only: the logic is the core's."""

from collections.abc import Callable, Sequence
from os import PathLike
from typing import Any, Literal, final

import numpy as np
import numpy.typing as npt

from funis._names import Bisection, CableModel, Evaluator, TensionMethod, Traversal

__version__: str
INSIDE: int
OUTSIDE: int
UNDETERMINED: int
PENDING: int
NOT_CERTIFIABLE: int

ProgressCallback = Callable[[int, float, int, int, int], bool]
# A synthesis's: analyses, share decided, shares in solutions, rejected, undetermined.
SharesCallback = Callable[[int, float, float, float, float], bool]
Floats = npt.NDArray[np.float64]

# A constraint for the registry: its kind and (parameter, value in TOML syntax) pairs.
ConstraintPairs = list[tuple[str, list[tuple[str, str]]]]

@final
class Robot:
    """A robot with its tolerances."""
    @property
    def name(self) -> str: ...
    @property
    def n_cables(self) -> int: ...
    @property
    def cable_model(self) -> CableModel: ...
    def with_cable_model(self, name: CableModel) -> Robot: ...
    def to_dict(self) -> dict[str, Any]: ...
    def nominal_points(self) -> tuple[Floats, Floats]: ...
    def inverse_kinematics(self, pose: Sequence[float]) -> dict[str, Floats]: ...
    def catenary_inverse(self, pose: Sequence[float], applied: Sequence[float]) -> Equilibrium: ...
    def catenary_forward(
        self, lengths: Sequence[float], start: Sequence[float], applied: Sequence[float]
    ) -> Equilibrium: ...
    def catenary_box_model(
        self,
        lo: Sequence[float],
        hi: Sequence[float],
        applied_lo: Sequence[float],
        applied_hi: Sequence[float],
        halvings: int,
    ) -> dict[str, Any]: ...
    def tension_distribution(
        self, pose: Sequence[float], applied: Sequence[float], method: TensionMethod
    ) -> dict[str, Any]: ...

@final
class Equilibrium:
    """An exact equilibrium of the platform with catenary cables."""
    @property
    def pose(self) -> list[float]: ...
    @property
    def residual(self) -> float: ...
    @property
    def iterations(self) -> int: ...
    @property
    def stability(self) -> Literal["stable", "unstable", "marginal"]: ...
    @property
    def smallest_scaled_stiffness(self) -> float: ...
    @property
    def moved_from_start(self) -> list[float] | None: ...
    @property
    def status(self) -> list[Literal["taut", "slack"]]: ...
    @property
    def unstretched_lengths(self) -> Floats: ...
    @property
    def tension_a(self) -> Floats: ...
    @property
    def tension_b(self) -> Floats: ...
    @property
    def max_sag(self) -> Floats: ...
    @property
    def max_distance_to_chord(self) -> Floats: ...
    @property
    def force_on_platform(self) -> Floats: ...
    @property
    def force_on_frame(self) -> Floats: ...
    def profiles(self, n: int) -> Floats: ...

@final
class Job:
    """An analysis job: a task, its files, settings and outputs."""
    @property
    def name(self) -> str: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def output_dir(self) -> str: ...
    @property
    def checkpoint(self) -> str | None: ...
    def to_dict(self) -> dict[str, Any]: ...
    def with_settings(
        self,
        eps_position: float | None = None,
        eps_orientation: float | None = None,
        max_boxes: int | None = None,
        max_time_s: float | None = None,
        traversal: Traversal | None = None,
        counterexamples: int | None = None,
        margins: bool | None = None,
        output_dir: str | None = None,
        boxes_in_memory: int | None = None,
    ) -> Job: ...

@final
class Analysis:
    """The result of an analysis or a paving."""
    def summary(self) -> dict[str, Any]: ...
    def boxes(self) -> tuple[Floats, Floats, npt.NDArray[np.int8], npt.NDArray[np.int16]]: ...
    def margins(self) -> list[tuple[int, str, Floats]]: ...

@final
class Worker:
    """A worker's side of a distributed run: a job built once from its payload."""
    def __init__(self, payload: bytes) -> None: ...
    def evaluate(self, chunk: bytes, expand: int = 1, threads: int = 1) -> bytes: ...

@final
class DesignWorker:
    """A worker's side of a distributed synthesis: its task built once from its payload."""
    def __init__(self, payload: bytes) -> None: ...
    def evaluate(self, request: bytes, threads: int = 1) -> bytes: ...

@final
class SynthesisJob:
    """A synthesis job: an analysis job's task, design variables, the search's settings."""
    @property
    def name(self) -> str: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def output_dir(self) -> str: ...
    @property
    def checkpoint(self) -> str: ...
    @property
    def variables(self) -> list[str]: ...
    def to_dict(self) -> dict[str, Any]: ...
    def with_settings(
        self,
        steps: int | None = None,
        max_time_s: float | None = None,
        inherit: bool | None = None,
        eps_position: float | None = None,
        eps_orientation: float | None = None,
        output_dir: str | PathLike[str] | None = None,
    ) -> SynthesisJob: ...
    def robot_for(self, lo: Sequence[float], hi: Sequence[float]) -> Robot: ...

@final
class Synthesis:
    """The state and result of a synthesis."""
    def to_dict(self) -> dict[str, Any]: ...
    def volumes(self) -> tuple[float, float, float, float, float]: ...
    def boxes(self) -> tuple[Floats, Floats, npt.NDArray[np.int8], npt.NDArray[np.int16]]: ...

def read_synthesis_job(path: str | PathLike[str]) -> SynthesisJob: ...
def run_synthesis(
    job: SynthesisJob,
    resume: bool = False,
    refine: bool = False,
    threads: int = 0,
    progress: SharesCallback | None = None,
    evaluate: Evaluator | None = None,
) -> Synthesis: ...
def run_blame(
    job: SynthesisJob,
    mode: Literal["incremental", "concurrent"] = "incremental",
    threads: int = 0,
    progress: SharesCallback | None = None,
) -> list[dict[str, Any]]: ...
@final
class TrajectoryJob:
    """A trajectory job: a robot, a path with its tracking error, constraints, settings."""
    @property
    def name(self) -> str: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def output_dir(self) -> str: ...
    @property
    def span(self) -> tuple[float, float]: ...
    def to_dict(self) -> dict[str, Any]: ...
    def with_settings(
        self,
        eps_time: float | None = None,
        max_time_s: float | None = None,
        counterexamples: int | None = None,
        output_dir: str | PathLike[str] | None = None,
    ) -> TrajectoryJob: ...
    def path_at(self, times: Sequence[float]) -> Floats: ...
    def poses(self, t_lo: float, t_hi: float) -> tuple[list[float], list[float]]: ...

@final
class TrajectoryCheck:
    """The result of a trajectory check."""
    def summary(self) -> dict[str, Any]: ...
    def boxes(self) -> tuple[Floats, Floats, npt.NDArray[np.int8], npt.NDArray[np.int16]]: ...

def read_trajectory_job_file(path: str | PathLike[str]) -> TrajectoryJob: ...
def run_trajectory(
    job: TrajectoryJob,
    threads: int = 0,
    progress: ProgressCallback | None = None,
) -> TrajectoryCheck: ...
def path_poses(path: str, times: Sequence[float]) -> Floats: ...
def evaluate_trajectory_poses(job: TrajectoryJob, poses: Floats, threads: int = 0) -> npt.NDArray[np.int8]: ...
def read_robot(path: str | PathLike[str]) -> Robot: ...
def mesh_surface(source: str) -> tuple[Floats, npt.NDArray[np.uint32]]: ...
def robot_from_json(text: str) -> Robot: ...
def read_job(path: str | PathLike[str]) -> Job: ...
def run_analysis(
    job: Job,
    resume: str | None = None,
    refine: bool = False,
    threads: int = 0,
    progress: ProgressCallback | None = None,
    evaluate: Evaluator | None = None,
) -> Analysis: ...
def pave(
    robot: Robot,
    constraints: ConstraintPairs,
    lo: Sequence[float],
    hi: Sequence[float],
    eps: Sequence[float],
    bisection: Bisection = "largest-first",
    traversal: Traversal = "exhaustive",
    max_boxes: int | None = None,
    max_time_s: float | None = None,
    checkpoint: str | None = None,
    threads: int = 0,
    progress: ProgressCallback | None = None,
    evaluate: Evaluator | None = None,
) -> Analysis: ...
def evaluate_poses(
    robot: Robot, constraints: ConstraintPairs, poses: Floats, threads: int = 0
) -> npt.NDArray[np.int8]: ...
def evaluate_job_poses(job: Job, poses: Floats, threads: int = 0) -> npt.NDArray[np.int8]: ...
def explain_job_poses(job: Job, poses: Floats, threads: int = 0) -> list[tuple[int, list[tuple[str, int, str | None]]]]: ...
def explain_poses(
    robot: Robot, constraints: ConstraintPairs, poses: Floats, threads: int = 0
) -> list[tuple[int, list[tuple[str, int, str | None]]]]: ...
def catenary_end_forces(
    dx: Floats,
    dz: Floats,
    unstretched_length: Floats,
    axial_stiffness: Floats,
    weight_per_length: Floats,
    strict: bool,
) -> tuple[Floats, Floats, Floats, Floats, Floats, npt.NDArray[np.bool_]]: ...
def catenary_profile(
    horizontal: float,
    vertical: float,
    unstretched_length: float,
    axial_stiffness: float,
    weight_per_length: float,
    n: int,
) -> tuple[Floats, Floats]: ...
def catenary_length(
    dx: float,
    dz: float,
    axial_stiffness: float,
    weight_per_length: float,
    horizontal_force: float | None = None,
    tension: float | None = None,
) -> tuple[float, float, float]: ...
def interval_op(op: str, args: list[tuple[float, float]]) -> tuple[float, float] | None: ...
