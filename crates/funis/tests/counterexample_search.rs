//! The counterexample search (issue 14, item 2): its robots lie within the
//! tolerances and its poses in the boxes searched, its answer does not depend
//! on the number of threads, and a robot whose tolerances hold everywhere
//! yields none.

mod common;

use common::example;
use funis::analysis::{find_counterexample, Task};
use funis::interval::{IVec3, Interval};
use funis::job::read_job;
use funis::robot::Robot;

fn within(x: Interval, nominal: Interval) -> bool {
    x.lo() == x.hi() && nominal.lo() <= x.lo() && x.hi() <= nominal.hi()
}

fn within3(x: &IVec3, nominal: &IVec3) -> bool {
    x.0.iter().zip(&nominal.0).all(|(a, b)| within(*a, *b))
}

fn robot_within(r: &Robot, nominal: &Robot) -> bool {
    let opt = |a: Option<Interval>, b: Option<Interval>| match (a, b) {
        (Some(a), Some(b)) => within(a, b),
        (a, b) => a.is_none() && b.is_none(),
    };
    within(r.platform.mass, nominal.platform.mass)
        && within3(&r.platform.centre_of_mass, &nominal.platform.centre_of_mass)
        && within3(&r.gravity, &nominal.gravity)
        && r.cables.iter().zip(&nominal.cables).all(|(c, n)| {
            within3(&c.exit_point, &n.exit_point)
                && within3(&c.platform_point, &n.platform_point)
                && opt(c.linear_mass, n.linear_mass)
                && opt(c.axial_stiffness, n.axial_stiffness)
                && opt(c.diameter, n.diameter)
                && c.length_max == n.length_max
        })
}

fn in_threads<T: Send>(n: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn the_thesis6_tolerances_yield_a_counterexample() {
    let job = read_job(&example("thesis6/sew_tolerances.toml")).unwrap();
    let task: &Task = &job.task;
    let halves = task.region.bisect(0);
    let boxes = [&halves.0, &halves.1];
    let one = in_threads(1, || find_counterexample(task, &boxes, 256).unwrap());
    let two = in_threads(2, || find_counterexample(task, &boxes, 256).unwrap());
    assert_eq!(one, two);
    let ce = one.expect("a robot within ±25 mm fails SEW");
    assert!(robot_within(&ce.robot, &task.robot));
    assert!(ce
        .pose
        .iter()
        .zip(&task.region.0)
        .all(|(x, r)| r.lo() <= *x && *x <= r.hi()));
    // No candidates, no search.
    assert_eq!(find_counterexample(task, &boxes, 0).unwrap(), None);
}

#[test]
fn a_valid_task_has_none() {
    // CoGiRo's SEW job is valid: no robot within its tolerances fails.
    let job = read_job(&example("cogiro/sew.toml")).unwrap();
    let boxes = [&job.task.region];
    assert_eq!(find_counterexample(&job.task, &boxes, 64).unwrap(), None);
}
