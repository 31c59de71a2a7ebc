"""Shared fixtures: paths of the bundled examples, run from the repository root."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"


@pytest.fixture
def examples() -> Path:
    return EXAMPLES


def funis_command() -> list[str]:
    """The installed ``funis`` command of the environment running the tests."""
    bin_dir = Path(os.environ.get("VIRTUAL_ENV", "")) / "bin"
    exe = bin_dir / "funis"
    if exe.exists():
        return [str(exe)]
    import sys

    return [sys.executable, "-m", "funis.cli"]
