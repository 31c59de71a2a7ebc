//! `funis._core.Robot` and the equilibria of its catenary cables.

use crate::errors::{core, invalid, to_py};
use funis::cable::StaticState;
use funis::interval::{Interval, IntervalBox};
use funis::robot::{check_pose, inverse_kinematics, CableModel, Geometry, Pose, Robot};
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// `(n, 3)` rows as a NumPy array.
pub fn array2<'py>(py: Python<'py>, rows: &[[f64; 3]]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat).reshape([rows.len(), 3])
}

/// Two `(n, 3)` arrays.
type PointArrays<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);

/// A robot with its tolerances (see `funis.Robot`).
#[pyclass(name = "Robot", module = "funis._core", frozen)]
pub struct PyRobot(pub Robot);

#[pymethods]
impl PyRobot {
    /// The robot's name.
    #[getter]
    fn name(&self) -> String {
        self.0.name.clone()
    }

    /// Number of cables.
    #[getter]
    fn n_cables(&self) -> usize {
        self.0.n_cables()
    }

    /// The cable model: `"segment"`, `"elastic"` or `"catenary"`.
    #[getter]
    fn cable_model(&self) -> &'static str {
        self.0.cable_model.name()
    }

    /// The same robot with another cable model.
    fn with_cable_model(&self, name: &str) -> PyResult<PyRobot> {
        let mut robot = self.0.clone();
        robot.cable_model = core(CableModel::from_name(name))?;
        Ok(PyRobot(robot))
    }

    /// The resolved robot (every parameter `[lo, hi]`, SI units).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.0)
    }

    /// Nominal exit points (world frame) and platform points (platform
    /// frame), `(n_cables, 3)` arrays in m.
    fn nominal_points<'py>(&self, py: Python<'py>) -> PyResult<PointArrays<'py>> {
        let g = Geometry::nominal(&self.0);
        Ok((array2(py, &g.exit_points)?, array2(py, &g.platform_points)?))
    }

    /// Point-wise inverse kinematics with the nominal geometry at
    /// `pose = (x, y, z, roll, pitch, yaw)` (m, rad).
    fn inverse_kinematics<'py>(
        &self,
        py: Python<'py>,
        pose: [f64; 6],
    ) -> PyResult<Bound<'py, PyDict>> {
        let pose = checked_pose(pose, "pose")?;
        let ik = inverse_kinematics(&Geometry::nominal(&self.0), pose);
        let d = PyDict::new(py);
        d.set_item("attachment_points", array2(py, &ik.attachment_points)?)?;
        d.set_item("chords", array2(py, &ik.chords)?)?;
        d.set_item("lengths", PyArray1::from_vec(py, ik.lengths))?;
        d.set_item("unit_vectors", array2(py, &ik.unit_vectors)?)?;
        Ok(d)
    }

    /// The exact inverse geometrico-static problem with elastic catenary
    /// cables at `pose` (m, rad) under the weight plus `applied`.
    fn catenary_inverse(
        &self,
        py: Python<'_>,
        pose: [f64; 6],
        applied: [f64; 6],
    ) -> PyResult<PyEquilibrium> {
        let pose = checked_pose(pose, "pose")?;
        let applied = checked_finite(applied, "applied wrench")?;
        let state = py.detach(|| funis::cable::inverse_geometrico_static(&self.0, pose, applied));
        Ok(PyEquilibrium(core(state)?, self.0.clone()))
    }

    /// The exact forward geometrico-static problem: the equilibrium pose
    /// with unstretched lengths `lengths` (m), by Newton from `start`.
    fn catenary_forward(
        &self,
        py: Python<'_>,
        lengths: Vec<f64>,
        start: [f64; 6],
        applied: [f64; 6],
    ) -> PyResult<PyEquilibrium> {
        let start = checked_pose(start, "start pose")?;
        let applied = checked_finite(applied, "applied wrench")?;
        if let Some(l) = lengths.iter().find(|l| !(l.is_finite() && **l > 0.0)) {
            return Err(invalid(format!(
                "unstretched lengths: {l} is not a positive finite length (m)"
            )));
        }
        let state = py
            .detach(|| funis::cable::forward_geometrico_static(&self.0, &lengths, start, applied));
        Ok(PyEquilibrium(core(state)?, self.0.clone()))
    }

    /// The inverse geometrico-static model over the pose box `[lo, hi]` (m,
    /// rad) with elastic catenary cables under the weight plus an applied
    /// wrench in `[applied_lo, applied_hi]`: the weak cable configurations
    /// and their enclosures (intervals as `[lo, hi]`), six taut cables'
    /// modelled over halves of the box up to `halvings` times where the
    /// whole box does not prove them tight.
    fn catenary_box_model<'py>(
        &self,
        py: Python<'py>,
        lo: [f64; 6],
        hi: [f64; 6],
        applied_lo: [f64; 6],
        applied_hi: [f64; 6],
        halvings: usize,
    ) -> PyResult<Bound<'py, PyAny>> {
        let region = core(IntervalBox::from_bounds(&lo, &hi))?;
        let applied = core(IntervalBox::from_bounds(&applied_lo, &applied_hi))?;
        let applied: [Interval; 6] = std::array::from_fn(|k| applied.0[k]);
        let model = py.detach(|| {
            funis::cable::inverse_model_over_box(&self.0, &region.0, &applied, halvings)
        });
        to_py(py, &core(model)?)
    }

    /// Point-wise tension distribution at `pose` (m, rad) balancing the
    /// platform's weight plus `applied` (N, N·m about Q).
    fn tension_distribution<'py>(
        &self,
        py: Python<'py>,
        pose: [f64; 6],
        applied: [f64; 6],
        method: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let method = core(funis::statics::TensionMethod::from_name(method))?;
        let pose = checked_pose(pose, "pose")?;
        let applied = checked_finite(applied, "applied wrench")?;
        to_py(
            py,
            &funis::statics::tension_distribution(&self.0, pose, applied, method),
        )
    }
}

/// An equilibrium of the platform with catenary cables (see
/// `funis.CatenaryEquilibrium`), with the robot it was solved for.
#[pyclass(name = "Equilibrium", module = "funis._core", frozen)]
pub struct PyEquilibrium(StaticState, Robot);

impl PyEquilibrium {
    fn column<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&funis::cable::CableState) -> f64,
    ) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.0.cables.iter().map(f).collect())
    }

    fn rows<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&funis::cable::CableState) -> [f64; 3],
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array2(py, &self.0.cables.iter().map(f).collect::<Vec<_>>())
    }
}

#[pymethods]
impl PyEquilibrium {
    /// The pose (m, rad).
    #[getter]
    fn pose(&self) -> [f64; 6] {
        self.0.pose
    }

    /// ‖r‖ (N and N·m) at the solution.
    #[getter]
    fn residual(&self) -> f64 {
        self.0.residual
    }

    /// Newton iterations.
    #[getter]
    fn iterations(&self) -> u32 {
        self.0.iterations
    }

    /// `"stable"`, `"unstable"` or `"marginal"`.
    #[getter]
    fn stability(&self) -> &'static str {
        self.0.stability.stability.name()
    }

    /// The smallest eigenvalue of the stiffness scaled by its diagonal.
    #[getter]
    fn smallest_scaled_stiffness(&self) -> f64 {
        self.0.stability.smallest_scaled_stiffness
    }

    /// The forward problem's distance from its start (m, rad), or None.
    #[getter]
    fn moved_from_start(&self) -> Option<[f64; 2]> {
        self.0.moved_from_start
    }

    /// Each cable's `"taut"` or `"slack"`.
    #[getter]
    fn status(&self) -> Vec<&'static str> {
        self.0.cables.iter().map(|c| c.status.name()).collect()
    }

    /// Unstretched lengths L0 (m).
    #[getter]
    fn unstretched_lengths<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |c| c.catenary.unstretched_length)
    }

    /// Tensions at A (N).
    #[getter]
    fn tension_a<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |c| c.catenary.tension(0.0))
    }

    /// Tensions at B (N).
    #[getter]
    fn tension_b<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |c| c.catenary.tension(c.catenary.unstretched_length))
    }

    /// The thesis's maximal sag MS, to each chord's line (m).
    #[getter]
    fn max_sag<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |c| c.catenary.max_sag(0.0, 1.0))
    }

    /// The largest distance of each cable to its chord segment (m).
    #[getter]
    fn max_distance_to_chord<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |c| c.catenary.max_distance_to_chord())
    }

    /// Each cable's force on the platform at B (N, world frame), `(m, 3)`.
    #[getter]
    fn force_on_platform<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.rows(py, |c| c.force_on_platform())
    }

    /// Each cable's force on the frame at A (N, world frame), `(m, 3)`.
    #[getter]
    fn force_on_frame<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.rows(py, |c| c.force_on_frame())
    }

    /// Each cable's shape: `(m, n, 3)` world points (m), A first.
    fn profiles<'py>(&self, py: Python<'py>, n: usize) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let profiles = self.0.profiles(&self.1, n.max(2));
        let (m, k) = (profiles.len(), profiles.first().map_or(0, Vec::len));
        let flat: Vec<f64> = profiles.iter().flatten().flatten().copied().collect();
        PyArray1::from_vec(py, flat).reshape([m, k, 3])
    }
}

/// A robot read from a file, or an error naming its line and key.
#[pyfunction]
pub fn read_robot(path: std::path::PathBuf) -> PyResult<PyRobot> {
    core(funis::io::read_robot(&path)).map(PyRobot)
}

/// `pose` if funis computes with it (`funis::robot::check_pose`), else an
/// `InvalidArgumentError` naming it `what`: every pose the binding takes
/// passes here, so no NaN or overflowing coordinate reaches the core.
pub fn checked_pose(pose: Pose, what: &str) -> PyResult<Pose> {
    check_pose(&pose, what).map_err(invalid)?;
    Ok(pose)
}

/// `values` if every entry is a finite number, else an
/// `InvalidArgumentError` naming them `what` (e.g. an applied wrench).
pub fn checked_finite<const N: usize>(values: [f64; N], what: &str) -> PyResult<[f64; N]> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(values),
        Some(k) => Err(invalid(format!(
            "{what}: entry {} is {}; a finite number is needed",
            k + 1,
            values[k]
        ))),
    }
}

/// The poses of an `(n, 6)` array (m, rad), each checked ([`checked_pose`]).
pub fn pose_rows(poses: &numpy::PyReadonlyArray2<'_, f64>) -> PyResult<Vec<[f64; 6]>> {
    let array = poses.as_array();
    if array.ncols() != 6 {
        return Err(invalid(format!(
            "poses must be an (n, 6) array, got {} columns",
            array.ncols()
        )));
    }
    array
        .rows()
        .into_iter()
        .enumerate()
        .map(|(i, r)| checked_pose(std::array::from_fn(|k| r[k]), &format!("pose {}", i + 1)))
        .collect()
}

/// A mesh's vertices and triangles.
type Surface<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<u32>>);

/// `(vertices (n, 3) m after placement, triangles (m, 3))` of a job's mesh
/// as a result records it (the JSON of its `file`, `sha256`, `placement`,
/// `profile_error`): read again and checked against its SHA-256, for
/// pictures.
#[pyfunction]
pub fn mesh_surface<'py>(py: Python<'py>, source: &str) -> PyResult<Surface<'py>> {
    let source: funis::collision::MeshSource = serde_json::from_str(source)
        .map_err(|e| invalid(format!("not a mesh as a result records it: {e}")))?;
    let mesh = core(source.mesh())?;
    let flat: Vec<u32> = mesh.triangles.iter().flatten().copied().collect();
    Ok((
        array2(py, &mesh.vertices)?,
        PyArray1::from_vec(py, flat).reshape([mesh.triangles.len(), 3])?,
    ))
}

/// The robot of a result (its `inputs.robot`, as JSON text: every
/// parameter `[lo, hi]`), for pictures and reports.
#[pyfunction]
pub fn robot_from_json(text: &str) -> PyResult<PyRobot> {
    serde_json::from_str(text)
        .map(PyRobot)
        .map_err(|e| invalid(format!("not a robot as a result records it: {e}")))
}
