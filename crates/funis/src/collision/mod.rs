//! Interference (thesis chapter 4, SPEC 5): validated meshes with their
//! bounding-volume trees, and guaranteed collision tests over pose boxes.

mod cable_cable;
mod cable_obstacle;
mod cable_platform;
mod design;
mod mesh;
mod platform_obstacle;
mod sagging;
mod shells;

pub use cable_cable::CableCable;
pub use cable_obstacle::CableObstacle;
pub use cable_platform::CablePlatform;
pub use design::{design_clashes, Contact, DesignCheck, DesignClash};
pub use mesh::{box_mesh, join_shells, Mesh, MeshError, MeshSource, Placement};
pub use platform_obstacle::PlatformObstacle;
pub use shells::Shell;
