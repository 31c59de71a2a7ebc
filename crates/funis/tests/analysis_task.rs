//! The analysis of a task whose box has more dimensions than the pose
//! (issue 13): the pose constraints read the first six, the analysis bisects
//! them all; with a dummy seventh dimension of width ε it decides the same
//! boxes as the six-dimensional task.

mod common;

use common::example;
use funis::analysis::{analyze, Task};
use funis::constraints::ConstraintSpec;
use funis::interval::{Interval, IntervalBox};
use funis::io::read_robot;
use funis::solver::PaveSettings;

#[test]
fn a_box_with_an_extra_dimension_is_analysed() {
    let robot = read_robot(&example("point_mass/robot.toml")).unwrap();
    let pose = common::position_box((-1.0, 5.0), (-1.0, 4.0), (-2.0, 3.0));
    let constraints = vec![ConstraintSpec::CableLength];
    let six = Task {
        robot: robot.clone(),
        region: pose.clone(),
        constraints: constraints.clone(),
    };
    let mut extended = pose.0.clone();
    extended.push(Interval::new(0.0, 1.0));
    let seven = Task {
        robot,
        region: IntervalBox::new(extended),
        constraints,
    };
    let mut s6 = PaveSettings::new(vec![0.1, 0.1, 0.1, 1.0, 1.0, 1.0]);
    s6.batch_size = 64;
    let mut s7 = s6.clone();
    s7.eps.push(1.0);
    let a6 = analyze(&six, &s6, None, &mut |_| true).unwrap();
    let a7 = analyze(&seven, &s7, None, &mut |_| true).unwrap();
    assert_eq!(a6.verdict, a7.verdict);
    assert_eq!(a6.paving.counts(), a7.paving.counts());
    let project = |b: &IntervalBox| b.0[..6].to_vec();
    let inside6: Vec<_> = a6.paving.inside.iter().map(project).collect();
    let inside7: Vec<_> = a7.paving.inside.iter().map(project).collect();
    assert_eq!(inside6, inside7);
    assert!(a7
        .paving
        .inside
        .iter()
        .all(|b| b.0[6] == Interval::new(0.0, 1.0)));
    // ε must have one entry per dimension.
    assert!(analyze(&seven, &s6, None, &mut |_| true).is_err());
}
