//! The wrench-closure workspace WCW (thesis 5.2.3, eq. 5.3–5.5): the poses at
//! which the cables can balance any wrench, i.e. the wrench matrix has rank 6
//! and a kernel vector with every entry positive (its columns span ℝ⁶
//! positively). A positive scaling of the columns changes neither property,
//! so the star wrench matrix is used ([`star_wrench_matrix`]).
//!
//! On a pose box:
//!
//! * **inside** — a float LP at the centre finds `T̂` with `W*·T̂ = 0` and
//!   `0 < t ≤ T̂ ≤ 1`; the interval system of six pivoted columns with the
//!   others fixed at `T̂_N` is enclosed: a positive enclosure proves, for
//!   every pose and parameter value, a regular 6 × 6 block (rank 6) and a
//!   positive kernel vector;
//! * **outside** — a float LP finds `y` with `W*ᵀy > 0` (largest margin);
//!   checked over the box in interval arithmetic, it puts every column in an
//!   open half-space, so no positive kernel vector exists (Gordan's
//!   alternative). With six cables or fewer a positive kernel vector of a
//!   rank-6 matrix cannot exist: every box is outside.
//!
//! As for SEW, the entries of `[W*]` are enclosed as if independent: both
//! tests are sufficient only.

use super::equilibrium::{farkas_vector, interior_solution, verify_interior, BoxStatics};
use super::wrench_matrix::certificate_dot;
use crate::interval::Interval;
use crate::robot::Robot;
use crate::solver::{Constraint, Verdict};
use nalgebra::DMatrix;

/// WCW over pose boxes (see the module documentation).
pub struct WrenchClosure {
    robot: Robot,
}

impl WrenchClosure {
    /// The WCW constraint of `robot`.
    #[must_use]
    pub fn new(robot: &Robot) -> WrenchClosure {
        WrenchClosure {
            robot: robot.clone(),
        }
    }
}

impl Constraint for WrenchClosure {
    fn name(&self) -> &str {
        "wcw"
    }

    fn cost(&self) -> u32 {
        10
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        let m = self.robot.n_cables();
        if m <= 6 {
            return Verdict::Outside;
        }
        let BoxStatics { columns, mid, .. } = BoxStatics::new(&self.robot, region);
        let zero = [0.0; 6];
        if let Some(t_hat) = interior_solution(&mid, &zero, 1.0, 1.0) {
            if verify_interior(&columns, &[Interval::ZERO; 6], &mid, &t_hat) {
                return Verdict::Inside;
            }
        }
        if let Some(y) = farkas_vector(&mid, &zero, false) {
            if columns.iter().all(|c| certificate_dot(&y, c).lo() > 0.0) {
                return Verdict::Outside;
            }
        }
        Verdict::Undetermined
    }
}

/// Whether the float matrix `w` (6 × m) has rank 6 and a positive kernel
/// vector, by SVD and LP (a plain float check, for tests and grids; it
/// decides nothing about boxes).
#[must_use]
pub fn is_wrench_closure_f64(w: &DMatrix<f64>) -> bool {
    let sv = w.clone().svd(false, false).singular_values;
    let rank_ok = sv.iter().fold(f64::INFINITY, |a, &x| a.min(x)) > 1e-9 * sv.max();
    rank_ok
        && w.ncols() > 6
        && interior_solution(w, &[0.0; 6], 1.0, 1.0).is_some_and(|t| t.iter().all(|&x| x > 1e-9))
}
