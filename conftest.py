"""Tests and doctests run from the repository root (their examples name ``examples/...``); kept out
of the package so that it does not ship in the wheel."""

from pathlib import Path

import pytest


@pytest.fixture(autouse=True)
def _repository_root(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(Path(__file__).resolve().parent)
