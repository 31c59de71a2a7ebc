//! The synthesis of `examples/synthesis/planar.toml`, whose solution set is
//! known in closed form (see the job file), against that set: every
//! solution box inside it, every rejected box outside it at its witness
//! pose, the share covered growing with the ε-steps, and the same boxes on
//! one thread and on two.

use funis::interval::IntervalBox;
use funis::synthesis::{read_synthesis_job, NodeStatus, Synthesis, SynthesisJob};
use std::path::Path;

const T: f64 = 0.001; // the exit points' tolerance (m)
const HALF: f64 = 0.5; // the square's half-side (m)

fn job() -> SynthesisJob {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/synthesis/planar.toml");
    let mut job = read_synthesis_job(&path).unwrap();
    job.output_dir = std::env::temp_dir().join(format!("funis-synthesis-{}", std::process::id()));
    job
}

/// The longest cable over every robot of design (a, b) and every pose.
fn longest(a: f64, b: f64) -> f64 {
    ((a + T + HALF).powi(2) + (b + T + HALF).powi(2) + T * T).sqrt()
}

/// The shortest.
fn shortest(a: f64, b: f64) -> f64 {
    let d = |u: f64| (u - T - HALF).max(0.0);
    (d(a).powi(2) + d(b).powi(2)).sqrt()
}

/// Every robot of every design of the box is valid everywhere.
fn exactly_valid(b: &IntervalBox) -> bool {
    let (a, bb) = (b.0[0], b.0[1]);
    longest(a.hi(), bb.hi()) <= 3.0 && shortest(a.lo(), bb.lo()) >= 1.0
}

/// Area of the designs valid for every robot of their tolerance box
/// (midpoint rule on a fine grid).
fn exact_area() -> f64 {
    let n = 2000;
    let h = 2.0 / n as f64;
    let mut count = 0u64;
    for i in 0..n {
        for j in 0..n {
            let (a, b) = (0.5 + (i as f64 + 0.5) * h, 0.5 + (j as f64 + 0.5) * h);
            if longest(a, b) <= 3.0 && shortest(a, b) >= 1.0 {
                count += 1;
            }
        }
    }
    count as f64 * h * h
}

fn run(job: &SynthesisJob, threads: usize) -> Synthesis {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(|| job.run(None, &mut |_| true))
        .unwrap()
}

#[test]
fn the_planar_synthesis_lies_in_the_exact_set_and_covers_more_of_it_at_each_step() {
    let job = job();
    let s = run(&job, 2);
    assert!(!s.solutions.is_empty());
    for b in &s.solutions {
        assert!(exactly_valid(b), "solution {b:?} is not in the exact set");
        assert!(b.0.iter().all(|x| x.width() >= 0.05 * (1.0 - 1e-9)));
    }
    for r in &s.rejected {
        // Every robot of every design of the box fails at the witness pose
        // box: the nominal robot of designs drawn in it, at its centre.
        let p = r.pose.as_ref().expect("rejected at a pose box").mid();
        for (fa, fb) in [(0.0, 0.0), (1.0, 1.0), (0.3, 0.7), (0.5, 0.5)] {
            let a = r.region.0[0].lo() + fa * r.region.0[0].width();
            let b = r.region.0[1].lo() + fb * r.region.0[1].width();
            let lengths = [
                (p[0] + a).hypot(p[1] + b),
                (p[0] + a).hypot(p[1] - b),
                (p[0] - a).hypot(p[1] - b),
                (p[0] - a).hypot(p[1] + b),
            ];
            assert!(
                lengths.iter().any(|l| !(1.0..=3.0).contains(l)),
                "design ({a}, {b}) of rejected box {:?} holds at {p:?}",
                r.region
            );
        }
    }
    let exact = exact_area();
    let shares: Vec<f64> = s.steps.iter().map(|r| r.solution_volume / exact).collect();
    assert!(shares.windows(2).all(|w| w[1] >= w[0]), "{shares:?}");
    assert!(*shares.last().unwrap() > 0.8, "{shares:?} of {exact}");
    let v = s.volumes();
    assert!((v.solution + v.rejected + v.undetermined - v.total).abs() < 1e-9);
    assert_eq!(run(&job, 1).with_times_of(&s), s);
    std::fs::remove_dir_all(&job.output_dir).ok();
}

/// Timings aside, for comparing runs.
trait WithTimes {
    fn with_times_of(self, other: &Synthesis) -> Synthesis;
}

impl WithTimes for Synthesis {
    fn with_times_of(mut self, other: &Synthesis) -> Synthesis {
        self.elapsed_s = other.elapsed_s;
        for (a, b) in self.steps.iter_mut().zip(&other.steps) {
            a.elapsed_s = b.elapsed_s;
        }
        self
    }
}

#[test]
fn a_stopped_synthesis_resumes_to_the_same_boxes() {
    let mut job = job();
    // A folder of its own: the tests run in parallel, and the first one
    // removes the default folder when it ends.
    job.output_dir =
        std::env::temp_dir().join(format!("funis-synthesis-resume-{}", std::process::id()));
    let full = run(&job, 2);
    let mut batches = 0;
    let stopped = job
        .run(None, &mut |_| {
            batches += 1;
            batches < 5
        })
        .unwrap();
    assert_eq!(stopped.status, funis::solver::Status::Interrupted);
    let resumed = job
        .run(Some(job.read_checkpoint(false).unwrap()), &mut |_| true)
        .unwrap();
    assert_eq!(resumed.with_times_of(&full), full);
    std::fs::remove_dir_all(&job.output_dir).ok();
}

#[test]
fn every_node_of_the_planar_grid_is_decided_as_the_closed_form_says() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/synthesis/planar_nodes.toml");
    let mut job = read_synthesis_job(&path).unwrap();
    job.output_dir = std::env::temp_dir().join(format!("funis-nodes-{}", std::process::id()));
    let s = run(&job, 2);
    assert_eq!(s.nodes.len(), 100);
    let tol = 0.01;
    let mut valid = 0;
    for n in &s.nodes {
        let (a, b) = (n.values[0], n.values[1]);
        // Every design of the node's box, every robot of its tolerances.
        let truly_valid = longest(a + tol, b + tol) <= 3.0 && shortest(a - tol, b - tol) >= 1.0;
        let some_fail = longest(a + tol, b + tol) > 3.0 || shortest(a - tol, b - tol) < 1.0;
        match n.status {
            NodeStatus::Valid => {
                assert!(truly_valid, "node ({a}, {b}) is not valid");
                let box_ = n.solution.as_ref().unwrap();
                assert!(box_.0[0].contains(a - tol) && box_.0[0].contains(a + tol));
                assert!(exactly_valid(box_));
                valid += 1;
            }
            NodeStatus::Invalid => assert!(some_fail, "node ({a}, {b}) does not fail"),
            NodeStatus::Undetermined => {}
        }
    }
    // The exact answer: the valid nodes of the closed form, all found.
    let exact = s
        .nodes
        .iter()
        .filter(|n| {
            let (a, b) = (n.values[0], n.values[1]);
            longest(a + tol, b + tol) <= 3.0 && shortest(a - tol, b - tol) >= 1.0
        })
        .count();
    assert!(
        valid >= exact * 9 / 10,
        "{valid} of {exact} valid nodes found"
    );
    std::fs::remove_dir_all(&job.output_dir).ok();
}

#[test]
fn a_design_whose_exit_point_lies_in_an_obstacle_is_rejected_by_the_design_check() {
    // planar.toml with a pillar (0.5 m × 0.5 m, 4 m tall) standing around
    // (−1.5, −1.5): designs with cable 1's exit point (−a, −b, 0) inside it.
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let text = std::fs::read_to_string(dir.join("synthesis/planar.toml"))
        .unwrap()
        .replace(
            "\"planar_robot.toml\"",
            &format!("{:?}", dir.join("synthesis/planar_robot.toml")),
        )
        .replace(
            "[[variable]]\nname = \"a\"",
            &format!(
                "[[constraint]]\nkind = \"platform_obstacle\"\nplatform_mesh = {:?}\nobstacle_mesh = {:?}\n\
                 obstacle_translation = [-1.5, -1.5, -2.0]\n\n[[variable]]\nname = \"a\"",
                dir.join("obstacle/body.stl"),
                dir.join("obstacle/pillar.stl"),
            ),
        );
    let doc = funis::io::Document::from_text(&dir.join("synthesis/clash.toml"), &text);
    let mut job = funis::synthesis::parse_synthesis_job(&doc).unwrap();
    job.output_dir = std::env::temp_dir().join(format!("funis-clash-{}", std::process::id()));
    job.settings.steps = 1;
    let s = run(&job, 2);
    let clashes: Vec<_> = s.rejected.iter().filter(|r| r.clash.is_some()).collect();
    assert!(!clashes.is_empty());
    for r in &clashes {
        // Every exit point of the box (± 1 mm) lies in the pillar's footprint.
        let (a, b) = (r.region.0[0], r.region.0[1]);
        assert!(a.lo() - 0.001 >= 1.25 && a.hi() + 0.001 <= 1.75, "{a}");
        assert!(b.lo() - 0.001 >= 1.25 && b.hi() + 0.001 <= 1.75, "{b}");
        assert!(r.pose.is_none());
    }
    for b in &s.solutions {
        // No solution's exit point may come near the pillar.
        let (a, bb) = (b.0[0], b.0[1]);
        assert!(a.hi() < 1.25 || a.lo() > 1.75 || bb.hi() < 1.25 || bb.lo() > 1.75);
    }
    std::fs::remove_dir_all(&job.output_dir).ok();
}

#[test]
fn a_synthesis_cut_by_its_time_budget_inside_a_batch_resumes_to_the_same_boxes() {
    let mut job = job();
    job.output_dir =
        std::env::temp_dir().join(format!("funis-synthesis-budget-{}", std::process::id()));
    let full = run(&job, 2);
    // A budget of a few milliseconds runs out inside analyses: each run
    // stops there and puts its batch back, and the runs resumed one after
    // the other end with the boxes of the uninterrupted run.
    job.settings.max_time_s = Some(0.004);
    let mut state = job.run(None, &mut |_| true).unwrap();
    let mut runs = 1;
    while state.status != funis::solver::Status::Complete {
        assert_eq!(state.status, funis::solver::Status::TimedOut);
        state = job
            .run(Some(job.read_checkpoint(false).unwrap()), &mut |_| true)
            .unwrap();
        runs += 1;
        assert!(runs < 10_000, "no progress");
    }
    assert!(runs > 1);
    // Counts included: a batch put back is not counted.
    assert_eq!(state.with_times_of(&full), full);
    std::fs::remove_dir_all(&job.output_dir).ok();
}
