//! The single-cable functions of `funis.cable`.

use crate::errors::{core, invalid};
use funis::cable::{solve_end_force, solve_length, CableProperties, Catenary, ForceAtB};
use numpy::PyArray1;
use pyo3::prelude::*;

type F64s<'py> = Bound<'py, PyArray1<f64>>;

/// `H`, `V` at B, `V` at A (the frame's force on the cable), the maximal sag
/// to the chord's line, the largest distance to the chord segment, and
/// whether each solve succeeded.
type CatenaryArrays<'py> = (
    F64s<'py>,
    F64s<'py>,
    F64s<'py>,
    F64s<'py>,
    F64s<'py>,
    Bound<'py, PyArray1<bool>>,
);

/// Elastic catenaries, one per entry of the equal-length arrays (chord
/// `dx ≥ 0`, `dz`, unstretched length, axial stiffness, weight per length).
/// With `strict`, the first failure raises; otherwise its entries are NaN.
#[pyfunction]
#[pyo3(signature = (dx, dz, unstretched_length, axial_stiffness, weight_per_length, strict))]
pub fn catenary_end_forces<'py>(
    py: Python<'py>,
    dx: numpy::PyReadonlyArray1<'py, f64>,
    dz: numpy::PyReadonlyArray1<'py, f64>,
    unstretched_length: numpy::PyReadonlyArray1<'py, f64>,
    axial_stiffness: numpy::PyReadonlyArray1<'py, f64>,
    weight_per_length: numpy::PyReadonlyArray1<'py, f64>,
    strict: bool,
) -> PyResult<CatenaryArrays<'py>> {
    let [dx, dz, l0, ea, w] = [
        &dx,
        &dz,
        &unstretched_length,
        &axial_stiffness,
        &weight_per_length,
    ]
    .map(|a| a.as_array());
    let n = dx.len();
    if [dz.len(), l0.len(), ea.len(), w.len()]
        .iter()
        .any(|&k| k != n)
    {
        return Err(invalid("catenary inputs must have the same length"));
    }
    let mut out: [Vec<f64>; 5] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut ok = Vec::with_capacity(n);
    for k in 0..n {
        let properties = CableProperties {
            weight_per_length: w[k],
            axial_stiffness: ea[k],
        };
        let values = match solve_end_force(properties, [dx[k], dz[k]], l0[k]) {
            Ok((c, _)) => {
                ok.push(true);
                [
                    c.force.horizontal,
                    c.force.vertical,
                    c.force_at_a().vertical,
                    c.max_sag(0.0, 1.0),
                    c.max_distance_to_chord(),
                ]
            }
            Err(e) if strict => return core(Err(e)),
            Err(_) => {
                ok.push(false);
                [f64::NAN; 5]
            }
        };
        for (column, v) in out.iter_mut().zip(values) {
            column.push(v);
        }
    }
    let [h, v, v_a, sag, distance] = out.map(|c| PyArray1::from_vec(py, c));
    Ok((h, v, v_a, sag, distance, PyArray1::from_vec(py, ok)))
}

/// The profile `(x, z)` of one catenary at `n` equal steps of unstretched
/// arc length, given the force at B.
#[pyfunction]
pub fn catenary_profile<'py>(
    py: Python<'py>,
    horizontal: f64,
    vertical: f64,
    unstretched_length: f64,
    axial_stiffness: f64,
    weight_per_length: f64,
    n: usize,
) -> (F64s<'py>, F64s<'py>) {
    let properties = CableProperties {
        weight_per_length,
        axial_stiffness,
    };
    let points =
        Catenary::with_force(properties, unstretched_length, horizontal, vertical).profile(n);
    (
        PyArray1::from_vec(py, points.iter().map(|p| p[0]).collect()),
        PyArray1::from_vec(py, points.iter().map(|p| p[1]).collect()),
    )
}

/// The unstretched length giving a horizontal force or a tension at B (one
/// of them), and the force `(L0, H, V)`.
#[pyfunction]
#[pyo3(signature = (dx, dz, axial_stiffness, weight_per_length, horizontal_force=None, tension=None))]
pub fn catenary_length(
    dx: f64,
    dz: f64,
    axial_stiffness: f64,
    weight_per_length: f64,
    horizontal_force: Option<f64>,
    tension: Option<f64>,
) -> PyResult<(f64, f64, f64)> {
    let properties = CableProperties {
        weight_per_length,
        axial_stiffness,
    };
    let force = core(ForceAtB::one_of(horizontal_force, tension))?;
    let c = core(solve_length(properties, [dx, dz], force))?;
    Ok((c.unstretched_length, c.force.horizontal, c.force.vertical))
}
