//! Point-wise, still guaranteed, decisions ("grid mode"): each pose is the
//! degenerate box of itself, with every tolerance of the robot.

use super::AnalysisError;
use crate::constraints::{Conjunction, ConstraintSpec};
use crate::interval::Interval;
use crate::robot::Robot;
use crate::solver::{evaluate_unsplit, Verdict};
use rayon::prelude::*;

/// The verdict of the conjunction of `constraints` at each float pose
/// (`[x, y, z, roll, pitch, yaw]`, m and rad), each evaluated on the
/// degenerate box of the pose with every tolerance of the robot: the
/// point-wise, still guaranteed, "grid mode". Poses are evaluated in parallel;
/// the order of the result is the order of `poses`.
///
/// # Errors
///
/// [`AnalysisError`] if a constraint cannot be built (see
/// [`ConstraintSpec::build`]).
pub fn evaluate_poses(
    robot: &Robot,
    constraints: &[ConstraintSpec],
    poses: &[[f64; 6]],
) -> Result<Vec<Verdict>, AnalysisError> {
    let conjunction = Conjunction::new(
        constraints
            .iter()
            .map(|c| c.build(robot))
            .collect::<Result<_, _>>()?,
    );
    Ok(poses
        .par_iter()
        .map(|pose| evaluate_unsplit(&conjunction, &mut pose.map(Interval::point)))
        .collect())
}

/// Each constraint's verdict at the float pose (m, rad) with every
/// tolerance of the robot, and which part of it fails or is undecided, in
/// the order of `constraints`: a single-pose report (`funis collide`).
///
/// # Errors
///
/// [`AnalysisError`] if a constraint cannot be built.
pub fn explain_pose(
    robot: &Robot,
    constraints: &[ConstraintSpec],
    pose: [f64; 6],
) -> Result<Vec<(Verdict, Option<String>)>, AnalysisError> {
    constraints
        .iter()
        .map(|c| {
            let built = c.build(robot)?;
            let mut region: Vec<Interval> = pose.iter().map(|&x| Interval::point(x)).collect();
            let verdict = evaluate_unsplit(built.as_ref(), &mut region);
            let culprit = match verdict {
                Verdict::Inside => None,
                _ => built.culprit(&region),
            };
            Ok((verdict, culprit))
        })
        .collect()
}
