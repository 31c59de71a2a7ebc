//! Runs of a job whose batches a Python evaluator sends to workers
//! (`funis.distributed`, Dask), and `funis._core.Worker`, the workers' side;
//! the same for the design boxes of a synthesis (`DesignWorker`).

use crate::errors::{core, distributed};
use crate::parallel::{run_parallel, ProgressArgs};
use funis::analysis::{worker_payload, Analysis, Dispatcher, Transport, Worker};
use funis::job::{Checkpoint, Job};
use funis::solver::PendingBox;
use funis::synthesis::{
    decode_answer, encode_request, synthesis_payload, DesignAnswer, DesignRequest, DesignWorker,
    Synthesis, SynthesisJob,
};
use pyo3::prelude::*;
use pyo3::types::PyBytes;

/// The Python evaluator as the dispatcher's transport: its methods
/// `submit(payload, chunks, expand, urgent) -> int`, `wait(int) -> [bytes]`,
/// `finished() -> [int]` and `chunks() -> int`.
struct PyTransport<'a> {
    evaluator: &'a Py<PyAny>,
    payload: &'a Py<PyBytes>,
}

impl Transport for PyTransport<'_> {
    fn submit(&mut self, chunks: Vec<Vec<u8>>, expand: usize, urgent: bool) -> Result<u64, String> {
        Python::attach(|py| -> PyResult<u64> {
            let chunks: Vec<Bound<'_, PyBytes>> =
                chunks.iter().map(|c| PyBytes::new(py, c)).collect();
            self.evaluator
                .call_method1(
                    py,
                    "submit",
                    (self.payload.bind(py), chunks, expand, urgent),
                )?
                .extract(py)
        })
        .map_err(|e| e.to_string())
    }

    fn wait(&mut self, submission: u64) -> Result<Vec<Vec<u8>>, String> {
        Python::attach(|py| -> PyResult<Vec<Vec<u8>>> {
            self.evaluator
                .call_method1(py, "wait", (submission,))?
                .extract(py)
        })
        .map_err(|e| e.to_string())
    }

    fn finished(&mut self) -> Result<Vec<u64>, String> {
        Python::attach(|py| -> PyResult<Vec<u64>> {
            self.evaluator.call_method0(py, "finished")?.extract(py)
        })
        .map_err(|e| e.to_string())
    }

    fn chunks(&mut self) -> Result<usize, String> {
        Python::attach(|py| -> PyResult<usize> {
            self.evaluator.call_method0(py, "chunks")?.extract(py)
        })
        .map_err(|e| e.to_string())
    }
}

/// Runs `job` (`Job::run_with`) on `threads` threads; with `evaluate`, the
/// batches are evaluated on workers through that Python object
/// (`funis.distributed.DaskEvaluator`, the [`PyTransport`]); its attributes
/// `expand`, `max_kept` and `ahead` set the [`Dispatcher`], whose counts are
/// set on it after the run (`round_trips`, `sent`, `kept_hits`).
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
        e.getattr("ahead")?.extract()?,
    );
    let payload = PyBytes::new(py, &worker_payload(&job.task, &job.settings)).unbind();
    let mut transport = PyTransport {
        evaluator: &evaluate,
        payload: &payload,
    };
    let out = run_parallel(py, threads, progress, |cb| {
        let mut remote = |batch: &[PendingBox], upcoming: &mut dyn Iterator<Item = &PendingBox>| {
            dispatcher.evaluate(batch, upcoming, &mut transport)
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

/// Runs a synthesis job (`SynthesisJob::run_with`) on `threads` threads,
/// the analyses of its design boxes made by the Python object `evaluate`
/// (`funis.distributed.DaskEvaluator`): its method
/// `designs(payload, requests) -> [answer]` takes and returns MessagePack
/// bytes, one per design box, in order.
pub fn run_synthesis_job(
    py: Python<'_>,
    job: &SynthesisJob,
    start: Option<Synthesis>,
    threads: i64,
    progress: Option<Py<PyAny>>,
    evaluate: &Py<PyAny>,
) -> PyResult<Result<Synthesis, funis::synthesis::SynthesisError>> {
    let payload = PyBytes::new(py, &synthesis_payload(&job.problem)).unbind();
    run_parallel(py, threads, progress, |cb| {
        let mut remote = |requests: &[DesignRequest]| -> Result<Vec<DesignAnswer>, String> {
            let answers = Python::attach(|py| -> PyResult<Vec<Vec<u8>>> {
                let requests: Vec<Bound<'_, PyBytes>> = requests
                    .iter()
                    .map(|r| PyBytes::new(py, &encode_request(r)))
                    .collect();
                evaluate
                    .call_method1(py, "designs", (payload.bind(py), requests))?
                    .extract(py)
            })
            .map_err(|e| e.to_string())?;
            answers.iter().map(|a| decode_answer(a)).collect()
        };
        job.run_with(start, &mut |p| cb(p.args()), Some(&mut remote))
    })
}

/// A worker's side of a distributed synthesis: the task (meshes checked
/// once), then the analyses of design boxes.
#[pyclass(name = "DesignWorker", module = "funis._core", frozen)]
pub struct PyDesignWorker(DesignWorker);

#[pymethods]
impl PyDesignWorker {
    /// The worker of a synthesis payload sent by the client.
    #[new]
    fn new(payload: &[u8]) -> PyResult<PyDesignWorker> {
        DesignWorker::new(payload)
            .map(PyDesignWorker)
            .map_err(distributed)
    }

    /// The answer to one design box's request, its analysis on `threads`
    /// threads without the GIL.
    #[pyo3(signature = (request, threads=1))]
    fn evaluate(&self, py: Python<'_>, request: Vec<u8>, threads: i64) -> PyResult<Py<PyBytes>> {
        let answer = run_parallel::<_, crate::parallel::Counts>(py, threads, None, |_| {
            self.0.evaluate(&request)
        })?
        .map_err(distributed)?;
        Ok(PyBytes::new(py, &answer).unbind())
    }
}
