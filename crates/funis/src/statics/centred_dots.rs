//! Mean-value enclosures of the star columns and of dot products with them
//! over a pose box and every tolerance (issue 14, item 1), built on the
//! centred residual of `centred.rs` with a unit multiplier on one column:
//! the columns of a preconditioned matrix `C·[W]` ([`centred_columns`]) and
//! the dot products of a Farkas vector with a column or with the weight's
//! wrench ([`column_dot`], [`weight_dot`]), each intersected with its
//! natural enclosure.

use super::centred::{BoxFrame, WeightTerm};
use super::certificate_dot;
use crate::interval::{FloatDots, Interval};
use crate::robot::Robot;

/// The enclosure of `y·c_i(x)` over the box and every tolerance, for
/// column `i` of the star matrix (`i = n` the weight's unit-mass column of
/// SECW), `natural` its natural enclosure: the natural `y·[c_i]`
/// intersected with the mean-value form over `frame`'s box (for the
/// interval checks of Farkas vectors).
pub(crate) fn column_dot(
    robot: &Robot,
    frame: &BoxFrame,
    y: &[f64],
    natural: &[Interval; 6],
    i: usize,
) -> Interval {
    match unit_multipliers(robot, i) {
        Some((t, weight)) => centred_dot(robot, frame, y, natural, &t[..=robot.n_cables()], weight),
        None => certificate_dot(y, natural),
    }
}

/// The multipliers and weight term that make the residual column `i` alone
/// (`i = n` the weight's unit-mass column), or `None` beyond them.
fn unit_multipliers(robot: &Robot, i: usize) -> Option<([f64; MAX_COLUMNS], WeightTerm)> {
    let n = robot.n_cables();
    if i > n || n >= MAX_COLUMNS {
        return None;
    }
    let mut t = [0.0; MAX_COLUMNS];
    t[i] = 1.0;
    let weight = if i == n {
        WeightTerm::Column
    } else {
        WeightTerm::Absent
    };
    Some((t, weight))
}

/// `C·v` for the float rows `c`, each row's dot product enclosed in one
/// rounding-aware pass (`crate::interval::float_dot`).
pub(crate) fn times_rows(c: &[[f64; 6]; 6], v: &[Interval; 6]) -> [Interval; 6] {
    let v = FloatDots::new(v);
    c.map(|row| v.dot(&row))
}

/// The enclosures of `C·c_i(x)` over the box and every tolerance, for each
/// column `i` of `indices` (as in [`column_dot`]): `naive[k]`, an enclosure
/// of column `indices[k]` (`C` times the natural column), intersected with
/// the mean-value form, in which the derivative of every entry is taken
/// after `C` (its cancellations kept, as in [`BoxFrame::centred_residual`]). The
/// columns of a preconditioned matrix `C·[W]` enclosed so are narrower than
/// `C` times independent entries wherever the pose or a tolerance moves
/// several entries of a column together.
pub(crate) fn centred_columns(
    robot: &Robot,
    frame: &BoxFrame,
    c: &[[f64; 6]; 6],
    naive: &[[Interval; 6]],
    indices: &[usize],
) -> Vec<[Interval; 6]> {
    naive
        .iter()
        .zip(indices)
        .map(|(naive, &i)| {
            let Some((t, weight)) = unit_multipliers(robot, i) else {
                return *naive;
            };
            let t = &t[..=robot.n_cables()];
            let centred = frame.centred_residual(robot, t, &[], weight, &[Interval::ZERO; 6], c);
            let both: [Interval; 6] = std::array::from_fn(|k| naive[k].intersect(centred[k]));
            if both.iter().any(|x| x.is_empty()) {
                *naive
            } else {
                both
            }
        })
        .collect()
}

/// The enclosure of `y·w(x)`, `w` the weight's wrench and `natural` its
/// natural enclosure, by both forms intersected (over `frame`'s box).
pub(crate) fn weight_dot(
    robot: &Robot,
    frame: &BoxFrame,
    y: &[f64],
    natural: &[Interval; 6],
) -> Interval {
    let t = [0.0; MAX_COLUMNS];
    let n = robot.n_cables().min(MAX_COLUMNS);
    centred_dot(robot, frame, y, natural, &t[..n], WeightTerm::Weight)
}

/// Columns [`column_dot`] and [`weight_dot`] handle without allocating.
const MAX_COLUMNS: usize = 32;

fn centred_dot(
    robot: &Robot,
    frame: &BoxFrame,
    y: &[f64],
    natural: &[Interval; 6],
    t: &[f64],
    weight: WeightTerm,
) -> Interval {
    let mut c = [[0.0; 6]; 6];
    for (ck, &yk) in c[0].iter_mut().zip(y) {
        *ck = yk;
    }
    let centred = frame.centred_residual(robot, t, &[], weight, &[Interval::ZERO; 6], &c)[0];
    let natural = certificate_dot(y, natural);
    let both = natural.intersect(centred);
    if both.is_empty() {
        natural
    } else {
        both
    }
}
