"""End-to-end tests of the ``funis`` command: outputs, exit codes, errors without tracebacks."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

from ..conftest import funis_command


def run(*args: str, check_code: int | None = None) -> subprocess.CompletedProcess:
    p = subprocess.run([*funis_command(), *args], capture_output=True, text=True, timeout=300)
    if check_code is not None:
        assert p.returncode == check_code, (p.returncode, p.stdout, p.stderr)
    return p


def test_help_states_units() -> None:
    p = run("--help", check_code=0)
    assert "units: m, rad" in p.stdout and "exit codes" in p.stdout
    for command in ("check", "ik", "tensions", "analyze", "pave", "plot", "synthesize", "check-poses", "trajectory",
                    "report"):
        h = run(command, "--help", check_code=0).stdout
        assert "units" in h


def test_check_and_json() -> None:
    p = run("check", "examples/cogiro/robot.toml", check_code=0)
    assert "cogiro" in p.stdout and "valid robot file" in p.stdout
    d = json.loads(run("check", "examples/cogiro/robot.toml", "--json", check_code=0).stdout)
    assert len(d["cables"]) == 8 and len(d["cables"][0]["exit_point"][0]) == 2


def test_ik() -> None:
    d = json.loads(run("ik", "examples/point_mass/robot.toml", "--pose", "2,1.5,1,0,0,0", "--json", check_code=0).stdout)
    assert abs(d["lengths"][0] - (4 + 2.25 + 4) ** 0.5) < 1e-12
    p = run("ik", "examples/thesis6/robot.toml", "--pose", "0,-1.25,-21,7.5,0,5", "--deg", check_code=0)
    assert "23.8" in p.stdout


def test_tensions() -> None:
    d = json.loads(run("tensions", "examples/ipanema2/robot.toml", "--pose", "0,0,3,0,0,0", "--method", "lp-max",
                       "--json", check_code=0).stdout)
    assert d["feasible"] and len(d["tensions"]) == 8 and max(d["tensions"]) <= 200
    p = run("tensions", "examples/ipanema2/robot.toml", "--pose", "0,0,3,0,0,0", "--wrench", "5000,0,0,0,0,0", check_code=1)
    assert "INFEASIBLE" in p.stdout
    d = json.loads(run("tensions", "examples/ipanema2/robot.toml", "--pose", "0,0,3,0,0,0", "--wrench", "5000,0,0,0,0,0",
                       "--json", check_code=1).stdout)
    assert not d["feasible"] and d["message"]
    run("tensions", "examples/ipanema2/robot.toml", "--pose", "0,0,3", check_code=2)


def test_analyze_json_and_exit_codes(tmp_path) -> None:
    p = run("analyze", "examples/thesis6/analysis.toml", "--json", "--out", str(tmp_path / "a"), check_code=0)
    d = json.loads(p.stdout)
    for key in ("verdict", "witness", "counts", "volumes", "time_s", "boxes_file"):
        assert key in d
    assert d["verdict"] == "valid" and d["witness"] is None
    p = run("analyze", "examples/point_mass/analysis.toml", "--json", "--out", str(tmp_path / "b"), check_code=1)
    d = json.loads(p.stdout)
    assert d["verdict"] == "invalid" and d["witness"]["constraint"]
    assert (tmp_path / "b" / "boxes.npz").is_file() and (tmp_path / "b" / "result.json").is_file()
    p = run("analyze", "examples/thesis6/sew_tolerances.toml", "--out", str(tmp_path / "c"), "--no-progress", check_code=1)
    assert "NOT CERTIFIABLE" in p.stdout and "counterexample: a robot within the tolerances fails sew" in p.stdout
    assert json.loads((tmp_path / "c" / "result.json").read_text())["counterexample"]["constraint"] == "sew"


def test_analyze_resume_and_refine(tmp_path) -> None:
    out = str(tmp_path / "r")
    d = json.loads(run("analyze", "examples/point_mass/analysis.toml", "--json", "--out", out, "--max-boxes", "1000").stdout)
    assert d["status"] == "box_budget_exhausted"
    d = json.loads(run("analyze", "examples/point_mass/analysis.toml", "--json", "--out", out, "--resume").stdout)
    assert d["status"] == "complete"
    d2 = json.loads(run("analyze", "examples/point_mass/analysis.toml", "--json", "--out", out,
                        "--refine-eps", "0.025,1deg").stdout)
    assert d2["volumes"]["undetermined"] < d["volumes"]["undetermined"]


def test_pave_and_plot(tmp_path) -> None:
    out = tmp_path / "p.npz"
    p = run("pave", "examples/thesis6/robot.toml", "--constraint", "inclination:max_deg=38", "--constraint", "cable_length",
            "--region=-3:3,-2:-0.5,-24:-18,7.5,0,5", "--deg", "--eps", "0.2,2", "--out", str(out), check_code=1)
    assert "pave thesis6" in p.stdout and out.is_file() and out.with_suffix(".json").is_file()
    png = tmp_path / "p.png"
    run("plot", str(out), "--slice", "z=-21", "--out", str(png), check_code=0)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    run("plot", str(out), "--axes", "x,z", "--out", str(tmp_path / "xz.png"), check_code=0)


def test_bad_input_exits_2_without_traceback(tmp_path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text("[platform]\nmass = \"heavy\"\n")
    p = run("check", str(bad), check_code=2)
    assert f"{bad}:2: `platform.mass`" in p.stderr and "Traceback" not in p.stderr
    p = run("check", str(tmp_path / "none.toml"), check_code=2)
    assert "cannot read" in p.stderr and "Traceback" not in p.stderr
    p = run("ik", "examples/thesis6/robot.toml", "--pose", "1,2", check_code=2)
    assert "--pose" in p.stderr and "Traceback" not in p.stderr
    p = run("pave", "examples/thesis6/robot.toml", "--constraint", "nope", "--region", "0:1,0:1,0:1,0,0,0",
            "--eps", "0.1,0.1", "--out", str(tmp_path / "x.npz"), check_code=2)
    assert "unknown constraint" in p.stderr
    p = run("plot", str(tmp_path / "none.npz"), "--out", str(tmp_path / "x.png"), check_code=2)
    assert "Traceback" not in p.stderr
    run("analyze", "examples/point_mass/analysis.toml", "--resume", "--out", str(tmp_path / "empty"), check_code=2)
    for option in ("--max-boxes=-1", "--threads=x", "--max-time=0", "--counterexamples=-1"):
        p = run("analyze", "examples/point_mass/analysis.toml", option, "--out", str(tmp_path / "o"), check_code=2)
        assert option.split("=")[0] in p.stderr and "Traceback" not in p.stderr
    run("frobnicate", check_code=2)


def test_ctrl_c_stops_cleanly_and_the_run_resumes(tmp_path) -> None:
    import signal
    import time
    from pathlib import Path

    robot = Path("examples/thesis6/robot.toml").read_text().replace("length_min = 19.5", "length_min = 21.0")
    robot = robot.replace("length_max = 28.72", "length_max = 27.0")
    (tmp_path / "robot.toml").write_text(robot)
    job = tmp_path / "job.toml"
    job.write_text(
        'robot = "robot.toml"\n[workspace]\nposition = [[-3, 3], [-2, -0.5], [-24, -18]]\n'
        "orientation_deg = [[-1, 16], [-11, 11], [-1, 11]]\n[[constraint]]\nkind = \"cable_length\"\n"
        f'[solver]\neps_position = 0.05\ntraversal = "exhaustive"\n[output]\ndir = "{tmp_path / "out"}"\n'
    )
    p = subprocess.Popen([*funis_command(), "analyze", str(job), "--no-progress", "--json"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(2.0)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 1, (out, err)
    d = json.loads(out)
    assert d["status"] == "interrupted" and d["counts"]["pending"] > 0
    assert (tmp_path / "out" / "checkpoint.json").is_file()
    d2 = json.loads(run("analyze", str(job), "--json", "--resume", "--max-boxes", "1000", check_code=1).stdout)
    assert d2["counts"]["evaluated"] >= d["counts"]["evaluated"] + 1000


def test_every_bundled_job_and_robot_file_reads() -> None:
    from pathlib import Path

    import funis

    jobs = sorted(p for p in Path("examples").glob("*/*.toml") if "robot" not in p.name)
    robots = sorted(Path("examples").glob("*/*robot*.toml"))
    assert len(jobs) >= 14 and len(robots) >= 6
    for path in jobs:
        if path.parent.name == "synthesis":
            funis.SynthesisJob.from_file(path)
        elif path.parent.name == "trajectory":
            funis.TrajectoryJob.from_file(path)
        else:
            funis.Job.from_file(path)
    for path in robots:
        funis.Robot.from_file(path)


def test_statics_jobs_of_the_suspended_examples(tmp_path) -> None:
    # CoGiRo's SEW and SECW jobs are valid everywhere (both proven); thesis6's
    # SECW job (surveyed robot) completes with inside boxes and no box outside.
    for kind in ("sew", "secw"):
        d = json.loads(run("analyze", f"examples/cogiro/{kind}.toml", "--json", "--out", str(tmp_path / kind),
                           check_code=0).stdout)
        assert d["verdict"] == "valid" and d["constraints"][-1] == kind
        # Margins: lengths (m) and tensions (N) for SEW, none for SECW (scale-free).
        margins = {m["constraint"]: m for m in d["margins"]}
        assert margins["cable_length"]["unit"] == "m" and margins["cable_length"]["min"] > 0
        assert (kind == "sew") == ("sew" in margins)
    d = json.loads(run("analyze", "examples/thesis6/secw.toml", "--json", "--out", str(tmp_path / "t6"),
                       check_code=1).stdout)
    assert d["status"] == "complete" and d["counts"]["inside"] > 0 and d["counts"]["outside"] == 0
    # The summary states the margin; --no-margins leaves it out.
    out = run("analyze", "examples/thesis6/sew.toml", "--no-progress", "--out", str(tmp_path / "m")).stdout
    assert "margin: sew keeps the tensions from their limits by at least" in " ".join(out.split())
    run("plot", str(tmp_path / "m"), "--margin", "sew", "--out", str(tmp_path / "m.png"), check_code=0)
    assert (tmp_path / "m.png").stat().st_size > 0
    p = run("plot", str(tmp_path / "m"), "--margin", "wfw", "--out", str(tmp_path / "x.png"), check_code=2)
    assert "saved: sew" in p.stderr and "Traceback" not in p.stderr
    d = json.loads(run("analyze", "examples/thesis6/sew.toml", "--json", "--no-margins", "--out",
                       str(tmp_path / "n")).stdout)
    assert d["margins"] == []


def test_catenary_ik_fk_and_plot(tmp_path) -> None:
    d = json.loads(run("ik", "examples/cogiro/robot.toml", "--pose", "0.2,-0.1,2,0,0,0", "--cable-model", "catenary",
                       "--json", "--plot", str(tmp_path / "cables.png"), check_code=0).stdout)
    assert len(d["unstretched_lengths"]) == 8 and d["status"] == ["taut"] * 8 and d["residual"] < 1e-6
    assert all(0.0 < s < 0.05 for s in d["max_sag"]) and (tmp_path / "cables.png").stat().st_size > 10_000
    lengths = ",".join(repr(x) for x in d["unstretched_lengths"])
    f = json.loads(run("fk", "examples/cogiro/robot.toml", "--lengths", lengths, "--start", "0,0,2.1,0,0,0",
                       "--json", check_code=0).stdout)
    assert max(abs(a - b) for a, b in zip(f["pose"], [0.2, -0.1, 2, 0, 0, 0], strict=True)) < 1e-7
    p = run("fk", "examples/cogiro/robot.toml", "--lengths", "1,2", "--start", "0,0,2,0,0,0", check_code=2)
    assert "8 finite" in p.stderr and "Traceback" not in p.stderr
    p = run("ik", "examples/cogiro/robot.toml", "--pose", "0,0,8,0,0,0", "--cable-model", "catenary", check_code=2)
    assert "did not converge" in p.stderr or "no " in p.stderr, p.stderr
    assert "Traceback" not in p.stderr


def test_cable_obstacle_job_and_collide(tmp_path) -> None:
    d = json.loads(run("analyze", "examples/obstacle/cables.toml", "--json", "--out", str(tmp_path / "c"),
                       check_code=0).stdout)
    assert d["verdict"] == "valid" and d["constraints"] == ["cable_obstacle"]
    # The cables' proven clearance (m), in the JSON and the summary.
    (m,) = d["margins"]
    assert m["constraint"] == "cable_obstacle" and m["unit"] == "m" and 0 < m["min"] <= m["median"]
    out = run("analyze", "examples/obstacle/cables.toml", "--no-progress", "--out", str(tmp_path / "s")).stdout
    assert "keeps the cables clear of the obstacle beyond their radius" in " ".join(out.split())
    # Extended to x = 1 m: invalid, and the witness names the cable.
    job = Path("examples/obstacle/cables.toml").read_text().replace("[[-3.0, -0.5]", "[[-3.0, 1.0]")
    job = job.replace('"../cogiro/robot.toml"', f'"{Path("examples/cogiro/robot.toml").resolve()}"')
    extended = tmp_path / "extended.toml"
    extended.write_text(job.replace('"pillar.stl"', f'"{Path("examples/obstacle/pillar.stl").resolve()}"'))
    d = json.loads(run("analyze", str(extended), "--json", "--out", str(tmp_path / "e"), check_code=1).stdout)
    assert d["verdict"] == "invalid" and d["witness"]["culprit"] == "cable 6 meets the obstacle"
    run("collide", "examples/obstacle/cables.toml", "--pose=-2,0,1.5,0,0,0", check_code=0)
    # The platform centred in the pillar with every cable clear of it (its attachment points are outside).
    run("collide", "examples/obstacle/cables.toml", "--pose=2.5,0,1.5,0,0,0", check_code=0)
    # Cable 1's attachment point at the pillar's axis: proven colliding.
    d = json.loads(run("collide", "examples/obstacle/cables.toml", "--pose=1.9968,0.4928,1.5,0,0,0", "--json",
                       check_code=1).stdout)
    assert d["verdict"] == "violated"
    p = run("pave", "examples/cogiro/robot.toml", "--constraint", "cable_obstacle", "--region",
            "0:1,0:1,1:2,0:0,0:0,0:0", "--eps", "0.5,1", "--out", str(tmp_path / "b.npz"), check_code=2)
    assert "obstacle_mesh" in p.stderr and "Traceback" not in p.stderr


def test_cable_cable_job_pave_and_collide(tmp_path) -> None:
    job = "examples/cogiro/cable_cable.toml"
    d = json.loads(run("analyze", job, "--json", "--out", str(tmp_path / "c"), check_code=1).stdout)
    # No box where cables always meet, but a pose where they do: the task must change.
    assert d["verdict"] == "not_certifiable" and d["constraints"] == ["cable_cable"]
    assert d["counts"]["inside"] > 0 and d["counts"]["outside"] == 0
    assert d["counterexample"]["culprit"] == "cables 6 and 8 meet"
    run("collide", job, "--pose=" + ",".join(map(repr, d["counterexample"]["pose"])), check_code=1)
    # Cable 8 through cable 6 near its attachment point, and a pose just clear of it.
    pose = "--pose=-0.96875,-0.59375,2.84375,0,-9.0625,{}"
    p = run("collide", job, "--deg", pose.format(-29.8), check_code=1)
    assert "cables 6 and 8 meet" in p.stdout
    d = json.loads(run("collide", job, "--deg", pose.format(-29.8), "--json", check_code=1).stdout)
    assert d["details"] == [{"constraint": "cable_cable", "verdict": "outside", "culprit": "cables 6 and 8 meet"}]
    run("collide", job, "--deg", pose.format(-29.2), check_code=0)
    # From the command line, with a radius (m): thicker cables, a wider undetermined band.
    d = json.loads(run("pave", "examples/cogiro/robot.toml", "--constraint", "cable_cable:cable_radius=0.01",
                       "--region=-1:1,-1:1,2:3,0:0,0:0,0:0", "--eps", "0.5,1", "--json", "--out", str(tmp_path / "b.npz"),
                       check_code=0).stdout)
    assert d["counts"]["inside"] > 0 and d["counts"]["undetermined"] == 0
    p = run("pave", "examples/cogiro/robot.toml", "--constraint", "cable_cable:width=1", "--region",
            "0:1,0:1,1:2,0:0,0:0,0:0", "--eps", "0.5,1", "--out", str(tmp_path / "x.npz"), check_code=2)
    assert "`width`: unknown key" in p.stderr and "Traceback" not in p.stderr
    p = run("pave", "examples/cogiro/robot.toml", "--constraint", "cable_cable:cable_radius=-0.01", "--region",
            "0:1,0:1,1:2,0:0,0:0,0:0", "--eps", "0.5,1", "--out", str(tmp_path / "n.npz"), check_code=2)
    assert "expected a cable radius ≥ 0 (m)" in p.stderr and "Traceback" not in p.stderr
    # Sagging cables: each in a cylinder around its chord of the radius the inverse model bounds; the
    # pose just clear of the straight cables is no longer proven so.
    catenary = tmp_path / "catenary.toml"
    catenary.write_text(Path(job).read_text().replace('robot = "robot.toml"',
                                                      f'robot = "{Path("examples/cogiro/robot.toml").resolve()}"\n'
                                                      'cable_model = "catenary"'))
    run("collide", str(catenary), "--pose=0,0,2,0,0,0", check_code=0)
    p = run("collide", str(catenary), "--deg", pose.format(-29.2), check_code=1)
    assert "UNDETERMINED" in p.stdout and "cables 6 and 8 not proven apart" in p.stdout


def test_cable_platform_job_and_collide(tmp_path) -> None:
    job = "examples/obstacle/cable_platform.toml"
    d = json.loads(run("analyze", job, "--json", "--out", str(tmp_path / "c"), check_code=0).stdout)
    assert d["verdict"] == "valid" and d["constraints"] == ["cable_platform"]
    run("collide", job, "--pose=0.5,0.2,2,0,0,0", check_code=0)
    # Upside down, the cables rise through the body: proven colliding.
    p = run("collide", job, "--deg", "--pose=0,0,2,180,0,0", check_code=1)
    assert "meets the platform" in p.stdout
    # Sagging cables: proven clear too, section by section in the platform frame.
    catenary = tmp_path / "catenary.toml"
    catenary.write_text(Path(job).read_text().replace(
        'robot = "../cogiro/robot.toml"',
        f'robot = "{Path("examples/cogiro/robot.toml").resolve()}"\ncable_model = "catenary"').replace(
        'platform_mesh = "body.stl"', f'platform_mesh = "{Path("examples/obstacle/body.stl").resolve()}"'))
    p = run("collide", str(catenary), "--deg", "--pose=0,0,2,3,2,-4", check_code=0)
    assert "cable_platform SATISFIED" in p.stdout
    bad = tmp_path / "bad.toml"
    bad.write_text(Path(job).read_text().replace("attachment_clearance = 0.02", "attachment_clearance = -1")
                   .replace('robot = "../cogiro/robot.toml"', f'robot = "{Path("examples/cogiro/robot.toml").resolve()}"'))
    p = run("analyze", str(bad), check_code=2)
    assert "attachment_clearance" in p.stderr and "positive" in p.stderr and "Traceback" not in p.stderr


def test_design_clash_makes_the_job_invalid(tmp_path) -> None:
    # The pillar moved into the required workspace: no control avoids it (thesis 4.2.5).
    job = Path("examples/obstacle/cables.toml").read_text()
    job = job.replace('robot = "../cogiro/robot.toml"', f'robot = "{Path("examples/cogiro/robot.toml").resolve()}"')
    job = job.replace('obstacle_mesh = "pillar.stl"', f'obstacle_mesh = "{Path("examples/obstacle/pillar.stl").resolve()}"')
    moved = tmp_path / "moved.toml"
    moved.write_text(job.replace("obstacle_translation = [2.5, 0.0, 0.0]", "obstacle_translation = [-2.0, 0.0, 0.0]"))
    p = run("analyze", str(moved), "--out", str(tmp_path / "m"), check_code=1)
    assert "INVALID" in p.stdout and "design: obstacle/required workspace" in p.stdout and "meet" in p.stdout
    d = json.loads((tmp_path / "m" / "result.json").read_text())
    assert d["design"] == [{"kind": "obstacle/workspace", "cable": None, "constraint": 0, "contact": "meets"}]


def test_catenary_sew_job(tmp_path) -> None:
    d = json.loads(run("analyze", "examples/cogiro/sew_catenary.toml", "--json", "--out", str(tmp_path / "c"),
                       check_code=0).stdout)
    assert d["verdict"] == "valid" and d["counts"]["inside"] > 0
    job = Path("examples/cogiro/sew_catenary.toml").read_text().replace(
        'robot = "robot.toml"', f'robot = "{Path("examples/thesis6/robot_surveyed.toml").resolve()}"')
    bad = tmp_path / "bad.toml"
    bad.write_text(job.replace('cable_model = "catenary"', 'cable_model = "chain"'))
    p = run("analyze", str(bad), check_code=2)
    assert "cable_model" in p.stderr and "chain" in p.stderr and "Traceback" not in p.stderr


def test_catenary_ik_over_a_pose_box() -> None:
    region = "-0.05:0.05,-0.05:0.05,1.95:2.05,-0.5:0.5,-0.5:0.5,-0.5:0.5"
    d = json.loads(run("ik", "examples/cogiro/robot.toml", f"--region={region}", "--deg", "--cable-model",
                       "catenary", "--json", check_code=0).stdout)
    # CoGiRo's tension_min (100 N) leaves every cable taut: one configuration (issue 12: every limit).
    assert d["roles"] == ["taut"] * 8 and len(d["configurations"]) == 1 and not d["notes"]
    for c in d["configurations"]:
        assert all(lo <= hi for lo, hi in c["unstretched_length"])
    text = run("ik", "examples/cogiro/robot.toml", f"--region={region}", "--deg", "--cable-model", "catenary",
               check_code=0).stdout
    assert "configurations" in text and "impossible" in text and "L0 to" in text
    p = run("ik", "examples/cogiro/robot.toml", f"--region={region}", check_code=2)
    assert "--cable-model catenary" in p.stderr and "Traceback" not in p.stderr
    p = run("ik", "examples/cogiro/robot.toml", "--region", "0:1,0:1", "--cable-model", "catenary", check_code=2)
    assert "--region" in p.stderr and "Traceback" not in p.stderr


def test_platform_obstacle_job_collide_and_mesh_errors(tmp_path) -> None:
    from pathlib import Path

    d = json.loads(run("analyze", "examples/obstacle/pillar.toml", "--json", "--out", str(tmp_path / "a"),
                       check_code=0).stdout)
    assert d["verdict"] == "valid"
    job = Path("examples/obstacle/pillar.toml").read_text()
    near = tmp_path / "near.toml"
    near.write_text(job.replace("[[-3.0, 1.0]", "[[-3.0, 2.0]").replace('robot = "../cogiro/robot.toml"',
                    f'robot = "{Path("examples/cogiro/robot.toml").resolve()}"')
                    .replace('"platform.stl"', f'"{Path("examples/obstacle/platform.stl").resolve()}"')
                    .replace('"pillar.stl"', f'"{Path("examples/obstacle/pillar.stl").resolve()}"'))
    d = json.loads(run("analyze", str(near), "--json", "--out", str(tmp_path / "b"), check_code=1).stdout)
    assert d["verdict"] == "invalid" and d["witness"]["constraint"] == "platform_obstacle"
    assert d["witness"]["region"][0][1] > 1.75 - 1e-9   # the platform's face reaches the pillar's at x = 1.75 m
    d = json.loads(run("collide", "examples/obstacle/pillar.toml", "--pose", "2,0,1.5,0,0,0", "--json",
                       check_code=1).stdout)
    assert d["verdict"] == "violated"
    run("collide", "examples/obstacle/pillar.toml", "--pose", "0,0,1.5,0,0,0", check_code=0)
    # A mesh that is not closed: the error names the file, the key and the problem.
    open_mesh = tmp_path / "open.stl"
    lines = Path("examples/obstacle/pillar.stl").read_text().splitlines()
    open_mesh.write_text("\n".join(lines[:1] + lines[8:]) + "\n")   # drop the first facet
    bad = tmp_path / "bad.toml"
    bad.write_text(near.read_text().replace(str(Path("examples/obstacle/pillar.stl").resolve()), str(open_mesh)))
    p = run("analyze", str(bad), check_code=2)
    assert "open.stl" in p.stderr and "not closed" in p.stderr and "obstacle_mesh" in p.stderr, p.stderr
    assert "Traceback" not in p.stderr
