//! A dense bounded-variable simplex for the small LPs that guide the statics
//! tests (tens of variables, up to a few hundred rows, every row dense).
//!
//! minilp, a sparse revised simplex, refactorises a basis as large as the
//! number of rows: on the sloped guess's LP (9 variables, 144 rows) that cost
//! about a quarter of a millisecond, the bulk of IPAnema 2's WCW paving, and
//! microlp 0.5 (its maintained fork) took the same time there. This one keeps
//! the condensed (Tucker) tableau — every basic variable, the rows' activities
//! included, as a combination of the nonbasic ones: rows × (variables + 1)
//! numbers — so a pivot costs rows × variables operations and nothing is
//! refactorised. Phase 1 starts every variable at a bound and one artificial
//! column at 1 that makes every row feasible, then drives it to 0; Dantzig's
//! rule, Bland's after repeated degenerate steps, an iteration bound.
//!
//! It only guides, like the LP it replaces: its answers are verified in
//! interval arithmetic before anything is decided. Where it fails (the
//! iteration bound, a final point off its rows), `guarded_lp` asks minilp.

use minilp::{ComparisonOp, OptimizationDirection};

/// A variable of a [`Problem`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Variable(usize);

/// `max` (or `min`) `c·x` over `lo ≤ x ≤ hi` and rows `L ≤ a·x ≤ U`.
#[derive(Clone, Debug)]
pub(crate) struct Problem {
    pub(crate) direction: OptimizationDirection,
    pub(crate) objective: Vec<f64>,
    pub(crate) bounds: Vec<(f64, f64)>,
    /// The rows (an equality has `L = U`).
    pub(crate) rows: Vec<Row>,
}

/// A sparse row `(terms (variable, coefficient), L, U)`.
pub(crate) type Row = (Vec<(usize, f64)>, f64, f64);

/// The values of a solved problem's variables.
#[derive(Clone, Debug)]
pub(crate) struct Solution(Vec<f64>);

impl Solution {
    pub(crate) fn new(values: Vec<f64>) -> Solution {
        Solution(values)
    }
}

impl std::ops::Index<Variable> for Solution {
    type Output = f64;
    fn index(&self, v: Variable) -> &f64 {
        &self.0[v.0]
    }
}

/// Why a problem has no solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Failure {
    Infeasible,
    Unbounded,
    /// The iteration bound, or a final point off its rows: ask another solver.
    Numerical,
}

impl Problem {
    pub(crate) fn new(direction: OptimizationDirection) -> Problem {
        Problem {
            direction,
            objective: Vec::new(),
            bounds: Vec::new(),
            rows: Vec::new(),
        }
    }

    pub(crate) fn add_var(&mut self, objective: f64, bounds: (f64, f64)) -> Variable {
        self.objective.push(objective);
        self.bounds.push(bounds);
        Variable(self.objective.len() - 1)
    }

    pub(crate) fn add_constraint(
        &mut self,
        terms: impl AsRef<[(Variable, f64)]>,
        op: ComparisonOp,
        rhs: f64,
    ) {
        let (lo, hi) = match op {
            ComparisonOp::Eq => (rhs, rhs),
            ComparisonOp::Le => (f64::NEG_INFINITY, rhs),
            ComparisonOp::Ge => (rhs, f64::INFINITY),
        };
        let terms = terms.as_ref().iter().map(|(v, a)| (v.0, *a)).collect();
        self.rows.push((terms, lo, hi));
    }

    /// The optimum (a vertex), or why there is none.
    pub(crate) fn solve(&self) -> Result<Solution, Failure> {
        Tableau::new(self).solve(self)
    }
}

/// Relative tolerances: of a pivot against its column's largest entry, of a
/// reduced cost, and of feasibility.
const PIVOT: f64 = 1e-9;
const OPTIMAL: f64 = 1e-10;
const FEASIBLE: f64 = 1e-9;
/// Degenerate steps in a row after which Bland's rule takes over.
const DEGENERATE: u32 = 30;

/// The condensed tableau: variables `0..n` the problem's, `n..n + m` the rows'
/// activities, `n + m` the artificial one; `t` holds, for every basic
/// variable (row) and the objective (last row), its coefficients on the
/// nonbasic ones.
struct Tableau {
    m: usize,
    cols: usize,
    t: Vec<f64>,
    basic: Vec<usize>,
    nonbasic: Vec<usize>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// Values of the nonbasic variables (entries of basic ones unused).
    value: Vec<f64>,
}

impl Tableau {
    fn new(p: &Problem) -> Tableau {
        let (n, m) = (p.objective.len(), p.rows.len());
        let cols = n + 1;
        let artificial = n + m;
        let mut lo: Vec<f64> = p.bounds.iter().map(|b| b.0).collect();
        let mut hi: Vec<f64> = p.bounds.iter().map(|b| b.1).collect();
        lo.extend(p.rows.iter().map(|r| r.1));
        hi.extend(p.rows.iter().map(|r| r.2));
        lo.push(0.0);
        hi.push(1.0);
        let mut value: Vec<f64> = (0..n + m + 1)
            .map(|k| match (lo[k].is_finite(), hi[k].is_finite()) {
                (true, _) => lo[k],
                (false, true) => hi[k],
                (false, false) => 0.0,
            })
            .collect();
        value[artificial] = 1.0;
        let mut t = vec![0.0; (m + 1) * cols];
        for (i, (terms, l, u)) in p.rows.iter().enumerate() {
            let row = &mut t[i * cols..(i + 1) * cols];
            for &(j, a) in terms {
                row[j] += a;
            }
            let activity: f64 = (0..n).map(|j| row[j] * value[j]).sum();
            row[n] = if activity < *l {
                l - activity
            } else if activity > *u {
                u - activity
            } else {
                0.0
            };
        }
        // Phase 1's objective: maximise −τ.
        t[m * cols + n] = -1.0;
        Tableau {
            m,
            cols,
            t,
            basic: (n..n + m).collect(),
            nonbasic: (0..n).chain([artificial]).collect(),
            lo,
            hi,
            value,
        }
    }

    fn basic_values(&self) -> Vec<f64> {
        (0..self.m)
            .map(|r| {
                let row = &self.t[r * self.cols..(r + 1) * self.cols];
                row.iter()
                    .zip(&self.nonbasic)
                    .map(|(a, &k)| a * self.value[k])
                    .sum()
            })
            .collect()
    }

    /// The value of every variable.
    fn values(&self) -> Vec<f64> {
        let mut v = self.value.clone();
        for (r, x) in self.basic_values().into_iter().enumerate() {
            v[self.basic[r]] = x;
        }
        v
    }

    fn solve(mut self, p: &Problem) -> Result<Solution, Failure> {
        let n = p.objective.len();
        let artificial = n + self.m;
        self.iterate()?;
        let tau = self.values()[artificial];
        if tau > FEASIBLE {
            return Err(Failure::Infeasible);
        }
        self.lo[artificial] = 0.0;
        self.hi[artificial] = 0.0;
        self.value[artificial] = 0.0;
        // Phase 2's objective on the nonbasic variables.
        let sign = match p.direction {
            OptimizationDirection::Maximize => 1.0,
            OptimizationDirection::Minimize => -1.0,
        };
        let cost = |k: usize| if k < n { sign * p.objective[k] } else { 0.0 };
        let cols = self.cols;
        let mut d: Vec<f64> = self.nonbasic.iter().map(|&k| cost(k)).collect();
        for (r, &b) in self.basic.iter().enumerate() {
            let c = cost(b);
            if c != 0.0 {
                for (dk, a) in d.iter_mut().zip(&self.t[r * cols..(r + 1) * cols]) {
                    *dk += c * a;
                }
            }
        }
        self.t[self.m * cols..].copy_from_slice(&d);
        self.iterate()?;
        let x = self.values();
        let scale = |v: f64| FEASIBLE.sqrt() * (1.0 + v.abs());
        let off_row = p.rows.iter().any(|(terms, l, u)| {
            let a: f64 = terms.iter().map(|&(j, c)| c * x[j]).sum();
            a < l - scale(*l) || a > u + scale(*u)
        });
        let off_bounds = p
            .bounds
            .iter()
            .zip(&x)
            .any(|(&(l, u), &v)| v < l - scale(l) || v > u + scale(u));
        if off_row || off_bounds || x.iter().any(|v| !v.is_finite()) {
            return Err(Failure::Numerical);
        }
        Ok(Solution(x[..n].to_vec()))
    }

    /// The simplex on the objective row from a feasible point.
    fn iterate(&mut self) -> Result<(), Failure> {
        let (m, cols) = (self.m, self.cols);
        let mut degenerate = 0;
        // The basic values, updated along each step (exactly the tableau's
        // values in exact arithmetic; the ratio test clamps what rounding
        // puts beyond a bound).
        let mut xb = self.basic_values();
        for _ in 0..50 * (m + cols) {
            let bland = degenerate > DEGENERATE;
            let d = &self.t[m * cols..];
            let d_max = d.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let tol = OPTIMAL * (1.0 + d_max);
            let mut entering: Option<usize> = None;
            for (c, &k) in self.nonbasic.iter().enumerate() {
                let can = (d[c] > tol && self.value[k] < self.hi[k])
                    || (d[c] < -tol && self.value[k] > self.lo[k]);
                let better = entering.is_none_or(|e| {
                    if bland {
                        k < self.nonbasic[e]
                    } else {
                        d[c].abs() > d[e].abs()
                    }
                });
                if can && better {
                    entering = Some(c);
                }
            }
            let Some(c) = entering else { return Ok(()) };
            let k = self.nonbasic[c];
            let sigma = d[c].signum();
            let column_max = (0..m).fold(0.0f64, |a, r| a.max(self.t[r * cols + c].abs()));
            let mut theta = self.hi[k] - self.lo[k];
            let mut leaving: Option<(usize, f64)> = None;
            for (r, &x) in xb.iter().enumerate() {
                let alpha = self.t[r * cols + c] * sigma;
                if alpha.abs() <= PIVOT * column_max {
                    continue;
                }
                let b = self.basic[r];
                let bound = if alpha > 0.0 { self.hi[b] } else { self.lo[b] };
                if !bound.is_finite() {
                    continue;
                }
                let room = ((bound - x) / alpha).max(0.0);
                let tie = if theta.is_finite() {
                    FEASIBLE * (1.0 + theta.abs())
                } else {
                    0.0
                };
                let replaces = match leaving {
                    _ if room < theta - tie => true,
                    Some((l, a)) if room <= theta + tie => {
                        if bland {
                            b < self.basic[l]
                        } else {
                            alpha.abs() > a
                        }
                    }
                    _ => false,
                };
                if replaces {
                    theta = room.min(theta);
                    leaving = Some((r, alpha.abs()));
                }
            }
            if !theta.is_finite() {
                return Err(Failure::Unbounded);
            }
            degenerate = if theta <= FEASIBLE { degenerate + 1 } else { 0 };
            let step = sigma * theta;
            for (r, x) in xb.iter_mut().enumerate() {
                *x += self.t[r * cols + c] * step;
            }
            match leaving {
                None => {
                    self.value[k] = if sigma > 0.0 { self.hi[k] } else { self.lo[k] };
                }
                Some((r, _)) => {
                    let q = self.basic[r];
                    let hits_upper = self.t[r * cols + c] * sigma > 0.0;
                    self.value[q] = if hits_upper { self.hi[q] } else { self.lo[q] };
                    xb[r] = self.value[k] + step;
                    self.pivot(r, c);
                    self.basic[r] = k;
                    self.nonbasic[c] = q;
                }
            }
        }
        Err(Failure::Numerical)
    }

    /// Exchanges basic row `p` and nonbasic column `c` (their pivot nonzero).
    fn pivot(&mut self, p: usize, c: usize) {
        let cols = self.cols;
        let a = self.t[p * cols + c];
        let pivot_row: Vec<f64> = self.t[p * cols..(p + 1) * cols].to_vec();
        for r in (0..=self.m).filter(|&r| r != p) {
            let row = &mut self.t[r * cols..(r + 1) * cols];
            let f = row[c] / a;
            if f != 0.0 {
                for (x, y) in row.iter_mut().zip(&pivot_row) {
                    *x -= f * y;
                }
                row[c] = f;
            }
        }
        let row = &mut self.t[p * cols..(p + 1) * cols];
        for x in row.iter_mut() {
            *x = -*x / a;
        }
        row[c] = 1.0 / a;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn value_of(p: &Problem, x: &[f64]) -> f64 {
        p.objective.iter().zip(x).map(|(c, v)| c * v).sum()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3000))]
        /// Same feasibility and optimum as minilp on random problems with
        /// every kind of bound and row.
        #[test]
        fn agrees_with_minilp(
            n in 1usize..8,
            m in 0usize..12,
            maximise in any::<bool>(),
            entries in prop::collection::vec(-2.0f64..2.0, 8 * 12),
            objective in prop::collection::vec(-1.0f64..1.0, 8),
            kinds in prop::collection::vec(0u8..6, 8 + 12),
            levels in prop::collection::vec(-1.0f64..1.0, 2 * (8 + 12)),
        ) {
            let direction = if maximise {
                OptimizationDirection::Maximize
            } else {
                OptimizationDirection::Minimize
            };
            let mut p = Problem::new(direction);
            // Bounds: both finite, one side, or free; every variable bounded
            // by the box [-5, 5] through rows so that the optimum is finite.
            let vars: Vec<_> = (0..n)
                .map(|j| {
                    let (a, b) = (levels[2 * j], levels[2 * j] + 1.0 + levels[2 * j + 1]);
                    let bounds = match kinds[j] {
                        0 | 1 => (a, b),
                        2 => (a, f64::INFINITY),
                        3 => (f64::NEG_INFINITY, b),
                        4 => (a, a),
                        _ => (f64::NEG_INFINITY, f64::INFINITY),
                    };
                    p.add_var(objective[j], bounds)
                })
                .collect();
            for &v in &vars {
                p.add_constraint([(v, 1.0)], ComparisonOp::Le, 5.0);
                p.add_constraint([(v, 1.0)], ComparisonOp::Ge, -5.0);
            }
            for i in 0..m {
                let row: Vec<_> = vars.iter().enumerate().map(|(j, &v)| (v, entries[12 * j + i])).collect();
                let level = 3.0 * levels[2 * (8 + i)];
                let op = match kinds[8 + i] {
                    0 => ComparisonOp::Eq,
                    1 | 2 => ComparisonOp::Ge,
                    _ => ComparisonOp::Le,
                };
                p.add_constraint(row, op, level);
            }
            let ours = p.solve();
            let theirs = super::super::guarded_lp::solve_with_minilp(&p);
            match (&ours, &theirs) {
                (Ok(x), Ok(y)) => {
                    let (ours, theirs) = (value_of(&p, &x.0), value_of(&p, &y.0));
                    prop_assert!((ours - theirs).abs() <= 1e-7 * (1.0 + theirs.abs()), "{} against {}", ours, theirs);
                }
                (Err(Failure::Infeasible), Err(e)) if e.contains("infeasible") => {}
                _ => prop_assert!(false, "{:?} against {:?}", ours.map(|_| ()), theirs.map(|_| ())),
            }
        }
    }

    #[test]
    fn solves_a_degenerate_problem_and_says_infeasible_and_unbounded() {
        // max x + y, x + y ≤ 1 three times over, x, y ≥ 0.
        let mut p = Problem::new(OptimizationDirection::Maximize);
        let x = p.add_var(1.0, (0.0, f64::INFINITY));
        let y = p.add_var(1.0, (0.0, f64::INFINITY));
        for _ in 0..3 {
            p.add_constraint([(x, 1.0), (y, 1.0)], ComparisonOp::Le, 1.0);
        }
        let s = p.solve().unwrap();
        assert!((s[x] + s[y] - 1.0).abs() < 1e-12);
        p.add_constraint([(x, 1.0)], ComparisonOp::Ge, 2.0);
        assert_eq!(p.solve().unwrap_err(), Failure::Infeasible);
        let mut q = Problem::new(OptimizationDirection::Maximize);
        let z = q.add_var(1.0, (0.0, f64::INFINITY));
        q.add_constraint([(z, -1.0)], ComparisonOp::Le, 0.0);
        assert_eq!(q.solve().unwrap_err(), Failure::Unbounded);
    }
}
