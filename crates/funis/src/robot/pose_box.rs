//! Layout of pose boxes: `[x, y, z, roll, pitch, yaw]` (m, rad).

use crate::interval::{IVec3, Interval, RotationBox};

/// Number of dimensions of a pose box.
pub const POSE_DIM: usize = 6;

/// Names of the pose dimensions, in order.
pub const POSE_NAMES: [&str; POSE_DIM] = ["x", "y", "z", "roll", "pitch", "yaw"];

/// The position part `[x, y, z]` of a pose box (m).
#[must_use]
pub fn position(region: &[Interval]) -> IVec3 {
    IVec3([region[0], region[1], region[2]])
}

/// The rotations of the orientation part `[roll, pitch, yaw]` of a pose box
/// (rad).
#[must_use]
pub fn orientation(region: &[Interval]) -> RotationBox {
    RotationBox::new([region[3], region[4], region[5]])
}

/// Enclosure of `R·B − A` over the orientation box: the chord vector of a
/// cable minus the platform position, `A_iB_i − OQ` (m, world frame).
#[must_use]
pub fn chord_offset(rotations: &RotationBox, exit_point: &IVec3, platform_point: &IVec3) -> IVec3 {
    rotations.rotate(platform_point) - *exit_point
}
