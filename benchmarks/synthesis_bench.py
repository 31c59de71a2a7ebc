"""Design synthesis (issue 15): the closed-form planar example against its exact solution set, and
thesis6's frame per ε-step, with and without the inheritance of pose boxes, on one thread and on two."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import funis
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples" / "synthesis"
T, HALF = 0.001, 0.5  # planar.toml: the exit points' tolerance, the square's half-side (m)


def planar_exact(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Designs (a, b) every robot of which (exit points ± 1 mm) keeps its cables in [1, 3] m over the
    square (see planar.toml)."""
    longest = np.sqrt((a + T + HALF) ** 2 + (b + T + HALF) ** 2 + T * T)
    shortest = np.hypot(np.maximum(a - T - HALF, 0.0), np.maximum(b - T - HALF, 0.0))
    return (longest <= 3.0) & (shortest >= 1.0)


def planar_lines() -> list[str]:
    job = funis.SynthesisJob.from_file(EXAMPLES / "planar.toml")
    n = 2000
    grid = 0.5 + (np.arange(n) + 0.5) * (2.0 / n)
    exact = planar_exact(*np.meshgrid(grid, grid)).mean() * 4.0
    lines = ["### Planar point mass (`examples/synthesis/planar.toml`): against the exact set", "",
             "The exact set is written in the job file; its area is measured on a 2000 × 2000 grid "
             f"({exact:.4f} m²). Share: computed solution area over the exact area.", "",
             "| min widths | solution share of the exact set | completeness | every solution box inside the exact set | time |",
             "|---|---|---|---|---|"]
    text = (EXAMPLES / "planar.toml").read_text().replace('"planar_robot.toml"',
                                                          f'"{EXAMPLES / "planar_robot.toml"}"')
    for width in (0.2, 0.1, 0.05, 0.025):
        with tempfile.TemporaryDirectory() as out:
            path = Path(out) / "job.toml"
            path.write_text(text.replace("min_width = 0.05", f"min_width = {width}"))
            r = funis.synthesize(funis.SynthesisJob.from_file(path).with_settings(output_dir=out))
        solutions = np.flatnonzero(r.boxes.status == funis.synthesis.INSIDE)
        # The far corner bounds the longest cable, the near one the shortest.
        inside = all(planar_exact(np.array(r.boxes.hi[i, 0]), np.array(r.boxes.hi[i, 1]))
                     and planar_exact(np.array(r.boxes.lo[i, 0]), np.array(r.boxes.lo[i, 1])) for i in solutions)
        lines.append(f"| {width} m | {100 * r.volumes['solution'] / exact:.1f} % | "
                     f"{100 * r.completeness:.1f} % | {'yes' if inside else '**no**'} | {r.state['elapsed_s']:.2f} s |")
    with tempfile.TemporaryDirectory() as out:
        r = funis.synthesize(job.with_settings(steps=3, output_dir=out))
    per_step = ", ".join(f"{100 * s['solution_volume'] / exact:.1f} %" for s in r.state["steps"])
    lines += ["", f"Within one 3-step run the share grows step by step: {per_step} (design ε 0.2, 0.1, 0.05 m).", ""]
    return lines


def run_thesis6(threads: int, inherit: bool) -> tuple[funis.SynthesisResult, float]:
    job = funis.SynthesisJob.from_file(EXAMPLES / "thesis6_frame.toml")
    with tempfile.TemporaryDirectory() as out:
        start = time.process_time()
        r = funis.synthesize(job.with_settings(inherit=inherit, output_dir=out), threads=threads)
        return r, time.process_time() - start


def thesis6_lines() -> list[str]:
    runs = {(t, i): run_thesis6(t, i) for t, i in ((2, True), (2, False), (1, True))}
    r, cpu = runs[(2, True)]
    total = r.volumes["total"]
    lines = ["### thesis6's frame (`examples/synthesis/thesis6_frame.toml`): three variables, four constraints", "",
             "Variables a, b, h (m) over 0.8 m each, min widths 5 cm; constraints cable_length, inclination, "
             "cable_obstacle (a pillar), WFW (±5 kg of payload); three ε-steps; the last step analyses a design "
             "box at its min widths in parts (halves along each variable, `part_splits = 3`) before leaving it "
             "undetermined. Volumes are shares of the design space.", "",
             "| step | design ε | pose ε | analyses | pose boxes | solutions | rejected | undetermined | time |",
             "|---|---|---|---|---|---|---|---|---|"]
    for k, s in enumerate(r.state["steps"]):
        lines.append(f"| {k + 1} | {s['design_eps'][0]:.3g} m | {s['pose_eps'][0]:.3g} m, "
                     f"{np.degrees(s['pose_eps'][3]):.3g}° | {s['analyses']:,} | {s['pose_boxes']:,} | "
                     f"{100 * s['solution_volume'] / total + 0.0:.2f} % | "
                     f"{100 * s['rejected_volume'] / total + 0.0:.2f} % | "
                     f"{100 * s['undetermined_volume'] / total + 0.0:.2f} % | {s['elapsed_s']:.1f} s |")
    c = r.summary()["counts"]
    lines += ["", f"Result: completeness {100 * r.completeness:.1f} % ({c['solution']:,} solution boxes, "
              f"{c['rejected']:,} rejected, {c['not_certifiable']:,} not certifiable, {c['undetermined']:,} "
              f"undetermined) in {r.state['elapsed_s']:.1f} s wall time, {cpu:.1f} s of CPU (the last step's "
              "counterexample search included).", "",
              "| run | wall time | pose boxes evaluated | same boxes |", "|---|---|---|---|"]
    base = runs[(2, True)][0]
    for (threads, inherit), (x, _) in runs.items():
        evaluated = sum(s["pose_boxes"] for s in x.state["steps"])
        same = all(np.array_equal(getattr(x.boxes, f), getattr(base.boxes, f)) for f in ("lo", "hi", "status"))
        lines.append(f"| {threads} thread{'s' if threads > 1 else ''}, inheritance {'on' if inherit else 'off'} | "
                     f"{x.state['elapsed_s']:.1f} s | {evaluated:,} | {'yes' if same else 'no'} |")
    on, off = runs[(2, True)][0], runs[(2, False)][0]
    pose_on = sum(s["pose_boxes"] for s in on.state["steps"])
    pose_off = sum(s["pose_boxes"] for s in off.state["steps"])
    same = all(np.array_equal(getattr(on.boxes, f), getattr(off.boxes, f)) for f in ("lo", "hi", "status"))
    lines += ["", f"Inheritance (a child's analysis starts from its parent's undetermined pose boxes, with what "
              f"is proven on them) saves × {pose_off / max(pose_on, 1):.2f} pose boxes and × "
              f"{off.state['elapsed_s'] / max(on.state['elapsed_s'], 1e-9):.2f} wall time here, "
              + ("with the same design boxes." if same else "with other design boxes (a pose box re-analysed for "
                 "a child may be decided otherwise than for its parent; both answers are proven)."),
              f"The second thread gives × {runs[(1, True)][0].state['elapsed_s'] / max(on.state['elapsed_s'], 1e-9):.2f}.",
              ""]
    return lines


def synthesis_benchmark() -> list[str]:
    return ["## Design synthesis (issue 15; thesis 5.7)", "", *planar_lines(), *thesis6_lines()]
