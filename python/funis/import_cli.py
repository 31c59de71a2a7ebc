"""The ``funis import`` command: robots from CASPR models, meshes from URDF files."""

from __future__ import annotations

import argparse
from typing import Any

from . import caspr, urdf
from ._arguments import length
from ._files import output_file, write_bytes_atomically
from .robot import Robot


def cmd_import_caspr(args: argparse.Namespace) -> int:
    out = output_file(args.out, (".toml",))
    model = caspr.read_model(args.model, args.cable_set)
    text = model.to_toml(args.length_max)
    write_bytes_atomically(out, text.encode())
    robot = Robot.from_file(out)   # the file funis will read, checked
    print(f"wrote {out}: {model.name}, cable set {model.cable_set!r}, {robot.n_cables} cables, "
          f"platform mass {model.mass} kg, length_max {args.length_max or model.length_bound():g} m"
          + (" (the longest chord over CASPR's joint range)" if args.length_max is None else ""))
    print("poses: the same positions; CASPR's angles (a, b, g) about the moving axes convert with "
          "funis.caspr.pose_from_caspr(q) (funis: roll, pitch, yaw about the fixed axes)")
    return 0


def cmd_import_urdf(args: argparse.Namespace) -> int:
    out = output_file(args.out) if args.out else None
    meshes = urdf.read_meshes(args.urdf, args.link, args.geometry)
    text = "\n".join(m.job_keys(args.role, out.parent if out else None) for m in meshes)
    if len(meshes) > 1:
        text = f"# {len(meshes)} meshes: one {args.role} per collision constraint\n" + text
    if out:
        write_bytes_atomically(out, text.encode())
        print(f"wrote {out}: the {args.role} keys of {len(meshes)} mesh(es) of link {meshes[0].link!r} "
              "(paste them into a [[constraint]] of the job file beside it)")
    else:
        print(text, end="")
    return 0


def add_import(command: Any) -> None:
    """Register ``import`` with the CLI's ``command`` factory."""
    p = command("import", "bring a robot or a mesh from another tool: a CASPR model as a robot file, a URDF "
                          "link's mesh as a job's mesh keys")
    formats = p.add_subparsers(dest="format", required=True, metavar="FORMAT")
    c = formats.add_parser("caspr", help="a single-body CASPR model (XML) as a funis robot file",
                           description=caspr.__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    c.add_argument("model", help="the model's folder, or its NAME_bodies.xml or NAME_cables.xml")
    c.add_argument("--cable-set", help="the cable set's id (default: the file's default_cable_set)")
    c.add_argument("--length-max", type=length, metavar="M",
                   help="every cable's length_max (m); default: the longest chord over the positions of "
                        "CASPR's joint range q_min..q_max at any orientation, so that it never binds there")
    c.add_argument("--out", required=True, help="the robot file to write (TOML)")
    c.set_defaults(run=cmd_import_caspr)
    u = formats.add_parser("urdf", help="a URDF link's STL mesh, with its origin transform, as the mesh keys "
                                        "of a collision constraint", description=urdf.__doc__,
                           formatter_class=argparse.RawDescriptionHelpFormatter)
    u.add_argument("urdf", help="URDF file")
    u.add_argument("--link", help="the link (default: the only one with the chosen geometry)")
    u.add_argument("--geometry", choices=["collision", "visual"], default="collision",
                   help="which of the link's geometries (default collision)")
    u.add_argument("--as", dest="role", choices=["platform", "obstacle"], default="platform",
                   help="the body the mesh stands for: platform (the link frame is the platform frame) or "
                        "obstacle (the link frame is the world frame); default platform")
    u.add_argument("--out", help="write the keys to this file, mesh paths relative to its folder (default: "
                                 "print them, absolute paths)")
    u.set_defaults(run=cmd_import_urdf)
