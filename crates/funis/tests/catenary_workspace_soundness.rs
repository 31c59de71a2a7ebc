//! SEW and WFW pavings with catenary cables (issue 4, item 6) checked by
//! sampling: at poses and parameter values drawn in inside boxes the exact
//! inverse geometrico-static solver finds an equilibrium within the limits;
//! in outside boxes it finds none within them. thesis6 has six cables, so
//! the equilibrium at a pose is unique and the solver's answer decides.

mod common;

use common::{example, point_robot, Rng};
use funis::cable::inverse_geometrico_static;
use funis::constraints::CatenaryWorkspace;
use funis::interval::{IVec3, Interval, IntervalBox};
use funis::io::read_robot;
use funis::robot::{CableModel, Robot};
use funis::solver::{pave, Constraint, PaveSettings, Problem};

/// thesis6 with catenary cables, tolerances reduced to ±1 mm on the points,
/// tensions within [50, 2000] N.
fn thesis6() -> Robot {
    let mut robot = read_robot(&example("thesis6/robot.toml")).unwrap();
    robot.cable_model = CableModel::Catenary;
    let narrow = |v: &IVec3| IVec3(v.0.map(|x| Interval::new(x.mid() - 0.001, x.mid() + 0.001)));
    for c in &mut robot.cables {
        c.exit_point = narrow(&c.exit_point);
        c.platform_point = narrow(&c.platform_point);
        c.tension_min = Some(Interval::point(50.0));
        c.tension_max = Some(Interval::point(2000.0));
    }
    robot
}

/// Whether the exact solver finds an equilibrium within the limits
/// (`with_floor`: tensions at B of at least tension_min too).
fn holds(robot: &Robot, pose: [f64; 6], applied: [f64; 6], with_floor: bool) -> bool {
    let Ok(state) = inverse_geometrico_static(robot, pose, applied) else {
        return false;
    };
    state.cables.iter().zip(&robot.cables).all(|(s, c)| {
        let l0 = s.catenary.unstretched_length;
        let tb = s.catenary.tension(l0);
        let floor = if with_floor {
            c.tension_min.unwrap().lo()
        } else {
            0.0
        };
        l0 <= c.length_max.hi() && floor <= tb && tb <= c.tension_max.unwrap().hi()
    })
}

/// Paves `region` and checks 1000 poses and parameter values drawn in its
/// inside boxes and 1000 in its outside ones; returns the counts of both.
fn check_region(
    robot: &Robot,
    constraint: &dyn Constraint,
    region: IntervalBox,
    applied: [f64; 6],
    with_floor: bool,
    seed: u64,
) -> (usize, usize) {
    let paving = pave(
        &Problem::new(vec![constraint]),
        &PaveSettings::new(vec![0.02; 6]),
        region,
        &mut |_| true,
    );
    println!("{}: {:?}", constraint.name(), paving.counts());
    let mut rng = Rng(seed);
    let kinds: [(&[IntervalBox], bool); 2] = [
        (&paving.inside, true),
        (
            &paving
                .outside
                .iter()
                .map(|o| o.region.clone())
                .collect::<Vec<_>>(),
            false,
        ),
    ];
    for (boxes, inside) in kinds {
        for _ in 0..if boxes.is_empty() { 0 } else { 1000 } {
            let b = &boxes[rng.index(boxes.len())];
            let p = rng.in_box(b);
            let pose: [f64; 6] = std::array::from_fn(|k| p[k]);
            let r = point_robot(robot, &mut rng);
            assert_eq!(
                holds(&r, pose, applied, with_floor),
                inside,
                "box {b:?} at pose {pose:?}"
            );
        }
    }
    (paving.inside.len(), paving.outside.len())
}

/// Positions around a pose where the segment tensions are all above 150 N
/// (at its orientation), and positions 1 m below the exit points, where the
/// cables are nearly horizontal and would need more than 2 kN.
fn regions() -> [IntervalBox; 2] {
    let orientation = [0.011, 0.126, -0.003].map(Interval::point);
    let region = |x: (f64, f64), y: (f64, f64), z: (f64, f64)| {
        let mut sides = vec![
            Interval::new(x.0, x.1),
            Interval::new(y.0, y.1),
            Interval::new(z.0, z.1),
        ];
        sides.extend(orientation);
        IntervalBox::new(sides)
    };
    [
        region((-1.428, -0.828), (-0.254, 0.346), (-22.298, -21.698)),
        region((-0.5, 0.5), (-0.5, 0.5), (-1.6, -0.8)),
    ]
}

fn check(robot: &Robot, constraint: &dyn Constraint, applied: [f64; 6], with_floor: bool) {
    let [a, b] = regions();
    let (inside, _) = check_region(robot, constraint, a, applied, with_floor, 1);
    let (_, outside) = check_region(robot, constraint, b, applied, with_floor, 2);
    assert!(
        inside > 0 && outside > 0,
        "{inside} inside, {outside} outside boxes"
    );
}

#[test]
fn catenary_sew_paving_of_thesis6_is_sound() {
    let robot = thesis6();
    check(
        &robot,
        &CatenaryWorkspace::static_equilibrium(&robot),
        [0.0; 6],
        false,
    );
}

#[test]
fn catenary_wfw_paving_of_thesis6_is_sound() {
    let robot = thesis6();
    // A 10 N horizontal force in x, known exactly (the sampled pose checks it).
    let wrench = [10.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let constraint = CatenaryWorkspace::wrench_feasible(&robot, wrench.map(Interval::point));
    check(&robot, &constraint, wrench, true);
}

/// CoGiRo (eight cables, E uncertain): the exact solver's equilibrium (one
/// of many) must be within the limits at poses of inside boxes.
#[test]
fn catenary_sew_paving_of_cogiro_is_sound() {
    let mut robot = read_robot(&example("cogiro/robot.toml")).unwrap();
    robot.cable_model = CableModel::Catenary;
    let d = 0.5f64.to_radians();
    let region = IntervalBox::new(vec![
        Interval::new(-1.0, 1.0),
        Interval::new(-1.0, 1.0),
        Interval::new(1.5, 2.5),
        Interval::new(-d, d),
        Interval::new(-d, d),
        Interval::new(-d, d),
    ]);
    let constraint = CatenaryWorkspace::static_equilibrium(&robot);
    let (inside, _) = check_region(&robot, &constraint, region, [0.0; 6], false, 3);
    assert!(inside > 0);
}
