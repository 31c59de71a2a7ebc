"""Guaranteed point-pose interference (funis) against coal's non-guaranteed collision test on the
same queries: the dog skin (dm-control 1.0.52) as obstacle 0.5 m from the solo12 base
(example-robot-data 6.0.0) at the central pose, 3 375 poses (offsets −1, −0.5, 0, 0.5, 1 m per
axis × −10°, 0°, 10° per angle), one thread each. Used by ``benchmarks/run.py``; run alone with
``.venv/bin/python benchmarks/coal_comparison.py``.

funis evaluates all poses in one vectorised call; coal is called once per pose from Python, so its
figure includes the Python call overhead.
"""

from __future__ import annotations

import pathlib
import sysconfig
import tempfile
import time

import coal
import funis
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
SITE = pathlib.Path(sysconfig.get_paths()["purelib"])
DOG = SITE / "dm_control/suite/dog_assets/SKINbody.stl"
SOLO = SITE / "cmeel.prefix/share/example-robot-data/robots/solo_description/meshes/stl/solo12/solo_12_base.stl"


def read_binary_stl(path: pathlib.Path) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (3 per facet) and facets of a binary STL file."""
    data = path.read_bytes()
    n = int(np.frombuffer(data, dtype="<u4", count=1, offset=80)[0])
    rec = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    tri = np.frombuffer(data, dtype=rec, count=n, offset=84)["v"].astype(np.float64)
    return tri.reshape(-1, 3), np.arange(3 * n).reshape(-1, 3)


def bvh(path: pathlib.Path) -> tuple[coal.BVHModelOBBRSS, np.ndarray]:
    v, t = read_binary_stl(path)
    m = coal.BVHModelOBBRSS()
    m.beginModel(len(t), len(v))
    m.addVertices(v)
    m.addTriangles(t.astype(np.int64))
    m.endModel()
    return m, v


def rotation(r: float, p: float, y: float) -> np.ndarray:
    """R = Rz(yaw)·Ry(pitch)·Rx(roll), funis's fixed-axis convention."""
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return (np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]]) @ np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
            @ np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]]))


def compare() -> dict:
    """Times per pose and verdict counts of both, on the same poses."""
    dog, dv = bvh(DOG)
    solo, sv = bvh(SOLO)
    lo, hi = dv.min(axis=0), dv.max(axis=0)
    trans = [float(sv.max(axis=0)[0] + 0.5 - lo[0]), float(-0.5 * (lo[1] + hi[1])), float(-0.5 * (lo[2] + hi[2]))]
    tmp = pathlib.Path(tempfile.mkdtemp())
    (tmp / "robot.toml").write_text((ROOT / "examples/point_mass/robot.toml").read_text())
    (tmp / "job.toml").write_text(f'''name = "dog-solo12"
robot = "robot.toml"
[workspace]
position = [[-1, 1], [-1, 1], [-1, 1]]
[[constraint]]
kind = "platform_obstacle"
platform_mesh = "{SOLO}"
obstacle_mesh = "{DOG}"
obstacle_translation = [{trans[0]!r}, {trans[1]!r}, {trans[2]!r}]
profile_error = 0.001
''')
    job = funis.Job.from_file(tmp / "job.toml")
    off = [-1.0, -0.5, 0.0, 0.5, 1.0]
    ang = np.radians([-10.0, 0.0, 10.0])
    poses = np.array([[x, y, z, a, b, c] for x in off for y in off for z in off for a in ang for b in ang for c in ang])
    t = time.perf_counter()
    verdicts = job.evaluate_poses(poses, threads=1)
    t_funis = time.perf_counter() - t
    obstacle = coal.CollisionObject(dog, coal.Transform3s(np.eye(3), np.array(trans)))
    transforms = [coal.Transform3s(rotation(*p[3:]), p[:3].copy()) for p in poses]
    request = coal.CollisionRequest()
    t = time.perf_counter()
    hits = []
    for tf in transforms:
        hits.append(coal.collide(coal.CollisionObject(solo, tf), obstacle, request, coal.CollisionResult()))
    t_coal = time.perf_counter() - t
    hits = np.array(hits)
    return {
        "poses": len(poses), "funis_us": 1e6 * t_funis / len(poses), "coal_us": 1e6 * t_coal / len(poses),
        "free": int((verdicts == 1).sum()), "colliding": int((verdicts == 0).sum()),
        "undetermined": int((verdicts == 2).sum()), "coal_hits": int(hits.sum()),
        "wrong_free": int(((verdicts == 1) & hits).sum()), "wrong_colliding": int(((verdicts == 0) & ~hits).sum()),
    }


if __name__ == "__main__":
    print(compare())
