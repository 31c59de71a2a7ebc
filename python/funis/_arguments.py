"""Values of command-line options, checked: comma-separated numbers, counts, durations."""

from __future__ import annotations

import argparse
import math

from .errors import InvalidArgumentError


def floats(text: str, n: int, what: str) -> list[float]:
    """``n`` finite comma-separated numbers given to option ``what``."""
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise InvalidArgumentError(f"{what}: expected {n} comma-separated numbers, got {text!r}") from None
    if len(values) != n or not all(math.isfinite(v) for v in values):
        raise InvalidArgumentError(f"{what}: expected {n} finite comma-separated numbers, got {text!r}")
    return values


MAX_COUNT = 2**63 - 1
MAX_THREADS = 4096


def count(text: str) -> int:
    """An argparse type: a whole number ≥ 0 (and below 2⁶³)."""
    try:
        n = int(text)
    except ValueError:
        n = -1
    if not 0 <= n <= MAX_COUNT:
        raise argparse.ArgumentTypeError(f"expected a whole number ≥ 0, got {text!r}")
    return n


def threads(text: str) -> int:
    """An argparse type: a number of threads, 0 (one per core) to 4096."""
    n = count(text)
    if n > MAX_THREADS:
        raise argparse.ArgumentTypeError(f"expected at most {MAX_THREADS} threads (0: one per core), got {text!r}")
    return n


def _positive(text: str, what: str) -> float:
    try:
        x = float(text)
    except ValueError:
        x = math.nan
    if not (math.isfinite(x) and x > 0):
        raise argparse.ArgumentTypeError(f"expected a positive {what}, got {text!r}")
    return x


def seconds(text: str) -> float:
    """An argparse type: a duration > 0 (s)."""
    return _positive(text, "number of seconds")


def length(text: str) -> float:
    """An argparse type: a length > 0 (m)."""
    return _positive(text, "length in m")


def refine_eps(text: str) -> tuple[float, float]:
    """``--refine-eps POS,ORI``: ε in m and degrees, returned in m and rad."""
    position, degrees = floats(text, 2, "--refine-eps")
    return position, math.radians(degrees)
