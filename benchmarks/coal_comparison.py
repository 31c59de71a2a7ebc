"""Guaranteed point-pose interference (funis) against coal's non-guaranteed collision and distance
queries on the same poses, one thread each, for several pairs of meshes (platform, obstacle):

- the solo12 base (example-robot-data 6.0.0) 0.5 m from the dog skin (dm-control 1.0.52), 3 375
  poses (offsets −1, −0.5, 0, 0.5, 1 m per axis × −10°, 0°, 10° per angle): most poses far apart;
- pairs close together (5 mm apart at the central pose, 3 375 poses: offsets −10, −5, 0, 5, 10 mm
  per axis × −2°, 0°, 2° per angle, so that some collide), where the narrow phase dominates: two links of the Unitree z1 arm
  (example-robot-data) against the dog's skull and skin (tens of thousands of facets each), and two
  generated meshes, an icosphere against a torus.

Used by ``benchmarks/run.py``; run alone with ``.venv/bin/python benchmarks/coal_comparison.py``.
funis evaluates all poses of a pair in one vectorised call; coal is called once per pose from
Python, so its figures include Python's call overhead (a few µs: it matters for the far pair only).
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
SKULL = SITE / "dm_control/suite/dog_assets/BONEMergedSkull.stl"
ROBOTS = SITE / "cmeel.prefix/share/example-robot-data/robots"
SOLO = ROBOTS / "solo_description/meshes/stl/solo12/solo_12_base.stl"
Z1_LINK1 = ROBOTS / "z1_description/meshes/collision/z1_Link01.STL"
Z1_LINK3 = ROBOTS / "z1_description/meshes/collision/z1_Link03.STL"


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


def write_binary_stl(path: pathlib.Path, vertices: np.ndarray, facets: np.ndarray) -> None:
    """A binary STL file of a triangle mesh."""
    rec = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    data = np.zeros(len(facets), dtype=rec)
    data["v"] = vertices[facets]
    path.write_bytes(b"funis benchmark mesh".ljust(80) + np.uint32(len(facets)).tobytes() + data.tobytes())


def midpoint(verts: list[np.ndarray], middle: dict[tuple[int, int], int], a: int, b: int) -> int:
    """The index of the unit vector halfway between vertices ``a`` and ``b`` (added once per edge)."""
    key = (min(a, b), max(a, b))
    if key not in middle:
        m = verts[a] + verts[b]
        verts.append(m / np.linalg.norm(m))
        middle[key] = len(verts) - 1
    return middle[key]


def icosphere(radius: float, subdivisions: int) -> tuple[np.ndarray, np.ndarray]:
    """A sphere of 20·4^subdivisions facets."""
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
         (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
         (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    verts = [np.array(x, dtype=float) / np.linalg.norm(x) for x in v]
    for _ in range(subdivisions):
        middle: dict[tuple[int, int], int] = {}
        m = [[midpoint(verts, middle, a, b), midpoint(verts, middle, b, c), midpoint(verts, middle, c, a)]
             for a, b, c in f]
        f = [g for (a, b, c), (ab, bc, ca) in zip(f, m, strict=True)
             for g in ((a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca))]
    return radius * np.array(verts), np.array(f)


def torus(major: float, minor: float, around: int, across: int) -> tuple[np.ndarray, np.ndarray]:
    """A torus about z of 2·around·across facets."""
    u, w = np.meshgrid(np.linspace(0, 2 * np.pi, around, endpoint=False),
                       np.linspace(0, 2 * np.pi, across, endpoint=False), indexing="ij")
    v = np.stack([(major + minor * np.cos(w)) * np.cos(u), (major + minor * np.cos(w)) * np.sin(u),
                  minor * np.sin(w)], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(around), np.arange(across), indexing="ij")
    a, b = i * across + j, ((i + 1) % around) * across + j
    c, d = ((i + 1) % around) * across + (j + 1) % across, i * across + (j + 1) % across
    f = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return v, f


def poses_around(offsets: list[float], angles_deg: list[float]) -> np.ndarray:
    """Every combination of the offsets (per axis, m) and angles (per angle, degrees)."""
    ang = np.radians(angles_deg)
    return np.array([[x, y, z, a, b, c] for x in offsets for y in offsets for z in offsets
                     for a in ang for b in ang for c in ang])


def pairs(folder: pathlib.Path) -> list[dict]:
    """The mesh pairs compared: name, meshes, gap along x at the central pose (m) and poses."""
    sphere, ring = folder / "icosphere.stl", folder / "torus.stl"
    write_binary_stl(sphere, *icosphere(0.3, 5))
    write_binary_stl(ring, *torus(0.4, 0.1, 140, 70))
    near = poses_around([-0.01, -0.005, 0.0, 0.005, 0.01], [-2.0, 0.0, 2.0])
    return [
        {"name": "solo12 base / dog skin, 0.5 m apart", "platform": SOLO, "obstacle": DOG, "gap": 0.5,
         "poses": poses_around([-1.0, -0.5, 0.0, 0.5, 1.0], [-10.0, 0.0, 10.0])},
        {"name": "z1 link 3 / dog skull, 5 mm apart", "platform": Z1_LINK3, "obstacle": SKULL,
         "gap": 0.005, "poses": near},
        {"name": "z1 link 1 / dog skin, 5 mm apart", "platform": Z1_LINK1, "obstacle": DOG,
         "gap": 0.005, "poses": near},
        {"name": "generated icosphere / torus, 5 mm apart", "platform": sphere, "obstacle": ring,
         "gap": 0.005, "poses": near},
    ]


def compare_pair(pair: dict, folder: pathlib.Path) -> dict:
    """Times per pose and verdict counts of funis and coal on one pair's poses."""
    obstacle_bvh, ov = bvh(pair["obstacle"])
    platform_bvh, pv = bvh(pair["platform"])
    lo, hi = ov.min(axis=0), ov.max(axis=0)
    plo, phi = pv.min(axis=0), pv.max(axis=0)
    trans = [float(phi[0] + pair["gap"] - lo[0]), float(0.5 * (plo[1] + phi[1] - lo[1] - hi[1])),
             float(0.5 * (plo[2] + phi[2] - lo[2] - hi[2]))]
    (folder / "robot.toml").write_text((ROOT / "examples/point_mass/robot.toml").read_text())
    job_file = folder / "job.toml"
    job_file.write_text(f'''name = "coal-comparison"
robot = "robot.toml"
[workspace]
position = [[-1, 1], [-1, 1], [-1, 1]]
[[constraint]]
kind = "platform_obstacle"
platform_mesh = "{pair["platform"]}"
obstacle_mesh = "{pair["obstacle"]}"
obstacle_translation = [{trans[0]!r}, {trans[1]!r}, {trans[2]!r}]
profile_error = 0.001
''')
    job = funis.Job.from_file(job_file)
    poses = pair["poses"]
    t = time.perf_counter()
    verdicts = job.evaluate_poses(poses, threads=1)
    t_funis = time.perf_counter() - t
    obstacle = coal.CollisionObject(obstacle_bvh, coal.Transform3s(np.eye(3), np.array(trans)))
    platforms = [coal.CollisionObject(platform_bvh, coal.Transform3s(rotation(*p[3:]), p[:3].copy())) for p in poses]
    request = coal.CollisionRequest()
    t = time.perf_counter()
    hits = np.array([coal.collide(p, obstacle, request, coal.CollisionResult()) for p in platforms])
    t_collide = time.perf_counter() - t
    request = coal.DistanceRequest()
    t = time.perf_counter()
    distances = np.array([coal.distance(p, obstacle, request, coal.DistanceResult()) for p in platforms])
    t_distance = time.perf_counter() - t
    n = len(poses)
    return {
        "name": pair["name"], "facets": (len(pv) // 3, len(ov) // 3), "poses": n,
        "funis_us": 1e6 * t_funis / n, "coal_collide_us": 1e6 * t_collide / n,
        "coal_distance_us": 1e6 * t_distance / n,
        "free": int((verdicts == 1).sum()), "colliding": int((verdicts == 0).sum()),
        "undetermined": int((verdicts == 2).sum()), "coal_hits": int(hits.sum()),
        "wrong_free": int(((verdicts == 1) & hits).sum()), "wrong_colliding": int(((verdicts == 0) & ~hits).sum()),
        "min_distance_m": float(distances.min()),
    }


def compare() -> list[dict]:
    """Every pair of :func:`pairs`."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = pathlib.Path(tmp)
        return [compare_pair(pair, folder) for pair in pairs(folder)]


if __name__ == "__main__":
    for row in compare():
        print(row)
