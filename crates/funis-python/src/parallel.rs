//! Runs a core computation without the GIL on a thread pool, with Python's
//! progress callback and Ctrl-C.

use funis::solver::Progress;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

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
    f: impl FnOnce(&mut dyn FnMut(&Progress) -> bool) -> T + Send,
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
                    let mut callback = |p: &Progress| -> bool {
                        if stop.load(Ordering::Relaxed) {
                            return false;
                        }
                        let Some(cb) = &progress else { return true };
                        Python::attach(|py| {
                            let args = (
                                p.evaluated,
                                p.fraction_done,
                                p.inside,
                                p.outside,
                                p.undetermined,
                            );
                            match cb.call1(py, args) {
                                Ok(v) => v.extract::<bool>(py).unwrap_or(true),
                                Err(e) => {
                                    callback_error = Some(e);
                                    false
                                }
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
