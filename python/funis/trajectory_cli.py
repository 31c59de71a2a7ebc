"""The ``funis trajectory`` command: check a trajectory job."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from rich.console import Console

from ._arguments import count, seconds, threads
from ._files import json_text, output_lock
from .progress import progress_bar
from .report_text import pose_text, report_counterexample
from .trajectory import OUTSIDE, UNDETERMINED, TrajectoryJob, TrajectoryResult, check_trajectory


def _times(spans: list[list[float]], shown: int = 4) -> str:
    text = ", ".join(f"[{a:.4g}, {b:.4g}] s" for a, b in spans[:shown])
    return text + (f" and {len(spans) - shown} more" if len(spans) > shown else "")


def _report(result: TrajectoryResult, job: TrajectoryJob, files: list[Path], console: Console) -> None:
    colour = {"valid": "green", "invalid": "red", "not_certifiable": "magenta"}.get(result.verdict, "yellow")
    c = result.counts
    console.print(f"[bold]{result.name}[/bold]: [bold {colour}]{result.verdict.replace('_', ' ').upper()}"
                  f"[/bold {colour}] (constraints: {', '.join(result.constraints)}; run "
                  f"{result.status.replace('_', ' ')})")
    t0, t1 = result.span
    console.print(f"  path: {t0:.4g} to {t1:.4g} s; proven safe {100 * result.safe_share:.2f} % of the time; "
                  f"{c['evaluated']:,} time intervals evaluated ({result.time_s:.2f} s)")
    failing, open_ = result.spans(OUTSIDE), result.spans(UNDETERMINED)
    if result.witness:
        w = result.witness
        culprit = f": {w['culprit']}" if w["culprit"] else ""
        console.print(f"  [red]fails {w['constraint']}[/red]{culprit} during [{w['time'][0]:.4g}, "
                      f"{w['time'][1]:.4g}] s, at every pose within the tracking error, for every robot within "
                      f"the tolerances (commanded pose there: {pose_text(w['pose'])})")
    if failing:
        console.print(f"  proven failing: {_times(failing)}")
    if open_:
        console.print(f"  undetermined: {_times(open_)}")
    ce = result.counterexample
    if ce:
        console.print(f"  at t = {ce['time']:.6g} s, within the tracking error of the commanded pose:")
        report_counterexample(ce, job.robot, console)
    for f in files:
        console.print(f"  wrote {f}")


def cmd_trajectory(args: argparse.Namespace) -> int:
    job = TrajectoryJob.from_file(args.job)
    job = job.with_settings(eps_time=args.eps_time, max_time_s=args.max_time, counterexamples=args.counterexamples,
                            output_dir=args.out)
    out = job.output_dir
    result_file, plot_file = out / "trajectory.json", out / "trajectory.png"
    with output_lock(out):
        with progress_bar(f"trajectory {job.name}", enabled=not args.no_progress, unit="interval") as bar:
            result = check_trajectory(job, threads=args.threads, progress=bar)
        result.save(result_file, inputs=job.inputs())
        written = [result_file]
        if not args.no_plot:
            from .plot import plot_trajectory

            written.append(plot_trajectory(result, job, plot_file))
    if args.json:
        print(json_text({**result.summary(), "files": [str(f) for f in written]}))
    else:
        _report(result, job, written, Console())
    return 0 if result.verdict == "valid" else 1


def add_trajectory(command: Any) -> None:
    """Register ``trajectory`` with the CLI's ``command`` factory."""
    p = command("trajectory", "check a trajectory job: every pose within the tracking error of the commanded path, "
                              "at every time, against the job's constraints, by bisecting time; exit status 0 "
                              "when proven valid")
    p.add_argument("job", help="trajectory job file (TOML): an analysis job with a [trajectory] table (waypoints "
                               "t s, x y z m, roll pitch yaw in degrees by default) instead of [workspace]")
    p.add_argument("--eps-time", type=seconds, metavar="S",
                   help="time resolution (s): intervals are bisected down to this (default: the job's eps_time, "
                        "or the span / 512)")
    p.add_argument("--counterexamples", type=count, metavar="N",
                   help="when undetermined, try N robots within the tolerances and poses as proven counterexamples "
                        "(verdict not certifiable); default 256, 0: none")
    p.add_argument("--out", help="output folder (default: the job's [output] dir): trajectory.json, trajectory.png")
    p.add_argument("--no-plot", action="store_true", help="do not draw trajectory.png")
    p.add_argument("--threads", type=threads, default=0, help="worker threads (default: one per core); "
                                                            "results do not depend on it")
    p.add_argument("--max-time", type=seconds, help="stop after this many seconds (the rest stays undetermined)")
    p.add_argument("--json", action="store_true", help="print one JSON object on standard output")
    p.add_argument("--no-progress", action="store_true", help="do not draw the progress bar")
    p.set_defaults(run=cmd_trajectory)
