"""The single-cable solver against a high-precision reference (issue 12 item 2): stiff and near-taut
cables, whose stretch is comparable to a closure tolerance of 1e-10·(chord + L0), solved here again
at 256 bits with MPFR (gmpy2) from the same float inputs."""

from __future__ import annotations

import gmpy2
import pytest
from funis.cable import catenary_end_forces
from gmpy2 import mpfr


def end_point(h, v, l0, ea, w):
    """B of the elastic catenary (Irvine's forms; at 256 bits their cancellation costs nothing)."""
    v0 = v - w * l0
    x = h * l0 / ea + (h / w) * (gmpy2.asinh(v / h) - gmpy2.asinh(v0 / h))
    z = (v * l0 - w * l0 * l0 / 2) / ea + (gmpy2.sqrt(h * h + v * v) - gmpy2.sqrt(h * h + v0 * v0)) / w
    return x, z


def reference(dx: float, dz: float, l0: float, ea: float, w: float, start: tuple[float, float]):
    """The force (H, V) at B by Newton at 256 bits (central-difference Jacobian), from `start`."""
    with gmpy2.context(gmpy2.get_context(), precision=256):
        dx, dz, l0, w = mpfr(dx), mpfr(dz), mpfr(l0), mpfr(w)
        ea = mpfr("inf") if ea == float("inf") else mpfr(ea)
        h, v = mpfr(start[0]), mpfr(start[1])
        for _ in range(100):
            x, z = end_point(h, v, l0, ea, w)
            rx, rz = x - dx, z - dz
            step = (abs(h) + abs(v)) * mpfr("1e-40")
            xh, zh = end_point(h + step, v, l0, ea, w)
            xm, zm = end_point(h - step, v, l0, ea, w)
            xv, zv = end_point(h, v + step, l0, ea, w)
            xn, zn = end_point(h, v - step, l0, ea, w)
            a, b = (xh - xm) / (2 * step), (xv - xn) / (2 * step)
            c, d = (zh - zm) / (2 * step), (zv - zn) / (2 * step)
            det = a * d - b * c
            dh, dv = (d * rx - b * rz) / det, (a * rz - c * rx) / det
            h, v = h - dh, v - dv
            if abs(dh) + abs(dv) < mpfr("1e-60") * (abs(h) + abs(v)):
                break
        return float(h), float(v)


# (dx, dz, L0, EA, w): the two cases of the issue, then stiff steel cables and inextensible ones
# a few micrometres to a few millimetres from taut, and a massless-like light cable.
CASES = [
    (10.0, 5.0, 11.180339876318609, 1e11, 0.63),
    (10.0, 5.0, 11.18033989867929, float("inf"), 1.0),
    (12.0, -9.0, 14.999999, 2e9, 0.63),
    (20.0, 15.0, 24.9999999, 1e10, 0.3),
    (3.0, 4.0, 5.000001, float("inf"), 0.6),
    (3.0, -4.0, 5.001, float("inf"), 0.6),
    (30.0, 1.0, 30.0166, 1e12, 1.5),
    (8.0, 0.0, 7.9999999, 1e8, 1e-6),
]


@pytest.mark.parametrize("case", CASES)
def test_forces_of_stiff_and_near_taut_cables(case: tuple[float, ...]) -> None:
    dx, dz, l0, ea, w = case
    f = catenary_end_forces(dx, dz, l0, ea, w)
    h, v = reference(dx, dz, l0, ea, w, (f["horizontal_b"], f["vertical_b"]))
    t = (h * h + v * v) ** 0.5
    # The inputs are exact floats; the float evaluation of the end point is good to a few ulps of the
    # chord, which the cable's stiffness (≈ t/stretch) turns into a force error.
    stretch = abs(l0 - (dx * dx + dz * dz) ** 0.5)
    allowed = 64 * 2.0**-52 * (dx + abs(dz) + l0) / stretch + 1e-12
    error = max(abs(f["horizontal_b"] - h), abs(f["vertical_b"] - v)) / t
    assert error <= allowed, (error, allowed)
