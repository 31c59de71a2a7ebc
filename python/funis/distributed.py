"""Analyses, pavings and syntheses on a Dask cluster (issue 17).

The client — the process that calls :func:`funis.analyze` or :func:`funis.pave` — keeps the
paving: its paver picks every batch of boxes and applies the outcomes in batch order, exactly as a
local run does. Only the evaluation of a batch moves: the core's dispatcher sends chunks of boxes
(those of the batch in hand, and ahead of it) through :class:`DaskEvaluator`, and the workers
evaluate them with the Rust core, with descendants of their boxes. A worker receives the
job (robot, workspace, constraints, settings) once — scattered to every worker, then built once per
worker process — and its meshes are read there by path and checked against their SHA-256, so the
mesh files must be readable on every worker (a shared folder).

Because a box's outcome depends on the box and the job only, and the client applies outcomes in
its own order, the result is the local run's — same boxes, verdict, witness and counts — whatever
the number of workers, the chunk sizes or the order in which they answer. A worker that dies
mid-run changes nothing: Dask runs its chunks again elsewhere. The client's checkpoints are those
of a local run, so a client that is killed resumes from its checkpoint (``--resume``).

A synthesis (:func:`funis.synthesize` with ``client=``) sends the analysis of each design box of a
batch as one task (:meth:`DaskEvaluator.designs`); the client applies their outcomes in batch order,
so its design boxes, blame and counterexamples are the local run's too.
"""

from __future__ import annotations

import contextlib
import hashlib
import time
from collections.abc import Iterator
from typing import Any

from . import _core
from .errors import DistributedError, InvalidArgumentError

# A worker process's built jobs, by their kind and the SHA-256 of their payload (a few at most: one
# per run).
_WORKERS: dict[tuple[str, bytes], Any] = {}
_KEEP = 4


def _worker(kind: str, payload: bytes) -> Any:
    """The job of ``payload`` built in this process (``_core.Worker`` or ``_core.DesignWorker``):
    once, on the first task that needs it."""
    key = (kind, hashlib.sha256(payload).digest())
    worker = _WORKERS.get(key)
    if worker is None:
        if len(_WORKERS) >= _KEEP:
            _WORKERS.clear()
        worker = _WORKERS[key] = _core.Worker(payload) if kind == "boxes" else _core.DesignWorker(payload)
    return worker


def evaluate_on_worker(payload: bytes, chunk: bytes, expand: int = 1) -> bytes:
    """The answer to a chunk of boxes on a worker (run by Dask): their outcomes and those of
    descendants evaluated ahead (``expand`` evaluations per box in all)."""
    return _worker("boxes", payload).evaluate(chunk, expand=expand, threads=1)


def evaluate_design_on_worker(payload: bytes, request: bytes) -> bytes:
    """The answer to one design box of a synthesis on a worker (run by Dask): its analysis."""
    return _worker("designs", payload).evaluate(request, threads=1)


class DaskEvaluator:
    """The transport of the core's dispatcher to the workers of a ``dask.distributed.Client``.

    The core (``analysis/dispatcher.rs``) sends the boxes of a batch whose outcomes it does not have
    yet, and the pending boxes of the next batches (at most ``ahead`` in flight), without waiting for
    the latter; each worker evaluates a chunk and descendants of its boxes, ``expand`` evaluations per
    box in all, and the core keeps what comes back (at most ``max_kept`` outcomes) until its paver takes
    those boxes; before each batch it takes the answers already in (:meth:`finished`), so that more
    boxes are sent as soon as workers are free. So the workers stay busy while the client applies
    outcomes, and one round trip serves several batches. An outcome depends on its box alone: this
    changes the cost, never the result. Chunks of a batch the paver waits for go ahead of those sent for
    later batches (Dask priorities). The boxes of the batch in hand go in ``chunks_per_worker`` chunks
    per worker, those sent ahead in chunks of 96 boxes (at least as many); the number of workers is read
    again every few seconds, so workers that join or leave mid-run are used or skipped; a cluster left
    without any worker for ``no_worker_timeout_s`` stops the run with an error instead of waiting for
    ever.
    After a run, ``round_trips`` (waits for the cluster), ``sent`` (boxes sent) and ``kept_hits``
    (boxes of batches already answered) say what it cost.
    """

    def __init__(self, client: Any, *, chunks_per_worker: int = 1, expand: int = 64,
                 ahead: int = 1024, max_kept: int = 200_000, no_worker_timeout_s: float = 60.0) -> None:
        for name, value, least in (("chunks_per_worker", chunks_per_worker, 1), ("expand", expand, 1),
                                   ("ahead", ahead, 0), ("max_kept", max_kept, 0)):
            if value < least:
                raise InvalidArgumentError(f"{name}: expected at least {least}, got {value}")
        self.client = client
        self.chunks_per_worker = chunks_per_worker
        self.expand = expand
        self.ahead = ahead
        self.max_kept = max_kept
        self.no_worker_timeout_s = no_worker_timeout_s
        self._payload: bytes | None = None
        self._scattered: Any = None
        self._workers = 0
        self._counted_at = -1e9
        self._submitted: dict[int, list[Any]] = {}
        self._next = 0
        self.round_trips = self.sent = self.kept_hits = self.tasks = 0

    def chunks(self) -> int:
        """How many chunks to split a submission into: ``chunks_per_worker`` per worker."""
        now = time.monotonic()
        if now - self._counted_at > 2.0:
            self._workers = len(self.client.nthreads())
            self._counted_at = now
        if self._workers == 0:
            raise DistributedError("the Dask cluster has no worker")
        return self._workers * self.chunks_per_worker

    def _send(self, payload: bytes) -> Any:
        """The job on the cluster: sent once to every worker (and to workers that join later, on
        demand)."""
        if payload is not self._payload:
            try:
                if not self.client.nthreads():
                    raise TimeoutError
                [self._scattered] = self.client.scatter([payload], broadcast=True, hash=False)
            except TimeoutError:
                raise DistributedError("the Dask cluster has no worker to send the job to") from None
            self._payload = payload
            self._submitted.clear()
        return self._scattered

    def designs(self, payload: bytes, requests: list[bytes]) -> list[bytes]:
        """The answers to the design boxes of a synthesis batch, one task each, in order."""
        job = self._send(payload)
        futures = self.client.map(evaluate_design_on_worker, [job] * len(requests), requests, pure=False)
        self.tasks += len(requests)
        self.round_trips += 1
        return self._gathered(futures)

    def submit(self, payload: bytes, chunks: list[bytes], expand: int, urgent: bool) -> int:
        """Starts the evaluation of chunks of boxes; returns the submission's number."""
        job = self._send(payload)
        futures = self.client.map(evaluate_on_worker, [job] * len(chunks), chunks,
                                  [expand] * len(chunks), pure=False, priority=1 if urgent else 0)
        self.tasks += len(chunks)
        self._next += 1
        self._submitted[self._next] = futures
        return self._next

    def wait(self, submission: int) -> list[bytes]:
        """The answers of a submission, one per chunk in order.

        Raises
        ------
        DistributedError
            The cluster has had no worker for ``no_worker_timeout_s`` (the run would never end).
        """
        return self._gathered(self._submitted.pop(submission))

    def finished(self) -> list[int]:
        """The submissions whose chunks are all answered (:meth:`wait` would not wait), without
        waiting."""
        return [n for n, futures in self._submitted.items() if all(f.done() for f in futures)]

    def _gathered(self, futures: list[Any]) -> list[bytes]:
        """The results of ``futures``, in order, once they are all done (see :meth:`wait`)."""
        from dask.distributed import wait

        idle_since: float | None = None
        while True:
            try:
                wait(futures, timeout=2.0)
                break
            except TimeoutError:
                if self.client.nthreads():
                    idle_since = None
                    continue
                now = time.monotonic()
                idle_since = now if idle_since is None else idle_since
                if now - idle_since > self.no_worker_timeout_s:
                    raise DistributedError(f"the Dask cluster has had no worker for {self.no_worker_timeout_s:g} s: "
                                           "the job's checkpoint holds the paving so far") from None
        answers: list[bytes] = self.client.gather(futures)
        return answers


@contextlib.contextmanager
def optional_cluster(scheduler: str | None, workers: int | None) -> Iterator[Any]:
    """:func:`cluster` if a scheduler or a number of workers is given (the command line's
    ``--scheduler`` and ``--workers``), else None: a local run."""
    if scheduler is None and workers is None:
        yield None
    else:
        with cluster(scheduler=scheduler, workers=workers) as client:
            yield client


@contextlib.contextmanager
def cluster(*, scheduler: str | None = None, workers: int | None = None,
            timeout_s: float = 10.0) -> Iterator[Any]:
    """A ``dask.distributed.Client``: connected to ``scheduler`` (``tcp://HOST:PORT``), or to a
    local cluster of ``workers`` single-threaded worker processes on loopback, closed on exit.

    Raises
    ------
    DistributedError
        Dask is not installed, or the scheduler does not answer within ``timeout_s``.
    """
    if (scheduler is None) == (workers is None):
        raise InvalidArgumentError("give either a scheduler address or a number of workers")
    if workers is not None and workers < 1:
        raise InvalidArgumentError(f"workers: expected at least 1, got {workers}")
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        raise DistributedError("distributed runs need Dask: pip install 'dask[distributed]'") from None
    with contextlib.ExitStack() as stack:
        if workers is not None:
            local = stack.enter_context(LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                dashboard_address=":0", silence_logs=40))
            address: Any = local
        else:
            address = scheduler
        try:
            client = stack.enter_context(Client(address, timeout=timeout_s))
        except (OSError, TimeoutError, ValueError) as e:
            raise DistributedError(f"cannot reach the Dask scheduler {scheduler}: {e}") from None
        if workers is None and not client.nthreads():
            try:
                client.wait_for_workers(1, timeout=timeout_s)
            except TimeoutError:
                raise DistributedError(f"the Dask scheduler {scheduler} has no worker after {timeout_s:g} s") \
                    from None
        yield client
