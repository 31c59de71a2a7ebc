"""Benchmarks of funis, side by side with a baseline run in the same invocation; writes docs/BENCHMARKS.md.

Run with ``make bench`` (which first runs the criterion benches, whose results this script reads),
or ``python benchmarks/run.py [--quick]``.

Baseline: Codac 2 (``codac`` on PyPI), its ``sivia`` on the same geometric-workspace constraint
(squared cable lengths within limits) over the same pose box and the same ε. Codac takes one ε
for every dimension, so its angles are scaled (1 unit = ε_orientation / ε_position rad) to make
its single ε equal to funis's per-dimension ε. Codac is given the nominal geometry (its
expressions have no tolerance boxes); funis is run on the nominal geometry too, and again with
the example's tolerances.
"""

from __future__ import annotations

import os

# numpy's OpenBLAS threads busy-wait after each call and take the cores from the runs timed here
# (measured: a two-thread GW paving in a child process took 1.43 s beside them, 1.04 s without).
# Set before numpy is first imported; the child processes inherit it.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import json
import math
import platform
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

import funis

from .collision_tables import collision_section, criterion_results, criterion_section
from .distributed_bench import distributed_benchmark
from .gw_codac import codac_gw, in_child, random_robots_section
from .large_paving import large_paving_section, rewrite_section
from .report_size import report_section
from .sheath_tightness import sheath_tightness_benchmark
from .synthesis_bench import synthesis_benchmark

ROOT = Path(__file__).resolve().parent.parent

A = [(-10, -7.5, 0), (-10, 7.5, 0), (0, 7.5, 0), (0, -7.5, 0), (10, -7.5, 0), (10, 7.5, 0)]
B = [(-0.5, -0.5, 0), (-0.5, 0.5, 0), (0, 0.5, -1), (0, -0.5, -1), (0.5, -0.5, 0), (0.5, 0.5, 0)]
LARGE_DEG = [(-3, 3), (-2, -0.5), (-24, -18), (-1, 16), (-11, 11), (-1, 11)]


def robot_file(folder: Path, lmin: float, lmax: float, tolerances: bool) -> Path:
    text = (ROOT / "examples/thesis6/robot.toml").read_text()
    text = text.replace("length_min = 19.5", f"length_min = {lmin}").replace("length_max = 28.72", f"length_max = {lmax}")
    if not tolerances:
        text = text.replace("exit_point_tolerance = 0.025", "exit_point_tolerance = 0.0")
        text = text.replace("platform_point_tolerance = 0.0125", "platform_point_tolerance = 0.0")
    path = folder / f"thesis6_{lmin}_{lmax}_{'tol' if tolerances else 'nominal'}.toml"
    path.write_text(text)
    return path


def region_rad() -> list[tuple[float, float]]:
    return [r if i < 3 else (math.radians(r[0]), math.radians(r[1])) for i, r in enumerate(LARGE_DEG)]


def run_funis(robot: Path, eps_pos: float, eps_deg: float, budget_s: float) -> dict:
    t = time.perf_counter()
    p = funis.pave(robot, "cable_length", region_rad(), eps=[eps_pos, math.radians(eps_deg)], max_time_s=budget_s)
    wall = time.perf_counter() - t
    v = p.volumes
    return {
        "time_s": wall, "status": p.status, "boxes": len(p.boxes), "evaluated": p.counts["evaluated"],
        "inside": v["inside"] / v["total"], "outside": v["outside"] / v["total"],
        "undetermined": (v["undetermined"] + v["pending"]) / v["total"],
    }


def run_codac(lmin: float, lmax: float, eps_pos: float, eps_deg: float) -> dict | None:
    """Codac's ``sivia`` on the thesis robot's nominal geometry, angles scaled to funis's ε."""
    region = [r if i < 3 else (math.radians(r[0]), math.radians(r[1])) for i, r in enumerate(LARGE_DEG)]
    return codac_gw(A, B, lmin, lmax, region, eps_pos, angle_scale=math.radians(eps_deg) / eps_pos)


GRID_CODE = """
import json, math, sys, time
import numpy as np, funis
robot = funis.Robot.from_file(sys.argv[1])
angles = [math.radians(float(a)) for a in sys.argv[2:5]]
xs, ys = np.linspace(-4, 4, 81), np.linspace(-3, 3, 61)
poses = np.array([[x, y, z, *angles] for z in (2.0, 3.0, 4.0) for x in xs for y in ys])
funis.evaluate_poses(robot, "wcw", poses[:10])
t, c = time.perf_counter(), time.process_time()
verdicts = funis.evaluate_poses(robot, "wcw", poses)
wall, cpu = time.perf_counter() - t, time.process_time() - c
print(json.dumps({"wall": wall, "cpu": cpu, "poses": len(poses), "counts": np.bincount(verdicts, minlength=3).tolist()}))
"""


def grid_run(python: str, angles_deg: tuple[float, float, float]) -> dict:
    """IPAnema 2's WCW grid at a fixed orientation, timed in a fresh process of ``python``."""
    p = subprocess.run([python, "-c", GRID_CODE, str(ROOT / "examples/ipanema2/robot.toml"),
                        *map(str, angles_deg)], capture_output=True, text=True, check=True)
    return json.loads(p.stdout.strip().splitlines()[-1])


def funis_angles_of_xyz_euler(angles_deg: tuple[float, float, float]) -> tuple[float, float, float]:
    """funis's (roll, pitch, yaw), R = Rz·Ry·Rx, of the rotation R = Rx(a)·Ry(b)·Rz(c) (CASPR's xyz-Euler), in
    degrees."""
    import numpy as np

    def axis(k: int, a: float) -> np.ndarray:
        c, s = math.cos(a), math.sin(a)
        i, j = [(1, 2), (2, 0), (0, 1)][k]
        m = np.eye(3)
        m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
        return m

    a, b, c = (math.radians(x) for x in angles_deg)
    r = axis(0, a) @ axis(1, b) @ axis(2, c)
    pitch = -math.asin(r[2, 0])
    return (math.degrees(math.atan2(r[2, 1], r[2, 2])), math.degrees(pitch), math.degrees(math.atan2(r[1, 0], r[0, 0])))


def caspr_wcw_benchmark(baseline: str | None = None) -> list[str]:
    """CASPR's published benchmark: WCW of IPAnema 2 at a fixed orientation on the planes z = 2, 3, 4 m,
    x ∈ [−4, 4], y ∈ [−3, 3], 0.1 m grid (14 823 poses), at zero orientation and at the paper's."""
    robot = funis.Robot.from_file(ROOT / "examples/ipanema2/robot.toml")
    grid_rows = []
    for angles in ((0.0, 0.0, 0.0), funis_angles_of_xyz_euler((30.0, -30.0, 5.0))):
        g = grid_run(sys.executable, angles)
        shown = ", ".join(f"{a:.2f}°" for a in angles)
        row = (f"| funis grid mode at ({shown}) (each pose a degenerate box, verified) | {g['wall']:.3f} s wall, "
               f"{g['cpu']:.3f} s CPU ({1e6 * g['wall'] / g['poses']:.0f} µs per pose) | {g['poses']:,} poses | "
               f"{g['counts'][1]:,} | {g['counts'][0]:,} | {g['counts'][2]:,} |")
        grid_rows.append(row)
        if baseline:
            b = grid_run(baseline, angles)
            grid_rows.append(f"| baseline install, same grid | {b['wall']:.3f} s wall, {b['cpu']:.3f} s CPU "
                             f"(this build × {g['wall'] / b['wall']:.2f} in wall time) | {b['poses']:,} poses | "
                             f"{b['counts'][1]:,} | {b['counts'][0]:,} | {b['counts'][2]:,} |")
    t = time.perf_counter()
    paving = funis.pave(robot, "wcw", [(-4, 4), (-3, 3), (2, 4), (0, 0), (0, 0), (0, 0)], eps=[0.1, 0.1])
    pave_s = time.perf_counter() - t
    v = paving.volumes
    return [
        "## Wrench-closure workspace of IPAnema 2 (CASPR's benchmark)",
        "",
        "IPAnema 2 (8 cables, CASPR's geometry), fixed orientation, planes z = 2, 3, 4 m over "
        "x ∈ [−4, 4] m, y ∈ [−3, 3] m. CASPR's published figures (MATLAB, i7-4770, not run here: no "
        "MATLAB on this machine) are 89–455 s for the 14 823 grid poses, about 6 ms per pose at best, at the "
        "orientation xyz-Euler (30°, −30°, 5°), R = Rx·Ry·Rz; funis's grid runs at zero orientation and at that "
        "one, converted to funis's roll–pitch–yaw (R = Rz·Ry·Rx: the rows give funis's angles). Both cores, "
        "each grid in a fresh process.",
        "",
        "| run | time | poses / boxes | inside | outside | undetermined |",
        "|---|---|---|---|---|---|",
        *grid_rows,
        f"| funis guaranteed paving of x × y × z ∈ [−4, 4] × [−3, 3] × [2, 4], ε = 0.1 m | {pave_s:.2f} s | "
        f"{len(paving.boxes):,} boxes | {100 * v['inside'] / v['total']:.2f} % | {100 * v['outside'] / v['total']:.2f} % | "
        f"{100 * (v['undetermined'] + v['pending']) / v['total']:.2f} % |",
        "",
        "The grid mode is guaranteed at each pose (no sampling between poses); the paving covers the "
        "whole volume. Its undetermined boxes are the smallest ones (ε) along the border of the WCW: "
        "sampled at 8 poses each (issue 14), about 58 % of them hold at some poses and fail at others, "
        "30 % hold at every sampled pose (the second-order terms of the sloped check exceed its "
        "margin there) and 12 % fail at every one.",
        "",
    ]


def cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def fmt_case(label: str, f: dict | None) -> str:
    if f is None:
        return f"| {label} | not run (codac missing) | | | | |"
    status = f" ({f['status'].replace('_', ' ')})" if f.get("status", "complete") != "complete" else ""
    if f.get("status") == "timed_out" and not f["boxes"]:
        return f"| {label} | did not finish in {f['time_s']:.0f} s | | | | |"
    return (f"| {label} | {f['time_s']:.3f} s{status} | {f['boxes']:,} | {100 * f['inside']:.2f} % | "
            f"{100 * f['outside']:.2f} % | {100 * f['undetermined']:.2f} % |")


def baseline_analysis(python: str, job: Path) -> dict:
    """Verdict, time and volumes of a job analysed by another funis install (its Python interpreter),
    in a subprocess of this run."""
    code = ("import json, sys, funis; a = funis.analyze(sys.argv[1]); v = a.volumes; "
            "print(json.dumps({'verdict': a.verdict, 'time_s': a.time_s, 'inside': v['inside'] / (v['total'] or 1)}))")
    with tempfile.TemporaryDirectory() as out:
        text = job.read_text().replace('dir = "out/', f'dir = "{out}/')
        copy = job.parent / f".baseline-{job.name}"
        copy.write_text(text)
        try:
            p = subprocess.run([python, "-c", code, str(copy)], capture_output=True, text=True, check=True)
        finally:
            copy.unlink()
    return json.loads(p.stdout.strip().splitlines()[-1])


def statics_jobs_benchmark(baseline: str | None = None) -> list[str]:
    """Every statics job of the examples, analysed as `funis analyze` does, beside the sampled truth
    of an independent float model (`benchmarks/truth.py`), and with `baseline` (another install's
    Python) the same jobs analysed by it in the same run."""
    from benchmarks.truth import sampled_truth
    jobs = ["cogiro/sew", "cogiro/secw", "cogiro/wfw", "thesis6/sew", "thesis6/secw", "thesis6/wfw",
            "thesis6/sew_tolerances", "ipanema2/wcw", "ipanema2/wfw"]
    lines = [
        "## Statics jobs of the examples (SEW, SECW, WCW, WFW)",
        "",
        "Each bundled job analysed as by `funis analyze` (both cores). Volumes are fractions of the job's "
        "pose box. thesis6 uses its surveyed variant (`robot_surveyed.toml`, ±1 mm / ±0.5 mm), except "
        "`sew_tolerances.toml` (the thesis's ±25 mm / ±12.5 mm, where some robots within the tolerances "
        "fail: the answer is *not certifiable*, with a witness robot). Truth: the share of poses drawn "
        "uniformly in the box at which the *nominal* robot satisfies the job's constraints, by a float "
        "model independent of funis's core (`benchmarks/truth.py`, scipy's HiGHS LPs): what a sampling "
        "tool reports, with no guarantee and no tolerance. funis's inside volume holds for every robot "
        "within the tolerances, so it may stay below the truth even with exact tests: boxes at the "
        "job's ε that straddle the border, or where some robots fail, are undetermined.",
        "",
        "| job | verdict | time | boxes evaluated | inside | outside | undetermined | truth: nominal robot holds |",
        "|---|---|---|---|---|---|---|---|",
    ]
    compared = []
    margins = []
    for name in jobs:
        print(f"  job {name}", file=sys.stderr)
        job = funis.Job.from_file(ROOT / "examples" / f"{name}.toml")
        t = time.perf_counter()
        a = funis.analyze(job)
        wall = time.perf_counter() - t
        task = job.to_dict()["task"]
        vertices = max((2 ** sum(1 for x in c["wrench"] if x[0] != x[1]) for c in task["constraints"]
                        if c["kind"] == "wfw"), default=1)
        n = max(50, min(400, 6400 // vertices))
        truth = sampled_truth(task, n)
        v = a.volumes
        total = v["total"] or 1.0
        lines.append(f"| `{name}.toml` | {a.verdict} | {a.time_s:.2f} s | {a.counts['evaluated']:,} | "
                     f"{100 * v['inside'] / total:.2f} % | {100 * v['outside'] / total:.2f} % | "
                     f"{100 * a.undetermined_fraction:.2f} % | {100 * truth:.1f} % ({n} poses) |")
        if a.margins:
            t = time.perf_counter()
            funis.analyze(job.with_settings(margins=False))
            without = time.perf_counter() - t
            shown = "; ".join(f"{m['constraint']} ≥ {m['min']:.3g} {m['unit']} (half the volume ≥ {m['median']:.3g})"
                              for m in a.margins)
            margins.append(f"| `{name}.toml` | {shown} | {without:.2f} s | {wall:.2f} s | × {wall / without:.2f} |")
        if baseline:
            b = baseline_analysis(baseline, ROOT / "examples" / f"{name}.toml")
            compared.append(f"| `{name}.toml` | {b['verdict']}, {100 * b['inside']:.2f} %, {b['time_s']:.2f} s | "
                            f"{a.verdict}, {100 * v['inside'] / total:.2f} %, {a.time_s:.2f} s | "
                            f"× {a.time_s / max(b['time_s'], 1e-9):.2f} |")
    lines += ["", "Margins of the inside boxes (proven lower bounds: tensions from their limits, chord lengths "
              "from theirs), over every inside box and over half their volume, and what computing them costs: "
              "the whole `funis.analyze` call (paving, counterexample search, margins) with "
              "`margins=False` and with margins, in this run:", "",
              "| job | margins | analyze without | with | ratio |", "|---|---|---|---|---|", *margins]
    if compared:
        lines += ["", f"The same jobs analysed in this run by a baseline install (`{baseline}`, "
                  "`--baseline`):", "",
                  "| job | baseline: verdict, inside, time | this build | time ratio |", "|---|---|---|---|",
                  *compared]
    return lines + [""]


def catenary_benchmark() -> list[str]:
    """The inverse elastic catenary (chord and unstretched length → end force) by funis and by
    scipy's `fsolve` on the same equations, same cables, same run."""
    import numpy as np
    from funis.cable import catenary_end_forces
    from scipy.optimize import fsolve

    rng = np.random.default_rng(7)
    n = 2000
    c = rng.uniform(2, 40, n)
    angle = np.radians(rng.uniform(-60, 30, n))
    dx, dz = c * np.cos(angle), c * np.sin(angle)
    l0 = c * rng.uniform(0.999, 1.5, n)
    ea = rng.uniform(1e5, 2.1e6, n)
    w = np.full(n, 0.064 * 9.81)
    t = time.perf_counter()
    f = catenary_end_forces(dx, dz, l0, ea, w)
    funis_s = time.perf_counter() - t

    def end_point(force, k):  # the thesis's eq. 3.6 as written
        h, v = force
        h = abs(h) + 1e-12
        v0 = v - w[k] * l0[k]
        x = h * l0[k] / ea[k] + h / w[k] * (np.arcsinh(v / h) - np.arcsinh(v0 / h))
        z = (v0 * l0[k] + w[k] * l0[k] ** 2 / 2) / ea[k] + (np.hypot(h, v) - np.hypot(h, v0)) / w[k]
        return [x - dx[k], z - dz[k]]

    ok = 0
    agree = 0
    t = time.perf_counter()
    for k in range(n):
        tension = max(ea[k] * (c[k] / l0[k] - 1), 0.5 * w[k] * l0[k])  # elastic segment + weight
        guess = [tension * dx[k] / c[k], tension * dz[k] / c[k] + 0.5 * w[k] * l0[k]]
        sol, _info, ier, _ = fsolve(end_point, guess, args=(k,), full_output=True, xtol=1e-12)
        if ier == 1 and np.hypot(*end_point(sol, k)) < 1e-8 * (c[k] + l0[k]):
            ok += 1
            agree += abs(abs(sol[0]) - f["horizontal_b"][k]) < 1e-6 * (f["tension_b"][k] + 1)
    scipy_s = time.perf_counter() - t
    return [
        "## Elastic catenary, inverse problem (issue 4)",
        "",
        f"{n:,} steel-like cables (μ0 = 0.064 kg/m, EA 0.1–2.1 MN), chords of 2–40 m at −60° to +30°, "
        "unstretched lengths 0.999–1.5 × the chord; given the chord and the length, find the force "
        "at B. funis: the Rust solver through the vectorised Python call (one call for all). "
        "Baseline: scipy's `fsolve` (MINPACK hybrd, finite-difference Jacobian) on the thesis's "
        "eq. 3.6 as written, started from the elastic segment plus half the weight.",
        "",
        "| solver | time | per solve | converged (residual < 1e-8·(C + L0)) |",
        "|---|---|---|---|",
        f"| funis `catenary_end_forces` | {funis_s * 1e3:.2f} ms | {1e6 * funis_s / n:.2f} µs | "
        f"{int(np.sum(f['converged'])):,} / {n:,} |",
        f"| scipy `fsolve` | {scipy_s * 1e3:.0f} ms | {1e6 * scipy_s / n:.0f} µs | {ok:,} / {n:,} "
        f"({agree:,} agree with funis on H to 1e-6) |",
        "",
        f"Ratio scipy / funis: × {scipy_s / max(funis_s, 1e-9):.0f} in time. The criterion figures "
        "below (`catenary_*`) time the Rust functions alone.",
        "",
    ]


def thesis6_design() -> Path:
    """thesis6's robot without its tolerances, with its stiffness at the middle of its range (a
    tolerance-free robot: the sampled range is then the pose's alone)."""
    text = (ROOT / "examples" / "thesis6" / "robot.toml").read_text()
    lines = [line for line in text.splitlines() if "_tolerance" not in line]
    text = "\n".join("axial_stiffness = 1.15e6" if line.startswith("axial_stiffness") else line for line in lines)
    path = ROOT / "target" / "bench-inputs" / "thesis6-design.toml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text + "\n")
    return path


def inverse_model_benchmark() -> list[str]:
    """The inverse model over pose boxes (guaranteed, one call per box) against what a sampling
    check costs (1000 exact point-wise solves, no guarantee), same boxes, same run; and the SEW
    job with catenary cables against the segment one."""
    import numpy as np

    d = np.radians(0.5)
    t6 = [0.5, 0.45, -19.4, np.radians(14.7), np.radians(-3.9), np.radians(0.5)]

    def around(half_m: float, half_deg: float) -> list[tuple[float, float]]:
        h = [half_m] * 3 + [np.radians(half_deg)] * 3
        return [(c - w, c + w) for c, w in zip(t6, h, strict=True)]

    cases = [
        ("cogiro (E uncertain), 0.1 m × 0.1 m × 0.1 m × 1°³ at (0, 0, 2)", "cogiro/robot.toml",
         [(-0.05, 0.05), (-0.05, 0.05), (1.95, 2.05), (-d, d), (-d, d), (-d, d)]),
        ("cogiro, 0.1 m³ × 1°³ at (1.5, −1, 3)", "cogiro/robot.toml",
         [(1.45, 1.55), (-1.05, -0.95), (2.95, 3.05), (-d, d), (-d, d), (-d, d)]),
        ("thesis6 as designed (no tolerances, E = 1.15 MN), 4 mm³ × 0.04°³ at the WFW job's centre",
         "thesis6-design", around(0.002, 0.02)),
        ("thesis6 as designed, 2 cm³ × 0.2°³ at the WFW job's centre", "thesis6-design", around(0.01, 0.1)),
    ]
    lines = [
        "## Inverse model over pose boxes with catenary cables (issue 4, item 5)",
        "",
        "`Robot.catenary_box_model`: every weak cable configuration of the box with enclosures of forces, "
        "tensions, lengths to command and sags, valid at every pose and parameter value. Baseline: 1,000 "
        "exact inverse geometrico-static solves (`Robot.catenary_inverse`) at poses drawn in the box, "
        "nominal parameters: what a sampling check costs, with no guarantee. Over-estimation: enclosure "
        "width over the sampled range of the 1,000 solutions, in the configuration they fall in (median "
        "over the cables); CoGiRo is redundant (8 cables), so its enclosures cover every tension "
        "distribution and the solver samples one. thesis6 has six cables, all taut in these boxes: the "
        "parametric Krawczyk step (`cable/square_newton.rs`) contracts the LP enclosures there (its file "
        "gives no tension_max, so the LPs alone bound no tension); where that step is not proven over the "
        "whole box, the model is the hull of its halves' (angles first, up to 6 halvings: the default "
        "`halvings`). Sag: the enclosure of the largest distance to the chord over its sampled range.",
        "",
        "| box | model | configurations | 1,000 exact solves | ratio | L0 width / sampled | T_B width / sampled "
        "| sag width / sampled |",
        "|---|---|---|---|---|---|---|---|",
    ]
    rng = np.random.default_rng(5)
    for title, path, region in cases:
        robot = funis.Robot.from_file(thesis6_design() if path == "thesis6-design" else ROOT / "examples" / path)
        t = time.perf_counter()
        model = robot.catenary_box_model(region)
        model_s = time.perf_counter() - t
        lo, hi = np.array(region).T
        poses = rng.uniform(lo, hi, (1000, 6))
        t = time.perf_counter()
        eqs = [robot.catenary_inverse(p) for p in poses]
        solve_s = time.perf_counter() - t
        by_roles = {}
        for eq in eqs:
            by_roles.setdefault(tuple(eq.status), []).append(eq)
        roles, members = max(by_roles.items(), key=lambda kv: len(kv[1]))
        cfg = next(c for c in model.configurations if tuple(c.roles) == roles)
        l0 = np.array([e.unstretched_lengths for e in members])
        tb = np.array([e.tension_b for e in members])
        sag = np.array([e.max_distance_to_chord for e in members])
        ratio = lambda box, samples: float(np.median((box[:, 1] - box[:, 0]) / np.ptp(samples, axis=0)))
        lines.append(f"| {title} | {model_s * 1e3:.1f} ms | {len(model.configurations)} "
                     f"({model.excluded} excluded) | {solve_s * 1e3:.0f} ms | × {solve_s / model_s:.1f} | "
                     f"× {ratio(cfg.unstretched_length, l0):.1f} | × {ratio(cfg.end_tension, tb):.1f} | "
                     f"× {ratio(cfg.max_sag, sag):.1f} |")
    lines += ["", "### SEW of CoGiRo, segment and catenary cables", "",
              "`examples/cogiro/sew.toml` and `examples/cogiro/sew_catenary.toml` (same region and ε; the catenary "
              "SEW needs an existence proof per box: lengths ≤ length_max and tensions ≤ tension_max hold the "
              f"platform at every pose and parameter value). Each job run {SEW_RUNS} times, the two alternating "
              "(this machine's speed drifts by up to × 2 within minutes): the fastest run, and the range.", "",
              "| job | verdict | time: fastest [range] | boxes evaluated | inside volume |", "|---|---|---|---|---|"]
    names = ("cogiro/sew", "cogiro/sew_catenary")
    runs: dict[str, list] = {name: [] for name in names}
    for _ in range(SEW_RUNS):
        for name in names:
            runs[name].append(funis.analyze(ROOT / "examples" / f"{name}.toml"))
    times = {name: [a.time_s for a in runs[name]] for name in names}
    for name in names:
        a, t = runs[name][0], times[name]
        v = a.volumes
        lines.append(f"| `{name}.toml` | {a.verdict} | {min(t):.3f} s [{min(t):.3f}–{max(t):.3f}] | "
                     f"{a.counts['evaluated']:,} | {100 * v['inside'] / (v['total'] or 1.0):.2f} % |")
    fastest = {name: max(min(times[name]), 1e-9) for name in names}
    lines += ["", f"Ratio catenary / segment: × {fastest['cogiro/sew_catenary'] / fastest['cogiro/sew']:.1f} in time "
              "(fastest runs).", ""]
    return lines


#: Runs of each CoGiRo SEW job in the inverse-model section.
SEW_RUNS = 7

#: Position ε (m) of the distributed section's job: IPAnema 2's WCW near a minute on one thread.
DISTRIBUTED_EPS = 0.04


# Sections `--section` regenerates alone: their heading and how to make them.
SECTIONS = {
    "statics": ("## Statics jobs of the examples", lambda args: statics_jobs_benchmark(args.baseline)),
    "inverse-model": ("## Inverse model over pose boxes", lambda args: inverse_model_benchmark()),
    "distributed": ("## Distributed runs on Dask (issue 17)", lambda args: distributed_benchmark(DISTRIBUTED_EPS)),
    "generated": ("### Generated robots, the same ε on every dimension (m and rad)",
                  lambda args: random_robots_section(bench_inputs(), [1, 2, 3, 4], [0.4, 0.2], args.codac_budget)),
}


def bench_inputs() -> Path:
    """The folder of the files the benchmark writes for its runs."""
    folder = ROOT / "target" / "bench-inputs"
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="coarser cases only (a smoke run)")
    parser.add_argument("--budget", type=float, default=300.0, help="time budget per funis case (s)")
    parser.add_argument("--codac-budget", type=float, default=1500.0,
                        help="wall-time budget of each Codac run on the generated robots (s; at ε = 0.2 Codac "
                             "takes 90–780 s on this machine)")
    parser.add_argument("--out", default=str(ROOT / "docs" / "BENCHMARKS.md"))
    parser.add_argument("--baseline", metavar="PYTHON",
                        help="another funis install's Python interpreter: the statics jobs are also run with it")
    parser.add_argument("--section", choices=sorted(SECTIONS),
                        help="regenerate this section of --out alone (marked with its date), the others unchanged")
    args = parser.parse_args()
    if args.section:
        heading, make = SECTIONS[args.section]
        command = (f"python -m benchmarks.run --section {args.section}"
                   + (" --baseline PYTHON" if args.baseline else "")
                   + (f" --codac-budget {args.codac_budget:g}" if args.section == "generated" else ""))
        rewrite_section(Path(args.out), heading, make(args), command)
        return

    tmp = bench_inputs()
    cases = [  # (title, lmin, lmax, eps_pos, eps_deg)
        ("example limits 19.5–28.72 m, ε = 50 mm / 2°", 19.5, 28.72, 0.05, 2.0),
        ("limits 21–27 m (crossing the domain), ε = 0.4 m / 8°", 21.0, 27.0, 0.4, 8.0),
    ]
    if not args.quick:
        cases.append(("limits 21–27 m (crossing the domain), ε = 0.2 m / 4°", 21.0, 27.0, 0.2, 4.0))
    rows = []
    for title, lmin, lmax, ep, ed in cases:
        print(f"case: {title}", file=sys.stderr)
        nominal = run_funis(robot_file(tmp, lmin, lmax, False), ep, ed, args.budget)
        tolerant = run_funis(robot_file(tmp, lmin, lmax, True), ep, ed, args.budget)
        codac = in_child(run_codac, (lmin, lmax, ep, ed), args.budget)
        rows.append((title, nominal, tolerant, codac))

    print("case: generated robots against Codac", file=sys.stderr)
    generated = random_robots_section(tmp, [1, 2, 3, 4] if not args.quick else [2],
                                      [0.4, 0.2] if not args.quick else [0.4], args.codac_budget)
    print("case: CASPR's IPAnema 2 WCW benchmark", file=sys.stderr)
    caspr = caspr_wcw_benchmark(args.baseline)
    print("case: statics jobs", file=sys.stderr)
    statics = statics_jobs_benchmark(args.baseline)
    print("case: catenary", file=sys.stderr)
    catenary = catenary_benchmark()
    print("case: inverse model over pose boxes", file=sys.stderr)
    inverse_model = inverse_model_benchmark()
    print("case: synthesis", file=sys.stderr)
    synthesis = synthesis_benchmark()
    print("case: distributed runs", file=sys.stderr)
    distributed = distributed_benchmark(0.1 if args.quick else DISTRIBUTED_EPS)
    print("case: pavings larger than memory", file=sys.stderr)
    large = large_paving_section(ROOT / "target" / "bench-large", args.quick)
    print("case: a report of a large paving", file=sys.stderr)
    report = report_section(ROOT / "target" / "bench-report", args.quick)
    print("case: cables near an obstacle", file=sys.stderr)
    sheath = sheath_tightness_benchmark(tmp, args.baseline, n=150 if args.quick else 600)
    crit = criterion_results()
    lines = [
        "# Benchmarks",
        "",
        f"Measured {datetime.now(timezone.utc).strftime('%Y-%m-%d %H:%M UTC')} on {cpu_name()}, "
        f"{os.cpu_count()} cores, Python {platform.python_version()}, funis {funis.__version__}. "
        "Regenerate with `make bench`. Ratios are taken within one run of the script (these machines are noisy).",
        "",
        "## Geometric workspace of the thesis's 6-cable robot, large pose domain (SPEC 5.5)",
        "",
        "Pose box 6 m × 1.5 m × 6 m × 17° × 22° × 12° centred on U0 = (0, −1.25, −21 m, 7.5°, 0°, 5°); "
        "constraint: every cable's chord length within the limits (GW, eq. 5.7). Volumes are fractions of "
        "the pose box. funis: exhaustive paving, largest-first bisection, both cores. "
        "Codac 2.1: `sivia` on the same squared lengths (one thread), angles scaled so that its single ε "
        "equals funis's ε per dimension.",
        "",
    ]
    for title, nominal, tolerant, codac in rows:
        lines += [f"### {title}", "",
                  "| run | time | boxes | inside | outside | undetermined |",
                  "|---|---|---|---|---|---|",
                  fmt_case("funis, nominal geometry", nominal),
                  fmt_case("Codac `sivia`, nominal geometry", codac),
                  fmt_case("funis, with the tolerances (A ± 25 mm, B ± 12.5 mm)", tolerant),
                  ""]
        if codac is not None and nominal.get("status") == "complete" and codac.get("status") != "timed_out":
            undetermined = (f"undetermined volume × {codac['undetermined'] / nominal['undetermined']:.2f}"
                            if nominal["undetermined"] > 0 else "no undetermined volume in either")
            lines += [f"Ratio Codac / funis (nominal): time × {codac['time_s'] / max(nominal['time_s'], 1e-9):.1f}, "
                      f"boxes × {codac['boxes'] / max(nominal['boxes'], 1):.1f}, {undetermined}.", ""]
    lines += generated
    lines += caspr
    lines += statics
    lines += catenary
    lines += inverse_model
    lines += collision_section(crit)
    lines += sheath
    lines += synthesis
    lines += distributed
    lines += large
    lines += report
    lines += criterion_section(crit)
    lines.append("")
    Path(args.out).write_text("\n".join(lines))
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
