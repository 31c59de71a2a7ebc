//! The analysis of a task (a robot, a box, constraints): the paving of the
//! box and its verdict, and point-wise decisions of single poses.

mod analyze;
mod counterexample;
mod diagnosis;
mod dispatcher;
mod grid;
mod margins;
mod remote;
mod task;
mod verdict;

pub(crate) use analyze::workspace_problem;
pub use analyze::{analyze, analyze_with};
pub use counterexample::{candidate_stride, find_counterexample, Counterexample};
pub use diagnosis::{diagnose, with_tolerances_scaled, Diagnosis};
pub use dispatcher::{Dispatcher, Transport};
pub use grid::{evaluate_poses, explain_poses, Explained};
pub use margins::{inside_margins, ConstraintMargins};
pub use remote::{encode_chunk, same_version, worker_payload, Worker};
pub use task::{PreparedTask, Task};
pub use verdict::{
    conclude, Analysis, AnalysisVerdict, CounterexampleSummary, MarginSummary, Summary,
    WitnessSummary,
};

use crate::robot::POSE_DIM;

/// Errors of the analysis process.
#[derive(Debug, thiserror::Error)]
pub enum AnalysisError {
    /// A constraint's mesh does not read.
    #[error(transparent)]
    Mesh(#[from] crate::collision::MeshError),
    /// The box lacks the pose's dimensions.
    #[error(
        "the box has {found} dimensions; its first {POSE_DIM} are the pose (x, y, z, roll, pitch, yaw)"
    )]
    WorkspaceDimension {
        /// Dimensions found.
        found: usize,
    },
    /// ε has the wrong dimension or a non-positive entry.
    #[error("eps must have {dim} positive entries, one per dimension of the box, found {found:?}")]
    Eps {
        /// The ε given.
        found: Vec<f64>,
        /// The box's dimension.
        dim: usize,
    },
    /// The workers of a distributed run failed, or returned outcomes that
    /// do not check.
    #[error("the distributed evaluation failed: {reason}")]
    Remote {
        /// What failed.
        reason: String,
        /// The paving when it failed (the failed batch pending again): what
        /// a job checkpoints before it reports the error.
        paving: Box<crate::solver::Paving>,
    },
    /// The paving's boxes stored out of memory could not be written or read
    /// back.
    #[error("the paving's stored boxes: {reason}")]
    Stored {
        /// What failed.
        reason: String,
    },
    /// The workspace has an unbounded side, a position or an angle out of
    /// range, or a volume beyond the floats.
    #[error("the workspace: {reason}")]
    Workspace {
        /// What is wrong and what to give instead.
        reason: String,
    },
}
