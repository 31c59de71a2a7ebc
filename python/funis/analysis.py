"""Analyses and pavings: running them, their results, saving and loading them."""

from __future__ import annotations

import hashlib
import json
import math
import zipfile
import zlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np

from . import _core
from ._files import json_text, output_lock, write_json_atomically, write_npz_atomically
from ._names import Bisection, Traversal
from .boxes import PARTS_DIR, Boxes, StoredBoxes
from .errors import InvalidArgumentError, ResultFileError
from .robot import Robot

#: Status codes of boxes in :attr:`Boxes.status`.
OUTSIDE, INSIDE, UNDETERMINED, PENDING = _core.OUTSIDE, _core.INSIDE, _core.UNDETERMINED, _core.PENDING
STATUS_NAMES = {OUTSIDE: "outside", INSIDE: "inside", UNDETERMINED: "undetermined", PENDING: "pending"}
POSE_NAMES = ("x", "y", "z", "roll", "pitch", "yaw")

#: ``progress(evaluated, fraction_done, inside, outside, undetermined) -> bool``; False stops the run.
ProgressCallback = Callable[[int, float, int, int, int], bool]


class Job:
    """An analysis job: a robot, a required workspace, constraints, settings and outputs.

    Examples
    --------
    >>> import funis
    >>> job = funis.Job.from_file("examples/thesis6/analysis_small.toml")
    >>> job.name, job.robot.n_cables
    ('thesis6-small', 6)
    """

    def __init__(self, native: _core.Job) -> None:
        self._native = native

    @classmethod
    def from_file(cls, path: str | PathLike[str]) -> Job:
        """Read and validate a job file and its robot file (see ``docs/FORMAT.md``)."""
        return cls(_core.read_job(path))

    @property
    def name(self) -> str:
        """The job's name."""
        return self._native.name

    @property
    def robot(self) -> Robot:
        """The robot."""
        return Robot(self._native.robot)

    @property
    def output_dir(self) -> Path:
        """Folder of the results and the checkpoint."""
        return Path(self._native.output_dir)

    @property
    def checkpoint(self) -> Path | None:
        """The checkpoint file written during the run."""
        c = self._native.checkpoint
        return None if c is None else Path(c)

    def to_dict(self) -> dict[str, Any]:
        """The resolved job (robot, workspace, constraints, settings)."""
        return self._native.to_dict()

    def inputs(self) -> dict[str, Any]:
        """What decides the job's boxes, as :func:`describe_inputs` records it in result files."""
        d = self.to_dict()
        return describe_inputs(d["task"]["robot"], d["task"]["region"], d["task"]["constraints"], d["settings"])

    def evaluate_poses(self, poses: Sequence[Sequence[float]] | np.ndarray, *, threads: int = 0) -> np.ndarray:
        """Point-wise verdicts of the job's constraints (meshes included) at float poses, each a
        degenerate box: ``(n,)`` int8, 1 inside (proven), 0 outside (proven), 2 undetermined.

        Examples
        --------
        >>> import funis
        >>> job = funis.Job.from_file("examples/obstacle/pillar.toml")
        >>> job.evaluate_poses([[0, 0, 1.5, 0, 0, 0], [2.0, 0, 1.5, 0, 0, 0]]).tolist()
        [1, 0]
        """
        return _core.evaluate_job_poses(self._native, _poses_array(poses), threads)

    def explain_pose(self, pose: Sequence[float]) -> tuple[str, list[dict[str, Any]]]:
        """The verdict of the job's constraints together at one float pose (m, rad; a degenerate
        box with every tolerance), ``"inside"``, ``"outside"`` or ``"undetermined"``, and each
        constraint's with the part that fails or is undecided: ``[{"constraint": name, "verdict":
        ..., "culprit": text or None}]`` (e.g. ``"cables 6 and 8 meet"``)."""
        p = [float(x) for x in pose]
        if len(p) != 6:
            raise InvalidArgumentError(f"a pose has 6 components (x, y, z, roll, pitch, yaw), got {len(p)}")
        return self.explain_poses([p])[0]

    def explain_poses(self, poses: Sequence[Sequence[float]] | np.ndarray, *,
                      threads: int = 0) -> list[tuple[str, list[dict[str, Any]]]]:
        """:meth:`explain_pose` at each pose of an ``(n, 6)`` array (m, rad), in parallel."""
        return _explained(_core.explain_job_poses(self._native, _poses_array(poses), threads))

    def with_settings(
        self,
        *,
        eps_position: float | None = None,
        eps_orientation: float | None = None,
        max_boxes: int | None = None,
        max_time_s: float | None = None,
        traversal: Traversal | None = None,
        counterexamples: int | None = None,
        margins: bool | None = None,
        output_dir: str | PathLike[str] | None = None,
        boxes_in_memory: int | None = None,
    ) -> Job:
        """A copy with other settings (ε in m and rad, budgets, ``"certify"``/``"exhaustive"``, the
        candidates of the counterexample search, whether to bound the margins of the inside boxes,
        output folder, decided boxes held in memory before they go to Parquet parts:
        :mod:`funis.boxes`)."""
        return Job(
            self._native.with_settings(
                eps_position, eps_orientation, max_boxes, max_time_s, traversal, counterexamples,
                margins, None if output_dir is None else str(output_dir), boxes_in_memory,
            )
        )


def _margin_key(names: list[str], k: int) -> str:
    """Constraint ``k``'s name, with its index where another constraint has the same name."""
    return names[k] if names.count(names[k]) == 1 else f"{names[k]}_{k}"


@dataclass
class Analysis:
    """The result of an analysis or a paving.

    Attributes
    ----------
    verdict : str
        ``"valid"`` (every robot within the tolerances satisfies every constraint at every pose),
        ``"invalid"`` (a box where every robot fails: the witness), ``"not_certifiable"`` (some
        robot within the tolerances is proven to fail at some pose: the counterexample; the
        tolerances or the task must change) or ``"undetermined"``.
    witness : dict or None
        For an invalid verdict: ``{"region": [[lo, hi], ...], "constraint": name}``.
    counterexample : dict or None
        For a verdict not certifiable: ``{"robot": the robot (every uncertain parameter a point
        ``[v, v]``, as :meth:`Robot.to_dict`), "pose": [x, y, z, roll, pitch, yaw] (m, rad),
        "constraint": name, "culprit": text or None}``, proven in interval arithmetic at that point.
    status : str
        Why the run stopped: ``complete``, ``witness_found``, ``box_budget_exhausted``,
        ``timed_out`` or ``interrupted``.
    counts, volumes : dict
        Boxes and volumes that are inside, outside, undetermined, pending.
    time_s : float
        Wall time of the run (s), over every resumed part.
    constraints : list of str
        Constraint names; ``boxes.constraint`` indexes this list.
    boxes : Boxes or StoredBoxes
        Every box with its status. A paving that decided more boxes than its job's
        ``boxes_in_memory`` has them in Parquet parts (:class:`funis.boxes.StoredBoxes`, read a part
        at a time); its margins per box and diagnosis are then not computed.
    parts : list of dict
        Those parts (``name``, ``inside``, ``outside``, ``undetermined``, ``sha256``), if any.
    writing_s : float
        Seconds of this run spent writing its checkpoints and parts (part of ``time_s``).
    design : list of dict
        The design checks not proven apart (thesis 4.2.5): ``{"kind": "obstacle/workspace" |
        "obstacle/exit_point" | "workspace/exit_point", "cable": i or None (0-based), "constraint":
        k or None (the obstacle's constraint, 0-based), "contact": "meets" | "undetermined"}``. One
        that meets makes the verdict invalid; an undetermined one keeps it from being valid.
    margins : list of dict
        Per constraint that reports margins (the statics ones: the smallest distance of the
        tensions to their limits, N; ``cable_length``: of the chord lengths to theirs, m) and has
        inside boxes: ``{"constraint": name, "unit": "N" | "m", "min": bound, "median": bound}``:
        lower bounds proven over every inside box (``min``) and over at least half of their volume
        (``median``): how robust the verdict is.
    inside_margins : dict of str to ndarray
        The same per inside box (the first ``counts["inside"]`` rows of ``boxes``), by constraint
        name (with ``_<index>`` where two constraints have the same name).
    margin_units : dict of str to str
        The unit of each, by the same keys.
    diagnosis : dict or None
        With undetermined boxes, what left them undecided and what would likely decide them:
        ``undecided_volume`` (per constraint, ``[name, volume]``: the undetermined boxes it is not
        proven on), the ``constraint`` with the most, its boxes' median ``box_widths`` (m, rad), and
        at ``sampled`` box centres how many are ``proven_at_centre`` (a smaller ε would decide),
        ``proven_with_narrower_tolerances`` (with the median ``tolerance_factor`` that proves them)
        or ``nominal_not_proven`` (a borderline constraint), and the ``advice`` in words. Advice,
        not a proof.
    """

    verdict: str
    witness: dict[str, Any] | None
    status: str
    counts: dict[str, int]
    volumes: dict[str, float]
    time_s: float
    constraints: list[str]
    boxes: Boxes | StoredBoxes
    design: list[dict[str, Any]] = field(default_factory=list)
    counterexample: dict[str, Any] | None = None
    margins: list[dict[str, Any]] = field(default_factory=list)
    inside_margins: dict[str, np.ndarray] = field(default_factory=dict)
    margin_units: dict[str, str] = field(default_factory=dict)
    diagnosis: dict[str, Any] | None = None
    parts: list[dict[str, Any]] = field(default_factory=list)
    writing_s: float = 0.0
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def _from_native(cls, native: _core.Analysis, output_dir: Path | None = None) -> Analysis:
        s = native.summary()
        lo, hi, status, constraint = native.boxes()
        in_memory = Boxes(lo, hi, status, constraint)
        boxes: Boxes | StoredBoxes = in_memory
        if s["parts"]:
            boxes = StoredBoxes(Path(output_dir or ".") / PARTS_DIR, s["parts"], lo.shape[1], rest=in_memory)
        return cls(
            verdict=s["verdict"], witness=s["witness"], status=s["status"], counts=s["counts"],
            volumes=s["volumes"], time_s=s["time_s"], constraints=s["constraints"], parts=s["parts"],
            writing_s=s["writing_s"],
            boxes=boxes, design=s["design"], counterexample=s["counterexample"],
            margins=s["margins"], diagnosis=s["diagnosis"],
            inside_margins={_margin_key(s["constraints"], k): values for k, _, values in native.margins()},
            margin_units={_margin_key(s["constraints"], k): unit for k, unit, _ in native.margins()},
        )

    @property
    def undetermined_fraction(self) -> float:
        """Volume of the boxes decided undetermined (at ε) over the total volume; the boxes a stopped
        run has not processed are :attr:`pending_fraction`."""
        return self._fraction("undetermined")

    @property
    def pending_fraction(self) -> float:
        """Volume of the boxes not processed yet (a run stopped by a budget) over the total volume."""
        return self._fraction("pending")

    def _fraction(self, status: str) -> float:
        total = self.volumes["total"]
        if total <= 0:   # a workspace of no volume: the verdict says all
            return 0.0 if self.verdict == "valid" or status == "pending" else 1.0
        return self.volumes[status] / total

    def summary(self) -> dict[str, Any]:
        """The JSON-ready summary (without the boxes)."""
        return {
            "verdict": self.verdict,
            "witness": self.witness,
            "status": self.status,
            "counts": self.counts,
            "volumes": self.volumes,
            "undetermined_fraction": self.undetermined_fraction,
            "pending_fraction": self.pending_fraction,
            "time_s": self.time_s,
            "writing_s": self.writing_s,
            "constraints": self.constraints,
            "design": self.design,
            "counterexample": self.counterexample,
            "margins": self.margins,
            "diagnosis": self.diagnosis,
            **({"parts": self.parts} if self.parts else {}),
            **self.extra,
        }

    def save(self, result_file: str | PathLike[str], boxes_file: str | PathLike[str],
             robot: Robot | None = None, inputs: dict[str, Any] | None = None) -> None:
        """Write the summary (JSON) and every box (NPZ), each atomically.

        The NPZ holds ``lo``, ``hi``, ``status``, ``constraint``, ``constraint_names``, a
        ``margin_<constraint>`` array per constraint with margins (one value per box, NaN where the
        box is not inside; ``margin_units`` holds ``"<constraint>:<unit>"``), with a robot its
        nominal ``exit_points`` (for plots), and with ``inputs`` (:func:`describe_inputs`) their JSON
        text as ``inputs``; the JSON names it as ``boxes_file`` and holds ``inputs`` and their
        ``fingerprint``. A paving whose boxes are in Parquet parts (:attr:`parts`) has no NPZ: the
        JSON names their folder as ``boxes_dir`` (beside it) and holds the ``exit_points``.
        """
        described = {} if inputs is None else {"fingerprint": inputs["fingerprint"], "inputs": inputs}
        if isinstance(self.boxes, StoredBoxes):
            Path(boxes_file).unlink(missing_ok=True)   # an earlier, smaller run's
            exit_points = {} if robot is None else {"exit_points": robot.nominal_points()[0].tolist()}
            write_json_atomically(Path(result_file), {**self.summary(), "boxes_dir": str(self.boxes.folder),
                                                      "dim": self.boxes.dim, **exit_points, **described})
            return
        arrays: dict[str, np.ndarray] = {
            "lo": self.boxes.lo, "hi": self.boxes.hi, "status": self.boxes.status,
            "constraint": self.boxes.constraint, "constraint_names": np.array(self.constraints),
        }
        for name, values in self.inside_margins.items():
            column = np.full(len(self.boxes.status), np.nan)
            column[: len(values)] = values
            arrays[f"margin_{name}"] = column
        arrays["margin_units"] = np.array([f"{name}:{unit}" for name, unit in self.margin_units.items()])
        if robot is not None:
            arrays["exit_points"] = robot.nominal_points()[0]
        if inputs is not None:
            arrays["inputs"] = np.array(json_text(inputs))
        write_npz_atomically(Path(boxes_file), **arrays)
        write_json_atomically(Path(result_file), {**self.summary(), "boxes_file": str(boxes_file), **described})


UNITS = {"position": "m", "orientation": "rad", "volume": "m^k·rad^j over the workspace's k position and j "
         "orientation dimensions of non-zero width", "force": "N", "moment": "N·m", "mass": "kg",
         "margins": "per constraint, in margin_units"}


def describe_inputs(robot: dict[str, Any], workspace: Any, constraints: list[Any], settings: dict[str, Any],
                    **more: Any) -> dict[str, Any]:
    """The inputs that decide a paving's boxes — the resolved robot (every parameter ``[lo, hi]``),
    the workspace (six ``[lo, hi]``, m and rad), every constraint with its parameters (meshes by
    SHA-256), ε and the settings that shape the boxes, and ``more`` (a synthesis's design variables) —
    with the units and a SHA-256 ``fingerprint`` of all of them (two results with the same
    fingerprint answer the same question)."""
    described = {"robot": robot, "workspace": workspace, "constraints": constraints, "settings": settings,
                 **more, "units": UNITS}
    canonical = json.dumps(json.loads(json_text(described)), sort_keys=True, separators=(",", ":"))
    return {**described, "fingerprint": hashlib.sha256(canonical.encode()).hexdigest()}


def load_boxes(path: str | PathLike[str]) -> dict[str, Any]:
    """Read the boxes of a result written by :meth:`Analysis.save`: a ``boxes.npz``, a
    ``result.json`` or the folder holding them. The arrays of the NPZ; for a paving in Parquet
    parts, ``{"stored": StoredBoxes, "exit_points": ...}`` (nothing loaded yet)."""
    path = Path(path)
    if path.is_dir():
        path = path / ("result.json" if not (path / "boxes.npz").is_file() else "boxes.npz")
    if path.suffix == ".json":
        try:
            result = json.loads(path.read_text())
            if "boxes_dir" in result:
                stored = StoredBoxes(path.parent / Path(result["boxes_dir"]).name, result["parts"], result["dim"])
                points = {"exit_points": np.array(result["exit_points"])} if "exit_points" in result else {}
                return {"stored": stored, **points}
            path = Path(result["boxes_file"])
        except (OSError, KeyError, ValueError, TypeError) as e:
            raise ResultFileError(f"{path}: not a funis result.json ({e})") from None
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {k: data[k] for k in data.files}
    except (OSError, ValueError, EOFError, KeyError, zipfile.BadZipFile, zlib.error) as e:
        raise ResultFileError(f"{path}: cannot read the boxes file, damaged or not a .npz ({e})") from None
    missing = {"lo", "hi", "status"} - arrays.keys()
    if missing:
        raise ResultFileError(f"{path}: not a funis boxes file (missing {', '.join(sorted(missing))})")
    return arrays


def analyze(
    job: Job | str | PathLike[str],
    *,
    threads: int = 0,
    progress: ProgressCallback | None = None,
    resume: bool = False,
    refine: bool = False,
    client: Any = None,
) -> Analysis:
    """Run the analysis of a job: is its workspace valid for every robot within the tolerances?

    Parameters
    ----------
    job : Job or path
        The job, or the path of a job file.
    threads : int
        Worker threads (0: one per core). Results do not depend on it.
    progress : callable, optional
        Called after every batch of boxes; see :data:`ProgressCallback`.
    resume : bool
        Continue from the job's checkpoint (after an interruption or a budget).
    refine : bool
        With ``resume``: bisect the checkpoint's undetermined boxes further, at the job's ε
        (set a smaller one with :meth:`Job.with_settings`); decided boxes are kept as they are.
    client : dask.distributed.Client, optional
        Evaluate the boxes on this Dask cluster's workers (see :mod:`funis.distributed`): the
        same result as a local run, whatever the number of workers.

    Returns
    -------
    Analysis

    Examples
    --------
    >>> import funis
    >>> result = funis.analyze("examples/thesis6/analysis_small.toml")
    >>> result.verdict
    'valid'
    """
    if not isinstance(job, Job):
        job = Job.from_file(job)
    checkpoint = job.checkpoint if (resume or refine) else None
    with output_lock(job.output_dir):
        if checkpoint is not None and not checkpoint.is_file():
            raise InvalidArgumentError(
                f"no checkpoint to resume: {checkpoint} does not exist (run without --resume first)")
        native = _core.run_analysis(job._native, None if checkpoint is None else str(checkpoint), refine, threads,
                                    progress, _evaluator(client))
    return Analysis._from_native(native, job.output_dir)


class TomlText(str):
    """A parameter value already in TOML syntax (the command line's ``key=value`` text), passed to
    the core as written so that its decimals are enclosed as in job files."""


def _toml_value(v: Any) -> str:
    """A Python parameter value in TOML syntax (floats by their shortest repr, which the core
    encloses as the decimal it reads, like a job file's)."""
    if isinstance(v, TomlText):
        return str(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float, np.integer, np.floating)):
        x = float(v) if isinstance(v, (float, np.floating)) else int(v)
        if isinstance(x, float) and not math.isfinite(x):
            return "nan" if x != x else ("inf" if x > 0 else "-inf")
        return repr(x)
    if isinstance(v, (str, PathLike)):
        return json.dumps(str(v), ensure_ascii=False)
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise InvalidArgumentError(f"a constraint parameter is a number, a string or a list of them, got {v!r}")


def _constraint_list(constraints: str | Sequence[Any]) -> list[tuple[str, list[tuple[str, str]]]]:
    """Constraints as ``(kind, [(key, value in TOML syntax)])`` for the core's registry."""
    if isinstance(constraints, str) or (
        isinstance(constraints, tuple) and len(constraints) == 2 and isinstance(constraints[1], dict)
    ):
        constraints = [constraints]
    out: list[tuple[str, list[tuple[str, str]]]] = []
    for c in constraints:
        if isinstance(c, str):
            out.append((c, []))
        else:
            name, params = c
            out.append((name, [(str(k), _toml_value(v)) for k, v in dict(params).items()]))
    return out


def pave(
    robot: Robot | str | PathLike[str],
    constraints: str | Sequence[str | tuple[str, dict[str, Any]]],
    region: Sequence[Sequence[float]],
    eps: Sequence[float],
    *,
    bisection: Bisection = "largest-first",
    traversal: Traversal = "exhaustive",
    max_boxes: int | None = None,
    max_time_s: float | None = None,
    threads: int = 0,
    progress: ProgressCallback | None = None,
    client: Any = None,
) -> Analysis:
    """Pave a pose box for one or more constraints.

    Parameters
    ----------
    robot : Robot or path
    constraints : str or list
        ``"cable_length"``, ``("inclination", {"max_deg": 45})``, or a list of them.
    region : sequence of 6 (lo, hi)
        The pose box: x, y, z (m), roll, pitch, yaw (rad).
    eps : sequence of 6 floats, or of 2 (position m, orientation rad)
        Bisection thresholds.
    bisection : {"largest-first", "round-robin", "smear"}
    traversal : {"exhaustive", "certify"}
    client : dask.distributed.Client, optional
        Evaluate the boxes on this Dask cluster's workers, as for :func:`analyze`.

    Examples
    --------
    >>> import funis
    >>> p = funis.pave("examples/point_mass/robot.toml", "cable_length",
    ...                [(0, 4), (0, 3), (0, 2.5), (0, 0), (0, 0), (0, 0)], eps=[0.2, 0.1])
    >>> p.status, p.volumes["inside"] > 10
    ('complete', True)
    """
    if not isinstance(robot, Robot):
        robot = Robot.from_file(robot)
    region = [tuple(map(float, r)) for r in region]
    if len(region) != 6 or any(len(r) != 2 for r in region):
        raise InvalidArgumentError("region needs 6 (lo, hi) pairs: x, y, z (m), roll, pitch, yaw (rad)")
    eps = [float(e) for e in eps]
    if len(eps) == 2:   # position (m) and orientation (rad): the core checks them
        eps = [eps[0]] * 3 + [eps[1]] * 3
    native = _core.pave(
        robot._native, _constraint_list(constraints), [r[0] for r in region], [r[1] for r in region], eps,
        bisection=bisection, traversal=traversal, max_boxes=max_boxes, max_time_s=max_time_s,
        threads=threads, progress=progress, evaluate=_evaluator(client),
    )
    return Analysis._from_native(native)


def _evaluator(client: Any) -> Any:
    """The batch evaluator of a Dask client (None: evaluate here)."""
    if client is None:
        return None
    from .distributed import DaskEvaluator
    return DaskEvaluator(client)


def evaluate_poses(
    robot: Robot | str | PathLike[str],
    constraints: str | Sequence[str | tuple[str, dict[str, Any]]],
    poses: Sequence[Sequence[float]] | np.ndarray,
    *,
    threads: int = 0,
) -> np.ndarray:
    """Point-wise ("grid mode") verdicts, still guaranteed: each pose is a degenerate box.

    Parameters
    ----------
    robot : Robot or path
    constraints : str or list
        As for :func:`pave`.
    poses : array of shape (n, 6)
        x, y, z (m), roll, pitch, yaw (rad).

    Returns
    -------
    numpy.ndarray
        ``(n,)`` int8: 1 inside (proven, for every robot within the tolerances), 0 outside, 2 undetermined.

    Examples
    --------
    >>> import funis
    >>> funis.evaluate_poses("examples/ipanema2/robot.toml", "wcw", [[0, 0, 3, 0, 0, 0], [3.9, 0, 3, 0, 0, 0]]).tolist()
    [1, 0]
    """
    if not isinstance(robot, Robot):
        robot = Robot.from_file(robot)
    return _core.evaluate_poses(robot._native, _constraint_list(constraints), _poses_array(poses), threads)


def explain_poses(
    robot: Robot | str | PathLike[str],
    constraints: str | Sequence[str | tuple[str, dict[str, Any]]],
    poses: Sequence[Sequence[float]] | np.ndarray,
    *,
    threads: int = 0,
) -> list[tuple[str, list[dict[str, Any]]]]:
    """Point-wise verdicts as :func:`evaluate_poses`, each with every constraint's verdict and the part
    that fails or is undecided: ``[(verdict, [{"constraint", "verdict", "culprit"}, ...]), ...]``.

    Examples
    --------
    >>> import funis
    >>> verdict, details = funis.explain_poses("examples/ipanema2/robot.toml", "cable_length", [[9, 0, 3, 0, 0, 0]])[0]
    >>> verdict, details[0]["culprit"] is not None
    ('outside', True)
    """
    if not isinstance(robot, Robot):
        robot = Robot.from_file(robot)
    return _explained(_core.explain_poses(robot._native, _constraint_list(constraints), _poses_array(poses), threads))


def _explained(rows: list[tuple[int, list[tuple[str, int, str | None]]]]) -> list[tuple[str, list[dict[str, Any]]]]:
    return [(STATUS_NAMES[code], [{"constraint": name, "verdict": STATUS_NAMES[c], "culprit": culprit}
                                  for name, c, culprit in details]) for code, details in rows]


def _poses_array(poses: Sequence[Sequence[float]] | np.ndarray) -> np.ndarray:
    try:
        array = np.ascontiguousarray(np.asarray(poses, dtype=float))
    except (TypeError, ValueError) as e:
        raise InvalidArgumentError(f"poses must be an (n, 6) array of numbers (m, rad): {e}") from None
    if array.ndim != 2 or array.shape[1] != 6:
        raise InvalidArgumentError(f"poses must have shape (n, 6), got {array.shape}")
    return array
