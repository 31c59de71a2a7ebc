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


@dataclass(frozen=True)
class TensionDistribution:
    """Tensions at one pose that balance the platform's weight and an applied wrench.

    A floating-point result for one pose (it decides no box): ``feasible`` says whether
    the equilibrium residual is negligible and every tension is within its limits.

    Attributes
    ----------
    method : str
        ``"min-norm"``, ``"closed-form"``, ``"lp-sum"`` or ``"lp-max"``.
    feasible : bool
    tensions : numpy.ndarray
        ``(m,)`` tensions (N); empty if the method found none.
    residual : float
        Largest entry of ``|W τ + w|`` (N or N·m).
    wrench : numpy.ndarray
        ``(6,)`` external wrench balanced: force (N) and moment about the platform origin (N·m), world frame.
    message : str or None
        Why the distribution is infeasible.
    """

    method: str
    feasible: bool
    tensions: np.ndarray
    residual: float
    wrench: np.ndarray
    message: str | None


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

    def tension_distribution(
        self, pose: Sequence[float], *, method: str = "closed-form", wrench: Sequence[float] | None = None
    ) -> TensionDistribution:
        """Tensions (N) at ``pose`` (m, rad) balancing the platform's weight plus ``wrench``.

        Parameters
        ----------
        pose : sequence of 6 floats
        method : {"closed-form", "min-norm", "lp-sum", "lp-max"}
            Pott's improved closed form (nearest to the middle of the limits), the minimum
            2-norm solution (limits only checked), or a linear program minimising the sum or
            the largest tension within the limits.
        wrench : sequence of 6 floats, optional
            Applied force (N) and moment about the platform origin (N·m), world frame.

        Examples
        --------
        >>> import funis
        >>> robot = funis.Robot.from_file("examples/ipanema2/robot.toml")
        >>> d = robot.tension_distribution([0, 0, 3, 0, 0, 0], method="lp-sum")
        >>> d.feasible, d.residual < 1e-8
        (True, True)
        """
        from .errors import InvalidArgumentError

        pose = [float(p) for p in pose]
        applied = [0.0] * 6 if wrench is None else [float(w) for w in wrench]
        if len(pose) != 6 or len(applied) != 6:
            raise InvalidArgumentError("pose and wrench have 6 values each")
        d = json.loads(self._native.tension_distribution(pose, applied, method))
        return TensionDistribution(
            method=d["method"], feasible=d["feasible"], tensions=np.array(d["tensions"], dtype=float),
            residual=float("nan") if d["residual"] is None else d["residual"], wrench=np.array(d["wrench"]),
            message=d["message"],
        )

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, {self.n_cables} cables)"
