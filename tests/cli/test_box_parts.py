"""Issue 17, item 1: a job that decides more boxes than its ``boxes_in_memory`` writes them to
Parquet parts as it runs. Its result is the one in memory (verdict, counts, counterexample, the
same boxes), the parts read without funis (pyarrow), ``funis plot`` draws the same picture from
them, and a folder never mixes the files of two runs."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import funis
import funis.plot
import matplotlib.image
import numpy as np
import pyarrow.parquet as pq
from funis.boxes import StoredBoxes

from tests.conftest import EXAMPLES, funis_command

JOB = EXAMPLES / "thesis6/sew_tolerances.toml"   # not certifiable: a counterexample among stored boxes


def _analyze(out: Path, *options: str) -> dict:
    run = subprocess.run([*funis_command(), "analyze", str(JOB), "--out", str(out), "--json", "--no-progress",
                          *options], capture_output=True, text=True, timeout=300)
    assert run.returncode == 1, run.stderr   # not valid
    return json.loads(run.stdout)


def _sorted(lo: np.ndarray, hi: np.ndarray, status: np.ndarray) -> np.ndarray:
    rows = np.column_stack([lo, hi, status])
    return rows[np.lexsort(rows.T[::-1])]


def test_a_paving_in_parts_is_the_paving_in_memory_and_reads_without_funis(tmp_path: Path) -> None:
    memory, parts = _analyze(tmp_path / "memory"), _analyze(tmp_path / "parts", "--boxes-in-memory", "500")
    for key in ("verdict", "status", "counts", "witness", "counterexample"):
        assert memory[key] == parts[key], key
    assert parts["verdict"] == "not_certifiable"
    assert len(parts["parts"]) >= 4 and "boxes_file" not in parts
    assert not (tmp_path / "parts" / "boxes.npz").exists()
    assert sum(p["inside"] + p["outside"] + p["undetermined"] for p in parts["parts"]) == 4096
    # pyarrow reads the folder as one table, as pandas and polars do.
    table = pq.read_table(tmp_path / "parts" / "boxes")
    bounds = lambda side: np.column_stack([table.column(f"{side}_{k}").to_numpy() for k in range(6)])
    npz = np.load(memory["boxes_file"])
    assert np.array_equal(_sorted(bounds("lo"), bounds("hi"), table.column("status").to_numpy()),
                          _sorted(npz["lo"], npz["hi"], npz["status"]))
    # The same picture from either.
    for axes in ("x,y", "z,roll"):
        images = [funis.plot.plot_paving(tmp_path / d, tmp_path / f"{d}-{axes}.png", axes=axes)
                  for d in ("memory", "parts")]
        a, b = (matplotlib.image.imread(i) for i in images)
        assert np.array_equal(a, b), axes


def test_the_python_api_reads_parts_a_part_at_a_time(tmp_path: Path) -> None:
    job = funis.Job.from_file(JOB).with_settings(output_dir=tmp_path, boxes_in_memory=300)
    result = funis.analyze(job)
    assert isinstance(result.boxes, StoredBoxes) and result.parts
    chunks = list(result.boxes.chunks())
    assert max(len(c) for c in chunks) < 300 + 256   # fewer than 300 held, and one batch (256) decided
    assert len(result.boxes) == sum(len(c) for c in chunks) == 4096
    assert result.margins == [] and result.diagnosis is None
    inside = result.boxes.select(lambda c: c.status == funis.analysis.UNDETERMINED)
    assert len(inside) == result.counts["undetermined"]
    in_memory = funis.analyze(funis.Job.from_file(JOB).with_settings(output_dir=tmp_path / "m"))
    assert np.array_equal(_sorted(result.boxes.lo, result.boxes.hi, result.boxes.status),
                          _sorted(in_memory.boxes.lo, in_memory.boxes.hi, in_memory.boxes.status))


def test_a_folder_holds_the_files_of_its_last_run_only(tmp_path: Path) -> None:
    _analyze(tmp_path, "--boxes-in-memory", "500")
    assert list((tmp_path / "boxes").glob("part-*.parquet"))
    _analyze(tmp_path)   # in memory: the parts of the run before are gone
    assert not list((tmp_path / "boxes").glob("*")) and (tmp_path / "boxes.npz").is_file()
    _analyze(tmp_path, "--boxes-in-memory", "500")   # in parts: the NPZ of the run before is gone
    assert not (tmp_path / "boxes.npz").exists()
    assert "boxes_dir" in json.loads((tmp_path / "result.json").read_text())
