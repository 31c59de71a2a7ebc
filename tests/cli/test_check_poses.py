"""Issue 19 item 2: ``funis check-poses`` decides a list of poses as grid mode does, with the culprit,
as a table, CSV or JSON."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import funis
import numpy as np

from .test_cli import run

IPANEMA2 = "examples/ipanema2/robot.toml"


def test_check_poses_agrees_with_grid_mode_and_names_the_culprit(tmp_path: Path) -> None:
    rng = np.random.default_rng(19)
    poses = np.column_stack([rng.uniform(-5, 5, 300), rng.uniform(-4, 4, 300), rng.uniform(1.5, 4.5, 300),
                             rng.uniform(-10, 10, (300, 3))])
    poses[0] = [9, 0, 3, 0, 0, 0]   # cable 1 too long
    file = tmp_path / "poses.csv"
    file.write_text("# a comment\nx,y,z,roll,pitch,yaw\n" + "\n".join(",".join(map(repr, p)) for p in poses.tolist()) + "\n")
    out = tmp_path / "verdicts.csv"
    p = run("check-poses", IPANEMA2, str(file), "--constraint", "cable_length", "--constraint", "wcw", "--deg",
            "--out", str(out), check_code=1)
    assert "300 poses" in p.stdout and "260 more in the file" in p.stdout
    rows = list(csv.DictReader(out.open()))
    radians = np.column_stack([poses[:, :3], np.radians(poses[:, 3:])])
    expected = funis.evaluate_poses(IPANEMA2, ["cable_length", "wcw"], radians)
    names = {1: "inside", 0: "outside", 2: "undetermined"}
    assert [r["verdict"] for r in rows] == [names[int(c)] for c in expected]
    assert [float(rows[k]["yaw"]) for k in range(5)] == list(poses[:5, 5])   # as written: degrees
    assert rows[0]["constraint"] == "cable_length, wcw" and rows[0]["culprit"].startswith("cable 1 is too long")
    assert {r["verdict"] for r in rows} >= {"inside", "outside"}
    d = json.loads(run("check-poses", "examples/ipanema2/wcw.toml", str(file), "--deg", "--json", check_code=1).stdout)
    assert len(d) == 300 and d[0]["constraints"][0]["constraint"] == "wcw"


def test_check_poses_errors_say_where(tmp_path: Path) -> None:
    file = tmp_path / "poses.csv"
    file.write_text("x,y,z,roll,pitch,yaw\n0,0,3,0,0,0\n0,0,3,0,0\n")
    p = run("check-poses", "examples/ipanema2/wcw.toml", str(file), check_code=2)
    assert f"{file}:3: expected 6 finite numbers" in p.stderr and "Traceback" not in p.stderr
    file.write_text("0,0,3,0,0,nan\n")
    assert f"{file}:1:" in run("check-poses", "examples/ipanema2/wcw.toml", str(file), check_code=2).stderr
    file.write_text("0,0,3,0,0,0\n")
    p = run("check-poses", IPANEMA2, str(file), check_code=2)
    assert "is a robot file: name the constraints with --constraint" in p.stderr
    run("check-poses", "examples/ipanema2/wcw.toml", str(file), check_code=0)
    run("check-poses", "examples/ipanema2/wcw.toml", str(file), "--out", str(tmp_path / "v.txt"), check_code=2)
