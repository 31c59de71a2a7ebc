"""The boxes of a paving: in memory (:class:`Boxes`), or in Parquet parts for a paving too large
for memory (:class:`StoredBoxes`).

A job that decides more boxes than its ``boxes_in_memory`` (``[output]`` of the job file,
``--boxes-in-memory``) writes them to ``boxes/part-NNNNNN.parquet`` in its output folder as it
runs; ``result.json`` lists the parts with their row counts and SHA-256. Each part has the columns
``lo_k``, ``hi_k`` (float64 bounds of dimension k: x, y, z in m, roll, pitch, yaw in rad),
``status`` (int8: 0 outside, 1 inside, 2 undetermined), ``constraint`` (int16: the violated
constraint of an outside box, −1 otherwise), ``proven`` (uint64 bit mask of the constraints
proven on an undetermined box) and ``next_dim``. They read without funis::

    import pandas as pd
    boxes = pd.read_parquet("funis-out/job/boxes")        # or polars.scan_parquet(".../*.parquet")

:class:`StoredBoxes` reads them a part at a time, so that a paving of 10⁸ boxes is opened,
sliced and plotted without loading it whole.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .errors import ResultFileError

#: The folder of the parts, in a job's output folder.
PARTS_DIR = "boxes"


@dataclass(frozen=True)
class Boxes:
    """Every box of a paving.

    Attributes
    ----------
    lo, hi : numpy.ndarray
        ``(n, 6)`` bounds of each pose box (m, rad).
    status : numpy.ndarray
        ``(n,)`` int8: 1 inside, 0 outside, 2 undetermined, 3 pending.
    constraint : numpy.ndarray
        ``(n,)`` int16: index of the violated constraint for outside boxes, −1 otherwise.
    """

    lo: np.ndarray
    hi: np.ndarray
    status: np.ndarray
    constraint: np.ndarray

    def __len__(self) -> int:
        return len(self.status)


class StoredBoxes:
    """The boxes of a paving stored in Parquet parts (and ``rest``: its boxes still in memory, the
    pending boxes of a stopped run), read a part at a time. It has the attributes of
    :class:`funis.Boxes` (``lo``, ``hi``, ``status``, ``constraint``, ``len()``), which load
    every box on first use; :meth:`chunks` and :meth:`select` do not."""

    def __init__(self, folder: str | Path, parts: list[dict[str, Any]], dim: int, rest: Boxes | None = None) -> None:
        self.folder = Path(folder)
        self.parts = parts
        self.dim = dim
        self._rest = rest
        self._all: Boxes | None = None

    def __len__(self) -> int:
        stored = sum(p["inside"] + p["outside"] + p["undetermined"] for p in self.parts)
        return stored + (0 if self._rest is None else len(self._rest))

    def files(self) -> list[Path]:
        """The part files, in order."""
        return [self.folder / p["name"] for p in self.parts]

    def chunks(self, columns: str = "all") -> Iterator[Boxes]:
        """One :class:`funis.Boxes` per part, then the boxes in memory. ``columns="bounds"`` reads
        ``lo`` and ``hi`` only (``status`` and ``constraint`` are then empty)."""
        import pyarrow.parquet as pq

        names = [f"{side}_{k}" for side in ("lo", "hi") for k in range(self.dim)]
        wanted = names if columns == "bounds" else [*names, "status", "constraint"]
        for path in self.files():
            try:
                table = pq.read_table(path, columns=wanted)
            except (OSError, ValueError, KeyError) as e:   # pyarrow's errors derive from these
                raise ResultFileError(f"{path}: cannot read this part of the boxes ({e})") from None
            arrays = {name: table.column(name).to_numpy() for name in wanted}
            lo = np.column_stack([arrays[f"lo_{k}"] for k in range(self.dim)])
            hi = np.column_stack([arrays[f"hi_{k}"] for k in range(self.dim)])
            if columns == "bounds":
                empty = np.empty(0, dtype=np.int8)
                yield Boxes(lo, hi, empty, empty.astype(np.int16))
            else:
                yield Boxes(lo, hi, arrays["status"].astype(np.int8), arrays["constraint"].astype(np.int16))
        if self._rest is not None:
            yield self._rest

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """The smallest lower and largest upper bound of each dimension over every box."""
        lo, hi = np.full(self.dim, np.inf), np.full(self.dim, -np.inf)
        for c in self.chunks("bounds"):
            if len(c.lo):
                lo, hi = np.minimum(lo, c.lo.min(axis=0)), np.maximum(hi, c.hi.max(axis=0))
        return lo, hi

    def select(self, keep: Callable[[Boxes], np.ndarray]) -> Boxes:
        """The boxes for which ``keep(chunk)`` (a boolean mask over a chunk's rows) is true, as one
        :class:`funis.Boxes`: only those are held in memory."""
        kept = [(c.lo[m], c.hi[m], c.status[m], c.constraint[m]) for c in self.chunks() for m in [keep(c)]]
        if not kept:
            empty = np.empty((0, self.dim))
            return Boxes(empty, empty, np.empty(0, np.int8), np.empty(0, np.int16))
        return Boxes(*(np.concatenate(column) for column in zip(*kept, strict=True)))

    def _load(self) -> Boxes:
        if self._all is None:
            self._all = self.select(lambda c: np.ones(len(c.lo), dtype=bool))
        return self._all

    @property
    def lo(self) -> np.ndarray:
        return self._load().lo

    @property
    def hi(self) -> np.ndarray:
        return self._load().hi

    @property
    def status(self) -> np.ndarray:
        return self._load().status

    @property
    def constraint(self) -> np.ndarray:
        return self._load().constraint
