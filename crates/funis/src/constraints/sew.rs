//! The static equilibrium workspace SEW (thesis 5.2.2, eq. 5.9–5.10): the
//! poses at which the cables can hold the platform's weight with non-negative
//! tensions, `W·τ + w_weight = 0, τ ≥ 0`, for every robot within the
//! tolerances.
//!
//! Written with the star wrench matrix `W*` (columns `[A_i − B_i; QB_i × (A_i
//! − Q)]`, [`crate::statics::star_wrench_matrix`]) and `T_i = τ_i / ‖A_iB_i‖`, which has the
//! sign of τ_i. On a pose box:
//!
//! * **six cables** — the tensions are unique: from those at the centre,
//!   their correction over the box is enclosed from the mean-value form of
//!   the residual in the pose and every tolerance
//!   (`crate::statics::centred_tensions`); all positive proves the box
//!   inside, one negative proves it outside;
//! * **inside** — a float LP at the box's centre finds an interior solution
//!   `T̂ > 0`; six columns `B` are chosen by a column-pivoted QR of `mid(W*)`,
//!   the others are fixed at `T̂_N`, and the square interval system
//!   `[W*_B]·T_B = −[w] − [W*_N]·T̂_N` is enclosed
//!   (`crate::statics::enclose_solutions`): if the enclosure is positive, every pose and
//!   parameter value of the box has a solution `T ≥ 0` (the Jansson approach).
//!   Its centred form (`crate::statics::verify_centred_within`) comes next.
//!   If those enclosures are too wide, Rohn's vertex systems
//!   ([`crate::statics::strongly_feasible`]) are tried;
//! * **outside** — a float LP finds a Farkas vector `y` with `W*ᵀy ≥ 0` and
//!   `y·(−w) < 0`; both inequalities are then checked over the box in interval
//!   arithmetic, which proves that no pose of the box has a solution.
//!
//! A point mass (every platform point and the centre of mass exactly at the
//! platform's origin) has zero moment rows and a zero weight moment for every
//! pose, which the geometry proves: its equilibrium is the three force rows.
//! The moment rows are then freed by six fictitious columns `±e_k` (`k` = 3,
//! 4, 5) with non-negative tensions — a solution of the padded system is one
//! of the force rows and conversely — for the Jansson and Rohn tests above,
//! and the Farkas vector is one of the force rows: they decide it with any
//! number of cables (three or more).
//!
//! Every test is sufficient only (a box may stay undetermined although it is
//! inside or outside). With fewer than six cables on a rigid body the test is
//! never decisive (the platform is under-constrained; the geometrico-static
//! problem is needed).

use crate::interval::Interval;
use crate::robot::Robot;
use crate::solver::{Constraint, Verdict};
use crate::statics::{
    centred_tensions, certificate_dot, column_dot, farkas_vector, has_full_column_rank,
    interior_solution, is_point_mass, some_outside, square_solution, strictly_within,
    strongly_feasible, tension_margin, verify_centred_within, verify_interior, weight_dot,
    BoxFrame, BoxStatics, IMatrix, ResidualOf, WeightTerm,
};
use nalgebra::DMatrix;
use std::cell::OnceCell;

/// SEW over pose boxes (see the module documentation).
pub struct StaticEquilibrium {
    robot: Robot,
    point_mass: bool,
}

impl StaticEquilibrium {
    /// The SEW constraint of `robot` (its platform's weight, no other wrench).
    #[must_use]
    pub fn new(robot: &Robot) -> StaticEquilibrium {
        let centre = &robot.platform.centre_of_mass;
        StaticEquilibrium {
            robot: robot.clone(),
            point_mass: is_point_mass(robot) && centre.0.iter().all(|x| *x == Interval::ZERO),
        }
    }
}

impl StaticEquilibrium {
    /// The statics of a point mass over `region`: its moment rows zero and
    /// freed by the fictitious columns `±e_k` after the cables' (see the
    /// module documentation).
    fn padded(robot: &Robot, region: &[Interval]) -> BoxStatics {
        let BoxStatics {
            mut columns,
            mut weight,
            ..
        } = BoxStatics::new(robot, region);
        for c in &mut columns {
            c[3..].fill(Interval::ZERO);
        }
        weight[3..].fill(Interval::ZERO);
        for k in 3..6 {
            for sign in [1.0, -1.0] {
                let mut e = [Interval::ZERO; 6];
                e[k] = Interval::point(sign);
                columns.push(e);
            }
        }
        let mid = DMatrix::from_fn(6, columns.len(), |k, i| columns[i][k].mid());
        BoxStatics {
            columns,
            weight,
            mid,
        }
    }

    /// SEW of a point mass: the force rows, the moment rows freed by
    /// fictitious columns (see the module documentation).
    fn point_mass_verdict(&self, region: &[Interval]) -> Verdict {
        let BoxStatics {
            columns,
            weight,
            mid,
        } = Self::padded(&self.robot, region);
        let rhs = weight.map(|w| -w);
        let rhs_mid = rhs.map(Interval::mid);
        if let Some(t_hat) = weight_held(&mid, &rhs_mid) {
            let positive = vec![(0.0, f64::INFINITY); columns.len()];
            if verify_interior(&columns, &rhs, &mid, &t_hat)
                || strongly_feasible(&columns, &rhs, &positive)
            {
                return Verdict::Inside;
            }
        }
        // The Farkas vector of the force rows alone (the fictitious columns
        // would leave no margin); its dot products are those of the cables.
        let cables = self.robot.n_cables();
        let forces = DMatrix::from_fn(3, cables, |k, i| mid[(k, i)]);
        if let Some(y) = farkas_vector(&forces, &rhs_mid[..3], true) {
            if columns[..cables]
                .iter()
                .all(|c| certificate_dot(&y, c).lo() >= 0.0)
                && certificate_dot(&y, &weight).lo() > 0.0
            {
                return Verdict::Outside;
            }
        }
        Verdict::Undetermined
    }
}

impl Constraint for StaticEquilibrium {
    fn name(&self) -> &str {
        "sew"
    }

    fn cost(&self) -> u32 {
        10
    }

    fn margin_unit(&self) -> Option<&'static str> {
        Some("N")
    }

    /// The smallest tension (N) of tensions proven to hold the box
    /// (`crate::statics::tension_margin`).
    fn margin(&self, region: &[Interval]) -> Option<f64> {
        let statics = if self.point_mass {
            Self::padded(&self.robot, region)
        } else {
            BoxStatics::new(&self.robot, region)
        };
        let rhs = statics.weight.map(|w| -w);
        let positive = vec![(0.0, f64::INFINITY); statics.columns.len()];
        let of = ResidualOf {
            robot: &self.robot,
            region,
            weight: WeightTerm::Weight,
            applied: [Interval::ZERO; 6],
        };
        let of = (!self.point_mass).then_some(&of);
        let m = self.robot.n_cables();
        Some(tension_margin(
            of,
            m,
            &statics.columns,
            &rhs,
            &statics.mid,
            &positive,
        ))
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        if self.point_mass {
            return self.point_mass_verdict(region);
        }
        let m = self.robot.n_cables();
        let BoxStatics {
            columns,
            weight,
            mid,
        } = BoxStatics::new(&self.robot, region);
        let rhs = weight.map(|w| -w);
        let rhs_mid = rhs.map(Interval::mid);
        let of = ResidualOf {
            robot: &self.robot,
            region,
            weight: WeightTerm::Weight,
            applied: [Interval::ZERO; 6],
        };
        let positive = vec![(0.0, f64::INFINITY); m];
        if m == 6 {
            // Unique tensions: their centred enclosure decides both ways.
            if let Some(t) = square_solution(&mid, &rhs_mid).and_then(|t_hat| {
                centred_tensions(&of, &columns, &rhs, &mid, &t_hat, |t| {
                    strictly_within(t, &positive) || some_outside(t, &positive)
                })
            }) {
                if strictly_within(&t, &positive) {
                    return Verdict::Inside;
                }
                if some_outside(&t, &positive) {
                    return Verdict::Outside;
                }
            }
            // The tests below decided no further box on the thesis6 jobs and
            // 0.2 % more volume on a 0.8 m × 6° box of it, at 3× the time.
            return Verdict::Undetermined;
        }
        if m > 6 {
            if let Some(t_hat) = weight_held(&mid, &rhs_mid) {
                // The Jansson check of the centre's solution (cheapest), its
                // centred form, then Rohn's 2⁶ vertex systems (exact for the
                // interval system) when those enclosures are too wide.
                if verify_interior(&columns, &rhs, &mid, &t_hat)
                    || verify_centred_within(&of, &columns, &rhs, &mid, &t_hat, &positive)
                    || strongly_feasible(&columns, &rhs, &positive)
                {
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
            // Each dot product naturally, then by its centred form where
            // that is not enough.
            let frame = OnceCell::new();
            let frame = || frame.get_or_init(|| BoxFrame::new(region));
            let dual_ok = columns.iter().enumerate().all(|(i, c)| {
                certificate_dot(&y, c).lo() >= 0.0
                    || column_dot(&self.robot, frame(), &y, c, i).lo() >= 0.0
            });
            // y·b with b = −w_weight.
            if dual_ok && weight_dot(&self.robot, frame(), &y, &weight).lo() > 0.0 {
                return Verdict::Outside;
            }
        }
        Verdict::Undetermined
    }
}

/// Float tensions `T̂ > 0` with `mid·T̂ = rhs`, their smallest one maximised
/// up to the scale of `rhs` over `mid` (the guide of the inside checks).
fn weight_held(mid: &DMatrix<f64>, rhs: &[f64]) -> Option<Vec<f64>> {
    let scale = rhs.iter().fold(1.0f64, |a, x| a.max(x.abs())) / mid.amax().max(1e-300);
    interior_solution(mid, rhs, scale, f64::INFINITY)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::read_robot;
    use crate::statics::{tension_distribution, TensionMethod};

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
        let d = tension_distribution(
            &robot,
            [0.3, -0.2, 2.0, 0.01, 0.0, 0.02],
            [0.0; 6],
            TensionMethod::LpSum,
        );
        assert!(!d.feasible);
    }

    #[test]
    fn point_mass_boxes() {
        let robot = example("point_mass");
        let c = StaticEquilibrium::new(&robot);
        for (p, h, v) in [
            ([2.0, 1.5, 1.5], 0.05, Verdict::Inside),
            ([2.0, 1.5, 2.9], 0.05, Verdict::Inside),
            ([2.0, 1.5, 3.5], 0.05, Verdict::Outside),
            ([5.0, 1.5, 1.0], 0.05, Verdict::Outside),
        ] {
            let mut region: Vec<Interval> = p
                .iter()
                .map(|&x| Interval::new(x - h, x + h))
                .chain([Interval::ZERO; 3])
                .collect();
            assert_eq!(c.evaluate(&mut region), v, "{p:?}");
        }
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
        assert!(c.margin(&region).unwrap() > 0.0, "{:?}", c.margin(&region));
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
