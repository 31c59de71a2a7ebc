//! The wrench-closure workspace WCW (thesis 5.2.3, eq. 5.3–5.4): the poses at
//! which the cables can balance any wrench, i.e. the wrench matrix has rank 6
//! and a kernel vector with every entry positive (its columns span ℝ⁶
//! positively). A positive scaling of the columns changes neither property,
//! so the star wrench matrix is used ([`star_wrench_matrix`]).
//!
//! The static-equilibrium-closed workspace SECW (eq. 5.5) is the same test on
//! the wrench matrix augmented by the platform weight's column (the weight
//! acting as one more cable, eq. 5.9). Scaling that column by the positive
//! `M` changes nothing either, so it is `[g; QG × g]` and the platform's mass
//! and its uncertainty play no part; the centre of mass and gravity do.
//!
//! On a pose box:
//!
//! * **inside** — a float guide at the centre finds `T̂` with `W*·T̂ = 0` and
//!   `0 < t ≤ T̂ ≤ 1`: with seven or eight columns the kernel's rows
//!   (`crate::statics::kernel_guess`), then, or else, an LP; the interval
//!   system of six pivoted columns with the others fixed at `T̂_N` is
//!   enclosed: a positive enclosure proves, for
//!   every pose and parameter value, a regular 6 × 6 block (rank 6) and a
//!   positive kernel vector. Its centred form (the correction of the six
//!   entries from the mean-value form of the residual in the pose and every
//!   tolerance, `crate::statics::verify_centred_within`) comes next, except
//!   where the sloped check below applies. With
//!   eight columns or more, the multipliers are then fitted affine in the
//!   pose over the box's centre and corners (at most three moving pose
//!   coordinates) and proven by the same centred form
//!   (`crate::statics::sloped_check`): on IPAnema 2's WCW at ε = 0.1 m this
//!   took the undetermined volume from 16.4 % to 5.1 %. In a box's last
//!   chance (at ε, [`Constraint::evaluate_last`]): the centred check where
//!   the sloped one applies, then Rohn's vertex systems of `W*·T = 0, T ≥ 1`
//!   ([`strongly_feasible`]) prove the kernel vector, and the rank condition
//!   of eq. 5.11 ([`has_full_column_rank`] on `W*ᵀ`) the rank;
//! * **outside** — a float LP finds `y` with `W*ᵀy > 0` (largest margin);
//!   checked over the box in interval arithmetic, it puts every column in an
//!   open half-space, so no positive kernel vector exists (Gordan's
//!   alternative); each `y·c_i` by its centred form where the natural one is
//!   not enough; then, in the box's last chance, one `y` fitted to the
//!   box's centre and corners (where the columns turn across the box).
//!   Neither is looked for when the
//!   midpoints' LP finds a kernel vector with every entry above 10⁻³; no
//!   interior LP is solved when the kernel's rows show that the midpoints
//!   have no positive kernel vector. With
//!   six columns or fewer a positive kernel vector of a rank-6 matrix cannot
//!   exist: every box is outside. So is every box of a
//!   point mass (every platform point exactly the platform's origin): the
//!   moment rows of its wrench matrix are zero, its rank is 3 (4 with the
//!   weight's column), which the geometry proves where the enclosures would
//!   not.
//!
//! Every test is sufficient only.

use crate::interval::{IVec3, Interval};
use crate::robot::{orientation, Robot};
use crate::solver::{Constraint, Verdict};
use crate::statics::{
    certificate_dot, column_dot, farkas_vector, farkas_vector_over, fits_at_corners, fitting_poses,
    has_full_column_rank, icross, interior_solution, is_point_mass, kernel_guess,
    nominal_star_matrix, sloped_check, star_wrench_matrix, strongly_feasible,
    verify_centred_within, verify_interior, weight_wrench, BoxFrame, IMatrix, KernelGuess,
    PointSystem, ResidualOf, SlopedScale, WeightTerm, BASIS_WEIGHTS, MAX_FITTED_COORDINATES,
};
use nalgebra::DMatrix;
use std::cell::OnceCell;

/// The smallest multiplier (of at most 1) with which the midpoints' positive
/// kernel vector rules out the search for a Farkas vector (an LP answer
/// barely positive may come from the midpoints alone).
const CLEARLY_POSITIVE: f64 = 1e-3;

/// Relative width of a column entry below which it is known to rounding.
const NARROW: f64 = 1e-12;

/// The smallest margin (of multipliers at most 1) of a sloped guess worth
/// its interval check: on IPAnema 2's WCW, every check that succeeded had a
/// margin above 1e-3, and 42 % of those that failed one below 1e-5.
const MIN_MARGIN: f64 = 1e-4;

/// WCW, or SECW with the weight's column, over pose boxes (see the module
/// documentation).
pub struct WrenchClosure {
    robot: Robot,
    with_weight: bool,
    point_mass: bool,
}

impl WrenchClosure {
    /// The WCW constraint of `robot`.
    #[must_use]
    pub fn new(robot: &Robot) -> WrenchClosure {
        WrenchClosure {
            robot: robot.clone(),
            with_weight: false,
            point_mass: is_point_mass(robot),
        }
    }

    /// The SECW constraint of `robot`: WCW of the wrench matrix augmented by
    /// the weight's column.
    #[must_use]
    pub fn static_equilibrium_closed(robot: &Robot) -> WrenchClosure {
        WrenchClosure {
            robot: robot.clone(),
            with_weight: true,
            point_mass: is_point_mass(robot),
        }
    }

    /// The columns whose positive span is tested over `region`.
    fn columns(&self, region: &[Interval]) -> Vec<[Interval; 6]> {
        let mut columns = star_wrench_matrix(&self.robot, region);
        if self.with_weight {
            let g = self.robot.gravity;
            let qg = orientation(region).rotate(&self.robot.platform.centre_of_mass);
            let m: IVec3 = icross(&qg, &g);
            columns.push([g[0], g[1], g[2], m[0], m[1], m[2]]);
        }
        columns
    }

    /// Whether every column has `y·c_i > 0` over the box: naturally, then by
    /// its centred form where that is not enough.
    fn separates(&self, region: &[Interval], columns: &[[Interval; 6]], y: &[f64]) -> bool {
        // One frame (the box's rotations) for every centred form needed.
        let frame = OnceCell::new();
        columns.iter().enumerate().all(|(i, c)| {
            certificate_dot(y, c).lo() > 0.0 || {
                let frame = frame.get_or_init(|| BoxFrame::new(region));
                column_dot(&self.robot, frame, y, c, i).lo() > 0.0
            }
        })
    }

    /// The float columns at a point pose (nominal parameters).
    fn columns_at(&self, p: &[f64; 6]) -> DMatrix<f64> {
        let w = nominal_star_matrix(&self.robot, p);
        if !self.with_weight {
            return w;
        }
        // The weight's column `[g; QG × g]` (unit mass).
        let column = weight_wrench(
            1.0,
            self.robot.platform.centre_of_mass.mid(),
            self.robot.gravity.mid(),
            *p,
        );
        let m = self.robot.n_cables();
        let mut out = w.insert_column(m, 0.0);
        out.column_mut(m).copy_from(&column);
        out
    }

    /// The float systems `W*·T = 0` at the box's fitting poses (its centre
    /// and corners, [`fitting_poses`]), if it has some.
    fn fitted_systems(&self, region: &[Interval]) -> Option<Vec<PointSystem>> {
        let poses = fitting_poses(region, MAX_FITTED_COORDINATES)?;
        let system = |pose: [f64; 6]| PointSystem {
            pose,
            w: self.columns_at(&pose),
            b: vec![0.0; 6],
        };
        Some(poses.into_iter().map(system).collect())
    }

    /// The centred check with the non-basic multipliers affine in the pose
    /// ([`sloped_check`], fitted to the systems `at`): every multiplier
    /// positive over the box, and the basic block regular.
    fn sloped_kernel(
        of: &ResidualOf<'_>,
        columns: &[[Interval; 6]],
        mid: &DMatrix<f64>,
        t_hat: &[f64],
        at: &[PointSystem],
        bases: &[f64],
    ) -> bool {
        let m = columns.len();
        let positive = |t: &[Interval]| t.iter().all(|x| x.lo() > 0.0);
        let scale = SlopedScale {
            // The scale: every multiplier at most 1 at the fitting poses
            // (which also keeps the slopes moderate, and the second-order
            // terms of the check small).
            limits: &vec![(0.0, 1.0); m],
            per_unit: &vec![1.0; m],
            cap: 1.0,
            min_margin: MIN_MARGIN,
            bases,
        };
        sloped_check(
            of,
            columns,
            &[Interval::ZERO; 6],
            mid,
            t_hat,
            at,
            &scale,
            positive,
        )
    }
}

/// Which tests [`WrenchClosure::decide`] runs: those of every evaluation,
/// or those of a box's last chance.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Stage {
    Every,
    Last,
}

impl WrenchClosure {
    /// The tests of `stage` on `region`.
    fn decide(&self, region: &[Interval], stage: Stage) -> Verdict {
        let every = stage == Stage::Every;
        let last = stage == Stage::Last;
        let columns = self.columns(region);
        let m = columns.len();
        if m <= 6 || self.point_mass {
            return Verdict::Outside;
        }
        let mid = DMatrix::from_fn(6, m, |k, i| columns[i][k].mid());
        let zero = [0.0; 6];
        // The systems at the centre and corners, computed once for the
        // sloped check and the corner Farkas vector.
        let fitted = std::cell::OnceCell::new();
        let fitted_systems = || {
            fitted
                .get_or_init(|| self.fitted_systems(region))
                .as_deref()
        };
        // Where the sloped check applies (eight columns or more, at most
        // three moving pose coordinates: with seven the multipliers are the
        // kernel up to a scale, which changes no sign) it runs on every
        // evaluation, and the checks with fixed multipliers, Jansson's and
        // the centred one, only in the box's last chance: on IPAnema 2's WCW
        // Jansson's decided none of 40 000 boxes, for 15 % of the time, and
        // the centred one 368, for 18 %. Elsewhere both run on every
        // evaluation. Rohn's vertex systems and the rank (IPAnema 2: 470 of
        // 29 000 boxes, 9 % of the time) are left to the last chance.
        let sloped_fits = m >= 8 && fits_at_corners(region, MAX_FITTED_COORDINATES);
        let fixed_now = if sloped_fits { last } else { every };
        // The first basis of the sloped check on every evaluation, the
        // others in the last chance (on IPAnema 2's WCW the first decides
        // 89 % of what the three decide).
        let sloped_bases = if every {
            &BASIS_WEIGHTS[..1]
        } else {
            &BASIS_WEIGHTS[1..]
        };
        // The kernel's float guide first (no LP for seven or eight columns):
        // a positive kernel vector it finds is verified as the LP's would be;
        // where it fails, the LP's more centred one is tried with the rest.
        let guess = kernel_guess(&mid);
        if let KernelGuess::Positive(t) = &guess {
            if fixed_now && verify_interior(&columns, &[Interval::ZERO; 6], &mid, t) {
                return Verdict::Inside;
            }
        }
        let interior = match guess {
            KernelGuess::NoPositive => None,
            _ => interior_solution(&mid, &zero, 1.0, 1.0),
        };
        if let Some(t_hat) = interior {
            // The Jansson check (cheapest), its centred form (both also prove
            // a regular 6 × 6 block), then Rohn's vertex systems and the rank.
            let of = ResidualOf {
                robot: &self.robot,
                region,
                weight: if self.with_weight {
                    WeightTerm::Column
                } else {
                    WeightTerm::Absent
                },
                applied: [Interval::ZERO; 6],
            };
            let positive = vec![(0.0, f64::INFINITY); m];
            if fixed_now && verify_interior(&columns, &[Interval::ZERO; 6], &mid, &t_hat) {
                return Verdict::Inside;
            }
            // Columns known to rounding (a point pose of a robot without
            // tolerances, as in grid mode): the checks below gain over
            // Jansson's only from the widths of the columns over the box, and
            // there are none (on IPAnema 2's grid they decided no pose, for
            // about 40 % of the time at roll, pitch, yaw = 30°, −30°, 5°).
            let narrow = columns
                .iter()
                .flatten()
                .all(|x| x.width() <= NARROW * (1.0 + x.mag()));
            if !narrow
                && ((fixed_now
                    && verify_centred_within(
                        &of,
                        &columns,
                        &[Interval::ZERO; 6],
                        &mid,
                        &t_hat,
                        &positive,
                    ))
                    || (sloped_fits
                        && fitted_systems().is_some_and(|at| {
                            Self::sloped_kernel(&of, &columns, &mid, &t_hat, at, sloped_bases)
                        }))
                    || (last
                        && strongly_feasible(
                            &columns,
                            &[Interval::ZERO; 6],
                            &vec![(1.0, f64::INFINITY); m],
                        )
                        && has_full_column_rank(&IMatrix::new(
                            m,
                            6,
                            columns.iter().flatten().copied().collect(),
                        ))))
            {
                return Verdict::Inside;
            }
            // The columns' midpoints span the wrenches positively with room:
            // no Farkas vector is to be found for the box.
            if t_hat.iter().all(|&t| t > CLEARLY_POSITIVE) {
                return Verdict::Undetermined;
            }
        }
        // The Farkas vector of the centre, then one fitted to the corners
        // too (where the columns turn across the box).
        let corner_farkas = || {
            let at = fitted_systems()?;
            let systems: Vec<_> = at.iter().map(|s| (&s.w, &s.b[..])).collect();
            farkas_vector_over(&systems, false)
        };
        if (every
            && farkas_vector(&mid, &zero, false)
                .is_some_and(|y| self.separates(region, &columns, &y)))
            || (last && corner_farkas().is_some_and(|y| self.separates(region, &columns, &y)))
        {
            return Verdict::Outside;
        }
        Verdict::Undetermined
    }
}

impl Constraint for WrenchClosure {
    fn name(&self) -> &str {
        if self.with_weight {
            "secw"
        } else {
            "wcw"
        }
    }

    fn cost(&self) -> u32 {
        10
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        self.decide(region, Stage::Every)
    }

    /// The tests that seldom decide a box its halves would not: the centred
    /// check with fixed multipliers, Rohn's vertex systems and the Farkas
    /// vector fitted to the corners.
    fn evaluate_last(&self, region: &[Interval]) -> Verdict {
        self.decide(region, Stage::Last)
    }

    fn culprit(&self, _region: &[Interval]) -> Option<String> {
        let few = self.robot.n_cables() + usize::from(self.with_weight) <= 6;
        if self.point_mass {
            Some("a point mass: the moment rows of the wrench matrix are zero (rank 3)".into())
        } else if few {
            Some("six columns or fewer cannot span the wrenches positively".into())
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::{parse_robot, Document};

    #[test]
    fn a_point_mass_has_no_wrench_closure_anywhere() {
        // Eight cables from the corners of a cube to one point: the moment
        // rows are zero, so the rank is 3 (the LP alone never decides).
        let mut text = String::from("[platform]\nmass = 1.0\n[cable_defaults]\n");
        text += "platform_point = [0.0, 0.0, 0.0]\nexit_point_tolerance = 0.01\n";
        text += "length_min = 0.1\nlength_max = 5.0\n";
        for k in 0..8 {
            let corner = [k & 1, (k >> 1) & 1, k >> 2].map(|b| f64::from(b) * 2.0 - 1.0);
            text += &format!("[[cable]]\nexit_point = {corner:?}\n");
        }
        let robot =
            parse_robot(&Document::from_text(std::path::Path::new("t.toml"), &text)).unwrap();
        for closure in [
            WrenchClosure::new(&robot),
            WrenchClosure::static_equilibrium_closed(&robot),
        ] {
            let mut region: Vec<Interval> = [0.1, -0.2, 0.0, 0.0, 0.0, 0.0]
                .iter()
                .map(|&x| Interval::new(x - 0.1, x + 0.1))
                .collect();
            region[3..].fill(Interval::new(-0.1, 0.1));
            assert_eq!(closure.evaluate(&mut region), Verdict::Outside);
            assert!(closure.culprit(&region).unwrap().contains("point mass"));
        }
    }
}
