//! The wrench-feasible workspace WFW(T, W) (thesis 5.2.4, eq. 5.6): the poses
//! at which every wrench of a box `W` applied to the platform, plus its
//! weight, is balanced by tensions within `[τ_min, τ_max]`, where a taut
//! heavy cable also needs `τ ≥ μ0·g·ρ` (SPEC 4.3).
//!
//! In the star form (`T_i = τ_i / ‖A_iB_i‖`, [`star_wrench_matrix`]) the
//! cable-weight bound is simply `T_i ≥ μ0·g`, and the tension limits become
//! `τ_min/ρ ≤ T_i ≤ τ_max/ρ`; over a box the length ρ is enclosed, and the
//! limits used are the narrowest ones (for proofs of *inside*) or the widest
//! ones (for proofs of *outside*) over the box. For a fixed pose the balanced
//! wrenches form a convex set, so it suffices to check the vertices of `W`.
//! For each vertex:
//!
//! * **feasible everywhere** — a float LP at the centre finds `T̂` with the
//!   largest margin inside the limits; six pivoted columns are solved for
//!   with the others fixed at `T̂_N` ([`enclose_solutions`]); the enclosure
//!   within the narrowest limits proves a solution for every pose and
//!   parameter value of the box;
//! * **infeasible everywhere** — a float LP finds `y` maximising
//!   `y·b − Σ_i max(T_min,i·(y·c_i), T_max,i·(y·c_i))`; a positive value of this
//!   quantity, evaluated over the box in interval arithmetic with the widest
//!   limits, proves that no tensions within the limits balance that vertex
//!   (bounded-variable Farkas lemma), so the box is outside.
//!
//! The box is inside if every vertex is feasible everywhere, outside if one
//! vertex is infeasible everywhere. The entries of `[W*]` are enclosed as if
//! independent: both tests are sufficient only.

use super::equilibrium::{verify_interior_within, BoxStatics};
use super::wrench_matrix::certificate_dot;
use crate::interval::Interval;
use crate::robot::Robot;
use crate::solver::{Constraint, Verdict};
use minilp::{ComparisonOp, OptimizationDirection, Problem};
use nalgebra::DMatrix;

/// `(lo, hi)` limits of each `T_i`.
type Limits = Vec<(f64, f64)>;

/// WFW over pose boxes (see the module documentation).
pub struct WrenchFeasible {
    robot: Robot,
    wrench: [Interval; 6],
    cable_weight: Vec<Interval>,
}

impl WrenchFeasible {
    /// WFW of `robot` for the applied wrench box `wrench` (N and N·m about
    /// the platform origin, world frame), the platform's weight included.
    /// Tension limits default to `[0, ∞)` where the robot gives none.
    #[must_use]
    pub fn new(robot: &Robot, wrench: [Interval; 6]) -> WrenchFeasible {
        let g = robot.gravity.norm_squared().sqrt();
        let cable_weight = robot
            .cables
            .iter()
            .map(|c| c.linear_mass.map_or(Interval::ZERO, |mu| mu * g))
            .collect();
        WrenchFeasible {
            robot: robot.clone(),
            wrench,
            cable_weight,
        }
    }

    /// The limits of `T_i`: `(narrowest, widest)` over the box, each as
    /// `(lo, hi)` floats (∞ for no upper limit).
    fn limits(&self, columns: &[[Interval; 6]]) -> (Limits, Limits) {
        let mut narrow = Vec::new();
        let mut wide = Vec::new();
        for ((c, cable), weight) in columns
            .iter()
            .zip(&self.robot.cables)
            .zip(&self.cable_weight)
        {
            let length = (c[0].sqr() + c[1].sqr() + c[2].sqr()).sqrt();
            let tmin = cable
                .tension_min
                .unwrap_or(Interval::ZERO)
                .max(Interval::ZERO)
                / length;
            let (n_hi, w_hi) = match cable.tension_max {
                Some(t) => {
                    let q = t / length;
                    (q.lo(), q.hi())
                }
                None => (f64::INFINITY, f64::INFINITY),
            };
            narrow.push((tmin.hi().max(weight.hi()), n_hi));
            wide.push((tmin.lo().max(weight.lo()).max(0.0), w_hi));
        }
        (narrow, wide)
    }

    /// The distinct vertices of the applied wrench box.
    fn vertices(&self) -> Vec<[f64; 6]> {
        let mut out: Vec<[f64; 6]> = vec![[0.0; 6]];
        for k in 0..6 {
            let (lo, hi) = (self.wrench[k].lo(), self.wrench[k].hi());
            let mut next = Vec::with_capacity(out.len() * 2);
            for v in &out {
                let mut a = *v;
                a[k] = lo;
                next.push(a);
                if hi != lo {
                    let mut b = *v;
                    b[k] = hi;
                    next.push(b);
                }
            }
            out = next;
        }
        out
    }
}

/// `T̂` with `W·T̂ = b` and the largest margin `s > 0` inside the limits.
fn centred_solution(w: &DMatrix<f64>, b: &[f64], limits: &[(f64, f64)]) -> Option<Vec<f64>> {
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let scale = limits
        .iter()
        .map(|l| {
            if l.1.is_finite() {
                l.1 - l.0
            } else {
                1.0 + l.0
            }
        })
        .fold(f64::INFINITY, f64::min);
    let s = lp.add_var(1.0, (0.0, scale.max(0.0)));
    let vars: Vec<_> = limits
        .iter()
        .map(|&(lo, hi)| lp.add_var(0.0, (lo, hi)))
        .collect();
    for (r, &rhs) in b.iter().enumerate() {
        let row: Vec<_> = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (*v, w[(r, i)]))
            .collect();
        lp.add_constraint(row.as_slice(), ComparisonOp::Eq, rhs);
    }
    for (v, &(lo, hi)) in vars.iter().zip(limits) {
        lp.add_constraint([(*v, 1.0), (s, -1.0)], ComparisonOp::Ge, lo);
        if hi.is_finite() {
            lp.add_constraint([(*v, 1.0), (s, 1.0)], ComparisonOp::Le, hi);
        }
    }
    let sol = lp.solve().ok()?;
    (sol[s] > 0.0).then(|| vars.iter().map(|v| sol[*v]).collect())
}

/// `y ∈ [−1, 1]⁶` maximising `y·b − Σ max(lo_i·z_i, hi_i·z_i)` with `z = Wᵀy`,
/// if the maximum is positive (finite upper limits only).
fn bounded_farkas(w: &DMatrix<f64>, b: &[f64], limits: &[(f64, f64)]) -> Option<Vec<f64>> {
    if limits.iter().any(|l| !l.1.is_finite()) {
        return None;
    }
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let ys: Vec<_> = b.iter().map(|&bk| lp.add_var(bk, (-1.0, 1.0))).collect();
    for (i, &(lo, hi)) in limits.iter().enumerate() {
        let u = lp.add_var(-1.0, (f64::NEG_INFINITY, f64::INFINITY));
        for bound in [lo, hi] {
            let mut row: Vec<_> = ys
                .iter()
                .enumerate()
                .map(|(k, y)| (*y, -bound * w[(k, i)]))
                .collect();
            row.push((u, 1.0));
            lp.add_constraint(row.as_slice(), ComparisonOp::Ge, 0.0);
        }
    }
    let sol = lp.solve().ok()?;
    (sol.objective() > 1e-9).then(|| ys.iter().map(|y| sol[*y]).collect())
}

impl Constraint for WrenchFeasible {
    fn name(&self) -> &str {
        "wfw"
    }

    fn cost(&self) -> u32 {
        20
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        let m = self.robot.n_cables();
        let BoxStatics {
            columns,
            weight,
            mid,
        } = BoxStatics::new(&self.robot, region);
        let (narrow, wide) = self.limits(&columns);
        let mut all_inside = m >= 6 && narrow.iter().all(|l| l.0 < l.1);
        for vertex in self.vertices() {
            let rhs: Vec<Interval> = (0..6)
                .map(|k| -(weight[k] + Interval::point(vertex[k])))
                .collect();
            let rhs_mid: Vec<f64> = rhs.iter().map(|x| x.mid()).collect();
            let proven = all_inside
                && centred_solution(&mid, &rhs_mid, &narrow)
                    .is_some_and(|t| verify_interior_within(&columns, &rhs, &mid, &t, &narrow));
            if proven {
                continue;
            }
            all_inside = false;
            if let Some(y) = bounded_farkas(&mid, &rhs_mid, &wide) {
                let mut gap = certificate_dot(&y, &rhs);
                for (c, &(lo, hi)) in columns.iter().zip(&wide) {
                    let z = certificate_dot(&y, c);
                    gap -= Interval::point((z * Interval::new(lo, hi)).hi());
                }
                if gap.lo() > 0.0 {
                    return Verdict::Outside;
                }
            }
        }
        if all_inside {
            Verdict::Inside
        } else {
            Verdict::Undetermined
        }
    }
}
