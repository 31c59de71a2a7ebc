//! Runs a core computation without the GIL on a thread pool, with Python's
//! progress callback and Ctrl-C.

use funis::solver::Progress;
use funis::synthesis::SynthesisProgress;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// What a run reports to Python's progress callback after every batch:
/// `(evaluated, fraction_done, inside, outside, undetermined)`.
pub type Counts = (u64, f64, u64, u64, u64);

/// A run's progress as the callback's arguments.
pub trait ProgressArgs {
    /// The callback's arguments.
    fn args(&self) -> Counts;
}

impl ProgressArgs for Progress<'_> {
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

/// A synthesis reports design boxes: analyses, the decided share of the
/// design volume, solutions, rejected (and not certifiable), undetermined.
impl ProgressArgs for SynthesisProgress<'_> {
    fn args(&self) -> Counts {
        let s = self.synthesis;
        (
            self.analyses,
            self.fraction_decided,
            s.solutions.len() as u64,
            (s.rejected.len() + s.not_certifiable.len()) as u64,
            (s.undetermined.len() + s.pending.len()) as u64,
        )
    }
}

/// Runs `f` without the GIL on a pool of `threads` threads (0: all cores),
/// calling the Python `progress(evaluated, fraction_done, inside, outside,
/// undetermined) -> bool` after every batch. The calling (main) thread stays
/// out of the pool and checks for Ctrl-C every 50 ms: Python runs signal
/// handlers on the main thread only. An interruption stops the run cleanly
/// (status `interrupted`, checkpoint written) instead of raising.
pub fn run_parallel<T: Send>(
    py: Python<'_>,
    threads: usize,
    progress: Option<Py<PyAny>>,
    f: impl FnOnce(&mut dyn FnMut(Counts) -> bool) -> T + Send,
) -> PyResult<T> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    let stop = AtomicBool::new(false);
    let mut callback_error: Option<PyErr> = None;
    let result = py.detach(|| {
        std::thread::scope(|scope| {
            let worker = scope.spawn(|| {
                pool.install(|| {
                    let mut callback = |counts: Counts| -> bool {
                        if stop.load(Ordering::Relaxed) {
                            return false;
                        }
                        let Some(cb) = &progress else { return true };
                        Python::attach(|py| match cb.call1(py, counts) {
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
            while !worker.is_finished() {
                std::thread::sleep(std::time::Duration::from_millis(50));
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
