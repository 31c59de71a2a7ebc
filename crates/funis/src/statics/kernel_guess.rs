//! A float guide for wrench closure when the kernel of `W` has one or two
//! dimensions (seven or eight columns for six wrench rows, the usual cable
//! counts): whether some `T > 0` has `W·T = 0`, and a centred one, read off
//! the kernel's rows (their signs, or their angles in the plane) instead of
//! solved for with an LP.
//!
//! Only a guide, like the LPs of `verified_lp`: the constraints verify a
//! positive answer in intervals (`verify_interior`) and ask the LP wherever
//! this one does not decide, so it changes no verdict; it only removes LPs.

use super::pivoted_columns;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// What the kernel says of `T > 0, W·T = 0`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum KernelGuess {
    /// A kernel vector with every entry positive, largest entry 1: the one
    /// whose rows' angles to the half-plane boundaries are the widest.
    Positive(Vec<f64>),
    /// No kernel vector is positive, by more than rounding.
    NoPositive,
    /// Too close to call, or a kernel of another dimension: ask the LP.
    Unknown,
}

/// Relative room below which the guide does not decide (rounding in the
/// kernel is about the unit roundoff times the basis' condition number,
/// which the pivoted QR keeps moderate).
const ROOM: f64 = 1e-7;

/// The guide for `w` (rows × columns, columns − rows = 1 or 2).
pub(crate) fn kernel_guess(w: &DMatrix<f64>) -> KernelGuess {
    let (rows, m) = w.shape();
    if m <= rows || m > rows + 2 || w.iter().any(|x| !x.is_finite()) {
        return KernelGuess::Unknown;
    }
    // A kernel basis: for the j-th column left out of the pivoted basis,
    // T_j = 1, the other left-out entries 0 and T_B = −W_B⁻¹·w_j.
    let order = pivoted_columns(w);
    let (basic, free) = order.split_at(rows);
    let lu = DMatrix::from_fn(rows, rows, |k, i| w[(k, basic[i])]).lu();
    let mut kernel = vec![[0.0; 2]; m];
    for (c, &j) in free.iter().enumerate() {
        let Some(x) = lu.solve(&DVector::from_fn(rows, |k, _| -w[(k, j)])) else {
            return KernelGuess::Unknown;
        };
        kernel[j][c] = 1.0;
        for (&b, &xb) in basic.iter().zip(x.iter()) {
            kernel[b][c] = xb;
        }
    }
    if kernel.iter().flatten().any(|x| !x.is_finite()) {
        return KernelGuess::Unknown;
    }
    if free.len() == 1 {
        line_guess(kernel.iter().map(|k| k[0]).collect())
    } else {
        plane_guess(&kernel)
    }
}

/// A one-dimensional kernel `k`: `±k` is positive where its entries share a sign.
fn line_guess(k: Vec<f64>) -> KernelGuess {
    let scale = k.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let room = ROOM * scale;
    if k.iter().all(|&x| x > room) || k.iter().all(|&x| x < -room) {
        let sign = scale.copysign(k[0]);
        return KernelGuess::Positive(k.iter().map(|x| x / sign).collect());
    }
    if k.iter().any(|&x| x > room) && k.iter().any(|&x| x < -room) {
        KernelGuess::NoPositive
    } else {
        KernelGuess::Unknown
    }
}

/// A two-dimensional kernel with rows `k_i`: `K·λ > 0` for some λ if and
/// only if every row lies in an open half-plane, i.e. the rows' angles span
/// less than π; λ bisects that span.
fn plane_guess(kernel: &[[f64; 2]]) -> KernelGuess {
    let norm = |k: &[f64; 2]| k[0].hypot(k[1]);
    let largest = kernel.iter().map(norm).fold(0.0f64, f64::max);
    if kernel.iter().any(|k| norm(k) <= ROOM * largest) {
        // A row near zero: that tension is near zero in every kernel vector.
        return KernelGuess::Unknown;
    }
    let mut angles: Vec<f64> = kernel.iter().map(|k| k[1].atan2(k[0])).collect();
    angles.sort_by(f64::total_cmp);
    // The largest gap between consecutive angles (around the circle); the
    // rows span the rest, from the angle after the gap onwards.
    let n = angles.len();
    let (gap, start) = (0..n)
        .map(|i| {
            let next = if i + 1 < n {
                angles[i + 1]
            } else {
                angles[0] + 2.0 * PI
            };
            (next - angles[i], next)
        })
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap_or((0.0, 0.0));
    let span = 2.0 * PI - gap;
    if span > PI + ROOM {
        return KernelGuess::NoPositive;
    }
    if span > PI - ROOM {
        return KernelGuess::Unknown;
    }
    let (s, c) = (start + 0.5 * span).sin_cos();
    let t: Vec<f64> = kernel.iter().map(|k| k[0] * c + k[1] * s).collect();
    let top = t.iter().fold(0.0f64, |a, &x| a.max(x));
    if t.iter().all(|&x| x > ROOM * top) {
        KernelGuess::Positive(t.iter().map(|x| x / top).collect())
    } else {
        KernelGuess::Unknown
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::statics::interior_solution;
    use proptest::prelude::*;

    /// A 6 × m matrix of `entries`; with `mix`, its last column is minus a
    /// positive combination of the others (so that it spans positively).
    fn matrix(m: usize, entries: &[f64], mix: Option<&[f64]>) -> DMatrix<f64> {
        let mut w = DMatrix::from_fn(6, m, |k, i| entries[6 * i + k]);
        if let Some(mix) = mix {
            for k in 0..6 {
                w[(k, m - 1)] = -(0..m - 1).map(|i| mix[i] * w[(k, i)]).sum::<f64>();
            }
        }
        w
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]
        #[test]
        fn agrees_with_the_lp_and_its_vectors_are_positive_kernel_vectors(
            m in 7usize..=8,
            entries in prop::collection::vec(-1.0f64..1.0, 48),
            mix in prop::option::of(prop::collection::vec(0.05f64..1.0, 7)),
        ) {
            let w = matrix(m, &entries, mix.as_deref());
            let lp = interior_solution(&w, &[0.0; 6], 1.0, 1.0);
            match kernel_guess(&w) {
                KernelGuess::Positive(t) => {
                    prop_assert!(t.iter().all(|&x| x > 0.0 && x <= 1.0), "{:?}", t);
                    let r = &w * DVector::from_column_slice(&t);
                    prop_assert!(r.amax() < 1e-9, "residual {}", r);
                    prop_assert!(lp.is_some(), "the LP finds no T > 0");
                }
                KernelGuess::NoPositive => prop_assert!(
                    lp.as_ref().is_none_or(|t| t.iter().any(|&x| x < 1e-6)),
                    "the LP finds {:?}", lp
                ),
                KernelGuess::Unknown => {}
            }
        }
    }

    #[test]
    fn decides_both_ways_and_leaves_other_kernels_to_the_lp() {
        let entries: Vec<f64> = (0..60).map(|i| (1.7 * f64::from(i) + 0.3).sin()).collect();
        let mix = [0.3, 0.9, 0.5, 0.7, 0.2, 0.6, 0.4];
        for m in [7, 8] {
            let spanning = matrix(m, &entries, Some(&mix));
            assert!(matches!(kernel_guess(&spanning), KernelGuess::Positive(_)));
            // Every column with a positive first entry: no T > 0 sums them to zero.
            let mut one_sided = spanning.clone();
            one_sided
                .row_mut(0)
                .iter_mut()
                .for_each(|x| *x = 0.5 + x.abs());
            assert_eq!(kernel_guess(&one_sided), KernelGuess::NoPositive);
        }
        for m in [6, 9, 10] {
            assert_eq!(
                kernel_guess(&matrix(m, &entries, None)),
                KernelGuess::Unknown
            );
        }
        let mut w = matrix(8, &entries, Some(&mix));
        w[(2, 3)] = f64::NAN;
        assert_eq!(kernel_guess(&w), KernelGuess::Unknown);
    }
}
