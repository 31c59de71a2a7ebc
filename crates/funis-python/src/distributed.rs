//! Runs of a job whose batches a Python evaluator sends to workers
//! (`funis.distributed`, Dask), and `funis._core.Worker`, the workers' side.

use crate::errors::{core, distributed};
use crate::parallel::{run_parallel, ProgressArgs};
use funis::analysis::{worker_payload, Analysis, Dispatcher, Worker};
use funis::job::{Checkpoint, Job};
use funis::solver::{Outcome, PendingBox};
use pyo3::prelude::*;
use pyo3::types::PyBytes;

/// Runs `job` (`Job::run_with`) on `threads` threads; with `evaluate`, the
/// batches are evaluated on workers through that Python object
/// (`funis.distributed.DaskEvaluator`): its attributes `expand` and
/// `max_kept` set the [`Dispatcher`], `chunks()` says how many chunks to
/// send at a time, and `evaluate(payload, chunks, expand)` returns one
/// answer per chunk (bytes: the job's worker payload, the chunks' texts, the
/// answers' texts). The dispatcher's counts are set on it after the run
/// (`round_trips`, `sent`, `kept_hits`).
pub fn run_job(
    py: Python<'_>,
    job: &Job,
    start: Option<Checkpoint>,
    refine: bool,
    threads: i64,
    progress: Option<Py<PyAny>>,
    evaluate: Option<Py<PyAny>>,
) -> PyResult<Analysis> {
    let Some(evaluate) = evaluate else {
        let out = run_parallel(py, threads, progress, |cb| {
            job.run(start, refine, &mut |p| cb(p.args()))
        })?;
        return core(out);
    };
    let e = evaluate.bind(py);
    let mut dispatcher = Dispatcher::new(
        e.getattr("expand")?.extract()?,
        e.getattr("max_kept")?.extract()?,
    );
    let payload = PyBytes::new(py, &worker_payload(&job.task, &job.settings)).unbind();
    let out = run_parallel(py, threads, progress, |cb| {
        let mut remote = |batch: &[PendingBox]| -> Result<Vec<Outcome>, String> {
            let chunks = Python::attach(|py| evaluate.call_method0(py, "chunks")?.extract(py))
                .map_err(|e: PyErr| e.to_string())?;
            dispatcher.evaluate(batch, chunks, &mut |texts, expand| {
                Python::attach(|py| -> PyResult<Vec<Vec<u8>>> {
                    let texts: Vec<Bound<'_, PyBytes>> =
                        texts.iter().map(|t| PyBytes::new(py, t)).collect();
                    evaluate
                        .call1(py, (payload.bind(py), texts, expand))?
                        .extract(py)
                })
                .map_err(|e| e.to_string())
            })
        };
        job.run_with(start, refine, &mut |p| cb(p.args()), Some(&mut remote))
    })?;
    e.setattr("round_trips", dispatcher.round_trips)?;
    e.setattr("sent", dispatcher.sent)?;
    e.setattr("kept_hits", dispatcher.kept_hits)?;
    core(out)
}

/// A worker's side of a distributed run (see `funis.distributed`): the
/// job's constraints built once from its payload, then batches evaluated.
#[pyclass(name = "Worker", module = "funis._core", frozen)]
pub struct PyWorker(Worker);

#[pymethods]
impl PyWorker {
    /// The worker of a payload sent by the client (meshes read here and
    /// checked against their SHA-256).
    #[new]
    fn new(payload: &[u8]) -> PyResult<PyWorker> {
        Worker::new(payload).map(PyWorker).map_err(distributed)
    }

    /// The answer to a chunk of boxes sent by the client: their outcomes
    /// and, with `expand` > 1, those of descendants evaluated ahead
    /// (`funis::analysis::Worker::evaluate`), on `threads` threads without
    /// the GIL.
    #[pyo3(signature = (chunk, expand=1, threads=1))]
    fn evaluate(
        &self,
        py: Python<'_>,
        chunk: Vec<u8>,
        expand: usize,
        threads: i64,
    ) -> PyResult<Py<PyBytes>> {
        let answer = run_parallel::<_, crate::parallel::Counts>(py, threads, None, |_| {
            self.0.evaluate(&chunk, expand)
        })?
        .map_err(distributed)?;
        Ok(PyBytes::new(py, &answer).unbind())
    }
}
