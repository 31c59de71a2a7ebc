"""``funis report`` (issue 18, items 2 and 3): a report of every bundled example's result, and
reports opened in headless Chromium as a person would see them — no console error, a drawn 3-D
canvas with the expected colours, the verdict in the summary."""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path

import funis
import numpy as np
import pytest
from funis._browser import CHROMIUM, Browser
from funis.plot import COLOURS
from funis.report import write_report

from .test_cli import run

needs_browser = pytest.mark.skipif(
    CHROMIUM is None, reason="no headless Chromium here: install Debian's `chromium` package (make's set-up does "
                             "where apt-get may run) to run the browser tests")


@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    with Browser() as b:
        yield b


def _analyse(job_file: Path, out: Path) -> None:
    """Run an example job of any kind with a small time budget (1 s) and save its result in ``out``."""
    if job_file.parent.name == "synthesis":
        job = funis.SynthesisJob.from_file(job_file).with_settings(max_time_s=1, output_dir=out)
        result = funis.synthesize(job)
        result.save(out / "synthesis.json", out / "design_boxes.npz", inputs=job.inputs())
    elif job_file.parent.name == "trajectory":
        tj = funis.TrajectoryJob.from_file(job_file).with_settings(max_time_s=1, output_dir=out)
        funis.check_trajectory(tj).save(out / "trajectory.json", inputs=tj.inputs())
    else:
        aj = funis.Job.from_file(job_file).with_settings(max_time_s=1, output_dir=out)
        funis.analyze(aj).save(out / "result.json", out / "boxes.npz", robot=aj.robot, inputs=aj.inputs())


def test_every_example_result_has_a_report(tmp_path) -> None:
    jobs = sorted(p for p in Path("examples").glob("*/*.toml") if "robot" not in p.name)
    for job_file in jobs:
        out = tmp_path / f"{job_file.parent.name}-{job_file.stem}"
        _analyse(job_file, out)
        page = write_report(out, out / "report.html").read_text()
        assert 'id="verdict"' in page and "Plotly.newPlot" in page, job_file
        # Offline: plotly.js is in the file, no script or style sheet is fetched (the browser test
        # also runs with every host name unresolvable).
        assert not re.search(r"<script[^>]+src=|<link[^>]+href=", page), job_file


def _share_near(image: np.ndarray, colour: str, tolerance: float = 0.06) -> float:
    rgb = np.array([int(colour[k:k + 2], 16) / 255 for k in (1, 3, 5)])
    return float(np.mean(np.all(np.abs(image - rgb) < tolerance, axis=-1)))


@needs_browser
@pytest.mark.parametrize("job", ["examples/trajectory/pillar_close.toml", "examples/obstacle/cables.toml",
                                 "examples/synthesis/planar.toml"])
def test_a_report_renders_in_a_browser(job: str, browser: Browser, tmp_path) -> None:
    out = tmp_path / "out"
    _analyse(Path(job), out)
    page = write_report(out, tmp_path / "report.html")
    visit = browser.visit(page)
    assert not visit.console_errors, visit.console_errors
    assert visit.errors_hidden, "the page reported an error"
    assert visit.drawn_s is not None, "the 3-D view did not finish drawing"
    expected = {"pillar_close": "INVALID", "cables": "VALID", "planar": "SOLUTIONS FOUND"}[Path(job).stem]
    assert visit.verdict == expected
    (tmp_path / "screenshot.png").write_bytes(visit.png)
    import matplotlib.image

    image = matplotlib.image.imread(tmp_path / "screenshot.png")[:, :, :3]
    # The 3-D canvas is drawn: below the summary, the picture is not blank and shows the status colours.
    canvas = image[image.shape[0] // 3:, : int(image.shape[1] * 0.75)]
    assert canvas.std() > 0.05, "blank canvas"
    assert _share_near(canvas, COLOURS[1]) > 1e-4, "no inside green in the 3-D view"
    if expected == "INVALID":
        assert _share_near(canvas, COLOURS[0]) > 1e-4, "no red for the failing part"


def test_report_errors_are_clear(tmp_path) -> None:
    p = run("report", str(tmp_path), "--out", str(tmp_path / "r.html"), check_code=2)
    assert "expected one result in the folder" in p.stderr and "Traceback" not in p.stderr
    (tmp_path / "result.json").write_text("{not json")
    p = run("report", str(tmp_path / "result.json"), "--out", str(tmp_path / "r.html"), check_code=2)
    assert "not a readable funis result" in p.stderr
    p = run("report", str(tmp_path / "result.json"), "--out", str(tmp_path / "r.txt"), check_code=2)
    assert ".html" in p.stderr


def test_a_report_of_a_paving_in_parts_reads_them(tmp_path) -> None:
    # A paving whose decided boxes went to Parquet parts (issue 17) is read a part at a time.
    job = funis.Job.from_file("examples/thesis6/sew.toml").with_settings(output_dir=tmp_path, boxes_in_memory=500)
    result = funis.analyze(job)
    assert result.parts, "the paving should be in parts"
    result.save(tmp_path / "result.json", tmp_path / "boxes.npz", robot=job.robot, inputs=job.inputs())
    page = write_report(tmp_path, tmp_path / "report.html").read_text()
    total = sum(result.counts[k] for k in ("inside", "outside", "undetermined"))
    assert f"{total:,} boxes aggregated" in page and f">{result.verdict.upper()}</h2>" in page
