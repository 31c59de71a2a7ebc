//! Every paving checked by sampling (issue 2, item 9): poses *and* parameter
//! values drawn from the tolerance boxes; in inside boxes the float constraint
//! holds, in outside boxes it fails — zero exceptions.

mod common;

use common::{
    cable_length_holds, example, inclination_holds, paving_sample, position_box, sample_robot, Rng,
};
use funis::constraints::{CableLength, Inclination};
use funis::interval::{Interval, IntervalBox};
use funis::io::read_robot;
use funis::robot::Robot;
use funis::solver::{pave, Constraint, PaveSettings, Paving, Problem, Status};

const SAMPLES: usize = 10_000;

fn deg(x: f64) -> f64 {
    x.to_radians()
}

fn check(
    robot: &Robot,
    paving: &Paving,
    holds: &dyn Fn(&common::SampledRobot, &[f64]) -> bool,
    seed: u64,
) -> (usize, usize) {
    let mut rng = Rng(seed);
    let (mut inside_checked, mut outside_checked) = (0, 0);
    assert!(
        !paving.inside.is_empty() && !paving.outside.is_empty(),
        "the scenario must have both kinds of boxes"
    );
    for k in 0..SAMPLES {
        let robot_sample = sample_robot(robot, &mut rng);
        let (b, pose, inside) = paving_sample(paving, k, &mut rng);
        let kind = if inside { "inside" } else { "outside" };
        assert_eq!(
            holds(&robot_sample, &pose),
            inside,
            "{kind} box {b:?} at pose {pose:?}"
        );
        if inside {
            inside_checked += 1;
        } else {
            outside_checked += 1;
        }
    }
    (inside_checked, outside_checked)
}

fn run(constraint: &dyn Constraint, region: IntervalBox, eps: Vec<f64>) -> Paving {
    let problem = Problem::new(vec![constraint]);
    let paving = pave(&problem, &PaveSettings::new(eps), region, &mut |_| true);
    assert_eq!(paving.status, Status::Complete);
    let v = paving.volumes();
    assert!(
        (v.inside + v.outside + v.undetermined - v.total).abs() < 1e-9 * v.total,
        "volumes partition the box: {v:?}"
    );
    paving
}

fn thesis6_with_limits(min: f64, max: f64) -> Robot {
    let mut robot = read_robot(&example("thesis6/robot.toml")).unwrap();
    for c in &mut robot.cables {
        c.length_min = Interval::point(min);
        c.length_max = Interval::new(max - 0.01, max + 0.01);
    }
    robot
}

fn thesis6_region() -> IntervalBox {
    IntervalBox::new(vec![
        Interval::new(-3.0, 3.0),
        Interval::new(-2.0, -0.5),
        Interval::new(-24.0, -18.0),
        Interval::new(deg(-1.0), deg(16.0)),
        Interval::new(deg(-11.0), deg(11.0)),
        Interval::new(deg(-1.0), deg(11.0)),
    ])
}

#[test]
fn cable_length_paving_of_thesis6_is_sound() {
    let robot = thesis6_with_limits(21.0, 26.0);
    let paving = run(
        &CableLength::new(&robot),
        thesis6_region(),
        vec![0.4, 0.4, 0.4, deg(6.0), deg(6.0), deg(6.0)],
    );
    let (i, o) = check(&robot, &paving, &cable_length_holds, 1);
    assert_eq!(i + o, SAMPLES);
}

#[test]
fn inclination_paving_of_thesis6_is_sound() {
    let robot = thesis6_with_limits(0.0, 100.0);
    let (min, max) = (Interval::point(deg(5.0)), Interval::point(deg(35.0)));
    let paving = run(
        &Inclination::new(&robot, min, max),
        thesis6_region(),
        vec![0.4, 0.4, 0.4, deg(6.0), deg(6.0), deg(6.0)],
    );
    check(
        &robot,
        &paving,
        &|r, p| inclination_holds(r, p, deg(5.0), deg(35.0)),
        2,
    );
}

#[test]
fn point_mass_paving_with_contraction_is_sound() {
    let robot = read_robot(&example("point_mass/robot.toml")).unwrap();
    let region = position_box((-1.0, 5.0), (-1.0, 4.0), (-2.0, 3.0));
    let paving = run(
        &CableLength::new(&robot),
        region,
        vec![0.05, 0.05, 0.05, 1.0, 1.0, 1.0],
    );
    check(&robot, &paving, &cable_length_holds, 3);
}

#[test]
fn conjunction_paving_is_sound() {
    let robot = thesis6_with_limits(21.0, 26.5);
    let gw = CableLength::new(&robot);
    let incl = Inclination::new(&robot, Interval::ZERO, Interval::point(deg(38.0)));
    let problem = Problem::new(vec![&gw, &incl]);
    let eps = vec![0.4, 0.4, 0.4, deg(6.0), deg(6.0), deg(6.0)];
    let paving = pave(
        &problem,
        &PaveSettings::new(eps),
        thesis6_region(),
        &mut |_| true,
    );
    let mut rng = Rng(4);
    for _ in 0..SAMPLES / 2 {
        let r = sample_robot(&robot, &mut rng);
        let b = &paving.inside[rng.index(paving.inside.len())];
        let pose = rng.in_box(b);
        assert!(cable_length_holds(&r, &pose) && inclination_holds(&r, &pose, 0.0, deg(38.0)));
        let o = &paving.outside[rng.index(paving.outside.len())];
        let pose = rng.in_box(&o.region);
        let holds = if o.constraint == 0 {
            cable_length_holds(&r, &pose)
        } else {
            inclination_holds(&r, &pose, 0.0, deg(38.0))
        };
        assert!(
            !holds,
            "outside box of constraint {} holds at {pose:?}",
            o.constraint
        );
    }
}

#[test]
fn shaving_and_minimal_measure_pavings_are_sound() {
    use funis::solver::Measure;
    let robot = read_robot(&example("point_mass/robot.toml")).unwrap();
    let incl = Inclination::new(&robot, Interval::ZERO, Interval::point(deg(50.0)));
    let region = position_box((-1.0, 5.0), (-1.0, 4.0), (-1.0, 2.9));
    for (slices, measure) in [(4, Measure::Normal), (0, Measure::Minimal)] {
        let mut s = PaveSettings::new(vec![0.05, 0.05, 0.05, 1.0, 1.0, 1.0]);
        s.shaving_slices = slices;
        s.measure = measure;
        let problem = Problem::new(vec![&incl]);
        let paving = pave(&problem, &s, region.clone(), &mut |_| true);
        assert_eq!(paving.status, Status::Complete);
        let v = paving.volumes();
        assert!(
            (v.inside + v.outside + v.undetermined - v.total).abs() < 1e-9 * v.total,
            "{v:?}"
        );
        check(
            &robot,
            &paving,
            &|r, p| inclination_holds(r, p, 0.0, deg(50.0)),
            5 + u64::from(slices),
        );
    }
}
