//! Interference primitives (thesis chapter 4, SPEC 5): validated meshes of
//! closed shells with their bounding-volume trees, and the queries the
//! interference constraints (`crate::constraints`) and the design checks
//! rest on — a cable's sheath against a mesh, two cables' distance, the
//! sections of sagging cables.

mod design;
mod mesh;
pub(crate) mod sections;
pub(crate) mod segments;
pub(crate) mod sheath;
mod shells;

pub use design::{design_clashes, Contact, DesignCheck, DesignClash};
pub use mesh::{box_mesh, join_shells, Mesh, MeshError, MeshSource, Placement};
pub use shells::Shell;
