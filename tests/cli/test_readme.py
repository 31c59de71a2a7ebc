"""Issue 19: the README's examples are commands that run as written — no placeholders: each ``funis``
command of its shell blocks parses with the command line's own parser, and every input file it names
exists (files under ``out/`` are written by the commands before it)."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest
from funis.cli import build_parser

ROOT = Path(__file__).resolve().parents[2]
INPUT = re.compile(r"\.(toml|csv|stl|xml|npz)$")


def readme_commands() -> list[str]:
    text = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```sh\n(.*?)```", text, flags=re.S)
    commands = []
    for block in blocks:
        for line in re.sub(r"\\\n", " ", block).splitlines():
            command = re.split(r"\s#\s", line)[0].strip()
            if command.startswith("funis "):
                commands.extend(c.strip() for c in re.split(r"\s;\s", command) if c.strip())
    return commands


COMMANDS = readme_commands()


def test_the_readme_shows_commands() -> None:
    assert len(COMMANDS) > 20 and not any(re.search(r"\bJOB\b|L1,\.\.\.|ROBOT\b", c) for c in COMMANDS), COMMANDS


@pytest.mark.parametrize("command", COMMANDS)
def test_a_readme_command_parses_and_names_existing_inputs(command: str) -> None:
    words = shlex.split(re.sub(r'"\$\(.*\)"', "1", command.split(">")[0]))
    assert words[0] == "funis"
    build_parser().parse_args(words[1:])   # exits (a failure) on an unknown option or a bad value
    for w in words[1:]:
        path = w.split("=", 1)[-1]
        if "shared/data" in path and not (ROOT.parent / "shared").is_dir():
            continue   # the third-party data folder is not here (CASPR tests skip likewise)
        if (INPUT.search(path) or "shared/data" in path) and not path.startswith("out/") and not w.startswith("--out"):
            assert (ROOT / path).exists(), f"{command}: {path} does not exist"
