//! Robot models and point-wise kinematics.

mod kinematics;
mod model;

pub use kinematics::{inverse_kinematics, Geometry, InverseKinematics, Pose};
pub use model::{Cable, CableModel, Platform, Robot};
