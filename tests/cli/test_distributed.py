"""Issue 17: analyses and pavings on a real Dask cluster (a scheduler and worker processes started
here, on loopback) give the local run's result — same boxes, verdict, witness and counts — whatever
the number of workers and chunks, a worker killed mid-run, or a client killed with SIGKILL and
resumed from its checkpoint."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import funis
import numpy as np
import pytest
from funis.distributed import DaskEvaluator, cluster
from funis.errors import DistributedError

from tests.conftest import EXAMPLES, funis_command

pytest.importorskip("dask.distributed")


@pytest.fixture(scope="module")
def client() -> Iterator[Any]:
    with cluster(workers=2) as c:
        yield c


def _same(a: funis.Analysis, b: funis.Analysis) -> None:
    sa, sb = a.summary(), b.summary()
    for key in ("verdict", "status", "counts", "volumes", "witness", "counterexample"):
        assert sa.get(key) == sb.get(key), key
    for key in ("lo", "hi", "status", "constraint"):
        assert np.array_equal(getattr(a.boxes, key), getattr(b.boxes, key)), key
    assert a.margins == b.margins and a.inside_margins.keys() == b.inside_margins.keys()
    for key, m in a.inside_margins.items():
        assert np.array_equal(m, b.inside_margins[key], equal_nan=True), key


def _job(name: str, out: Path, **settings: Any) -> funis.Job:
    return funis.Job.from_file(EXAMPLES / name).with_settings(output_dir=out, **settings)


@pytest.mark.parametrize("name, settings", [
    ("thesis6/sew.toml", {}),                                   # undetermined: not certifiable search, margins
    ("ipanema2/wcw.toml", {"traversal": "certify"}),            # a witness
    ("cogiro/wfw.toml", {"max_boxes": 600, "margins": False}),  # stopped by a budget
    ("thesis6/sew_tolerances.toml", {"boxes_in_memory": 500}),  # decided boxes in Parquet parts
])
def test_analyses_on_a_cluster_are_the_local_ones(client: Any, tmp_path: Path, name: str,
                                                   settings: dict[str, Any]) -> None:
    local = funis.analyze(_job(name, tmp_path / "local", **settings), threads=1)
    remote = funis.analyze(_job(name, tmp_path / "dask", **settings), client=client)
    _same(local, remote)
    assert local.counts["evaluated"] > 1


def test_chunks_and_expansion_change_the_cost_not_the_paving(client: Any, tmp_path: Path) -> None:
    job = _job("thesis6/sew.toml", tmp_path / "a", margins=False, counterexamples=0)
    local = funis.analyze(job, threads=2)
    for chunks, expand, ahead in ((1, 1, 0), (3, 5, 0), (1, 1, 300), (8, 64, 1024)):
        ev = DaskEvaluator(client, chunks_per_worker=chunks, expand=expand, ahead=ahead)
        native = funis._core.run_analysis(job._native, None, False, 1, None, ev)
        _same(local, funis.Analysis._from_native(native))
        assert ev.sent + ev.kept_hits >= local.counts["evaluated"]
        if ahead == 0:
            assert (ev.kept_hits > 0) == (expand > 1)


class _RecordingEvaluator(DaskEvaluator):
    """Lets the oldest submission finish before the dispatcher asks what is finished (so that answers
    are taken early on every batch, whatever this machine's speed), checks that what
    :meth:`finished` lists is answered, and records it."""

    def __init__(self, client: Any, **settings: Any) -> None:
        super().__init__(client, **settings)
        self.taken: list[int] = []

    def finished(self) -> list[int]:
        from dask.distributed import wait

        if self._submitted:
            wait(next(iter(self._submitted.values())))
        done = super().finished()
        assert all(f.done() for n in done for f in self._submitted[n])
        self.taken += done
        return done


def test_answers_already_in_are_taken_without_waiting(client: Any, tmp_path: Path) -> None:
    job = _job("ipanema2/wcw.toml", tmp_path / "a", margins=False, counterexamples=0, eps_position=0.2)
    ev = _RecordingEvaluator(client, expand=4, ahead=256)
    native = funis._core.run_analysis(job._native, None, False, 1, None, ev)
    _same(funis.analyze(job, threads=2), funis.Analysis._from_native(native))
    assert ev.taken


def test_a_paving_on_a_cluster_is_the_local_one(client: Any) -> None:
    args = (EXAMPLES / "thesis6/robot.toml", "cable_length",
            [(-4, 4), (-4, 4), (-26, -16), (0, 0.2), (-0.1, 0.1), (0, 0.1)], [0.5, 0.1])
    local = funis.pave(*args, threads=1)
    _same(local, funis.pave(*args, client=client))
    assert local.counts["evaluated"] > 10_000


def test_a_synthesis_on_a_cluster_is_the_local_one(client: Any, tmp_path: Path) -> None:
    job = funis.SynthesisJob.from_file(EXAMPLES / "synthesis/planar.toml")
    local = funis.synthesize(job.with_settings(output_dir=tmp_path / "local"), threads=1)
    remote = funis.synthesize(job.with_settings(output_dir=tmp_path / "dask"), client=client)
    sa, sb = local.summary(), remote.summary()
    for key in ("status", "counts", "volumes", "rejected_volume_by_constraint", "not_certifiable", "nodes"):
        assert sa[key] == sb[key], key
    for a, b in zip(sa["steps"], sb["steps"], strict=True):   # all but their times
        assert {k: v for k, v in a.items() if k != "elapsed_s"} == {k: v for k, v in b.items() if k != "elapsed_s"}
    assert local.state["rejected"] == remote.state["rejected"]
    evaluator = DaskEvaluator(client)   # the design boxes did go to the workers
    native = funis._core.run_synthesis(job.with_settings(output_dir=tmp_path / "n")._native, evaluate=evaluator)
    assert evaluator.tasks == sum(s["analyses"] for s in sa["steps"])
    assert native.volumes()[0] == remote.volumes["solution"]
    for key in ("lo", "hi", "status", "constraint"):
        assert np.array_equal(getattr(local.boxes, key), getattr(remote.boxes, key)), key
    assert local.volumes["solution"] > 0


class _KillingEvaluator(DaskEvaluator):
    """Kills a worker process (SIGKILL) the first time the run waits for tasks once ``after`` tasks were
    sent: mid-run, with tasks in flight, whatever this machine's speed."""

    def __init__(self, client: Any, pid: int, after: int, **settings: Any) -> None:
        super().__init__(client, **settings)
        self._pid, self._after, self.killed = pid, after, False

    def _gathered(self, futures: list[Any]) -> list[bytes]:
        if not self.killed and self.tasks >= self._after:
            os.kill(self._pid, signal.SIGKILL)
            self.killed = True
        return super()._gathered(futures)


def test_a_worker_killed_mid_run_changes_nothing(tmp_path: Path) -> None:
    job = _job("ipanema2/wcw.toml", tmp_path / "local", margins=False, counterexamples=0, eps_position=0.2)
    local = funis.analyze(job, threads=2)
    with cluster(workers=2) as c:
        pids: dict[str, int] = c.run(os.getpid)
        ev = _KillingEvaluator(c, next(iter(pids.values())), 6, chunks_per_worker=2, expand=4)
        native = funis._core.run_analysis(job.with_settings(output_dir=tmp_path / "dask")._native, None, False, 1,
                                          None, ev)
        assert ev.killed, "the run ended before the worker was killed"
        assert set(c.run(os.getpid).values()) != set(pids.values())    # the nanny started another one
    _same(local, funis.Analysis._from_native(native))


def test_a_worker_killed_mid_synthesis_changes_nothing(tmp_path: Path) -> None:
    job = funis.SynthesisJob.from_file(EXAMPLES / "synthesis/planar.toml")
    local = funis.synthesize(job.with_settings(output_dir=tmp_path / "local"), threads=1)
    with cluster(workers=2) as c:
        pids: dict[str, int] = c.run(os.getpid)
        ev = _KillingEvaluator(c, next(iter(pids.values())), 9)    # in the second batch of design boxes
        native = funis._core.run_synthesis(job.with_settings(output_dir=tmp_path / "dask")._native, evaluate=ev)
        assert ev.killed, "the run ended before the worker was killed"
    for a, b in zip(native.boxes(), (local.boxes.lo, local.boxes.hi, local.boxes.status, local.boxes.constraint),
                    strict=True):
        assert np.array_equal(a, b)
    assert native.volumes()[0] == local.volumes["solution"]


def _job_file(tmp_path: Path) -> Path:
    """IPAnema 2's WCW at 0.2 m with a checkpoint every 0.2 s, results under tmp_path."""
    text = (EXAMPLES / "ipanema2/wcw.toml").read_text()
    text = text.replace('robot = "robot.toml"', f'robot = "{EXAMPLES / "ipanema2/robot.toml"}"')
    text = text.replace("eps_position = 0.1", "eps_position = 0.2")
    text = text.split("[output]")[0] + f'[output]\ndir = "{tmp_path / "out"}"\ncheckpoint_every_s = 0.2\n'
    path = tmp_path / "wcw.toml"
    path.write_text(text)
    return path


def _rows(result: dict[str, Any]) -> np.ndarray:
    """The boxes of a result (its NPZ or its Parquet parts), one row each (bounds, status,
    constraint), sorted: the same rows whatever the order of the boxes in the files."""
    if "boxes_dir" in result:
        boxes = funis.analysis.load_boxes(Path(result["boxes_dir"]).parent)["stored"]
        lo, hi, status, constraint = boxes.lo, boxes.hi, boxes.status, boxes.constraint
    else:
        data = np.load(result["boxes_file"])
        lo, hi, status, constraint = data["lo"], data["hi"], data["status"], data["constraint"]
    rows = np.column_stack([lo, hi, status, constraint])
    return rows[np.lexsort(rows.T[::-1])]


@pytest.mark.parametrize("where", [["--workers", "2"], ["--threads", "2"], ["--boxes-in-memory", "1500"]],
                         ids=["on a cluster", "locally", "locally, boxes in parts"])
def test_a_client_killed_with_sigkill_resumes_from_its_checkpoint(tmp_path: Path, where: list[str]) -> None:
    job = _job_file(tmp_path)
    analyze = [*funis_command(), "analyze", str(job), "--json", "--no-progress", "--no-margins",
               "--counterexamples", "0"]
    checkpoint = tmp_path / "out" / "checkpoint.json"
    run = subprocess.Popen([*analyze, *where], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        # Killed once a checkpoint has boxes decided (and, with parts, parts written).
        wanted = "stored" if "--boxes-in-memory" in where else "evaluated"
        while not (checkpoint.is_file() and json.loads(checkpoint.read_text())["body"]["paving"].get(wanted)):
            assert run.poll() is None, "the run ended before a checkpoint was written"
            assert time.monotonic() < deadline
            time.sleep(0.1)
    finally:
        os.killpg(run.pid, signal.SIGKILL)    # the client (and its cluster), at once
        run.wait()
    at_kill = json.loads(checkpoint.read_text())["body"]["paving"]
    assert at_kill["pending"], "killed mid-run"
    resumed = subprocess.run([*analyze, *where, "--resume"], capture_output=True, text=True, timeout=300)
    assert resumed.returncode in (0, 1), resumed.stderr
    whole = subprocess.run([*analyze, "--threads", "1", "--out", str(tmp_path / "whole")], capture_output=True,
                           text=True, timeout=300)
    assert whole.returncode in (0, 1), whole.stderr
    a, b = json.loads(resumed.stdout), json.loads(whole.stdout)
    for key in ("verdict", "status", "counts", "witness"):
        assert a[key] == b[key], key
    assert a["volumes"] == pytest.approx(b["volumes"], rel=1e-12)
    assert ("parts" in a) == ("--boxes-in-memory" in where)
    if "parts" in a:
        assert at_kill.get("stored"), "the run was killed once it had parts"
        assert np.array_equal(_rows(a), _rows(b))
    else:
        x, y = np.load(a["boxes_file"]), np.load(b["boxes_file"])
        for key in ("lo", "hi", "status", "constraint"):
            assert np.array_equal(x[key], y[key]), key


def test_an_unreachable_scheduler_is_an_error_not_a_hang(tmp_path: Path) -> None:
    started = time.monotonic()
    with pytest.raises(DistributedError, match="cannot reach the Dask scheduler"):
        with cluster(scheduler="tcp://127.0.0.1:9", timeout_s=2):
            pass
    assert time.monotonic() - started < 60
    r = subprocess.run([*funis_command(), "analyze", str(EXAMPLES / "thesis6/sew.toml"), "--out", str(tmp_path),
                        "--scheduler", "tcp://127.0.0.1:9"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "cannot reach the Dask scheduler" in r.stderr and "Traceback" not in r.stderr


class _FailingCluster:
    """A transport whose fourth wait fails, as a lost connection would (boxes evaluated here)."""

    expand, max_kept, ahead = 1, 0, 0

    def __init__(self) -> None:
        self.submitted: dict[int, tuple[bytes, list[bytes]]] = {}
        self.waits = 0

    def chunks(self) -> int:
        return 2

    def submit(self, payload: bytes, chunks: list[bytes], expand: int, urgent: bool) -> int:
        self.submitted[len(self.submitted)] = (payload, chunks)
        return len(self.submitted) - 1

    def finished(self) -> list[int]:
        return []

    def wait(self, submission: int) -> list[bytes]:
        self.waits += 1
        if self.waits == 4:
            raise ConnectionError("the scheduler went away")
        payload, chunks = self.submitted.pop(submission)
        return [funis.distributed.evaluate_on_worker(payload, c) for c in chunks]


def test_a_failed_cluster_checkpoints_the_paving_and_says_so(tmp_path: Path) -> None:
    job = _job("thesis6/sew.toml", tmp_path / "out", margins=False, counterexamples=0)
    with pytest.raises(DistributedError, match="the scheduler went away"):
        funis._core.run_analysis(job._native, None, False, 1, None, _FailingCluster())
    assert job.checkpoint is not None and job.checkpoint.is_file()
    resumed = funis.analyze(job, threads=1, resume=True)
    _same(funis.analyze(_job("thesis6/sew.toml", tmp_path / "whole", margins=False, counterexamples=0),
                        threads=1), resumed)


def test_a_cluster_without_workers_is_an_error_not_a_hang() -> None:
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=0, processes=False, dashboard_address=":0") as empty, Client(empty) as c:
        ev = DaskEvaluator(c, no_worker_timeout_s=1)
        with pytest.raises(DistributedError, match="no worker"):
            ev.chunks()
        with pytest.raises(DistributedError, match="no worker to send the job to"):
            ev.submit(b"{}", [b""], 1, True)
        # Workers gone once the job is sent: the wait gives up.
        ev._payload = ev._scattered = b"{}"
        submission = ev.submit(b"{}", [b""], 1, True)
        with pytest.raises(DistributedError, match="no worker for 1 s"):
            ev.wait(submission)
