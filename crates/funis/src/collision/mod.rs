//! Interference primitives (thesis chapter 4, SPEC 5): validated meshes of
//! closed shells with their bounding-volume trees, and the queries the
//! interference constraints (`crate::constraints`) and the design checks
//! rest on — a cable's sheath against a mesh, two cables' distance, the
//! sections of sagging cables.

mod containment;
mod design;
mod mesh;
mod mesh_source;
mod section_tree;
pub(crate) mod sections;
pub(crate) mod segments;
pub(crate) mod sheath;
mod shells;

pub use design::{design_clashes, Contact, DesignCheck, DesignClash};
pub use mesh::{box_mesh, join_shells, Mesh, MeshError, Placement};
pub use mesh_source::MeshSource;
pub use shells::Shell;
