//! What an analysis decides (issue 13): a robot, a box to decide it over and
//! the constraints — no files, no settings. The box's first six dimensions
//! are the pose `[x, y, z, roll, pitch, yaw]` (m, rad) the constraints read;
//! further dimensions (time, design parameters) may follow, which the pose
//! constraints ignore. Meshes are held once by the constraints' sources and
//! shared by reference.

use super::AnalysisError;
use crate::collision::{design_clashes, DesignClash, Mesh};
use crate::constraints::implications;
use crate::constraints::ConstraintSpec;
use crate::interval::IntervalBox;
use crate::robot::{position, Robot, POSE_DIM};
use crate::solver::{Constraint, Problem};
use serde::{Deserialize, Serialize};

/// A robot, a box and constraints to decide over it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Task {
    /// The robot, every parameter an interval.
    pub robot: Robot,
    /// The box: the pose first (m, rad), then any further dimensions.
    pub region: IntervalBox,
    /// The constraints to prove over it.
    pub constraints: Vec<ConstraintSpec>,
}

impl Task {
    /// The task's constraints built for its robot.
    ///
    /// # Errors
    ///
    /// [`AnalysisError::Mesh`] if a mesh no longer reads,
    /// [`AnalysisError::WorkspaceDimension`] if the box has fewer than the
    /// pose's six dimensions.
    pub fn build(&self) -> Result<Vec<Box<dyn Constraint>>, AnalysisError> {
        if self.region.dim() < POSE_DIM {
            return Err(AnalysisError::WorkspaceDimension {
                found: self.region.dim(),
            });
        }
        Ok(self
            .constraints
            .iter()
            .map(|c| c.build(&self.robot))
            .collect::<Result<_, _>>()?)
    }

    /// The design checks (thesis 4.2.5) of the robot against the box's
    /// positions and the obstacles of its constraints, those not proven
    /// apart.
    ///
    /// # Errors
    ///
    /// [`AnalysisError::Mesh`] if an obstacle mesh no longer reads.
    pub fn design_clashes(&self) -> Result<Vec<DesignClash>, AnalysisError> {
        let meshes = self
            .constraints
            .iter()
            .enumerate()
            .filter_map(|(k, c)| match c {
                ConstraintSpec::PlatformObstacle { obstacle, .. }
                | ConstraintSpec::CableObstacle { obstacle, .. } => Some((k, obstacle)),
                _ => None,
            })
            .map(|(k, o)| Ok((k, o.mesh()?)))
            .collect::<Result<Vec<_>, crate::collision::MeshError>>()?;
        let obstacles: Vec<(usize, &Mesh)> = meshes.iter().map(|(k, m)| (*k, m.as_ref())).collect();
        Ok(design_clashes(
            &self.robot,
            &position(&self.region.0),
            &obstacles,
        ))
    }
}

/// A task's constraints built once (meshes read), with what each proves of
/// the others: the paver's problem, on the machine that runs the analysis
/// or on a worker of a distributed one (`remote.rs`).
pub struct PreparedTask {
    built: Vec<Box<dyn Constraint>>,
    implications: Vec<(usize, usize)>,
}

impl PreparedTask {
    /// Builds `task`'s constraints ([`Task::build`]) and their implications
    /// (`crate::constraints::implications`).
    ///
    /// # Errors
    ///
    /// Those of [`Task::build`].
    pub fn new(task: &Task) -> Result<PreparedTask, AnalysisError> {
        Ok(PreparedTask {
            built: task.build()?,
            implications: implications(&task.constraints, &task.robot),
        })
    }

    /// The constraints in the task's order.
    #[must_use]
    pub fn constraints(&self) -> Vec<&dyn Constraint> {
        self.built.iter().map(AsRef::as_ref).collect()
    }

    /// What each constraint proves of another: `(i, j)` where `i` inside
    /// proves `j` inside (`crate::constraints::implications`).
    #[must_use]
    pub fn implications(&self) -> &[(usize, usize)] {
        &self.implications
    }

    /// The paver's problem: the constraints with their implications.
    #[must_use]
    pub fn problem(&self) -> Problem<'_> {
        Problem::new(self.constraints()).with_implications(&self.implications)
    }
}
