//! Wrench matrices of segment cables (thesis 5.2, SPEC 6.1): point-wise and
//! enclosed over pose boxes.
//!
//! Cable i pulls the platform at B_i toward A_i with tension τ_i ≥ 0 along the
//! unit vector `u_i = (A_i − B_i)/‖A_i − B_i‖`. Its wrench on the platform,
//! with moments about the platform frame's origin Q, is `τ_i·[u_i; QB_i × u_i]`
//! (world frame, QB_i = R·b_i). The columns form the wrench matrix W =
//! J^{-T}(X), and the platform is in equilibrium under an external wrench
//! `w_ext` (N, N·m) when `W·τ + w_ext = 0`.
//!
//! The *star* form divides each column by the chord length (thesis eq. 3.42:
//! `T_i = τ_i / ‖A_iB_i‖`): its columns `[A_i − B_i; QB_i × (A_i − Q)]` are
//! polynomial in the pose (no division, no square root), which keeps interval
//! enclosures over pose boxes tight.

use crate::interval::{IVec3, Interval};
use crate::robot::{inverse_kinematics, Geometry, Pose, Robot};
use crate::robot::{orientation, position};
use nalgebra::{DMatrix, Vector6};

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Cross product of interval 3-vectors (natural evaluation).
pub(crate) fn icross(a: &IVec3, b: &IVec3) -> IVec3 {
    IVec3([
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ])
}

/// `y · v` for a float 6-vector `y` (a certificate) and an interval 6-vector
/// `v` (a column or right-hand side enclosure), in interval arithmetic.
pub(crate) fn certificate_dot(y: &[f64], v: &[Interval]) -> Interval {
    y.iter()
        .zip(v)
        .fold(Interval::ZERO, |acc, (&yk, vk)| acc + vk.scale(yk))
}

/// The wrench matrix W (6 × m, N and N·m per N of tension) at a float pose:
/// column i is `[u_i; QB_i × u_i]`, world frame, moments about Q.
///
/// # Example
///
/// ```
/// use funis::robot::Geometry;
/// use funis::statics::wrench_matrix;
/// let g = Geometry { exit_points: vec![[0.0, 0.0, 10.0]], platform_points: vec![[0.0, 0.0, 0.0]] };
/// let w = wrench_matrix(&g, [0.0; 6]);
/// assert_eq!(w[(2, 0)], 1.0);
/// ```
#[must_use]
pub fn wrench_matrix(g: &Geometry, pose: Pose) -> DMatrix<f64> {
    let ik = inverse_kinematics(g, pose);
    let m = g.exit_points.len();
    let mut w = DMatrix::zeros(6, m);
    for i in 0..m {
        let u = ik.unit_vectors[i];
        let qb = [0, 1, 2].map(|k| ik.attachment_points[i][k] - pose[k]);
        let moment = cross(qb, u);
        for k in 0..3 {
            w[(k, i)] = u[k];
            w[(k + 3, i)] = moment[k];
        }
    }
    w
}

/// The wrench (N, N·m about Q, world frame) of the platform's weight at a
/// float pose, for a mass (kg), centre of mass (platform frame, m) and gravity
/// (m/s², world frame).
#[must_use]
pub fn weight_wrench(
    mass: f64,
    centre_of_mass: [f64; 3],
    gravity: [f64; 3],
    pose: Pose,
) -> Vector6<f64> {
    let r = crate::interval::rotation_matrix_f64([pose[3], pose[4], pose[5]]);
    let qg = [0, 1, 2].map(|i| {
        r[i][0] * centre_of_mass[0] + r[i][1] * centre_of_mass[1] + r[i][2] * centre_of_mass[2]
    });
    let f = gravity.map(|g| mass * g);
    let m = cross(qg, f);
    Vector6::new(f[0], f[1], f[2], m[0], m[1], m[2])
}

/// The nominal weight wrench of `robot`'s platform (midpoints of its mass,
/// centre of mass and gravity) at a float pose.
#[must_use]
pub fn nominal_weight_wrench(robot: &Robot, pose: Pose) -> Vector6<f64> {
    let p = &robot.platform;
    weight_wrench(
        p.mass.mid(),
        p.centre_of_mass.mid(),
        robot.gravity.mid(),
        pose,
    )
}

/// Enclosure of the star wrench matrix over a pose box and every tolerance:
/// one `[f_x, f_y, f_z, m_x, m_y, m_z]` column per cable, column i being
/// `[A_i − B_i; QB_i × (A_i − Q)]` (m and m², world frame). The force part has
/// each of Q and A_i once and `R·b_i` enclosed tightly
/// ([`crate::interval::RotationBox`]).
#[must_use]
pub fn star_wrench_matrix(robot: &Robot, region: &[Interval]) -> Vec<[Interval; 6]> {
    let rotations = orientation(region);
    let q = position(region);
    robot
        .cables
        .iter()
        .map(|c| star_column(&c.exit_point, q, &rotations.rotate(&c.platform_point)))
        .collect()
}

/// The star column `[A − Q − QB; QB × (A − Q)]` of a cable of exit point
/// `a`, for the position box `q` and the rotated attachment point `qb`
/// (a column of [`star_wrench_matrix`]).
pub(crate) fn star_column(a: &IVec3, q: IVec3, qb: &IVec3) -> [Interval; 6] {
    let aq = *a - q;
    let force = aq - *qb;
    let moment = icross(qb, &aq);
    [
        force[0], force[1], force[2], moment[0], moment[1], moment[2],
    ]
}

/// The star wrench matrix (as [`star_wrench_matrix`]) at a float pose, every
/// tolerance at its midpoint: a float guide, in floats.
pub(crate) fn nominal_star_matrix(robot: &Robot, pose: &Pose) -> DMatrix<f64> {
    let r = crate::interval::rotation_matrix_f64([pose[3], pose[4], pose[5]]);
    let mut w = DMatrix::zeros(6, robot.cables.len());
    for (i, c) in robot.cables.iter().enumerate() {
        let b = c.platform_point.mid();
        let qb = [0, 1, 2].map(|k| r[k][0] * b[0] + r[k][1] * b[1] + r[k][2] * b[2]);
        let a = c.exit_point.mid();
        let aq = [0, 1, 2].map(|k| a[k] - pose[k]);
        let moment = cross(qb, aq);
        for k in 0..3 {
            w[(k, i)] = aq[k] - qb[k];
            w[(k + 3, i)] = moment[k];
        }
    }
    w
}

/// Enclosure of the length `ρ_i = ‖A_iB_i‖` of a star column (the norm of
/// its force part `A_i − B_i`).
pub(crate) fn column_length(c: &[Interval; 6]) -> Interval {
    (c[0].sqr() + c[1].sqr() + c[2].sqr()).sqrt()
}

/// Every platform point is exactly the platform's origin (a point mass): the
/// moments `QB_i × (A_i − Q)` of the cables are zero for every pose, so the
/// moment rows of the wrench matrix are (their enclosures, rounded outward,
/// are not exactly zero: the geometry says it).
#[must_use]
pub fn is_point_mass(robot: &Robot) -> bool {
    robot
        .cables
        .iter()
        .all(|c| c.platform_point.0.iter().all(|x| *x == Interval::ZERO))
}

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
pub(crate) struct BoxStatics {
    pub columns: Vec<[Interval; 6]>,
    pub weight: [Interval; 6],
    pub mid: DMatrix<f64>,
}

impl BoxStatics {
    pub(crate) fn new(robot: &Robot, region: &[Interval]) -> BoxStatics {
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

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::io::read_robot;
    use proptest::prelude::*;

    fn robot(name: &str) -> Robot {
        let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join(format!("../../examples/{name}/robot.toml"));
        read_robot(&path).unwrap()
    }

    /// The float star matrix at a pose lies in the enclosure at that pose.
    #[test]
    fn nominal_star_matrix_is_within_the_enclosure() {
        for name in ["thesis6", "cogiro", "ipanema2"] {
            let robot = robot(name);
            let pose = [0.3, -0.2, 1.5, 0.05, -0.1, 0.2];
            let w = nominal_star_matrix(&robot, &pose);
            let c = star_wrench_matrix(&robot, &pose.map(Interval::point));
            for (i, column) in c.iter().enumerate() {
                for k in 0..6 {
                    assert!(column[k].contains(w[(k, i)]), "{name} {k} {i}");
                }
            }
        }
    }

    proptest! {
        /// The star matrix of any sampled pose and geometry lies in the enclosure.
        #[test]
        fn star_matrix_encloses_sampled_points(c in prop::array::uniform6(-0.5f64..0.5), w in prop::array::uniform6(0.0f64..0.2),
                                                 t in prop::array::uniform6(0.0f64..=1.0), s in prop::array::uniform3(0.0f64..=1.0)) {
            // thesis6 has tolerances on every exit and platform point.
            let robot = robot("thesis6");
            let centre = [c[0] * 6.0, -1.25 + c[1] * 2.0, -21.0 + c[2] * 4.0, c[3], c[4], c[5]];
            let region: Vec<Interval> = (0..6).map(|k| Interval::new(centre[k] - w[k], centre[k] + w[k])).collect();
            let enclosure = star_wrench_matrix(&robot, &region);
            let pose: Pose = std::array::from_fn(|k| (region[k].lo() + t[k] * (region[k].hi() - region[k].lo())).clamp(region[k].lo(), region[k].hi()));
            let mut state = s[0] + 0.5 * s[1] + 0.25 * s[2];
            let g = Geometry::pick(&robot, &mut |x| {
                state = (state * 997.0 + 0.123).fract();
                (x.lo() + state * (x.hi() - x.lo())).clamp(x.lo(), x.hi())
            });
            let ik = inverse_kinematics(&g, pose);
            for i in 0..robot.n_cables() {
                let qb = [0, 1, 2].map(|k| ik.attachment_points[i][k] - pose[k]);
                let aq = [0, 1, 2].map(|k| g.exit_points[i][k] - pose[k]);
                let force = [0, 1, 2].map(|k| -ik.chords[i][k]);
                let moment = cross(qb, aq);
                for k in 0..3 {
                    let slack = 1e-12;
                    prop_assert!(enclosure[i][k].lo() - slack <= force[k] && force[k] <= enclosure[i][k].hi() + slack);
                    prop_assert!(enclosure[i][k + 3].lo() - slack <= moment[k] && moment[k] <= enclosure[i][k + 3].hi() + slack);
                }
            }
        }
    }

    #[test]
    fn star_columns_are_unit_columns_times_length() {
        let robot = robot("ipanema2");
        let g = Geometry::nominal(&robot);
        let pose = [0.3, -0.2, 3.1, 0.05, -0.02, 0.1];
        let w = wrench_matrix(&g, pose);
        let region: Vec<Interval> = pose.iter().map(|&x| Interval::point(x)).collect();
        let star = star_wrench_matrix(&robot, &region);
        let ik = inverse_kinematics(&g, pose);
        for i in 0..robot.n_cables() {
            for k in 0..6 {
                let v = w[(k, i)] * ik.lengths[i];
                assert!(
                    (star[i][k].mid() - v).abs() < 1e-9,
                    "cable {i} row {k}: {} vs {v}",
                    star[i][k]
                );
            }
        }
    }
    proptest! {
        /// The weight's wrench at sampled poses, masses and centres of mass
        /// lies in the enclosure over the box.
        #[test]
        fn weight_wrench_encloses_sampled_points(c in prop::array::uniform6(-0.5f64..0.5), w in prop::array::uniform6(0.0f64..0.3),
                                                 t in prop::array::uniform6(0.0f64..=1.0), s in prop::array::uniform4(0.0f64..=1.0)) {
            let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/cogiro/robot.toml");
            let mut robot = crate::io::read_robot(&path).unwrap();
            robot.platform.mass = Interval::new(90.0, 92.0);
            robot.platform.centre_of_mass = IVec3(robot.platform.centre_of_mass.0.map(|x| Interval::new(x.lo() - 0.01, x.hi() + 0.01)));
            let region: Vec<Interval> = (0..6).map(|k| Interval::new(c[k] - w[k], c[k] + w[k])).collect();
            let enclosure = weight_wrench_enclosure(&robot, &region);
            let pick = |x: Interval, f: f64| (x.lo() + f * (x.hi() - x.lo())).clamp(x.lo(), x.hi());
            let pose: [f64; 6] = std::array::from_fn(|k| pick(region[k], t[k]));
            let com = [0, 1, 2].map(|k| pick(robot.platform.centre_of_mass[k], s[k]));
            let mass = pick(robot.platform.mass, s[3]);
            let exact = weight_wrench(mass, com, robot.gravity.mid(), pose);
            for k in 0..6 {
                let slack = 1e-9;
                prop_assert!(enclosure[k].lo() - slack <= exact[k] && exact[k] <= enclosure[k].hi() + slack, "{k}: {} vs {}", enclosure[k], exact[k]);
            }
        }
    }
}
