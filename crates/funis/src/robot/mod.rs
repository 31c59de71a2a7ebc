//! Robot models, point-wise kinematics and the layout of pose boxes.

mod kinematics;
mod model;
mod pose_box;

pub use kinematics::{
    check_pose, inverse_kinematics, Geometry, InverseKinematics, Pose, MAX_POSITION,
};
pub use model::{Cable, CableModel, Platform, Robot};
pub use pose_box::{chord_offset, orientation, position, POSE_DIM, POSE_NAMES};
