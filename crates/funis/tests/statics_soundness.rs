//! SEW pavings checked by sampling (issue 3, item 7): poses and parameter
//! values drawn from the tolerance boxes; in inside boxes a plain float LP
//! finds non-negative tensions, in outside boxes it does not. Zero exceptions.

mod common;

use common::{complete_paving, example, paving_sample, point_robot, Rng};
use funis::constraints::StaticEquilibrium;
use funis::interval::{IVec3, Interval, IntervalBox};
use funis::io::read_robot;
use funis::robot::Robot;
use funis::statics::{tension_distribution, TensionMethod};

/// One robot drawn from the tolerance boxes, with tensions only bounded below
/// by 0 (SEW).
fn sample(robot: &Robot, rng: &mut Rng) -> Robot {
    let mut r = point_robot(robot, rng);
    for c in &mut r.cables {
        c.tension_min = Some(Interval::ZERO);
        c.tension_max = None;
    }
    r
}

fn check(robot: &Robot, region: IntervalBox, eps: Vec<f64>, seed: u64) {
    let paving = complete_paving(&StaticEquilibrium::new(robot), region, eps);
    let mut rng = Rng(seed);
    for k in 0..10_000 {
        let r = sample(robot, &mut rng);
        let (region, pose, expected) = paving_sample(&paving, k, &mut rng);
        let d = tension_distribution(&r, pose, [0.0; 6], TensionMethod::LpSum);
        assert_eq!(
            d.feasible, expected,
            "box {region:?} at pose {pose:?}: {d:?}"
        );
    }
}

/// CoGiRo with tolerances on the measured geometry: ±5 mm on exit points,
/// ±2 mm on platform points, ±1 kg on the mass.
fn cogiro_with_tolerances() -> Robot {
    let mut robot = read_robot(&example("cogiro/robot.toml")).unwrap();
    for c in &mut robot.cables {
        c.exit_point = IVec3(
            c.exit_point
                .0
                .map(|x| Interval::new(x.lo() - 0.005, x.hi() + 0.005)),
        );
        c.platform_point = IVec3(
            c.platform_point
                .0
                .map(|x| Interval::new(x.lo() - 0.002, x.hi() + 0.002)),
        );
    }
    robot.platform.mass = Interval::new(90.0, 92.0);
    robot
}

/// CoGiRo's region: its frame and ±0.5° about each axis.
fn cogiro_region() -> IntervalBox {
    let d = 0.5f64.to_radians();
    IntervalBox::new(vec![
        Interval::new(-6.0, 6.0),
        Interval::new(-4.0, 4.0),
        Interval::new(1.0, 8.0),
        Interval::new(-d, d),
        Interval::new(-d, d),
        Interval::new(-d, d),
    ])
}

#[test]
fn sew_paving_of_cogiro_is_sound() {
    let robot = cogiro_with_tolerances();
    check(
        &robot,
        cogiro_region(),
        vec![0.25, 0.25, 0.25, 0.02, 0.02, 0.02],
        21,
    );
}

#[test]
fn secw_paving_of_cogiro_is_sound() {
    use funis::constraints::WrenchClosure;
    use funis::robot::Geometry;
    use funis::statics::{is_wrench_closure_f64, nominal_weight_wrench, wrench_matrix};
    let robot = cogiro_with_tolerances();
    let secw = WrenchClosure::static_equilibrium_closed(&robot);
    let paving = complete_paving(
        &secw,
        cogiro_region(),
        vec![0.25, 0.25, 0.25, 0.02, 0.02, 0.02],
    );
    let mut rng = Rng(23);
    for k in 0..10_000 {
        let r = sample(&robot, &mut rng);
        let (b, pose, expected) = paving_sample(&paving, k, &mut rng);
        let w = wrench_matrix(&Geometry::nominal(&r), pose);
        let m = w.ncols();
        let mut augmented = w.insert_column(m, 0.0);
        augmented.set_column(m, &nominal_weight_wrench(&r, pose));
        assert_eq!(
            is_wrench_closure_f64(&augmented),
            expected,
            "box {b:?} at {pose:?}"
        );
    }
}

#[test]
fn wcw_paving_of_ipanema2_is_sound() {
    use funis::constraints::WrenchClosure;
    use funis::robot::Geometry;
    use funis::statics::{is_wrench_closure_f64, wrench_matrix};
    let robot = read_robot(&example("ipanema2/robot.toml")).unwrap();
    let region = common::position_box((-4.0, 4.0), (-3.0, 3.0), (2.0, 4.0));
    let wcw = WrenchClosure::new(&robot);
    let paving = complete_paving(&wcw, region, vec![0.25, 0.25, 0.25, 1.0, 1.0, 1.0]);
    let g = Geometry::nominal(&robot);
    let mut rng = Rng(31);
    for k in 0..10_000 {
        let (b, p, expected) = paving_sample(&paving, k, &mut rng);
        let w = wrench_matrix(&g, p);
        assert_eq!(is_wrench_closure_f64(&w), expected, "box {b:?} at {p:?}");
    }
}

/// Whether tensions within the limits balance every vertex of the box
/// `±half` (per component) at `pose`, by plain float LPs.
fn balances_every_vertex(robot: &Robot, pose: [f64; 6], half: [f64; 6]) -> bool {
    (0..64u32).all(|signs| {
        let w = std::array::from_fn(|k| {
            if signs & (1 << k) != 0 {
                half[k]
            } else {
                -half[k]
            }
        });
        tension_distribution(robot, pose, w, TensionMethod::LpSum).feasible
    })
}

#[test]
fn wfw_paving_of_ipanema2_with_a_full_wrench_box_is_sound() {
    // Every component uncertain: 64 vertices, decided by Rohn's vertex
    // systems. Each sample needs 64 LPs.
    use funis::constraints::WrenchFeasible;
    let robot = read_robot(&example("ipanema2/robot.toml")).unwrap();
    let half = [10.0, 10.0, 10.0, 1.0, 1.0, 1.0];
    let wrench = half.map(|h| Interval::new(-h, h));
    let wfw = WrenchFeasible::new(&robot, wrench);
    // A slab across the border of the WFW (x from the centre to the frame).
    let region = common::position_box((0.0, 4.0), (-1.0, 1.0), (2.75, 3.25));
    let paving = complete_paving(&wfw, region, vec![0.25, 0.25, 0.25, 1.0, 1.0, 1.0]);
    let mut rng = Rng(43);
    for k in 0..10_000 {
        let (b, pose, expected) = paving_sample(&paving, k, &mut rng);
        assert_eq!(
            balances_every_vertex(&robot, pose, half),
            expected,
            "box {b:?} at pose {pose:?}"
        );
    }
}

#[test]
fn wfw_paving_of_ipanema2_is_sound() {
    use funis::constraints::WrenchFeasible;
    let robot = read_robot(&example("ipanema2/robot.toml")).unwrap();
    // Only f_z ∈ [−20, 20] N and m_x ∈ [−2, 2] N·m: four vertices.
    let mut wrench = [Interval::ZERO; 6];
    wrench[2] = Interval::new(-20.0, 20.0);
    wrench[3] = Interval::new(-2.0, 2.0);
    let wfw = WrenchFeasible::new(&robot, wrench);
    let region = common::position_box((-4.0, 4.0), (-3.0, 3.0), (2.5, 3.5));
    let paving = complete_paving(&wfw, region, vec![0.25, 0.25, 0.25, 1.0, 1.0, 1.0]);
    let vertices: Vec<[f64; 6]> = [(-20.0, -2.0), (-20.0, 2.0), (20.0, -2.0), (20.0, 2.0)]
        .iter()
        .map(|&(fz, mx)| [0.0, 0.0, fz, mx, 0.0, 0.0])
        .collect();
    let mut rng = Rng(41);
    for k in 0..10_000 {
        let (b, pose, expected) = paving_sample(&paving, k, &mut rng);
        let feasible = vertices
            .iter()
            .all(|v| tension_distribution(&robot, pose, *v, TensionMethod::LpSum).feasible);
        assert_eq!(feasible, expected, "box {b:?} at pose {pose:?}");
    }
}
