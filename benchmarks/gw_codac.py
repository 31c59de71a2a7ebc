"""The geometric workspace (chord lengths within limits) by funis and by Codac 2's ``sivia``, on the
thesis's robot and on robots generated at random, so that the comparison does not rest on the
cases the benchmark was first written for.

Both run in a child process of their own, one thread each; times are that process's CPU time
around the paving call. Codac's ``sivia`` takes one ε for every dimension: on the random robots
funis gets the same ε on every dimension too (m and rad alike); on the thesis's robot the angles
are scaled for Codac instead (1 unit = ε_orientation / ε_position rad).
"""

from __future__ import annotations

import math
import multiprocessing as mp
import time
from pathlib import Path

import numpy as np

N_POSES = 4000  # poses sampled per random robot to place its length limits


def rotation(angles: np.ndarray) -> np.ndarray:
    """R = Rz(yaw)·Ry(pitch)·Rx(roll) of an (n, 3) array of angles: (n, 3, 3)."""
    f, t, p = angles[:, 0], angles[:, 1], angles[:, 2]
    cf, sf, ct, st, cp, sp = np.cos(f), np.sin(f), np.cos(t), np.sin(t), np.cos(p), np.sin(p)
    return np.stack([
        np.stack([cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf], -1),
        np.stack([sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf], -1),
        np.stack([-st, ct * sf, ct * cf], -1),
    ], -2)


def random_robot(seed: int) -> dict:
    """A robot of 6–8 cables on a random frame (exit points near its corners and edges), a random
    platform, random tolerances, a random pose box and length limits that cross it.

    The limits are the 25th percentile of the shortest chord and the 75th of the longest over poses
    sampled in the box (a float model, here), the same for every cable: both limits bind somewhere in
    the box, so the paving has a border to find.
    """
    rng = np.random.default_rng(seed)
    n = int(rng.integers(6, 9))
    half = rng.uniform([2.0, 2.0, 1.5], [6.0, 6.0, 4.0])
    corners = np.array([[sx, sy, sz] for sz in (-1, 1) for sx in (-1, 1) for sy in (-1, 1)], float)
    chosen = rng.choice(8, size=min(n, 8), replace=False)
    exits = corners[chosen] * half * rng.uniform(0.8, 1.0, (len(chosen), 3))
    exits += rng.normal(0.0, 0.1, exits.shape)
    size = rng.uniform(0.2, 0.6, 3)
    platform = rng.uniform(-1.0, 1.0, (n, 3)) * size
    centre = np.concatenate([rng.uniform(-0.3, 0.3, 3) * half, rng.uniform(-0.15, 0.15, 3)])
    radius = np.concatenate([rng.uniform(0.4, 1.0, 3) * half * 0.5, rng.uniform(0.2, 0.5, 3)])
    region = np.stack([centre - radius, centre + radius], -1)
    poses = rng.uniform(region[:, 0], region[:, 1], (N_POSES, 6))
    chords = poses[:, None, :3] + np.einsum("pij,cj->pci", rotation(poses[:, 3:]), platform) - exits[None]
    lengths = np.linalg.norm(chords, axis=-1)
    lmin = float(np.quantile(lengths.min(axis=1), 0.25))
    lmax = float(np.quantile(lengths.max(axis=1), 0.75))
    return {
        "seed": seed, "cables": n, "exit_points": exits.round(4).tolist(),
        "platform_points": platform.round(4).tolist(), "length_min": round(lmin, 4),
        "length_max": round(lmax, 4), "region": region.round(4).tolist(),
        "exit_tolerance": round(float(rng.uniform(0.0, 0.03)), 4),
        "platform_tolerance": round(float(rng.uniform(0.0, 0.015)), 4),
    }


def robot_text(robot: dict, tolerances: bool) -> str:
    """The robot file of a generated robot (with or without its tolerances)."""
    lines = [f'name = "random-{robot["seed"]}"', "", "[platform]", "mass = 10.0", "", "[cable_defaults]",
             f"length_min = {robot['length_min']}", f"length_max = {robot['length_max']}"]
    if tolerances:
        lines += [f"exit_point_tolerance = {robot['exit_tolerance']}",
                  f"platform_point_tolerance = {robot['platform_tolerance']}"]
    for a, b in zip(robot["exit_points"], robot["platform_points"], strict=True):
        lines += ["", "[[cable]]", f"exit_point = {list(a)}", f"platform_point = {list(b)}"]
    return "\n".join(lines) + "\n"


def funis_gw(robot_file: str, region: list, eps: list[float], threads: int = 1) -> dict:
    """funis's GW paving on ``threads`` threads; CPU and wall time of the call."""
    import funis

    t, w = time.process_time(), time.perf_counter()
    p = funis.pave(robot_file, "cable_length", region, eps=eps, threads=threads)
    cpu, wall = time.process_time() - t, time.perf_counter() - w
    v = p.volumes
    return {"time_s": cpu, "wall_s": wall, "status": p.status, "boxes": len(p.boxes),
            "inside": v["inside"] / v["total"], "outside": v["outside"] / v["total"],
            "undetermined": (v["undetermined"] + v["pending"]) / v["total"]}


def codac_gw(exits: list, platform: list, lmin: float, lmax: float, region: list, eps: float,
             angle_scale: float = 1.0) -> dict | None:
    """Codac's ``sivia`` on the squared chord lengths; angles are ``angle_scale`` rad per unit.
    CPU time of the call; None without codac."""
    try:
        import codac as cd
    except ImportError:
        return None
    x = cd.VectorVar(6)
    r, p, w = angle_scale * x[3], angle_scale * x[4], angle_scale * x[5]
    cr, sr, cp, sp, cw, sw = cd.cos(r), cd.sin(r), cd.cos(p), cd.sin(p), cd.cos(w), cd.sin(w)
    R = [[cw * cp, cw * sp * sr - sw * cr, cw * sp * cr + sw * sr],
         [sw * cp, sw * sp * sr + cw * cr, sw * sp * cr - cw * sr],
         [-sp, cp * sr, cp * cr]]
    exprs = []
    for a, b in zip(exits, platform, strict=True):
        c = [x[i] + R[i][0] * b[0] + R[i][1] * b[1] + R[i][2] * b[2] - a[i] for i in range(3)]
        exprs.append(cd.sqr(c[0]) + cd.sqr(c[1]) + cd.sqr(c[2]))
    f = cd.AnalyticFunction([x], cd.vec(*exprs))
    y = cd.IntervalVector([[lmin * lmin, lmax * lmax]] * len(exits))
    x0 = cd.IntervalVector([list(r) if i < 3 else [r[0] / angle_scale, r[1] / angle_scale]
                            for i, r in enumerate(region)])
    t = time.process_time()
    paving = cd.sivia(x0, f, y, eps)
    cpu = time.process_time() - t
    total = x0.volume()
    vol = lambda kind: sum(b.volume() for b in paving.boxes(getattr(cd.PavingInOut, kind))) / total
    return {"time_s": cpu, "boxes": len(paving.boxes(cd.PavingInOut.all)), "inside": vol("inner"),
            "outside": vol("outer_complem"), "undetermined": vol("bound")}


def in_children_at_once(function, args: tuple, n: int, timeout_s: float) -> list[dict]:
    """``function(*args)`` in ``n`` fresh processes started together (each its own run)."""
    with mp.get_context("spawn").Pool(n) as pool:
        jobs = [pool.apply_async(function, args) for _ in range(n)]
        return [job.get(timeout=timeout_s) for job in jobs]


def in_child(function, args: tuple, timeout_s: float) -> dict | None:
    """``function(*args)`` in a fresh process (one per run: no state shared between runs), stopped
    after ``timeout_s`` of wall time."""
    with mp.get_context("spawn").Pool(1) as pool:
        job = pool.apply_async(function, args)
        try:
            return job.get(timeout=timeout_s)
        except mp.TimeoutError:
            pool.terminate()
            return {"time_s": timeout_s, "status": "timed_out", "boxes": 0, "inside": math.nan,
                    "outside": math.nan, "undetermined": math.nan}


def random_robots_section(folder: Path, seeds: list[int], epsilons: list[float], timeout_s: float) -> list[str]:
    """funis and Codac on the GW of generated robots, same ε on every dimension, one thread each."""
    lines = [
        "### Generated robots, the same ε on every dimension (m and rad)",
        "",
        "Robots drawn by `benchmarks/gw_codac.py` (seeds below): 6–8 cables whose exit points lie near the "
        "corners of a random frame (half-sides 2–6 m × 2–6 m × 1.5–4 m), random platforms (half-sides "
        "0.2–0.6 m), random pose boxes (positions over 20–50 % of the frame, angles ±0.2–0.5 rad about a "
        "random orientation) and one pair of length limits crossing each box (quartiles of the sampled "
        "chords). Both tools one thread, CPU time of the paving call, each run in a fresh process; "
        f"Codac stopped after {timeout_s:.0f} s of wall time. funis with the nominal geometry (as Codac), "
        "and again with the robot's random tolerances.",
        "",
        "| robot | cables | ε | funis nominal: CPU, boxes, undetermined | Codac `sivia`: CPU, boxes, "
        "boundary | time ratio Codac / funis | undetermined funis / Codac | funis with tolerances: CPU, "
        "undetermined |",
        "|---|---|---|---|---|---|---|---|",
    ]
    ratios = []
    for seed in seeds:
        robot = random_robot(seed)
        paths = {}
        for tol in (False, True):
            paths[tol] = folder / f"random_{seed}_{'tol' if tol else 'nominal'}.toml"
            paths[tol].write_text(robot_text(robot, tol))
        for eps in epsilons:
            print(f"  random robot {seed}, ε = {eps}", flush=True)
            nominal = in_child(funis_gw, (str(paths[False]), robot["region"], [eps] * 6), timeout_s)
            tolerant = in_child(funis_gw, (str(paths[True]), robot["region"], [eps] * 6), timeout_s)
            codac = in_child(codac_gw, (robot["exit_points"], robot["platform_points"], robot["length_min"],
                                        robot["length_max"], robot["region"], eps), timeout_s)
            f = f"{nominal['time_s']:.3f} s, {nominal['boxes']:,}, {100 * nominal['undetermined']:.2f} %"
            tol = f"{tolerant['time_s']:.3f} s, {100 * tolerant['undetermined']:.2f} %"
            if codac is None:
                lines.append(f"| {seed} | {robot['cables']} | {eps} | {f} | not run (codac missing) | | | {tol} |")
                continue
            if codac.get("status") == "timed_out":
                c, ratio, und = f"not finished in {timeout_s:.0f} s", f"> {timeout_s / nominal['time_s']:.0f}", ""
            else:
                c = f"{codac['time_s']:.3f} s, {codac['boxes']:,}, {100 * codac['undetermined']:.2f} %"
                ratios.append(codac["time_s"] / max(nominal["time_s"], 1e-9))
                ratio = f"× {ratios[-1]:.1f}"
                und = f"× {nominal['undetermined'] / codac['undetermined']:.2f}" if codac["undetermined"] else ""
            lines.append(f"| {seed} | {robot['cables']} | {eps} | {f} | {c} | {ratio} | {und} | {tol} |")
    if ratios:
        lines += ["", f"Time ratio Codac / funis over the finished pairs: smallest × {min(ratios):.1f}, "
                  f"median × {float(np.median(ratios)):.1f}."]
    lines += ["", "Two threads against one, funis with the tolerances at the smallest ε, and robot 1 at ε = 0.12 (the "
              "longest paving of the set); wall and CPU time, each run in a fresh process. The last column is what "
              "this machine gives two independent programs: the same one-thread run twice at once, in two "
              "processes, against once alone (throughput, 2 × alone / the slower of the two; no shared state, so "
              "it bounds what two threads of one run can reach here):", "",
              "| robot | ε | 1 thread: wall, CPU | 2 threads: wall, CPU | wall-time speed-up | same boxes | "
              "two 1-thread processes at once: walls, throughput |",
              "|---|---|---|---|---|---|---|"]
    for seed, eps in [(seed, min(epsilons)) for seed in seeds] + ([(1, 0.12)] if 1 in seeds else []):
        robot = random_robot(seed)
        path = str(folder / f"random_{seed}_tol.toml")
        one = in_child(funis_gw, (path, robot["region"], [eps] * 6, 1), timeout_s * 5)
        two = in_child(funis_gw, (path, robot["region"], [eps] * 6, 2), timeout_s * 5)
        pair = in_children_at_once(funis_gw, (path, robot["region"], [eps] * 6, 1), 2, timeout_s * 5)
        walls = [r["wall_s"] for r in pair]
        lines.append(f"| {seed} | {eps} | {one['wall_s']:.2f} s, {one['time_s']:.2f} s | {two['wall_s']:.2f} s, "
                     f"{two['time_s']:.2f} s | × {one['wall_s'] / two['wall_s']:.2f} | "
                     f"{'yes' if (one['boxes'], one['inside']) == (two['boxes'], two['inside']) else 'NO'} | "
                     f"{walls[0]:.2f} s, {walls[1]:.2f} s, × {2 * one['wall_s'] / max(walls):.2f} |")
    return lines + [""]
