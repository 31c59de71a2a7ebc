//! Runs a core computation without the GIL on a thread pool, with Python's
//! progress callback and Ctrl-C.

use funis::solver::Progress;
use funis::synthesis::SynthesisProgress;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::RecvTimeoutError;

/// What an analysis reports to Python's progress callback after every
/// batch: `(evaluated, fraction_done, inside, outside, undetermined)`.
pub type Counts = (u64, f64, u64, u64, u64);

/// What a synthesis reports: `(analyses, fraction_decided, solution,
/// rejected, undetermined)`, the last three shares of the design volume.
pub type Shares = (u64, f64, f64, f64, f64);

/// A run's progress as the callback's arguments.
pub trait ProgressArgs {
    /// The callback's arguments.
    type Args;
    /// Them.
    fn args(&self) -> Self::Args;
}

impl ProgressArgs for Progress<'_> {
    type Args = Counts;
    fn args(&self) -> Counts {
        (
            self.evaluated,
            self.fraction_done,
            self.inside,
            self.outside,
            self.undetermined,
        )
    }
}

impl ProgressArgs for SynthesisProgress<'_> {
    type Args = Shares;
    fn args(&self) -> Shares {
        let v = &self.volumes;
        let share = |x: f64| if v.total > 0.0 { x / v.total } else { 0.0 };
        (
            self.analyses,
            self.fraction_decided(),
            share(v.solution),
            share(v.rejected),
            share(v.undetermined),
        )
    }
}

/// The most worker threads a run may ask for.
const MAX_THREADS: usize = 4096;

/// Runs `f` without the GIL on a pool of `threads` threads (0: all cores),
/// calling the Python `progress(*args) -> bool` after every batch with what
/// `f` reports ([`Counts`] for analyses, [`Shares`] for syntheses). The calling (main) thread stays
/// out of the pool and checks for Ctrl-C every 50 ms: Python runs signal
/// handlers on the main thread only. An interruption stops the run cleanly
/// (status `interrupted`, checkpoint written) instead of raising.
pub fn run_parallel<T: Send, A: Send + for<'py> pyo3::call::PyCallArgs<'py>>(
    py: Python<'_>,
    threads: i64,
    progress: Option<Py<PyAny>>,
    f: impl FnOnce(&mut dyn FnMut(A) -> bool) -> T + Send,
) -> PyResult<T> {
    let threads = usize::try_from(threads)
        .ok()
        .filter(|n| *n <= MAX_THREADS)
        .ok_or_else(|| {
            crate::errors::invalid(format!(
                "threads: expected 0 (one per core) to {MAX_THREADS}, got {threads}"
            ))
        })?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    let stop = AtomicBool::new(false);
    let mut callback_error: Option<PyErr> = None;
    let result = py.detach(|| {
        std::thread::scope(|scope| {
            let (done, finished) = std::sync::mpsc::channel::<()>();
            let worker = scope.spawn(|| {
                // Dropped when the run ends or unwinds from a panic.
                let _done = done;
                pool.install(|| {
                    let mut callback = |args: A| -> bool {
                        if stop.load(Ordering::Relaxed) {
                            return false;
                        }
                        let Some(cb) = &progress else { return true };
                        Python::attach(|py| match cb.call1(py, args) {
                            Ok(v) => v.extract::<bool>(py).unwrap_or(true),
                            Err(e) => {
                                callback_error = Some(e);
                                false
                            }
                        })
                    };
                    f(&mut callback)
                })
            });
            // The worker's end (or panic) drops the sender: the wait ends at
            // once, not at the next 50 ms tick.
            while let Err(RecvTimeoutError::Timeout) =
                finished.recv_timeout(std::time::Duration::from_millis(50))
            {
                if Python::attach(|py| py.check_signals().is_err()) {
                    stop.store(true, Ordering::Relaxed);
                }
            }
            worker.join()
        })
    });
    match (result, callback_error) {
        (_, Some(e)) => Err(e),
        (Ok(r), None) => Ok(r),
        (Err(_), None) => Err(pyo3::exceptions::PyRuntimeError::new_err(
            "internal error: the computation failed (a bug of funis: please report it with its inputs)",
        )),
    }
}
