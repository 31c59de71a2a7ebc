//! Statics of segment cables: wrench matrices and point-wise tension
//! distributions.

mod equilibrium;
mod linear_systems;
mod strong_feasibility;
mod tension_distribution;
mod verified_lp;
mod wrench_closure;
mod wrench_feasibility;
mod wrench_matrix;

pub use equilibrium::{weight_wrench_enclosure, StaticEquilibrium};
pub use linear_systems::{
    enclose_solutions, enclose_solutions_hbr, gauss_elimination, has_full_column_rank, IMatrix,
};
pub use strong_feasibility::strongly_feasible;
pub use tension_distribution::{tension_distribution, TensionDistribution, TensionMethod};
pub(crate) use verified_lp::{centred_solution, pivoted_columns, verified_lower_bound};
pub use wrench_closure::{is_wrench_closure_f64, WrenchClosure};
pub use wrench_feasibility::WrenchFeasible;
pub use wrench_matrix::{nominal_weight_wrench, star_wrench_matrix, weight_wrench, wrench_matrix};
