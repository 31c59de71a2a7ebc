//! Rohn's strong feasibility of interval linear systems (thesis 5.5.2,
//! eq. 5.12–5.16; Rohn 1981, Fiedler et al. 2006, theorem 2.14): whether
//! *every* system `A·x = b` with `A ∈ [A]`, `b ∈ [b]` has a solution with
//! `lo ≤ x ≤ hi`.
//!
//! Writing the limits as rows `x − s = lo`, `x + s' = hi` with `x, s, s' ≥ 0`
//! (point rows: the limits are *not* shifted into `b`, which would make the
//! right-hand side depend on `A`), the theorem says that the interval system
//! is strongly feasible if and only if, for each sign vector `y ∈ {±1}⁶` of
//! the six interval rows, the vertex system
//!
//! ```text
//! (A_c − diag(y)·Δ)·x = b_c + diag(y)·δ,   lo ≤ x ≤ hi
//! ```
//!
//! is feasible (`A_c, Δ`: midpoint and radius of `[A]`; `b_c, δ`: of `[b]`).
//! Proof of the direction used here: if some `(A, b)` of the box has no
//! solution, a Farkas vector `p` exists for it, and with `y = −sign(p)` the
//! vertex system has `pᵀA_y ≥ pᵀA` and `pᵀb_y ≤ pᵀb`, so `p` also proves the
//! vertex system infeasible. Row k of a vertex matrix is the row of lower
//! (`y_k = +1`) or upper (`y_k = −1`) bounds of `[A]`, with the upper or lower
//! bound of `b_k`: exact floats, no rounding. Rows of zero width give the
//! same system for both signs and are not enumerated.
//!
//! Each vertex system gets a float solution — one Newton step from the
//! midpoint system's most centred solution (an LP solved once), else the
//! vertex system's own LP — verified by the Jansson check
//! ([`verify_interior_within`]); the result is *proven*
//! only if every vertex system is. The test is exact for the interval system
//! but, because callers enclose the entries of `W(pose)` separately, only
//! sufficient for the pose box.

use super::linear_systems::{pseudo_inverse, GUIDE_EPS};
use super::verified_lp::{centred_solution, newton_guess, verify_interior_within};
use crate::interval::Interval;
use nalgebra::DMatrix;

/// Whether every `A·x = b` with `A ∈ [A]` (6 × m, given as `columns`) and
/// `b ∈ rhs` is proven to have a solution with `limits[i].0 < x_i <
/// limits[i].1` (see the module documentation).
#[must_use]
pub fn strongly_feasible(
    columns: &[[Interval; 6]],
    rhs: &[Interval; 6],
    limits: &[(f64, f64)],
) -> bool {
    first_unproven_vertex(columns, rhs, limits).is_none()
}

/// The first vertex system that could not be proven feasible, as its rows'
/// choice (`true`: lower bounds of `[A]` with the upper bound of `b`), or
/// `None` if every one is: the interval system is then strongly feasible.
/// A failing vertex points at the right-hand sides that are hardest to
/// balance (callers look for an infeasibility certificate there).
#[must_use]
pub fn first_unproven_vertex(
    columns: &[[Interval; 6]],
    rhs: &[Interval; 6],
    limits: &[(f64, f64)],
) -> Option<[bool; 6]> {
    // A float guide for every vertex system without an LP each: one Newton
    // step `x = x_c + A_c⁺·(b_y − A_y·x_c)` from the midpoint system's most
    // centred solution `x_c`; the vertex system's own LP where that step
    // leaves the limits or is not proven.
    let a_c = DMatrix::from_fn(6, columns.len(), |k, i| columns[i][k].mid());
    let b_c = rhs.map(Interval::mid);
    let x_c = centred_solution(&a_c, &b_c, limits);
    let inverse = x_c
        .as_ref()
        .and_then(|_| pseudo_inverse(a_c.clone(), GUIDE_EPS));
    let newton = |a: &DMatrix<f64>, b: &[f64; 6]| {
        newton_guess(x_c.as_deref()?, inverse.as_ref()?, a, b, limits)
    };
    let mut failed = None;
    for_each_vertex(columns, rhs, |choice, a, b| {
        let point_columns = point_columns(a);
        let rhs_point = b.map(Interval::point);
        let verified =
            |x: Vec<f64>| verify_interior_within(&point_columns, &rhs_point, a, &x, limits);
        let proven = newton(a, b).is_some_and(verified)
            || centred_solution(a, b, limits).is_some_and(verified);
        if !proven {
            failed = Some(choice);
        }
        proven
    });
    failed
}

/// Calls `f(choice, A_y, b_y)` for each vertex system of the module
/// documentation (rows of zero width not enumerated) until it returns
/// `false`.
pub(crate) fn for_each_vertex(
    columns: &[[Interval; 6]],
    rhs: &[Interval; 6],
    mut f: impl FnMut([bool; 6], &DMatrix<f64>, &[f64; 6]) -> bool,
) {
    let thick = |x: Interval| x.lo() != x.hi();
    let wide: Vec<usize> = (0..6)
        .filter(|&k| thick(rhs[k]) || columns.iter().any(|c| thick(c[k])))
        .collect();
    let mut a = DMatrix::zeros(6, columns.len());
    let mut b = [0.0; 6];
    for signs in 0u32..(1 << wide.len()) {
        let mut choice = [false; 6];
        for k in 0..6 {
            let lower_rows = wide
                .iter()
                .position(|&r| r == k)
                .is_some_and(|bit| signs & (1 << bit) != 0);
            choice[k] = lower_rows;
            for (i, c) in columns.iter().enumerate() {
                a[(k, i)] = if lower_rows { c[k].lo() } else { c[k].hi() };
            }
            b[k] = if lower_rows { rhs[k].hi() } else { rhs[k].lo() };
        }
        if !f(choice, &a, &b) {
            return;
        }
    }
}

/// The columns of a float matrix as point intervals.
pub(crate) fn point_columns(a: &DMatrix<f64>) -> Vec<[Interval; 6]> {
    (0..a.ncols())
        .map(|i| std::array::from_fn(|k| Interval::point(a[(k, i)])))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::statics::verified_lp::centred_solution;
    use proptest::prelude::*;

    /// A 6 × 8 interval matrix of radius `r` around a well-spread midpoint.
    fn system(r: f64, seed: u64) -> Vec<[Interval; 6]> {
        let mut state = seed;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        (0..8)
            .map(|_| {
                std::array::from_fn(|_| {
                    let c = next();
                    Interval::new(c - r, c + r)
                })
            })
            .collect()
    }

    fn pick(x: Interval, f: f64) -> f64 {
        (x.lo() + f * (x.hi() - x.lo())).clamp(x.lo(), x.hi())
    }

    proptest! {
        /// Whenever the vertex test proves strong feasibility, every sampled
        /// member system has a solution within the limits (float LP).
        #[test]
        fn proven_systems_are_feasible_at_sampled_members(seed in 0u64..10_000, r in 0.0f64..0.2,
                                                          f in prop::collection::vec(0.0f64..=1.0, 54)) {
            let columns = system(r, seed);
            let rhs: [Interval; 6] = std::array::from_fn(|k| Interval::new(0.3 * (k as f64 - 2.5) - r, 0.3 * (k as f64 - 2.5) + r));
            let limits = vec![(0.0, 4.0); 8];
            if strongly_feasible(&columns, &rhs, &limits) {
                let a = DMatrix::from_fn(6, 8, |k, i| pick(columns[i][k], f[(6 * i + k) % 48]));
                let b: Vec<f64> = (0..6).map(|k| pick(rhs[k], f[48 + k])).collect();
                // Closed limits, widened by a hair so that a solution on the
                // border still has a positive margin in the LP.
                let closed = vec![(-1e-9, 4.0 + 1e-9); 8];
                prop_assert!(centred_solution(&a, &b, &closed).is_some());
            }
        }
    }

    #[test]
    fn point_system_with_an_interior_solution_is_proven() {
        let columns = system(0.0, 7);
        let a = DMatrix::from_fn(6, 8, |k, i| columns[i][k].mid());
        let x = [1.0, 2.0, 1.5, 0.5, 1.0, 2.5, 1.0, 0.7];
        let b: [Interval; 6] =
            std::array::from_fn(|k| Interval::point((0..8).map(|i| a[(k, i)] * x[i]).sum()));
        assert!(strongly_feasible(&columns, &b, &[(0.0, 4.0); 8]));
        // The same system with limits excluding the solution set's interior.
        assert!(!strongly_feasible(&columns, &b, &[(10.0, 11.0); 8]));
    }

    #[test]
    fn a_box_containing_an_infeasible_member_is_not_proven() {
        // 1 × 1 in row 0 (the other rows are x-free identities): a ∈ [−1, 1]
        // contains a = 0, for which a·x = 1 has no solution.
        let mut columns = vec![[Interval::ZERO; 6]; 6];
        for (i, c) in columns.iter_mut().enumerate() {
            c[i] = Interval::point(1.0);
        }
        columns[0][0] = Interval::new(-1.0, 1.0);
        let rhs = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0].map(Interval::point);
        assert!(!strongly_feasible(&columns, &rhs, &[(0.0, 10.0); 6]));
        // With a ∈ [0.5, 2] every member has x₀ = 1/a ∈ [0.5, 2]: proven.
        columns[0][0] = Interval::new(0.5, 2.0);
        assert!(strongly_feasible(&columns, &rhs, &[(0.0, 10.0); 6]));
        // ... but not within (0, 1.5): a = 0.5 needs x₀ = 2.
        assert!(!strongly_feasible(&columns, &rhs, &[(0.0, 1.5); 6]));
    }
}
