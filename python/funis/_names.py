"""The names of options, as the core spells them, and the protocol of a distributed run's evaluator (one
definition for the API and the stub)."""

from __future__ import annotations

from typing import Literal, Protocol

CableModel = Literal["segment", "elastic", "catenary"]
TensionMethod = Literal["min-norm", "closed-form", "lp-sum", "lp-max"]
Bisection = Literal["largest-first", "round-robin", "smear"]
Traversal = Literal["certify", "exhaustive"]



class Evaluator(Protocol):
    """What a distributed run's batches are sent through (:class:`funis.distributed.DaskEvaluator`)."""

    expand: int
    max_kept: int
    ahead: int

    def chunks(self) -> int:
        """How many chunks to split a submission into."""

    def submit(self, payload: bytes, chunks: list[bytes], expand: int, urgent: bool) -> int:
        """Starts their evaluation; the submission's number."""

    def wait(self, submission: int) -> list[bytes]:
        """One answer per chunk."""

    def designs(self, payload: bytes, requests: list[bytes]) -> list[bytes]:
        """One answer per design box of a synthesis."""
