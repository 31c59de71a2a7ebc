//! Statics of segment cables: wrench matrices (point-wise and enclosed over
//! pose boxes), verified enclosures of interval linear systems, the guiding
//! LPs and their interval checks, Rohn's vertex systems, and point-wise
//! tension distributions. The SEW, WCW, SECW and WFW constraints built on
//! them are in `crate::constraints`.

mod centred;
mod centred_dots;
mod dense_lp;
mod guarded_lp;
mod kernel_guess;
mod linear_systems;
mod margins;
mod sloped_guess;
mod strong_feasibility;
mod tension_distribution;
mod verified_lp;
mod wrench_matrix;

pub(crate) use centred::{affine_multiplier, BoxFrame, WeightTerm};
pub(crate) use centred_dots::{centred_columns, column_dot, times_rows, weight_dot};
pub(crate) use kernel_guess::{kernel_guess, KernelGuess};
pub(crate) use linear_systems::GUIDE_EPS;
pub use linear_systems::{
    bounded_svd, enclose_solutions, enclose_solutions_hbr, gauss_elimination, has_full_column_rank,
    pseudo_inverse, IMatrix, PreparedMatrix,
};
pub(crate) use margins::tension_margin;
pub(crate) use sloped_guess::{
    fits_at_corners, fitting_poses, sloped_check, PointSystem, SlopedScale, BASIS_WEIGHTS,
    MAX_FITTED_COORDINATES,
};
pub(crate) use strong_feasibility::first_unproven_vertex;
pub use strong_feasibility::strongly_feasible;
pub use tension_distribution::{tension_distribution, TensionDistribution, TensionMethod};
pub use verified_lp::is_wrench_closure_f64;
pub(crate) use verified_lp::{
    bounded_farkas, centred_solution, centred_tensions, farkas_vector, farkas_vector_over,
    interior_solution, interior_tensions, newton_guess, pivoted_columns, sloped_tensions,
    some_outside, square_solution, strictly_within, verified_lower_bound, verify_centred_within,
    verify_interior, verify_interior_within, widest_margin_solution, ResidualOf,
};
pub(crate) use wrench_matrix::{
    certificate_dot, column_length, icross, nominal_star_matrix, star_column, BoxStatics,
};
pub use wrench_matrix::{
    is_point_mass, nominal_weight_wrench, star_wrench_matrix, weight_wrench,
    weight_wrench_enclosure, wrench_matrix,
};
