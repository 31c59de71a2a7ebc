"""The interference section of docs/BENCHMARKS.md: criterion's timings of the collision tests
side by side with the thesis's tables 4.3–4.8 and with coal; and the table of every criterion bench.

``python -m benchmarks.collision_tables`` rewrites these two sections of docs/BENCHMARKS.md alone,
from the results of the last `cargo bench -p funis` (run it first); ``benchmarks.run`` includes them.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from .large_paving import rewrite_section

ROOT = Path(__file__).resolve().parent.parent


def criterion_results() -> dict[str, float]:
    """Mean times (ns) of the criterion benches, if they were run."""
    out = {}
    base = ROOT / "target" / "criterion"
    for est in base.glob("**/new/estimates.json"):
        name = str(est.parent.parent.relative_to(base))
        out[name] = json.loads(est.read_text())["mean"]["point_estimate"]
    return out


#: The thesis's per-test figures (tables 4.5–4.8: mean time in µs, % decisive or None) per
#: (test, domain, obstacle); one 2009 Xeon E5520 core. Its per-leg tests (A_i/X, A_i/Ob, Plf, Ob/S)
#: are per cable, its large domain a paving of 6 m × 1.5 m × 6 m × 17° × 22° × 12° down to 50 mm × 2°.
THESIS = {
    ("A_i/X", "small", "far"): (1.81, 100), ("A_i/X", "small", "near"): (1.80, 100),
    ("A_i/X", "large", "far"): (1.79, 100), ("A_i/X", "large", "near"): (1.80, 100),
    ("A_i/Ob", "small", "far"): (1.26, 100), ("A_i/Ob", "small", "near"): (1.25, 100),
    ("A_i/Ob", "large", "far"): (1.25, 100), ("A_i/Ob", "large", "near"): (1.25, 100),
    ("Ob/X", "small", "far"): (1.29, 100), ("Ob/X", "small", "near"): (1.60, 100),
    ("Ob/X", "large", "far"): (1.81, 100), ("Ob/X", "large", "near"): (1.89, 100),
    ("Plf/{C_i+S_i}", "small", "far"): (260.1, 11.4), ("Plf/{C_i+S_i}", "small", "near"): (258.3, 44.0),
    ("Plf/{C_i+S_i}", "large", "far"): (57.6, 16.6), ("Plf/{C_i+S_i}", "large", "near"): (58.3, 32.1),
    ("Ob/{C_i}+Ob/{S_i}", "small", "far"): (23.4 + 14100, 94.6), ("Ob/{C_i}+Ob/{S_i}", "small", "near"): (11.3 + 13200, 56.3),
    ("Ob/{C_i}+Ob/{S_i}", "large", "far"): (4.23 + 2980, 83.3), ("Ob/{C_i}+Ob/{S_i}", "large", "near"): (9.77 + 13000, 65.9),
    ("Ob/Plf", "small", "far"): (30, None), ("Ob/Plf", "small", "near"): (30, None),
    ("Ob/Plf", "large", "far"): (40, None), ("Ob/Plf", "large", "near"): (2510, None),
    ("LLG (15 pairs)", "small", "far"): (5130, 100), ("LLG (15 pairs)", "small", "near"): (5100, 100),
    ("LLG (15 pairs)", "large", "far"): (5560, 49.5), ("LLG (15 pairs)", "large", "near"): (5470, 49.0),
}


def _time(us: float) -> str:
    if us >= 1e3:
        return f"{us / 1e3:.2f} ms"
    return f"{us:.1f} µs" if us >= 1 else f"{us * 1e3:.0f} ns"


def thesis_tables(crit: dict[str, float], decisive: dict[str, float]) -> list[str]:
    """Tables 4.5–4.8 of the thesis side by side with funis on the same kinds of tests."""
    # (thesis test, funis criterion bench, decisive key, what funis times) per domain and obstacle.
    tests = [
        ("A_i/X", "exit_points_{d}", "exit_points_{d}", "the 6 exit-point boxes against the pose box's positions"),
        ("A_i/Ob", "design_{d}_{w}", "design_{d}_{w}", "every design check: A_i/X, A_i/Ob and Ob/X together"),
        ("Ob/X", None, None, "(in the row above)"),
        ("Plf/{C_i+S_i}", "cable_platform_{d}", "cable_platform_{d}", "6 cables against the solo12 base"),
        ("Ob/{C_i}+Ob/{S_i}", "cable_obstacle_{d}_{w}", "cable_{d}_{w}", "6 cables against the dog"),
        ("Ob/Plf", "platform_obstacle_{d}_{w}", "{d}_{w}", "solo12 against the dog"),
        ("LLG (15 pairs)", "cable_cable_{d}", "cable_cable_{d}", "15 pairs"),
    ]
    lines = ["", "### Side by side with the thesis's tables 4.5–4.8", "",
             "The thesis's figures are its means (one 2009 Xeon E5520 core; per cable for its per-leg tests, "
             "while funis's are for all cables together), its large domain a paving down to 50 mm × 2° where funis "
             "uses fixed 0.5 m × 10° boxes: orders of magnitude, not ratios. Decisive: proven free or proven "
             "colliding. Totals are per pose box for every test together; the thesis's goal was < 1 ms per "
             "collision-free pose box.", "",
             "| test | domain, obstacle | thesis | thesis decisive | funis | funis decisive | funis times |",
             "|---|---|---|---|---|---|---|"]
    for d in ("small", "large"):
        for w in ("far", "near"):
            total = 0.0
            for name, bench, key, what in tests:
                t_us, t_dec = THESIS[(name, d, w)]
                cell, dec = "", ""
                if bench is not None:
                    ns = crit.get(f"collision_{bench.format(d=d, w=w)}_3375")
                    k = key.format(d=d, w=w)
                    if ns is None or k not in decisive:
                        continue
                    us = ns / 3375 / 1e3
                    total += us
                    cell, dec = _time(us), f"{100 * decisive[k]:.1f} %"
                lines.append(f"| {name} | {d}, {w} | {_time(t_us)} | {'' if t_dec is None else f'{t_dec:g} %'} | "
                             f"{cell} | {dec} | {what} |")
            lines.append(f"| **all tests** | {d}, {w} | | | **{_time(total)}** | | |")
    return lines


def build_table(crit: dict[str, float]) -> list[str]:
    """Thesis table 4.3 (static times) side by side with funis's mesh construction."""
    dog, solo = crit.get("collision_mesh_build_dog"), crit.get("collision_mesh_build_solo12")
    if dog is None or solo is None:
        return []
    return ["", "### Side by side with the thesis's table 4.3: static times", "",
            "funis: reading the STL file, validating the mesh (closed, oriented, no degenerate facet) and "
            "building parry's tree, per mesh. The thesis's obstacle tree (OBT) and overhead (OH) are for its "
            "scene, its sheath tree build (STB) per cable; funis builds no sheath tree (a sheath is its support "
            "function, evaluated per box, inside the cable tests' timings).", "",
            "| step | thesis (mean) | funis |", "|---|---|---|",
            f"| obstacle tree (OBT): the dog, 33 900 facets | 0.347 s | {dog / 1e9 * 1e3:.1f} ms |",
            f"| platform mesh: solo12, 5 472 facets | (in OH, 0.348 s) | {solo / 1e9 * 1e3:.1f} ms |",
            "| sheath tree build (STB), per cable | 19.8 µs | none built |"]


# Thesis table 4.4 (%): per domain, for λ and l_j, (lowest, highest) non-empty width, mean, std, emptied.
THESIS_CONTRACTION = {
    ("lambda", "small"): (0.03, 9.35, 3.71, 2.65, 7.00),
    ("lambda", "large"): (1.18, 13.1, 4.06, 1.54, 49.1),
    ("l_j", "small"): (0.0, 29.0, 7.71, 8.73, 36.3),
    ("l_j", "large"): (0.0, 31.3, 4.55, 7.78, 25.4),
}


def contraction_table(decisive: dict) -> list[str]:
    """Thesis table 4.4 (the 2B contraction of the pair square, cable/cable) side by side with funis."""
    if not all(f"contraction_{d}" in decisive for d in ("small", "large")):
        return []
    lines = ["", "### Side by side with the thesis's table 4.4: the 2B contraction of cable/cable", "",
             "Over the 15 pairs × 3 375 boxes per domain, the whole square (l ∈ [0, 1], λ ∈ [−1, 1]) contracted "
             "once: the share emptied (the pair proven apart by it alone), and for the others the final width of "
             "λ (of 2) and of l_j = l + λ (of 1), in % of the initial domain (smaller is better). The thesis "
             "contracts λ only (eq. 4.12–4.14) and reads l_j from its bisection of l_i and λ; funis contracts both "
             "ways on every axis. The thesis's emptied share for l_j is its bisection's.", "",
             "| parameter | domain | thesis: range | mean ± std | emptied | funis: range | mean ± std | emptied |",
             "|---|---|---|---|---|---|---|---|"]
    for name, label in (("lambda", "λ"), ("l_j", "l_j")):
        for d in ("small", "large"):
            lo, hi, mean, std, empty = THESIS_CONTRACTION[(name, d)]
            f = decisive[f"contraction_{d}"]
            st = f[name]
            if st["min"] is None:  # every square emptied
                funis = f"— | — | {100 * f['empty']:.1f} %"
            else:
                funis = (f"[{100 * st['min']:.2f} %, {100 * st['max']:.2f} %] | {100 * st['mean']:.2f} ± "
                         f"{100 * st['std']:.2f} % | {100 * f['empty']:.1f} %")
            lines.append(f"| {label} | {d} | [{lo:g} %, {hi:g} %] | {mean:g} ± {std:g} % | {empty:g} % | {funis} |")
    return lines


def collision_section(crit: dict[str, float]) -> list[str]:
    """Platform/obstacle interference after the thesis's evaluation, from the `collision` criterion
    bench and the decisive shares it writes."""
    decisive_file = ROOT / "target" / "criterion" / "collision_decisive.json"
    if not decisive_file.is_file():
        return []
    decisive = json.loads(decisive_file.read_text())
    lines = [
        "## Interference (issue 5, thesis evaluation of SPEC 5.5)",
        "",
        "Obstacle: the dog skin of dm-control 1.0.52 (33 900 facets); platform: the solo12 base of "
        "example-robot-data 6.0.0 (5 472 facets); 1 mm profile error on each. 3 375 pose boxes per case "
        "(centre offsets −1, −0.5, 0, 0.5, 1 m per axis × −10°, 0°, 10° per angle); small boxes 10 mm × 2°, "
        "large 0.5 m × 10°; obstacle far (+10 m in x) or near (0.5 m from the platform at the central pose). "
        "Decisive: proven free or proven colliding. The thesis measured 13–14 ms per pose box for its "
        "obstacle/sheath test and set a goal of 1 ms per collision-free box for all tests together "
        "(one 2009 Xeon core; not rerun here).",
        "",
        "| case | per pose box | decisive |",
        "|---|---|---|",
    ]
    for domain in ("small", "large"):
        for where in ("far", "near"):
            ns = crit.get(f"collision_platform_obstacle_{domain}_{where}_3375")
            if ns is None:
                continue
            lines.append(f"| {domain} boxes, obstacle {where} | {_time(ns / 3375 / 1e3)} | "
                         f"{100 * decisive[f'{domain}_{where}']:.1f} % |")
    lines += ["", "Cable/obstacle (straight cables of 2 mm radius, every tolerance of the thesis's robot: exit "
              "points in 50 mm cubes, attachment points in 25 mm cubes) on the thesis's 6-cable robot, the same "
              "3 375 offsets around its U0 = (0, −1.25, −21 m, 7.5°, 0°, 5°), the dog far (+10 m in x) or near "
              "(its nearest face 0.5 m beyond the attachment points along x). The thesis's obstacle/sheath test: "
              "13–14 ms per pose box.", "",
              "| case | per pose box (all 6 cables) | decisive |", "|---|---|---|"]
    for domain in ("small", "large"):
        for where in ("far", "near"):
            ns = crit.get(f"collision_cable_obstacle_{domain}_{where}_3375")
            key = f"cable_{domain}_{where}"
            if ns is None or key not in decisive:
                continue
            lines.append(f"| {domain} boxes, obstacle {where} | {_time(ns / 3375 / 1e3)} | "
                         f"{100 * decisive[key]:.1f} % |")
    for test, text, what in [
        ("cable_cable", "Cable/cable (thesis 4.5; the 15 pairs of the thesis's robot, 2 mm cable radius, every "
         "tolerance), the same 3 375 offsets around U0. The thesis measured 5.1 ms per pose box for its 15 pairs.",
         "15 pairs"),
        ("cable_platform", "Cable/platform (the thesis's platform/sheath test; its 6 cables against the solo12 base "
         "as platform mesh, 1 mm profile error, the first 2 cm of each cable from its attachment point not tested), "
         "the same 3 375 offsets around U0.", "all 6 cables"),
    ]:
        lines += ["", text, "", f"| case | per pose box ({what}) | decisive |", "|---|---|---|"]
        for domain in ("small", "large"):
            ns = crit.get(f"collision_{test}_{domain}_3375")
            key = f"{test}_{domain}"
            if ns is not None and key in decisive:
                lines.append(f"| {domain} boxes | {_time(ns / 3375 / 1e3)} | {100 * decisive[key]:.1f} % |")
    lines += build_table(crit)
    lines += thesis_tables(crit, decisive)
    lines += contraction_table(decisive)
    from .coal_comparison import compare

    rows = compare()
    lines += [
        "",
        "Against coal 3.0.3 (FCL's successor, not guaranteed) on the same poses of several mesh pairs, one "
        "thread each (`benchmarks/coal_comparison.py`): the far pair of the near case above and three pairs "
        "5 mm apart at the central pose (offsets ±10 mm, ±2°), two of them meshes of robot links and animal "
        "bones not used elsewhere, one generated. funis evaluates each pair's poses in one vectorised call "
        "(each a degenerate box, 1 mm profile error), coal is called once per pose from Python on objects "
        "built beforehand (its figures include Python's call overhead, about 1 µs). coal's collision query "
        "answers the same yes/no question without a guarantee; its distance query, the one the issue "
        "compares with, computes more.",
        "",
        "| pair | facets (platform, obstacle) | poses | funis per pose | coal collide | coal distance | funis / "
        "coal distance | funis / coal collide | funis free / colliding / undetermined | coal colliding | "
        "proven free where coal collides |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['name']} | {r['facets'][0]:,}, {r['facets'][1]:,} | {r['poses']:,} | {r['funis_us']:.1f} µs | "
            f"{r['coal_collide_us']:.1f} µs | {r['coal_distance_us']:.1f} µs | × {r['funis_us'] / r['coal_distance_us']:.2f} | "
            f"× {r['funis_us'] / r['coal_collide_us']:.2f} | {r['free']:,} / {r['colliding']:,} / {r['undetermined']:,} | "
            f"{r['coal_hits']:,} | {r['wrong_free']} |")
    lines += ["", "No pose is proven colliding where coal finds the meshes apart: "
              f"{sum(r['wrong_colliding'] for r in rows)} over every pair."]
    return lines + [""]


#: Items per iteration of the benches timed in loops (the others: one item).
PER_ITEM = {"interval_op/add": 2046, "interval_op/mul": 1023, "interval_op/sqr": 1024, "interval_op/sin": 1024,
            "catenary_forward_1000": 1000, "catenary_inverse_1000": 1000,
            "wcw_grid_ipanema2_zero_orientation_451": 451, "wcw_grid_ipanema2_caspr_orientation_451": 451,
            "rotation_box_rotate_6_points": 6, "rotation_box_rotate_natural_6_points": 6}


def criterion_section(crit: dict[str, float]) -> list[str]:
    """Every criterion bench's mean time, and per item where a bench times many (the collision
    benches: per pose box of their 3 375)."""
    if not crit:
        return []
    lines = ["## Criterion micro-benchmarks (`cargo bench -p funis`)", "",
             "| bench | mean time | per item |", "|---|---|---|"]
    for name, ns in sorted(crit.items()):
        n = PER_ITEM.get(name, 3375 if name.endswith("_3375") else None)
        item = "" if not n else f"{ns / n:.1f} ns each" if ns / n < 1e3 else f"{_time(ns / n / 1e3)} each"
        shown = f"{ns / 1e6:.2f} ms" if ns > 1e6 else f"{ns / 1e3:.2f} µs"
        lines.append(f"| `{name}` | {shown} | {item} |")
    return lines + ["", "Interval operations are measured in loops that also take hulls or sums of the results "
                    "(the per-operation figure includes that work)."]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=str(ROOT / "docs" / "BENCHMARKS.md"))
    args = parser.parse_args()
    crit = criterion_results()
    command = "python -m benchmarks.collision_tables"
    rewrite_section(Path(args.out), "## Interference (issue 5", collision_section(crit), command)
    rewrite_section(Path(args.out), "## Criterion micro-benchmarks", criterion_section(crit), command)


if __name__ == "__main__":
    main()
