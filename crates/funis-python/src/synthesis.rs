//! `funis._core.SynthesisJob`, `Synthesis` and the runs: synthesis, blame.

use crate::errors::{core, from_json, to_py};
use crate::parallel::{run_parallel, ProgressArgs};
use crate::robot::PyRobot;
use funis::interval::IntervalBox;
use funis::solver::BoxTable;
use funis::synthesis::{blame, design_robot, BlameMode, Synthesis, SynthesisJob};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use std::path::PathBuf;

/// A synthesis job (see `funis.SynthesisJob`).
#[pyclass(name = "SynthesisJob", module = "funis._core", frozen)]
pub struct PySynthesisJob(SynthesisJob);

#[pymethods]
impl PySynthesisJob {
    /// The job's name.
    #[getter]
    fn name(&self) -> String {
        self.0.name.clone()
    }

    /// The output folder.
    #[getter]
    fn output_dir(&self) -> PathBuf {
        self.0.output_dir.clone()
    }

    /// The checkpoint file written during the run.
    #[getter]
    fn checkpoint(&self) -> PathBuf {
        self.0.checkpoint()
    }

    /// The robot file's robot (before the variables set its parameters).
    #[getter]
    fn robot(&self) -> PyRobot {
        PyRobot(self.0.problem.task.robot.clone())
    }

    /// The variables' names, in order.
    #[getter]
    fn variables(&self) -> Vec<String> {
        self.0
            .problem
            .variables
            .iter()
            .map(|v| v.name.clone())
            .collect()
    }

    /// The job as Python objects.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.0)
    }

    /// A copy with other settings: ε-steps, time budget (s), inheritance,
    /// pose ε of the last step (`eps_position` m, `eps_orientation` rad),
    /// output folder.
    #[pyo3(signature = (steps=None, max_time_s=None, inherit=None, eps_position=None, eps_orientation=None, output_dir=None))]
    fn with_settings(
        &self,
        steps: Option<u32>,
        max_time_s: Option<f64>,
        inherit: Option<bool>,
        eps_position: Option<f64>,
        eps_orientation: Option<f64>,
        output_dir: Option<PathBuf>,
    ) -> PySynthesisJob {
        let mut job = self.0.clone();
        let s = &mut job.settings;
        s.steps = steps.unwrap_or(s.steps).max(1);
        s.max_time_s = max_time_s.or(s.max_time_s);
        s.inherit = inherit.unwrap_or(s.inherit);
        if let Some(e) = eps_position {
            s.pose.eps[..3].fill(e);
        }
        if let Some(e) = eps_orientation {
            s.pose.eps[3..6].fill(e);
        }
        if let Some(dir) = output_dir {
            job.output_dir = dir;
        }
        PySynthesisJob(job)
    }

    /// The robot of a design box (`lo`, `hi`, one bound per variable): every
    /// parameter a variable sets over its range there, with the robot file's
    /// tolerance about it.
    fn robot_for(&self, lo: Vec<f64>, hi: Vec<f64>) -> PyResult<PyRobot> {
        let region = core(IntervalBox::from_bounds(&lo, &hi))?;
        if region.dim() != self.0.problem.variables.len() {
            return Err(crate::errors::invalid(format!(
                "a design box has one interval per variable ({}), found {}",
                self.0.problem.variables.len(),
                region.dim()
            )));
        }
        Ok(PyRobot(design_robot(
            &self.0.problem.task.robot,
            &self.0.problem.variables,
            &region.0,
        )))
    }
}

/// The result of a synthesis (see `funis.SynthesisResult`).
#[pyclass(name = "Synthesis", module = "funis._core", frozen)]
pub struct PySynthesis(Synthesis);

#[pymethods]
impl PySynthesis {
    /// The state as Python objects (every box, the steps, the status), but
    /// for the pose boxes each open design box's analysis would start from
    /// (the checkpoint keeps them; converting them cost more than the rest).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let mut state = serde_json::to_value(&self.0)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        for key in ["undetermined", "pending"] {
            if let Some(serde_json::Value::Array(boxes)) = state.get_mut(key) {
                for b in boxes {
                    if let serde_json::Value::Object(map) = b {
                        map.remove("open");
                    }
                }
            }
        }
        from_json(py, &state)
    }

    /// Volumes: solution, rejected, undetermined, total, and completeness.
    fn volumes(&self) -> (f64, f64, f64, f64, f64) {
        let v = self.0.volumes();
        (
            v.solution,
            v.rejected,
            v.undetermined,
            v.total,
            v.completeness(),
        )
    }

    /// Every design box: `(lo, hi, status, constraint)`; status `INSIDE`
    /// (solution), `OUTSIDE` (rejected), `NOT_CERTIFIABLE`, `UNDETERMINED`
    /// or `PENDING`; `constraint` the rejecting one (−1 otherwise, and for a
    /// design check without an obstacle).
    fn boxes<'py>(&self, py: Python<'py>) -> PyResult<crate::job::BoxArrays<'py>> {
        let s = &self.0;
        let dim = s.initial.dim();
        let mut rows: Vec<(&IntervalBox, i8, i16)> = Vec::new();
        rows.extend(s.solutions.iter().map(|b| (b, BoxTable::INSIDE, -1)));
        rows.extend(s.rejected.iter().map(|r| {
            (
                &r.region,
                BoxTable::OUTSIDE,
                r.constraint.map_or(-1, |c| c as i16),
            )
        }));
        rows.extend(s.not_certifiable.iter().map(|r| {
            (
                &r.region,
                NOT_CERTIFIABLE,
                r.counterexample.constraint as i16,
            )
        }));
        rows.extend(
            s.undetermined
                .iter()
                .map(|d| (&d.region, BoxTable::UNDETERMINED, -1)),
        );
        rows.extend(s.pending.iter().map(|d| (&d.region, BoxTable::PENDING, -1)));
        let n = rows.len();
        let lo: Vec<f64> = rows
            .iter()
            .flat_map(|r| r.0 .0.iter().map(|x| x.lo()))
            .collect();
        let hi: Vec<f64> = rows
            .iter()
            .flat_map(|r| r.0 .0.iter().map(|x| x.hi()))
            .collect();
        Ok((
            PyArray1::from_vec(py, lo).reshape([n, dim])?,
            PyArray1::from_vec(py, hi).reshape([n, dim])?,
            PyArray1::from_vec(py, rows.iter().map(|r| r.1).collect()),
            PyArray1::from_vec(py, rows.iter().map(|r| r.2).collect()),
        ))
    }
}

/// The status code of a design box holding a proven failing design.
pub const NOT_CERTIFIABLE: i8 = 4;

/// Reads and validates a synthesis job file (and its robot file).
#[pyfunction]
pub fn read_synthesis_job(path: PathBuf) -> PyResult<PySynthesisJob> {
    core(funis::synthesis::read_synthesis_job(&path)).map(PySynthesisJob)
}

/// Runs a synthesis job; with `resume`, from its checkpoint (checked
/// against the job); with `refine` too, its undetermined design boxes
/// analysed again at the job's (smaller) pose ε.
/// With `evaluate`, the design boxes are analysed by that Python object's
/// workers (`funis.distributed`).
#[pyfunction]
#[pyo3(signature = (job, resume=false, refine=false, threads=0, progress=None, evaluate=None))]
pub fn run_synthesis(
    py: Python<'_>,
    job: &PySynthesisJob,
    resume: bool,
    refine: bool,
    threads: i64,
    progress: Option<Py<PyAny>>,
    evaluate: Option<Py<PyAny>>,
) -> PyResult<PySynthesis> {
    let job = &job.0;
    let start = resume
        .then(|| core(job.read_checkpoint(refine)))
        .transpose()?;
    let out = match &evaluate {
        Some(e) => crate::distributed::run_synthesis_job(py, job, start, threads, progress, e)?,
        None => run_parallel(py, threads, progress, |cb| {
            job.run(start, &mut |p| cb(p.args()))
        })?,
    };
    core(out).map(PySynthesis)
}

/// The blame of every constraint, `"incremental"` or `"concurrent"` (see
/// `funis.blame`).
#[pyfunction]
#[pyo3(signature = (job, mode="incremental", threads=0, progress=None))]
pub fn run_blame<'py>(
    py: Python<'py>,
    job: &PySynthesisJob,
    mode: &str,
    threads: i64,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let mode = match mode {
        "incremental" => BlameMode::Incremental,
        "concurrent" => BlameMode::Concurrent,
        other => {
            return Err(crate::errors::invalid(format!(
                "blame mode {other:?}: expected \"incremental\" or \"concurrent\""
            )))
        }
    };
    let job = &job.0;
    let out = run_parallel(py, threads, progress, |cb| {
        blame(&job.problem, &job.settings, mode, &mut |p| cb(p.args()))
    })?;
    to_py(py, &core(out)?)
}
