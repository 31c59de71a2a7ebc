"""Robots: reading robot files and point-wise inverse kinematics."""

from __future__ import annotations

import json
from dataclasses import dataclass
from os import PathLike
from typing import Any, Sequence

import numpy as np

from . import _core


@dataclass(frozen=True)
class InverseKinematics:
    """Point-wise inverse kinematics of one pose (segment cables, nominal geometry).

    Attributes
    ----------
    attachment_points : numpy.ndarray
        ``(m, 3)`` platform attachment points B_i in the world frame (m).
    chords : numpy.ndarray
        ``(m, 3)`` chord vectors A_iB_i = B_i − A_i (m).
    lengths : numpy.ndarray
        ``(m,)`` chord lengths (m).
    unit_vectors : numpy.ndarray
        ``(m, 3)`` unit vectors from B_i toward A_i (direction of the cable force on the platform).
    """

    attachment_points: np.ndarray
    chords: np.ndarray
    lengths: np.ndarray
    unit_vectors: np.ndarray


class Robot:
    """A cable-driven parallel robot with its tolerances.

    Read one with :meth:`Robot.from_file`. Poses are ``(x, y, z, roll, pitch, yaw)``:
    the position of the platform frame's origin in the world frame (m) and its
    orientation as roll–pitch–yaw about the fixed axes x, y, z (rad); z points up.

    Examples
    --------
    >>> import funis
    >>> robot = funis.Robot.from_file("examples/point_mass/robot.toml")
    >>> robot.n_cables
    4
    >>> ik = robot.inverse_kinematics([2.0, 1.5, 1.0, 0.0, 0.0, 0.0])
    >>> round(float(ik.lengths[0]), 4)
    3.2016
    """

    def __init__(self, native: _core.Robot) -> None:
        self._native = native

    @classmethod
    def from_file(cls, path: str | PathLike[str]) -> "Robot":
        """Read and validate a robot file (TOML, see ``docs/FORMAT.md``).

        Raises
        ------
        funis.errors.InputFileError
            If the file is missing or invalid; the message names the file, line and key.
        """
        return cls(_core.read_robot(path))

    @property
    def name(self) -> str:
        """The robot's name."""
        return self._native.name

    @property
    def n_cables(self) -> int:
        """Number of cables."""
        return self._native.n_cables

    def to_dict(self) -> dict[str, Any]:
        """The resolved robot: every parameter as ``[lo, hi]`` in SI units."""
        return json.loads(self._native.to_json())

    def nominal_points(self) -> tuple[np.ndarray, np.ndarray]:
        """Nominal exit points (world frame) and platform points (platform frame), ``(m, 3)`` each, m."""
        return self._native.nominal_points()

    def inverse_kinematics(self, pose: Sequence[float]) -> InverseKinematics:
        """Chord vectors, lengths and unit vectors at ``pose`` = (x, y, z, roll, pitch, yaw), m and rad.

        Uses the nominal geometry (the midpoints of the tolerances).
        """
        pose = [float(p) for p in pose]
        if len(pose) != 6:
            from .errors import InvalidArgumentError

            raise InvalidArgumentError(f"a pose has 6 values (x, y, z, roll, pitch, yaw), got {len(pose)}")
        return InverseKinematics(**self._native.inverse_kinematics(pose))

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, {self.n_cables} cables)"
