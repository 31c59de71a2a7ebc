//! The errors the library returns to its callers (one enum over every area,
//! mapped one to one onto Python exceptions by the binding).

use crate::io::FileError;
use crate::solver::CheckpointError;
use crate::workspace::AnalysisError;

/// Any error of funis.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A robot or job file is missing, malformed or invalid.
    #[error(transparent)]
    File(#[from] FileError),
    /// An analysis could not run with these inputs.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// A checkpoint could not be written or read.
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
    /// An argument of an API call is invalid (the message says which and why).
    #[error("{0}")]
    InvalidArgument(String),
    /// A point-wise solver found no solution (the message says which
    /// problem and why: no equilibrium exists, or the iterations failed).
    #[error("{0}")]
    NoConvergence(String),
}
