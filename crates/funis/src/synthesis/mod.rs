//! Design synthesis (issue 15; thesis 5.7, fig. 5.2; SPEC 6.3): the boxes of
//! designs — intervals at least as wide as the manufacturing tolerances —
//! every robot of which the analysis proves valid over the whole workspace,
//! the rejected ones with the pose box and constraint that reject them, and
//! the blame of each constraint when there are few solutions or none.

mod blame;
mod decide;
mod job_file;
mod nodes;
mod remote;
mod run;
mod search;
mod variables;

pub use blame::{blame, BlameEntry, BlameMode};
pub use decide::{DesignBox, Outcome, Rejection, SynthesisTask};
pub use job_file::{parse_synthesis_job, read_synthesis_job, SynthesisJob};
pub use nodes::{decide_nodes, MAX_COMBINATIONS};
pub use remote::{
    decode_answer, encode_request, synthesis_payload, DesignAnswer, DesignRequest, DesignWorker,
    RemoteDesigns,
};
pub use search::{
    synthesize_resume, synthesize_resume_with, DesignVolumes, NotCertifiable, StepReport,
    Synthesis, SynthesisProgress, SynthesisSettings,
};
pub use variables::{
    design_robot, design_space, CableQuantity, DesignVariable, NodeResult, NodeStatus, Parameter,
    Target, PARAMETER_NAMES,
};

use crate::analysis::AnalysisError;
use crate::job::CheckpointError;

/// Errors of a synthesis run.
#[derive(Debug, thiserror::Error)]
pub enum SynthesisError {
    /// An analysis could not run.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// A checkpoint could not be written or read.
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
    /// A checkpoint does not belong to this job.
    #[error("the checkpoint does not match this synthesis job: {0}")]
    Mismatch(String),
    /// The workers of a distributed run failed, or answered with outcomes
    /// that do not check (the last checkpoint holds the run so far).
    #[error(
        "the distributed evaluation failed: {0} (resume from the last checkpoint with --resume)"
    )]
    Remote(String),
}
