"""Distributed runs (issue 17): one job locally (rayon, 1 and 2 threads) and on local Dask clusters of
1 and 2 single-threaded worker processes (loopback), with the cost of the distributed path."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

import funis
import numpy as np
from funis.distributed import DaskEvaluator, cluster

ROOT = Path(__file__).resolve().parent.parent
JOB = ROOT / "examples" / "ipanema2" / "wcw.toml"


def _same(a: Any, b: Any) -> bool:
    sa, sb = a.summary(), b.summary()
    return all(sa[k] == sb[k] for k in ("verdict", "counts", "volumes", "witness")) and all(
        np.array_equal(getattr(a.boxes, k), getattr(b.boxes, k)) for k in ("lo", "hi", "status"))


def _run(job: funis.Job, out: Path, threads: int, evaluator: DaskEvaluator | None) -> tuple[Any, float, float]:
    job = job.with_settings(output_dir=out)
    wall, cpu = time.perf_counter(), time.process_time()
    native = funis._core.run_analysis(job._native, None, False, threads, None, evaluator)
    return funis.Analysis._from_native(native), time.perf_counter() - wall, time.process_time() - cpu


def distributed_benchmark(eps_position: float = 0.05) -> list[str]:
    job = funis.Job.from_file(JOB).with_settings(eps_position=eps_position, margins=False, counterexamples=0)
    rows: list[tuple[str, Any, float, float, DaskEvaluator | None]] = []
    with tempfile.TemporaryDirectory() as tmp:
        for threads in (1, 2):
            result, wall, cpu = _run(job, Path(tmp) / f"t{threads}", threads, None)
            rows.append((f"local, {threads} thread{'s' if threads > 1 else ''} (rayon)", result, wall, cpu, None))
        for workers in (1, 2):
            with cluster(workers=workers) as client:
                evaluator = DaskEvaluator(client)
                result, wall, cpu = _run(job, Path(tmp) / f"w{workers}", 1, evaluator)
            rows.append((f"Dask LocalCluster, {workers} single-threaded worker{'s' if workers > 1 else ''}",
                         result, wall, cpu, evaluator))
    local, one = rows[0], rows[2]
    boxes = local[1].counts["evaluated"]
    lines = ["## Distributed runs on Dask (issue 17)", "",
             f"`examples/ipanema2/wcw.toml` at ε = {eps_position} m (margins and counterexample search off: the "
             "paving alone), run locally and on `dask.distributed.LocalCluster`s of single-threaded worker "
             "processes on loopback, started for the run (start-up not timed). The client's paver owns the "
             "frontier and applies outcomes in batch order; a worker evaluates a chunk of a batch and "
             f"descendants of its boxes ahead ({DaskEvaluator(None).expand} evaluations per box sent), which the "
             "client keeps for the batches it takes next. CPU: the client process's (the workers' is not "
             "counted). Same result: boxes, verdict, witness, counts and volumes equal to the 1-thread local "
             "run's.", "",
             "| run | wall time | client CPU | boxes per second | round trips | tasks | boxes sent | outcomes kept ahead | same result |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, result, wall, cpu, ev in rows:
        trips = (f"{ev.round_trips:,} | {ev.tasks:,} | {ev.sent:,} | {ev.kept_hits:,}" if ev is not None
                 else " | | | ")
        lines.append(f"| {name} | {wall:.2f} s | {cpu:.2f} s | {result.counts['evaluated'] / wall:,.0f} | "
                     f"{trips} | {'yes' if _same(local[1], result) else '**no**'} |")
    two = rows[3]
    assert one[4] is not None and two[4] is not None
    overhead = (one[2] - local[2]) / boxes
    per_task = (one[2] - local[2]) / max(one[4].tasks, 1)
    lines += ["", f"{boxes:,} boxes. Two workers against one: × {one[2] / two[2]:.2f} in wall time (goal ≥ 1.8); "
              f"two local threads against one: × {local[2] / rows[1][2]:.2f}. The distributed path on one worker "
              f"costs {overhead * 1e6:+.1f} µs per box over the local path's {local[2] / boxes * 1e6:.1f} µs "
              f"({overhead / (local[2] / boxes) * 100:+.1f} %; goal ≤ 10 %), {per_task * 1e3:.1f} ms per task.", ""]
    return lines


if __name__ == "__main__":
    import sys
    print("\n".join(distributed_benchmark(float(sys.argv[1]) if len(sys.argv) > 1 else 0.05)))
