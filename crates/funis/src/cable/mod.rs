//! Cable mechanics beyond the segment (thesis chapter 3, SPEC 4): the
//! elastic catenary point-wise, the sag of its sections, its attack angle,
//! interval enclosures over sets of cables, the exact geometrico-static
//! problems of a robot with such cables, and its inverse model over pose
//! boxes with the weak cable configurations (the catenary SEW and WFW
//! constraints built on it are in `crate::constraints`).

/// Why a cable computation has no answer.
#[derive(Debug, thiserror::Error)]
pub enum CableError {
    /// An argument is invalid (the message says which and why).
    #[error("{0}")]
    InvalidArgument(String),
    /// A point-wise solver found no solution (the message says which
    /// problem and why: no equilibrium exists, or the iterations failed).
    #[error("{0}")]
    NoConvergence(String),
}

mod attack_angle;
mod box_model;
mod box_system;
mod cable_krawczyk;
mod catenary;
mod enclosure;
mod geometrico_static;
mod sag;
mod slack;
mod slenderness;
mod solve;
mod square_newton;
mod stability;
mod weak_configurations;

pub use attack_angle::{attack_angle_bounds, cos_attack_angle};
pub use box_model::{inverse_model_over_box, BoxInverseModel, HALVINGS};
pub(crate) use box_system::{shares_residual, BoxCable, BoxSystem};
pub use catenary::{CableProperties, Catenary, EndForce};
pub use enclosure::CatenaryBox;
pub use geometrico_static::{
    forward_geometrico_static, inverse_geometrico_static, CableState, StaticState,
};
pub use slack::{akb_delta, akb_end_force, extreme_height, longest_slack_length};
pub use slenderness::{level_span_sag_ratio, max_sag_ratio, shortest_length_ratio};
pub use solve::{
    solve_end_force, solve_length, solve_length_for_horizontal_force, solve_length_for_tension,
    ForceAtB, SolveReport,
};
pub use stability::{pose_distance, principal_angles, Stability, StabilityReport};
pub(crate) use weak_configurations::{enclose_cable, proven_empty};
pub use weak_configurations::{slack_weight_wrench, CableEnclosure, CableRole, WeakConfiguration};
