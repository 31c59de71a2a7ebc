"""Issue 19 item 1: every single-body CASPR model of the shared folder imports or is refused with a
reason, and the imported robots have CASPR's cable lengths at sampled poses (CASPR's convention
computed here from the XML, independently of the importer)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import funis
import numpy as np
import pytest
from funis import caspr

MODELS = Path(__file__).resolve().parents[3] / "shared" / "data" / "caspr" / "models" / "SCDM"
FOLDERS = sorted(p for p in MODELS.glob("*/*") if p.is_dir()) if MODELS.is_dir() else []
REFUSALS = ("planar", "spherical", "multi-link", "pulley", "spring", "actuator")

needs_models = pytest.mark.skipif(not FOLDERS, reason=f"the shared CASPR models ({MODELS}) are not here")


def cable_sets(folder: Path) -> list[str]:
    root = ElementTree.parse(next(folder.glob("*_cables.xml"))).getroot()
    return [s.get("id") for s in root.findall("cable_set")]


def caspr_lengths(folder: Path, cable_set: str, q: np.ndarray) -> np.ndarray:
    """CASPR's chord lengths at q = (x, y, z, a, b, g): ‖A − (p + Rx(a)·Ry(b)·Rz(g)·B)‖, B from the
    joint frame (or the centre of mass with attachment_reference="com")."""
    link = ElementTree.parse(next(folder.glob("*_bodies.xml"))).getroot().find("./links/link_rigid")
    com = np.array(link.find("./physical/com_location").text.split(), dtype=float)
    root = ElementTree.parse(next(folder.glob("*_cables.xml"))).getroot()
    cables = next(s for s in root.findall("cable_set") if s.get("id") == cable_set)
    a, b, g = q[3:]
    rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
    rz = np.array([[math.cos(g), -math.sin(g), 0], [math.sin(g), math.cos(g), 0], [0, 0, 1]])
    lengths = []
    for cable in cables:
        base, platform = (np.array(x.find("location").text.split(), dtype=float)
                          for x in cable.findall("./attachments/attachment"))
        if cable.get("attachment_reference") == "com":
            platform = platform + com
        lengths.append(np.linalg.norm(base - (q[:3] + rx @ ry @ rz @ platform)))
    return np.array(lengths)


@needs_models
@pytest.mark.parametrize("folder", FOLDERS, ids=lambda p: p.name)
def test_every_caspr_model_imports_or_is_refused_with_a_reason(folder: Path, tmp_path: Path) -> None:
    imported = 0
    for name in cable_sets(folder):
        try:
            model = caspr.read_model(folder, name)
        except funis.InputFileError as e:
            assert any(word in str(e) for word in REFUSALS), e
            assert str(folder) in str(e), e
            continue
        path = tmp_path / f"{name}.toml"
        path.write_text(model.to_toml())
        robot = funis.Robot.from_file(path)
        assert robot.n_cables == len(model.cables)
        rng = np.random.default_rng(len(folder.name))
        lo, hi = np.array(model.q_min[:3]), np.array(model.q_max[:3])
        for _ in range(25):
            q = np.concatenate([lo + (hi - lo) * rng.uniform(0.2, 0.8, 3), rng.uniform(-1.2, 1.2, 3)])
            expected = caspr_lengths(folder, name, q)
            got = robot.inverse_kinematics(caspr.pose_from_caspr(q)).lengths
            np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)
            assert np.all(expected <= model.length_bound())
        imported += 1
    spatial = "SPATIAL_EULER_XYZ" in next(folder.glob("*_bodies.xml")).read_text()
    assert imported > 0 or not spatial, f"{folder.name}: no cable set of a spatial model imported"


def test_the_conversion_keeps_the_rotation() -> None:
    rng = np.random.default_rng(5)
    for _ in range(200):
        q = np.concatenate([rng.normal(size=3), rng.uniform(-math.pi, math.pi, 3)])
        x, y, z, roll, pitch, yaw = caspr.pose_from_caspr(q)
        cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
        funis_r = (np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]]) @ np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
                   @ np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]]))
        np.testing.assert_allclose(funis_r, caspr.caspr_rotation(*q[3:]), atol=1e-12)
        assert (x, y, z) == tuple(q[:3]) and abs(pitch) <= math.pi / 2


@pytest.mark.parametrize("text, refusal", [
    ('<cables default_cable_set="s"><cable_set id="s"><cable_ideal name="c"><properties><force_min>0'
     '</force_min><force_max>1</force_max></properties><attachments><attachment><link>0</link><location>0 0 nan'
     '</location></attachment><attachment><link>1</link><location>0 0 0</location></attachment></attachments>'
     '</cable_ideal></cable_set></cables>', "expected a finite number"),
    ('<cables default_cable_set="s"><cable_set id="s"><cable_ideal name="c"><properties><force_min>0'
     '</force_min><force_max>1</force_max></properties><attachments><attachment><link>0</link><location>0 0 1'
     '</location></attachment><attachment><link>2</link><location>0 0 0</location></attachment></attachments>'
     '</cable_ideal></cable_set></cables>', "attached to links 0, 2"),
    ('<cables default_cable_set="t"><cable_set id="s"/></cables>', "no cable set 't'"),
    ('<cables default_cable_set="s"><cable_set id="s"', "not a readable XML file"),
    ('<bodies_system/>', "expected <cables>"),
])
def test_malformed_models_are_refused_with_the_file_and_element(tmp_path: Path, text: str, refusal: str) -> None:
    (tmp_path / "m_bodies.xml").write_text(
        '<bodies_system><links><link_rigid num="1"><joint type="SPATIAL_EULER_XYZ" q_initial="0 0 1 0 0 0"/>'
        '<physical><mass>1</mass><com_location>0 0 0</com_location></physical></link_rigid></links></bodies_system>')
    (tmp_path / "m_cables.xml").write_text(text)
    with pytest.raises(funis.InputFileError, match=refusal) as e:
        caspr.read_model(tmp_path / "m_cables.xml")
    assert "m_" in str(e.value)
