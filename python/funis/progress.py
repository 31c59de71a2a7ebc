"""A progress bar for long runs (rich), drawn on standard error."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn


@contextmanager
def progress_bar(label: str, enabled: bool = True, unit: str = "pose") -> Iterator[Callable[..., bool] | None]:
    """Yield a progress callback that draws a bar (volume decided, boxes, counts), or None if disabled.

    ``unit="design"`` draws a synthesis's progress: design boxes analysed and the shares of the
    design space in solutions, rejected and undetermined.

    The bar is drawn only on a terminal; it is refreshed at most ten times a second. Its ETA
    extrapolates the rate at which the volume gets decided, which slows down near the boundary of
    the workspace: a rough guide, often optimistic.
    """
    console = Console(stderr=True)
    if not enabled or not console.is_terminal:
        yield None
        return
    what = "volume" if unit == "pose" else "design space"
    columns = (
        TextColumn("[bold]{task.description}"), BarColumn(), TextColumn("{task.percentage:>5.1f}% of the " + what),
        TextColumn("{task.fields[boxes]}"), TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(),
    )
    with Progress(*columns, console=console, transient=False) as bar:
        task = bar.add_task(label, total=1.0, boxes="")
        last = [0.0]

        def update(evaluated: int, fraction: float, inside: float, outside: float, undetermined: float) -> bool:
            now = time.monotonic()
            if now - last[0] >= 0.1:
                last[0] = now
                text = (f"{evaluated:,} boxes · {inside:,} in · {outside:,} out · {undetermined:,} undet."
                        if unit == "pose" else f"{evaluated:,} analyses · solutions {inside:.1%} · "
                        f"rejected {outside:.1%} · undetermined {undetermined:.1%}")
                bar.update(task, completed=fraction, boxes=text)
            return True

        yield update
    sys.stderr.flush()
