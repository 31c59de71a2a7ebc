//! The constraints over pose boxes, one per file and named as in job files
//! (thesis chapters 4–5): each decides a box inside, outside or
//! undetermined with an interval proof, from the mechanics below it
//! (`crate::statics`, `crate::cable`, `crate::collision`). The registry
//! ([`ConstraintSpec`]) names them and reads their parameters for job files,
//! the command line and Python alike; a conjunction of them is one more.
//!
//! `wcw.rs` holds SECW too (WCW with the platform's weight as one more
//! cable), `catenary_workspaces.rs` SEW and WFW for catenary cables.

mod cable_cable;
mod cable_length;
mod cable_obstacle;
mod cable_platform;
mod cables;
mod catenary_workspaces;
mod conjunction;
mod implications;
mod inclination;
mod platform_obstacle;
mod sew;
mod spec;
mod wcw;
mod wfw;

pub use cable_cable::CableCable;
pub use cable_length::CableLength;
pub use cable_obstacle::CableObstacle;
pub use cable_platform::CablePlatform;
pub use catenary_workspaces::CatenaryWorkspace;
pub use conjunction::Conjunction;
pub use implications::implications;
pub use inclination::Inclination;
pub use platform_obstacle::PlatformObstacle;
pub use sew::StaticEquilibrium;
pub use spec::ConstraintSpec;
pub use wcw::WrenchClosure;
pub use wfw::WrenchFeasible;
