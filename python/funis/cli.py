"""The ``funis`` command line.

Units are SI everywhere: lengths in m, angles in rad (or degrees where an option
says so, e.g. ``--deg``), masses in kg, forces in N. Poses are
``x,y,z,roll,pitch,yaw``: the platform frame's origin in the world frame and
roll–pitch–yaw about the fixed axes x, y, z; z points up.

Exit codes: 0 success (for ``analyze`` and ``pave``: the verdict is valid; ``synthesize``:
solutions found), 1 ``analyze`` or ``pave`` verdict invalid, not certifiable or undetermined
(``tensions``: infeasible; ``synthesize``: no solution), 2 bad usage or bad input, 70 an
internal error (a bug of funis, never an answer).
"""

from __future__ import annotations

import argparse
import math
import os
import shlex
import sys
from collections.abc import Sequence

from rich.console import Console
from rich.table import Table

from . import __version__
from ._arguments import add_cluster_options, constraint, eps, refine_eps
from ._arguments import count as _count
from ._arguments import floats as _floats
from ._arguments import seconds as _seconds
from ._arguments import threads as _threads
from ._files import json_text, output_file, output_lock
from .analysis import POSE_NAMES, Job, analyze, describe_inputs, pave
from .distributed import optional_cluster
from .errors import FunisError, InvalidArgumentError
from .import_cli import add_import
from .poses_cli import add_check_poses
from .progress import progress_bar
from .report_cli import add_report
from .report_text import report as _report
from .robot import BoxInverseModel, CatenaryEquilibrium, Robot
from .synthesis_cli import add_synthesize
from .trajectory_cli import add_trajectory

EPILOG = """units: m, rad (degrees where an option says so), kg, N; z up.
poses: x,y,z,roll,pitch,yaw with roll-pitch-yaw about the fixed axes x, y, z.
exit codes: 0 success (analyze, pave: valid; synthesize: solutions found), 1 analyze or pave
invalid, not certifiable or undetermined (tensions: infeasible; synthesize: no solution), 2 bad usage or input,
70 internal error (a bug)."""


INTERNAL_ERROR = 70   # EX_SOFTWARE: never an answer, always a bug


def _parse_region(text: str, degrees: bool) -> list[tuple[float, float]]:
    parts = text.split(",")
    if len(parts) != 6:
        raise InvalidArgumentError(
            f"--region: expected 6 comma-separated lo:hi (x,y,z in m; roll,pitch,yaw in rad, or degrees with --deg), got {text!r}"
        )
    region = []
    for name, part in zip(POSE_NAMES, parts, strict=True):
        bounds = part.split(":")
        try:
            lo, hi = (float(bounds[0]), float(bounds[-1])) if len(bounds) in (1, 2) else (math.nan, math.nan)
        except ValueError:
            lo = hi = math.nan
        if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
            raise InvalidArgumentError(f"--region: {name} must be lo:hi with lo <= hi, got {part!r}")
        if degrees and name in ("roll", "pitch", "yaw"):
            lo, hi = math.radians(lo), math.radians(hi)
        region.append((lo, hi))
    return region


def _interval_text(x: Sequence[float | str]) -> str:
    lo, hi = (float(v) for v in x)   # "inf" / "-inf" in the core's JSON
    if lo == hi:
        return f"{lo:g}"
    mid, half = (lo + hi) / 2, (hi - lo) / 2
    return f"{mid:.6g} ± {half:.3g}"


def cmd_check(args: argparse.Namespace) -> int:
    robot = Robot.from_file(args.robot)
    data = robot.to_dict()
    if args.json:
        # The documented defaults, not null: tension_min 0 N (tension_max, linear_mass, axial_stiffness,
        # diameter, breaking_load: none, null).
        for c in data["cables"]:
            c["tension_min"] = c["tension_min"] if c["tension_min"] is not None else [0.0, 0.0]
        print(json_text(data, indent=2))
        return 0
    console = Console()
    console.print(f"[bold]{robot.name}[/bold]: {robot.n_cables} cables, cable model {data['cable_model']}, "
                  f"platform mass {_interval_text(data['platform']['mass'])} kg, "
                  f"gravity ({', '.join(_interval_text(g) for g in data['gravity'])}) m/s²")
    table = Table("cable", "exit point A_i (m, world)", "platform point B_i (m, platform)", "length (m)", "tension (N)")
    for i, c in enumerate(data["cables"]):
        point = lambda p: "(" + ", ".join(_interval_text(x) for x in p) + ")"
        tension = "—"
        if c["tension_min"] is not None or c["tension_max"] is not None:
            tension = f"{_interval_text(c['tension_min'] or [0, 0])} … {_interval_text(c['tension_max'] or [math.inf, math.inf])}"
        table.add_row(str(i + 1), point(c["exit_point"]), point(c["platform_point"]),
                      f"{_interval_text(c['length_min'])} … {_interval_text(c['length_max'])}", tension)
    console.print(table)
    console.print("valid robot file")
    return 0


def _pose(args: argparse.Namespace, option: str = "pose") -> list[float]:
    """The ``--pose`` (or ``--start``) option in m and rad (its angles converted from degrees with ``--deg``)."""
    pose = _floats(getattr(args, option), 6, f"--{option}")
    if args.deg:
        pose[3:] = [math.radians(a) for a in pose[3:]]
    return pose


# Beyond these, fk says that the equilibrium found is far from its start (m, degrees).
FAR_POSITION, FAR_ANGLE_DEG = 0.25, 15.0


def _print_catenaries(robot: Robot, eq: CatenaryEquilibrium, title: str, as_json: bool) -> None:
    if as_json:
        print(json_text({"pose": eq.pose, "unstretched_lengths": eq.unstretched_lengths.tolist(),
                          "tension_a": eq.tension_a.tolist(), "tension_b": eq.tension_b.tolist(),
                          "force_on_platform": eq.force_on_platform.tolist(),
                          "force_on_frame": eq.force_on_frame.tolist(), "max_sag": eq.max_sag.tolist(),
                          "max_distance_to_chord": eq.max_distance_to_chord,
                          "status": eq.status, "residual": eq.residual, "iterations": eq.iterations,
                          "stability": eq.stability, "smallest_scaled_stiffness": eq.smallest_scaled_stiffness,
                          "moved_from_start": eq.moved_from_start}, indent=2))
        return
    table = Table("cable", "L0 (m)", "tension at A (N)", "tension at B (N)", "force on platform (N)",
                  "farthest from chord AB (mm)", "status", title=title)
    vec = lambda v: "(" + ", ".join(f"{x:.2f}" for x in v) + ")"
    for i in range(robot.n_cables):
        table.add_row(str(i + 1), f"{eq.unstretched_lengths[i]:.6f}", f"{eq.tension_a[i]:.2f}",
                      f"{eq.tension_b[i]:.2f}", vec(eq.force_on_platform[i]), f"{1e3 * eq.max_distance_to_chord[i]:.2f}",
                      eq.status[i])
    console = Console()
    console.print(table)
    console.print(f"equilibrium residual {eq.residual:.3e} N after {eq.iterations} Newton iterations "
                  f"({'massless elastic' if robot.cable_model == 'elastic' else 'elastic catenary'} cables, "
                  "nominal parameters)")
    stiffness = f"smallest scaled stiffness {eq.smallest_scaled_stiffness:.3g}"
    if eq.stability == "stable":
        console.print(f"stable equilibrium ({stiffness})")
    elif eq.stability == "unstable":
        console.print(f"[bold red]UNSTABLE equilibrium[/] ({stiffness}): the platform would leave it; "
                      "the robot settles elsewhere (try another --start)")
    else:
        console.print(f"[yellow]marginally stable equilibrium[/] ({stiffness}): a direction of almost no stiffness")
    if eq.moved_from_start is not None:
        moved, turned = eq.moved_from_start
        far = moved > FAR_POSITION or turned > math.radians(FAR_ANGLE_DEG)
        note = (" [yellow]far from the start: the robot may not reach this equilibrium from there[/]"
                if far else "")
        console.print(f"{moved:.4g} m and {math.degrees(turned):.3g}° from the start{note}")


#: What each constraint's margin measures, for the summary (statics constraints: tensions).
def _pose_title(robot: Robot, pose: Sequence[float]) -> str:
    return (f"{robot.name} at x,y,z = {pose[0]:g}, {pose[1]:g}, {pose[2]:g} m; "
            f"roll,pitch,yaw = {', '.join(f'{math.degrees(a):g}' for a in pose[3:])}°")


def _print_box_model(robot: Robot, model: BoxInverseModel, as_json: bool) -> None:
    if as_json:
        print(json_text({
            "region": model.region.tolist(), "roles": model.roles, "excluded": model.excluded,
            "configurations": [c.to_dict() for c in model.configurations], "notes": model.notes,
        }, indent=2))
        return
    console = Console()
    box = ", ".join(f"{name} {_interval_text(b)}" for name, b in zip(POSE_NAMES, model.region.tolist(), strict=True))
    console.print(f"{robot.name} over the pose box {box} (m, rad)")
    console.print("roles over the box: " + ", ".join(f"{i + 1} {r}" for i, r in enumerate(model.roles)))
    if not model.configurations:
        console.print("no equilibrium is possible in this box (within the cables' length and tension limits)")
        return
    console.print(f"{len(model.configurations)} possible weak cable configurations "
                  f"({model.excluded} proven impossible)")
    span = lambda x, k=1.0, f=".4f": f"[{k * x[0]:{f}}, {k * x[1]:{f}}]"
    for n, c in enumerate(model.configurations, start=1):
        taut = ", ".join(str(i + 1) for i in c.taut) or "none"
        table = Table("cable", "role", "L0 to command (m)", "tension at B (N)", "H (N)", "F_z at B (N)",
                      "farthest from chord AB (mm)", title=f"configuration {n}: taut cables {taut}")
        for i, role in enumerate(c.roles):
            table.add_row(str(i + 1), role, span(c.unstretched_length[i]), span(c.end_tension[i], f=".1f"),
                          span(c.horizontal_force[i], f=".1f"), span(c.vertical_force[i], f=".1f"),
                          span(c.max_sag[i], 1e3, ".1f"))
        console.print(table)
    console.print("enclosures hold for every pose of the box and every parameter value within its tolerance, "
                  "for lengths up to length_max and tensions within [tension_min, tension_max]")
    for note in model.notes:
        console.print(f"[yellow]{note}[/yellow]")


def cmd_ik(args: argparse.Namespace) -> int:
    robot = Robot.from_file(args.robot)
    model = args.cable_model or robot.cable_model
    robot = robot.with_cable_model(model)
    wrench = _floats(args.wrench, 6, "--wrench") if args.wrench else None
    if args.region is not None:
        if model != "catenary":
            raise InvalidArgumentError("--region computes the inverse model of catenary cables over a pose box: "
                                       "use it with --cable-model catenary")
        if args.plot:
            raise InvalidArgumentError("--plot draws the cables at one pose: use it with --pose")
        model = robot.catenary_box_model(_parse_region(args.region, args.deg), wrench=wrench,
                                         halvings=args.halvings)
        _print_box_model(robot, model, args.json)
        return 0
    pose = _pose(args)
    if model != "segment":
        eq = robot.catenary_inverse(pose, wrench=wrench)
        _print_catenaries(robot, eq, _pose_title(robot, pose), args.json)
        if args.plot:
            from .plot import plot_cables

            written = plot_cables(eq, args.plot, title=robot.name)
            if not args.json:
                Console().print(f"cable profiles written to {written}")
        return 0
    if args.plot:
        raise InvalidArgumentError("--plot draws catenary cables: use it with --cable-model catenary or elastic")
    ik = robot.inverse_kinematics(pose)
    if args.json:
        print(json_text({"pose": pose, "lengths": ik.lengths.tolist(), "chords": ik.chords.tolist(),
                          "unit_vectors": ik.unit_vectors.tolist(),
                          "attachment_points": ik.attachment_points.tolist()}, indent=2))
        return 0
    table = Table("cable", "length (m)", "chord A_iB_i (m)", "unit vector B_i→A_i", "B_i world (m)",
                  title=_pose_title(robot, pose))
    vec = lambda v: "(" + ", ".join(f"{x:.4f}" for x in v) + ")"
    for i in range(robot.n_cables):
        table.add_row(str(i + 1), f"{ik.lengths[i]:.6f}", vec(ik.chords[i]), vec(ik.unit_vectors[i]),
                      vec(ik.attachment_points[i]))
    Console().print(table)
    return 0


def cmd_fk(args: argparse.Namespace) -> int:
    robot = Robot.from_file(args.robot)
    lengths = _floats(args.lengths, robot.n_cables, "--lengths")
    start = _pose(args, "start")
    wrench = _floats(args.wrench, 6, "--wrench") if args.wrench else None
    eq = robot.catenary_forward(lengths, start, wrench=wrench)
    _print_catenaries(robot, eq, _pose_title(robot, eq.pose), args.json)
    return 0


def cmd_collide(args: argparse.Namespace) -> int:
    job = Job.from_file(args.job)
    pose = _pose(args)
    together, details = job.explain_pose(pose)
    kinds = [d["constraint"] for d in details]
    verdict = {"outside": 0, "inside": 1, "undetermined": 2}[together]
    label = {1: "satisfied", 0: "violated", 2: "undetermined"}[verdict]
    culprits = [f"{d['constraint']}: {d['culprit']}" for d in details if d["culprit"] and d["verdict"] != "inside"]
    if args.json:
        print(json_text({"pose": pose, "verdict": label, "constraints": kinds, "details": details}))
    else:
        colour = {1: "green", 0: "red", 2: "yellow"}[verdict]
        proven = " (proven, with every tolerance)" if verdict != 2 else ""
        console = Console()
        console.print(f"{job.name} at {_pose_title(job.robot, pose).split(' at ', 1)[1]}: "
                      f"{', '.join(kinds)} [bold {colour}]{label.upper()}[/bold {colour}]{proven}")
        for c in culprits:
            console.print(f"  {c}")
    return 0 if verdict == 1 else 1


def cmd_tensions(args: argparse.Namespace) -> int:
    robot = Robot.from_file(args.robot)
    pose = _pose(args)
    wrench = _floats(args.wrench, 6, "--wrench") if args.wrench else None
    d = robot.tension_distribution(pose, method=args.method, wrench=wrench)
    if args.json:
        print(json_text({"pose": pose, "method": d.method, "feasible": d.feasible, "tensions": d.tensions,
                         "residual": d.residual, "wrench": d.wrench, "message": d.message}))
        return 0 if d.feasible else 1
    console = Console()
    verdict = "[bold green]FEASIBLE[/bold green]" if d.feasible else "[bold red]INFEASIBLE[/bold red]"
    console.print(f"{robot.name}: {verdict} tension distribution ({d.method}); "
                  f"wrench balanced: force ({', '.join(f'{x:.3f}' for x in d.wrench[:3])}) N, "
                  f"moment ({', '.join(f'{x:.3f}' for x in d.wrench[3:])}) N·m")
    if len(d.tensions):
        table = Table("cable", "tension (N)")
        for i, t in enumerate(d.tensions):
            table.add_row(str(i + 1), f"{t:.4f}")
        console.print(table)
        console.print(f"equilibrium residual {d.residual:.3e}")
    if d.message:
        console.print(f"[red]{d.message}[/red]")
    return 0 if d.feasible else 1


def cmd_analyze(args: argparse.Namespace) -> int:
    job = Job.from_file(args.job)
    eps_pos, eps_ori = refine_eps(args.refine_eps, args.deg) if args.refine_eps else (None, None)
    job = job.with_settings(eps_position=eps_pos, eps_orientation=eps_ori, max_boxes=args.max_boxes,
                            max_time_s=args.max_time, traversal=args.traversal,
                            counterexamples=args.counterexamples,
                            margins=False if args.no_margins else None, output_dir=args.out,
                            boxes_in_memory=args.boxes_in_memory)
    result_file, boxes_file = job.output_dir / "result.json", job.output_dir / "boxes.npz"
    # One run at a time per output folder, from the checkpoint to the result files.
    with output_lock(job.output_dir):
        with optional_cluster(args.scheduler, args.workers) as client, \
                progress_bar(job.name, enabled=not args.no_progress) as bar:
            result = analyze(job, threads=args.threads, progress=bar, resume=args.resume or bool(args.refine_eps),
                             refine=bool(args.refine_eps), client=client)
        result.save(result_file, boxes_file, robot=job.robot, inputs=job.inputs())
    boxes = ("boxes_dir", job.output_dir / "boxes") if result.parts else ("boxes_file", boxes_file)
    if args.json:
        print(json_text({**result.summary(), boxes[0]: str(boxes[1]), "result_file": str(result_file)}))
    else:
        _report(job.name, result, [result_file, boxes[1]], Console(), robot=job.robot)
        if result.status == "interrupted":
            # Plain text: a command to copy must not be wrapped.
            print(f"interrupted: resume with  {_resume_command(args)}", file=sys.stderr)
    return 0 if result.verdict == "valid" else 1


def _resume_command(args: argparse.Namespace) -> str:
    """The command that continues an interrupted ``analyze``: the same job, output folder and ε."""
    words = ["funis", "analyze", shlex.quote(str(args.job))]
    if args.out:
        words += ["--out", shlex.quote(str(args.out))]
    words += ["--refine-eps", shlex.quote(args.refine_eps)] + (["--deg"] if args.deg else []) if args.refine_eps \
        else ["--resume"]
    return " ".join(words)


def cmd_pave(args: argparse.Namespace) -> int:
    out = output_file(args.out, (".npz",))
    robot = Robot.from_file(args.robot)
    region = _parse_region(args.region, args.deg)
    eps_pos, eps_ori = eps(args.eps, "--eps", args.deg)
    constraints = [constraint(c) for c in args.constraint]
    with optional_cluster(args.scheduler, args.workers) as client, \
            progress_bar(f"pave {robot.name}", enabled=not args.no_progress) as bar:
        result = pave(robot, constraints, region, [eps_pos, eps_ori], bisection=args.bisection,
                      traversal=args.traversal or "exhaustive", max_boxes=args.max_boxes, max_time_s=args.max_time,
                      threads=args.threads, progress=bar, client=client)
    result_file = out.with_suffix(".json")
    settings = {"eps": [eps_pos] * 3 + [eps_ori] * 3, "bisection": args.bisection,
                "traversal": args.traversal or "exhaustive"}
    inputs = describe_inputs(robot.to_dict(), region, [{"kind": k, **p} for k, p in constraints], settings)
    result.save(result_file, out, robot=robot, inputs=inputs)
    if args.json:
        print(json_text({**result.summary(), "boxes_file": str(out), "result_file": str(result_file)}))
    else:
        _report(f"pave {robot.name}", result, [result_file, out], Console(), robot=robot)
    return 0 if result.verdict == "valid" else 1


def cmd_plot(args: argparse.Namespace) -> int:
    from .plot import plot_paving

    path = plot_paving(args.result, args.out, axes=args.axes, slice_at=args.slice, title=args.title,
                       margin=args.margin)
    print(f"wrote {path}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="funis", description="Guaranteed analysis of cable-driven parallel robots.",
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"funis {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def command(name: str, help: str) -> argparse.ArgumentParser:
        return sub.add_parser(name, help=help, description=help, epilog=EPILOG,
                              formatter_class=argparse.RawDescriptionHelpFormatter)

    p = command("check", "validate a robot file and summarise it")
    p.add_argument("robot", help="robot file (TOML)")
    p.add_argument("--json", action="store_true", help="print the resolved robot: every parameter as [lo, hi] in SI units")
    p.set_defaults(run=cmd_check)

    p = command("ik", "point-wise inverse kinematics (nominal parameters): segment chords, or with "
                      "--cable-model catenary the unstretched lengths, end tensions, sag and status of "
                      "elastic catenary cables holding the platform; with --region instead of --pose, "
                      "the guaranteed inverse model over a pose box (every parameter within its tolerance)")
    p.add_argument("robot", help="robot file (TOML)")
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--pose", help="x,y,z,roll,pitch,yaw: m and rad (degrees with --deg)")
    where.add_argument("--region", metavar="X,Y,Z,ROLL,PITCH,YAW",
                       help="with --cable-model catenary: a pose box, lo:hi per coordinate (m, rad or degrees "
                            "with --deg): the weak cable configurations it may hold and enclosures of lengths "
                            "to command, tensions and sags, proven for every pose and parameter value")
    p.add_argument("--deg", action="store_true", help="the angles of --pose or --region are in degrees")
    p.add_argument("--halvings", type=int, default=6, metavar="N",
                   help="with --region: where six taut cables' enclosures are not proven tight over the whole "
                        "box, model it over halves, one pose coordinate after another, up to N times (at most "
                        "2^N sub-boxes; 0: the whole box only; at most 12; default 6)")
    p.add_argument("--cable-model", choices=["segment", "elastic", "catenary"],
                   help="default: the robot file's cable_model. segment: chords only; elastic: massless cables "
                        "stretched by the tensions holding the platform (uses axial_stiffness); catenary: heavy "
                        "elastic cables in equilibrium with the platform's weight (uses linear_mass and "
                        "axial_stiffness)")
    p.add_argument("--wrench", metavar="FX,FY,FZ,MX,MY,MZ",
                   help="with --cable-model catenary: applied wrench, N and N·m about the platform origin")
    p.add_argument("--plot", metavar="PNG", help="with --cable-model catenary: draw the cables' shapes and sag")
    p.add_argument("--json", action="store_true", help="print JSON (m, rad, N)")
    p.set_defaults(run=cmd_ik)

    p = command("fk", "forward geometrico-static model with elastic catenary cables: the equilibrium pose "
                      "for given unstretched lengths, by Newton from a starting pose")
    p.add_argument("robot", help="robot file (TOML)")
    p.add_argument("--lengths", required=True, metavar="L1,...,Lm", help="unstretched cable lengths (m)")
    p.add_argument("--start", required=True, help="starting pose x,y,z,roll,pitch,yaw: m and rad (degrees with --deg)")
    p.add_argument("--deg", action="store_true", help="the angles of --start are in degrees")
    p.add_argument("--wrench", metavar="FX,FY,FZ,MX,MY,MZ",
                   help="applied wrench on the platform: N and N·m about its origin, world frame (default 0)")
    p.add_argument("--json", action="store_true", help="print JSON (m, rad, N)")
    p.set_defaults(run=cmd_fk)

    p = command("collide", "check a job's constraints (e.g. platform_obstacle interference) at one pose, "
                           "guaranteed; exit status 0 when proven satisfied")
    p.add_argument("job", help="job file (TOML)")
    p.add_argument("--pose", required=True, help="x,y,z,roll,pitch,yaw: m and rad (degrees with --deg)")
    p.add_argument("--deg", action="store_true", help="the pose's angles are in degrees")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=cmd_collide)

    p = command("tensions", "point-wise tension distribution balancing the platform's weight and a wrench")
    p.add_argument("robot", help="robot file (TOML)")
    p.add_argument("--pose", required=True, help="x,y,z,roll,pitch,yaw: m and rad (degrees with --deg)")
    p.add_argument("--deg", action="store_true", help="the pose's angles are in degrees")
    p.add_argument("--method", default="closed-form", choices=["closed-form", "min-norm", "lp-sum", "lp-max"],
                   help="Pott's improved closed form (default), minimum 2-norm, or an LP minimising the sum or the maximum")
    p.add_argument("--wrench", metavar="FX,FY,FZ,MX,MY,MZ",
                   help="applied wrench on the platform: N and N·m about its origin, world frame (default 0)")
    p.add_argument("--json", action="store_true", help="print JSON; exit status 1 when infeasible")
    p.set_defaults(run=cmd_tensions)

    def run_options(p: argparse.ArgumentParser) -> None:
        p.add_argument("--threads", type=_threads, default=0, help="worker threads (default: one per core); results do not depend on it")
        add_cluster_options(p)
        p.add_argument("--max-boxes", type=_count, help="stop after evaluating this many boxes in this run (resumable)")
        p.add_argument("--max-time", type=_seconds, help="stop after this many seconds in this run (resumable)")
        p.add_argument("--traversal", choices=["certify", "exhaustive"],
                       help="certify: stop at the first box proven outside (the witness); exhaustive: decide every box")
        p.add_argument("--json", action="store_true", help="print one JSON object on standard output")
        p.add_argument("--no-progress", action="store_true", help="do not draw the progress bar")

    p = command("analyze", "the analysis process: prove a job's constraints over its whole workspace")
    p.add_argument("job", help="job file (TOML)")
    p.add_argument("--resume", action="store_true", help="continue from the job's checkpoint")
    p.add_argument("--refine-eps", metavar="POS,ORI",
                   help="resume and bisect the undetermined boxes further down to ε = POS m, ORI rad (degrees "
                        "with --deg, or a unit: 0.05,1deg)")
    p.add_argument("--deg", action="store_true", help="the angle of --refine-eps is in degrees")
    p.add_argument("--out", help="output folder (default: the job's [output] dir)")
    p.add_argument("--counterexamples", type=_count, metavar="N",
                   help="when undetermined, try N robots within the tolerances and poses as proven counterexamples "
                        "(verdict not certifiable); default 256, 0: none")
    p.add_argument("--no-margins", action="store_true",
                   help="do not bound the margins of the inside boxes (tensions from their limits, N; chord "
                        "lengths from theirs and cables' clearance from obstacles, m): about one more "
                        "evaluation per inside box")
    p.add_argument("--boxes-in-memory", type=_count, metavar="N",
                   help="decided boxes held in memory (default 1048576, about 250 MB): beyond, they go to Parquet "
                        "parts in the output folder's boxes/ (bounded memory; no margins per box nor diagnosis)")
    run_options(p)
    p.set_defaults(run=cmd_analyze)

    p = command("pave", "pave a pose box for some constraints")
    p.add_argument("robot", help="robot file (TOML)")
    p.add_argument("--constraint", action="append", required=True, metavar="NAME[:KEY=VALUE,...]",
                   help="cable_length, sew, wcw, secw, inclination:max_deg=45[,min_deg=0], or wfw:wrench=[...] "
                        "(the applied wrench box, six uncertain quantities in N and N·m, e.g. "
                        "'wfw:wrench=[\"0 ± 10\",\"0 ± 10\",\"0 ± 10\",0,0,0]'); repeat for several")
    p.add_argument("--region", required=True, metavar="X,Y,Z,ROLL,PITCH,YAW",
                   help="six lo:hi ranges (or single values): m, and rad (degrees with --deg); write --region=... when it starts with a minus sign")
    p.add_argument("--eps", required=True, metavar="POS,ORI", help="bisection thresholds: m, and rad (degrees with --deg, or a unit: 0.1,2deg)")
    p.add_argument("--deg", action="store_true", help="angles of --region and --eps are in degrees")
    p.add_argument("--bisection", default="largest-first", choices=["largest-first", "round-robin", "smear"])
    p.add_argument("--out", required=True, help="boxes file (.npz); the summary goes beside it (.json)")
    run_options(p)
    p.set_defaults(run=cmd_pave)

    p = command("plot", "draw a paving: inside / undetermined / outside boxes in a plane, exit points, axes in m")
    p.add_argument("result", help="boxes.npz, result.json, or the output folder of an analysis")
    p.add_argument("--axes", default="x,y", help="the two pose coordinates to draw (default x,y)")
    p.add_argument("--slice", metavar="NAME=VALUE,...",
                   help="where to cut the other coordinates (m, rad; e.g. z=-21,roll=7.5deg); default: their middle")
    p.add_argument("--margin", metavar="CONSTRAINT",
                   help="colour the inside boxes by this constraint's proven margin (sew, wfw: N; cable_length, "
                        "cable_obstacle: m)")
    p.add_argument("--title", help="title of the figure")
    p.add_argument("--out", required=True, help="image file: .png, .svg, .pdf (also .jpg, .eps, .ps, .tif, .webp)")
    p.set_defaults(run=cmd_plot)
    add_synthesize(command)
    add_trajectory(command)
    add_report(command)
    add_import(command)
    add_check_poses(command)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``funis`` command."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except FunisError as e:
        print(f"funis: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("funis: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:   # the reader of our output went away (`funis ... | head`)
        return 0
    except BaseException as e:   # a Rust panic arrives as a BaseException, not an Exception
        if isinstance(e, SystemExit):
            raise
        print(f"funis: internal error: {type(e).__name__}: {e}\nThis is a bug of funis: please report it with the "
              f"command and its input files (FUNIS_TRACEBACK=1 prints the traceback).", file=sys.stderr)
        if os.environ.get("FUNIS_TRACEBACK"):
            raise
        return INTERNAL_ERROR


if __name__ == "__main__":
    sys.exit(main())
