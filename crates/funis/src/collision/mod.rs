//! Interference (thesis chapter 4, SPEC 5): validated meshes with their
//! bounding-volume trees, and guaranteed collision tests over pose boxes.

mod mesh;
mod platform_obstacle;

pub use mesh::{box_mesh, Mesh, MeshError, MeshSource, Placement};
pub use platform_obstacle::PlatformObstacle;
