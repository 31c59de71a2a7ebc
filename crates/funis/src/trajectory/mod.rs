//! Trajectories (issue 18; thesis 5.6.3): a time-parametrised path of the
//! platform with a tracking error, checked against an analysis's
//! constraints by bisecting time (`check.rs`); the path and its enclosures
//! (`path.rs`); trajectory job files (`job_file.rs`).

mod check;
mod job_file;
mod path;

pub use check::{check_trajectory, TrajectoryCheck, TrajectoryTask};
pub use job_file::{parse_trajectory_job, read_trajectory_job, read_waypoints_csv, CSV_COLUMNS};
pub use path::{Interpolation, Path, PathError, Pose};

use crate::analysis::AnalysisError;
use crate::solver::{PaveSettings, Progress};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// A trajectory job: what to check, how, and where its results go.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectoryJob {
    /// A name for reports.
    pub name: String,
    /// Where the robot was read from.
    pub robot_file: PathBuf,
    /// The robot, the path, its tracking error and the constraints.
    pub task: TrajectoryTask,
    /// Paver settings: ε is one entry, the time resolution (s).
    pub settings: PaveSettings,
    /// Folder for results.
    pub output_dir: PathBuf,
}

impl TrajectoryJob {
    /// Checks the job's trajectory ([`check_trajectory`]).
    ///
    /// # Errors
    ///
    /// Those of [`check_trajectory`].
    pub fn run(
        &self,
        progress: &mut dyn FnMut(&Progress) -> bool,
    ) -> Result<TrajectoryCheck, AnalysisError> {
        check_trajectory(&self.task, &self.settings, progress)
    }
}
