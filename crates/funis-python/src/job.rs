//! `funis._core.Job`, `Analysis` and the runs: analyses, pavings, poses.

use crate::distributed::run_job;
use crate::errors::{core, invalid, to_py};
use crate::parallel::run_parallel;
use crate::robot::{pose_rows, PyRobot};
use funis::analysis::Analysis;
use funis::constraints::ConstraintSpec;
use funis::interval::{apply_named, Interval, IntervalBox};
use funis::job::{read_checkpoint, Job, SettingsChange};
use funis::robot::Robot;
use funis::solver::{BoxTable, PaveSettings, Traversal, Verdict};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use std::path::PathBuf;

/// An analysis job (see `funis.Job`).
#[pyclass(name = "Job", module = "funis._core", frozen)]
pub struct PyJob(Job);

#[pymethods]
impl PyJob {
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

    /// The checkpoint file written during the run.
    #[getter]
    fn checkpoint(&self) -> Option<PathBuf> {
        self.0.checkpoint.clone()
    }

    /// The job as Python objects (robot, task, settings, files).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.0)
    }

    /// A copy with other settings: ε (`eps_position` m, `eps_orientation`
    /// rad), box and time budgets, traversal, candidates of the
    /// counterexample search, margins of the inside boxes, output folder,
    /// decided boxes held in memory before they go to Parquet parts.
    #[pyo3(signature = (eps_position=None, eps_orientation=None, max_boxes=None, max_time_s=None, traversal=None, counterexamples=None, margins=None, output_dir=None, boxes_in_memory=None))]
    #[allow(clippy::too_many_arguments)] // Python's keyword arguments, one per setting
    fn with_settings(
        &self,
        eps_position: Option<f64>,
        eps_orientation: Option<f64>,
        max_boxes: Option<u64>,
        max_time_s: Option<f64>,
        traversal: Option<&str>,
        counterexamples: Option<u32>,
        margins: Option<bool>,
        output_dir: Option<PathBuf>,
        boxes_in_memory: Option<u64>,
    ) -> PyResult<PyJob> {
        let traversal = traversal
            .map(|t| core(Traversal::from_name(t)))
            .transpose()?;
        Ok(PyJob(self.0.with_settings(SettingsChange {
            eps_position,
            eps_orientation,
            max_boxes,
            max_time_s,
            traversal,
            counterexamples,
            margins,
            output_dir,
            boxes_in_memory,
        })))
    }
}

/// `lo`, `hi`, `status`, `constraint` of every box.
pub type BoxArrays<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<i8>>,
    Bound<'py, PyArray1<i16>>,
);

/// A paving's box table as arrays, `lo` and `hi` of shape `(n, dim)`.
pub fn box_arrays(py: Python<'_>, table: BoxTable) -> PyResult<BoxArrays<'_>> {
    let BoxTable {
        dim,
        lo,
        hi,
        status,
        constraint,
    } = table;
    let n = status.len();
    Ok((
        PyArray1::from_vec(py, lo).reshape([n, dim])?,
        PyArray1::from_vec(py, hi).reshape([n, dim])?,
        PyArray1::from_vec(py, status),
        PyArray1::from_vec(py, constraint),
    ))
}

/// The result of an analysis or a paving (see `funis.Analysis`).
#[pyclass(name = "Analysis", module = "funis._core", frozen)]
pub struct PyAnalysis(Analysis);

#[pymethods]
impl PyAnalysis {
    /// Verdict, witness, status, counts, volumes, time, constraint names and
    /// design checks (not the boxes: see `boxes`).
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.0.summary())
    }

    /// Every box: `(lo, hi, status, constraint)`, with `lo`, `hi` of shape
    /// `(n, dim)`; status `INSIDE`, `OUTSIDE`, `UNDETERMINED` or `PENDING`;
    /// `constraint` the violated constraint of outside boxes (−1 otherwise).
    fn boxes<'py>(&self, py: Python<'py>) -> PyResult<BoxArrays<'py>> {
        box_arrays(py, self.0.paving.box_table())
    }

    /// The margins of the inside boxes: `[(constraint index, unit, values)]`,
    /// one value per inside box (the first rows of `boxes`).
    fn margins<'py>(&self, py: Python<'py>) -> Vec<(usize, String, Bound<'py, PyArray1<f64>>)> {
        self.0
            .margins
            .iter()
            .map(|m| {
                (
                    m.constraint,
                    m.unit.clone(),
                    PyArray1::from_slice(py, &m.inside),
                )
            })
            .collect()
    }
}

/// Reads and validates a job file (and its robot file).
#[pyfunction]
pub fn read_job(path: PathBuf) -> PyResult<PyJob> {
    core(funis::job::read_job(&path)).map(PyJob)
}

/// Runs a job's analysis; `resume` names a checkpoint to continue, `refine`
/// re-opens its undetermined boxes at the job's (smaller) ε.
/// With `evaluate`, the batches are evaluated by that Python call (workers
/// of a cluster: `funis.distributed`).
#[pyfunction]
#[pyo3(signature = (job, resume=None, refine=false, threads=0, progress=None, evaluate=None))]
pub fn run_analysis(
    py: Python<'_>,
    job: &PyJob,
    resume: Option<PathBuf>,
    refine: bool,
    threads: i64,
    progress: Option<Py<PyAny>>,
    evaluate: Option<Py<PyAny>>,
) -> PyResult<PyAnalysis> {
    let start = resume.map(|p| core(read_checkpoint(&p))).transpose()?;
    run_job(py, &job.0, start, refine, threads, progress, evaluate).map(PyAnalysis)
}

/// Constraints given as `(kind, [(parameter, value in TOML syntax)])`,
/// read by the registry as job files are (mesh files relative to the
/// current folder).
fn constraint_specs(
    constraints: &[(String, Vec<(String, String)>)],
) -> PyResult<Vec<ConstraintSpec>> {
    let here = std::path::Path::new(".");
    constraints
        .iter()
        .map(|(kind, p)| core(ConstraintSpec::from_pairs(kind, p, here)))
        .collect()
}

/// Paves `region` (`lo`, `hi` of the pose box, m and rad) for a robot and
/// constraints given as `(kind, [(parameter, value in TOML syntax)])`;
/// `evaluate` as for `run_analysis`.
#[pyfunction]
#[pyo3(signature = (robot, constraints, lo, hi, eps, bisection="largest-first", traversal="exhaustive", max_boxes=None, max_time_s=None, checkpoint=None, threads=0, progress=None, evaluate=None))]
#[allow(clippy::too_many_arguments)]
pub fn pave(
    py: Python<'_>,
    robot: &PyRobot,
    constraints: Vec<(String, Vec<(String, String)>)>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    eps: Vec<f64>,
    bisection: &str,
    traversal: &str,
    max_boxes: Option<u64>,
    max_time_s: Option<f64>,
    checkpoint: Option<PathBuf>,
    threads: i64,
    progress: Option<Py<PyAny>>,
    evaluate: Option<Py<PyAny>>,
) -> PyResult<PyAnalysis> {
    let specs = constraint_specs(&constraints)?;
    let region = core(IntervalBox::from_bounds(&lo, &hi))?;
    let settings = core(PaveSettings::named(
        eps, bisection, traversal, max_boxes, max_time_s,
    ))?;
    let mut job = Job::for_region(robot.0.clone(), specs, region, settings);
    job.checkpoint = checkpoint;
    run_job(py, &job, None, false, threads, progress, evaluate).map(PyAnalysis)
}

fn verdict_code(v: Verdict) -> i8 {
    match v {
        Verdict::Inside => BoxTable::INSIDE,
        Verdict::Outside => BoxTable::OUTSIDE,
        Verdict::Undetermined => BoxTable::UNDETERMINED,
    }
}

pub(crate) fn verdict_codes<'py>(
    py: Python<'py>,
    robot: &Robot,
    specs: &[ConstraintSpec],
    poses: &numpy::PyReadonlyArray2<'py, f64>,
    threads: i64,
) -> PyResult<Bound<'py, PyArray1<i8>>> {
    let rows = pose_rows(poses)?;
    let verdicts = run_parallel::<_, crate::parallel::Counts>(py, threads, None, |_| {
        funis::analysis::evaluate_poses(robot, specs, &rows)
    })?;
    let codes = core(verdicts)?.into_iter().map(verdict_code).collect();
    Ok(PyArray1::from_vec(py, codes))
}

/// The verdict code at each pose of an `(n, 6)` array (m, rad) of the
/// conjunction of `constraints`.
#[pyfunction]
#[pyo3(signature = (robot, constraints, poses, threads=0))]
pub fn evaluate_poses<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    constraints: Vec<(String, Vec<(String, String)>)>,
    poses: numpy::PyReadonlyArray2<'py, f64>,
    threads: i64,
) -> PyResult<Bound<'py, PyArray1<i8>>> {
    let specs = constraint_specs(&constraints)?;
    verdict_codes(py, &robot.0, &specs, &poses, threads)
}

/// The same with a job's robot and constraints (meshes included).
#[pyfunction]
#[pyo3(signature = (job, poses, threads=0))]
pub fn evaluate_job_poses<'py>(
    py: Python<'py>,
    job: &PyJob,
    poses: numpy::PyReadonlyArray2<'py, f64>,
    threads: i64,
) -> PyResult<Bound<'py, PyArray1<i8>>> {
    verdict_codes(
        py,
        &job.0.task.robot,
        &job.0.task.constraints,
        &poses,
        threads,
    )
}

/// A constraint's name, verdict code and culprit at a pose.
type Explained = (String, i8, Option<String>);

/// At each pose of an `(n, 6)` array (m, rad): the conjunction's verdict
/// code and each constraint's with the part that fails or is undecided,
/// `(code, [(name, code, culprit or None)])`.
fn explained<'py>(
    py: Python<'py>,
    robot: &Robot,
    specs: &[ConstraintSpec],
    poses: &numpy::PyReadonlyArray2<'py, f64>,
    threads: i64,
) -> PyResult<Vec<(i8, Vec<Explained>)>> {
    let rows = pose_rows(poses)?;
    let explained = run_parallel::<_, crate::parallel::Counts>(py, threads, None, |_| {
        funis::analysis::explain_poses(robot, specs, &rows)
    })?;
    Ok(core(explained)?
        .into_iter()
        .map(|verdicts| {
            let all = Verdict::all(verdicts.iter().map(|(v, _)| *v));
            let details = specs
                .iter()
                .zip(verdicts)
                .map(|(c, (v, culprit))| (c.name().to_string(), verdict_code(v), culprit))
                .collect();
            (verdict_code(all), details)
        })
        .collect())
}

/// [`explained`] for a robot and constraints given as for `pave`.
#[pyfunction]
#[pyo3(signature = (robot, constraints, poses, threads=0))]
pub fn explain_poses<'py>(
    py: Python<'py>,
    robot: &PyRobot,
    constraints: Vec<(String, Vec<(String, String)>)>,
    poses: numpy::PyReadonlyArray2<'py, f64>,
    threads: i64,
) -> PyResult<Vec<(i8, Vec<Explained>)>> {
    let specs = constraint_specs(&constraints)?;
    explained(py, &robot.0, &specs, &poses, threads)
}

/// [`explained`] with a job's robot and constraints (meshes included).
#[pyfunction]
#[pyo3(signature = (job, poses, threads=0))]
pub fn explain_job_poses<'py>(
    py: Python<'py>,
    job: &PyJob,
    poses: numpy::PyReadonlyArray2<'py, f64>,
    threads: i64,
) -> PyResult<Vec<(i8, Vec<Explained>)>> {
    explained(
        py,
        &job.0.task.robot,
        &job.0.task.constraints,
        &poses,
        threads,
    )
}

/// An interval operation by name on `[lo, hi]` pairs (for cross-checks
/// against other interval libraries): the result, None when empty.
#[pyfunction]
pub fn interval_op(op: &str, args: Vec<(f64, f64)>) -> PyResult<Option<(f64, f64)>> {
    let args = args
        .into_iter()
        .map(|(lo, hi)| {
            Interval::try_new(lo, hi)
                .ok_or_else(|| invalid(format!("invalid interval [{lo}, {hi}]")))
        })
        .collect::<PyResult<Vec<_>>>()?;
    let r = apply_named(op, &args)
        .ok_or_else(|| invalid(format!("unknown interval operation \"{op}\"")))?;
    Ok((!r.is_empty()).then(|| (r.lo(), r.hi())))
}
