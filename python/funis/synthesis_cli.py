"""The ``funis synthesize`` command: design synthesis from a synthesis job file."""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path
from typing import Any

from rich.console import Console

from ._arguments import add_cluster_options, count, refine_eps, seconds, threads
from ._files import json_text, output_lock, write_json_atomically
from .distributed import optional_cluster
from .progress import progress_bar
from .synthesis import SynthesisJob, SynthesisResult, blame, synthesize, write_solution_robot


def _report(result: SynthesisResult, files: list[Path], blamed: list[dict[str, Any]] | None,
            console: Console) -> None:
    s = result.summary()
    v, c = result.volumes, s["counts"]
    total = v["total"] or 1.0
    pct = lambda x: 100.0 * x / total + 0.0  # + 0.0: no −0.00 %
    found = "[bold green]SOLUTIONS FOUND[/bold green]" if c["solution"] else "[bold red]NO SOLUTION[/bold red]"
    console.print(f"[bold]{result.name}[/bold]: {found} (variables: "
                  f"{', '.join(x['name'] for x in result.variables)}; constraints: {', '.join(result.constraints)}; "
                  f"run {result.status.replace('_', ' ')})")
    pending = f" · {c['pending']:,} pending" if c["pending"] else ""
    console.print(f"  design boxes: {c['solution']:,} solutions · {c['rejected']:,} rejected · "
                  f"{c['not_certifiable']:,} not certifiable · {c['undetermined']:,} undetermined{pending} "
                  f"({s['time_s']:.2f} s)")
    console.print(f"  design volume: {pct(v['solution']):.2f}% solutions · {pct(v['rejected']):.2f}% rejected · "
                  f"{pct(v['undetermined']):.2f}% undetermined · completeness {100 * result.completeness:.1f}%")
    for k, step in enumerate(s["steps"]):
        console.print(f"  step {k + 1}: design ε {', '.join(f'{e:.4g}' for e in step['design_eps'])} · "
                      f"{step['analyses']:,} analyses · {step['pose_boxes']:,} pose boxes · solutions "
                      f"{pct(step['solution_volume']):.2f}% · undetermined {pct(step['undetermined_volume']):.2f}% "
                      f"· {step['elapsed_s']:.2f} s")
    for name, vol in s["rejected_volume_by_constraint"].items():
        if vol > 0:
            console.print(f"  rejected by [red]{name}[/red]: {pct(vol):.2f}% of the design space")
    best = s["robust_solution"]
    if best:
        design = ", ".join(f"{x['name']} = {c:.6g} ± {h:.3g}" for x, c, h in
                           zip(result.variables, best["centre"], best["half_widths"], strict=True))
        console.print(f"  most robust solution: [green]{design}[/green] (the widest solution box)")
    for n in s["not_certifiable"][:3]:
        design = ", ".join(f"{k} = {x:.6g}" for k, x in n["design"].items())
        console.print(f"  not certifiable: the design {design} fails [red]{n['constraint']}[/red] "
                      f"(a robot within its tolerances, proven)" + (f": {n['culprit']}" if n["culprit"] else ""))
    nodes = s["nodes"]
    if nodes:
        valid = [n for n in nodes if n["status"] == "valid"]
        invalid = sum(n["status"] == "invalid" for n in nodes)
        console.print(f"  nodes: [green]{len(valid):,} valid[/green] · {invalid:,} invalid · "
                      f"{len(nodes) - len(valid) - invalid:,} undetermined of {len(nodes):,} combinations")
        for n in valid[:5]:
            console.print("    valid: " + ", ".join(f"{k} = {v:.6g}" for k, v in n["values"].items()))
    for b in blamed or []:
        console.print(f"  blame: [yellow]{b['name']}[/yellow] removes "
                      f"{pct(b['removed_volume']):.2f}% of the design space (solutions left: "
                      f"{pct(b['solution_volume']):.2f}%)")
    for f in files:
        console.print(f"  wrote {f}")


def cmd_synthesize(args: argparse.Namespace) -> int:
    job = SynthesisJob.from_file(args.job)
    eps_pos, eps_ori = refine_eps(args.refine_eps, args.deg) if args.refine_eps else (None, None)
    job = job.with_settings(steps=args.steps, max_time_s=args.max_time, output_dir=args.out,
                            inherit=False if args.no_inheritance else None, eps_position=eps_pos,
                            eps_orientation=eps_ori)
    out = job.output_dir
    files = {"result": out / "synthesis.json", "boxes": out / "design_boxes.npz",
             "robot": out / "solution_robot.toml", "plot": out / "design.png", "blame": out / "blame.json"}
    with output_lock(out):
        with optional_cluster(args.scheduler, args.workers) as client, \
                progress_bar(f"synthesize {job.name}", enabled=not args.no_progress, unit="design") as bar:
            result = synthesize(job, threads=args.threads, progress=bar, resume=args.resume,
                                refine=bool(args.refine_eps), client=client)
        result.save(files["result"], files["boxes"], inputs=job.inputs())
        written = [files["result"], files["boxes"]]
        if write_solution_robot(job, result, files["robot"]):
            written.append(files["robot"])
        blamed = None
        if args.blame:
            with progress_bar(f"blame {job.name}", enabled=not args.no_progress, unit="design") as bar:
                blamed = blame(job, mode=args.blame, threads=args.threads, progress=bar)
            write_json_atomically(files["blame"], blamed)
            written.append(files["blame"])
        if not args.no_plot:
            from .plot import plot_design

            written.append(plot_design(files["boxes"], files["plot"], title=job.name))
    if args.json:
        print(json_text({**result.summary(), "blame": blamed, "files": [str(f) for f in written]}))
    else:
        _report(result, written, blamed, Console())
        if result.status != "complete":
            words = ["funis", "synthesize", shlex.quote(str(args.job)), "--resume"]
            if args.out:
                words += ["--out", shlex.quote(str(args.out))]
            print(f"{result.status.replace('_', ' ')}: continue with  {' '.join(words)}", file=sys.stderr)
    return 0 if result.boxes.status.size and (result.boxes.status == 1).any() else 1


def add_synthesize(command: Any) -> None:
    """Register ``synthesize`` with the CLI's ``command`` factory."""
    p = command("synthesize", "design synthesis: the boxes of design variables (each at least its min_width "
                              "wide) every robot of which is proven valid over the whole workspace")
    p.add_argument("job", help="synthesis job file (TOML): an analysis job with [[variable]] tables")
    p.add_argument("--resume", action="store_true", help="continue from the job's checkpoint (it must match the job)")
    p.add_argument("--refine-eps", metavar="POS,ORI",
                   help="continue a finished synthesis: its undetermined design boxes analysed again with "
                        "the pose ε = POS m, ORI rad (degrees with --deg, or a unit: 0.025,1deg; the min widths "
                        "stay)")
    p.add_argument("--deg", action="store_true", help="the angle of --refine-eps is in degrees")
    p.add_argument("--steps", type=count, help="steps of the ε-schedule (default: the job's, or 3): step k bisects "
                                               "designs down to min_width·2^(steps−1−k), poses to ε·2^(steps−1−k)")
    p.add_argument("--blame", nargs="?", const="incremental", choices=["incremental", "concurrent"],
                   help="also compute the blame, per constraint the design volume it removes: incremental "
                        "(default: each constraint searched in the solutions of the earlier ones) or "
                        "concurrent (each alone in the whole design space)")
    p.add_argument("--no-inheritance", action="store_true",
                   help="analyse every design box from the whole workspace (to measure what inheritance saves)")
    p.add_argument("--out", help="output folder (default: the job's [output] dir)")
    p.add_argument("--no-plot", action="store_true", help="do not draw design.png")
    p.add_argument("--threads", type=threads, default=0, help="worker threads (default: one per core); "
                                                            "results do not depend on it")
    add_cluster_options(p)
    p.add_argument("--max-time", type=seconds, help="stop after this many seconds, inside an analysis too "
                                                     "(resumable with --resume)")
    p.add_argument("--json", action="store_true", help="print one JSON object on standard output")
    p.add_argument("--no-progress", action="store_true", help="do not draw the progress bar")
    p.set_defaults(run=cmd_synthesize)
