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


IPANEMA3 = Path(__file__).resolve().parents[3] / "shared" / "data" / "ipanema3" / "robot.toml"


def test_fk_says_when_the_equilibrium_is_unstable_and_far() -> None:
    """Issue 12 item 3: from a start 0.3 m / 0.15 rad off, Newton reached an IPAnema 3 equilibrium with
    every cable taut, a residual ~1e-10 N and pitch 92.4° — unstable, and reported without a word."""
    if not IPANEMA3.is_file():
        import pytest
        pytest.skip(f"the shared IPAnema 3 robot file {IPANEMA3} is not here")
    args = ["fk", str(IPANEMA3), "--lengths", "9.9608,9.789,9.7227,9.8506,9.7078,9.3581,9.3712,9.7203",
            "--start=0.2264,0.2429,1.5867,0.0757,0.0709,0.1168"]
    p = run(*args, check_code=0)
    assert "UNSTABLE equilibrium" in p.stdout and "far from the start" in p.stdout, p.stdout
    d = strict_json(run(*args, "--json", check_code=0).stdout)
    assert d["stability"] == "unstable" and d["moved_from_start"][1] > 1.0
    assert abs(d["pose"][4]) <= 1.5707963267948966    # principal angles
    # The equilibrium the robot reaches from its own pose is stable.
    lengths = ",".join(map(str, strict_json(run("ik", "examples/cogiro/robot.toml", "--pose", "0.1,0,2,0,0,0",
                                                "--cable-model", "catenary", "--json").stdout)["unstretched_lengths"]))
    d = strict_json(run("fk", "examples/cogiro/robot.toml", "--lengths", lengths, "--start", "0,0,2.1,0,0,0",
                        "--json", check_code=0).stdout)
    assert d["stability"] == "stable" and d["moved_from_start"][0] < 0.2


def strict_json(text: str):
    """JSON as RFC 8259 has it: NaN and Infinity tokens are errors."""
    def refuse(token: str):
        raise ValueError(f"invalid JSON token {token}")
    return json.loads(text, parse_constant=refuse)


def test_every_json_output_is_strict_json(tmp_path: Path) -> None:
    """Issue 12 item 4: bare NaN tokens (unbounded enclosures of a robot without tension_max) made
    invalid JSON. Every --json output goes through a strict parser; ±∞ are "inf" / "-inf"."""
    region = "--region=0.48:0.52,0.43:0.47,-19.42:-19.38,0.2522:0.2609,-0.0724:-0.0637,0.0044:0.0131"
    box = strict_json(run("ik", "examples/thesis6/robot.toml", "--cable-model", "catenary", region, "--json",
                          check_code=0).stdout)
    assert box["configurations"] and box["notes"] and "tension_max" in box["notes"][0]
    outputs = [
        run("check", "examples/thesis6/robot.toml", "--json", check_code=0),
        run("ik", "examples/point_mass/robot.toml", "--pose", "2,1.5,1,0,0,0", "--json", check_code=0),
        run("ik", "examples/cogiro/robot.toml", "--pose", "0.1,0,2,0,0,0", "--cable-model", "catenary", "--json",
            check_code=0),
        run("tensions", "examples/ipanema2/robot.toml", "--pose", "0,0,3,0,0,0", "--wrench", "5000,0,0,0,0,0",
            "--json", check_code=1),
        run("collide", "examples/obstacle/pillar.toml", "--pose", "2,0,1.5,0,0,0", "--json", check_code=1),
        run("analyze", "examples/point_mass/analysis.toml", "--json", "--no-progress", "--out",
            str(tmp_path / "a"), check_code=1),
        run("pave", "examples/point_mass/robot.toml", "--constraint", "cable_length", "--region=0:4,0:3,0:2.5,0,0,0",
            "--eps", "0.5,0.1", "--json", "--no-progress", "--out", str(tmp_path / "p.npz"), check_code=1),
    ]
    for p in outputs:
        strict_json(p.stdout)
    strict_json((tmp_path / "a" / "result.json").read_text())
    strict_json((tmp_path / "p.json").read_text())


def test_max_distance_to_chord_is_to_the_segment() -> None:
    """Issue 12 item 5: a slack cable under a nearly vertical chord dips a quarter of a metre below A,
    while its distance to the chord's line (the thesis's maximal sag) is 8 mm."""
    from funis.cable import catenary_end_forces
    f = catenary_end_forces(0.01, 10, 10.5, 1e6, 1)
    assert abs(f["max_sag"] - 0.008) < 5e-4
    assert 0.2 < f["max_distance_to_chord"] < 0.3


def _thesis6_job(tmp_path: Path) -> Path:
    for name in ("robot.toml", "analysis.toml"):
        (tmp_path / name).write_text((Path("examples/thesis6") / name).read_text())
    return tmp_path / "analysis.toml"


def test_resume_refuses_a_checkpoint_of_other_inputs(tmp_path: Path) -> None:
    """Issue 12 item 6: with length_min changed from 19.5 to 20.5, or min_deg = 15 added, a resume said
    VALID or UNDETERMINED where a fresh run says INVALID. The checkpoint records its inputs."""
    job = _thesis6_job(tmp_path)
    out = str(tmp_path / "out")
    run("analyze", str(job), "--out", out, "--max-boxes", "40", "--no-progress")
    robot = tmp_path / "robot.toml"
    robot.write_text(robot.read_text().replace("length_min = 19.5 ", "length_min = 20.5 "))
    p = run("analyze", str(job), "--out", out, "--resume", "--no-progress", check_code=2)
    assert "length_min" in p.stderr and "19.5 in the checkpoint, 20.5 now" in p.stderr and "Traceback" not in p.stderr
    assert json.loads(run("analyze", str(job), "--out", out, "--json", "--no-progress").stdout)["verdict"] == "invalid"
    robot.write_text(robot.read_text().replace("length_min = 20.5 ", "length_min = 19.5 "))
    run("analyze", str(job), "--out", out, "--max-boxes", "40", "--no-progress")
    job.write_text(job.read_text().replace('kind = "inclination"', 'kind = "inclination"\nmin_deg = 15'))
    p = run("analyze", str(job), "--out", out, "--resume", "--no-progress", check_code=2)
    assert "constraints[1].min" in p.stderr, p.stderr


def test_resume_refuses_a_damaged_checkpoint(tmp_path: Path) -> None:
    """Issue 12 item 6: dropped pending boxes and bad bitmasks were accepted and gave VALID over volume
    nobody examined; a checkpoint edited or damaged after it was written is now refused."""
    job = _thesis6_job(tmp_path)
    out = tmp_path / "out"
    run("analyze", str(job), "--out", str(out), "--max-boxes", "40", "--no-progress")
    checkpoint = out / "checkpoint.json"
    data = json.loads(checkpoint.read_text())
    assert data["body"]["paving"]["pending"], "the budget leaves pending boxes"
    data["body"]["paving"]["pending"].pop()
    checkpoint.write_text(json.dumps(data))
    p = run("analyze", str(job), "--out", str(out), "--resume", "--no-progress", check_code=2)
    assert "modified or damaged" in p.stderr, p.stderr


def test_one_run_per_output_folder_and_the_resume_hint_keeps_it(tmp_path: Path) -> None:
    """Issue 12 item 6: a second run in the same folder mixed files; an interrupted run's hint dropped
    --out (the thesis6 crossing-limits case: 16 k boxes at 0.4 m / 8°, half a million at half that; refined to
    a quarter of it, the run is still going when interrupted 3 s later)."""
    import fcntl
    import os
    import signal
    import subprocess
    import time

    from ..conftest import funis_command

    robot = Path("examples/thesis6/robot.toml").read_text().replace("length_min = 19.5", "length_min = 21.0")
    (tmp_path / "robot.toml").write_text(robot.replace("length_max = 28.72", "length_max = 27.0"))
    job = tmp_path / "job.toml"
    job.write_text(
        'robot = "robot.toml"\n[workspace]\nposition = [[-3, 3], [-2, -0.5], [-24, -18]]\n'
        'orientation_deg = [[-1, 16], [-11, 11], [-1, 11]]\n[[constraint]]\nkind = "cable_length"\n'
        '[solver]\neps_position = 0.4\neps_orientation_deg = 8\ntraversal = "exhaustive"\n')
    out = tmp_path / "out"
    out.mkdir()
    with open(out / ".funis.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        p = run("analyze", str(job), "--out", str(out), "--no-progress", check_code=2)
        assert "another funis run" in p.stderr, p.stderr
    run("analyze", str(job), "--out", str(out), "--no-progress", check_code=1)
    # A refinement interrupted with Ctrl-C: the hint repeats the output folder and ε.
    proc = subprocess.Popen([*funis_command(), "analyze", str(job), "--out", str(out), "--refine-eps", "0.1,2deg",
                             "--no-progress"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    time.sleep(3)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert f"--out {out} --refine-eps 0.1,2deg" in err, err


def test_check_given_a_job_file_says_a_robot_file_is_expected() -> None:
    """Issue 12 item 7: `funis check JOB` said "`constraint`: unknown key"."""
    p = run("check", "examples/thesis6/analysis.toml", check_code=2)
    assert "this is a job file" in p.stderr and "a robot file is expected" in p.stderr, p.stderr
    assert "Traceback" not in p.stderr


def test_a_pose_beyond_a_million_metres_is_refused_not_a_panic() -> None:
    """Issue 19: `funis collide JOB --pose 1e308,...` panicked (`invalid interval [inf, inf]`)."""
    for command in (["collide", "examples/obstacle/pillar.toml"], ["ik", "examples/thesis6/robot.toml"]):
        p = run(*command, "--pose", "1e308,0,1.5,0,0,0", check_code=2)
        assert "beyond" in p.stderr and "Traceback" not in p.stderr and "panic" not in p.stderr, p.stderr
