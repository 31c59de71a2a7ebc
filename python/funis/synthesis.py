"""Design synthesis: the boxes of designs every robot of which does the task (thesis 5.7).

A synthesis job is an analysis job (robot, workspace, constraints, solver, output) with
``[[variable]]`` tables — each a range, a minimal width (the manufacturing tolerance a solution must
allow) and the robot parameters it sets — and an optional ``[synthesis]`` table (see
``docs/FORMAT.md``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from os import PathLike
from pathlib import Path
from typing import Any, Literal

import numpy as np

from . import _core
from ._files import json_text, output_lock, write_bytes_atomically, write_json_atomically, write_npz_atomically
from .analysis import INSIDE, OUTSIDE, PENDING, UNDETERMINED, Boxes, describe_inputs
from .robot import Robot

#: Status code of a design box at its minimal widths holding a design proven to fail.
NOT_CERTIFIABLE = _core.NOT_CERTIFIABLE
#: ``progress(analyses, fraction_decided, solution, rejected, undetermined) -> bool``: shares of the
#: design volume; False stops the run.
SynthesisProgressCallback = Callable[[int, float, float, float, float], bool]
DESIGN_STATUS_NAMES = {INSIDE: "solution", OUTSIDE: "rejected", NOT_CERTIFIABLE: "not certifiable",
                       UNDETERMINED: "undetermined", PENDING: "pending"}


class SynthesisJob:
    """A synthesis job read from a file.

    Examples
    --------
    >>> import funis
    >>> job = funis.SynthesisJob.from_file("examples/synthesis/planar.toml")
    >>> job.variables
    ['a', 'b']
    """

    def __init__(self, native: _core.SynthesisJob) -> None:
        self._native = native

    @classmethod
    def from_file(cls, path: str | PathLike[str]) -> SynthesisJob:
        """Read and validate a synthesis job file and the robot file it names."""
        return cls(_core.read_synthesis_job(Path(path)))

    @property
    def name(self) -> str:
        """The job's name."""
        return self._native.name

    @property
    def variables(self) -> list[str]:
        """The design variables' names, in order."""
        return list(self._native.variables)

    @property
    def output_dir(self) -> Path:
        """The output folder."""
        return Path(self._native.output_dir)

    @property
    def robot(self) -> Robot:
        """The robot file's robot, before the variables set its parameters."""
        return Robot(self._native.robot)

    def to_dict(self) -> dict[str, Any]:
        """The job: robot, workspace, constraints, variables (with the parameters they set), settings."""
        return dict(self._native.to_dict())

    def inputs(self) -> dict[str, Any]:
        """What decides the design boxes, as :func:`funis.analysis.describe_inputs` records it (with the
        design ``variables``) in result files."""
        d = self.to_dict()
        task = d["problem"]["task"]
        return describe_inputs(task["robot"], task["region"], task["constraints"], d["settings"],
                               variables=d["problem"]["variables"])

    def with_settings(self, *, steps: int | None = None, max_time_s: float | None = None,
                      inherit: bool | None = None, eps_position: float | None = None,
                      eps_orientation: float | None = None,
                      output_dir: str | PathLike[str] | None = None) -> SynthesisJob:
        """A copy with other settings: ε-steps, time budget (s), inheritance of pose boxes,
        the last step's pose ε (m, rad), output folder."""
        return SynthesisJob(self._native.with_settings(
            steps=steps, max_time_s=max_time_s, inherit=inherit, eps_position=eps_position,
            eps_orientation=eps_orientation, output_dir=None if output_dir is None else Path(output_dir)))

    def robot_for(self, lo: Sequence[float], hi: Sequence[float]) -> Robot:
        """The robot of the design box ``[lo, hi]`` (one bound per variable): every parameter a
        variable sets over its range there, with the robot file's tolerance about it."""
        return Robot(self._native.robot_for([float(x) for x in lo], [float(x) for x in hi]))


@dataclass(frozen=True)
class SynthesisResult:
    """The result of a synthesis: design boxes and their status, steps, volumes.

    ``boxes.lo``/``boxes.hi`` have one column per variable; ``boxes.status`` uses ``INSIDE``
    (solution), ``OUTSIDE`` (rejected), ``NOT_CERTIFIABLE``, ``UNDETERMINED`` and ``PENDING``;
    ``boxes.constraint`` is the rejecting constraint's index (−1 otherwise).
    """

    name: str
    variables: list[dict[str, Any]]
    constraints: list[str]
    boxes: Boxes
    state: dict[str, Any]
    volumes: dict[str, float]

    @property
    def status(self) -> str:
        """Why the run stopped: ``complete``, ``timed_out`` or ``interrupted``."""
        return str(self.state["status"])

    @property
    def completeness(self) -> float:
        """Solution volume over solution and undetermined volume (thesis 5.7.2)."""
        return self.volumes["completeness"]

    def robust_solution(self) -> dict[str, Any] | None:
        """The widest solution box (largest product of widths over minimal widths): its centre
        as the nominal design, its half-widths as the tolerances to impose; None without solutions."""
        rows = np.flatnonzero(self.boxes.status == INSIDE)
        if not len(rows):
            return None
        widths = self.boxes.hi[rows] - self.boxes.lo[rows]
        minimal = np.array([v["min_width"] for v in self.variables])
        score = np.sum(np.log(np.maximum(widths, 1e-300) / minimal), axis=1)
        k = int(rows[int(np.argmax(score))])
        lo, hi = self.boxes.lo[k], self.boxes.hi[k]
        return {"index": k, "box": np.stack([lo, hi], axis=1).tolist(), "centre": (0.5 * (lo + hi)).tolist(),
                "half_widths": (0.5 * (hi - lo)).tolist()}

    def summary(self) -> dict[str, Any]:
        """Status, volumes, completeness, counts, steps, rejection by constraint, witnesses, time."""
        s, b = self.state, self.boxes
        counts = {DESIGN_STATUS_NAMES[c].replace(" ", "_"): int(np.sum(b.status == c)) for c in DESIGN_STATUS_NAMES}
        active = np.array([v["range"][1] > v["range"][0] for v in self.variables])
        vol = np.prod(np.where(active, b.hi - b.lo, 1.0), axis=1) if len(b) else np.zeros(0)
        by_check = {i for i, r in enumerate(s["rejected"]) if r["clash"]}
        clashed = np.zeros(len(b), dtype=bool)
        clashed[np.flatnonzero(b.status == OUTSIDE)[sorted(by_check)]] = True
        rejected_by = {name: float(np.sum(vol[(b.status == OUTSIDE) & (b.constraint == i) & ~clashed]))
                       for i, name in enumerate(self.constraints)}
        if by_check:
            rejected_by["design checks"] = float(np.sum(vol[clashed]))
        not_certifiable = [{"design": dict(zip([v["name"] for v in self.variables], n["design"], strict=True)),
                            "pose": n["counterexample"]["pose"],
                            "constraint": self.constraints[n["counterexample"]["constraint"]],
                            "culprit": n["counterexample"].get("culprit")} for n in s["not_certifiable"][:10]]
        return {
            "name": self.name, "status": self.status, "variables": self.variables,
            "constraints": self.constraints, "volumes": self.volumes, "completeness": self.completeness,
            "counts": counts, "steps": s["steps"], "time_s": s["elapsed_s"],
            "rejected_volume_by_constraint": rejected_by, "robust_solution": self.robust_solution(),
            "not_certifiable": not_certifiable, "nodes": self.nodes(),
        }

    def nodes(self) -> list[dict[str, Any]]:
        """For discrete variables: every combination of nodes, its ``status`` (``valid``, ``invalid``,
        ``undetermined``), its ``values`` by variable and, when valid, the ``solution`` design box
        holding its uncertainty box."""
        names = [v["name"] for v in self.variables if v["nodes"]]
        return [{"values": dict(zip(names, n["values"], strict=True)), "status": n["status"],
                 "solution": n["solution"]} for n in self.state.get("nodes", [])]

    def save(self, result_file: str | PathLike[str], boxes_file: str | PathLike[str],
             inputs: dict[str, Any] | None = None) -> None:
        """Write the summary (JSON) and every design box (NPZ: ``lo``, ``hi``, ``status``,
        ``constraint``, ``variable_names``, ``min_widths``, ``constraint_names``; for discrete
        variables ``node_variables``, ``node_values`` and ``node_status``: 1 valid, 0 invalid,
        2 undetermined; with ``inputs`` (:meth:`SynthesisJob.inputs`) their JSON text), atomically;
        the JSON holds ``inputs`` and their ``fingerprint`` too."""
        nodes = self.nodes()
        codes = {"valid": 1, "invalid": 0, "undetermined": 2}
        write_npz_atomically(Path(boxes_file), lo=self.boxes.lo, hi=self.boxes.hi, status=self.boxes.status,
                             constraint=self.boxes.constraint,
                             variable_names=np.array([v["name"] for v in self.variables]),
                             min_widths=np.array([v["min_width"] for v in self.variables]),
                             constraint_names=np.array(self.constraints),
                             node_variables=np.array([v["name"] for v in self.variables if v["nodes"]]),
                             node_values=np.array([list(n["values"].values()) for n in nodes], dtype=float),
                             node_status=np.array([codes[n["status"]] for n in nodes], dtype=np.int8),
                             **({} if inputs is None else {"inputs": np.array(json_text(inputs))}))
        described = {} if inputs is None else {"fingerprint": inputs["fingerprint"], "inputs": inputs}
        write_json_atomically(Path(result_file), {**self.summary(), "boxes_file": str(boxes_file), **described})


def synthesize(job: SynthesisJob | str | PathLike[str], *, threads: int = 0,
               progress: SynthesisProgressCallback | None = None, resume: bool = False,
               refine: bool = False, client: Any = None) -> SynthesisResult:
    """Run a synthesis job (from scratch, or with ``resume`` from its checkpoint, which must
    match the job; with ``refine``, a finished one whose undetermined design boxes are analysed
    again at the job's pose ε, which may be smaller). ``progress(analyses, fraction_decided,
    solution, rejected, undetermined)`` — the last three shares of the design volume — is called
    after every batch of design boxes; returning False stops the run (resumable). With ``client``
    (a ``dask.distributed.Client``), the design boxes are analysed on its workers, one task each
    (:mod:`funis.distributed`): the same result.

    Examples
    --------
    >>> import funis
    >>> r = funis.synthesize("examples/synthesis/planar.toml")
    >>> r.status, r.completeness > 0.9
    ('complete', True)
    """
    if not isinstance(job, SynthesisJob):
        job = SynthesisJob.from_file(job)
    with output_lock(job.output_dir):
        evaluate = None
        if client is not None:
            from .distributed import DaskEvaluator
            evaluate = DaskEvaluator(client)
        native = _core.run_synthesis(job._native, resume=resume or refine, refine=refine, threads=threads,
                                     progress=progress, evaluate=evaluate)
    lo, hi, status, constraint = native.boxes()
    spec = job.to_dict()
    variables = [{"name": v["name"], "range": [float(v["range"][0]), float(v["range"][1])],
                  "min_width": v["min_width"], "sets": [t["parameter"] for t in v["targets"]],
                  "nodes": v["nodes"], "node_tolerance": v["node_tolerance"]}
                 for v in spec["problem"]["variables"]]
    solution, rejected, undetermined, total, completeness = native.volumes()
    return SynthesisResult(
        name=job.name, variables=variables,
        constraints=[c["kind"] for c in spec["problem"]["task"]["constraints"]],
        boxes=Boxes(lo, hi, status, constraint), state=dict(native.to_dict()),
        volumes={"solution": solution, "rejected": rejected, "undetermined": undetermined, "total": total,
                 "completeness": completeness})


def blame(job: SynthesisJob | str | PathLike[str], *, mode: Literal["incremental", "concurrent"] = "incremental",
          threads: int = 0, progress: SynthesisProgressCallback | None = None) -> list[dict[str, Any]]:
    """The blame of thesis 5.7.2, per constraint in the job's order. ``incremental``: constraint i is
    searched in the solutions of the earlier ones; ``solution_volume`` is that of it and the earlier
    ones, ``removed_volume`` the earlier constraints' solution volume (the design space's for the
    first) minus its own; of two constraints that exclude each other, the later is blamed.
    ``concurrent``: each constraint alone in the whole design space (slower); ``removed_volume`` is
    the design space's minus its own solution volume."""
    if not isinstance(job, SynthesisJob):
        job = SynthesisJob.from_file(job)
    return list(_core.run_blame(job._native, mode=mode, threads=threads, progress=progress))


def _interval(x: Sequence[Any]) -> str:
    lo, hi = (float(v) for v in x)
    return repr(lo) if lo == hi else f"[{lo!r}, {hi!r}]"


def robot_file_text(robot: Robot, comment: str = "") -> str:
    """A robot file (TOML) for ``robot``, every parameter as its interval ``[lo, hi]`` (the reader
    encloses each decimal again, so the robot read back contains this one)."""
    d = robot.to_dict()
    lines = [f"# {line}" for line in comment.splitlines()]
    lines += [f"name = {d['name']!r}".replace("'", '"'), f"cable_model = \"{d['cable_model']}\"",
              "gravity = [" + ", ".join(_interval(g) for g in d["gravity"]) + "]", "", "[platform]",
              f"mass = {_interval(d['platform']['mass'])}",
              "centre_of_mass = [" + ", ".join(_interval(g) for g in d["platform"]["centre_of_mass"]) + "]"]
    for c in d["cables"]:
        lines += ["", "[[cable]]"]
        for key in ("exit_point", "platform_point"):
            lines.append(f"{key} = [" + ", ".join(_interval(x) for x in c[key]) + "]")
        for key in ("length_min", "length_max", "linear_mass", "axial_stiffness", "diameter", "breaking_load",
                    "tension_min", "tension_max"):
            if c.get(key) is not None:
                lines.append(f"{key} = {_interval(c[key])}")
    return "\n".join(lines) + "\n"


def write_solution_robot(job: SynthesisJob, result: SynthesisResult, path: str | PathLike[str]) -> Path | None:
    """Write the robot file of the most robust solution (see :meth:`SynthesisResult.robust_solution`)
    so that ``funis analyze`` can re-verify it independently; None without solutions."""
    best = result.robust_solution()
    if best is None:
        return None
    lo, hi = zip(*best["box"], strict=True)
    robot = job.robot_for(lo, hi)
    names = [v["name"] for v in result.variables]
    design = ", ".join(f"{n} ∈ [{a:.6g}, {b:.6g}]" for n, (a, b) in zip(names, best["box"], strict=True))
    text = robot_file_text(robot, f"The most robust solution of synthesis {job.name}: {design}.\n"
                                  "Every parameter is the interval the design box and the tolerances give it.")
    write_bytes_atomically(Path(path), text.encode())
    return Path(path)
