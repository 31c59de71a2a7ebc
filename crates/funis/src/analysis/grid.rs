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

/// A constraint's verdict at a pose and the part that fails or is undecided.
pub type Explained = (Verdict, Option<String>);

/// Each constraint's verdict at each float pose (m, rad) with every
/// tolerance of the robot, and which part of it fails or is undecided, in
/// the order of `constraints`: single-pose reports (`funis collide`) and pose
/// lists (`funis check-poses`). Each constraint is built once; poses are
/// decided in parallel, the result in the order of `poses`.
///
/// # Errors
///
/// [`AnalysisError`] if a constraint cannot be built.
pub fn explain_poses(
    robot: &Robot,
    constraints: &[ConstraintSpec],
    poses: &[[f64; 6]],
) -> Result<Vec<Vec<Explained>>, AnalysisError> {
    let built = constraints
        .iter()
        .map(|c| c.build(robot))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(poses
        .par_iter()
        .map(|pose| {
            built
                .iter()
                .map(|b| {
                    let mut region = pose.map(Interval::point);
                    let verdict = evaluate_unsplit(b.as_ref(), &mut region);
                    let culprit = match verdict {
                        Verdict::Inside => None,
                        _ => b.culprit(&region),
                    };
                    (verdict, culprit)
                })
                .collect()
        })
        .collect())
}
