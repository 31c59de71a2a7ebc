"""Issue 18: the report of a paving of 10⁶ boxes or more — its size, the time `funis report` takes,
and the time headless Chromium takes to draw it. The paving: the thesis robot's geometric workspace
with the length limits crossing the pose domain (the crossing-limits case), its decided boxes in
Parquet parts (the report reads them a part at a time).

``python -m benchmarks.report_size`` rewrites this section of docs/BENCHMARKS.md alone;
``benchmarks.run`` includes it.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

import plotly.offline
from funis._browser import CHROMIUM, Browser

from .large_paving import job_file, rewrite_section, run

ROOT = Path(__file__).resolve().parent.parent
HEADING = "## A report of a paving of 10⁶ boxes (issue 18)"


def browse(page: Path) -> tuple[float, float | None, bool]:
    """Open the page in a fresh headless Chromium driven through its DevTools protocol (real time,
    no virtual clock): the wall time from the navigation to the end of the page's drawing, the
    drawing time the page measured itself (s), and whether it showed no error."""
    with Browser() as browser:
        v = browser.visit(page, screenshot=False)
    return v.wall_s, v.drawn_s, v.errors_hidden and not v.console_errors


RUNS = 3
BARE = """<!DOCTYPE html><html><head><meta charset="utf-8"><script>PLOTLY</script></head><body>
<div id="errors" hidden></div><div id="scene"></div><script>
const t0 = performance.now();
Plotly.newPlot("scene", [{type: "scatter3d", mode: "markers", x: [0, 1], y: [0, 1], z: [0, 1]}], {height: 720})
  .then(() => { document.body.dataset.renderedMs = (performance.now() - t0).toFixed(0); });
</script></body></html>"""


def timing(runs: list[tuple[float, float | None, bool]]) -> str:
    """Median and range of the wall times and of the drawing times."""
    walls = sorted(r[0] for r in runs)
    drawn = sorted(r[1] for r in runs if r[1] is not None)
    if len(drawn) < len(runs):
        return f"{statistics.median(walls):.1f} s, did not finish ({len(runs) - len(drawn)} of {len(runs)})"
    return (f"{statistics.median(walls):.1f} s [{walls[0]:.1f}–{walls[-1]:.1f}], "
            f"{statistics.median(drawn):.1f} s [{drawn[0]:.1f}–{drawn[-1]:.1f}]")


def report_section(work: Path, quick: bool) -> list[str]:
    eps, deg = (0.2, 4.0) if quick else (0.1, 4.0)
    job = job_file(work, eps, deg, 1 << 18, 30.0)
    paving = run(job)
    c = paving["result"]["counts"]
    decided = c["inside"] + c["outside"] + c["undetermined"]
    out, page = job.parent / "out", job.parent / "report.html"
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import sys, funis.cli; sys.exit(funis.cli.main())", "report", str(out),
                    "--out", str(page)], check=True, capture_output=True)
    writing = time.perf_counter() - t
    size = page.stat().st_size
    lines = [HEADING, "",
             f"The crossing-limits case of the sections above at {eps * 1000:.0f} mm / {deg:g}° (nominal geometry), "
             f"`funis analyze` with its decided boxes in Parquet parts (2¹⁸ held in memory), then `funis report` "
             "on its output folder, then the page in headless Chromium (SwiftShader's software WebGL; Debian's "
             "`chromium`, a 1400 × 1200 viewport, driven through its DevTools protocol in real time): the wall time "
             "from the navigation to "
             "the end of the drawing, and the drawing time the page measures itself (from its script's start to "
             "the end of `Plotly.newPlot`). "
             "The report aggregates the boxes into at most 40³ cells of the position space and draws the cells "
             "bordering another status; plotly.js (about 4.8 MB) is embedded.", "",
             "| boxes decided | paving | `funis report` | report size | Chromium: wall, drawing | bare plotly 3-D page: "
             "wall, drawing | page errors |",
             "|---|---|---|---|---|---|---|"]
    if CHROMIUM is None:
        browser, bare, errors = "no Chromium here", "", ""
    else:
        runs = [browse(page) for _ in range(RUNS)]
        bare_page = job.parent / "bare.html"
        bare_page.write_text(BARE.replace("PLOTLY", plotly.offline.get_plotlyjs()))
        bare_runs = [browse(bare_page) for _ in range(RUNS)]
        browser, bare = timing(runs), timing(bare_runs)
        errors = "none" if all(r[2] for r in runs) else "YES"
    lines += [f"| {decided:,} | {paving['wall_s']:.1f} s | {writing:.1f} s | {size / 1e6:.1f} MB | {browser} | {bare} | "
              f"{errors} |", "",
              f"Chromium times: median of {RUNS} loads (each in a fresh browser), the range in brackets. The bare page "
              "is plotly.js and one 3-D scatter of two points, loaded the same way in the same run: what any plotly "
              "3-D page costs here (software WebGL). Goals (issue 18): under 20 MB, drawn in under 5 s.", ""]
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="0.2 m / 4° (a smoke run)")
    parser.add_argument("--out", default=str(ROOT / "docs" / "BENCHMARKS.md"))
    args = parser.parse_args()
    rewrite_section(Path(args.out), HEADING, report_section(ROOT / "target" / "bench-report", args.quick),
                    "python -m benchmarks.report_size")

if __name__ == "__main__":
    main()
