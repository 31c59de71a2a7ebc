"""Issue 17: pavings larger than memory. The thesis robot's geometric workspace with length limits
crossing the pose domain (21–27 m, nominal geometry: the benchmark's crossing-limits case), run
by ``funis analyze`` in a child process whose peak memory (max RSS) is read from the kernel:

* at 0.1 m / 2°, all in memory (checkpointed once, at the end, as every run was before parts),
  then with its decided boxes in Parquet parts;
* at 50 mm / 2° to the end, in parts: boxes, time, peak memory, disk use.

``python -m benchmarks.large_paving [--quick]`` rewrites this section of docs/BENCHMARKS.md alone;
``benchmarks.run`` includes it.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HEADING = "## Pavings larger than memory (issue 17)"


def job_file(folder: Path, eps_position: float, eps_deg: float, boxes_in_memory: int, every_s: float) -> Path:
    robot = (ROOT / "examples/thesis6/robot.toml").read_text()
    for old, new in [("length_min = 19.5", "length_min = 21.0"), ("length_max = 28.72", "length_max = 27.0"),
                     ("exit_point_tolerance = 0.025", "exit_point_tolerance = 0.0"),
                     ("platform_point_tolerance = 0.0125", "platform_point_tolerance = 0.0")]:
        robot = robot.replace(old, new)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "robot.toml").write_text(robot)
    path = folder / "job.toml"
    path.write_text(f"""name = "thesis6-crossing"
robot = "robot.toml"
[workspace]
position = [[-3.0, 3.0], [-2.0, -0.5], [-24.0, -18.0]]
orientation_deg = [[-1.0, 16.0], [-11.0, 11.0], [-1.0, 11.0]]
[[constraint]]
kind = "cable_length"
[solver]
eps_position = {eps_position}
eps_orientation_deg = {eps_deg}
bisection = "largest-first"
traversal = "exhaustive"
margins = false
[output]
dir = "{folder / 'out'}"
checkpoint_every_s = {every_s}
boxes_in_memory = {boxes_in_memory}
""")
    return path


def disk_use(folder: Path) -> int:
    return sum(f.stat().st_size for f in folder.rglob("*") if f.is_file())


def run(job: Path) -> dict:
    """``funis analyze`` in a child process: its JSON result, wall time, CPU time and max RSS."""
    command = [sys.executable, "-c", "import sys, funis.cli; sys.exit(funis.cli.main())", "analyze", str(job),
               "--json", "--no-progress", "--threads", "2"]
    # Outputs to files, not pipes: the child must not block on a full pipe while it is waited for.
    with tempfile.TemporaryFile("w+") as stdout, tempfile.TemporaryFile("w+") as stderr:
        t = time.perf_counter()
        child = subprocess.Popen(command, stdout=stdout, stderr=stderr, text=True)
        _, status, usage = os.wait4(child.pid, 0)
        wall = time.perf_counter() - t
        stdout.seek(0)
        stderr.seek(0)
        out, err = stdout.read(), stderr.read()
    if os.waitstatus_to_exitcode(status) not in (0, 1):
        raise RuntimeError(f"funis analyze {job} failed: {err[-2000:]}")
    result = json.loads(out)
    out_dir = job.parent / "out"
    checkpoint = (out_dir / "checkpoint.json").stat().st_size
    return {"result": result, "wall_s": wall, "cpu_s": usage.ru_utime + usage.ru_stime,
            "peak_mb": usage.ru_maxrss / 1024, "results": disk_use(out_dir) - checkpoint, "checkpoint": checkpoint}


def large_paving_section(work: Path, quick: bool) -> list[str]:
    eps, deg, held = (0.2, 4.0, 1 << 16) if quick else (0.1, 2.0, 1 << 20)
    memory = run(job_file(work / "memory", eps, deg, 1 << 40, 1e9))
    parts = run(job_file(work / "parts", eps, deg, held, 30.0))
    final = [] if quick else [("50 mm / 2°, in parts", run(job_file(work / "large", 0.05, 2.0, held, 30.0)))]
    lines = [HEADING, "",
             "The thesis robot's geometric workspace with the length limits 21–27 m (crossing the pose domain; "
             "nominal geometry), the pose box of the sections above, `funis analyze` with 2 threads in a child "
             f"process (peak memory: its max RSS, Python included). In memory: every decided box kept (the "
             f"results in `boxes.npz`, the checkpoint the JSON of every box, written once at the end). In parts: "
             f"at most {held:,} decided boxes in memory, the others in Parquet parts (`boxes/`, each encoded and "
             f"written on a thread of its own beside the paver), a checkpoint at most every 30 s (the pending boxes "
             f"and the list of parts). Writing: the time the run waited for its checkpoints and parts "
             f"(`writing_s` of the result).", "",
             "| run | boxes decided | evaluated | time | CPU | writing | peak memory | results on disk | per box | "
             "checkpoint |", "|---|---|---|---|---|---|---|---|---|---|"]
    rows = [(f"{eps * 1000:.0f} mm / {deg:g}°, in memory", memory), (f"{eps * 1000:.0f} mm / {deg:g}°, in parts", parts),
            *final]
    for title, r in rows:
        c = r["result"]["counts"]
        decided = c["inside"] + c["outside"] + c["undetermined"]
        writing = r["result"]["writing_s"]
        lines.append(f"| {title} | {decided:,} | {c['evaluated']:,} | {r['wall_s']:.1f} s | {r['cpu_s']:.1f} s | "
                     f"{writing:.1f} s ({100 * writing / r['wall_s']:.1f} %) | {r['peak_mb']:,.0f} MB | "
                     f"{r['results'] / 1e6:,.0f} MB | {r['results'] / max(decided, 1):.1f} B | "
                     f"{r['checkpoint'] / 1e6:,.1f} MB ({r['checkpoint'] / max(decided, 1):.1f} B per box) |")
    same = all(memory["result"][k] == parts["result"][k] for k in ("verdict", "counts", "witness"))
    lines += ["", f"In parts against in memory at {eps * 1000:.0f} mm: time × {parts['wall_s'] / memory['wall_s']:.2f}, "
              f"peak memory × {parts['peak_mb'] / memory['peak_mb']:.2f}, the same verdict, counts and witness: "
              f"{'yes' if same else 'NO'}.", ""]
    return lines


def rewrite_section(path: Path, heading: str, lines: list[str], command: str) -> None:
    """Replace the section of ``path`` (a Markdown file) that starts at ``heading`` by ``lines``, or
    append them, marked as regenerated alone by ``command`` (its date is not the file's); print
    them."""
    when = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    while lines and not lines[-1]:
        lines = lines[:-1]
    lines = [*lines, "", f"*Regenerated alone on {when} (`{command}`); the other sections are from the date at "
             "the top.*", ""]
    text = path.read_text() if path.is_file() else ""
    section = "\n".join(lines)
    pattern = re.compile(re.escape(heading) + r".*?(?=\n## |\Z)", re.S)
    # The next heading stays one blank line below the section.
    text = pattern.sub(lambda _: section.rstrip("\n") + "\n", text) if pattern.search(text) else text.rstrip("\n") + "\n\n" + section
    path.write_text(text.rstrip("\n") + "\n")
    print(section)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="0.2 m / 4° only (a smoke run)")
    parser.add_argument("--out", default=str(ROOT / "docs" / "BENCHMARKS.md"))
    args = parser.parse_args()
    rewrite_section(Path(args.out), HEADING, large_paving_section(ROOT / "target" / "bench-large", args.quick),
                    "python -m benchmarks.large_paving")


if __name__ == "__main__":
    main()
