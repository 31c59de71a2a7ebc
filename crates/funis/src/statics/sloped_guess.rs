//! Float guesses of tensions that follow the pose across a box, for the
//! centred checks (issue 14, item 1).
//!
//! The centred check ([`crate::statics::centred_tensions`]) fixes the
//! non-basic tensions at one value `T̂_N` for the whole box and proves the
//! basic ones within their limits. Where more than six cables leave a kernel
//! (WCW, SECW) or a set of solutions (SEW, WFW), the balancing tensions move
//! with the pose, and one `T̂_N` for a whole box may push some basic tension
//! through its limit at a corner although every pose of the box has
//! solutions: measured on IPAnema 2's WCW, about half of the boxes left
//! undetermined at ε = 0.1 m were so, every corner of them being wrench
//! closure. Here (for WCW and SECW; SEW and WFW do not use it yet) the
//! non-basic tensions are affine in the pose,
//! `T_N(x) = T̂_N + K·(x − x̂)`, with `T̂_N` and `K` from one float LP that
//! maximises the smallest distance to the limits at the box's centre and
//! corners, the basic tensions `T_B(x) = W_B(x)⁻¹·(b(x) − W_N(x)·T_N(x))`
//! being linear in `(T̂_N, K)` at each point. The LP only guides:
//! [`crate::statics::sloped_tensions`] proves the result over the whole box
//! and every tolerance.

use super::dense_lp::{Problem, Variable};
use super::{pivoted_columns, sloped_tensions, ResidualOf};
use crate::interval::Interval;
use minilp::{ComparisonOp, OptimizationDirection};
use nalgebra::{DMatrix, DVector};

/// The exponents `p` of the column weights `t̂_i^p` from which the bases of
/// [`sloped_check`] are chosen (a column-pivoted QR of the weighted
/// midpoints): `p = 0` the best-conditioned basic block; `p = 1` the
/// smallest multipliers (the critical ones) non-basic, where the guess is
/// affine and exact instead of enclosed to second order, but the basic block
/// worse conditioned. On IPAnema 2's WCW, `p = ½` decided 89 % of what the
/// three decide, `p = 0` 4 % more, `p = ¼` 7 % more (`p = 1` almost
/// nothing after `p = 0`).
pub(crate) const BASIS_WEIGHTS: [f64; 3] = [0.5, 0.0, 0.25];

/// The limits and scale of a sloped guess ([`sloped_guess`]).
pub(crate) struct SlopedScale<'a> {
    /// `(lo, hi)` of each multiplier.
    pub limits: &'a [(f64, f64)],
    /// The margin's unit in each multiplier's.
    pub per_unit: &'a [f64],
    /// The largest margin sought.
    pub cap: f64,
    /// Guesses with a smaller margin are not checked.
    pub min_margin: f64,
    /// The exponents of the column weights of the bases tried, in order
    /// (of [`BASIS_WEIGHTS`]).
    pub bases: &'a [f64],
}

/// The centred check with tensions affine in the pose: a guess fitted to the
/// box's centre and corners ([`sloped_guess`], systems `at` at the poses
/// [`fitting_poses`]) for bases chosen
/// with the weights of `scale.bases` from the midpoints' multipliers
/// `t_hat`, each proven over the box by [`sloped_tensions`] and accepted by
/// `accept`; stops at the first basis without a guess (the others then
/// seldom have one).
#[allow(clippy::too_many_arguments)]
pub(crate) fn sloped_check(
    of: &ResidualOf<'_>,
    columns: &[[Interval; 6]],
    rhs: &[Interval],
    mid: &DMatrix<f64>,
    t_hat: &[f64],
    at: &[PointSystem],
    scale: &SlopedScale<'_>,
    accept: impl Fn(&[Interval]) -> bool,
) -> bool {
    let m = columns.len();
    for &p in scale.bases {
        let weighted = DMatrix::from_fn(6, m, |k, i| mid[(k, i)] * t_hat[i].abs().powf(p));
        let order = pivoted_columns(&weighted);
        let Some(guess) = sloped_guess(of.region, &order, of.robot.n_cables(), at, scale) else {
            return false;
        };
        let proven = sloped_tensions(
            of,
            columns,
            rhs,
            &order,
            mid,
            &guess.t_hat,
            &guess.slopes,
            &accept,
        );
        if proven.is_some_and(|t| accept(&t)) {
            return true;
        }
    }
    false
}

/// Tensions affine in the pose: `T(x) = t_hat + slopes·(x − x̂)`, `x̂` the
/// box's centre (star tensions, N/m; slopes per metre or radian of each pose
/// coordinate, zero for the basic columns).
struct SlopedGuess {
    /// The tensions at the centre.
    t_hat: Vec<f64>,
    /// One row per column: the derivatives in the six pose coordinates.
    slopes: Vec<[f64; 6]>,
}

/// The float system `W(p)·T = b(p)` at a point pose `p` of a box (nominal
/// parameters).
pub(crate) struct PointSystem {
    /// The pose `p` (m, rad).
    pub pose: [f64; 6],
    /// The columns of `W(p)`.
    pub w: DMatrix<f64>,
    /// The right-hand side `b(p)`.
    pub b: Vec<f64>,
}

/// The pose coordinates that vary over `region`.
fn moving_coordinates(region: &[Interval]) -> Vec<usize> {
    (0..6).filter(|&k| region[k].width() > 0.0).collect()
}

/// The most pose coordinates that may vary in a box whose guesses are
/// fitted at its corners on every evaluation: beyond, the 2^d corners cost
/// more than the fit saves (with six, CoGiRo's SECW took × 11 the time, and
/// decided nothing more). A box's last chance
/// ([`crate::solver::Constraint::evaluate_last`]) may fit at more.
pub(crate) const MAX_FITTED_COORDINATES: usize = 3;

/// Whether [`fitting_poses`] gives poses for `region`: between one and
/// `max_moving` pose coordinates vary.
pub(crate) fn fits_at_corners(region: &[Interval], max_moving: usize) -> bool {
    (1..=max_moving).contains(&moving_coordinates(region).len())
}

/// Poses at which a float guess for a box is fitted: the centre, then every
/// corner of the pose coordinates that vary; `None` if none or more than
/// `max_moving` vary.
pub(crate) fn fitting_poses(region: &[Interval], max_moving: usize) -> Option<Vec<[f64; 6]>> {
    let centre: [f64; 6] = std::array::from_fn(|k| region[k].mid());
    if !fits_at_corners(region, max_moving) {
        return None;
    }
    let moving = moving_coordinates(region);
    let mut poses = vec![centre];
    for corner in 0..1usize << moving.len() {
        let mut p = centre;
        for (bit, &k) in moving.iter().enumerate() {
            p[k] = if corner >> bit & 1 == 1 {
                region[k].hi()
            } else {
                region[k].lo()
            };
        }
        poses.push(p);
    }
    Some(poses)
}

/// The guess maximising the smallest margin `s`, with `lo_i + s·per_unit_i ≤
/// T_i(p) ≤ hi_i − s·per_unit_i` (`scale`) at the centre and corners `p` of
/// the pose box (`s ≤ cap`), for the basis `order` (six basic columns first)
/// and the systems `at` at the poses [`fitting_poses`] of `region` (the
/// centre first); slopes
/// only for the non-basic columns below `sloped` (the cables: a weight's
/// column keeps a constant multiplier). `None` if no guess has `s >
/// min_margin` or some `W_B(p)` is singular.
fn sloped_guess(
    region: &[Interval],
    order: &[usize],
    sloped: usize,
    at: &[PointSystem],
    scale: &SlopedScale<'_>,
) -> Option<SlopedGuess> {
    let SlopedScale {
        limits,
        per_unit,
        cap,
        min_margin,
        ..
    } = *scale;
    let (basic, nonbasic) = order.split_at(6);
    let moving = moving_coordinates(region);
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let s = lp.add_var(1.0, (0.0, cap));
    let t_n: Vec<_> = nonbasic
        .iter()
        .map(|&i| lp.add_var(0.0, limits[i]))
        .collect();
    let k: Vec<Vec<_>> = nonbasic
        .iter()
        .map(|&i| {
            let n = if i < sloped { moving.len() } else { 0 };
            (0..n)
                .map(|_| lp.add_var(0.0, (f64::NEG_INFINITY, f64::INFINITY)))
                .collect()
        })
        .collect();
    let centre = at.first()?.pose;
    let mut at_centre = None;
    for PointSystem { pose: p, w, b } in at {
        let lu = DMatrix::from_fn(6, 6, |r, j| w[(r, basic[j])]).lu();
        let beta = lu.solve(&DVector::from_column_slice(b))?;
        let w_n = DMatrix::from_fn(6, nonbasic.len(), |r, j| w[(r, nonbasic[j])]);
        let h = lu.solve(&w_n)?;
        let delta: Vec<f64> = moving.iter().map(|&j| p[j] - centre[j]).collect();
        // T_N,i(p) = t_n,i + Σ_j k_ij·Δ_j, then T_B,r(p) = β_r − Σ_i H_ri·T_N,i(p).
        let t_n_terms = |i: usize, factor: f64| {
            let mut row = vec![(t_n[i], factor)];
            row.extend(k[i].iter().zip(&delta).map(|(v, d)| (*v, factor * d)));
            row
        };
        for (i, &col) in nonbasic.iter().enumerate() {
            bound_row(
                &mut lp,
                t_n_terms(i, 1.0),
                s,
                0.0,
                limits[col],
                per_unit[col],
            );
        }
        for (r, &col) in basic.iter().enumerate() {
            let row: Vec<_> = (0..nonbasic.len())
                .flat_map(|i| t_n_terms(i, -h[(r, i)]))
                .collect();
            bound_row(&mut lp, row, s, beta[r], limits[col], per_unit[col]);
        }
        if at_centre.is_none() {
            at_centre = Some((beta, h));
        }
    }
    let solution = super::guarded_lp::solve(&lp)?;
    if solution[s] <= min_margin {
        return None;
    }
    let (beta, h) = at_centre?;
    let mut t_hat = vec![0.0; order.len()];
    let mut slopes = vec![[0.0; 6]; order.len()];
    for (i, &col) in nonbasic.iter().enumerate() {
        t_hat[col] = solution[t_n[i]];
        for (v, &j) in k[i].iter().zip(&moving) {
            slopes[col][j] = solution[*v];
        }
    }
    for (r, &col) in basic.iter().enumerate() {
        t_hat[col] = beta[r]
            - nonbasic
                .iter()
                .enumerate()
                .map(|(i, &c)| h[(r, i)] * t_hat[c])
                .sum::<f64>();
    }
    Some(SlopedGuess { t_hat, slopes })
}

/// `lo + s·u ≤ constant + Σ terms ≤ hi − s·u` (the upper side where `hi` is
/// finite).
fn bound_row(
    lp: &mut Problem,
    terms: Vec<(Variable, f64)>,
    s: Variable,
    constant: f64,
    (lo, hi): (f64, f64),
    u: f64,
) {
    let mut row = terms;
    row.push((s, -u));
    lp.add_constraint(row.as_slice(), ComparisonOp::Ge, lo - constant);
    if hi.is_finite() {
        let last = row.len() - 1;
        row[last].1 = u;
        lp.add_constraint(row.as_slice(), ComparisonOp::Le, hi - constant);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fitting_poses_are_the_centre_and_the_corners_of_the_moving_coordinates() {
        let mut region = vec![Interval::point(0.0); 6];
        region[0] = Interval::new(-1.0, 1.0);
        region[4] = Interval::new(0.0, 0.2);
        let poses = fitting_poses(&region, MAX_FITTED_COORDINATES).unwrap();
        assert_eq!(poses.len(), 5);
        assert_eq!(poses[0], [0.0, 0.0, 0.0, 0.0, 0.1, 0.0]);
        assert!(poses[1..]
            .iter()
            .all(|p| p[0].abs() == 1.0 && (p[4] == 0.0 || p[4] == 0.2)));
        assert!(fitting_poses(&[Interval::point(1.0); 6], 6).is_none());
        assert!(fitting_poses(&[Interval::new(0.0, 1.0); 6], MAX_FITTED_COORDINATES).is_none());
        assert_eq!(
            fitting_poses(&[Interval::new(0.0, 1.0); 6], 6)
                .unwrap()
                .len(),
            65
        );
    }
}
