"""The ``funis report`` command: the HTML report of a result."""

from __future__ import annotations

import argparse
from typing import Any

from .report import write_report


def cmd_report(args: argparse.Namespace) -> int:
    out = write_report(args.result, args.out, png=args.png)
    print(f"wrote {out}" + (f" and {args.png}" if args.png else ""))
    return 0


def add_report(command: Any) -> None:
    """Register ``report`` with the CLI's ``command`` factory."""
    p = command("report", "one self-contained HTML file (works offline) of an analysis, trajectory or synthesis "
                          "result: the robot, its cables and obstacles in 3-D, the decided boxes, the witness, "
                          "a trajectory's time slider, and the summary")
    p.add_argument("result", help="an output folder (holding result.json, trajectory.json or synthesis.json) or "
                                  "one of these files")
    p.add_argument("--out", required=True, help="the HTML file to write")
    p.add_argument("--png", metavar="IMAGE", help="also draw the 3-D scene as a static image (.png, .svg, .pdf)")
    p.set_defaults(run=cmd_report)
