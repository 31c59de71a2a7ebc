"""Meshes from URDF files: a link's visual or collision mesh with its origin transform, as the mesh
keys of a funis job's collision constraints (``platform_mesh``, ``platform_scale``,
``platform_translation``, ``platform_rotation_deg``, or the ``obstacle_`` ones).

URDF's ``<origin xyz rpy>`` places the mesh in the link frame with ``R = Rz(yaw)·Ry(pitch)·Rx(roll)``
(fixed axes), funis's convention, so the keys are copied; the link frame is taken as the platform
frame (``as_="platform"``) or the world frame (``as_="obstacle"``). funis reads STL meshes only;
other formats (``.dae``, ``.obj``), primitive shapes (box, cylinder, sphere) and non-uniform scales
are refused with a message that names them.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

from .errors import InputFileError


@dataclass(frozen=True)
class UrdfMesh:
    """One mesh of a URDF link: the file, its uniform scale and its origin in the link frame (m, rad)."""

    link: str
    path: Path
    scale: float
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]

    def job_keys(self, role: str, relative_to: Path | None = None) -> str:
        """The TOML keys of a collision constraint placing this mesh as the ``role`` body
        ("platform" or "obstacle"); the mesh path relative to the folder ``relative_to`` (where the
        job file lives) when given, absolute otherwise."""
        path = Path(os.path.relpath(self.path.resolve(), relative_to.resolve())) if relative_to else self.path.resolve()
        deg = [math.degrees(a) for a in self.rpy]
        return "\n".join([
            f"# {role} mesh of URDF link {self.link!r}, its <origin> as the transform",
            f'{role}_mesh = "{path.as_posix()}"',
            f"{role}_scale = {self.scale!r}",
            f"{role}_translation = [{', '.join(repr(v) for v in self.xyz)}]       # m",
            f"{role}_rotation_deg = [{', '.join(repr(v) for v in deg)}]   # roll, pitch, yaw (fixed axes)",
        ]) + "\n"


def read_meshes(urdf: str | Path, link: str | None = None, geometry: str = "collision") -> list[UrdfMesh]:
    """The ``geometry`` ("collision" or "visual") meshes of ``link`` (default: the only link with
    one) in the URDF file ``urdf``. Mesh file names resolve relative to the URDF file; a
    ``package://NAME/…`` name resolves in the nearest folder ``NAME`` above the URDF file."""
    file = Path(urdf)
    try:
        root = ElementTree.parse(file).getroot()
    except (ElementTree.ParseError, OSError, UnicodeDecodeError) as e:
        raise InputFileError(f"{file}: not a readable URDF (XML) file: {e}", file=str(file)) from None
    if root.tag != "robot":
        raise InputFileError(f"{file}: root element <{root.tag}>, expected <robot> (a URDF file)", file=str(file))
    links = {e.get("name", ""): e for e in root.findall("link")}
    if link is None:
        with_geometry = [n for n, e in links.items() if e.find(f"{geometry}/geometry") is not None]
        if len(with_geometry) != 1:
            raise InputFileError(f"{file}: {len(with_geometry) or 'no'} links have {geometry} geometry "
                                 f"({', '.join(with_geometry)}): choose one with --link", file=str(file))
        link = with_geometry[0]
    if link not in links:
        raise InputFileError(f"{file}: no link {link!r}; the file has {', '.join(map(repr, links)) or 'none'}",
                             file=str(file), key="link")
    meshes = []
    for element in links[link].findall(geometry):
        shape = element.find("geometry/*")
        where = f"{file}: link {link!r}, <{geometry}>"
        if shape is None:
            raise InputFileError(f"{where} has no <geometry> shape", file=str(file))
        if shape.tag != "mesh":
            raise InputFileError(f"{where}: a <{shape.tag}> primitive; funis reads STL meshes only (export the "
                                 "shape as an STL file)", file=str(file), key=shape.tag)
        path = _mesh_path(file, shape.get("filename", ""), where)
        scale = _floats(shape.get("scale", "1 1 1"), 3, where, "scale")
        if len(set(scale)) != 1 or scale[0] <= 0:
            raise InputFileError(f"{where}: scale {shape.get('scale')!r}: funis scales meshes uniformly by a "
                                 "positive factor", file=str(file), key="scale")
        origin = element.find("origin")
        xyz = _floats(origin.get("xyz", "0 0 0") if origin is not None else "0 0 0", 3, where, "origin xyz")
        rpy = _floats(origin.get("rpy", "0 0 0") if origin is not None else "0 0 0", 3, where, "origin rpy")
        meshes.append(UrdfMesh(link=link, path=path, scale=scale[0], xyz=xyz, rpy=rpy))  # type: ignore[arg-type]
    if not meshes:
        raise InputFileError(f"{file}: link {link!r} has no <{geometry}> element", file=str(file), key=geometry)
    return meshes


def _mesh_path(file: Path, name: str, where: str) -> Path:
    if name.startswith("package://"):
        package, _, rest = name.removeprefix("package://").partition("/")
        for folder in file.resolve().parents:
            if (folder / package).is_dir():
                path = folder / package / rest
                break
            if folder.name == package:
                path = folder / rest
                break
        else:
            raise InputFileError(f"{where}: mesh {name!r}: no folder {package!r} above {file}", file=str(file))
    else:
        path = Path(name.removeprefix("file://"))
        path = path if path.is_absolute() else file.parent / path
    if path.suffix.lower() != ".stl":
        raise InputFileError(f"{where}: mesh {name!r} is not an STL file; funis reads STL meshes only (convert it, "
                             "e.g. with meshlab or trimesh)", file=str(file), key="mesh")
    if not path.is_file():
        raise InputFileError(f"{where}: mesh file {path} not found", file=str(file), key="mesh")
    return path


def _floats(text: str, n: int, where: str, what: str) -> tuple[float, ...]:
    try:
        values = tuple(float(v) for v in text.split())
    except ValueError:
        values = ()
    if len(values) != n or not all(math.isfinite(v) for v in values):
        raise InputFileError(f"{where}: {what} {text!r}: expected {n} finite numbers", key=what)
    return values
