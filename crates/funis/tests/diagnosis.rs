//! Issue 19 item 3: an undetermined analysis says which constraint left the
//! most volume open, at what box size, and what would likely decide it: the
//! tolerances, for thesis6's SEW with the thesis's own (known not
//! certifiable).

mod common;

use common::example;
use funis::analysis::{analyze, Diagnosis, Task};
use funis::io::read_robot;
use funis::job::read_job;

fn diagnosis(robot: &str) -> Diagnosis {
    let job = read_job(&example("thesis6/sew_tolerances.toml")).unwrap();
    let task = Task {
        robot: read_robot(&example(robot)).unwrap(),
        ..job.task
    };
    let mut settings = job.settings;
    settings.eps = vec![
        0.1,
        0.1,
        0.1,
        0.5f64.to_radians(),
        0.5f64.to_radians(),
        0.5f64.to_radians(),
    ];
    settings.counterexamples = 0;
    settings.margins = false;
    let analysis = analyze(&task, &settings, None, &mut |_| true).unwrap();
    let d = analysis
        .diagnosis
        .expect("undetermined boxes are diagnosed");
    assert_eq!(d.constraint, "sew");
    assert_eq!(
        d.sampled,
        d.proven_at_centre + d.proven_with_narrower_tolerances + d.nominal_not_proven
    );
    assert!(d.sampled > 0 && d.box_widths.len() == 6 && d.box_widths[0] <= 0.1 + 1e-9);
    assert!(d.undecided_volume[0].1 > 0.0);
    d
}

#[test]
fn the_thesis_tolerances_are_named_as_what_leaves_sew_open() {
    let d = diagnosis("thesis6/robot.toml");
    assert!(
        d.proven_with_narrower_tolerances > d.proven_at_centre + d.nominal_not_proven,
        "{d:?}"
    );
    assert!(
        d.tolerance_factor.is_some_and(|f| f < 1.0) && d.advice.contains("narrower tolerances")
    );
}

#[test]
fn a_valid_analysis_has_nothing_to_diagnose() {
    let job = read_job(&example("thesis6/analysis_small.toml")).unwrap();
    let analysis = analyze(&job.task, &job.settings, None, &mut |_| true).unwrap();
    assert!(analysis.paving.undetermined.is_empty() && analysis.diagnosis.is_none());
}
