//! Workspace constraints over pose boxes and the analysis process.

mod analysis;
mod cable_length;
mod inclination;
mod pose_box;
mod resume;

pub use analysis::{
    analyze, conclude, evaluate_poses, explain_pose, Analysis, AnalysisError, AnalysisVerdict,
    ConstraintSpec, Job, Summary, WitnessSummary,
};
pub use cable_length::CableLength;
pub use inclination::Inclination;
pub use pose_box::{chord_offset, orientation, position, POSE_DIM, POSE_NAMES};
pub use resume::{resumed_paving, DEFAULT_CHECKPOINT_EVERY_S};
