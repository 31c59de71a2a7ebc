"""Values of command-line options, checked: comma-separated numbers, counts, durations."""

from __future__ import annotations

import argparse
import math

from .analysis import TomlText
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


def workers(text: str) -> int:
    """An argparse type: a number of local worker processes, 1 to 256."""
    n = count(text)
    if not 1 <= n <= 256:
        raise argparse.ArgumentTypeError(f"expected 1 to 256 worker processes, got {text!r}")
    return n


def add_cluster_options(p: argparse.ArgumentParser) -> None:
    """``--workers N`` or ``--scheduler ADDRESS``: where a run's evaluations go."""
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=workers, metavar="N",
                       help="evaluate on a local Dask cluster of N single-threaded worker processes (on loopback); "
                            "the same result as without")
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                       help="evaluate on the workers of this Dask scheduler (each needs funis, the same version, and "
                            "the job's mesh files at the same paths); the same result as without")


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


#: The largest bare angle --refine-eps takes as radians: a larger one is the degrees it meant before
#: (until issue 19 it took degrees), refused rather than read as a coarser ε that refines nothing.
PLAUSIBLE_RAD = 0.5


def eps(text: str, what: str, degrees: bool) -> tuple[float, float]:
    """``POS,ORI``: ε in m and an angle in rad — or degrees with ``degrees`` (the command's ``--deg``)
    or a unit suffix (``2deg``, ``2°``, ``0.03rad``) — returned in m and rad, both positive."""
    *rest, angle = text.split(",")
    unit = next((u for u in ("deg", "°", "rad") if angle.strip().endswith(u)), "")
    position, value = floats(",".join([*rest, angle.strip().removesuffix(unit)]), 2, what)
    in_degrees = unit in ("deg", "°") or (degrees and not unit)
    ori = math.radians(value) if in_degrees else value
    if position <= 0 or ori <= 0:
        raise InvalidArgumentError(f"{what}: expected two positive thresholds POS (m), ORI, got {text!r}")
    return position, ori


def refine_eps(text: str, degrees: bool) -> tuple[float, float]:
    """``--refine-eps POS,ORI`` as :func:`eps`, refusing a bare angle above 0.5 rad (29°), which is
    the degrees it took before (say ``1deg`` or add ``--deg``)."""
    position, ori = eps(text, "--refine-eps", degrees)
    bare = not any(text.strip().endswith(u) for u in ("deg", "°", "rad"))
    if bare and not degrees and ori > PLAUSIBLE_RAD:
        raise InvalidArgumentError(f"--refine-eps {text}: {ori:g} rad is {math.degrees(ori):.3g}°; for degrees write "
                                   f"{text.strip()}deg or add --deg (the angle is in rad, as for pave --eps)")
    return position, ori


def constraint(text: str) -> tuple[str, dict[str, TomlText]]:
    """``NAME[:KEY=VALUE,...]``, each value in TOML syntax (commas inside brackets or quotes do not
    split): ``inclination:max_deg=38``, ``wfw:wrench=["0 ± 10",0,0,0,0,0]``."""
    name, _, params = text.partition(":")
    values: dict[str, TomlText] = {}
    items, depth, quote, start = [], 0, "", 0
    for i, ch in enumerate(params):
        if quote:
            quote = "" if ch == quote and params[i - 1] != "\\" else quote
        elif ch in "\"'":
            quote = ch
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        elif ch == "," and depth == 0:
            items.append(params[start:i])
            start = i + 1
    items.append(params[start:])
    for item in filter(str.strip, items):
        key, eq, value = item.partition("=")
        if not eq or not key.strip() or not value.strip():
            raise InvalidArgumentError(f"--constraint {text!r}: parameters are key=value, e.g. inclination:max_deg=45")
        values[key.strip()] = TomlText(value.strip())
    return name.strip(), values
