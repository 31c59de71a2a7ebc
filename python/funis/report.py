"""``funis report``: one self-contained HTML file of an analysis, trajectory or synthesis result —
the robot in 3-D (exit points with their tolerance boxes, the platform and its cables at chosen
poses, catenary profiles when they sag, the obstacles), the decided boxes aggregated into cells,
the witness, a trajectory's path with a time slider, a synthesis's design boxes — beside the
summary. plotly.js is embedded: the file works offline. ``--png`` also writes a static figure of
the same scene (matplotlib), for papers.
"""

from __future__ import annotations

import html
import json
import math
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np

from . import _core
from ._files import output_file, write_bytes_atomically
from .analysis import INSIDE, OUTSIDE, PENDING, STATUS_NAMES, UNDETERMINED, load_boxes
from .errors import InvalidArgumentError, ResultFileError
from .plot import COLOURS
from .report_scene import CellGrid, exit_points, meshes, robot_at, scene_layout, wire_boxes
from .report_text import pose_text
from .robot import Robot
from .trajectory import status_at

#: The result files a report is made of, by kind.
RESULT_FILES = {"analysis": "result.json", "trajectory": "trajectory.json", "synthesis": "synthesis.json"}
#: Sample times of a trajectory's slider.
SLIDER_STEPS = 25
#: Design boxes drawn per status (beyond, every k-th).
MAX_DESIGN_BOXES = 20_000
VERDICT_COLOURS = {"valid": COLOURS[INSIDE], "invalid": COLOURS[OUTSIDE], "not_certifiable": "#8e44ad",
                   "undetermined": "#b8860b"}


def _result_file(result: str | PathLike[str]) -> tuple[str, Path]:
    path = Path(result)
    if path.is_file():
        for kind, name in RESULT_FILES.items():
            if path.name == name:
                return kind, path
        raise InvalidArgumentError(f"{path}: not a funis result (expected {', '.join(RESULT_FILES.values())} "
                                   "or the output folder holding one)")
    if not path.is_dir():
        raise InvalidArgumentError(f"{path}: no such result file or output folder")
    found = [(kind, path / name) for kind, name in RESULT_FILES.items() if (path / name).is_file()]
    if len(found) != 1:
        names = ", ".join(str(f) for _, f in found) or f"none of {', '.join(RESULT_FILES.values())}"
        raise InvalidArgumentError(f"{path}: expected one result in the folder, found {names}: name the file")
    return found[0]


def _read_json(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise ResultFileError(f"{path}: not a readable funis result ({e})") from None
    if not isinstance(data, dict) or "inputs" not in data:
        raise ResultFileError(f"{path}: has no `inputs` (written by a funis older than its result files' inputs; "
                              "run the job again)")
    return data


def _robot(data: dict[str, Any], folder: Path) -> Robot:
    solution = folder / "solution_robot.toml"
    if "variables" in data["inputs"] and solution.is_file():
        return Robot.from_file(solution)
    return Robot(_core.robot_from_json(json.dumps(data["inputs"]["robot"])))


def _centre(region: list[list[float]]) -> list[float]:
    return [0.5 * (a + b) for a, b in region[:6]]


def _workspace_box(region: list[list[float]]) -> dict[str, Any]:
    r = np.array(region, dtype=float)
    return wire_boxes(r[None, :3, 0], r[None, :3, 1], "required workspace (positions)", "#2e6fd9", width=2)


def _analysis(data: dict[str, Any], path: Path, robot: Robot, platform: Any) -> tuple[list[dict[str, Any]], list[str]]:
    region = data["inputs"]["workspace"]
    traces = [_workspace_box(region)]
    notes = []
    boxes = load_boxes(path)
    grid = CellGrid(np.array(region, dtype=float))
    if "stored" in boxes:
        for chunk in boxes["stored"].chunks():
            grid.add(chunk.lo, chunk.hi, chunk.status)
    else:
        grid.add(boxes["lo"], boxes["hi"], boxes["status"])
    cells, how = grid.traces()
    traces += cells
    notes.append(how)
    poses = [("workspace centre", _centre(region))]
    w = data.get("witness")
    if w:
        r = np.array(w["region"], dtype=float)
        traces.append(wire_boxes(r[None, :3, 0], r[None, :3, 1], f"witness: {w['constraint']} fails", COLOURS[OUTSIDE],
                                 width=6))
        poses.insert(0, ("witness", _centre(w["region"])))
    ce = data.get("counterexample")
    if ce:
        poses.insert(0, ("counterexample pose", ce["pose"][:6]))
    for k, (name, pose) in enumerate(poses):
        traces += robot_at(robot, pose, platform, name, visible=True if k == 0 else "legendonly")
    return traces, notes


Traces = list[dict[str, Any]]


def _trajectory(data: dict[str, Any], robot: Robot, platform: Any) -> tuple[Traces, Traces, Traces, dict[str, Any]]:
    """The path coloured by the status of its times and the platform at the witness time; the
    platform and cables that move along it (at its start), the frames of the slider (their data at
    each step) and the slider."""
    path = json.dumps(data["inputs"]["workspace"]["path"])
    start, end = data["span"]
    t = np.linspace(start, end, 600)
    samples = _core.path_poses(path, t.tolist())
    codes = {name: code for code, name in STATUS_NAMES.items()}
    rows = data["intervals"]
    at = status_at(np.array([r[0] for r in rows]), np.array([codes[r[2]] for r in rows]), t)
    traces = []
    for code, name in ((INSIDE, "inside"), (UNDETERMINED, "undetermined"), (OUTSIDE, "outside"), (PENDING, "pending")):
        keep = at == code
        if keep.any():
            xyz = np.where(keep[:, None], samples[:, :3], np.nan)
            traces.append({"type": "scatter3d", "mode": "lines", "x": xyz[:, 0], "y": xyz[:, 1], "z": xyz[:, 2],
                           "name": f"path: {name}", "line": {"color": COLOURS[code], "width": 7},
                           "connectgaps": False, "hoverinfo": "name"})
    w = data.get("witness")
    if w:
        pose = _core.path_poses(path, [0.5 * (w["time"][0] + w["time"][1])])[0].tolist()
        for trace in robot_at(robot, pose, platform, f"witness at {0.5 * (w['time'][0] + w['time'][1]):.3g} s"):
            red: dict[str, Any] = ({"color": COLOURS[OUTSIDE]} if trace["type"] == "mesh3d" else
                                   {"line": {"color": COLOURS[OUTSIDE], "width": 3}})
            trace.update(red)
            traces.append(trace)
    steps_t = np.linspace(start, end, SLIDER_STEPS)
    steps = _core.path_poses(path, steps_t.tolist())
    moving = robot_at(robot, steps[0].tolist(), platform, "platform")
    frames = [{"name": f"{s:.3f}", "data": robot_at(robot, p.tolist(), platform, "platform")}
              for s, p in zip(steps_t, steps, strict=True)]
    slider = {"active": 0, "currentvalue": {"prefix": "t = ", "suffix": " s"}, "pad": {"t": 30},
              "steps": [{"label": f"{s:.2f}", "method": "animate",
                         "args": [[f"{s:.3f}"], {"mode": "immediate", "frame": {"duration": 0, "redraw": True},
                                                  "transition": {"duration": 0}}]} for s in steps_t]}
    return traces, moving, frames, slider


def _design_figure(folder: Path, data: dict[str, Any]) -> tuple[dict[str, Any], str] | None:
    """The design boxes projected on the first two variables (or the first against nothing)."""
    boxes_file = folder / "design_boxes.npz"
    if not boxes_file.is_file():
        return None
    with np.load(boxes_file, allow_pickle=False) as d:
        lo, hi, status = d["lo"], d["hi"], d["status"]
    names = [v["name"] for v in data["variables"]]
    b = 1 if lo.shape[1] > 1 else None
    colours = {**COLOURS, 4: "#8e44ad"}
    labels = {INSIDE: "solution", OUTSIDE: "rejected", 4: "not certifiable", UNDETERMINED: "undetermined",
              PENDING: "pending"}
    traces = []
    note = ""
    for code in (OUTSIDE, 4, PENDING, UNDETERMINED, INSIDE):
        rows = np.flatnonzero(status == code)
        if not len(rows):
            continue
        if len(rows) > MAX_DESIGN_BOXES:
            rows = rows[:: math.ceil(len(rows) / MAX_DESIGN_BOXES)]
            note = f"every k-th box is drawn where a status has more than {MAX_DESIGN_BOXES:,}"
        y0 = lo[rows, b] if b is not None else np.zeros(len(rows))
        y1 = hi[rows, b] if b is not None else np.ones(len(rows))
        x0, x1 = lo[rows, 0], hi[rows, 0]
        nan = np.full(len(rows), np.nan)
        xs = np.stack([x0, x1, x1, x0, x0, nan], axis=1).ravel()
        ys = np.stack([y0, y0, y1, y1, y0, nan], axis=1).ravel()
        traces.append({"type": "scatter", "mode": "lines", "x": xs, "y": ys, "fill": "toself", "name": labels[code],
                       "fillcolor": colours[code], "line": {"color": "white", "width": 0.5}, "hoverinfo": "name"})
    layout = {"title": {"text": "design boxes" + (f" ({note})" if note else "")},
              "xaxis": {"title": {"text": names[0]}},
              "yaxis": {"title": {"text": names[1] if b is not None else ""}}, "height": 520}
    return {"data": traces, "layout": layout}, note


def _name(data: dict[str, Any], folder: Path) -> str:
    """The job's name, or the robot's and the output folder's (an analysis result has no name)."""
    return str(data.get("name") or f"{data['inputs']['robot'].get('name', '')} · {folder.name}")


def _summary_html(kind: str, data: dict[str, Any], notes: list[str], folder: Path) -> str:
    rows: list[tuple[str, str]] = []
    e = html.escape
    if kind == "synthesis":
        verdict = "solutions found" if data["counts"]["solution"] else "no solution"
        colour = COLOURS[INSIDE] if data["counts"]["solution"] else COLOURS[OUTSIDE]
        v = data["volumes"]
        total = v["total"] or 1.0
        rows += [("variables", ", ".join(x["name"] for x in data["variables"])),
                 ("design volume", f"{100 * v['solution'] / total:.2f} % solutions · {100 * v['rejected'] / total:.2f} % "
                                   f"rejected · {100 * v['undetermined'] / total:.2f} % undetermined · completeness "
                                   f"{100 * data['completeness']:.1f} %"),
                 ("design boxes", " · ".join(f"{n:,} {k.replace('_', ' ')}" for k, n in data["counts"].items()))]
        best = data.get("robust_solution")
        if best:
            rows.append(("most robust solution", ", ".join(
                f"{x['name']} = {c:.6g} ± {h:.3g}" for x, c, h in zip(data["variables"], best["centre"], best["half_widths"],
                                                                     strict=True))))
        for name, vol in data.get("rejected_volume_by_constraint", {}).items():
            rows.append((f"rejected by {name}", f"{100 * vol / total:.2f} % of the design space"))
        blame = folder / "blame.json"
        if blame.is_file():
            for b in json.loads(blame.read_text()):
                rows.append((f"blame: {b['name']}", f"removes {100 * b['removed_volume'] / total:.2f} % of the design space"))
    else:
        verdict = data["verdict"].replace("_", " ")
        colour = VERDICT_COLOURS.get(data["verdict"], "#444444")
        c = data["counts"]
        if kind == "trajectory":
            rows += [("path", f"{data['span'][0]:.4g} to {data['span'][1]:.4g} s"),
                     ("proven safe", f"{100 * data['safe_share']:.2f} % of the time"),
                     ("time intervals", f"{c['evaluated']:,} evaluated: {c['inside']:,} inside · {c['outside']:,} outside · "
                                        f"{c['undetermined']:,} undetermined")]
            for key, label in (("failing", "proven failing"), ("undetermined", "undetermined")):
                if data[key]:
                    rows.append((label, ", ".join(f"[{a:.4g}, {b:.4g}] s" for a, b in data[key][:8])))
        else:
            v = data["volumes"]
            total = v["total"] or 1.0
            rows += [("volume", f"{100 * v['inside'] / total:.2f} % inside · {100 * v['outside'] / total:.2f} % outside · "
                                f"{100 * v['undetermined'] / total:.2f} % undetermined"
                                + (f" · {100 * v['pending'] / total:.2f} % not processed" if v["pending"] else "")),
                     ("boxes", f"{c['evaluated']:,} evaluated: {c['inside']:,} inside · {c['outside']:,} outside · "
                               f"{c['undetermined']:,} undetermined")]
            for m in data.get("margins", []):
                rows.append((f"margin of {m['constraint']}", f"≥ {m['min']:.4g} {m['unit']} on every inside box "
                                                              f"(≥ {m['median']:.4g} over half their volume)"))
            for d in data.get("design", []):
                rows.append(("design check", f"{d['kind']}: {d['contact']}"))
            if data.get("diagnosis"):
                rows.append(("diagnosis", str(data["diagnosis"].get("advice", ""))))
        w = data.get("witness")
        if w:
            where = (f"during [{w['time'][0]:.4g}, {w['time'][1]:.4g}] s" if kind == "trajectory"
                     else "over the box " + ", ".join(f"[{a:.4g}, {b:.4g}]" for a, b in w["region"]))
            rows.append(("witness", f"{w['constraint']} fails {where}" + (f": {w['culprit']}" if w.get("culprit") else "")))
        ce = data.get("counterexample")
        if ce:
            at = f"at t = {ce['time']:.6g} s, " if kind == "trajectory" else ""
            rows.append(("counterexample", f"a robot within the tolerances fails {ce['constraint']} {at}at the pose "
                                           f"{pose_text(ce['pose'])}" + (f": {ce['culprit']}" if ce.get("culprit") else "")))
    rows += [("constraints", ", ".join(data.get("constraints", []))), ("run", f"{data['status'].replace('_', ' ')}, "
                                                                            f"{data['time_s']:.3g} s")]
    rows += [("note", n) for n in notes]
    body = "".join(f"<tr><th>{e(k)}</th><td>{e(v)}</td></tr>" for k, v in rows)
    name = _name(data, folder)
    return (f'<h1>{e(str(name))} <small>({kind})</small></h1><h2 id="verdict" style="color:{colour}">'
            f"{e(verdict.upper())}</h2><table>{body}</table>")


PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<style>body{{font-family:sans-serif;margin:1em 2em;color:#222}}table{{border-collapse:collapse}}
th{{text-align:left;padding:2px 12px 2px 0;vertical-align:top;white-space:nowrap}}td{{padding:2px 0}}
h1 small{{color:#777;font-weight:normal}}</style>
<script>
// Errors of the page are shown on it (and read by the browser test), not only in the console.
const reportErrors = [];
const showError = (text) => {{
  reportErrors.push(String(text));
  const box = document.getElementById("errors");
  if (box) {{ box.textContent = "The 3-D view failed: " + reportErrors.join("; "); box.hidden = false; }}
}};
window.addEventListener("error", (e) => showError(e.message));
window.addEventListener("unhandledrejection", (e) => showError(e.reason));
const consoleError = console.error;
console.error = (...args) => {{ showError(args.join(" ")); consoleError(...args); }};
</script>
<script>{plotly}</script></head><body>
<div id="errors" hidden style="color:#b00020;font-weight:bold"></div>
<div id="summary">{summary}</div>
<div id="scene"></div>{design}
<script>
const t0 = performance.now();
const scene = {scene};
Plotly.newPlot("scene", scene.data, scene.layout, {{responsive: true}}).then(() => {{
  if ((scene.frames || []).length) Plotly.addFrames("scene", scene.frames);
  document.body.dataset.renderedMs = (performance.now() - t0).toFixed(0);
}}).catch(showError);
{design_script}
</script></body></html>
"""


def write_report(result: str | PathLike[str], out: str | PathLike[str], png: str | PathLike[str] | None = None) -> Path:
    """Write the HTML report of a result (an output folder, or its ``result.json``,
    ``trajectory.json`` or ``synthesis.json``) to ``out``, atomically; with ``png``, a static figure
    of the same 3-D scene too.

    Examples
    --------
    >>> import funis, tempfile, pathlib
    >>> from funis.report import write_report
    >>> out = pathlib.Path(tempfile.mkdtemp())
    >>> job = funis.TrajectoryJob.from_file("examples/trajectory/pillar_close.toml")
    >>> funis.check_trajectory(job).save(out / "trajectory.json", inputs=job.inputs())
    >>> page = write_report(out, out / "report.html").read_text()
    >>> "INVALID" in page and "plotly" in page
    True
    """
    import plotly.graph_objects as go
    import plotly.offline

    kind, path = _result_file(result)
    target = output_file(out, (".html",))
    data = _read_json(path)
    robot = _robot(data, path.parent)
    obstacles, platform, notes = meshes(data["inputs"]["constraints"])
    traces = exit_points(data["inputs"]["robot"]) + obstacles
    frames: list[dict[str, Any]] = []
    spread = np.ptp(np.array([c["exit_point"] for c in data["inputs"]["robot"]["cables"]], dtype=float)[:, :, 0], axis=0)
    layout = scene_layout(f"{_name(data, path.parent)}: exit points, obstacles, platform and cables (nominal robot)",
                          flat=bool(spread.min() < 0.01 * spread.max()))
    if kind == "analysis":
        more, extra = _analysis(data, path, robot, platform)
        traces += more
        notes += extra
    elif kind == "trajectory":
        path_traces, moving, steps, slider = _trajectory(data, robot, platform)
        traces += path_traces + moving
        # Each frame replaces the data of the moving traces, the last ones.
        frames = [{**f, "traces": list(range(len(traces) - len(moving), len(traces)))} for f in steps]
        layout["sliders"] = [slider]
    else:
        traces.append(_workspace_box(data["inputs"]["workspace"]))
        traces += robot_at(robot, _centre(data["inputs"]["workspace"]), platform, "workspace centre")
        notes.append("the robot drawn is the most robust solution's (solution_robot.toml) where it exists")
    design = _design_figure(path.parent, data) if kind == "synthesis" else None
    # Through plotly's figure: property names checked, arrays written as base64.
    encode = lambda fig: go.Figure(fig).to_json()
    design_script = ""
    if design:
        design_script = f'const design = {encode(design[0])};\nPlotly.newPlot("design", design.data, design.layout);'
    page = PAGE.format(
        title=html.escape(f"funis report: {data.get('name', path.parent.name)}"),
        plotly=plotly.offline.get_plotlyjs(),
        summary=_summary_html(kind, data, notes, path.parent),
        scene=encode({"data": traces, "layout": layout, "frames": frames}),
        design='<div id="design"></div>' if design else "",
        design_script=design_script,
    )
    write_bytes_atomically(target, page.encode())
    if png is not None:
        from .report_png import scene_png

        scene_png(traces, layout["title"]["text"], png)
    return target
