//! # funis — guaranteed analysis of cable-driven parallel robots
//!
//! The core library, in layers whose dependencies run one way (issue 13):
//!
//! 1. [`interval`] — interval arithmetic with outward rounding;
//! 2. [`solver`] — the constraint interface, branch-and-prune pavers and
//!    contractors;
//! 3. [`robot`] — robot models, point-wise kinematics, pose boxes;
//! 4. [`io`] — text inputs (TOML, decimals as enclosures) and robot files;
//! 5. mechanics — [`statics`], [`cable`] mechanics, [`collision`] primitives;
//! 6. [`constraints`] — one per kind, their registry and conjunction;
//! 7. [`analysis`] — tasks, the analysis process, grid mode;
//! 8. [`job`] — job files, checkpoints, runs;
//! 9. [`trajectory`] — paths with a tracking error, checked by bisecting
//!    time;
//! 10. [`synthesis`] — design variables, the synthesis process, blame;
//!
//! and the one [`Error`] over every layer's, for the binding.
//!
//! Units are SI everywhere (m, rad, kg, N); z points up; orientations are
//! roll–pitch–yaw about the fixed axes x, y, z (see
//! [`interval::rotation_matrix`]).

pub mod analysis;
pub mod cable;
pub mod collision;
pub mod constraints;
mod error;
pub mod interval;
pub mod io;
pub mod job;
pub mod robot;
pub mod solver;
pub mod statics;
pub mod synthesis;
pub mod trajectory;

pub use error::Error;
