"""The ``funis check-poses`` command: a list of poses, each decided (guaranteed, every tolerance) with
the constraint and the part that fail, as a table, CSV or JSON — to compare with the grid another
tool computes."""

from __future__ import annotations

import argparse
import csv
import io
import math
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

from ._arguments import constraint, threads
from ._files import json_text, output_file, write_bytes_atomically
from .analysis import POSE_NAMES, Job, explain_poses
from .errors import FunisError, InputFileError, InvalidArgumentError
from .robot import Robot

SHOWN = 40   # poses listed on the terminal; the files hold every one


def read_poses(path: str | Path, degrees: bool) -> tuple[list[list[float]], list[list[float]]]:
    """The poses of a CSV file: one per row, ``x,y,z,roll,pitch,yaw`` (m; rad, or degrees), an
    optional header row, ``#`` comments: in m and rad, and as written."""
    file = Path(path)
    try:
        text = file.read_text()
    except (OSError, UnicodeDecodeError) as e:
        raise InputFileError(f"{file}: cannot read the poses file ({e})", file=str(file)) from None
    poses: list[list[float]] = []
    written: list[list[float]] = []
    header = False
    for line, row in enumerate(csv.reader(io.StringIO(text)), start=1):
        cells = [c.strip() for c in row]
        if not cells or not any(cells) or cells[0].startswith("#"):
            continue
        try:
            values = [float(c) for c in cells]
        except ValueError:
            if not poses and not header:   # the first row that is not a comment may be a header
                header = True
                continue
            raise InputFileError(f"{file}:{line}: expected 6 numbers x,y,z,roll,pitch,yaw, got {','.join(cells)!r}",
                                 file=str(file), line=str(line)) from None
        if len(values) != 6 or not all(math.isfinite(v) for v in values):
            raise InputFileError(f"{file}:{line}: expected 6 finite numbers x,y,z (m), roll,pitch,yaw "
                                 f"({'degrees' if degrees else 'rad'}), got {','.join(cells)!r}",
                                 file=str(file), line=str(line))
        poses.append(values[:3] + [math.radians(a) if degrees else a for a in values[3:]])
        written.append(values)
    if not poses:
        raise InputFileError(f"{file}: no pose in the file (one x,y,z,roll,pitch,yaw per row)", file=str(file))
    return poses, written


def cmd_check_poses(args: argparse.Namespace) -> int:
    out = output_file(args.out, (".csv", ".json")) if args.out else None
    poses, written = read_poses(args.poses, args.deg)
    if args.constraint:
        rows = explain_poses(Robot.from_file(args.target), [constraint(c) for c in args.constraint], poses,
                             threads=args.threads)
    else:
        try:
            job = Job.from_file(args.target)
        except FunisError as e:
            if not _is_robot_file(args.target):
                raise
            raise InvalidArgumentError(f"{args.target} is a robot file: name the constraints with --constraint "
                                       "(as for pave), or give a job file") from e
        rows = job.explain_poses(poses, threads=args.threads)
    records = [_record(p, verdict, details) for p, (verdict, details) in zip(written, rows, strict=True)]
    if out:
        text = json_text(records, indent=2) + "\n" if out.suffix.lower() == ".json" else _csv(records)
        write_bytes_atomically(out, text.encode())
    if args.json:
        print(json_text(records))
    else:
        _report(records, out, args.deg)
    return 0 if all(r["verdict"] == "inside" for r in records) else 1


def _is_robot_file(path: str) -> bool:
    try:
        Robot.from_file(path)
    except FunisError:
        return False
    return True


def _record(pose: list[float], verdict: str, details: list[dict[str, Any]]) -> dict[str, Any]:
    """One pose (as written in the file) and its verdicts: the constraints not proven, those proven
    violated first, and the first part named."""
    failing = sorted((d for d in details if d["verdict"] != "inside"), key=lambda d: d["verdict"] != "outside")
    culprit = next((d["culprit"] for d in failing if d["culprit"]), None)
    return {**dict(zip(POSE_NAMES, pose, strict=True)), "verdict": verdict,
            "constraint": ", ".join(d["constraint"] for d in failing) or None, "culprit": culprit,
            "constraints": details}


def _csv(records: list[dict[str, Any]]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow([*POSE_NAMES, "verdict", "constraint", "culprit"])
    for r in records:
        writer.writerow([*(repr(r[k]) for k in POSE_NAMES), r["verdict"], r["constraint"] or "", r["culprit"] or ""])
    return buffer.getvalue()


def _report(records: list[dict[str, Any]], out: Path | None, degrees: bool) -> None:
    console = Console()
    counts = {v: sum(r["verdict"] == v for r in records) for v in ("inside", "outside", "undetermined")}
    console.print(f"{len(records):,} poses: [green]{counts['inside']:,} inside[/green] · [red]{counts['outside']:,} "
                  f"outside[/red] · [yellow]{counts['undetermined']:,} undetermined[/yellow] (proven for every "
                  "robot within the tolerances)")
    table = Table(*POSE_NAMES, "verdict", "constraint", "culprit")
    for r in records[:SHOWN]:
        colour = {"inside": "green", "outside": "red"}.get(r["verdict"], "yellow")
        table.add_row(*(f"{r[k]:.6g}" for k in POSE_NAMES), f"[{colour}]{r['verdict']}[/{colour}]",
                      r["constraint"] or "", r["culprit"] or "")
    console.print(table)
    units = "m; roll, pitch, yaw in degrees" if degrees else "m; roll, pitch, yaw in rad"
    more = f" ({len(records) - SHOWN:,} more in the file)" if len(records) > SHOWN and out else \
        (f" ({len(records) - SHOWN:,} more: --out FILE.csv or --json)" if len(records) > SHOWN else "")
    console.print(f"x, y, z in {units}{more}")
    if out:
        console.print(f"wrote {out}")


def add_check_poses(command: Any) -> None:
    """Register ``check-poses`` with the CLI's ``command`` factory."""
    p = command("check-poses", "decide a list of poses (a CSV file), each guaranteed for every robot within the "
                               "tolerances, with the constraint and the part that fail: a table, CSV or JSON")
    p.add_argument("target", metavar="JOB_OR_ROBOT", help="job file (its constraints), or robot file with --constraint")
    p.add_argument("poses", help="CSV file: one pose x,y,z,roll,pitch,yaw per row (m, and rad or degrees with --deg); "
                                 "an optional header row")
    p.add_argument("--constraint", action="append", metavar="NAME[:KEY=VALUE,...]",
                   help="with a robot file: a constraint as for pave (repeat for several)")
    p.add_argument("--deg", action="store_true", help="the angles of the file (and of the output) are in degrees")
    p.add_argument("--out", help="write every pose's verdict to this file (.csv or .json)")
    p.add_argument("--threads", type=threads, default=0, help="worker threads (default: one per core)")
    p.add_argument("--json", action="store_true", help="print JSON on standard output")
    p.set_defaults(run=cmd_check_poses)
