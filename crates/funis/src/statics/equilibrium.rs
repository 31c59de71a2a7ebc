//! The static equilibrium workspace SEW (thesis 5.2.2, eq. 5.9–5.10): the
//! poses at which the cables can hold the platform's weight with non-negative
//! tensions, `W·τ + w_weight = 0, τ ≥ 0`, for every robot within the
//! tolerances.
//!
//! Written with the star wrench matrix `W*` (columns `[A_i − B_i; QB_i × (A_i
//! − Q)]`, [`star_wrench_matrix`]) and `T_i = τ_i / ‖A_iB_i‖`, which has the
//! sign of τ_i. On a pose box:
//!
//! * **inside** — a float LP at the box's centre finds an interior solution
//!   `T̂ > 0`; six columns `B` are chosen by a column-pivoted QR of `mid(W*)`,
//!   the others are fixed at `T̂_N`, and the square interval system
//!   `[W*_B]·T_B = −[w] − [W*_N]·T̂_N` is enclosed
//!   ([`enclose_solutions`]): if the enclosure is positive, every pose and
//!   parameter value of the box has a solution `T ≥ 0` (the Jansson approach);
//! * **outside** — a float LP finds a Farkas vector `y` with `W*ᵀy ≥ 0` and
//!   `y·(−w) < 0`; both inequalities are then checked over the box in interval
//!   arithmetic, which proves that no pose of the box has a solution.
//!
//! The entries of `[W*]` and `[w]` are enclosed separately, as if independent:
//! both tests are sufficient only (a box may stay undetermined although it is
//! inside or outside). With fewer than six cables the test is never decisive
//! (the platform is under-constrained; the geometrico-static problem is
//! needed).

use super::wrench_matrix::{certificate_dot, icross};
use super::{
    enclose_solutions, enclose_solutions_hbr, has_full_column_rank, star_wrench_matrix, IMatrix,
};
use crate::interval::{IVec3, Interval};
use crate::robot::Robot;
use crate::solver::{Constraint, Verdict};
use crate::workspace::orientation;
use minilp::{ComparisonOp, OptimizationDirection, Problem};
use nalgebra::DMatrix;

/// Enclosure of the platform weight's wrench (N, N·m about Q, world frame)
/// over a pose box and the uncertain mass, centre of mass and gravity.
#[must_use]
pub fn weight_wrench_enclosure(robot: &Robot, region: &[Interval]) -> [Interval; 6] {
    let p = &robot.platform;
    let f = IVec3([0, 1, 2].map(|k| p.mass * robot.gravity[k]));
    let qg = orientation(region).rotate(&p.centre_of_mass);
    let m = icross(&qg, &f);
    [f[0], f[1], f[2], m[0], m[1], m[2]]
}

/// What the statics constraints compute first on a pose box: the star wrench
/// matrix enclosure (one column per cable), the weight's wrench enclosure and
/// the float matrix of the columns' midpoints (for the guiding LPs).
pub(super) struct BoxStatics {
    pub columns: Vec<[Interval; 6]>,
    pub weight: [Interval; 6],
    pub mid: DMatrix<f64>,
}

impl BoxStatics {
    pub(super) fn new(robot: &Robot, region: &[Interval]) -> BoxStatics {
        let columns = star_wrench_matrix(robot, region);
        let weight = weight_wrench_enclosure(robot, region);
        let mid = DMatrix::from_fn(6, columns.len(), |k, i| columns[i][k].mid());
        BoxStatics {
            columns,
            weight,
            mid,
        }
    }
}

/// SEW over pose boxes (see the module documentation).
pub struct StaticEquilibrium {
    robot: Robot,
}

impl StaticEquilibrium {
    /// The SEW constraint of `robot` (its platform's weight, no other wrench).
    #[must_use]
    pub fn new(robot: &Robot) -> StaticEquilibrium {
        StaticEquilibrium {
            robot: robot.clone(),
        }
    }
}

/// An interior solution `T̂` of `W·T = b, 0 ≤ T ≤ upper` (maximising its
/// smallest entry, capped at `cap`), if one with all entries positive exists.
pub(super) fn interior_solution(
    w: &DMatrix<f64>,
    b: &[f64],
    cap: f64,
    upper: f64,
) -> Option<Vec<f64>> {
    let m = w.ncols();
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let t = lp.add_var(1.0, (0.0, cap));
    let vars: Vec<_> = (0..m).map(|_| lp.add_var(0.0, (0.0, upper))).collect();
    for (r, &rhs) in b.iter().enumerate() {
        let row: Vec<_> = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (*v, w[(r, i)]))
            .collect();
        lp.add_constraint(row.as_slice(), ComparisonOp::Eq, rhs);
    }
    for v in &vars {
        lp.add_constraint([(*v, 1.0), (t, -1.0)], ComparisonOp::Ge, 0.0);
    }
    let s = lp.solve().ok()?;
    (s[t] > 0.0).then(|| vars.iter().map(|v| s[*v]).collect())
}

/// A Farkas vector `y ∈ [−1, 1]⁶` with `Wᵀy > 0` and (if `with_rhs`)
/// `b·y < 0`, with the largest margin μ in every inequality (columns and `b`
/// scaled to unit ∞-norm, which changes no sign), so that the interval check
/// over a box has room to succeed; `None` if the float LP finds no positive
/// margin.
pub(super) fn farkas_vector(w: &DMatrix<f64>, b: &[f64], with_rhs: bool) -> Option<Vec<f64>> {
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let mu = lp.add_var(1.0, (f64::NEG_INFINITY, 1.0));
    let ys: Vec<_> = b.iter().map(|_| lp.add_var(0.0, (-1.0, 1.0))).collect();
    for i in 0..w.ncols() {
        let norm = w.column(i).amax().max(f64::MIN_POSITIVE);
        let mut row: Vec<_> = ys
            .iter()
            .enumerate()
            .map(|(k, y)| (*y, w[(k, i)] / norm))
            .collect();
        row.push((mu, -1.0));
        lp.add_constraint(row.as_slice(), ComparisonOp::Ge, 0.0);
    }
    if with_rhs {
        let b_norm = b.iter().fold(f64::MIN_POSITIVE, |a, x| a.max(x.abs()));
        let mut row: Vec<_> = ys.iter().zip(b).map(|(y, bk)| (*y, bk / b_norm)).collect();
        row.push((mu, 1.0));
        lp.add_constraint(row.as_slice(), ComparisonOp::Le, 0.0);
    }
    let s = lp.solve().ok()?;
    (s[mu] > 1e-9).then(|| ys.iter().map(|y| s[*y]).collect())
}

impl Constraint for StaticEquilibrium {
    fn name(&self) -> &str {
        "sew"
    }

    fn cost(&self) -> u32 {
        10
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        let m = self.robot.n_cables();
        let BoxStatics {
            columns,
            weight,
            mid,
        } = BoxStatics::new(&self.robot, region);
        let rhs: Vec<Interval> = weight.iter().map(|w| -*w).collect();
        let rhs_mid: Vec<f64> = rhs.iter().map(|x| x.mid()).collect();
        if m >= 6 {
            let scale = rhs_mid.iter().fold(1.0f64, |a, x| a.max(x.abs())) / mid.amax().max(1e-300);
            if let Some(t_hat) = interior_solution(&mid, &rhs_mid, scale, f64::INFINITY) {
                if verify_interior(&columns, &rhs, &mid, &t_hat) {
                    return Verdict::Inside;
                }
            }
        }
        if m < 6 {
            let mut augmented: Vec<&[Interval]> = columns.iter().map(|c| &c[..]).collect();
            augmented.push(&rhs);
            if has_full_column_rank(&IMatrix::from_columns(6, &augmented)) {
                return Verdict::Outside;
            }
        }
        if let Some(y) = farkas_vector(&mid, &rhs_mid, true) {
            let dual_ok = columns.iter().all(|c| certificate_dot(&y, c).lo() >= 0.0);
            let gap = certificate_dot(&y, &rhs);
            if dual_ok && gap.hi() < 0.0 {
                return Verdict::Outside;
            }
        }
        Verdict::Undetermined
    }
}

/// The Jansson-style check of an interior solution over the whole box: for
/// every matrix and right-hand side of the enclosures, the solution with the
/// non-basic entries fixed at `T̂_N` has positive basic entries.
pub(super) fn verify_interior(
    columns: &[[Interval; 6]],
    rhs: &[Interval],
    mid: &DMatrix<f64>,
    t_hat: &[f64],
) -> bool {
    let positive = vec![(0.0, f64::INFINITY); columns.len()];
    verify_interior_within(columns, rhs, mid, t_hat, &positive)
}

/// The same check with the basic entries required strictly within
/// `limits[i] = (lo, hi)` (the non-basic `T̂_N` must already be within them).
pub(super) fn verify_interior_within(
    columns: &[[Interval; 6]],
    rhs: &[Interval],
    mid: &DMatrix<f64>,
    t_hat: &[f64],
    limits: &[(f64, f64)],
) -> bool {
    let qr = mid.clone().col_piv_qr();
    // The pivoted QR's column order puts six well-conditioned columns first.
    let mut index_row = DMatrix::from_fn(1, mid.ncols(), |_, j| j as f64);
    qr.p().permute_columns(&mut index_row);
    let order: Vec<usize> = index_row.iter().map(|&j| j as usize).collect();
    let (basic, nonbasic) = order.split_at(6);
    if nonbasic
        .iter()
        .any(|&i| !(limits[i].0 <= t_hat[i] && t_hat[i] <= limits[i].1))
    {
        return false;
    }
    let a_b: Vec<&[Interval]> = basic.iter().map(|&i| &columns[i][..]).collect();
    let a_b = IMatrix::from_columns(6, &a_b);
    let mut b = rhs.to_vec();
    for &i in nonbasic {
        let t = Interval::point(t_hat[i]);
        for k in 0..6 {
            b[k] -= columns[i][k] * t;
        }
    }
    let within = |x: Option<Vec<Interval>>| {
        x.is_some_and(|x| {
            x.iter()
                .zip(basic)
                .all(|(xi, &i)| xi.lo() > limits[i].0 && xi.hi() < limits[i].1)
        })
    };
    // The cheap enclosure first; the tighter Hansen–Bliek–Rohn one only when
    // it is not enough.
    within(enclose_solutions(&a_b, &b)) || within(enclose_solutions_hbr(&a_b, &b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::read_robot;
    use proptest::prelude::*;

    proptest! {
        /// The weight's wrench at sampled poses, masses and centres of mass
        /// lies in the enclosure over the box.
        #[test]
        fn weight_wrench_encloses_sampled_points(c in prop::array::uniform6(-0.5f64..0.5), w in prop::array::uniform6(0.0f64..0.3),
                                                 t in prop::array::uniform6(0.0f64..=1.0), s in prop::array::uniform4(0.0f64..=1.0)) {
            let mut robot = example("cogiro");
            robot.platform.mass = Interval::new(90.0, 92.0);
            robot.platform.centre_of_mass = IVec3(robot.platform.centre_of_mass.0.map(|x| Interval::new(x.lo() - 0.01, x.hi() + 0.01)));
            let region: Vec<Interval> = (0..6).map(|k| Interval::new(c[k] - w[k], c[k] + w[k])).collect();
            let enclosure = weight_wrench_enclosure(&robot, &region);
            let pick = |x: Interval, f: f64| (x.lo() + f * (x.hi() - x.lo())).clamp(x.lo(), x.hi());
            let pose: [f64; 6] = std::array::from_fn(|k| pick(region[k], t[k]));
            let com = [0, 1, 2].map(|k| pick(robot.platform.centre_of_mass[k], s[k]));
            let mass = pick(robot.platform.mass, s[3]);
            let exact = super::super::weight_wrench(mass, com, robot.gravity.mid(), pose);
            for k in 0..6 {
                let slack = 1e-9;
                prop_assert!(enclosure[k].lo() - slack <= exact[k] && exact[k] <= enclosure[k].hi() + slack, "{k}: {} vs {}", enclosure[k], exact[k]);
            }
        }
    }

    fn example(name: &str) -> Robot {
        let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join(format!("../../examples/{name}/robot.toml"));
        read_robot(&path).unwrap()
    }

    #[test]
    fn five_cables_cannot_hold_a_spatial_platform() {
        let mut robot = example("cogiro");
        robot.cables.truncate(5);
        let c = StaticEquilibrium::new(&robot);
        let mut region: Vec<Interval> = [0.3, -0.2, 2.0, 0.01, 0.0, 0.02]
            .iter()
            .map(|&x| Interval::new(x - 0.01, x + 0.01))
            .collect();
        assert_eq!(c.evaluate(&mut region), Verdict::Outside);
        // And a plain float LP agrees at the centre.
        let d = super::super::tension_distribution(
            &robot,
            [0.3, -0.2, 2.0, 0.01, 0.0, 0.02],
            [0.0; 6],
            super::super::TensionMethod::LpSum,
        );
        assert!(!d.feasible);
    }

    #[test]
    fn cogiro_home_box_is_inside() {
        let robot = example("cogiro");
        let c = StaticEquilibrium::new(&robot);
        let mut region: Vec<Interval> = [0.0, 0.0, 2.0, 0.0, 0.0, 0.0]
            .iter()
            .map(|&x| Interval::new(x - 0.01, x + 0.01))
            .collect();
        assert_eq!(c.evaluate(&mut region), Verdict::Inside);
    }

    #[test]
    fn a_platform_above_the_exit_points_is_outside() {
        // Every cable of the suspended CoGiRo pulls downward there: the weight
        // cannot be held.
        let robot = example("cogiro");
        let c = StaticEquilibrium::new(&robot);
        let mut region: Vec<Interval> = [0.0, 0.0, 8.0, 0.0, 0.0, 0.0]
            .iter()
            .map(|&x| Interval::new(x - 0.05, x + 0.05))
            .collect();
        assert_eq!(c.evaluate(&mut region), Verdict::Outside);
    }
}
