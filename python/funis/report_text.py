"""The text summary of an analysis or a paving on the terminal (``funis analyze``, ``funis pave``)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from rich.console import Console

from .analysis import POSE_NAMES, Analysis
from .robot import Robot

MARGIN_WHAT = {"cable_length": "chord lengths from their limits",
                "cable_obstacle": "cables clear of the obstacle beyond their radius and its profile error"}



def pose_text(pose: list[float]) -> str:
    """A pose (m, rad) in words: positions in m, angles in degrees."""
    return (f"x,y,z = {', '.join(f'{v:.4g}' for v in pose[:3])} m; roll,pitch,yaw = "
            f"{', '.join(f'{math.degrees(a):.3g}' for a in pose[3:6])}°")


def report_counterexample(ce: dict[str, Any], robot: Robot | None, console: Console) -> None:
    """The counterexample robot and pose, and how far its parameters lie from the nominal robot's."""
    pose = ce["pose"]
    where = ", ".join(f"{n} = {x:.6g}" for n, x in zip(POSE_NAMES[:3], pose[:3], strict=True))
    angles = ", ".join(f"{n} = {math.degrees(x):.4g}°" for n, x in zip(POSE_NAMES[3:], pose[3:6], strict=True))
    console.print(f"  counterexample: a robot within the tolerances fails [red]{ce['constraint']}[/red] at "
                  f"{where} m, {angles}" + (f": {ce['culprit']}" if ce.get("culprit") else "") + " (proven)")
    if robot is None:
        return
    nominal = robot.to_dict()["cables"]
    shown = False
    for i, (c, n) in enumerate(zip(ce["robot"]["cables"], nominal, strict=True)):
        moved = [[1e3 * (float(p[j][0]) - 0.5 * (float(q[j][0]) + float(q[j][1]))) for j in range(3)]
                 for p, q in ((c["exit_point"], n["exit_point"]), (c["platform_point"], n["platform_point"]))]
        if any(abs(x) >= 0.05 for m in moved for x in m):  # mm, as printed
            shown = True
            console.print(f"    cable {i + 1}: A moved by ({', '.join(f'{x + 0.0:+.1f}' for x in moved[0])}) mm, "
                          f"B by ({', '.join(f'{x + 0.0:+.1f}' for x in moved[1])}) mm from nominal")
    if not shown:
        console.print("    exit and platform points at their nominal values (to 0.05 mm)")
    console.print("    the full robot is in the JSON result (counterexample.robot); shrink the tolerances or the task")


def report(name: str, result: Analysis, files: list[Path], console: Console, robot: Robot | None = None) -> None:
    """The summary of an analysis or a paving, as ``funis analyze`` and ``funis pave`` print it."""
    colour = {"valid": "green", "invalid": "red", "not_certifiable": "red", "undetermined": "yellow"}[result.verdict]
    console.print(f"[bold]{name}[/bold]: [bold {colour}]{result.verdict.replace('_', ' ').upper()}[/bold {colour}] "
                  f"(constraints: {', '.join(result.constraints)}; run {result.status.replace('_', ' ')})")
    c, v = result.counts, result.volumes
    console.print(f"  boxes: {c['inside']:,} inside · {c['outside']:,} outside · {c['undetermined']:,} undetermined"
                  + (f" · {c['pending']:,} pending" if c["pending"] else "")
                  + f"  ({c['evaluated']:,} evaluated in {result.time_s:.2f} s)")
    if v["total"] > 0:
        pct = lambda x: 100.0 * x / v["total"]
        console.print(f"  volume: {pct(v['inside']):.2f}% inside · {pct(v['outside']):.2f}% outside · "
                      f"{pct(v['undetermined']):.2f}% undetermined"
                      + (f" · {pct(v['pending']):.2f}% pending (not processed: resume to decide them)" if v["pending"] else ""))
    if result.parts:
        console.print(f"  decided boxes in {len(result.parts)} Parquet parts (more than the job's boxes in memory): "
                      "no margins per box nor diagnosis")
    if result.witness:
        w = result.witness
        box = ", ".join(f"{n} ∈ [{lo:.6g}, {hi:.6g}]" for n, (lo, hi) in zip(POSE_NAMES, w["region"], strict=True))
        console.print(f"  witness: [red]{w['constraint']}[/red] fails everywhere in {box} (angles in rad)"
                      + (f": {w['culprit']}" if w.get("culprit") else ""))
    if result.counterexample:
        report_counterexample(result.counterexample, robot, console)
    for m in result.margins:
        what = MARGIN_WHAT.get(m["constraint"], "tensions from their limits")
        console.print(f"  margin: [green]{m['constraint']}[/green] keeps the {what} by at least "
                      f"{m['min']:.4g} {m['unit']} over every inside box, {m['median']:.4g} {m['unit']} "
                      "over half their volume")
    if result.diagnosis and result.verdict != "valid":
        g = result.diagnosis
        widths = ", ".join(f"{w:.3g}" for w in g["box_widths"])
        console.print(f"  undetermined: [yellow]{g['constraint']}[/yellow] leaves the most volume open, in boxes "
                      f"of widths ({widths}) m, rad")
        console.print(f"    likely remedy: {g['advice']}")
    for d in result.design:
        what = d["kind"].replace("workspace", "required workspace").replace("exit_point", "exit-point box")
        where = "".join([f" of cable {d['cable'] + 1}" if d["cable"] is not None else "",
                         f" (obstacle of constraint {d['constraint'] + 1})" if d["constraint"] is not None else ""])
        verb = "[red]meet[/red]" if d["contact"] == "meets" else "[yellow]may meet[/yellow]"
        console.print(f"  design: {what}{where} {verb}")
    for f in files:
        console.print(f"  wrote {f}")
