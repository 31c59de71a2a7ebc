//! Statics of segment cables: wrench matrices and point-wise tension
//! distributions.

mod tension_distribution;
mod wrench_matrix;

pub use tension_distribution::{tension_distribution, TensionDistribution, TensionMethod};
pub use wrench_matrix::{nominal_weight_wrench, star_wrench_matrix, weight_wrench, wrench_matrix};
