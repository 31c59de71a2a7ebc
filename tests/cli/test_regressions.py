"""Regression tests of the defects found by independent checks (issue 12), through the command line."""

from __future__ import annotations

import json
import struct
from pathlib import Path

from .test_cli import run

BOX_FACETS = [[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
              [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]]


def box_facets(lo: list[float], hi: list[float]) -> list[list[list[float]]]:
    """The 12 outward facets of an axis-aligned box."""
    v = [[hi[0] if k & 1 else lo[0], hi[1] if k & 2 else lo[1], hi[2] if k & 4 else lo[2]] for k in range(8)]
    return [[v[i] for i in f] for f in BOX_FACETS]


def write_stl(path: Path, facets: list[list[list[float]]]) -> None:
    """A binary STL file of the facets."""
    with path.open("wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(facets)))
        for t in facets:
            f.write(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p) for p in t) + b"\0\0")


def test_a_shell_swallowed_by_the_platform_is_a_collision(tmp_path: Path) -> None:
    """Issue 12 item 1: an obstacle of two shells (a far 1 m box listed first, a 0.2 m box at the origin)
    against a 1 m cube platform at the origin: the first vertex alone proved it free."""
    write_stl(tmp_path / "obstacle.stl", box_facets([4.5, -0.5, -0.5], [5.5, 0.5, 0.5])
              + box_facets([-0.1] * 3, [0.1] * 3))
    write_stl(tmp_path / "platform.stl", box_facets([-0.5] * 3, [0.5] * 3))
    job = tmp_path / "job.toml"
    job.write_text(f"""robot = "{Path('examples/cogiro/robot.toml').resolve()}"
[workspace]
position = [[-0.01, 0.01], [-0.01, 0.01], [2.99, 3.01]]
orientation_deg = [[-2, 2], [-2, 2], [-2, 2]]
[[constraint]]
kind = "platform_obstacle"
platform_mesh = "platform.stl"
obstacle_mesh = "obstacle.stl"
obstacle_translation = [0, 0, 3]
profile_error = 0.001
[solver]
eps_position = 0.1
eps_orientation_deg = 1.0
[output]
dir = "out"
""")
    p = run("collide", str(job), "--pose", "0,0,3,0,0,0", check_code=1)
    assert "VIOLATED" in p.stdout, p.stdout
    d = json.loads(run("analyze", str(job), "--json", "--out", str(tmp_path / "out"), check_code=1).stdout)
    assert d["verdict"] == "invalid" and d["counts"]["inside"] == 0, d
