//! Exact point-wise geometrico-static problems of a robot with elastic
//! catenary cables (thesis 3.3, SPEC 4.9; the model the interval methods
//! must enclose).
//!
//! Each cable hangs in the vertical plane through A_i and B_i (gravity along
//! −z): `e_i` is the horizontal unit vector from A_i toward B_i, and the
//! cable with unstretched length `L0_i` over the chord `(x_i, z_i)` carries
//! the force `(H_i, V_i)` at B ([`solve_end_force`]). It pulls the platform
//! with `f_i = −(H_i·e_i + V_i·z)`, and the platform is in equilibrium when
//!
//! ```text
//! r = Σ_i [f_i; QB_i × f_i] + w_weight + w_ext = 0      (6 equations)
//! ```
//!
//! (2m + 6 equations in all with the m catenaries, which
//! [`solve_end_force`] satisfies exactly for any `L0` and pose).
//!
//! * **inverse** ([`inverse_geometrico_static`]): the pose given, find the
//!   `L0_i`. Newton on `r(L0)` with the analytic `∂f_i/∂L0_i` (implicit
//!   function through the flexibility), started from the segment model's
//!   tension distribution (Pott's closed form) turned into elastic-segment
//!   lengths. With six cables the system is square; with more, each step is
//!   the minimum-norm correction (pseudo-inverse), so the solution found is
//!   the one reached from the segment distribution by successive smallest
//!   length changes — a documented criterion, not an optimum;
//! * **forward** ([`forward_geometrico_static`]): the `L0_i` given, find the
//!   pose from a starting pose, by Newton on `r(pose)` with a central
//!   finite-difference Jacobian.
//!
//! Both backtrack on `‖r‖`, stop when `‖r‖ ≤ 1e-9·(weight + ‖w_ext‖)` and
//! report non-convergence as [`CableError::NoConvergence`]. Both report whether
//! the equilibrium found is stable (module `stability`: Newton converges to
//! unstable equilibria as readily as to stable ones); the forward problem
//! also reports its pose with principal angles and how far it lies from the
//! start (several equilibria may exist: the one found need not be the one
//! the robot reaches). The nominal values
//! (midpoints) of every parameter are used; a cable without an axial
//! stiffness is inextensible, one without a linear mass (or of a robot
//! whose `cable_model` is `elastic`) massless (a segment). Each cable's role: *taut* when its horizontal force per unit
//! horizontal span `H/D` exceeds its weight per unit length, *slack*
//! otherwise (thesis eq. 3.42, the definition of the weak cable
//! configurations, [`super::inverse_model_over_box`]).

use super::stability::{pose_distance, principal_angles, stability, StabilityReport};
use super::CableError;
use super::{solve_end_force, CableProperties, CableRole, Catenary};
use crate::robot::{inverse_kinematics, CableModel, Geometry, Pose, Robot};
use crate::statics::{nominal_weight_wrench, pseudo_inverse, tension_distribution, TensionMethod};
use nalgebra::{DMatrix, DVector};

/// One cable of an equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct CableState {
    /// The cable in its vertical plane (force at B, unstretched length).
    pub catenary: Catenary,
    /// Horizontal unit vector from A toward B, world frame.
    pub horizontal_direction: [f64; 3],
    /// Taut or slack.
    pub status: CableRole,
}

impl CableState {
    /// The force (N) the cable exerts on the platform at B, world frame.
    #[must_use]
    pub fn force_on_platform(&self) -> [f64; 3] {
        let (h, v) = (self.catenary.force.horizontal, self.catenary.force.vertical);
        let e = self.horizontal_direction;
        [-h * e[0], -h * e[1], -v]
    }

    /// The force (N) the cable exerts on the frame at A, world frame.
    #[must_use]
    pub fn force_on_frame(&self) -> [f64; 3] {
        let a = self.catenary.force_at_a();
        let e = self.horizontal_direction;
        [-a.horizontal * e[0], -a.horizontal * e[1], -a.vertical]
    }
}

/// An equilibrium of the platform with catenary cables.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticState {
    /// The pose.
    pub pose: Pose,
    /// The cables, in order.
    pub cables: Vec<CableState>,
    /// `‖r‖` (N and N·m) at the solution.
    pub residual: f64,
    /// Newton iterations.
    pub iterations: u32,
    /// Whether the equilibrium is stable.
    pub stability: StabilityReport,
    /// The forward problem's distance from its start: position (m) and
    /// rotation angle (rad); `None` for the inverse problem.
    pub moved_from_start: Option<[f64; 2]>,
}

impl StaticState {
    /// Each cable's shape, `n ≥ 2` world points (m) at equal steps of
    /// unstretched arc length from its exit point A_i (the nominal one of
    /// `robot`, which the equilibrium was solved for) to B_i.
    #[must_use]
    pub fn profiles(&self, robot: &Robot, n: usize) -> Vec<Vec<[f64; 3]>> {
        let exits = Geometry::nominal(robot).exit_points;
        self.cables
            .iter()
            .zip(exits)
            .map(|(c, a)| {
                let e = c.horizontal_direction;
                c.catenary
                    .profile(n)
                    .iter()
                    .map(|[x, z]| [a[0] + x * e[0], a[1] + x * e[1], a[2] + z])
                    .collect()
            })
            .collect()
    }

    /// The unstretched lengths `L0_i` (m).
    #[must_use]
    pub fn unstretched_lengths(&self) -> Vec<f64> {
        self.cables
            .iter()
            .map(|c| c.catenary.unstretched_length)
            .collect()
    }
}

/// The nominal cable properties of `robot` (gravity must be along −z).
fn properties(robot: &Robot) -> Result<Vec<CableProperties>, CableError> {
    let g = robot.gravity.mid();
    if g[0] != 0.0 || g[1] != 0.0 || g[2] >= 0.0 {
        return Err(CableError::InvalidArgument(format!(
            "the catenary model needs gravity along −z, found {g:?}"
        )));
    }
    Ok(robot
        .cables
        .iter()
        .map(|c| CableProperties {
            weight_per_length: match robot.cable_model {
                CableModel::Elastic => 0.0,
                _ => c.linear_mass.map_or(0.0, |m| m.mid() * -g[2]),
            },
            axial_stiffness: c.axial_stiffness.map_or(f64::INFINITY, |k| k.mid()),
        })
        .collect())
}

/// The cables at `pose` with lengths `l0`, and the residual `r`.
fn equilibrium(
    robot: &Robot,
    props: &[CableProperties],
    geometry: &Geometry,
    pose: Pose,
    l0: &[f64],
    applied: [f64; 6],
) -> Result<(Vec<CableState>, [f64; 6]), CableError> {
    let ik = inverse_kinematics(geometry, pose);
    let mut r: [f64; 6] =
        std::array::from_fn(|k| nominal_weight_wrench(robot, pose)[k] + applied[k]);
    let mut cables = Vec::with_capacity(l0.len());
    for (i, p) in props.iter().enumerate() {
        let d = ik.chords[i];
        let horizontal = d[0].hypot(d[1]);
        let e = if horizontal > 0.0 {
            [d[0] / horizontal, d[1] / horizontal, 0.0]
        } else {
            [1.0, 0.0, 0.0]
        };
        let (catenary, _) = solve_end_force(*p, [horizontal, d[2]], l0[i])?;
        let status = if catenary.force.horizontal > p.weight_per_length * horizontal {
            CableRole::Taut
        } else {
            CableRole::Slack
        };
        let state = CableState {
            catenary,
            horizontal_direction: e,
            status,
        };
        let f = state.force_on_platform();
        let qb = [0, 1, 2].map(|k| ik.attachment_points[i][k] - pose[k]);
        let m = cross(qb, f);
        for k in 0..3 {
            r[k] += f[k];
            r[k + 3] += m[k];
        }
        cables.push(state);
    }
    Ok((cables, r))
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(r: &[f64; 6]) -> f64 {
    r.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The convergence threshold on ‖r‖.
fn threshold(robot: &Robot, applied: [f64; 6]) -> f64 {
    let weight = (robot.platform.mass.mid() * robot.gravity.mid()[2]).abs();
    1e-9 * (weight + norm(&applied) + 1.0)
}

/// `∂[f_i; QB_i × f_i]/∂L0_i` at the pose (implicit differentiation of the
/// chord equations at fixed chord).
fn length_derivative(state: &CableState, qb: [f64; 3]) -> [f64; 6] {
    let c = &state.catenary;
    let (h, v0) = (c.force.horizontal, c.vertical_tension(0.0));
    let scale = 1.0 / c.properties.axial_stiffness + 1.0 / c.tension(0.0);
    let (dx, dz) = (h * scale, v0 * scale);
    let [[a, b], [cc, d]] = c.flexibility();
    let det = a * d - b * cc;
    let dh = -(d * dx - b * dz) / det;
    let dv = -(-cc * dx + a * dz) / det;
    let e = state.horizontal_direction;
    let df = [-dh * e[0], -dh * e[1], -dv];
    let dm = cross(qb, df);
    [df[0], df[1], df[2], dm[0], dm[1], dm[2]]
}

/// The unstretched lengths that hold the platform at `pose` under its
/// weight and the applied wrench `applied` (N, N·m about Q, world frame),
/// with catenary cables (see the module documentation).
///
/// # Errors
///
/// [`CableError::InvalidArgument`] for gravity not along −z, and
/// [`CableError::NoConvergence`] if Newton fails (e.g. a pose where the cables
/// cannot hold the platform).
pub fn inverse_geometrico_static(
    robot: &Robot,
    pose: Pose,
    applied: [f64; 6],
) -> Result<StaticState, CableError> {
    let props = properties(robot)?;
    let geometry = Geometry::nominal(robot);
    let m = props.len();
    if m < 6 {
        return Err(CableError::InvalidArgument(format!(
            "the inverse geometrico-static problem is solved for 6 cables or more; this robot has {m}"
        )));
    }
    let ik = inverse_kinematics(&geometry, pose);
    let mut seg = tension_distribution(robot, pose, applied, TensionMethod::ClosedForm);
    if !seg.feasible {
        seg = tension_distribution(robot, pose, applied, TensionMethod::MinNorm);
    }
    if seg.tensions.len() != m {
        return Err(CableError::NoConvergence(format!(
            "no segment-model tension distribution at {pose:?} to start from"
        )));
    }
    let weight_scale = threshold(robot, applied) * 1e9;
    let l0: Vec<f64> = (0..m)
        .map(|i| {
            let t = seg.tensions[i].max(1e-3 * weight_scale / m as f64);
            let stretch = t / props[i].axial_stiffness;
            // Inextensible cables need some slack to carry a finite force.
            ik.lengths[i] / (1.0 + stretch) * if stretch == 0.0 { 1.0 + 1e-6 } else { 1.0 }
        })
        .collect();
    let lengths = |x: &[f64]| equilibrium(robot, &props, &geometry, pose, x, applied);
    let step = |_: &[f64], cables: &[CableState], r: &[f64; 6]| -> Result<Vec<f64>, CableError> {
        let mut j = DMatrix::zeros(6, m);
        for (i, state) in cables.iter().enumerate() {
            let qb = [0, 1, 2].map(|k| ik.attachment_points[i][k] - pose[k]);
            let col = length_derivative(state, qb);
            for k in 0..6 {
                j[(k, i)] = col[k];
            }
        }
        let rv = DVector::from_column_slice(r);
        let step = if m == 6 {
            j.lu().solve(&rv)
        } else {
            pseudo_inverse(j, 1e-14).map(|p| p * &rv)
        };
        step.map(|s| s.iter().copied().collect()).ok_or_else(|| {
            CableError::NoConvergence(format!("singular equilibrium Jacobian at {pose:?}"))
        })
    };
    let solved = damped_newton(
        l0,
        threshold(robot, applied),
        &lengths,
        &step,
        &|x| x.iter().all(|&l| l > 0.0),
        &|residual| {
            CableError::NoConvergence(format!(
                "the inverse geometrico-static problem at {pose:?} did not converge (‖r‖ = {residual:.3e} N)"
            ))
        },
    )?;
    let l0 = solved.unknowns;
    Ok(StaticState {
        pose,
        cables: solved.cables,
        residual: solved.residual,
        iterations: solved.iterations,
        stability: stability(pose, &|x| {
            Ok(equilibrium(robot, &props, &geometry, x, &l0, applied)?.1)
        })?,
        moved_from_start: None,
    })
}

/// The equilibrium residual `r` (N, N·m).
type Residual = [f64; 6];

/// The cables and the residual at a point.
type Evaluated = (Vec<CableState>, Residual);

/// The Newton step at a point, from the cables and the residual there.
type NewtonStep<'a> = dyn Fn(&[f64], &[CableState], &Residual) -> Result<Vec<f64>, CableError> + 'a;

/// A solution of [`damped_newton`].
struct Solved {
    unknowns: Vec<f64>,
    cables: Vec<CableState>,
    residual: f64,
    iterations: u32,
}

/// Damped Newton on the platform's equilibrium residual `r(x)`, shared by
/// both problems: `evaluate` gives the cables and `r` at `x`, `step` the
/// Newton step (subtracted), `admissible` which trial points may be tried.
/// Each step is halved until ‖r‖ decreases; once ‖r‖ ≤ `tol`, up to three
/// more steps polish it toward rounding level while they still halve it.
/// `failure(‖r‖)` is the error when no step decreases ‖r‖ above `tol`.
fn damped_newton(
    x0: Vec<f64>,
    tol: f64,
    evaluate: &dyn Fn(&[f64]) -> Result<Evaluated, CableError>,
    step: &NewtonStep<'_>,
    admissible: &dyn Fn(&[f64]) -> bool,
    failure: &dyn Fn(f64) -> CableError,
) -> Result<Solved, CableError> {
    let mut x = x0;
    let (mut cables, mut r) = evaluate(&x)?;
    let (mut polish, mut previous) = (0, f64::INFINITY);
    let done = |x: Vec<f64>, cables: Vec<CableState>, r: &[f64; 6], iterations: u32| Solved {
        unknowns: x,
        cables,
        residual: norm(r),
        iterations,
    };
    for iteration in 0..100 {
        if norm(&r) <= tol && (polish >= 3 || norm(&r) > 0.5 * previous) {
            return Ok(done(x, cables, &r, iteration));
        }
        if norm(&r) <= tol {
            polish += 1;
        }
        previous = norm(&r);
        let dx = step(&x, &cables, &r)?;
        let mut t = 1.0;
        let mut improved = false;
        for _ in 0..40 {
            let trial: Vec<f64> = x.iter().zip(&dx).map(|(xi, si)| xi - t * si).collect();
            if admissible(&trial) {
                if let Ok((c2, r2)) = evaluate(&trial) {
                    if norm(&r2) < norm(&r) {
                        x = trial;
                        cables = c2;
                        r = r2;
                        improved = true;
                        break;
                    }
                }
            }
            t *= 0.5;
        }
        if !improved {
            if norm(&r) <= tol {
                return Ok(done(x, cables, &r, iteration + 1));
            }
            break;
        }
    }
    Err(failure(norm(&r)))
}

/// The equilibrium pose of the platform with the unstretched lengths `l0`
/// (m), found by Newton from `start` (see the module documentation).
///
/// # Errors
///
/// [`CableError::InvalidArgument`] for wrong inputs, [`CableError::NoConvergence`] if
/// Newton fails from `start`.
pub fn forward_geometrico_static(
    robot: &Robot,
    l0: &[f64],
    start: Pose,
    applied: [f64; 6],
) -> Result<StaticState, CableError> {
    let props = properties(robot)?;
    if l0.len() != props.len() {
        return Err(CableError::InvalidArgument(format!(
            "expected {} unstretched lengths, found {}",
            props.len(),
            l0.len()
        )));
    }
    let geometry = Geometry::nominal(robot);
    let as_pose = |x: &[f64]| -> Pose { std::array::from_fn(|k| x[k]) };
    let at = |x: &[f64]| equilibrium(robot, &props, &geometry, as_pose(x), l0, applied);
    let step = |x: &[f64], _: &[CableState], r: &[f64; 6]| -> Result<Vec<f64>, CableError> {
        let mut j = DMatrix::zeros(6, 6);
        for d in 0..6 {
            let h = if d < 3 { 1e-6 } else { 1e-7 };
            let mut plus = x.to_vec();
            let mut minus = x.to_vec();
            plus[d] += h;
            minus[d] -= h;
            let (_, rp) = at(&plus)?;
            let (_, rm) = at(&minus)?;
            for k in 0..6 {
                j[(k, d)] = (rp[k] - rm[k]) / (2.0 * h);
            }
        }
        j.lu()
            .solve(&DVector::from_column_slice(r))
            .map(|s| s.iter().copied().collect())
            .ok_or_else(|| {
                CableError::NoConvergence(format!("singular stiffness at {:?}", as_pose(x)))
            })
    };
    let solved = damped_newton(
        start.to_vec(),
        threshold(robot, applied),
        &at,
        &step,
        &|_| true,
        &|residual| {
            CableError::NoConvergence(format!(
                "the forward geometrico-static problem did not converge from {start:?} (‖r‖ = {residual:.3e} N)"
            ))
        },
    )?;
    let pose = principal_angles(as_pose(&solved.unknowns));
    Ok(StaticState {
        pose,
        cables: solved.cables,
        residual: solved.residual,
        iterations: solved.iterations,
        stability: stability(pose, &|x| Ok(at(&x)?.1))?,
        moved_from_start: Some(pose_distance(start, pose)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::Interval;
    use crate::io::read_robot;

    fn cogiro(e_gpa: f64) -> Robot {
        let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/cogiro/robot.toml");
        let mut robot = read_robot(&path).unwrap();
        for c in &mut robot.cables {
            c.axial_stiffness = Some(Interval::point(e_gpa * 1e9 * 8.2051e-6));
        }
        robot
    }

    #[test]
    fn length_derivative_matches_finite_differences() {
        let robot = cogiro(100.0);
        let props = properties(&robot).unwrap();
        let geometry = Geometry::nominal(&robot);
        let pose = [0.3, -0.2, 2.0, 0.0, 0.0, 0.05];
        let state = inverse_geometrico_static(&robot, pose, [0.0; 6]).unwrap();
        let l0 = state.unstretched_lengths();
        let ik = inverse_kinematics(&geometry, pose);
        for i in 0..l0.len() {
            let qb = [0, 1, 2].map(|k| ik.attachment_points[i][k] - pose[k]);
            let analytic = length_derivative(&state.cables[i], qb);
            let h = 1e-7;
            let at = |dl: f64| {
                let mut l = l0.clone();
                l[i] += dl;
                equilibrium(&robot, &props, &geometry, pose, &l, [0.0; 6])
                    .unwrap()
                    .1
            };
            let (p, m) = (at(h), at(-h));
            for k in 0..6 {
                let fd = (p[k] - m[k]) / (2.0 * h);
                assert!(
                    (fd - analytic[k]).abs() <= 1e-4 * (analytic[k].abs() + 1.0),
                    "cable {i} row {k}: {} vs {fd}",
                    analytic[k]
                );
            }
        }
    }

    #[test]
    fn cogiro_inverse_then_forward_returns_the_pose() {
        // E = 100 GPa, near the home pose z ≈ 2 m.
        let robot = cogiro(100.0);
        let pose = [0.2, -0.1, 2.0, 0.0, 0.0, 0.0];
        let inverse = inverse_geometrico_static(&robot, pose, [0.0; 6]).unwrap();
        let weight = 91.058 * 9.81;
        assert!(inverse.residual <= 1e-9 * weight, "{}", inverse.residual);
        let g = Geometry::nominal(&robot);
        let ik = inverse_kinematics(&g, pose);
        for (c, chord) in inverse.cables.iter().zip(&ik.lengths) {
            // Heavy, elastic cables: slightly longer than the chord minus
            // their stretch; within a few centimetres of it.
            assert!((c.catenary.unstretched_length - chord).abs() < 0.05);
            assert!(c.catenary.tension(c.catenary.unstretched_length) > 0.0);
        }
        let start = [0.25, -0.05, 2.05, 0.01, -0.01, 0.02];
        let forward =
            forward_geometrico_static(&robot, &inverse.unstretched_lengths(), start, [0.0; 6])
                .unwrap();
        // Machine precision: forces of ~400 N summed over eight cables.
        assert!(forward.residual <= 1e-11 * weight, "{}", forward.residual);
        assert!(inverse.residual <= 1e-11 * weight, "{}", inverse.residual);
        for k in 0..6 {
            assert!(
                (forward.pose[k] - pose[k]).abs() < 1e-7,
                "{:?} vs {pose:?}",
                forward.pose
            );
        }
        // A hanging platform: stable (issue 12), about 7 cm from the start.
        assert_eq!(inverse.stability.stability, super::super::Stability::Stable);
        assert_eq!(forward.stability.stability, super::super::Stability::Stable);
        let [moved, turned] = forward.moved_from_start.unwrap();
        assert!((moved - 0.0866).abs() < 1e-3 && (turned - 0.0245).abs() < 1e-3);
    }

    #[test]
    fn six_cables_have_a_unique_inverse_solution() {
        let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/thesis6/robot.toml");
        let mut robot = read_robot(&path).unwrap();
        for c in &mut robot.cables {
            c.axial_stiffness = Some(Interval::point(1.2e6));
        }
        let pose = [
            0.52,
            0.46,
            -19.38,
            14.7f64.to_radians(),
            -3.9f64.to_radians(),
            0.5f64.to_radians(),
        ];
        let s = inverse_geometrico_static(&robot, pose, [0.0; 6]).unwrap();
        // The segment model's tensions are close to the catenary ones for
        // these taut cables.
        let seg = tension_distribution(&robot, pose, [0.0; 6], TensionMethod::LpSum);
        for (c, t) in s.cables.iter().zip(&seg.tensions) {
            let tb = c.catenary.tension(c.catenary.unstretched_length);
            assert!((tb - t).abs() < 0.05 * t + 5.0, "{tb} vs {t}");
            assert_eq!(c.status, CableRole::Taut);
        }
    }
}
