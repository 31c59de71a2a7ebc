"""Import of CASPR robot models (the XML format of the CASPR toolbox, MATLAB) into funis robot files.

A CASPR model is a folder holding ``NAME_bodies.xml`` (the links, their joints and mass) and
``NAME_cables.xml`` (cable sets: each cable's force limits and attachment points). funis models one
rigid platform with six degrees of freedom held by straight cables from fixed exit points, so a
model imports when it has exactly one link with a ``SPATIAL_EULER_XYZ`` joint and every cable of the
chosen set is a ``cable_ideal`` from the base (link 0) to the platform (link 1). Everything else —
multi-link bodies, planar or spherical joints, springs and torsion-spring actuator models, rotating
pulleys — is refused with a message that names it.

Conventions. CASPR's pose is ``q = (x, y, z, a, b, g)``: the platform frame's origin in the base
frame, and Euler angles about the moving axes, ``R = Rx(a)·Ry(b)·Rz(g)``. funis's pose is
``(x, y, z, roll, pitch, yaw)`` with ``R = Rz(yaw)·Ry(pitch)·Rx(roll)`` (fixed axes). Positions,
frames and attachment points are the same; :func:`pose_from_caspr` converts orientations. CASPR
attachment locations given relative to the centre of mass (``attachment_reference="com"``) are
moved to the platform frame. CASPR has no cable length limits: the imported ``length_max`` is an
upper bound of every chord over the positions of the joint's range ``q_min``–``q_max`` at any
orientation (‖A − p‖ + ‖B‖ at the corners of the position box), so that the ``cable_length``
constraint does not bind there, unless a length is given.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree
from collections.abc import Sequence
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from pathlib import Path

import numpy as np

from .errors import InputFileError

SUPPORTED_JOINT = "SPATIAL_EULER_XYZ"
REFUSED_JOINTS = {
    "PLANAR_XY": "a planar joint (3 degrees of freedom in the x–y plane)",
    "PLANAR_YZ": "a planar joint (3 degrees of freedom in the y–z plane)",
    "P_XY": "a planar translational joint (2 degrees of freedom)",
    "S_EULER_XYZ": "a spherical joint (3 rotational degrees of freedom, no translation)",
}
REFUSED_CABLES = {
    "cable_linear_spring": "a cable with a series spring (CASPR's K, N/m, is the spring's, not E·S0)",
    "cable_passive_linear_spring": "a passive spring, not an actuated cable",
    "cable_vsd_torsion_spring": "an actuator model (variable-stiffness drive with torsion springs)",
}


@dataclass(frozen=True)
class CasprCable:
    """One cable of a CASPR cable set, in funis's frames (m, N). Coordinates are decimal strings,
    exactly as in the XML (funis encloses a decimal that is not a binary float)."""

    name: str
    exit_point: tuple[str, str, str]
    platform_point: tuple[str, str, str]
    force_min: str
    force_max: str


@dataclass(frozen=True)
class CasprModel:
    """A single-body CASPR model, ready to be written as a funis robot file."""

    name: str
    bodies_file: Path
    cables_file: Path
    cable_set: str
    mass: str
    centre_of_mass: tuple[str, str, str]
    q_initial: tuple[float, ...]
    q_min: tuple[float, ...] | None
    q_max: tuple[float, ...] | None
    cables: tuple[CasprCable, ...]

    def length_bound(self) -> float:
        """An upper bound (m) of every chord over the joint range's positions at any orientation:
        max over the corners of the position box of ‖A − p‖ + ‖B‖, rounded up to the millimetre."""
        if self.q_min is None or self.q_max is None:
            raise InputFileError(
                f"{self.bodies_file}: the joint has no q_min / q_max, so no cable length bound can be "
                "derived: give one with --length-max (m)", file=str(self.bodies_file))
        corners = np.array(np.meshgrid(*[(lo, hi) for lo, hi in zip(self.q_min[:3], self.q_max[:3], strict=True)],
                                       indexing="ij")).reshape(3, -1).T
        bound = 0.0
        for c in self.cables:
            a = np.array([float(v) for v in c.exit_point])
            b = np.array([float(v) for v in c.platform_point])
            bound = max(bound, float(np.max(np.linalg.norm(a - corners, axis=1))) + float(np.linalg.norm(b)))
        return math.ceil(bound * 1000.0 * (1 + 1e-12)) / 1000.0

    def to_toml(self, length_max: float | None = None) -> str:
        """The funis robot file of this model (text). ``length_max`` (m) defaults to
        :meth:`length_bound`."""
        bound = self.length_bound() if length_max is None else length_max
        derived = "the longest chord over the joint range's positions" if length_max is None else "given"
        vec = lambda v: "[" + ", ".join(v) + "]"
        lines = [
            f"# Imported by `funis import caspr` from the CASPR model {self.name}:",
            f"#   {self.bodies_file}",
            f"#   {self.cables_file}, cable set \"{self.cable_set}\".",
            "# Frames and points are CASPR's (m). CASPR's pose q = (x, y, z, a, b, g) has R = Rx(a)·Ry(b)·Rz(g)",
            "# (moving axes); funis's (x, y, z, roll, pitch, yaw) has R = Rz(yaw)·Ry(pitch)·Rx(roll) (fixed",
            "# axes): positions are the same, orientations convert with funis.caspr.pose_from_caspr(q).",
            f"# CASPR has no cable length limits: length_max = {bound:g} m is {derived}.",
            f"# CASPR joint range: q_min = {_q_text(self.q_min)}, q_max = {_q_text(self.q_max)}, "
            f"q_initial = {_q_text(self.q_initial)}.",
            f"name = {_toml_string(self.name)}",
            "gravity = 9.81                       # m/s² along −z (CASPR's default)",
            "",
            "[platform]",
            f"mass = {self.mass}                  # kg",
            f"centre_of_mass = {vec(self.centre_of_mass)}   # m, platform frame",
            "",
            "[cable_defaults]",
            f"length_max = {bound!r}               # m",
        ]
        for c in self.cables:
            lines += [
                "",
                f"[[cable]]                            # CASPR {_toml_string(c.name)}",
                f"exit_point = {vec(c.exit_point)}",
                f"platform_point = {vec(c.platform_point)}",
                f"tension_min = {c.force_min}",
                f"tension_max = {c.force_max}",
            ]
        return "\n".join(lines) + "\n"


def caspr_rotation(a: float, b: float, g: float) -> np.ndarray:
    """CASPR's ``SPATIAL_EULER_XYZ`` rotation ``Rx(a)·Ry(b)·Rz(g)`` (rad), platform to base frame."""
    ca, sa, cb, sb, cg, sg = math.cos(a), math.sin(a), math.cos(b), math.sin(b), math.cos(g), math.sin(g)
    rx = np.array([[1, 0, 0], [0, ca, -sa], [0, sa, ca]])
    ry = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    rz = np.array([[cg, -sg, 0], [sg, cg, 0], [0, 0, 1]])
    return rx @ ry @ rz


def pose_from_caspr(q: Sequence[float]) -> list[float]:
    """funis's pose ``(x, y, z, roll, pitch, yaw)`` (m, rad) of CASPR's ``q = (x, y, z, a, b, g)``:
    the same position and rotation matrix, angles read back from ``Rz(yaw)·Ry(pitch)·Rx(roll)``
    (pitch within ±π/2)."""
    if len(q) != 6 or not all(math.isfinite(float(v)) for v in q):
        raise ValueError(f"expected 6 finite numbers (m, rad), got {list(q)}")
    r = caspr_rotation(*(float(v) for v in q[3:]))
    pitch = -math.asin(max(-1.0, min(1.0, r[2, 0])))
    roll = math.atan2(r[2, 1], r[2, 2])
    yaw = math.atan2(r[1, 0], r[0, 0])
    return [float(q[0]), float(q[1]), float(q[2]), roll, pitch, yaw]


def model_files(path: str | Path) -> tuple[Path, Path]:
    """The bodies and cables files of a CASPR model given as its folder or one of its files
    (``NAME_bodies.xml``, ``NAME_cables.xml``, … side by side)."""
    p = Path(path)
    if not p.exists():
        raise InputFileError(f"{p}: no such file or folder (expected a CASPR model folder or its "
                             "NAME_bodies.xml / NAME_cables.xml)", file=str(p))
    folder, stem = (p, "*") if p.is_dir() else (p.parent, p.name.rpartition("_")[0] or p.stem)
    files = []
    for kind in ("bodies", "cables"):
        matches = sorted(folder.glob(f"{stem}_{kind}.xml"))
        if len(matches) != 1:
            raise InputFileError(f"{folder}: {len(matches) or 'no'} {stem}_{kind}.xml files: a CASPR model folder "
                                 "holds one NAME_bodies.xml and one NAME_cables.xml", file=str(folder))
        files.append(matches[0])
    return files[0], files[1]


def read_model(path: str | Path, cable_set: str | None = None) -> CasprModel:
    """Read a single-body CASPR model (its folder or one of its XML files) and the cable set
    ``cable_set`` (default: the file's ``default_cable_set``). Raises :class:`InputFileError` naming
    the file and the element for a model funis cannot represent or a malformed file."""
    bodies_file, cables_file = model_files(path)
    bodies = _parse(bodies_file, "bodies_system")
    links = bodies.findall("./links/link_rigid")
    if len(links) != 1:
        raise InputFileError(f"{bodies_file}: a multi-link body ({len(links)} rigid links): funis models one "
                             "rigid platform", file=str(bodies_file)) if links else \
            InputFileError(f"{bodies_file}: no <link_rigid> in <links>", file=str(bodies_file))
    link = links[0]
    joint = _child(link, "joint", bodies_file)
    kind = joint.get("type", "")
    if kind != SUPPORTED_JOINT:
        reason = REFUSED_JOINTS.get(kind, "a joint type funis does not know")
        raise InputFileError(f"{bodies_file}: joint type {kind!r} is {reason}: funis models platforms with six "
                             f"degrees of freedom ({SUPPORTED_JOINT})", file=str(bodies_file), key="joint")
    q = {k: _numbers(joint.get(k), 6, bodies_file, f"joint {k}") if joint.get(k) is not None else None
         for k in ("q_initial", "q_min", "q_max")}
    physical = _child(link, "physical", bodies_file)
    mass = _decimal(_child(physical, "mass", bodies_file).text, bodies_file, "mass")
    com = _vector(_child(physical, "com_location", bodies_file).text, bodies_file, "com_location")
    parent = link.find("parent")
    if parent is not None:
        at = parent.find("location")
        if at is not None and any(Decimal(v) != 0 for v in _vector(at.text, bodies_file, "parent location")):
            raise InputFileError(f"{bodies_file}: the joint sits at {(at.text or '').strip()} on the base, not at its "
                                 "origin: move the exit points instead (funis's world frame is the joint's)",
                                 file=str(bodies_file), key="parent/location")

    root = _parse(cables_file, "cables")
    chosen = cable_set or root.get("default_cable_set")
    sets = {s.get("id"): s for s in root.findall("cable_set")}
    if chosen is None or chosen not in sets:
        raise InputFileError(f"{cables_file}: no cable set {chosen!r}; the file has "
                             f"{', '.join(repr(k) for k in sets) or 'none'} (choose one with --cable-set)",
                             file=str(cables_file), key="cable_set")
    cables = tuple(_cable(e, k, com, cables_file, chosen) for k, e in enumerate(sets[chosen], start=1)
                   if isinstance(e.tag, str))
    if not cables:
        raise InputFileError(f"{cables_file}: cable set {chosen!r} has no cable", file=str(cables_file))
    return CasprModel(name=bodies_file.name.removesuffix("_bodies.xml"), bodies_file=bodies_file,
                      cables_file=cables_file, cable_set=chosen, mass=mass, centre_of_mass=com,
                      q_initial=q["q_initial"] or (0.0,) * 6, q_min=q["q_min"], q_max=q["q_max"], cables=cables)


def _cable(e: ElementTree.Element, k: int, com: tuple[str, str, str], file: Path, cable_set: str) -> CasprCable:
    name = e.get("name", f"#{k}")
    where = f"{file}: cable set {cable_set!r}, cable {name!r}"
    if e.tag != "cable_ideal":
        reason = REFUSED_CABLES.get(e.tag, "a cable kind funis does not know")
        raise InputFileError(f"{where}: <{e.tag}> is {reason}; funis imports <cable_ideal> cables only",
                             file=str(file), key=e.tag)
    props = _child(e, "properties", file)
    force = [_decimal(_child(props, k, file).text, file, f"{name} {k}") for k in ("force_min", "force_max")]
    attachments = _child(e, "attachments", file)
    pulleys = [a.tag for a in attachments if isinstance(a.tag, str) and a.tag != "attachment"]
    if pulleys:
        raise InputFileError(f"{where}: <{pulleys[0]}> (the cable leaves a pulley that moves with it): funis "
                             "models fixed exit points; choose another cable set with --cable-set",
                             file=str(file), key=pulleys[0])
    points = attachments.findall("attachment")
    links = [(_child(a, "link", file).text or "").strip() for a in points]
    if links != ["0", "1"]:
        raise InputFileError(f"{where}: attached to links {', '.join(links) or 'none'}: funis models a cable from "
                             "the base (link 0) to the platform (link 1), one segment", file=str(file),
                             key="attachments")
    exit_point, platform_point = (_vector(_child(a, "location", file).text, file, f"{name} location") for a in points)
    if e.get("attachment_reference", "joint") == "com":
        moved = [str(Decimal(b) + Decimal(c)) for b, c in zip(platform_point, com, strict=True)]
        platform_point = (moved[0], moved[1], moved[2])
    elif e.get("attachment_reference", "joint") != "joint":
        raise InputFileError(f"{where}: attachment_reference {e.get('attachment_reference')!r} (expected "
                             "'joint' or 'com')", file=str(file), key="attachment_reference")
    return CasprCable(name=name, exit_point=exit_point, platform_point=platform_point,
                      force_min=force[0], force_max=force[1])


def _parse(file: Path, root_tag: str) -> ElementTree.Element:
    try:
        root = ElementTree.parse(file).getroot()
    except (ElementTree.ParseError, OSError, UnicodeDecodeError) as e:
        raise InputFileError(f"{file}: not a readable XML file: {e}", file=str(file)) from None
    if root.tag != root_tag:
        raise InputFileError(f"{file}: root element <{root.tag}>, expected <{root_tag}> (a CASPR "
                             f"{root_tag.split('_')[0]} file)", file=str(file))
    return root


def _child(e: ElementTree.Element, tag: str, file: Path) -> ElementTree.Element:
    c = e.find(tag)
    if c is None:
        raise InputFileError(f"{file}: <{e.tag}> has no <{tag}>", file=str(file), key=tag)
    return c


def _decimal(text: str | None, file: Path, what: str) -> str:
    """A finite decimal number, as written (for the robot file)."""
    token = (text or "").strip()
    try:
        ok = Decimal(token).is_finite()
    except InvalidOperation:
        ok = False
    if not ok:
        raise InputFileError(f"{file}: {what}: expected a finite number, got {token!r}", file=str(file), key=what)
    return str(Decimal(token))


def _vector(text: str | None, file: Path, what: str) -> tuple[str, str, str]:
    parts = (text or "").split()
    if len(parts) != 3:
        raise InputFileError(f"{file}: {what}: expected 3 numbers (m), got {text!r}", file=str(file), key=what)
    return tuple(_decimal(p, file, what) for p in parts)  # type: ignore[return-value]


def _numbers(text: str | None, n: int, file: Path, what: str) -> tuple[float, ...]:
    parts = (text or "").split()
    if len(parts) != n:
        raise InputFileError(f"{file}: {what}: expected {n} numbers, got {text!r}", file=str(file), key=what)
    return tuple(float(_decimal(p, file, what)) for p in parts)


def _q_text(q: Sequence[float] | None) -> str:
    return "none" if q is None else "(" + ", ".join(f"{v:g}" for v in q) + ")"


def _toml_string(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'
