//! # funis — guaranteed analysis of cable-driven parallel robots
//!
//! The core library: interval arithmetic with outward rounding
//! ([`interval`]), branch-and-prune pavers and contractors ([`solver`]), robot
//! models and point-wise kinematics ([`robot`]), workspace constraints and the
//! analysis process ([`workspace`]), statics ([`statics`]), cable mechanics
//! ([`cable`]), interference ([`collision`]), and the robot and job files
//! ([`io`]).
//!
//! Units are SI everywhere (m, rad, kg, N); z points up; orientations are
//! roll–pitch–yaw about the fixed axes x, y, z (see
//! [`interval::rotation_matrix`]).

pub mod cable;
pub mod collision;
mod error;
pub mod interval;
pub mod io;
pub mod robot;
pub mod solver;
pub mod workspace;
pub use error::Error;
pub mod statics;
