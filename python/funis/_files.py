"""Result files and JSON text: atomic writes (a temporary file in the same folder, then a rename),
and one strict JSON encoding for everything funis prints or writes."""

from __future__ import annotations

import contextlib
import io
import json
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from .errors import InvalidArgumentError

try:
    import fcntl
except ImportError:  # not POSIX: no lock
    fcntl = None  # type: ignore[assignment]

# Output folders this process holds (re-entrant: analyze() inside the CLI's own lock).
_HELD: dict[Path, int] = {}


@contextlib.contextmanager
def output_lock(folder: Path) -> Iterator[None]:
    """Hold ``folder``'s lock for the duration: a second run writing its checkpoint and results
    there (another process) is refused at once instead of mixing files. The lock is an
    ``flock`` on ``folder/.funis.lock``: the system releases it when the process ends, even on
    ``kill -9``."""
    output_folder(folder)
    key = folder.resolve()
    if key in _HELD or fcntl is None:
        _HELD[key] = _HELD.get(key, 0) + 1
        try:
            yield
        finally:
            _HELD[key] -= 1
            if not _HELD[key]:
                del _HELD[key]
        return
    folder.mkdir(parents=True, exist_ok=True)
    fd = os.open(folder / ".funis.lock", os.O_RDWR | os.O_CREAT, 0o666)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise InvalidArgumentError(
                f"{folder}: another funis run is writing its results there; wait for it to end, "
                "or choose another folder with --out") from None
        _HELD[key] = 1
        try:
            yield
        finally:
            del _HELD[key]
            fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)


def output_folder(folder: str | os.PathLike[str]) -> Path:
    """``folder`` as a folder to write results in (created when missing); refused when it is a file."""
    path = Path(folder)
    if path.exists() and not path.is_dir():
        raise InvalidArgumentError(f"{path}: is a file, not a folder; give the folder to write the results in "
                                   "(created when missing)")
    _no_file_above(path)
    return path


def _no_file_above(path: Path) -> None:
    """Refuses ``path`` when its nearest existing parent is a file (no folder can be made there)."""
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise InvalidArgumentError(f"{path}: {parent} is a file, not a folder")
            return


def output_file(file: str | os.PathLike[str], suffixes: tuple[str, ...] = ()) -> Path:
    """``file`` as a file to write: refused when it is a folder, or when its name does not end in one
    of ``suffixes`` (lower case, with the dot) when they are given."""
    path = Path(file)
    if path.is_dir():
        raise InvalidArgumentError(f"{path}: is a folder; give the name of the file to write")
    if suffixes and path.suffix.lower() not in suffixes:
        raise InvalidArgumentError(f"{path}: expected a file name ending in {', '.join(suffixes)}")
    _no_file_above(path)
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_bytes_atomically(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` so that readers see the old file or the new one, never a part."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.chmod(tmp, 0o666 & ~_umask())
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _strict(value: Any) -> Any:
    """``value`` with NumPy arrays and scalars as lists and numbers, ±∞ as ``"inf"`` / ``"-inf"``
    (the core's encoding of unbounded interval ends) and NaN as ``null``: valid JSON everywhere."""
    if isinstance(value, dict):
        return {k: _strict(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_strict(v) for v in value]
    if isinstance(value, np.ndarray):
        return _strict(value.tolist())
    if isinstance(value, np.generic):
        return _strict(value.item())
    if isinstance(value, float):
        if value != value:
            return None
        if value in (float("inf"), float("-inf")):
            return "inf" if value > 0 else "-inf"
    return value


def json_text(value: Any, indent: int | None = None) -> str:
    """``value`` as strict JSON (RFC 8259: no NaN or Infinity tokens)."""
    return json.dumps(_strict(value), indent=indent, allow_nan=False)


def write_json_atomically(path: Path, value: Any) -> None:
    """Write ``value`` as indented strict JSON, atomically."""
    write_bytes_atomically(path, (json_text(value, indent=2) + "\n").encode())


def write_npz_atomically(path: Path, **arrays: np.ndarray) -> None:
    """Write NumPy arrays as a compressed ``.npz``, atomically."""
    buffer = io.BytesIO()
    np.savez_compressed(buffer, allow_pickle=False, **arrays)
    write_bytes_atomically(path, buffer.getvalue())
