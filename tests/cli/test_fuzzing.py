"""Issue 19 item 6: fuzzing of the command line and the Python API with structure-aware generators.

Every generated command line runs in this process (``funis.cli.main``) and must end with an exit
status of 0, 1 or 2 — never an escaping exception, a Rust panic (status 70, "internal error") or a
traceback; every generated call of the API must return or raise a ``funis.FunisError``. A watchdog
(``faulthandler``) ends the run with the stacks printed if one input takes more than a minute: a
hang fails loudly instead of blocking CI. ``FUNIS_FUZZ_SCALE`` multiplies the number of examples.
"""

from __future__ import annotations

import contextlib
import faulthandler
import io
import math
import os
from collections.abc import Iterator
from pathlib import Path

import funis
from funis.cli import main
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

SCALE = int(os.environ.get("FUNIS_FUZZ_SCALE", "1"))
ROOT = Path(__file__).resolve().parents[2]
EX = ROOT / "examples"
CASPR = ROOT.parent / "shared" / "data" / "caspr" / "models" / "SCDM" / "spatial_manipulators" / "CoGiRo"

ROBOTS = [str(EX / "cogiro" / "robot.toml"), str(EX / "thesis6" / "robot.toml"), str(EX / "point_mass" / "robot.toml")]
BAD_ROBOTS = [str(EX / "cogiro" / "sew.toml"), "missing.toml", str(EX / "obstacle" / "pillar.stl"), str(EX)]
JOBS = [str(EX / "point_mass" / "analysis.toml"), str(EX / "obstacle" / "pillar.toml"), str(EX / "cogiro" / "cable_cable.toml")]
BAD_JOBS = [str(EX / "cogiro" / "robot.toml"), "missing.toml"]
NUMBERS = ["0", "1", "-1", "2.5", "1e308", "-1e308", "5e-324", "nan", "inf", "-inf", "", "x", "0x10", "1_0", "1e-3"]


def mostly(good: st.SearchStrategy, bad: st.SearchStrategy, odds: int = 12) -> st.SearchStrategy:
    """``good`` ``odds`` times out of ``odds + 1``, else ``bad``: inputs stay valid deep enough to reach the
    computations, and each is now and then hostile."""
    return st.sampled_from([True] * odds + [False]).flatmap(lambda ok: good if ok else bad)


def numbers(n: int) -> st.SearchStrategy[str]:
    """A comma-separated list of ``n`` number tokens (now and then one more or one less), most of them plausible."""
    token = mostly(st.floats(-3, 3).map(lambda x: f"{x:.3g}"), st.sampled_from(NUMBERS), 30)
    return mostly(st.lists(token, min_size=n, max_size=n), st.lists(token, min_size=max(0, n - 1), max_size=n + 1)).map(",".join)


def region() -> st.SearchStrategy[str]:
    side = mostly(st.tuples(st.floats(-3, 3), st.floats(0, 1)).map(lambda t: f"{t[0]:.3g}:{t[0] + t[1]:.3g}"),
                  st.sampled_from(["0", "1:0", "nan:1", "-inf:inf", "1e300:1e301", "a:b", "1:2:3", ""]), 30)
    return mostly(st.lists(side, min_size=6, max_size=6), st.lists(side, min_size=5, max_size=7)).map(",".join)


CONSTRAINTS = mostly(st.sampled_from([
    "cable_length", "sew", "wcw", "secw", "inclination:max_deg=40", 'wfw:wrench=["0 ± 10",0,0,0,0,0]',
    "cable_cable:cable_radius=0.002"]), st.sampled_from([
    "inclination:max_deg=nan", "inclination", "wfw:wrench=[1,2]", "cable_cable:cable_radius=-1", "nope",
    "inclination:max_deg=", ":", "wfw:wrench=[inf,0,0,0,0,0]"]), 6)


def option(name: str, value: st.SearchStrategy[str]) -> st.SearchStrategy[list[str]]:
    return value.map(lambda v: [f"{name}={v}"])


def flags(*names: str) -> st.SearchStrategy[list[str]]:
    return st.lists(st.sampled_from(names), max_size=2)


COUNTS = mostly(st.sampled_from(["0", "1", "3"]), st.sampled_from(["-1", "1.5", "x", "99999999999999999999"]), 4)
SECONDS = mostly(st.sampled_from(["0.5", "1"]), st.sampled_from(["-1", "nan", "inf", "0", "x"]), 4)


def command_line(tmp: Path) -> st.SearchStrategy[list[str]]:
    out_file = mostly(st.sampled_from([str(tmp / "r.npz"), str(tmp / "f" / "r.npz")]),
                      st.sampled_from([str(tmp), str(tmp / "r"), str(tmp / "x.png"), str(tmp / "a_file" / "r.npz")]))
    out_dir = mostly(st.just(str(tmp / "out")), st.sampled_from([str(tmp / "a_file"), str(tmp / "a_file" / "x")]))
    robot = mostly(st.sampled_from(ROBOTS), st.sampled_from(BAD_ROBOTS))
    job = mostly(st.sampled_from(JOBS), st.sampled_from(BAD_JOBS))
    commands = [
        st.tuples(st.just(["check"]), robot.map(lambda r: [r]), flags("--json")),
        st.tuples(st.just(["ik"]), robot.map(lambda r: [r]),
                  st.one_of(option("--pose", numbers(6)), option("--region", region())),
                  flags("--deg", "--json"), st.lists(st.sampled_from(["--cable-model=catenary", "--cable-model=elastic",
                                                                     "--wrench=0,0,0,0,0,0", "--wrench=nan"]), max_size=1)),
        st.tuples(st.just(["fk"]), robot.map(lambda r: [r]), option("--lengths", numbers(8)), option("--start", numbers(6)),
                  flags("--deg", "--json")),
        st.tuples(st.just(["collide"]), job.map(lambda j: [j]), option("--pose", numbers(6)), flags("--deg", "--json")),
        st.tuples(st.just(["tensions"]), robot.map(lambda r: [r]), option("--pose", numbers(6)),
                  st.lists(option("--wrench", numbers(6)), max_size=1).map(sum_lists),
                  st.lists(st.sampled_from(["--method=lp-max", "--method=min-norm", "--method=x"]), max_size=1), flags("--json")),
        st.tuples(st.just(["pave"]), robot.map(lambda r: [r]), st.lists(CONSTRAINTS.map(lambda c: [f"--constraint={c}"]),
                                                                     max_size=2).map(sum_lists),
                  option("--region", region()), option("--eps", numbers(2)), option("--out", out_file),
                  st.lists(st.one_of(option("--threads", COUNTS), option("--max-boxes", COUNTS), option("--max-time", SECONDS),
                                     option("--bisection", st.sampled_from(["smear", "x"]))), max_size=2).map(sum_lists),
                  flags("--deg", "--json")),
        st.tuples(st.just(["analyze"]), job.map(lambda j: [j]), option("--out", out_dir),
                  st.lists(st.one_of(option("--refine-eps", numbers(2)), option("--counterexamples", COUNTS),
                                     option("--max-time", SECONDS), option("--threads", COUNTS)), max_size=2).map(sum_lists),
                  flags("--json", "--resume", "--no-margins")),
        st.tuples(st.just(["plot"]), st.sampled_from([str(tmp / "r.npz"), str(tmp / "out"), str(tmp / "bad.npz"), "none.npz"])
                  .map(lambda r: [r]), option("--out", st.sampled_from([str(tmp / "p.png"), str(tmp / "p.xyz"), str(tmp)])),
                  st.lists(st.one_of(option("--axes", st.sampled_from(["x,z", "x", "roll,yaw", "q,x"])),
                                     option("--slice", st.sampled_from(["z=1", "z=nan", "roll=7.5deg", "w=1", "z"]))),
                           max_size=2).map(sum_lists)),
        st.tuples(st.just(["check-poses"]), mostly(st.sampled_from(JOBS), st.sampled_from(ROBOTS + BAD_JOBS), 4)
                  .map(lambda j: [j]), st.sampled_from([str(EX / "ipanema2" / "poses.csv"), str(tmp / "bad.csv"), "none.csv"])
                  .map(lambda f: [f]), st.lists(CONSTRAINTS.map(lambda c: [f"--constraint={c}"]), max_size=1).map(sum_lists),
                  flags("--deg", "--json"), st.lists(option("--out", st.sampled_from([str(tmp / "v.csv"), str(tmp / "v.json"),
                                                                                      str(tmp / "v.x")])), max_size=1).map(sum_lists)),
        st.tuples(st.just(["import", "caspr"]), st.sampled_from([str(CASPR), str(EX), "none"]).map(lambda m: [m]),
                  option("--out", st.sampled_from([str(tmp / "c.toml"), str(tmp), str(tmp / "c.txt")])),
                  st.lists(st.one_of(option("--cable-set", st.sampled_from(["original", "x"])),
                                     option("--length-max", st.sampled_from(["10", "-1", "nan"]))), max_size=1).map(sum_lists)),
        st.lists(st.sampled_from(["--help", "--version", "nope", "-x", "analyze", "import", "--", ""]), max_size=2).map(tuple),
    ]
    # The budgets come last: later options win, so no generated run is long.
    bounded = {"pave": ["--max-boxes=40", "--max-time=5", "--no-progress"],
               "analyze": ["--max-boxes=40", "--max-time=5", "--no-progress", "--counterexamples=2"]}
    return st.one_of(*commands).map(lambda parts: (words := sum_lists(parts)) + bounded.get(words[0] if words else "", []))


def sum_lists(parts: tuple[list[str], ...] | list[list[str]]) -> list[str]:
    return [w for p in parts for w in p]


@contextlib.contextmanager
def watchdog(seconds: float) -> Iterator[None]:
    """Dump every stack and end the process if the block takes longer than ``seconds``."""
    faulthandler.dump_traceback_later(seconds, exit=True)
    try:
        yield
    finally:
        faulthandler.cancel_dump_traceback_later()


def run_cli(argv: list[str]) -> tuple[int, str]:
    err = io.StringIO()
    with watchdog(60), contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as e:   # argparse: --help, --version, usage errors
            code = e.code if isinstance(e.code, int) else (0 if e.code is None else 2)
    return code, err.getvalue()


def test_generated_command_lines_end_cleanly(tmp_path_factory) -> None:
    tmp = tmp_path_factory.mktemp("fuzz")
    (tmp / "a_file").write_text("")
    (tmp / "bad.npz").write_bytes(b"PK\x03\x04 truncated")
    (tmp / "bad.csv").write_text("x,y\n1,2,3\n0,0,3,0,0,nan\n")
    main(["pave", ROBOTS[2], "--constraint", "cable_length", "--region=0:4,0:3,0:2.5,0,0,0", "--eps", "0.5,0.1",
          "--out", str(tmp / "r.npz"), "--no-progress"])
    seen: dict[int, int] = {}

    @settings(max_examples=1500 * SCALE, deadline=None, derandomize=True, database=None,
              suppress_health_check=list(HealthCheck))
    @given(command_line(tmp))
    def check(argv: list[str]) -> None:
        code, err = run_cli(argv)
        seen[code] = seen.get(code, 0) + 1
        assert code in (0, 1, 2), (argv, code, err)
        assert "Traceback" not in err and "panicked" not in err, (argv, err)

    check()
    assert seen.get(0, 0) + seen.get(1, 0) > 300 and seen.get(2, 0) > 100, seen   # both valid and invalid input were reached


FLOAT = st.one_of(st.floats(-3, 3), st.sampled_from([math.nan, math.inf, -math.inf, 1e308, -1e308, 5e-324, 0.0]))


@settings(max_examples=800 * SCALE, deadline=None, derandomize=True, database=None,
          suppress_health_check=list(HealthCheck))
@given(st.sampled_from(["ik", "tensions", "catenary", "forward", "box", "explain", "grid"]),
       st.lists(FLOAT, min_size=5, max_size=7), st.lists(FLOAT, min_size=5, max_size=7))
def test_generated_api_calls_return_or_raise_a_funis_error(call: str, a: list[float], b: list[float]) -> None:
    robot = ROBOT_CACHE.setdefault("robot", funis.Robot.from_file(ROBOTS[0]))
    job = ROBOT_CACHE.setdefault("job", funis.Job.from_file(JOBS[0]))
    with watchdog(60):
        try:
            if call == "ik":
                robot.inverse_kinematics(a)
            elif call == "tensions":
                robot.tension_distribution(a, wrench=b[:6] if len(b) >= 6 else b, method="lp-max")
            elif call == "catenary":
                robot.catenary_inverse(a)
            elif call == "forward":
                robot.catenary_forward([8.0] * 8, a)
            elif call == "box":
                robot.catenary_box_model([tuple(sorted((x, y))) for x, y in zip(a, b, strict=False)])
            elif call == "explain":
                job.explain_pose(a)
            else:
                job.evaluate_poses([a, b])
        except funis.FunisError:
            pass


ROBOT_CACHE: dict[str, object] = {}
