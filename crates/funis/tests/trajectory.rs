//! Trajectories (issue 18, item 1): the examples' verdicts, results that do
//! not depend on the number of threads, a CSV file of waypoints read as the
//! same waypoints written in the job, a counterexample at a time of the
//! path, and job files refused with what to fix.

mod common;

use common::example;
use funis::analysis::AnalysisVerdict;
use funis::io::Document;
use funis::trajectory::{
    parse_trajectory_job, read_trajectory_job, TrajectoryCheck, TrajectoryJob,
};
use std::path::{Path, PathBuf};

fn run(job: &TrajectoryJob) -> TrajectoryCheck {
    job.run(&mut |_| true).unwrap()
}

fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("funis-trajectory-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The job `text` as if it were the file `dir/job.toml`.
fn parse(dir: &Path, text: &str) -> Result<TrajectoryJob, String> {
    parse_trajectory_job(&Document::from_text(&dir.join("job.toml"), text))
        .map_err(|e| e.to_string())
}

fn examples() -> String {
    example("").display().to_string()
}

#[test]
fn the_example_is_valid_and_its_variant_fails_near_the_pillar() {
    let valid = run(&read_trajectory_job(&example("trajectory/pillar.toml")).unwrap());
    assert_eq!(valid.analysis.verdict, AnalysisVerdict::Valid);
    assert_eq!(valid.safe_share(), 1.0);
    let close = run(&read_trajectory_job(&example("trajectory/pillar_close.toml")).unwrap());
    assert_eq!(close.analysis.verdict, AnalysisVerdict::Invalid);
    let witness = close.analysis.witness.as_ref().unwrap();
    assert_eq!(
        close.analysis.paving.constraint_names[witness.constraint],
        "platform_obstacle"
    );
    // The platform comes nearest the pillar at t ≈ 8 s.
    let t = witness.region.0[0];
    assert!(t.lo() >= 7.0 && t.hi() <= 9.0, "{t:?}");
    assert!(
        close.safe_share() > 0.5 && close.safe_share() < 1.0,
        "{}",
        close.safe_share()
    );
}

#[test]
fn results_do_not_depend_on_the_number_of_threads() {
    let job = read_trajectory_job(&example("trajectory/pillar_close.toml")).unwrap();
    let with = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| run(&job))
    };
    let (one, two) = (with(1), with(2));
    assert_eq!(
        one.analysis.paving.box_table(),
        two.analysis.paving.box_table()
    );
    assert_eq!(one.analysis.verdict, two.analysis.verdict);
    assert_eq!(one.analysis.witness, two.analysis.witness);
}

#[test]
fn a_csv_file_of_waypoints_gives_the_waypoints_of_the_job() {
    let dir = folder("csv");
    let text = std::fs::read_to_string(example("trajectory/pillar_close.toml")).unwrap();
    let text = text.replace("\"../", &format!("\"{}/", examples()));
    let start = text.find("waypoints = [").unwrap();
    let end = start + text[start..].find("\n]\n").unwrap() + 3;
    let rows: Vec<String> = text[start..end]
        .lines()
        .filter(|l| l.trim_start().starts_with('['))
        .filter(|l| l.contains(','))
        .map(|l| {
            l.trim()
                .trim_start_matches('[')
                .trim_end_matches("],")
                .trim_end_matches(']')
                .replace(' ', "")
        })
        .collect();
    assert_eq!(rows.len(), 4, "{rows:?}");
    std::fs::write(
        dir.join("path.csv"),
        format!(
            "# the same waypoints\nt,x,y,z,roll,pitch,yaw\n{}\n",
            rows.join("\n")
        ),
    )
    .unwrap();
    let inline = parse(&dir, &text).unwrap();
    let from_csv = parse(
        &dir,
        &text.replace(&text[start..end], "file = \"path.csv\"\n"),
    )
    .unwrap();
    assert_eq!(inline.task, from_csv.task);
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "t,x,y,z\n0,0,0,0\n").unwrap();
    let e = parse(
        &dir,
        &text.replace(&text[start..end], "file = \"bad.csv\"\n"),
    )
    .unwrap_err();
    assert!(
        e.contains("bad.csv:1") && e.contains("t,x,y,z,roll,pitch,yaw"),
        "{e}"
    );
    std::fs::write(
        &bad,
        "t,x,y,z,roll,pitch,yaw\n0,0,0,1,0,0,0\n1,0,0,one,0,0,0\n",
    )
    .unwrap();
    let e = parse(
        &dir,
        &text.replace(&text[start..end], "file = \"bad.csv\"\n"),
    )
    .unwrap_err();
    assert!(e.contains("bad.csv:3") && e.contains("`one`"), "{e}");
}

/// thesis6 with the thesis's tolerances (±25 mm / ±12.5 mm) moving into the
/// region where some robots within them lose static equilibrium
/// (`examples/thesis6/sew_tolerances.toml`).
fn thesis6_path(tracking: &str) -> String {
    format!(
        r#"robot = "{}/thesis6/robot.toml"
[trajectory]
waypoints = [[0, 0.5, 0.45, -19.2, 14.7, -3.9, 0.5], [2, 0.45, 0.4, -19.45, 14.7, -3.9, 0.5]]
interpolation = "linear"
{tracking}
eps_time = 0.05
[[constraint]]
kind = "sew"
"#,
        examples()
    )
}

const NO_TRACKING: &str = "tracking_position = 0\ntracking_orientation = 0";

#[test]
fn a_robot_within_the_tolerances_that_fails_on_the_path_is_a_counterexample_at_a_time() {
    let dir = folder("thesis6");
    let job = parse(
        &dir,
        &thesis6_path("tracking_position = 0.01\ntracking_orientation = 0.1"),
    )
    .unwrap();
    let check = run(&job);
    assert_eq!(check.analysis.verdict, AnalysisVerdict::NotCertifiable);
    let c = check.analysis.counterexample.as_ref().unwrap();
    let t = check.counterexample_time.unwrap();
    // Its pose lies within the tracking error of the commanded pose then.
    let commanded = job.task.path.at(t);
    for (k, (x, q)) in c.pose.iter().zip(commanded).enumerate() {
        let e = job.task.tracking_error[k];
        assert!((x - q).abs() <= e * (1.0 + 1e-9), "{k}: {x} vs {q} ± {e}");
    }
    // Without a tracking error no pose but the commanded one may stand for
    // it, and no float is known to be that one: no counterexample.
    let exact = run(&parse(&dir, &thesis6_path(NO_TRACKING)).unwrap());
    assert_eq!(exact.analysis.verdict, AnalysisVerdict::Undetermined);
    assert!(exact.analysis.counterexample.is_none());
}

#[test]
fn job_files_are_refused_with_what_to_fix() {
    let dir = folder("errors");
    let base = thesis6_path(NO_TRACKING);
    let cases = [
        (
            base.replace(
                "[trajectory]",
                "[workspace]\nposition = [0, 0, 0]\n[trajectory]",
            ),
            "no [workspace]",
        ),
        (base.replace("[0, 0.5", "[3, 0.5"), "times must increase"),
        (
            base.replace("[2, 0.45, 0.4, -19.45, 14.7, -3.9, 0.5]", "[2, 0.45]"),
            "[t, x, y, z, roll, pitch, yaw]",
        ),
        (base.replace("eps_time = 0.05", "eps_time = 0"), "eps_time"),
        (
            base.replace("interpolation = \"linear\"", "interpolation = \"spline\""),
            "\"linear\" or \"cubic\"",
        ),
        (
            base.replace("tracking_position = 0", "tracking_position = -1"),
            "≥ 0",
        ),
        (
            base.clone() + "[solver]\neps_position = 0.1\n",
            "eps_time (s)",
        ),
        (base.replace("waypoints", "points"), "unknown key"),
        (
            base.replace("tracking_orientation = 0", ""),
            "missing key `tracking_orientation`",
        ),
    ];
    for (text, expected) in cases {
        let e = parse(&dir, &text).unwrap_err();
        assert!(e.contains(expected), "{expected:?} not in {e:?}");
    }
    let analysis = Document::from_text(&dir.join("job.toml"), &base);
    let e = funis::job::parse_job(&analysis).unwrap_err().to_string();
    assert!(e.contains("funis trajectory"), "{e}");
}
