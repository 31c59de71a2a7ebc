"""The report's aggregation of boxes into cells (issue 18): every box's volume is shared among the
cells it meets, nothing lost or counted twice, whatever the slices the boxes are added in."""

from __future__ import annotations

import funis.report_scene as scene
import numpy as np
from funis.analysis import INSIDE, OUTSIDE, UNDETERMINED


def random_boxes(rng: np.random.Generator, region: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    lo = rng.uniform(region[:, 0], region[:, 1], (n, len(region)))
    hi = np.minimum(lo + rng.exponential(0.3, (n, len(region))) * (region[:, 1] - region[:, 0]), region[:, 1])
    return lo, hi, rng.choice([INSIDE, OUTSIDE, UNDETERMINED], n)


def test_cells_keep_every_box_volume_once(monkeypatch) -> None:
    rng = np.random.default_rng(18)
    region = np.array([[-3, 3], [-2, -0.5], [-24, -18], [0, 0.3], [-0.2, 0.2], [0, 0.2]], dtype=float)
    lo, hi, status = random_boxes(rng, region, 3000)
    volume = np.prod(hi - lo, axis=1)
    whole = scene.CellGrid(region)
    whole.add(lo, hi, status)
    # Small slices of memberships: the same shares.
    monkeypatch.setattr(scene, "MAX_MEMBERSHIPS", 1000)
    sliced = scene.CellGrid(region)
    for k in range(0, 3000, 700):
        sliced.add(lo[k:k + 700], hi[k:k + 700], status[k:k + 700])
    np.testing.assert_allclose(sliced.shares, whole.shares, rtol=1e-12, atol=1e-15)
    for column, code in enumerate(scene.STATUS_ORDER):
        np.testing.assert_allclose(whole.shares[:, column].sum(), volume[status == code].sum(), rtol=1e-9)
    traces, how = whole.traces()
    assert "3,000 boxes" in how and {t["name"] for t in traces} <= {f"cells mostly {n}" for n in
                                                                     ("inside", "undetermined", "outside")}


def test_a_single_inside_box_draws_only_the_surface_of_its_cells() -> None:
    region = np.array([[0, 1], [0, 1], [0, 1], [0, 0], [0, 0], [0, 0]], dtype=float)
    grid = scene.CellGrid(region)
    grid.add(region[None, :, 0], region[None, :, 1], np.array([INSIDE]))
    (trace,), _ = grid.traces()
    n = grid.n
    assert trace["name"] == "cells mostly inside"
    assert len(trace["x"]) == np.prod(n) - np.prod(np.maximum(n - 2, 0))   # the hidden interior is left out
