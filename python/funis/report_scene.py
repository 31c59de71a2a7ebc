"""The 3-D scene of a report (plotly traces): the frame's exit points with their tolerance boxes,
the platform and its cables at a pose (catenary profiles when they sag), obstacle meshes, the
decided boxes aggregated into cells of the position space, and wireframe boxes (the workspace, a
witness).

Pictures, not proofs: poses and cables are drawn in floats from the nominal robot.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from . import _core
from .analysis import INSIDE, OUTSIDE, PENDING, UNDETERMINED
from .errors import FunisError
from .plot import COLOURS, LABELS
from .robot import Robot

#: Most cells the decided boxes are aggregated into (a 40³ grid at most).
MAX_CELLS = 40**3
#: Most cell memberships computed at once (a box wider than a cell belongs to every cell it meets;
#: boxes are added in slices of at most this many memberships).
MAX_MEMBERSHIPS = 20_000_000
STATUS_ORDER = (INSIDE, UNDETERMINED, OUTSIDE, PENDING)   # the columns of a cell's shares


def rotation(angles: Sequence[float]) -> np.ndarray:
    """R = Rz(yaw)·Ry(pitch)·Rx(roll), funis's roll–pitch–yaw about the fixed axes."""
    r, p, y = angles
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def to_world(points: np.ndarray, pose: Sequence[float]) -> np.ndarray:
    """Points of the platform frame ``(n, 3)`` in the world frame at ``pose`` (m, rad)."""
    return np.asarray(points) @ rotation(pose[3:6]).T + np.asarray(pose[:3])


def _edges(lo: np.ndarray, hi: np.ndarray) -> tuple[list[float | None], list[float | None], list[float | None]]:
    """The 12 edges of each box ``lo[k]``–``hi[k]`` as one polyline broken by ``None``."""
    xs: list[float | None] = []
    ys: list[float | None] = []
    zs: list[float | None] = []
    for a, b in zip(np.atleast_2d(lo), np.atleast_2d(hi), strict=True):
        corners = [[(a, b)[i >> k & 1][k] for k in range(3)] for i in range(8)]
        for i in range(8):
            for k in range(3):
                j = i | 1 << k
                if j != i:
                    for axis, out in enumerate((xs, ys, zs)):
                        out += [corners[i][axis], corners[j][axis], None]
    return xs, ys, zs


def wire_boxes(lo: np.ndarray, hi: np.ndarray, name: str, colour: str, width: float = 2, **more: Any) -> dict[str, Any]:
    """Wireframe boxes as one trace."""
    xs, ys, zs = _edges(lo, hi)
    return {"type": "scatter3d", "mode": "lines", "x": xs, "y": ys, "z": zs, "name": name,
            "line": {"color": colour, "width": width}, "hoverinfo": "name", **more}


def exit_points(robot: dict[str, Any]) -> list[dict[str, Any]]:
    """The exit points (nominal) and their tolerance boxes, from a result's resolved robot."""
    boxes = np.array([c["exit_point"] for c in robot["cables"]], dtype=float)   # (m, 3, 2)
    lo, hi = boxes[:, :, 0], boxes[:, :, 1]
    mid = 0.5 * (lo + hi)
    text = [f"exit point {i + 1}: ({', '.join(f'{v:.4g}' for v in p)}) m, tolerance ±"
            f"{', '.join(f'{1e3 * w:.3g}' for w in 0.5 * (h - lo_))} mm"
            for i, (p, lo_, h) in enumerate(zip(mid, lo, hi, strict=True))]
    return [
        {"type": "scatter3d", "mode": "markers+text", "x": mid[:, 0], "y": mid[:, 1], "z": mid[:, 2],
         "text": [str(i + 1) for i in range(len(mid))], "textposition": "top center", "hovertext": text,
         "hoverinfo": "text", "name": "exit points", "marker": {"size": 4, "color": "black", "symbol": "diamond"}},
        wire_boxes(lo, hi, "exit-point tolerance boxes", "#555555", width=3),
    ]


def meshes(constraints: list[dict[str, Any]]) -> tuple[list[dict[str, Any]], tuple[np.ndarray, np.ndarray] | None, list[str]]:
    """The obstacles of a result's constraints (world frame), the platform's mesh (its frame) if a
    constraint has one, and notes on meshes that could not be read again."""
    traces: list[dict[str, Any]] = []
    platform = None
    notes: list[str] = []
    seen: set[str] = set()
    for c in constraints:
        for role in ("obstacle", "platform"):
            source = c.get(role)
            if not isinstance(source, dict) or "sha256" not in source:
                continue
            key = json.dumps(source, sort_keys=True)
            if key in seen:
                continue
            seen.add(key)
            try:
                v, t = _core.mesh_surface(key)
            except FunisError as e:
                notes.append(f"{role} mesh not drawn: {e}")
                continue
            if role == "platform":
                platform = platform or (v, t)
                continue
            traces.append({"type": "mesh3d", "x": v[:, 0], "y": v[:, 1], "z": v[:, 2], "i": t[:, 0], "j": t[:, 1],
                           "k": t[:, 2], "color": "#8c8c8c", "opacity": 0.55,
                           "name": f"obstacle {Path(source['file']).name}",
                           "showlegend": True, "hoverinfo": "name", "flatshading": True})
    return traces, platform, notes


def robot_at(robot: Robot, pose: Sequence[float], platform: tuple[np.ndarray, np.ndarray] | None, name: str,
             visible: bool | str = True) -> list[dict[str, Any]]:
    """The platform and its cables at ``pose``: catenary profiles for a robot with sagging cables
    (where the nominal equilibrium solves), chords otherwise."""
    exits, attach = robot.nominal_points()
    ends = to_world(attach, pose)
    lines: list[np.ndarray] = []
    shape = "chords"
    if robot.cable_model == "catenary":
        try:
            lines = robot.catenary_inverse(pose).profiles(40)
            shape = "catenary profiles"
        except FunisError:
            lines = []
    if not lines:
        lines = [np.array([a, b]) for a, b in zip(exits, ends, strict=True)]
    xs: list[float | None] = []
    ys: list[float | None] = []
    zs: list[float | None] = []
    for p in lines:
        xs += [*p[:, 0].tolist(), None]
        ys += [*p[:, 1].tolist(), None]
        zs += [*p[:, 2].tolist(), None]
    group: dict[str, Any] = {"legendgroup": name, "visible": visible}
    cables = {"type": "scatter3d", "mode": "lines", "x": xs, "y": ys, "z": zs, "name": f"{name}: cables ({shape})",
              "line": {"color": "#1f4e9c", "width": 3}, "hoverinfo": "name", **group}
    if platform is not None:
        v = to_world(platform[0], pose)
        t = platform[1]
        body: dict[str, Any] = {"type": "mesh3d", "x": v[:, 0], "y": v[:, 1], "z": v[:, 2], "i": t[:, 0], "j": t[:, 1],
                                "k": t[:, 2]}
    else:   # the hull of the attachment points
        body = {"type": "mesh3d", "x": ends[:, 0], "y": ends[:, 1], "z": ends[:, 2], "alphahull": 0}
    body.update({"color": "#e07b39", "opacity": 0.7, "name": f"{name}: platform", "showlegend": True,
                 "hoverinfo": "name", "flatshading": True, **group})
    return [cables, body]


def _grid(lo: np.ndarray, hi: np.ndarray, cells: int) -> tuple[np.ndarray, np.ndarray]:
    """Cells per axis (at most ``cells`` in all, of about equal sides) and their size over the
    position box ``lo``–``hi``."""
    width = np.maximum(hi - lo, 0.0)
    active = width > 0
    side = (np.prod(width[active]) / cells) ** (1.0 / max(int(active.sum()), 1)) if active.any() else 1.0
    n = np.where(active, np.maximum(np.floor(width / side), 1), 1).astype(np.int64)
    return n, np.where(active, width / n, 1.0)


class CellGrid:
    """The decided boxes as cells of the position space (pose boxes, or any box whose first three
    dimensions are x, y, z), fed a chunk of boxes at a time (a paving in Parquet parts is read a
    part at a time): each box's volume (over its dimensions of non-zero width) is shared among the
    cells its position box meets; a cell is drawn in the colour of the status holding most of its
    volume, its hover text giving every status's share. A paving of 10⁶ boxes or more becomes at
    most 40³ markers."""

    def __init__(self, region: np.ndarray) -> None:
        self.lo, hi = np.asarray(region, dtype=float)[:3, 0], np.asarray(region, dtype=float)[:3, 1]
        self.n, self.size = _grid(self.lo, hi, MAX_CELLS)
        self.shares = np.zeros((int(np.prod(self.n)), len(STATUS_ORDER)))
        self.boxes = 0
        self._column = np.zeros(max(STATUS_ORDER) + 1, dtype=np.int64)
        self._column[list(STATUS_ORDER)] = np.arange(len(STATUS_ORDER))

    def add(self, lo: np.ndarray, hi: np.ndarray, status: np.ndarray) -> None:
        """Add boxes ``lo``–``hi`` (``(n, dim)``) with their status codes."""
        lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
        self.boxes += len(status)
        widths = hi - lo
        volume = np.prod(np.where(widths > 0, widths, 1.0), axis=1)
        first = np.clip(np.floor((lo[:, :3] - self.lo) / self.size), 0, self.n - 1).astype(np.int64)
        last = np.clip(np.ceil((hi[:, :3] - self.lo) / self.size) - 1, 0, self.n - 1).astype(np.int64)
        span = np.maximum(last, first) - first + 1
        per_box = np.prod(span, axis=1)
        # Slices of boxes with at most MAX_MEMBERSHIPS cell memberships each (one box meets at most
        # MAX_CELLS cells).
        bounds = np.searchsorted(np.cumsum(per_box), np.arange(MAX_MEMBERSHIPS, per_box.sum() + MAX_MEMBERSHIPS,
                                                               MAX_MEMBERSHIPS), side="right")
        start = 0
        for stop in [*bounds.tolist(), len(per_box)]:
            if stop <= start:
                continue
            s = slice(start, stop)
            self._add(first[s], span[s], per_box[s], volume[s] / per_box[s], self._column[np.asarray(status)[s]])
            start = stop

    def _add(self, first: np.ndarray, span: np.ndarray, per_box: np.ndarray, weight: np.ndarray,
             column: np.ndarray) -> None:
        owner = np.repeat(np.arange(len(per_box)), per_box)
        k = np.arange(per_box.sum()) - np.repeat(np.cumsum(per_box) - per_box, per_box)
        sx, sy = span[owner, 0], span[owner, 1]
        ix = first[owner, 0] + k % sx
        iy = first[owner, 1] + (k // sx) % sy
        iz = first[owner, 2] + k // (sx * sy)
        np.add.at(self.shares, ((ix * self.n[1] + iy) * self.n[2] + iz, column[owner]), weight[owner])

    def traces(self) -> tuple[list[dict[str, Any]], str]:
        """One marker trace per status that holds most of some cell's volume, and how the cells
        were made, in words."""
        total = self.shares.sum(axis=1)
        occupied = np.flatnonzero(total > 0)
        best = np.full(len(total), -1)
        best[occupied] = self.shares[occupied].argmax(axis=1)
        # Only cells with a neighbour of another status (or none) are drawn: the others are hidden
        # behind them.
        grid = np.pad(best.reshape(tuple(self.n)), 1, constant_values=-2)
        core = grid[1:-1, 1:-1, 1:-1]
        seen = np.zeros(core.shape, dtype=bool)
        for axis in range(3):
            for step in (-1, 1):
                seen |= np.roll(grid, step, axis=axis)[1:-1, 1:-1, 1:-1] != core
        used = np.flatnonzero(seen.ravel() & (best >= 0))
        winner = best[used]
        centres = self.lo + (np.stack(np.unravel_index(used, tuple(self.n)), axis=1) + 0.5) * self.size
        percent = 100 * self.shares[used] / total[used, None]
        # Every status's share of a cell in its hover label, from numbers (no text per cell).
        template = "<br>".join(f"{LABELS[code]} %{{customdata[{c}]:.0f}} %" for c, code in enumerate(STATUS_ORDER))
        traces = []
        for c, code in enumerate(STATUS_ORDER):
            keep = winner == c
            if keep.any():
                xyz = centres[keep].astype(np.float32)
                traces.append({"type": "scatter3d", "mode": "markers", "x": xyz[:, 0], "y": xyz[:, 1], "z": xyz[:, 2],
                               "name": f"cells mostly {LABELS[code]}", "customdata": percent[keep].astype(np.float32),
                               "hovertemplate": template + "<extra></extra>",
                               "marker": {"size": 3 if code == INSIDE else 4, "color": COLOURS[code],
                                          "opacity": 0.25 if code == INSIDE else 0.6, "symbol": "square"}})
        n = self.n
        how = (f"{self.boxes:,} boxes aggregated into {len(occupied):,} cells of a {n[0]}×{n[1]}×{n[2]} grid over "
               f"the positions (cells of {' × '.join(f'{s:.3g}' for s in self.size)} m): each cell has the colour of "
               "the status holding most of the volume of the boxes that meet it (the orientations projected), its "
               f"hover text giving every status's share; the {len(used):,} cells with a neighbour of another status "
               "are drawn, the others being hidden behind them")
        return traces, how


def scene_layout(title: str, flat: bool = False) -> dict[str, Any]:
    """A 3-D layout with equal scales on the three axes (m), unless the robot is ``flat`` (a planar
    robot: its third axis would have no depth)."""
    return {"title": {"text": title}, "scene": {"aspectmode": "cube" if flat else "data", "xaxis": {"title": {"text": "x (m)"}},
                                                 "yaxis": {"title": {"text": "y (m)"}},
                                                 "zaxis": {"title": {"text": "z (m)"}}},
            "legend": {"itemsizing": "constant"}, "margin": {"l": 0, "r": 0, "t": 40, "b": 0}, "height": 720}

