//! Verified enclosures of the solutions of square interval linear systems.
//!
//! For an interval matrix `[A]` (n × n) and right-hand side `[b]`,
//! [`enclose_solutions`] returns a box containing the solution of `A·x = b`
//! for **every** `A ∈ [A]` and `b ∈ [b]`, or `None` if it cannot prove that
//! every such `A` is regular. Method (Rump, Neumaier): with the float inverse
//! `C ≈ mid([A])⁻¹` and `x̃ = C·mid([b])`, the interval residuals
//! `[R] = I − C·[A]` and `[r] = C·([b] − [A]·x̃)` give, when `‖[R]‖∞ < 1`,
//! `|x − x̃|∞ ≤ ‖[r]‖∞ / (1 − ‖[R]‖∞)` for every solution `x`; the box is then
//! tightened by sweeps of the preconditioned interval Gauss–Seidel iteration
//! on `C·[A]·x = C·[b]`, each of which keeps every solution.

use crate::interval::Interval;
use nalgebra::DMatrix;

/// An interval matrix, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct IMatrix {
    rows: usize,
    cols: usize,
    data: Vec<Interval>,
}

impl IMatrix {
    /// A `rows × cols` matrix from its entries, row-major.
    ///
    /// # Panics
    ///
    /// If `data` does not have `rows × cols` entries.
    #[must_use]
    pub fn new(rows: usize, cols: usize, data: Vec<Interval>) -> IMatrix {
        assert_eq!(
            data.len(),
            rows * cols,
            "an IMatrix needs rows × cols entries"
        );
        IMatrix { rows, cols, data }
    }

    /// A matrix from its columns (each of length `rows`).
    #[must_use]
    pub fn from_columns(rows: usize, columns: &[&[Interval]]) -> IMatrix {
        let cols = columns.len();
        let mut data = vec![Interval::ZERO; rows * cols];
        for (j, c) in columns.iter().enumerate() {
            for i in 0..rows {
                data[i * cols + j] = c[i];
            }
        }
        IMatrix { rows, cols, data }
    }

    /// Number of rows.
    #[must_use]
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    #[must_use]
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Entry `(i, j)`.
    #[must_use]
    pub fn get(&self, i: usize, j: usize) -> Interval {
        self.data[i * self.cols + j]
    }

    /// The float matrix of the midpoints.
    #[must_use]
    pub fn mid(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.rows, self.cols, |i, j| self.get(i, j).mid())
    }

    /// `self · x` for an interval vector.
    #[must_use]
    pub fn mul_vec(&self, x: &[Interval]) -> Vec<Interval> {
        (0..self.rows)
            .map(|i| (0..self.cols).fold(Interval::ZERO, |acc, j| acc + self.get(i, j) * x[j]))
            .collect()
    }
}

/// `C · [A]` for a float matrix `C`.
fn float_times(c: &DMatrix<f64>, a: &IMatrix) -> IMatrix {
    let mut data = Vec::with_capacity(c.nrows() * a.cols);
    for i in 0..c.nrows() {
        for j in 0..a.cols {
            data.push((0..a.rows).fold(Interval::ZERO, |acc, k| {
                acc + Interval::point(c[(i, k)]) * a.get(k, j)
            }));
        }
    }
    IMatrix {
        rows: c.nrows(),
        cols: a.cols,
        data,
    }
}

fn float_times_vec(c: &DMatrix<f64>, v: &[Interval]) -> Vec<Interval> {
    (0..c.nrows())
        .map(|i| {
            (0..v.len()).fold(Interval::ZERO, |acc, k| {
                acc + Interval::point(c[(i, k)]) * v[k]
            })
        })
        .collect()
}

/// How many preconditioned Gauss–Seidel sweeps tighten the first enclosure.
const GAUSS_SEIDEL_SWEEPS: usize = 3;

/// A box containing the solution of `A·x = b` for every `A ∈ a`, `b ∈ b`, or
/// `None` if the regularity of every `A` could not be proven (see the module
/// documentation).
#[must_use]
pub fn enclose_solutions(a: &IMatrix, b: &[Interval]) -> Option<Vec<Interval>> {
    let n = a.rows;
    if a.cols != n || b.len() != n || a.data.iter().chain(b).any(|x| !x.is_bounded()) {
        return None;
    }
    let c = a.mid().try_inverse()?;
    if c.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let b_mid: Vec<f64> = b.iter().map(|x| x.mid()).collect();
    let x_tilde: Vec<f64> = (0..n)
        .map(|i| (0..n).map(|k| c[(i, k)] * b_mid[k]).sum())
        .collect();
    let xt: Vec<Interval> = x_tilde.iter().map(|&v| Interval::point(v)).collect();
    let ca = float_times(&c, a);
    // ‖I − C·A‖∞, rounded up.
    let mut norm = Interval::ZERO;
    for i in 0..n {
        let row = (0..n).fold(Interval::ZERO, |acc, j| {
            let r = if i == j {
                Interval::ONE - ca.get(i, j)
            } else {
                -ca.get(i, j)
            };
            acc + Interval::point(r.mag())
        });
        norm = norm.max(row);
    }
    if norm.hi() >= 1.0 {
        return None;
    }
    let ax = a.mul_vec(&xt);
    let residual: Vec<Interval> = b.iter().zip(&ax).map(|(bi, axi)| *bi - *axi).collect();
    let r = float_times_vec(&c, &residual);
    let r_norm = r
        .iter()
        .fold(Interval::ZERO, |acc, x| acc.max(Interval::point(x.mag())));
    let radius = (r_norm / (Interval::ONE - norm)).hi();
    let mut x: Vec<Interval> = x_tilde
        .iter()
        .map(|&v| {
            Interval::new(
                (Interval::point(v) - Interval::point(radius)).lo(),
                (Interval::point(v) + Interval::point(radius)).hi(),
            )
        })
        .collect();
    let cb = float_times_vec(&c, b);
    for _ in 0..GAUSS_SEIDEL_SWEEPS {
        for i in 0..n {
            let diag = ca.get(i, i);
            if diag.contains(0.0) {
                continue;
            }
            let others = (0..n)
                .filter(|&j| j != i)
                .fold(Interval::ZERO, |acc, j| acc + ca.get(i, j) * x[j]);
            x[i] = x[i].intersect((cb[i] - others) / diag);
            if x[i].is_empty() {
                // Impossible for a sound enclosure of a non-empty solution set.
                return None;
            }
        }
    }
    Some(x)
}

/// Whether every matrix of `a` (m × n, m ≥ n) has full column rank n,
/// proven by a sufficient condition in the spirit of Rohn's (thesis eq. 5.11):
/// with the float pseudo-inverse `C ≈ mid(a)⁺`, `‖I − C·[A]‖∞ < 1` in
/// outward-rounded arithmetic makes `C·A` regular, hence `A` of rank n, for
/// every `A ∈ a` (the float `C` needs no error bound). `false` means "not
/// proven".
#[must_use]
pub fn has_full_column_rank(a: &IMatrix) -> bool {
    let n = a.cols;
    if a.rows < n || a.data.iter().any(|x| !x.is_bounded()) {
        return false;
    }
    let Ok(c) = a.mid().pseudo_inverse(1e-12) else {
        return false;
    };
    if c.iter().any(|v| !v.is_finite()) {
        return false;
    }
    let ca = float_times(&c, a);
    let mut norm = Interval::ZERO;
    for i in 0..n {
        let row = (0..n).fold(Interval::ZERO, |acc, j| {
            let r = if i == j {
                Interval::ONE - ca.get(i, j)
            } else {
                -ca.get(i, j)
            };
            acc + Interval::point(r.mag())
        });
        norm = norm.max(row);
    }
    norm.hi() < 1.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The enclosure contains the float solution of sampled point systems
        /// (their residual-corrected solutions, to within rounding).
        #[test]
        fn enclosure_contains_sampled_solutions(
            entries in prop::collection::vec(-1.0f64..1.0, 36), rhs in prop::collection::vec(-5.0f64..5.0, 6),
            radius in 0.0f64..0.02, t in prop::collection::vec(0.0f64..=1.0, 42),
        ) {
            let n = 6;
            // Diagonally dominant centres keep the systems regular.
            let centre = |i: usize, j: usize| entries[i * n + j] + if i == j { 6.0 } else { 0.0 };
            let a = IMatrix::new(n, n, (0..n * n).map(|k| Interval::new(centre(k / n, k % n) - radius, centre(k / n, k % n) + radius)).collect());
            let b: Vec<Interval> = rhs.iter().map(|&v| Interval::new(v - radius, v + radius)).collect();
            let x = enclose_solutions(&a, &b).expect("regular");
            let pick = |iv: Interval, s: f64| (iv.lo() + s * (iv.hi() - iv.lo())).clamp(iv.lo(), iv.hi());
            let am = DMatrix::from_fn(n, n, |i, j| pick(a.get(i, j), t[i * n + j]));
            let bm = nalgebra::DVector::from_fn(n, |i, _| pick(b[i], t[36 + i]));
            let sol = am.clone().lu().solve(&bm).unwrap();
            for i in 0..n {
                let slack = 1e-12 * (1.0 + sol[i].abs());
                prop_assert!(x[i].lo() - slack <= sol[i] && sol[i] <= x[i].hi() + slack, "x[{i}] = {} vs {}", x[i], sol[i]);
            }
        }
    }

    #[test]
    fn full_column_rank() {
        let tall = IMatrix::new(
            3,
            2,
            vec![
                Interval::new(0.9, 1.1),
                Interval::ZERO,
                Interval::ZERO,
                Interval::new(0.9, 1.1),
                Interval::new(-0.1, 0.1),
                Interval::new(-0.1, 0.1),
            ],
        );
        assert!(has_full_column_rank(&tall));
        // Contains the rank-1 matrix [[1, 1], [1, 1], [0, 0]].
        let deficient = IMatrix::new(
            3,
            2,
            vec![
                Interval::ONE,
                Interval::new(0.9, 1.1),
                Interval::ONE,
                Interval::new(0.9, 1.1),
                Interval::ZERO,
                Interval::ZERO,
            ],
        );
        assert!(!has_full_column_rank(&deficient));
    }

    #[test]
    fn singular_systems_are_refused() {
        let a = IMatrix::new(
            2,
            2,
            vec![Interval::ONE, Interval::ONE, Interval::ONE, Interval::ONE],
        );
        assert!(enclose_solutions(&a, &[Interval::ONE, Interval::ONE]).is_none());
        let wide = IMatrix::new(
            2,
            2,
            vec![
                Interval::new(-1.0, 1.0),
                Interval::ZERO,
                Interval::ZERO,
                Interval::ONE,
            ],
        );
        assert!(enclose_solutions(&wide, &[Interval::ONE, Interval::ONE]).is_none());
    }

    #[test]
    fn point_system_is_enclosed_tightly() {
        let a = IMatrix::new(
            2,
            2,
            vec![
                Interval::point(2.0),
                Interval::point(1.0),
                Interval::point(1.0),
                Interval::point(3.0),
            ],
        );
        let x = enclose_solutions(&a, &[Interval::point(3.0), Interval::point(5.0)]).unwrap();
        // x = (0.8, 1.4)
        assert!(x[0].contains(0.8) && x[1].contains(1.4));
        assert!(x[0].width() < 1e-14 && x[1].width() < 1e-14, "{x:?}");
    }
}
