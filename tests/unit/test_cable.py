"""The elastic catenary from Python, against formulas written here independently (the thesis's
eq. 3.6 integrated numerically) and against scipy's fsolve."""

from __future__ import annotations

from pathlib import Path

import funis
import numpy as np
import pytest
from funis.cable import catenary_end_forces, catenary_length, catenary_profile
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad
from scipy.optimize import fsolve


def end_point_by_quadrature(h: float, v: float, l0: float, ea: float, w: float) -> tuple[float, float]:
    """B from the force at B by integrating the tangent (eq. 3.5) over the unstretched length."""
    def t(p: float) -> float:
        return float(np.hypot(h, v - w * (l0 - p)))
    x = quad(lambda p: h / ea + h / t(p), 0, l0, epsabs=1e-13, epsrel=1e-13)[0]
    z = quad(lambda p: (v - w * (l0 - p)) / ea + (v - w * (l0 - p)) / t(p), 0, l0, epsabs=1e-13, epsrel=1e-13)[0]
    return x, z


# quad warns of round-off at its 1e-13 request on some cables; its estimate is still far below
# the tolerance checked.
pytestmark = pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")


@settings(max_examples=200, deadline=None)
@given(st.floats(0.5, 40), st.floats(-40, 20), st.floats(0.999, 2.0), st.floats(1e4, 1e8),
       st.one_of(st.just(0.0), st.floats(1e-6, 5.0)))
def test_end_forces_reproduce_the_chord(dx: float, dz: float, slack: float, ea: float, w: float) -> None:
    l0 = slack * float(np.hypot(dx, dz))
    try:
        f = catenary_end_forces(dx, dz, l0, ea, w)
    except funis.ConvergenceError as e:
        # Only a slack massless cable has no equilibrium here.
        assert w == 0.0 and slack >= 1.0, e
        return
    x, z = end_point_by_quadrature(f["horizontal_b"], f["vertical_b"], l0, ea, w)
    assert abs(x - dx) + abs(z - dz) < 1e-7 * (l0 + 1)
    # Global equilibrium of the cable: the end forces balance its weight.
    assert abs(f["horizontal_a"] + f["horizontal_b"]) == 0.0
    assert f["vertical_a"] + f["vertical_b"] == pytest.approx(w * l0, abs=1e-9 * (f["tension_b"] + w * l0))
    assert f["max_sag"] >= 0.0


def test_profile_ends_at_the_chord_and_sags_by_max_sag() -> None:
    f = catenary_end_forces(12.0, -3.0, 13.0, 2.0e6, 0.63)
    x, z = catenary_profile(f["horizontal_b"], f["vertical_b"], 13.0, 2.0e6, 0.63, n=20001)
    assert (x[0], z[0]) == (0.0, 0.0)
    assert x[-1] == pytest.approx(12.0, abs=1e-9) and z[-1] == pytest.approx(-3.0, abs=1e-9)
    distance = (-3.0 * x - 12.0 * z) / np.hypot(12.0, 3.0)   # to the chord, positive below it
    assert distance.max() == pytest.approx(f["max_sag"], abs=1e-6)


def test_agrees_with_fsolve() -> None:
    rng = np.random.default_rng(3)
    for _ in range(50):
        dx, dz, w, ea = rng.uniform(1, 30), rng.uniform(-30, 10), 0.63, rng.uniform(1e5, 2e6)
        l0 = np.hypot(dx, dz) * rng.uniform(1.0, 1.3)
        f = catenary_end_forces(dx, dz, l0, ea, w)

        def residual(force: np.ndarray, l0: float = l0, ea: float = ea, w: float = w, dx: float = dx,
                     dz: float = dz) -> list[float]:
            x, z = end_point_by_quadrature(abs(force[0]) + 1e-12, force[1], l0, ea, w)
            return [x - dx, z - dz]
        sol = fsolve(residual, [f["horizontal_b"] * 1.05, f["vertical_b"] * 0.95], xtol=1e-13)
        assert abs(sol[0]) == pytest.approx(f["horizontal_b"], rel=1e-6)
        assert sol[1] == pytest.approx(f["vertical_b"], rel=1e-6, abs=1e-9)


def test_arrays_report_failures_scalars_raise() -> None:
    f = catenary_end_forces([10.0, 3.0], [0.0, -4.0], [10.5, 4.9], [1e6, np.inf], 1.0)
    assert f["converged"].tolist() == [True, False]
    assert np.isfinite(f["horizontal_b"][0]) and np.isnan(f["horizontal_b"][1])
    with pytest.raises(funis.ConvergenceError, match="inextensible"):
        catenary_end_forces(3.0, -4.0, 4.9, np.inf, 1.0)
    with pytest.raises(funis.InvalidArgumentError, match="x_B ≥ 0"):
        catenary_end_forces(-3.0, -4.0, 5.5, 1e6, 1.0)


def test_lengths_for_a_force() -> None:
    r = catenary_length(12.0, -9.0, 1.0e6, 0.63, horizontal_force=250.0)
    f = catenary_end_forces(12.0, -9.0, r["unstretched_length"], 1.0e6, 0.63)
    assert f["horizontal_b"] == pytest.approx(250.0, rel=1e-7)
    r = catenary_length(12.0, -9.0, 1.0e6, 0.63, tension=400.0)
    f = catenary_end_forces(12.0, -9.0, r["unstretched_length"], 1.0e6, 0.63)
    assert f["tension_b"] == pytest.approx(400.0, rel=1e-7)
    with pytest.raises(funis.InvalidArgumentError):
        catenary_length(12.0, -9.0, 1.0e6, 0.63)


def test_robot_equilibrium_with_catenary_cables_balances_the_platform() -> None:
    # Checked here in NumPy from the returned forces: Σ f_i + m g = 0 and Σ QB_i × f_i + QG × m g = 0.
    robot = funis.Robot.from_file("examples/cogiro/robot.toml")
    pose = [0.3, -0.2, 2.2, 0.0, 0.0, 0.02]
    eq = robot.catenary_inverse(pose)
    ik = robot.inverse_kinematics(pose)
    data = robot.to_dict()
    mass = float(np.mean(data["platform"]["mass"]))
    weight = np.array([0.0, 0.0, -9.81 * mass])
    com = np.mean(np.array(data["platform"]["centre_of_mass"]), axis=1)
    c, s = np.cos(pose[5]), np.sin(pose[5])
    qg = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ com
    qb = ik.attachment_points - np.array(pose[:3])
    force = eq.force_on_platform.sum(axis=0) + weight
    moment = np.cross(qb, eq.force_on_platform).sum(axis=0) + np.cross(qg, weight)
    assert np.abs(force).max() < 1e-8 and np.abs(moment).max() < 1e-8
    # Each profile joins A_i to B_i, and the frame and platform forces differ by the cable's weight.
    for i, p in enumerate(eq.profiles(11)):
        assert np.allclose(p[-1], ik.attachment_points[i], atol=1e-9)
    w = 0.064 * 9.81 * eq.unstretched_lengths
    assert np.allclose((eq.force_on_frame + eq.force_on_platform)[:, 2], -w, atol=1e-9)
    with pytest.raises(funis.ConvergenceError):
        robot.catenary_inverse([0.0, 0.0, 8.0, 0.0, 0.0, 0.0])   # above the exit points: cannot hold it


def test_box_model_encloses_the_point_solutions_from_python() -> None:
    # The nominal CoGiRo (its E uncertain): the Rust test samples 1000 poses and parameter values
    # per box; here a few poses through the Python API, with an uncertain applied force.
    robot = funis.Robot.from_file("examples/cogiro/robot.toml")
    region = [(0.25, 0.35), (-0.25, -0.15), (2.15, 2.25), (0.0, 0.0), (0.0, 0.0), (0.0, 0.03)]
    wrench = [(0, 0), (0, 0), (-20.0, 0.0), (0, 0), (0, 0), (0, 0)]
    model = robot.catenary_box_model(region, wrench=wrench)
    assert model.configurations and len(model.roles) == 8
    rng = np.random.default_rng(3)
    lo, hi = np.array(region).T
    for _ in range(20):
        pose = rng.uniform(lo, hi)
        eq = robot.catenary_inverse(pose, wrench=[0, 0, rng.uniform(-20.0, 0.0), 0, 0, 0])
        match = [c for c in model.configurations if c.roles == eq.status]
        assert len(match) == 1, eq.status
        c = match[0]
        for name, value in (("unstretched_length", eq.unstretched_lengths), ("end_tension", eq.tension_b),
                            ("max_sag", eq.max_sag)):
            box = getattr(c, name)
            assert np.all((box[:, 0] <= value) & (value <= box[:, 1])), (name, value, box)
    with pytest.raises(funis.InvalidArgumentError):
        robot.catenary_box_model(region[:5])


def test_box_model_halvings_from_python(tmp_path: Path) -> None:
    # thesis6 as designed (no tolerances), six taut cables over a 2 cm × 0.2° box: the whole box
    # alone leaves a cable's tension unbounded; over halves (the default) every enclosure is finite
    # and holds the point solutions. A halving count that is not a count is refused.
    text = Path("examples/thesis6/robot.toml").read_text()
    lines = ["axial_stiffness = 1.15e6" if line.startswith("axial_stiffness") else line
             for line in text.splitlines() if "_tolerance" not in line]
    (tmp_path / "robot.toml").write_text("\n".join(lines) + "\n")
    robot = funis.Robot.from_file(tmp_path / "robot.toml")
    centre = [0.5, 0.45, -19.4, *np.radians([14.7, -3.9, 0.5])]
    half = [0.01] * 3 + [np.radians(0.1)] * 3
    region = [(c - h, c + h) for c, h in zip(centre, half, strict=True)]

    def taut(model: funis.BoxInverseModel) -> funis.WeakConfiguration:
        return next(c for c in model.configurations if all(r == "taut" for r in c.roles))

    halved, whole = taut(robot.catenary_box_model(region)), taut(robot.catenary_box_model(region, halvings=0))
    assert np.isfinite(halved.end_tension).all() and not np.isfinite(whole.end_tension).all()
    assert (np.diff(halved.unstretched_length) <= np.diff(whole.unstretched_length)).all()
    rng = np.random.default_rng(4)
    lo, hi = np.array(region).T
    for _ in range(10):
        eq = robot.catenary_inverse(rng.uniform(lo, hi))
        for name, value in (("unstretched_length", eq.unstretched_lengths), ("end_tension", eq.tension_b)):
            box = getattr(halved, name)
            assert np.all((box[:, 0] <= value) & (value <= box[:, 1])), (name, value, box)
    for bad in (-1, 13, 1.5, True):
        with pytest.raises(funis.InvalidArgumentError):
            robot.catenary_box_model(region, halvings=bad)
