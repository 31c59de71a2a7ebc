//! Helpers shared by the scenario tests: example files, a seeded random
//! generator, and plain-float evaluation of the workspace constraints.
#![allow(dead_code)]

pub mod meshes;

use funis::interval::{rotation_matrix_f64, Interval, IntervalBox};
use funis::robot::Robot;
use funis::solver::{pave, Constraint, PaveSettings, Paving, Problem, Status};
use std::path::PathBuf;

/// Path of a file of the repository's `examples/` folder.
pub fn example(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(path)
}

/// xorshift64*: a small seeded generator (tests must be reproducible).
pub struct Rng(pub u64);

impl Rng {
    pub fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A uniform point of the interval.
    pub fn in_interval(&mut self, x: Interval) -> f64 {
        (x.lo() + self.next_f64() * (x.hi() - x.lo())).clamp(x.lo(), x.hi())
    }

    pub fn in_box(&mut self, b: &IntervalBox) -> Vec<f64> {
        b.0.iter().map(|x| self.in_interval(*x)).collect()
    }

    pub fn index(&mut self, n: usize) -> usize {
        ((self.next_f64() * n as f64) as usize).min(n - 1)
    }
}

/// One robot drawn from its tolerance boxes: per cable A, B, ρ_min, ρ_max.
pub struct SampledRobot {
    pub cables: Vec<([f64; 3], [f64; 3], f64, f64)>,
}

pub fn sample_robot(robot: &Robot, rng: &mut Rng) -> SampledRobot {
    let mut p = |v: &funis::interval::IVec3| {
        [
            rng.in_interval(v[0]),
            rng.in_interval(v[1]),
            rng.in_interval(v[2]),
        ]
    };
    let cables = robot
        .cables
        .iter()
        .map(|c| {
            let a = p(&c.exit_point);
            let b = p(&c.platform_point);
            (a, b, 0.0, 0.0)
        })
        .collect::<Vec<_>>();
    let cables = cables
        .into_iter()
        .zip(&robot.cables)
        .map(|((a, b, _, _), c)| {
            (
                a,
                b,
                rng.in_interval(c.length_min),
                rng.in_interval(c.length_max),
            )
        })
        .collect();
    SampledRobot { cables }
}

/// The robot with every uncertain parameter replaced by a value drawn in its
/// interval (the limits excepted).
pub fn point_robot(robot: &Robot, rng: &mut Rng) -> Robot {
    let mut r = robot.clone();
    let mut point = |x: Interval| Interval::point(rng.in_interval(x));
    for c in &mut r.cables {
        c.exit_point = funis::interval::IVec3(c.exit_point.0.map(&mut point));
        c.platform_point = funis::interval::IVec3(c.platform_point.0.map(&mut point));
        c.linear_mass = c.linear_mass.map(&mut point);
        c.axial_stiffness = c.axial_stiffness.map(&mut point);
    }
    r.platform.centre_of_mass = funis::interval::IVec3(r.platform.centre_of_mass.0.map(&mut point));
    r.platform.mass = point(r.platform.mass);
    r.gravity = funis::interval::IVec3(r.gravity.0.map(&mut point));
    r
}

/// The world positions of platform-frame points at a float pose.
pub fn to_world(pose: &[f64], points: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let r = rotation_matrix_f64([pose[3], pose[4], pose[5]]);
    points
        .iter()
        .map(|b| [0, 1, 2].map(|i| pose[i] + r[i][0] * b[0] + r[i][1] * b[1] + r[i][2] * b[2]))
        .collect()
}

/// Chord vectors B_i − A_i at a float pose.
pub fn chords(robot: &SampledRobot, pose: &[f64]) -> Vec<[f64; 3]> {
    let b: Vec<[f64; 3]> = robot.cables.iter().map(|c| c.1).collect();
    to_world(pose, &b)
        .iter()
        .zip(&robot.cables)
        .map(|(w, (a, _, _, _))| [0, 1, 2].map(|i| w[i] - a[i]))
        .collect()
}

/// A complete exhaustive paving of one constraint, with boxes of both kinds
/// (so that the sampling checks both).
pub fn complete_paving(constraint: &dyn Constraint, region: IntervalBox, eps: Vec<f64>) -> Paving {
    let paving = pave(
        &Problem::new(vec![constraint]),
        &PaveSettings::new(eps),
        region,
        &mut |_| true,
    );
    assert_eq!(paving.status, Status::Complete);
    assert!(
        !paving.inside.is_empty() && !paving.outside.is_empty(),
        "{:?}",
        paving.counts()
    );
    paving
}

/// The `k`-th sample of a paving's check: a pose drawn in a random inside box
/// for even `k`, in a random outside box for odd `k`; returns the box, the
/// pose and whether the box is inside.
pub fn paving_sample<'a>(
    paving: &'a Paving,
    k: usize,
    rng: &mut Rng,
) -> (&'a IntervalBox, [f64; 6], bool) {
    let inside = k % 2 == 0;
    let b = if inside {
        &paving.inside[rng.index(paving.inside.len())]
    } else {
        &paving.outside[rng.index(paving.outside.len())].region
    };
    let p = rng.in_box(b);
    (b, std::array::from_fn(|i| p[i]), inside)
}

/// The geometric workspace constraint in plain floats.
pub fn cable_length_holds(robot: &SampledRobot, pose: &[f64]) -> bool {
    chords(robot, pose)
        .iter()
        .zip(&robot.cables)
        .all(|(c, (_, _, lo, hi))| {
            let l = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            *lo <= l && l <= *hi
        })
}

/// The inclination constraint in plain floats (angle from +z of B→A).
pub fn inclination_holds(robot: &SampledRobot, pose: &[f64], min: f64, max: f64) -> bool {
    chords(robot, pose).iter().all(|c| {
        let l = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        let angle = (-c[2] / l).acos();
        min <= angle && angle <= max
    })
}

/// A pose box of positions `[lo, hi]³` (m) at the fixed orientation 0.
pub fn position_box(x: (f64, f64), y: (f64, f64), z: (f64, f64)) -> IntervalBox {
    IntervalBox::new(vec![
        Interval::new(x.0, x.1),
        Interval::new(y.0, y.1),
        Interval::new(z.0, z.1),
        Interval::ZERO,
        Interval::ZERO,
        Interval::ZERO,
    ])
}

/// Whether the exact equilibrium `state` of `robot` is operated within the
/// robot's limits (each L0 ≤ length_max, each tension at B within
/// [tension_min, tension_max]): what the enclosures over boxes assume.
pub fn within_limits(state: &funis::cable::StaticState, robot: &Robot) -> bool {
    state.cables.iter().zip(&robot.cables).all(|(s, c)| {
        let l0 = s.catenary.unstretched_length;
        let tb = s.catenary.tension(l0);
        l0 <= c.length_max.hi()
            && c.tension_max.is_none_or(|t| tb <= t.hi())
            && c.tension_min.is_none_or(|t| tb >= t.lo())
    })
}
