//! `funis._core.TrajectoryJob`, `TrajectoryCheck` and the run.

use crate::errors::{core, invalid, to_py};
use crate::job::{box_arrays, BoxArrays};
use crate::parallel::{run_parallel, ProgressArgs};
use crate::robot::PyRobot;
use funis::interval::Interval;
use funis::trajectory::{read_trajectory_job, TrajectoryCheck, TrajectoryJob};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use std::path::PathBuf;

/// A trajectory job (see `funis.TrajectoryJob`).
#[pyclass(name = "TrajectoryJob", module = "funis._core", frozen)]
pub struct PyTrajectoryJob(TrajectoryJob);

#[pymethods]
impl PyTrajectoryJob {
    /// The job's name.
    #[getter]
    fn name(&self) -> String {
        self.0.name.clone()
    }

    /// The robot.
    #[getter]
    fn robot(&self) -> PyRobot {
        PyRobot(self.0.task.robot.clone())
    }

    /// The output folder.
    #[getter]
    fn output_dir(&self) -> PathBuf {
        self.0.output_dir.clone()
    }

    /// The time span of the path `(start, end)` (s).
    #[getter]
    fn span(&self) -> (f64, f64) {
        let s = self.0.task.path.span();
        (s.lo(), s.hi())
    }

    /// The job as Python objects (robot, path, tracking error, constraints,
    /// settings).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.0)
    }

    /// A copy with other settings: time ε (s), time budget (s), candidates
    /// of the counterexample search, output folder.
    #[pyo3(signature = (eps_time=None, max_time_s=None, counterexamples=None, output_dir=None))]
    fn with_settings(
        &self,
        eps_time: Option<f64>,
        max_time_s: Option<f64>,
        counterexamples: Option<u32>,
        output_dir: Option<PathBuf>,
    ) -> PyResult<PyTrajectoryJob> {
        let mut job = self.0.clone();
        if let Some(e) = eps_time {
            if !(e.is_finite() && e > 0.0) {
                return Err(invalid(format!(
                    "eps_time must be a positive number of seconds, got {e}"
                )));
            }
            job.settings.eps = vec![e];
        }
        job.settings.max_time_s = max_time_s.or(job.settings.max_time_s);
        job.settings.counterexamples = counterexamples.unwrap_or(job.settings.counterexamples);
        if let Some(dir) = output_dir {
            job.output_dir = dir;
        }
        Ok(PyTrajectoryJob(job))
    }

    /// The commanded poses at `times` (s), shape `(n, 6)` (m, rad; floats,
    /// for plots: not a proof).
    fn path_at<'py>(
        &self,
        py: Python<'py>,
        times: Vec<f64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        poses_at(py, &self.0.task.path, &times)
    }

    /// The poses the platform may take during `[t_lo, t_hi]` (s): `(lo, hi)`
    /// of the path's enclosure widened by the tracking error (m, rad).
    fn poses(&self, t_lo: f64, t_hi: f64) -> PyResult<(Vec<f64>, Vec<f64>)> {
        let t = Interval::try_new(t_lo, t_hi)
            .ok_or_else(|| invalid(format!("[{t_lo}, {t_hi}] is not an interval of times")))?;
        let p = self.0.task.poses(t);
        Ok((
            p.iter().map(|x| x.lo()).collect(),
            p.iter().map(|x| x.hi()).collect(),
        ))
    }
}

/// The result of a trajectory check (see `funis.TrajectoryResult`).
#[pyclass(name = "TrajectoryCheck", module = "funis._core", frozen)]
pub struct PyTrajectoryCheck(TrajectoryCheck);

#[pymethods]
impl PyTrajectoryCheck {
    /// The analysis's summary (verdict, witness time interval, counts,
    /// volumes in seconds, counterexample, …) with `safe_share` and
    /// `counterexample_time`.
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let mut v = serde_json::to_value(self.0.analysis.summary())
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        if let serde_json::Value::Object(map) = &mut v {
            map.insert("safe_share".into(), self.0.safe_share().into());
            map.insert(
                "counterexample_time".into(),
                self.0.counterexample_time.into(),
            );
        }
        crate::errors::from_json(py, &v)
    }

    /// Every time interval: `(lo, hi, status, constraint)`, `lo`, `hi` of
    /// shape `(n, 1)` (s).
    fn boxes<'py>(&self, py: Python<'py>) -> PyResult<BoxArrays<'py>> {
        box_arrays(py, self.0.analysis.paving.box_table())
    }
}

/// Reads and validates a trajectory job file (its robot file, its CSV file
/// of waypoints).
#[pyfunction]
pub fn read_trajectory_job_file(path: PathBuf) -> PyResult<PyTrajectoryJob> {
    core(read_trajectory_job(&path)).map(PyTrajectoryJob)
}

/// Checks a trajectory job.
#[pyfunction]
#[pyo3(signature = (job, threads=0, progress=None))]
pub fn run_trajectory(
    py: Python<'_>,
    job: &PyTrajectoryJob,
    threads: i64,
    progress: Option<Py<PyAny>>,
) -> PyResult<PyTrajectoryCheck> {
    let job = &job.0;
    let out = run_parallel(py, threads, progress, |cb| job.run(&mut |p| cb(p.args())))?;
    core(out).map(PyTrajectoryCheck)
}

/// The verdict code at each pose of an `(n, 6)` array (m, rad) of the
/// conjunction of a trajectory job's constraints (grid mode: each pose a
/// degenerate box with every tolerance of the robot).
#[pyfunction]
#[pyo3(signature = (job, poses, threads=0))]
pub fn evaluate_trajectory_poses<'py>(
    py: Python<'py>,
    job: &PyTrajectoryJob,
    poses: numpy::PyReadonlyArray2<'py, f64>,
    threads: i64,
) -> PyResult<Bound<'py, PyArray1<i8>>> {
    crate::job::verdict_codes(
        py,
        &job.0.task.robot,
        &job.0.task.constraints,
        &poses,
        threads,
    )
}

/// The commanded poses at `times` (s) of a path as a result records it
/// (the JSON of `inputs.workspace.path`), `(n, 6)` (m, rad; floats, for
/// pictures).
#[pyfunction]
pub fn path_poses<'py>(
    py: Python<'py>,
    path: &str,
    times: Vec<f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let path: funis::trajectory::Path = serde_json::from_str(path)
        .map_err(|e| invalid(format!("not a path as a result records it: {e}")))?;
    poses_at(py, &path, &times)
}

fn poses_at<'py>(
    py: Python<'py>,
    path: &funis::trajectory::Path,
    times: &[f64],
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let rows: Vec<f64> = times.iter().flat_map(|&t| path.at(t)).collect();
    PyArray1::from_vec(py, rows).reshape([times.len(), 6])
}
