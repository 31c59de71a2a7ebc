"""Pictures of pavings (the boxes that meet a plane of the pose space, coloured by status), of
synthesis results (design boxes projected on pairs of variables), of catenary cables and of
trajectory checks."""

from __future__ import annotations

import math
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ._files import output_file
from .analysis import INSIDE, OUTSIDE, PENDING, POSE_NAMES, UNDETERMINED, load_boxes
from .errors import InvalidArgumentError

if TYPE_CHECKING:
    import matplotlib.figure

    from .robot import CatenaryEquilibrium
    from .trajectory import TrajectoryJob, TrajectoryResult

COLOURS = {INSIDE: "#2e9e44", UNDETERMINED: "#f2c230", OUTSIDE: "#d9483b", PENDING: "#9aa0a6"}
LABELS = {INSIDE: "inside", UNDETERMINED: "undetermined", OUTSIDE: "outside", PENDING: "not processed"}
ANGLES = ("roll", "pitch", "yaw")
IMAGE_SUFFIXES = (".png", ".svg", ".pdf", ".jpg", ".jpeg", ".eps", ".ps", ".tif", ".tiff", ".webp")


def _parse_slice(text: str | None) -> dict[int, float]:
    """``"z=-21,roll=7.5deg"`` → {2: -21.0, 3: 0.1309}; values in m and rad, or degrees with ``deg``."""
    out: dict[int, float] = {}
    for item in filter(None, (text or "").split(",")):
        name, eq, value = item.partition("=")
        name = name.strip()
        if not eq or name not in POSE_NAMES:
            raise InvalidArgumentError(f"--slice: expected NAME=VALUE with NAME in {', '.join(POSE_NAMES)}, got {item!r}")
        value = value.strip()
        degrees = value.endswith("deg")
        try:
            v = float(value[:-3] if degrees else value)
        except ValueError:
            raise InvalidArgumentError(f"--slice: {item!r} is not NAME=number") from None
        out[POSE_NAMES.index(name)] = math.radians(v) if degrees else v
    return out


def plot_paving(
    result: str | PathLike[str],
    out: str | PathLike[str],
    *,
    axes: str = "x,y",
    slice_at: str | None = None,
    title: str | None = None,
    margin: str | None = None,
) -> Path:
    """Draw the boxes of a paving that contain the slice point, projected on two pose coordinates.

    Parameters
    ----------
    result : path
        ``boxes.npz``, ``result.json`` or an analysis output folder.
    out : path
        Image file to write (format from its suffix).
    axes : str
        Two pose coordinates, e.g. ``"x,y"`` or ``"x,z"``; angles are drawn in degrees.
    slice_at : str, optional
        Values of the other coordinates, e.g. ``"z=-21,roll=7.5deg"``; default: the middle of the
        paved box.
    title : str, optional
    margin : str, optional
        A constraint whose margins colour the inside boxes (``"sew"``, ``"wfw"``, ``"cable_length"``,
        ``"cable_obstacle"``: the proven lower bound per box, N or m), as saved by an analysis.

    Returns
    -------
    pathlib.Path
        The image written.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Patch, Rectangle

    data = load_boxes(result)
    names = [a.strip() for a in axes.split(",")]
    if len(names) != 2 or any(n not in POSE_NAMES for n in names) or names[0] == names[1]:
        raise InvalidArgumentError(f"--axes: two different names among {', '.join(POSE_NAMES)}, got {axes!r}")
    a, b = (POSE_NAMES.index(n) for n in names)
    # The slice: the middle of the paved box, or where asked.
    stored = data.get("stored")
    low, high = stored.bounds() if stored is not None else (data["lo"].min(axis=0, initial=np.inf),
                                                            data["hi"].max(axis=0, initial=-np.inf))
    cut = {d: 0.5 * (low[d] + high[d]) for d in range(len(low)) if d not in (a, b) and low[d] <= high[d]}
    cut.update({d: v for d, v in _parse_slice(slice_at).items() if d not in (a, b)})

    def meets(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        keep = np.ones(len(lo), dtype=bool)
        for d, v in cut.items():
            keep &= (lo[:, d] <= v) & (v <= hi[:, d])
        return keep

    if stored is not None:   # a paving in Parquet parts: only the boxes that meet the slice are loaded
        met = stored.select(lambda c: meets(c.lo, c.hi))
        data = {**data, "lo": met.lo, "hi": met.hi, "status": met.status}
    lo, hi, status = data["lo"], data["hi"], data["status"]
    shade = None
    if margin is not None and stored is not None:
        raise InvalidArgumentError(f"--margin: {result} is a paving in Parquet parts, whose boxes have no margins "
                                   "(analyze with a larger --boxes-in-memory to keep them)")
    if margin is not None:
        saved = sorted(k.removeprefix("margin_") for k in data if k.startswith("margin_") and k != "margin_units")
        if f"margin_{margin}" not in data:
            raise InvalidArgumentError(f"--margin: no margins of {margin!r} in {result} (saved: "
                                       f"{', '.join(saved) or 'none: analyze with margins'})")
        shade = data[f"margin_{margin}"]
    keep = meets(lo, hi)
    scale = [180.0 / math.pi if POSE_NAMES[d] in ANGLES else 1.0 for d in (a, b)]

    fig, ax = plt.subplots(figsize=(9.5, 6.5), dpi=120)
    handles: list[Any] = []
    for code in (OUTSIDE, UNDETERMINED, PENDING, INSIDE):
        sel = keep & (status == code)
        if not sel.any():
            continue
        rects = [
            Rectangle((low[a] * scale[0], low[b] * scale[1]), (h[a] - low[a]) * scale[0], (h[b] - low[b]) * scale[1])
            for low, h in zip(lo[sel], hi[sel], strict=True)
        ]
        if code == INSIDE and shade is not None:
            boxes = PatchCollection(rects, cmap="viridis", edgecolor="black", linewidth=0.15, alpha=0.9)
            boxes.set_array(shade[sel])
            ax.add_collection(boxes)
            units = dict(u.split(":", 1) for u in data.get("margin_units", []))
            unit_of = units.get(margin or "", "")
            fig.colorbar(boxes, ax=ax, location="bottom", pad=0.12, shrink=0.7, label=f"{margin} margin, proven lower bound ({unit_of})")
        else:
            ax.add_collection(PatchCollection(rects, facecolor=COLOURS[code], edgecolor="black", linewidth=0.15,
                                              alpha=0.9))
        handles.append(Patch(facecolor=COLOURS[code], edgecolor="black", label=f"{LABELS[code]} ({int(sel.sum()):,})"))
    xs: list[float] = []
    ys: list[float] = []
    if keep.any():
        xs += [lo[keep, a].min() * scale[0], hi[keep, a].max() * scale[0]]
        ys += [lo[keep, b].min() * scale[1], hi[keep, b].max() * scale[1]]
    if "exit_points" in data and all(POSE_NAMES[d] in ("x", "y", "z") for d in (a, b)):
        pts = data["exit_points"]
        handles.append(ax.scatter(pts[:, a], pts[:, b], marker="^", s=60, color="black", zorder=5, label="exit points A_i"))
        for i, p in enumerate(pts):
            ax.annotate(f"A{i + 1}", (p[a], p[b]), textcoords="offset points", xytext=(4, 4), fontsize=8)
        xs += [pts[:, a].min(), pts[:, a].max()]
        ys += [pts[:, b].min(), pts[:, b].max()]
    if xs:
        pad = lambda v: 0.04 * (max(v) - min(v)) or 0.5
        ax.set_xlim(min(xs) - pad(xs), max(xs) + pad(xs))
        ax.set_ylim(min(ys) - pad(ys), max(ys) + pad(ys))
    unit = lambda d: "°" if POSE_NAMES[d] in ANGLES else "m"
    ax.set_xlabel(f"{POSE_NAMES[a]} ({unit(a)})")
    ax.set_ylabel(f"{POSE_NAMES[b]} ({unit(b)})")
    if scale == [1.0, 1.0]:
        ax.set_aspect("equal", adjustable="box")
    where = ", ".join(
        f"{POSE_NAMES[d]} = {math.degrees(v):.3g}°" if POSE_NAMES[d] in ANGLES else f"{POSE_NAMES[d]} = {v:.4g} m"
        for d, v in sorted(cut.items())
    )
    ax.set_title((title + "\n" if title else "") + (f"slice at {where}" if where else ""), fontsize=10)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, framealpha=0.9)
    ax.grid(True, linewidth=0.3, alpha=0.5)
    return _save(fig, out)


def _save(fig: matplotlib.figure.Figure, out: str | PathLike[str]) -> Path:
    """Write the figure atomically (a temporary file renamed) and close it."""
    import matplotlib.pyplot as plt

    try:
        out = output_file(out, IMAGE_SUFFIXES)
    except InvalidArgumentError:
        plt.close(fig)
        raise
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    tmp = out.with_name(f".{out.name}.tmp{out.suffix}")
    fig.savefig(tmp)
    plt.close(fig)
    tmp.replace(out)
    return out


def plot_cables(equilibrium: CatenaryEquilibrium, out: str | PathLike[str], title: str = "") -> Path:
    """Draw catenary cables: their shapes in 3-D (left) and, since a few centimetres of sag are
    invisible at the scale of the robot, each cable's distance to its chord along its length (right).

    Examples
    --------
    >>> import funis, tempfile, pathlib
    >>> from funis.plot import plot_cables
    >>> eq = funis.Robot.from_file("examples/cogiro/robot.toml").catenary_inverse([0, 0, 2, 0, 0, 0])
    >>> plot_cables(eq, pathlib.Path(tempfile.mkdtemp()) / "cables.png").is_file()
    True
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    profiles = equilibrium.profiles(101)
    fig = plt.figure(figsize=(12, 5.5), dpi=120)
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    ax2 = fig.add_subplot(1, 2, 2)
    s = np.linspace(0.0, 1.0, 101)
    for i, p in enumerate(profiles):
        line, = ax3.plot(p[:, 0], p[:, 1], p[:, 2], linewidth=1.2, label=f"cable {i + 1}")
        ax3.scatter(*p[0], marker="^", color="black", s=20)
        chord = p[-1] - p[0]
        # Distance of each point to the chord segment A_iB_i.
        rel = p - p[0]
        along = np.clip(rel @ chord / (chord @ chord), 0.0, 1.0)
        distance = np.linalg.norm(rel - np.outer(along, chord), axis=1)
        ax2.plot(s, 1e3 * distance, color=line.get_color(),
                 label=f"{i + 1}: at most {1e3 * equilibrium.max_distance_to_chord[i]:.1f} mm, {equilibrium.status[i]}")
    platform = np.array([p[-1] for p in profiles])
    ax3.scatter(platform[:, 0], platform[:, 1], platform[:, 2], marker="o", color="black", s=12)
    ax3.set_xlabel("x (m)")
    ax3.set_ylabel("y (m)")
    ax3.set_zlabel("z (m)")
    ax2.set_xlabel("unstretched arc length from A, fraction of L0")
    ax2.set_ylabel("distance to the chord segment AB (mm)")
    ax2.grid(True, linewidth=0.3, alpha=0.5)
    ax2.legend(fontsize=7, loc="upper right")
    pose = equilibrium.pose
    fig.suptitle((title + "\n" if title else "") + f"pose x,y,z = {pose[0]:.4g}, {pose[1]:.4g}, {pose[2]:.4g} m; "
                 f"roll,pitch,yaw = {', '.join(f'{math.degrees(a):.3g}' for a in pose[3:])}°", fontsize=10)
    return _save(fig, out)


def plot_design(boxes_file: str | PathLike[str], out: str | PathLike[str], *, title: str = "") -> Path:
    """Draw a synthesis's design boxes projected on every pair of design variables: rejected
    (red), not certifiable (purple), undetermined (yellow), solutions (green), each drawn over the
    previous, so that a point is green where some solution box projects onto it, yellow where an
    undetermined one may still hold solutions. Nodes of discrete variables are marked by status.

    Examples
    --------
    >>> import funis, tempfile, pathlib
    >>> from funis.plot import plot_design
    >>> out = pathlib.Path(tempfile.mkdtemp())
    >>> r = funis.synthesize("examples/synthesis/planar.toml")
    >>> r.save(out / "s.json", out / "b.npz")
    >>> plot_design(out / "b.npz", out / "design.png").is_file()
    True
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Patch, Rectangle

    from .synthesis import DESIGN_STATUS_NAMES, NOT_CERTIFIABLE

    try:
        with np.load(boxes_file, allow_pickle=False) as data:
            lo, hi, status, names = data["lo"], data["hi"], data["status"], [str(n) for n in data["variable_names"]]
            node_names = [str(n) for n in data["node_variables"]] if "node_variables" in data else []
            node_values = data["node_values"] if node_names else np.zeros((0, 0))
            node_status = data["node_status"] if node_names else np.zeros(0)
    except (OSError, KeyError, ValueError) as e:
        raise InvalidArgumentError(f"{boxes_file}: not a funis design_boxes.npz ({e})") from None
    colours = {**COLOURS, NOT_CERTIFIABLE: "#8e44ad"}
    dims = max(len(names), 1)
    pairs = [(a, b) for a in range(dims) for b in range(a + 1, dims)] or [(0, 0)]
    cols = min(len(pairs), 3)
    rows = math.ceil(len(pairs) / cols)
    fig, grid = plt.subplots(rows, cols, figsize=(4.6 * cols + 1.6, 4.2 * rows), dpi=120, squeeze=False)
    for ax, (a, b) in zip(grid.flat, pairs, strict=False):
        for code in (OUTSIDE, NOT_CERTIFIABLE, PENDING, UNDETERMINED, INSIDE):
            rows_k = np.flatnonzero(status == code)
            if not len(rows_k):
                continue
            y0 = lo[rows_k, b] if a != b else np.zeros(len(rows_k))
            y1 = hi[rows_k, b] if a != b else np.ones(len(rows_k))
            patches = [Rectangle((lo[k, a], u), hi[k, a] - lo[k, a], w - u)
                       for k, u, w in zip(rows_k, y0, y1, strict=True)]
            ax.add_collection(PatchCollection(patches, facecolor=colours[code], edgecolor="white", linewidth=0.2))
        if names[a] in node_names and names[b] in node_names and a != b:
            x, y = node_values[:, node_names.index(names[a])], node_values[:, node_names.index(names[b])]
            for code, marker, colour, label in ((1, "o", "#0b3d17", "valid node"), (0, "x", "#5c0f0a", "invalid node"),
                                                (2, "s", "#6b5500", "undetermined node")):
                k = node_status == code
                if k.any():
                    ax.scatter(x[k], y[k], marker=marker, s=14, color=colour, label=label, zorder=3)
        ax.set_xlim(lo[:, a].min(), hi[:, a].max())
        ax.set_ylim((lo[:, b].min(), hi[:, b].max()) if a != b else (0, 1))
        ax.set_xlabel(names[a])
        ax.set_ylabel(names[b] if a != b else "")
    for ax in list(grid.flat)[len(pairs):]:
        ax.set_visible(False)
    present = [c for c in (INSIDE, UNDETERMINED, NOT_CERTIFIABLE, OUTSIDE, PENDING) if (status == c).any()]
    markers, _ = grid.flat[0].get_legend_handles_labels()
    grid.flat[0].legend(handles=[Patch(color=colours[c], label=DESIGN_STATUS_NAMES[c]) for c in present] + markers,
                        loc="best", fontsize=8, framealpha=0.9)
    fig.suptitle((title + ": " if title else "") + "design boxes projected on pairs of variables", fontsize=10)
    return _save(fig, out)


def plot_trajectory(result: TrajectoryResult, job: TrajectoryJob, out: str | PathLike[str]) -> Path:
    """Draw a trajectory check: its time intervals by status (top), the commanded position (m) and
    orientation (degrees) against time over the intervals' colours (left), and the path seen from
    above, coloured by the status of its time, with the nominal exit points (right).

    Examples
    --------
    >>> import funis, tempfile, pathlib
    >>> from funis.plot import plot_trajectory
    >>> job = funis.TrajectoryJob.from_file("examples/trajectory/pillar_close.toml")
    >>> r = funis.check_trajectory(job)
    >>> plot_trajectory(r, job, pathlib.Path(tempfile.mkdtemp()) / "trajectory.png").is_file()
    True
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    from .trajectory import status_at

    b = result.intervals
    lo, hi, status = b.lo[:, 0], b.hi[:, 0], b.status
    t = np.linspace(*result.span, 1201)
    poses = job.path_at(t)
    at = status_at(lo, status, t)
    fig = plt.figure(figsize=(13, 7), dpi=120)
    grid = fig.add_gridspec(3, 2, height_ratios=(0.35, 1, 1), width_ratios=(1.5, 1))
    strip = fig.add_subplot(grid[0, 0])
    position = fig.add_subplot(grid[1, 0], sharex=strip)
    angles = fig.add_subplot(grid[2, 0], sharex=strip)
    top = fig.add_subplot(grid[:, 1])
    for code in (INSIDE, UNDETERMINED, OUTSIDE, PENDING):
        k = status == code
        if k.any():
            strip.broken_barh(list(zip(lo[k], hi[k] - lo[k], strict=True)), (0, 1), facecolors=COLOURS[code])
            for ax in (position, angles):
                for a, w in zip(lo[k], hi[k], strict=True):
                    if code != INSIDE:
                        ax.axvspan(a, w, color=COLOURS[code], alpha=0.35, linewidth=0)
    strip.set_yticks([])
    strip.set_title(f"{result.name}: {result.verdict.replace('_', ' ')}, proven safe "
                    f"{100 * result.safe_share:.1f} % of the time", fontsize=10)
    for k, name in enumerate(POSE_NAMES[:3]):
        position.plot(t, poses[:, k], label=name)
    for k, name in enumerate(ANGLES):
        angles.plot(t, np.degrees(poses[:, 3 + k]), label=name)
    position.set_ylabel("position (m)")
    angles.set_ylabel("orientation (°)")
    angles.set_xlabel("time (s)")
    for ax in (position, angles):
        ax.legend(fontsize=7, loc="upper right")
        ax.grid(True, linewidth=0.3, alpha=0.5)
    exits = job.robot.nominal_points()[0]
    top.scatter(exits[:, 0], exits[:, 1], marker="^", color="black", s=25, label="exit points")
    for code in (INSIDE, UNDETERMINED, OUTSIDE, PENDING):
        k = at == code
        if k.any():
            top.scatter(poses[k, 0], poses[k, 1], s=4, color=COLOURS[code])
    top.set_aspect("equal", adjustable="datalim")
    top.set_xlabel("x (m)")
    top.set_ylabel("y (m)")
    top.set_title("path from above", fontsize=10)
    top.grid(True, linewidth=0.3, alpha=0.5)
    present = [c for c in (INSIDE, UNDETERMINED, OUTSIDE, PENDING) if (status == c).any()]
    handles, _ = top.get_legend_handles_labels()
    top.legend(handles=[Patch(color=COLOURS[c], label=LABELS[c]) for c in present] + handles, fontsize=8)
    return _save(fig, out)
