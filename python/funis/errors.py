"""The exceptions funis raises.

Every error of the Rust core maps onto one class here (the mapping is in
``crates/funis-python/src/lib.rs``); the command line prints their message and
exits with status 2.
"""

from __future__ import annotations


class FunisError(Exception):
    """Base class of every funis error."""

    def __init__(self, message: str, **details: str) -> None:
        super().__init__(message)
        self.message = message
        for key, value in details.items():
            setattr(self, key, value)


class InputFileError(FunisError, ValueError):
    """A robot or job file is missing, malformed or invalid.

    Attributes ``file``, ``line`` and ``key`` say where, when known.
    """

    file: str | None = None
    line: str | None = None
    key: str | None = None


class InvalidArgumentError(FunisError, ValueError):
    """An argument of an API call or a command-line option is invalid."""


class ConvergenceError(FunisError, ArithmeticError):
    """A point-wise solver found no solution: none exists (e.g. an inextensible cable shorter than
    its chord) or its iterations failed. The message says which problem and why."""


class CheckpointError(FunisError, OSError):
    """A checkpoint could not be written or read."""


class DistributedError(FunisError, RuntimeError):
    """The workers of a distributed run failed (or returned outcomes that do not check). The job's
    checkpoint holds the paving up to the failure: resume it."""


class ResultFileError(FunisError, ValueError):
    """A result file (``boxes.npz``) is missing or not a funis result."""
