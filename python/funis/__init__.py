"""funis — guaranteed analysis and design of cable-driven parallel robots.

The package's interface: read robots and jobs, run analyses and pavings, plot
them. Every answer is proven in interval arithmetic with outward rounding.
"""

from . import cable, distributed
from ._core import __version__
from .analysis import Analysis, Boxes, Job, analyze, evaluate_poses, explain_poses, load_boxes, pave
from .errors import (
    CheckpointError,
    ConvergenceError,
    DistributedError,
    FunisError,
    InputFileError,
    InvalidArgumentError,
    ResultFileError,
)
from .robot import (
    BoxInverseModel,
    CatenaryEquilibrium,
    InverseKinematics,
    Robot,
    TensionDistribution,
    WeakConfiguration,
)
from .synthesis import SynthesisJob, SynthesisResult, blame, synthesize
from .trajectory import TrajectoryJob, TrajectoryResult, check_trajectory

__all__ = [
    "Analysis",
    "BoxInverseModel",
    "Boxes",
    "CatenaryEquilibrium",
    "CheckpointError",
    "ConvergenceError",
    "DistributedError",
    "FunisError",
    "InputFileError",
    "InvalidArgumentError",
    "InverseKinematics",
    "Job",
    "ResultFileError",
    "Robot",
    "SynthesisJob",
    "SynthesisResult",
    "TensionDistribution",
    "TrajectoryJob",
    "TrajectoryResult",
    "WeakConfiguration",
    "__version__",
    "analyze",
    "blame",
    "cable",
    "check_trajectory",
    "distributed",
    "evaluate_poses",
    "explain_poses",
    "load_boxes",
    "pave",
    "synthesize",
]
