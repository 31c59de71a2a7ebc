//! The errors the library returns to its callers: one enum over every
//! layer's, mapped one to one onto Python exceptions by the binding.

use crate::analysis::AnalysisError;
use crate::cable::CableError;
use crate::collision::MeshError;
use crate::interval::BoxError;
use crate::io::FileError;
use crate::job::{CheckpointError, JobError};
use crate::solver::UnknownName;
use crate::synthesis::SynthesisError;

/// Any error of funis.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A robot or job file is missing, malformed or invalid.
    #[error(transparent)]
    File(#[from] FileError),
    /// A mesh cannot be read or is invalid.
    #[error(transparent)]
    Mesh(#[from] MeshError),
    /// An analysis could not run with these inputs.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// A checkpoint could not be written or read.
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
    /// A checkpoint does not belong to the job resumed.
    #[error("the checkpoint does not match this job: {0}")]
    Mismatch(String),
    /// A cable computation has no answer (invalid inputs, or no
    /// equilibrium found).
    #[error(transparent)]
    Cable(#[from] CableError),
    /// Bounds that make no box.
    #[error(transparent)]
    Box(#[from] BoxError),
    /// An option's name is unknown.
    #[error(transparent)]
    UnknownName(#[from] UnknownName),
    /// An argument of an API call is invalid (the message says which and why).
    #[error("{0}")]
    InvalidArgument(String),
    /// The workers of a distributed synthesis failed.
    #[error(transparent)]
    Distributed(SynthesisError),
}

impl From<SynthesisError> for Error {
    fn from(e: SynthesisError) -> Error {
        match e {
            SynthesisError::Analysis(e) => Error::Analysis(e),
            SynthesisError::Checkpoint(e) => Error::Checkpoint(e),
            SynthesisError::Mismatch(m) => Error::Mismatch(m),
            e @ SynthesisError::Remote(_) => Error::Distributed(e),
        }
    }
}

impl From<JobError> for Error {
    fn from(e: JobError) -> Error {
        match e {
            JobError::Analysis(e) => Error::Analysis(e),
            JobError::Checkpoint(e) => Error::Checkpoint(e),
            JobError::Mismatch(m) => Error::Mismatch(m),
        }
    }
}
