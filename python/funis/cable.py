"""Elastic catenary cables, point-wise (SPEC 4.1, thesis 3.2).

One cable in its vertical plane: the exit point A at the origin, ``dx ≥ 0`` the horizontal
distance from A to the platform point B, ``dz`` the height of B above A (negative when B hangs
below A). Forces are in N, lengths in m: ``weight_per_length`` is ``μ0·g`` (N/m, 0 for a massless
cable), ``axial_stiffness`` is ``E·S0`` (N, ``inf`` for an inextensible cable).

The solver is the Rust one of ``funis::cable`` (damped Newton with analytic derivatives and a
bracketing fallback; every answer is checked against the chord). Use these functions to
cross-check funis against other catenary codes.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from . import _core

__all__ = ["catenary_end_forces", "catenary_length", "catenary_profile"]

ArrayLike = float | npt.ArrayLike


def catenary_end_forces(dx: ArrayLike, dz: ArrayLike, unstretched_length: ArrayLike,
                        axial_stiffness: ArrayLike, weight_per_length: ArrayLike) -> dict[str, Any]:
    """The end forces of elastic catenaries spanning given chords.

    Every argument is a number or an array (broadcast together).

    Returns
    -------
    dict
        ``horizontal_b``, ``vertical_b``: the force on the cable at B by the platform (N);
        ``horizontal_a``, ``vertical_a``: the force on the cable at A by the frame (N);
        ``tension_a``, ``tension_b`` (N); ``max_sag``: the thesis's maximal sag MS (eq. 3.11), the
        largest distance between the cable and its chord's *line* (m);
        ``max_distance_to_chord``: the largest distance between the cable and the chord *segment*
        AB (m), the one to read a clearance from — larger than ``max_sag`` for a slack cable that
        dips behind an end (below A when B is above it); ``converged``: whether each solve
        succeeded. Scalars for scalar inputs
        (a failure then raises :class:`funis.errors.ConvergenceError`), arrays otherwise (NaN
        where ``converged`` is false).

    Examples
    --------
    >>> from funis.cable import catenary_end_forces
    >>> f = catenary_end_forces(10.0, 0.0, 10.5, 1.0e6, 1.0)
    >>> round(f["vertical_b"], 6), round(f["vertical_a"], 6)   # a level span: half the weight each
    (5.25, 5.25)
    """
    arrays = np.broadcast_arrays(*(np.asarray(a, dtype=np.float64) for a in
                                   (dx, dz, unstretched_length, axial_stiffness, weight_per_length)))
    scalar = arrays[0].ndim == 0
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(a.ravel()) for a in arrays]
    h, v, v_a, sag, distance, ok = _core.catenary_end_forces(flat[0], flat[1], flat[2], flat[3], flat[4], strict=scalar)
    out = {
        "horizontal_b": h, "vertical_b": v, "horizontal_a": -h, "vertical_a": v_a,
        "tension_b": np.hypot(h, v), "tension_a": np.hypot(h, v_a), "max_sag": sag,
        "max_distance_to_chord": distance, "converged": ok,
    }
    if scalar:
        return {k: (bool(x[0]) if k == "converged" else float(x[0])) for k, x in out.items()}
    return {k: x.reshape(shape) for k, x in out.items()}


def catenary_profile(horizontal_b: float, vertical_b: float, unstretched_length: float,
                     axial_stiffness: float, weight_per_length: float,
                     n: int = 100) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """The cable's points ``(x, z)`` (m) at ``n`` equal steps of unstretched arc length, A first,
    given the force on the cable at B (N).

    Examples
    --------
    >>> from funis.cable import catenary_end_forces, catenary_profile
    >>> f = catenary_end_forces(10.0, -2.0, 11.0, 1.0e6, 1.0)
    >>> x, z = catenary_profile(f["horizontal_b"], f["vertical_b"], 11.0, 1.0e6, 1.0)
    >>> round(float(x[-1]), 9), round(float(z[-1]), 9)
    (10.0, -2.0)
    """
    return _core.catenary_profile(horizontal_b, vertical_b, unstretched_length, axial_stiffness,
                                  weight_per_length, max(int(n), 2))


def catenary_length(dx: float, dz: float, axial_stiffness: float, weight_per_length: float, *,
                    horizontal_force: float | None = None,
                    tension: float | None = None) -> dict[str, float]:
    """The unstretched length to command for a chord and either a horizontal force or a tension at
    B (N). The tension at B first falls, then rises again as a cable gets very slack: the shorter
    (taut-branch) length is returned.

    Returns
    -------
    dict
        ``unstretched_length`` (m), ``horizontal_b`` and ``vertical_b`` (N).

    Examples
    --------
    >>> from funis.cable import catenary_length
    >>> r = catenary_length(12.0, -9.0, 1.0e6, 0.63, tension=400.0)
    >>> 14.99 < r["unstretched_length"] < 15.0   # the 15 m chord, stretched by 400 N
    True
    """
    length, h, v = _core.catenary_length(dx, dz, axial_stiffness, weight_per_length,
                                         horizontal_force=horizontal_force, tension=tension)
    return {"unstretched_length": length, "horizontal_b": h, "vertical_b": v}
