//! Point-wise (plain float) inverse kinematics with segment cables.

use super::Robot;
use crate::interval::{rotation_matrix_f64, IVec3};
use serde::Serialize;

/// A float pose `(x, y, z, roll, pitch, yaw)` in m and rad.
pub type Pose = [f64; 6];

/// The largest position coordinate a pose may have (m): beyond it, squared
/// cable lengths lose every digit of the robot's size, and near 10¹⁵⁴ they
/// overflow.
pub const MAX_POSITION: f64 = 1e6;

/// Why `pose` (named `what` in the message, e.g. "pose 3") is not one funis
/// computes with: a coordinate that is not a finite number, or a position
/// beyond ±[`MAX_POSITION`]; `Ok` for every other pose.
///
/// # Errors
///
/// The message, naming the coordinate and its value.
pub fn check_pose(pose: &Pose, what: &str) -> Result<(), String> {
    let names = super::POSE_NAMES;
    for (k, &v) in pose.iter().enumerate() {
        if !v.is_finite() {
            return Err(format!(
                "{what}: {} is {v}; a finite number is needed",
                names[k]
            ));
        }
        if k < 3 && v.abs() > MAX_POSITION {
            return Err(format!(
                "{what}: {} = {v:e} m is beyond ±{MAX_POSITION:e} m",
                names[k]
            ));
        }
    }
    Ok(())
}

/// Values of a robot's geometric parameters at one point of their tolerance
/// boxes (nominal values or a sample).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Geometry {
    /// Exit points A_i, world frame (m).
    pub exit_points: Vec<[f64; 3]>,
    /// Attachment points B_i, platform frame (m).
    pub platform_points: Vec<[f64; 3]>,
}

impl Geometry {
    /// The midpoints of the robot's tolerance boxes.
    #[must_use]
    pub fn nominal(robot: &Robot) -> Geometry {
        Geometry::pick(robot, &mut |x| x.mid())
    }

    /// One value per coordinate chosen by `pick` in each interval (e.g. a
    /// random sample for soundness tests).
    pub fn pick(robot: &Robot, pick: &mut dyn FnMut(crate::interval::Interval) -> f64) -> Geometry {
        let mut point = |v: &IVec3| [pick(v[0]), pick(v[1]), pick(v[2])];
        let exit_points = robot.cables.iter().map(|c| point(&c.exit_point)).collect();
        let platform_points = robot
            .cables
            .iter()
            .map(|c| point(&c.platform_point))
            .collect();
        Geometry {
            exit_points,
            platform_points,
        }
    }
}

/// Inverse kinematics of one pose, per cable.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct InverseKinematics {
    /// Attachment points B_i in the world frame (m).
    pub attachment_points: Vec<[f64; 3]>,
    /// Chord vectors A_iB_i = B_i − A_i, world frame (m).
    pub chords: Vec<[f64; 3]>,
    /// Chord lengths ‖A_iB_i‖ (m).
    pub lengths: Vec<f64>,
    /// Unit vectors from B_i toward A_i: the direction of the force a taut
    /// segment cable exerts on the platform.
    pub unit_vectors: Vec<[f64; 3]>,
}

/// Inverse kinematics of `pose` for the geometry `g` (segment cables).
///
/// # Example
///
/// ```
/// use funis::robot::{inverse_kinematics, Geometry};
/// let g = Geometry { exit_points: vec![[0.0, 0.0, 10.0]], platform_points: vec![[0.0, 0.0, 0.5]] };
/// let ik = inverse_kinematics(&g, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// assert_eq!(ik.lengths[0], 9.5);
/// assert_eq!(ik.unit_vectors[0], [0.0, 0.0, 1.0]);
/// ```
#[must_use]
pub fn inverse_kinematics(g: &Geometry, pose: Pose) -> InverseKinematics {
    let r = rotation_matrix_f64([pose[3], pose[4], pose[5]]);
    let mut out = InverseKinematics {
        attachment_points: Vec::with_capacity(g.exit_points.len()),
        chords: Vec::with_capacity(g.exit_points.len()),
        lengths: Vec::with_capacity(g.exit_points.len()),
        unit_vectors: Vec::with_capacity(g.exit_points.len()),
    };
    for (a, b) in g.exit_points.iter().zip(&g.platform_points) {
        let world_b = [0, 1, 2].map(|i| pose[i] + r[i][0] * b[0] + r[i][1] * b[1] + r[i][2] * b[2]);
        let chord = [0, 1, 2].map(|i| world_b[i] - a[i]);
        let length = (chord[0] * chord[0] + chord[1] * chord[1] + chord[2] * chord[2]).sqrt();
        out.attachment_points.push(world_b);
        out.chords.push(chord);
        out.lengths.push(length);
        out.unit_vectors.push(chord.map(|c| -c / length));
    }
    out
}
