"""Doctests run from the repository root (their examples name ``examples/...``)."""

from pathlib import Path

import pytest


@pytest.fixture(autouse=True)
def _repository_root(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(Path(__file__).resolve().parents[2])
