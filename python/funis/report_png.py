"""A static figure of a report's 3-D scene (matplotlib), for papers: the same traces as the HTML
report's — lines, markers, meshes — drawn from one viewpoint, the traces hidden in the report's
legend left out."""

from __future__ import annotations

from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np


def _array(values: Any) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def scene_png(traces: list[dict[str, Any]], title: str, out: str | PathLike[str]) -> Path:
    """Draw the plotly ``traces`` (``scatter3d`` lines and markers, ``mesh3d`` with faces) to the
    image ``out``, atomically; returns its path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    from .plot import _save

    fig = plt.figure(figsize=(10, 8), dpi=150)
    ax = fig.add_subplot(projection="3d")
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for t in traces:
        if t.get("visible", True) is not True:
            continue
        xyz = [_array(t[k]) for k in ("x", "y", "z")]
        finite = np.isfinite(xyz[0])
        if finite.any():
            lo = np.minimum(lo, [v[finite].min() for v in xyz])
            hi = np.maximum(hi, [v[finite].max() for v in xyz])
        if t["type"] == "mesh3d" and "i" in t:
            v = np.stack(xyz, axis=1)
            faces = v[np.stack([np.asarray(t["i"]), np.asarray(t["j"]), np.asarray(t["k"])], axis=1)]
            ax.add_collection3d(Poly3DCollection(faces, facecolor=t["color"], alpha=t.get("opacity", 1.0),
                                                 edgecolor="none", label=t["name"]))
        elif t["type"] == "mesh3d":
            ax.scatter(*xyz, color=t["color"], s=6, label=t["name"])
        elif "lines" in t.get("mode", ""):
            line = t.get("line", {})
            ax.plot(*xyz, color=line.get("color"), linewidth=0.5 * line.get("width", 2), label=t["name"])
        else:
            marker = t.get("marker", {})
            ax.scatter(*xyz, color=marker.get("color"), s=2 * marker.get("size", 4) ** 2,
                       alpha=marker.get("opacity", 1.0), marker="s" if marker.get("symbol") == "square" else "o",
                       label=t["name"], depthshade=False)
    if np.all(np.isfinite(lo)):
        centre, half = 0.5 * (lo + hi), 0.5 * max(float(np.max(hi - lo)), 1e-3)
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.legend(fontsize=6, loc="upper left")
    ax.set_title(title, fontsize=9)
    return _save(fig, out)
