"""Issue 19 item 1 through the command line: ``funis import caspr`` and ``funis import urdf``."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import funis
import numpy as np
import pytest
import tomllib

from .test_cli import run

SCDM = Path(__file__).resolve().parents[3] / "shared" / "data" / "caspr" / "models" / "SCDM"
COGIRO = SCDM / "spatial_manipulators" / "CoGiRo"


@pytest.mark.skipif(not COGIRO.is_dir(), reason=f"the shared CASPR models ({SCDM}) are not here")
def test_caspr_cogiro_is_the_bundled_cogiro_and_paves(tmp_path: Path) -> None:
    out = tmp_path / "cogiro.toml"
    p = run("import", "caspr", str(COGIRO / "CoGiRo_cables.xml"), "--out", str(out), check_code=0)
    assert "8 cables" in p.stdout and "pose_from_caspr" in p.stdout
    imported, bundled = funis.Robot.from_file(out), funis.Robot.from_file("examples/cogiro/robot.toml")
    for a, b in zip(imported.nominal_points(), bundled.nominal_points(), strict=True):
        np.testing.assert_array_equal(a, b)   # the same published geometry
    d = imported.to_dict()
    assert d["cables"][0]["tension_max"] == [5000.0, 5000.0] and d["platform"]["mass"][0] <= 91.058 <= d["platform"]["mass"][1]
    p = run("pave", str(out), "--constraint", "cable_length", "--region=-1:1,-1:1,1:2,0,0,0", "--eps", "0.5,0.1",
            "--out", str(tmp_path / "gw.npz"), "--json", "--no-progress", check_code=0)
    assert json.loads(p.stdout)["verdict"] == "valid"   # length_max never binds within CASPR's range
    p = run("import", "caspr", str(COGIRO), "--cable-set", "nope", "--out", str(out), check_code=2)
    assert "no cable set 'nope'" in p.stderr and "'original'" in p.stderr and "Traceback" not in p.stderr
    run("import", "caspr", str(COGIRO), "--out", str(tmp_path), check_code=2)
    run("import", "caspr", str(COGIRO), "--length-max", "-1", "--out", str(out), check_code=2)


URDF = """<robot name="r">
  <link name="base"/>
  <link name="platform">
    <visual><geometry><box size="1 1 1"/></geometry></visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 1.5707963267948966"/>
      <geometry><mesh filename="package://demo/meshes/platform.stl" scale="1 1 1"/></geometry>
    </collision>
  </link>
</robot>"""


def test_urdf_mesh_keys_make_the_same_job(tmp_path: Path) -> None:
    (tmp_path / "demo" / "meshes").mkdir(parents=True)
    (tmp_path / "demo" / "urdf").mkdir()
    shutil.copy("examples/obstacle/platform.stl", tmp_path / "demo" / "meshes" / "platform.stl")
    shutil.copy("examples/obstacle/pillar.stl", tmp_path / "pillar.stl")
    urdf = tmp_path / "demo" / "urdf" / "r.urdf"
    urdf.write_text(URDF)
    run("import", "urdf", str(urdf), "--out", str(tmp_path / "keys.toml"), check_code=0)
    keys = tomllib.loads((tmp_path / "keys.toml").read_text())
    assert keys["platform_mesh"] == "demo/meshes/platform.stl" and keys["platform_translation"] == [0, 0, 0.05]
    assert keys["platform_rotation_deg"] == pytest.approx([0, 0, 90])
    job = tmp_path / "job.toml"
    job.write_text(f"""robot = "{Path('examples/cogiro/robot.toml').resolve()}"
[workspace]
position = [[1.5, 1.6], [0, 0.1], [1, 1.1]]
[[constraint]]
kind = "platform_obstacle"
{(tmp_path / "keys.toml").read_text()}
obstacle_mesh = "pillar.stl"
obstacle_translation = [2.5, 0.0, 0.0]
profile_error = 0.005
[solver]
eps_position = 0.1
eps_orientation_deg = 1.0
[output]
dir = "out"
""")
    p = run("collide", str(job), "--pose", "1.55,0.05,1.05,0,0,0", "--json", check_code=0)
    assert "platform_obstacle" in p.stdout
    # The other links and geometries are refused with their reason.
    p = run("import", "urdf", str(urdf), "--geometry", "visual", check_code=2)
    assert "<box> primitive" in p.stderr and "STL" in p.stderr
    p = run("import", "urdf", str(urdf), "--link", "arm", check_code=2)
    assert "no link 'arm'" in p.stderr
    urdf.write_text(URDF.replace("platform.stl", "platform.dae"))
    assert "not an STL file" in run("import", "urdf", str(urdf), check_code=2).stderr
