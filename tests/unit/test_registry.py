"""One constraint registry (issue 13): the same constraints given in a job file, on the command line
and from Python are read by the same parser and give identical pavings."""

from __future__ import annotations

import subprocess
from pathlib import Path

import funis
import numpy as np

from ..conftest import funis_command

REGION = [(-0.5, 0.5), (-0.5, 0.5), (1.75, 2.25), (-0.0625, 0.0625), (0.0, 0.0), (0.0, 0.0)]   # exact binary floats
EPS = [0.25, 0.0625]
# Each constraint three ways: a job file's table, the command line's text, Python's dict.
CASES = [
    ('kind = "inclination"\nmax_deg = 38\nmin_deg = 5.5', "inclination:max_deg=38,min_deg=5.5",
     ("inclination", {"max_deg": 38, "min_deg": 5.5})),
    ('kind = "wfw"\nwrench = ["0 ± 10", 0, [-5, 5], 0, 0, "0 ± 0.1"]',
     'wfw:wrench=["0 ± 10",0,[-5,5],0,0,"0 ± 0.1"]',
     ("wfw", {"wrench": ["0 ± 10", 0, [-5, 5], 0, 0, "0 ± 0.1"]})),
    ('kind = "cable_cable"\ncable_radius = 0.01', "cable_cable:cable_radius=0.01",
     ("cable_cable", {"cable_radius": 0.01})),
]


def boxes_of(path: Path) -> tuple[np.ndarray, ...]:
    with np.load(path) as d:
        return d["lo"], d["hi"], d["status"]


def test_job_file_command_line_and_python_agree(tmp_path: Path) -> None:
    robot = Path("examples/cogiro/robot.toml").resolve()
    position = ", ".join(f"[{lo}, {hi}]" for lo, hi in REGION[:3])
    orientation = ", ".join(f"[{lo}, {hi}]" for lo, hi in REGION[3:])
    region_text = ",".join(f"{lo}:{hi}" for lo, hi in REGION)
    for k, (table, text, python) in enumerate(CASES):
        job = tmp_path / f"job{k}.toml"
        job.write_text(f'robot = "{robot}"\n[workspace]\nposition = [{position}]\norientation = [{orientation}]\n'
                       f'[[constraint]]\n{table}\n[solver]\neps_position = {EPS[0]}\neps_orientation = {EPS[1]}\n'
                       f'traversal = "exhaustive"\n[output]\ndir = "{tmp_path / f"out{k}"}"\n')
        from_file = funis.analyze(job)
        out = tmp_path / f"cli{k}.npz"
        subprocess.run([*funis_command(), "pave", str(robot), "--constraint", text, f"--region={region_text}",
                        "--eps", f"{EPS[0]},{EPS[1]}", "--out", str(out), "--no-progress"],
                       capture_output=True)   # exit 0 valid, 1 otherwise: the boxes are compared below
        from_python = funis.pave(str(robot), python, REGION, EPS)
        cli = boxes_of(out)
        for a, b, c in zip((from_file.boxes.lo, from_file.boxes.hi, from_file.boxes.status),
                           (from_python.boxes.lo, from_python.boxes.hi, from_python.boxes.status), cli, strict=True):
            assert np.array_equal(a, b) and np.array_equal(a, c), python[0]
        assert from_file.counts == from_python.counts
