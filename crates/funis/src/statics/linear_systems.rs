//! Verified enclosures of the solutions of square interval linear systems.
//!
//! For an interval matrix `[A]` (n × n) and right-hand side `[b]`,
//! [`enclose_solutions`] returns a box containing the solution of `A·x = b`
//! for **every** `A ∈ [A]` and `b ∈ [b]`, or `None` if it cannot prove that
//! every such `A` is regular. Method (Rump, Neumaier): with the float inverse
//! `C ≈ mid([A])⁻¹` and `x̃ = C·mid([b])`, the interval residuals
//! `[R] = I − C·[A]` and `[r] = C·([b] − [A]·x̃)` give, when `‖[R]‖∞ < 1`,
//! `|x − x̃|∞ ≤ ‖[r]‖∞ / (1 − ‖[R]‖∞)` for every solution `x`; the box is then
//! intersected with the Hansen–Bliek–Rohn enclosure of the preconditioned
//! system (in Neumaier's form, with `⟨M⟩⁻¹` itself enclosed rigorously and
//! every parameter rounded outward) and tightened by sweeps of the
//! preconditioned interval Gauss–Seidel iteration on `C·[A]·x = C·[b]`; each
//! step keeps every solution.

use crate::interval::{float_dot, Interval};
use nalgebra::{DMatrix, SVD};

/// Sweeps the SVD may take before it is abandoned: nalgebra's own default
/// is no bound, and a NaN entry then loops forever.
const SVD_SWEEPS: usize = 1000;

/// The float SVD of `m` (with both singular bases), or `None` where it does
/// not converge within [`SVD_SWEEPS`] or `m` has a non-finite entry.
#[must_use]
pub fn bounded_svd(m: DMatrix<f64>) -> Option<SVD<f64, nalgebra::Dyn, nalgebra::Dyn>> {
    if m.iter().any(|x| !x.is_finite()) {
        return None;
    }
    SVD::try_new(m, true, true, f64::EPSILON, SVD_SWEEPS)
}

/// The singular values below which the pseudo-inverse of a float guide (a
/// midpoint matrix whose inverse only steers a search) treats them as zero.
pub(crate) const GUIDE_EPS: f64 = 1e-12;

/// The pseudo-inverse of `m` (singular values up to `eps` treated as zero),
/// by [`bounded_svd`].
#[must_use]
pub fn pseudo_inverse(m: DMatrix<f64>, eps: f64) -> Option<DMatrix<f64>> {
    bounded_svd(m)?.pseudo_inverse(eps).ok()
}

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
    let columns: Vec<Vec<Interval>> = (0..a.cols)
        .map(|j| (0..a.rows).map(|k| a.get(k, j)).collect())
        .collect();
    let mut row = vec![0.0; a.rows];
    for i in 0..c.nrows() {
        for (k, x) in row.iter_mut().enumerate() {
            *x = c[(i, k)];
        }
        data.extend(columns.iter().map(|col| float_dot(&row, col)));
    }
    IMatrix {
        rows: c.nrows(),
        cols: a.cols,
        data,
    }
}

fn float_times_vec(c: &DMatrix<f64>, v: &[Interval]) -> Vec<Interval> {
    let mut row = vec![0.0; v.len()];
    (0..c.nrows())
        .map(|i| {
            for (k, x) in row.iter_mut().enumerate() {
                *x = c[(i, k)];
            }
            float_dot(&row, v)
        })
        .collect()
}

/// What the Hansen–Bliek–Rohn enclosure of `M·x = r` (Neumaier 1999)
/// takes from `M` alone: the comparison matrix `⟨M⟩`, an M-matrix (checked:
/// it is a Z-matrix and `⟨M⟩·1 > 0` in interval arithmetic), and `Q =
/// ⟨M⟩⁻¹ ≥ 0`, enclosed by solving `⟨M⟩·q_j = e_j` with the residual bound.
struct HbrFactors {
    comparison: IMatrix,
    q: IMatrix,
}

impl HbrFactors {
    fn new(m: &IMatrix) -> Option<HbrFactors> {
        let n = m.rows;
        let comparison = IMatrix::new(
            n,
            n,
            (0..n * n)
                .map(|k| {
                    let v = m.get(k / n, k % n);
                    Interval::point(if k / n == k % n { v.mig() } else { -v.mag() })
                })
                .collect(),
        );
        let row_sums = comparison.mul_vec(&vec![Interval::ONE; n]);
        if row_sums.iter().any(|s| s.lo() <= 0.0) {
            return None;
        }
        let prepared = PreparedMatrix::new(&comparison)?;
        let mut q = vec![Interval::ZERO; n * n];
        for j in 0..n {
            let e: Vec<Interval> = (0..n)
                .map(|i| {
                    if i == j {
                        Interval::ONE
                    } else {
                        Interval::ZERO
                    }
                })
                .collect();
            let column = prepared.enclose(&e, Tightening::None)?;
            for i in 0..n {
                // ⟨M⟩ is an M-matrix: its inverse is entrywise non-negative.
                q[i * n + j] = column[i].max(Interval::ZERO);
            }
        }
        Some(HbrFactors {
            comparison,
            q: IMatrix::new(n, n, q),
        })
    }

    /// The enclosure of the solutions of `M·x = r`: with `u = Q·|r|`, `d_i =
    /// Q_ii`, `α_i = ⟨M⟩_ii − 1/d_i`, `β_i = u_i/d_i − |r_i|`, every solution
    /// has `x_i ∈ (r_i + [−β_i, β_i]) / (M_ii + [−α_i, α_i])`; `α` and `β` are
    /// taken at their upper bounds, which only widens the result.
    fn solve(&self, m: &IMatrix, r: &[Interval]) -> Option<Vec<Interval>> {
        let n = m.rows;
        let magnitudes: Vec<Interval> = r.iter().map(|x| Interval::point(x.mag())).collect();
        let u = self.q.mul_vec(&magnitudes);
        let mut x = Vec::with_capacity(n);
        for i in 0..n {
            let d = self.q.get(i, i);
            if d.lo() <= 0.0 {
                return None;
            }
            let alpha = (self.comparison.get(i, i) - Interval::ONE / d)
                .hi()
                .max(0.0);
            let beta = (u[i] / d - magnitudes[i]).hi().max(0.0);
            let denominator = m.get(i, i) + Interval::new(-alpha, alpha);
            if denominator.contains(0.0) {
                return None;
            }
            x.push((r[i] + Interval::new(-beta, beta)) / denominator);
        }
        Some(x)
    }
}

/// `‖I − M‖∞` for a square interval matrix `M` (an upper bound, as the upper
/// end of the interval returned).
fn identity_residual_norm(m: &IMatrix) -> Interval {
    let n = m.rows;
    (0..n).fold(Interval::ZERO, |norm, i| {
        let row = (0..n).fold(Interval::ZERO, |acc, j| {
            let r = if i == j {
                Interval::ONE - m.get(i, j)
            } else {
                -m.get(i, j)
            };
            acc + Interval::point(r.mag())
        });
        norm.max(row)
    })
}

/// How many preconditioned Gauss–Seidel sweeps tighten the first enclosure.
const GAUSS_SEIDEL_SWEEPS: usize = 3;

/// A box containing the solution of `A·x = b` for every `A ∈ a`, `b ∈ b`, or
/// `None` if the regularity of every `A` could not be proven (see the module
/// documentation).
#[must_use]
pub fn enclose_solutions(a: &IMatrix, b: &[Interval]) -> Option<Vec<Interval>> {
    PreparedMatrix::new(a)?.solutions(b)
}

/// [`enclose_solutions`] intersected with the Hansen–Bliek–Rohn enclosure of
/// the preconditioned system before the Gauss–Seidel sweeps: tighter on wide
/// systems, about seven times the work (it encloses `⟨M⟩⁻¹` column by column).
#[must_use]
pub fn enclose_solutions_hbr(a: &IMatrix, b: &[Interval]) -> Option<Vec<Interval>> {
    PreparedMatrix::new(a)?.solutions_hbr(b)
}

/// What follows the residual bound.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Tightening {
    None,
    GaussSeidel,
    HansenBliekRohn,
}

/// A square interval matrix `[A]` prepared for the right-hand sides of
/// [`enclose_solutions`] and [`enclose_solutions_hbr`] (the same enclosures):
/// `C ≈ mid([A])⁻¹`, `C·[A]` with `‖I − C·[A]‖∞ < 1` proven (every `A`
/// regular) and, once asked for, the Hansen–Bliek–Rohn factors of `C·[A]`;
/// for callers that solve several systems with one matrix.
pub struct PreparedMatrix<'a> {
    a: &'a IMatrix,
    c: DMatrix<f64>,
    ca: IMatrix,
    norm: Interval,
    hbr: std::cell::OnceCell<Option<HbrFactors>>,
}

impl PreparedMatrix<'_> {
    /// `None` if `a` is not square, has an unbounded entry, or the
    /// regularity of every matrix of it could not be proven.
    #[must_use]
    pub fn new(a: &IMatrix) -> Option<PreparedMatrix<'_>> {
        if a.cols != a.rows || a.data.iter().any(|x| !x.is_bounded()) {
            return None;
        }
        let c = a.mid().try_inverse()?;
        if c.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let ca = float_times(&c, a);
        let norm = identity_residual_norm(&ca);
        if norm.hi() >= 1.0 {
            return None;
        }
        Some(PreparedMatrix {
            a,
            c,
            ca,
            norm,
            hbr: std::cell::OnceCell::new(),
        })
    }

    /// [`enclose_solutions`] for the right-hand side `b`.
    #[must_use]
    pub fn solutions(&self, b: &[Interval]) -> Option<Vec<Interval>> {
        self.enclose(b, Tightening::GaussSeidel)
    }

    /// [`enclose_solutions_hbr`] for the right-hand side `b`.
    #[must_use]
    pub fn solutions_hbr(&self, b: &[Interval]) -> Option<Vec<Interval>> {
        self.enclose(b, Tightening::HansenBliekRohn)
    }

    fn enclose(&self, b: &[Interval], tightening: Tightening) -> Option<Vec<Interval>> {
        let PreparedMatrix { a, c, ca, norm, .. } = self;
        let n = a.rows;
        if b.len() != n || b.iter().any(|x| !x.is_bounded()) {
            return None;
        }
        let b_mid: Vec<f64> = b.iter().map(|x| x.mid()).collect();
        let x_tilde: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|k| c[(i, k)] * b_mid[k]).sum())
            .collect();
        let xt: Vec<Interval> = x_tilde.iter().map(|&v| Interval::point(v)).collect();
        let ax = a.mul_vec(&xt);
        let residual: Vec<Interval> = b.iter().zip(&ax).map(|(bi, axi)| *bi - *axi).collect();
        let r = float_times_vec(c, &residual);
        let r_norm = r
            .iter()
            .fold(Interval::ZERO, |acc, x| acc.max(Interval::point(x.mag())));
        let radius = (r_norm / (Interval::ONE - *norm)).hi();
        let mut x: Vec<Interval> = x_tilde
            .iter()
            .map(|&v| {
                Interval::new(
                    (Interval::point(v) - Interval::point(radius)).lo(),
                    (Interval::point(v) + Interval::point(radius)).hi(),
                )
            })
            .collect();
        if tightening == Tightening::None {
            return Some(x);
        }
        let cb = float_times_vec(c, b);
        if tightening == Tightening::HansenBliekRohn {
            let factors = self.hbr.get_or_init(|| HbrFactors::new(ca));
            if let Some(h) = factors.as_ref().and_then(|f| f.solve(ca, &cb)) {
                for (xi, hi) in x.iter_mut().zip(h) {
                    *xi = xi.intersect(hi);
                    if xi.is_empty() {
                        return None;
                    }
                }
            }
        }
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
}

/// Interval Gaussian elimination on the preconditioned system
/// `C·[A]·x = C·[b]` (`C ≈ mid([A])⁻¹`), pivots chosen by largest mignitude:
/// running the elimination in interval arithmetic encloses, for every
/// `A ∈ [A]`, `b ∈ [b]`, the result of the same elimination on `(A, b)`, so
/// the box returned contains every solution. `None` if a pivot contains 0.
#[must_use]
pub fn gauss_elimination(a: &IMatrix, b: &[Interval]) -> Option<Vec<Interval>> {
    let n = a.rows;
    if a.cols != n || b.len() != n {
        return None;
    }
    let c = a.mid().try_inverse()?;
    let m = float_times(&c, a);
    let mut rows: Vec<Vec<Interval>> = (0..n)
        .map(|i| (0..n).map(|j| m.get(i, j)).collect())
        .collect();
    let mut rhs = float_times_vec(&c, b);
    for k in 0..n {
        let pivot = (k..n).max_by(|&p, &q| rows[p][k].mig().total_cmp(&rows[q][k].mig()))?;
        if rows[pivot][k].contains(0.0) {
            return None;
        }
        rows.swap(k, pivot);
        rhs.swap(k, pivot);
        let pivot_row = rows[k].clone();
        for i in k + 1..n {
            let factor = rows[i][k] / pivot_row[k];
            for (x, p) in rows[i][k + 1..].iter_mut().zip(&pivot_row[k + 1..]) {
                *x -= factor * *p;
            }
            let update = factor * rhs[k];
            rhs[i] -= update;
            rows[i][k] = Interval::ZERO;
        }
    }
    let mut x = vec![Interval::ZERO; n];
    for i in (0..n).rev() {
        let sum = (i + 1..n).fold(Interval::ZERO, |acc, j| acc + rows[i][j] * x[j]);
        x[i] = (rhs[i] - sum) / rows[i][i];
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
    let Some(c) = pseudo_inverse(a.mid(), GUIDE_EPS) else {
        return false;
    };
    if c.iter().any(|v| !v.is_finite()) {
        return false;
    }
    let ca = float_times(&c, a);
    let norm = identity_residual_norm(&ca);
    norm.hi() < 1.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// An n × n interval system of radius `radius` around diagonally dominant
    /// centres (`entries` in [−1, 1] plus 6 on the diagonal), which keeps it
    /// regular.
    fn random_system(
        n: usize,
        entries: &[f64],
        rhs: &[f64],
        radius: f64,
    ) -> (IMatrix, Vec<Interval>) {
        let centre = |i: usize, j: usize| entries[i * n + j] + if i == j { 6.0 } else { 0.0 };
        let a = IMatrix::new(
            n,
            n,
            (0..n * n)
                .map(|k| {
                    Interval::new(centre(k / n, k % n) - radius, centre(k / n, k % n) + radius)
                })
                .collect(),
        );
        let b = rhs
            .iter()
            .map(|&v| Interval::new(v - radius, v + radius))
            .collect();
        (a, b)
    }

    /// The float solution of the point system picked in `(a, b)` by the
    /// fractions `t` (n² for the matrix, then n for the right-hand side).
    fn sampled_solution(a: &IMatrix, b: &[Interval], t: &[f64]) -> nalgebra::DVector<f64> {
        let n = a.rows();
        let pick =
            |iv: Interval, s: f64| (iv.lo() + s * (iv.hi() - iv.lo())).clamp(iv.lo(), iv.hi());
        let am = DMatrix::from_fn(n, n, |i, j| pick(a.get(i, j), t[i * n + j]));
        let bm = nalgebra::DVector::from_fn(n, |i, _| pick(b[i], t[n * n + i]));
        am.lu().solve(&bm).unwrap()
    }

    proptest! {
        /// The enclosure contains the float solution of sampled point systems
        /// (their residual-corrected solutions, to within rounding).
        #[test]
        fn enclosure_contains_sampled_solutions(
            entries in prop::collection::vec(-1.0f64..1.0, 36), rhs in prop::collection::vec(-5.0f64..5.0, 6),
            radius in 0.0f64..0.02, t in prop::collection::vec(0.0f64..=1.0, 42),
        ) {
            let n = 6;
            let (a, b) = random_system(n, &entries, &rhs, radius);
            let x = enclose_solutions(&a, &b).expect("regular");
            let xh = enclose_solutions_hbr(&a, &b).expect("regular");
            let xg = gauss_elimination(&a, &b).expect("regular");
            let sol = sampled_solution(&a, &b, &t);
            for i in 0..n {
                let slack = 1e-12 * (1.0 + sol[i].abs());
                prop_assert!(x[i].lo() - slack <= sol[i] && sol[i] <= x[i].hi() + slack, "x[{i}] = {} vs {}", x[i], sol[i]);
                prop_assert!(xh[i].lo() - slack <= sol[i] && sol[i] <= xh[i].hi() + slack, "hbr x[{i}] = {} vs {}", xh[i], sol[i]);
                prop_assert!(xg[i].lo() - slack <= sol[i] && sol[i] <= xg[i].hi() + slack, "gauss x[{i}] = {} vs {}", xg[i], sol[i]);
            }
        }
    }

    proptest! {
        /// The Hansen–Bliek–Rohn enclosure alone contains the solutions of
        /// sampled point systems of wide interval H-matrices.
        #[test]
        fn hansen_bliek_rohn_contains_sampled_solutions(
            entries in prop::collection::vec(-1.0f64..1.0, 16), rhs in prop::collection::vec(-5.0f64..5.0, 4),
            radius in 0.0f64..0.4, t in prop::collection::vec(0.0f64..=1.0, 20),
        ) {
            let n = 4;
            let (a, b) = random_system(n, &entries, &rhs, radius);
            let x = HbrFactors::new(&a).and_then(|f| f.solve(&a, &b)).expect("an H-matrix");
            let sol = sampled_solution(&a, &b, &t);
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
