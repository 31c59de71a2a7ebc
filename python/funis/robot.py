"""Robots: reading robot files and point-wise inverse kinematics."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from os import PathLike
from typing import Any

import numpy as np

from . import _core
from ._names import CableModel, TensionMethod
from .errors import InvalidArgumentError

# The most halvings `Robot.catenary_box_model` accepts: 2¹² sub-boxes of up to ~10 ms each.
MAX_HALVINGS = 12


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
class CatenaryEquilibrium:
    """An exact equilibrium of the platform with elastic catenary cables (nominal parameters).

    Forces in N, lengths in m, world frame; cable i hangs in the vertical plane through A_i and
    B_i. A floating-point solution of one pose (it decides no box).

    Attributes
    ----------
    pose : list of float
        (x, y, z, roll, pitch, yaw), m and rad.
    unstretched_lengths : numpy.ndarray
        ``(m,)`` the lengths L0 to command (m).
    tension_a, tension_b : numpy.ndarray
        ``(m,)`` cable tensions at the exit point A and at the platform B (N).
    force_on_platform, force_on_frame : numpy.ndarray
        ``(m, 3)`` force of each cable on the platform at B and on the frame at A (N).
    max_sag : numpy.ndarray
        ``(m,)`` the thesis's maximal sag MS (eq. 3.11): the largest distance between each cable
        and its chord's line (m).
    max_distance_to_chord : numpy.ndarray
        ``(m,)`` the largest distance between each cable and its chord segment A_iB_i (m): the
        clearance to read (larger than ``max_sag`` where a slack cable dips behind an end).
    status : list of str
        ``"taut"`` (horizontal force per unit horizontal span above the weight per
        unit length, thesis eq. 3.42) or ``"slack"``.
    residual : float
        Norm of the platform's equilibrium residual (N and N·m).
    iterations : int
        Newton iterations.
    stability : str
        ``"stable"`` (every small displacement raises the potential energy: the platform returns),
        ``"unstable"`` (Newton found a balance the platform would leave: another equilibrium is
        the one it reaches) or ``"marginal"`` (a flat direction, within the finite differences'
        accuracy). A floating-point diagnosis from the stiffness matrix (gravity and cables).
    smallest_scaled_stiffness : float
        The smallest eigenvalue of that stiffness matrix scaled by its diagonal (dimensionless).
    moved_from_start : tuple of float or None
        For :meth:`Robot.catenary_forward`: the distance from the start (m) and the angle of the
        rotation between the start's orientation and the solution's (rad).
    """

    pose: list[float]
    unstretched_lengths: np.ndarray
    tension_a: np.ndarray
    tension_b: np.ndarray
    force_on_platform: np.ndarray
    force_on_frame: np.ndarray
    max_sag: np.ndarray
    max_distance_to_chord: np.ndarray
    status: list[str]
    residual: float
    iterations: int
    stability: str
    smallest_scaled_stiffness: float
    moved_from_start: tuple[float, float] | None
    _native: _core.Equilibrium

    @classmethod
    def _from_native(cls, e: _core.Equilibrium) -> CatenaryEquilibrium:
        moved = e.moved_from_start
        return cls(pose=list(e.pose), unstretched_lengths=e.unstretched_lengths, tension_a=e.tension_a,
                   tension_b=e.tension_b, force_on_platform=e.force_on_platform, force_on_frame=e.force_on_frame,
                   max_sag=e.max_sag, max_distance_to_chord=e.max_distance_to_chord, status=list(e.status),
                   residual=e.residual, iterations=e.iterations, stability=e.stability,
                   smallest_scaled_stiffness=e.smallest_scaled_stiffness,
                   moved_from_start=None if moved is None else (moved[0], moved[1]), _native=e)

    def profiles(self, n: int = 50) -> list[np.ndarray]:
        """Each cable's shape as an ``(n, 3)`` array of world points (m), from A_i to B_i."""
        return list(self._native.profiles(n))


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
    def from_file(cls, path: str | PathLike[str]) -> Robot:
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

    @property
    def cable_model(self) -> CableModel:
        """The robot file's cable model: ``"segment"``, ``"elastic"`` or ``"catenary"``."""
        return self._native.cable_model

    def with_cable_model(self, name: CableModel) -> Robot:
        """The same robot with the cable model ``name`` (``"segment"``, ``"elastic"``: massless
        and stretched by its tension, or ``"catenary"``: heavy and elastic).

        Examples
        --------
        >>> import funis
        >>> funis.Robot.from_file("examples/cogiro/robot.toml").with_cable_model("catenary").cable_model
        'catenary'
        """
        return Robot(self._native.with_cable_model(name))

    def to_dict(self) -> dict[str, Any]:
        """The resolved robot: every parameter as ``[lo, hi]`` in SI units."""
        return self._native.to_dict()

    def nominal_points(self) -> tuple[np.ndarray, np.ndarray]:
        """Nominal exit points (world frame) and platform points (platform frame), ``(m, 3)`` each, m."""
        return self._native.nominal_points()

    def inverse_kinematics(self, pose: Sequence[float]) -> InverseKinematics:
        """Chord vectors, lengths and unit vectors at ``pose`` = (x, y, z, roll, pitch, yaw), m and rad.

        Uses the nominal geometry (the midpoints of the tolerances).
        """
        return InverseKinematics(**self._native.inverse_kinematics(_pose(pose)))

    def catenary_inverse(self, pose: Sequence[float], *,
                         wrench: Sequence[float] | None = None) -> CatenaryEquilibrium:
        """The unstretched lengths, forces and shapes of elastic catenary cables holding the
        platform at ``pose`` (m, rad) under its weight plus ``wrench`` (N, N·m about its origin).

        Uses the nominal parameters; a cable without ``axial_stiffness`` is inextensible, one
        without ``linear_mass`` massless. With more than six cables the solution is the one
        reached from the segment model's closed-form tension distribution by minimum-norm Newton
        steps. Raises :class:`funis.ConvergenceError` when Newton fails (e.g. outside the SEW).

        Examples
        --------
        >>> import funis
        >>> robot = funis.Robot.from_file("examples/cogiro/robot.toml")
        >>> eq = robot.catenary_inverse([0.0, 0.0, 2.0, 0.0, 0.0, 0.0])
        >>> eq.status.count("taut"), bool(eq.residual < 1e-6)
        (8, True)
        """
        return CatenaryEquilibrium._from_native(
            self._native.catenary_inverse(_pose(pose), _wrench(wrench)))

    def catenary_forward(self, lengths: Sequence[float], start: Sequence[float], *,
                         wrench: Sequence[float] | None = None) -> CatenaryEquilibrium:
        """The equilibrium pose with unstretched lengths ``lengths`` (m), found by Newton from the
        pose ``start`` (m, rad); see :meth:`catenary_inverse` for the model.

        Examples
        --------
        >>> import funis
        >>> robot = funis.Robot.from_file("examples/cogiro/robot.toml")
        >>> lengths = robot.catenary_inverse([0.1, 0.0, 2.0, 0.0, 0.0, 0.0]).unstretched_lengths
        >>> eq = robot.catenary_forward(lengths, [0.0, 0.0, 2.1, 0.0, 0.0, 0.0])
        >>> [round(x, 6) + 0.0 for x in eq.pose]
        [0.1, 0.0, 2.0, 0.0, 0.0, 0.0]
        """
        return CatenaryEquilibrium._from_native(
            self._native.catenary_forward([float(x) for x in lengths], _pose(start), _wrench(wrench)))

    def catenary_box_model(self, region: Sequence[Sequence[float]], *,
                           wrench: Sequence[Sequence[float]] | Sequence[float] | None = None,
                           halvings: int = 6) -> BoxInverseModel:
        """The weak cable configurations of elastic catenary cables over the pose box ``region``
        (6 ``(lo, hi)`` pairs: m and rad), with enclosures of forces, tensions, lengths to
        command and sags valid for every pose and every parameter value within the tolerances,
        for the robot operated within every limit its file gives (``length_max``, ``tension_min``,
        ``tension_max`` or ``breaking_load``); ``notes`` says what a missing limit leaves unbounded.

        ``wrench`` is the applied wrench beyond the platform's weight (N, N·m about its
        origin, world frame): 6 values, or 6 ``(lo, hi)`` pairs for an uncertain one.

        ``halvings``: where the enclosures of six taut cables are not proven tight over the whole
        box, it is modelled over halves (the angles first, then the position), up to ``halvings``
        times (at most ``2**halvings`` sub-boxes, ``halvings`` ≤ 12); each sub-box's model is valid
        over it, and the configuration's enclosures are their hull. 0 models the whole box only
        (faster, looser).

        Examples
        --------
        >>> import funis
        >>> robot = funis.Robot.from_file("examples/cogiro/robot.toml")
        >>> model = robot.catenary_box_model([(-0.05, 0.05), (-0.05, 0.05), (1.95, 2.05), (0, 0), (0, 0), (0, 0)])
        >>> len(model.configurations) >= 1, model.excluded >= 0
        (True, True)
        """
        box = np.asarray(region, dtype=float)
        if box.shape != (6, 2):
            raise InvalidArgumentError(f"a pose box is 6 (lo, hi) pairs, got an array of shape {box.shape}")
        w = np.zeros((6, 2)) if wrench is None else np.asarray(wrench, dtype=float)
        if w.shape == (6,):
            w = np.stack([w, w], axis=1)
        if w.shape != (6, 2):
            raise InvalidArgumentError(f"a wrench is 6 values or 6 (lo, hi) pairs, got shape {w.shape}")
        if isinstance(halvings, bool) or not isinstance(halvings, int) or not 0 <= halvings <= MAX_HALVINGS:
            raise InvalidArgumentError(f"halvings is a count of halvings from 0 to {MAX_HALVINGS} (at most "
                                       f"{2 ** MAX_HALVINGS:,} sub-boxes), got {halvings!r}")
        d = self._native.catenary_box_model(box[:, 0].tolist(), box[:, 1].tolist(), w[:, 0].tolist(),
                                            w[:, 1].tolist(), halvings)
        configurations = [
            WeakConfiguration(roles=[c["role"] for c in cfg["cables"]],
                              **{k: np.array([c[k] for c in cfg["cables"]], dtype=float)
                                 for k in cfg["cables"][0] if k != "role"})
            for cfg in d["configurations"]
        ]
        return BoxInverseModel(region=box, roles=d["roles"], configurations=configurations, excluded=d["excluded"],
                               notes=d["notes"])

    def tension_distribution(
        self, pose: Sequence[float], *, method: TensionMethod = "closed-form", wrench: Sequence[float] | None = None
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
        pose = _pose(pose)
        d = self._native.tension_distribution(pose, _wrench(wrench), method)
        return TensionDistribution(
            method=d["method"], feasible=d["feasible"], tensions=np.array(d["tensions"], dtype=float),
            residual=float("nan") if d["residual"] is None else d["residual"], wrench=np.array(d["wrench"]),
            message=d["message"],
        )

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, {self.n_cables} cables)"



@dataclass(frozen=True)
class WeakConfiguration:
    """One weak cable configuration (which cables are taut) that a pose box may hold, with
    enclosures valid at every pose and parameter value of the box.

    Every enclosure is an ``(m, 2)`` array of ``[lo, hi]`` rows, proven in interval arithmetic.

    Attributes
    ----------
    roles : list of str
        ``"taut"`` or ``"slack"`` per cable (taut: horizontal force per unit horizontal span
        above the weight per unit length).
    chord_length : numpy.ndarray
        Chord ‖A_iB_i‖ (m).
    tension_per_span : numpy.ndarray
        Horizontal force per horizontal span H/D (N/m).
    horizontal_force, vertical_force : numpy.ndarray
        H and F_z (up) that the platform applies on each cable at B (N).
    end_tension : numpy.ndarray
        Tension at B (N).
    unstretched_length : numpy.ndarray
        Unstretched length to command L0 (m).
    max_sag : numpy.ndarray
        Largest distance from the cable to its chord segment (m): the radius of a cylinder around the chord holding the cable.
    """

    roles: list[str]
    chord_length: np.ndarray
    tension_per_span: np.ndarray
    horizontal_force: np.ndarray
    vertical_force: np.ndarray
    end_tension: np.ndarray
    unstretched_length: np.ndarray
    max_sag: np.ndarray

    @property
    def taut(self) -> list[int]:
        """Indices (from 0) of the taut cables."""
        return [i for i, r in enumerate(self.roles) if r == "taut"]

    def to_dict(self) -> dict[str, Any]:
        """The roles and every enclosure as nested lists (JSON-ready)."""
        return {"roles": self.roles, **{k: v.tolist() for k, v in vars(self).items() if k != "roles"}}


@dataclass(frozen=True)
class BoxInverseModel:
    """The inverse geometrico-static model of a robot with elastic catenary cables over a pose
    box (thesis Algo. 3.1–3.3): every equilibrium at every pose and parameter value of the box,
    with lengths within ``length_max`` and tensions within ``tension_max``, is one of
    ``configurations`` and lies in its enclosures.

    Attributes
    ----------
    region : numpy.ndarray
        ``(6, 2)`` the pose box (m, rad).
    roles : list of str
        Per cable over the whole box: ``"taut"``, ``"slack"`` or ``"undetermined"``.
    configurations : list of WeakConfiguration
        The configurations not proven impossible (empty: no equilibrium in the box).
    excluded : int
        How many candidate configurations were proven impossible.
    notes : list of str
        The limits the robot file does not give (e.g. ``tension_max``) and the enclosures left
        unbounded (``inf``) for want of them.
    """

    region: np.ndarray
    roles: list[str]
    configurations: list[WeakConfiguration]
    excluded: int
    notes: list[str]


def _pose(pose: Sequence[float]) -> list[float]:
    values = [float(p) for p in pose]
    if len(values) != 6:
        raise InvalidArgumentError(f"a pose has 6 values (x, y, z, roll, pitch, yaw), got {len(values)}")
    return values


def _wrench(wrench: Sequence[float] | None) -> list[float]:
    values = [0.0] * 6 if wrench is None else [float(w) for w in wrench]
    if len(values) != 6:
        raise InvalidArgumentError(f"a wrench has 6 values (fx, fy, fz, mx, my, mz), got {len(values)}")
    return values
