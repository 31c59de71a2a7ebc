"""Issue 19 item 4: the listed bad inputs end with a clean error (exit 2, what to fix, no traceback),
and ``pave`` exits like ``analyze``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from .test_cli import run

PM = "examples/point_mass/robot.toml"
PAVE = ["pave", PM, "--constraint", "cable_length", "--region=0:4,0:3,0:2.5,0,0,0", "--eps", "0.5,0.1", "--no-progress"]


@pytest.fixture(scope="module")
def boxes(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("h") / "p.npz"
    run(*PAVE, "--out", str(out))
    return out


@pytest.mark.parametrize("args, message", [
    (["--out", "{tmp}"], "is a folder; give the name of the file"),
    (["--out", "{tmp}/p"], "expected a file name ending in .npz"),
    (["--out", "{tmp}/file/p.npz"], "is a file, not a folder"),
    (["--out", "{tmp}/p.npz", "--threads", "-1"], "expected a whole number ≥ 0"),
    (["--out", "{tmp}/p.npz", "--threads", "100000"], "at most 4096 threads"),
    (["--out", "{tmp}/p.npz", "--max-boxes", "-1"], "expected a whole number ≥ 0"),
    (["--out", "{tmp}/p.npz", "--max-boxes", "99999999999999999999"], "expected a whole number ≥ 0"),
    (["--out", "{tmp}/p.npz", "--max-time", "nan"], "positive number of seconds"),
    (["--out", "{tmp}/p.npz", "--max-time", "-1"], "positive number of seconds"),
])
def test_pave_options_are_checked(tmp_path: Path, args: list[str], message: str) -> None:
    (tmp_path / "file").write_text("")
    p = run(*PAVE, *(a.format(tmp=tmp_path) for a in args), check_code=2)
    assert message in p.stderr and "Traceback" not in p.stderr, p.stderr


def test_pave_exits_like_analyze(tmp_path: Path) -> None:
    d = json.loads(run(*PAVE, "--out", str(tmp_path / "p.npz"), "--json", check_code=1).stdout)
    assert d["verdict"] != "valid"
    run("pave", PM, "--constraint", "cable_length", "--region=1.5:2.5,1:2,0.5:1,0,0,0", "--eps", "0.5,0.1",
        "--no-progress", "--out", str(tmp_path / "v.npz"), check_code=0)


def test_a_workspace_beyond_the_floats_is_refused(tmp_path: Path) -> None:
    p = run("pave", PM, "--constraint", "cable_length", "--region=-1e300:1e300,-1e300:1e300,-1e300:1e300,0,0,0",
            "--eps", "0.5,0.1", "--out", str(tmp_path / "p.npz"), check_code=2)
    assert "x reaches beyond ±1e6 m" in p.stderr and "Traceback" not in p.stderr
    p = run("pave", PM, "--constraint", "cable_length", "--region=0:1,0:1,0:1,0,0,-1e300:1e300", "--deg",
            "--eps", "0.5,1", "--out", str(tmp_path / "p.npz"), check_code=2)   # was a run that never ended
    assert "yaw reaches beyond ±360°" in p.stderr
    job = tmp_path / "job.toml"
    job.write_text(f'robot = "{Path(PM).resolve()}"\n[workspace]\nposition = [[0, 1e300], [0, 1e300], [0, 1e300]]\n'
                   '[[constraint]]\nkind = "cable_length"\n')
    p = run("analyze", str(job), "--out", str(tmp_path / "a"), check_code=2)
    assert f"{job}:2: `workspace`" in p.stderr and "beyond ±1e6 m" in p.stderr


def test_output_folders_and_result_files_are_checked(tmp_path: Path, boxes: Path) -> None:
    (tmp_path / "file").write_text("")
    p = run("analyze", "examples/point_mass/analysis.toml", "--out", str(tmp_path / "file"), check_code=2)
    assert "is a file, not a folder" in p.stderr
    truncated = tmp_path / "t.npz"
    truncated.write_bytes(boxes.read_bytes()[:300])
    p = run("plot", str(truncated), "--out", str(tmp_path / "t.png"), check_code=2)
    assert "damaged or not a .npz" in p.stderr and "Traceback" not in p.stderr
    p = run("plot", str(boxes), "--out", str(tmp_path / "t.xyz"), check_code=2)
    assert "ending in .png, .svg, .pdf" in p.stderr
    p = run("plot", str(boxes), "--out", str(tmp_path), check_code=2)
    assert "is a folder" in p.stderr


def test_a_zero_stiffness_is_refused_by_check_where_it_is_written(tmp_path: Path) -> None:
    robot = tmp_path / "k0.toml"
    robot.write_text(Path("examples/cogiro/robot.toml").read_text().replace("axial_stiffness = [139486.7, 984612.0]",
                                                                            "axial_stiffness = 0"))
    p = run("check", str(robot), check_code=2)
    assert f"{robot}:" in p.stderr and "axial_stiffness" in p.stderr and "> 0 N" in p.stderr, p.stderr


def test_results_describe_themselves(tmp_path: Path) -> None:
    """Issue 19 item 5: the inputs (constraint parameters, ε, units) and their fingerprint in result.json and
    the boxes file; undetermined and pending volumes apart; check --json with the documented defaults."""
    import funis

    def pave(max_deg: str, name: str) -> dict:
        run("pave", PM, "--constraint", f"inclination:max_deg={max_deg}", "--region=0:4,0:3,0:2.5,0,0,0", "--eps", "0.5,0.1",
            "--no-progress", "--out", str(tmp_path / f"{name}.npz"))
        return json.loads((tmp_path / f"{name}.json").read_text())

    a, b, c = pave("40", "a"), pave("40", "b"), pave("41", "c")
    assert a["fingerprint"] == b["fingerprint"] != c["fingerprint"]
    assert a["inputs"]["constraints"] == [{"kind": "inclination", "max_deg": "40"}]
    assert a["inputs"]["settings"]["eps"] == [0.5] * 3 + [0.1] * 3 and a["inputs"]["units"]["position"] == "m"
    assert json.loads(str(funis.load_boxes(tmp_path / "a.npz")["inputs"]))["fingerprint"] == a["fingerprint"]
    d = json.loads(run("analyze", "examples/ipanema2/wcw.toml", "--max-boxes", "300", "--json", "--no-progress",
                       "--out", str(tmp_path / "w"), check_code=1).stdout)
    assert d["pending_fraction"] > 0 and d["undetermined_fraction"] < d["pending_fraction"]
    v = d["volumes"]
    assert abs(d["undetermined_fraction"] - v["undetermined"] / v["total"]) < 1e-12
    saved = json.loads((tmp_path / "w" / "result.json").read_text())
    assert saved["inputs"]["constraints"][0]["kind"] == "wcw" and len(saved["fingerprint"]) == 64
    robot = json.loads(run("check", PM, "--json", check_code=0).stdout)
    assert robot["cables"][0]["tension_min"] == [0.0, 0.0]


def test_the_api_checks_its_thread_count() -> None:
    import funis

    for threads in (-1, 5000):
        with pytest.raises(funis.InvalidArgumentError, match="threads: expected 0"):
            funis.evaluate_poses(PM, "cable_length", [[2, 1.5, 1, 0, 0, 0]], threads=threads)


def test_angles_of_eps_options_have_one_rule(tmp_path: Path) -> None:
    """Issue 19 item 5: --eps and --refine-eps read a bare angle in rad (degrees with --deg), and either takes a
    unit; a bare --refine-eps angle above 0.5 rad is refused (it took degrees until this issue)."""
    common = ["--constraint", "cable_length", "--no-progress", "--json"]
    rad, deg = ["--region=0:4,0:3,0:2.5,0,0,-0.5:0.5", *common], ["--region=0:4,0:3,0:2.5,0,0,-28.64788975654116:28.64788975654116", "--deg", *common]
    a = json.loads(run("pave", PM, *rad, "--eps", "0.5,10deg", "--out", str(tmp_path / "a.npz")).stdout)
    b = json.loads(run("pave", PM, *deg, "--eps", "0.5,10", "--out", str(tmp_path / "b.npz")).stdout)
    c = json.loads(run("pave", PM, *rad, "--eps", "0.5,0.17453292519943295", "--out", str(tmp_path / "c.npz")).stdout)
    assert a["counts"] == b["counts"] == c["counts"]
    p = run("analyze", "examples/point_mass/analysis.toml", "--out", str(tmp_path / "r"), "--refine-eps", "0.05,1",
            check_code=2)
    assert "1 rad is 57.3°" in p.stderr and "1deg or add --deg" in p.stderr
    run("pave", PM, *rad, "--eps", "0.5,-1deg", "--out", str(tmp_path / "d.npz"), check_code=2)
