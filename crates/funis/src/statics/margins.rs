//! Guaranteed tension margins over boxes proven inside (issue 14, item 3):
//! how far from their limits the cables can stay, for every pose, parameter
//! value and applied wrench of the box — the capacity margin of design tools,
//! here with a proof.
//!
//! The tensions are those of one family proven to balance the whole box: from
//! the float tensions `T̂` at its centre (the unique ones for six cables,
//! otherwise those of the widest margin in newtons, up to the largest force
//! to balance), the Jansson-style enclosure
//! ([`interior_tensions`]) and the centred one ([`centred_tensions`]) each
//! enclose tensions `T(x)` that balance every `x` of the box. With star
//! tensions `T_i = τ_i / ρ_i` and star limits `lo_i ≤ T_i ≤ hi_i` holding
//! `τ_min,i / ρ_i` and `τ_max,i / ρ_i` over the box (the narrowest limits of
//! the constraints), `τ_i − τ_min,i ≥ ρ_i·(inf T_i − lo_i)` and likewise
//! above, so `min_i ρ_i,lo · min(inf T_i − lo_i, hi_i − sup T_i)` bounds the
//! margin in newtons from below wherever it is positive. The larger bound of
//! the two enclosures is taken.
//!
//! Where neither gives a positive one (boxes too wide to enclose, which
//! Rohn's vertex systems proved inside), each vertex system is solved for its
//! widest margin `M_v` (float LP, up to the largest force to balance) and its
//! solution enclosed by the Jansson check: every vertex system then has a
//! solution with `T_i` within `lo_i + M/ρ_i,lo` and `hi_i − M/ρ_i,lo`, `M =
//! min_v M_v`, so by Rohn's theorem every system of the box has one, whose
//! `τ_i = ρ_i·T_i` keeps `M` from its limits. Else 0 (the box is proven
//! inside: 0 is a bound).

use super::strong_feasibility::{for_each_vertex, point_columns};
use super::{
    centred_tensions, column_length, interior_tensions, square_solution, widest_margin_solution,
    ResidualOf,
};
use crate::interval::Interval;
use nalgebra::DMatrix;

/// A guaranteed lower bound (N, ≥ 0) of the smallest distance of the tensions
/// to their limits over the box (see the module documentation): `columns`
/// the star wrench matrix over it (the `cables` columns of the cables first,
/// then any fictitious ones, whose margins do not count), `rhs` the wrenches to
/// balance (an interval per component: all of them at once), `limits` the
/// star limits, `of` what the residual is made of for the centred form (none
/// with fictitious columns).
pub(crate) fn tension_margin(
    of: Option<&ResidualOf<'_>>,
    cables: usize,
    columns: &[[Interval; 6]],
    rhs: &[Interval; 6],
    mid: &DMatrix<f64>,
    limits: &[(f64, f64)],
) -> f64 {
    let rhs_mid = rhs.map(Interval::mid);
    // The largest force to balance caps the margins the LPs look for.
    let cap = rhs_mid.iter().fold(1.0f64, |a, x| a.max(x.abs()));
    let t_hat = if columns.len() == 6 {
        square_solution(mid, &rhs_mid)
    } else {
        // The widest margin in newtons, up to the largest force to balance
        // (the fictitious columns have no length: any unit will do).
        let per_unit: Vec<f64> = columns
            .iter()
            .map(|c| {
                let length = (c[0].mid().powi(2) + c[1].mid().powi(2) + c[2].mid().powi(2)).sqrt();
                if length > 0.0 {
                    1.0 / length
                } else {
                    1.0
                }
            })
            .collect();
        widest_margin_solution(mid, &rhs_mid, limits, &per_unit, cap)
    };
    let undecided = |_: &[Interval]| false;
    let enclosed = t_hat.map_or(0.0, |t_hat| {
        let centred = of.and_then(|of| centred_tensions(of, columns, rhs, mid, &t_hat, undecided));
        [
            interior_tensions(columns, rhs, mid, &t_hat, undecided),
            centred,
        ]
        .iter()
        .flatten()
        .map(|t| margin_of(&t[..cables], columns, limits))
        .fold(0.0, f64::max)
    });
    if enclosed > 0.0 {
        return enclosed;
    }
    // Too wide to enclose: Rohn's vertex systems, each solved for its widest
    // margin and checked (see the module documentation).
    vertex_margin(columns, rhs, limits, cables, cap).max(0.0)
}

/// The smallest over Rohn's vertex systems of the margin proven for each
/// (its widest-margin float solution, enclosed by the Jansson check); stops
/// at the first that proves none (≤ 0).
fn vertex_margin(
    columns: &[[Interval; 6]],
    rhs: &[Interval; 6],
    limits: &[(f64, f64)],
    cables: usize,
    cap: f64,
) -> f64 {
    let per_unit: Vec<f64> = columns
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let length = column_length(c).lo();
            if i < cables && length > 0.0 {
                1.0 / length
            } else {
                0.0
            }
        })
        .collect();
    let mut margin = f64::INFINITY;
    for_each_vertex(columns, rhs, |_, a, b| {
        let rhs_point = b.map(Interval::point);
        let proven = widest_margin_solution(a, b, limits, &per_unit, cap)
            .and_then(|x| interior_tensions(&point_columns(a), &rhs_point, a, &x, |_| true))
            .map_or(-1.0, |t| margin_of(&t[..cables], columns, limits));
        margin = margin.min(proven);
        margin > 0.0
    });
    margin
}

/// `min_i ρ_i,lo · min(inf T_i − lo_i, hi_i − sup T_i)`, or a negative value
/// if some `T_i` may leave its limits.
fn margin_of(t: &[Interval], columns: &[[Interval; 6]], limits: &[(f64, f64)]) -> f64 {
    t.iter()
        .zip(columns)
        .zip(limits)
        .map(|((ti, c), &(lo, hi))| {
            let below = (Interval::point(ti.lo()) - Interval::point(lo)).lo();
            let above = if hi.is_finite() {
                (Interval::point(hi) - Interval::point(ti.hi())).lo()
            } else {
                f64::INFINITY
            };
            let star = below.min(above);
            if star.is_nan() || star <= 0.0 {
                return -1.0;
            }
            (Interval::point(star) * Interval::point(column_length(c).lo())).lo()
        })
        .fold(f64::INFINITY, f64::min)
}
