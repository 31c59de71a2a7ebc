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


def count(text: str) -> int:
    """An argparse type: a whole number ≥ 0."""
    try:
        n = int(text)
    except ValueError:
        n = -1
    if n < 0:
        raise argparse.ArgumentTypeError(f"expected a whole number ≥ 0, got {text!r}")
    return n


def seconds(text: str) -> float:
    """An argparse type: a duration > 0 (s)."""
    try:
        t = float(text)
    except ValueError:
        t = math.nan
    if not (math.isfinite(t) and t > 0):
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text!r}")
    return t


def refine_eps(text: str) -> tuple[float, float]:
    """``--refine-eps POS,ORI``: ε in m and degrees, returned in m and rad."""
    position, degrees = floats(text, 2, "--refine-eps")
    return position, math.radians(degrees)
