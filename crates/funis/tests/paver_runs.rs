//! The paver's run-level guarantees: identical results with 1 and 2 threads,
//! budgets that stop cleanly, checkpoints that resume to the same paving,
//! refinement that never re-decides a decided box, certify stopping at a
//! witness.

mod common;

use common::example;
use funis::constraints::{CableLength, Inclination};
use funis::interval::{Interval, IntervalBox};
use funis::io::read_robot;
use funis::job::{read_checkpoint, write_checkpoint};
use funis::solver::{
    pave, pave_resume, refine, Bisection, PaveSettings, Paving, Problem, Status, Traversal,
};

fn region() -> IntervalBox {
    common::position_box((-1.0, 5.0), (-1.0, 4.0), (-2.0, 3.0))
}

fn settings(eps: f64) -> PaveSettings {
    let mut s = PaveSettings::new(vec![eps, eps, eps, 1.0, 1.0, 1.0]);
    s.batch_size = 64;
    s
}

fn with_threads(n: usize, f: impl FnOnce() -> Paving + Send) -> Paving {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
        .install(f)
}

fn same_boxes(a: &Paving, b: &Paving) {
    // Compared without printing: the lists hold thousands of boxes.
    assert!(
        a.inside == b.inside,
        "inside boxes differ ({} vs {})",
        a.inside.len(),
        b.inside.len()
    );
    assert!(
        a.outside == b.outside,
        "outside boxes differ ({} vs {})",
        a.outside.len(),
        b.outside.len()
    );
    assert!(
        a.undetermined == b.undetermined,
        "undetermined boxes differ"
    );
    assert!(a.pending == b.pending, "pending boxes differ");
    assert_eq!(a.witness, b.witness);
    assert_eq!(a.status, b.status);
    assert_eq!(a.evaluated, b.evaluated);
}

#[test]
fn one_and_two_threads_give_identical_pavings() {
    let robot = read_robot(&example("point_mass/robot.toml")).unwrap();
    let gw = CableLength::new(&robot);
    let incl = Inclination::new(&robot, Interval::ZERO, Interval::point(1.0));
    for bisection in [
        Bisection::LargestFirst,
        Bisection::RoundRobin,
        Bisection::Smear,
    ] {
        for traversal in [Traversal::Exhaustive, Traversal::Certify] {
            let mut s = settings(0.1);
            s.bisection = bisection;
            s.traversal = traversal;
            let run = || pave(&Problem::new(vec![&gw, &incl]), &s, region(), &mut |_| true);
            let one = with_threads(1, run);
            let two = with_threads(2, run);
            same_boxes(&one, &two);
        }
    }
}

#[test]
fn budget_then_resume_from_checkpoint_equals_one_run() {
    let robot = read_robot(&example("point_mass/robot.toml")).unwrap();
    let gw = CableLength::new(&robot);
    let problem = Problem::new(vec![&gw]);
    let full = pave(&problem, &settings(0.1), region(), &mut |_| true);
    assert_eq!(full.status, Status::Complete);

    let dir = std::env::temp_dir().join(format!("funis-test-{}", std::process::id()));
    let path = dir.join("checkpoint.json");
    let mut s = settings(0.1);
    s.max_boxes = Some(500);
    let partial = pave(&problem, &s, region(), &mut |_| true);
    let inputs = serde_json::json!({"job": "point mass"});
    write_checkpoint(&path, &inputs, &s, &partial).unwrap();
    assert_eq!(partial.status, Status::BoxBudgetExhausted);
    assert!(
        partial.evaluated >= 500 && partial.evaluated < 564,
        "{}",
        partial.evaluated
    );
    assert!(!partial.pending.is_empty());

    let cp = read_checkpoint(&path).unwrap();
    assert_eq!(cp.inputs, inputs);
    // A resumed run gets its budget afresh.
    let again = pave_resume(&problem, &s, cp.paving.clone(), &mut |_| true);
    assert!(
        again.evaluated >= partial.evaluated + 500,
        "{} then {}",
        partial.evaluated,
        again.evaluated
    );
    assert!(
        cp.paving == partial,
        "the checkpoint holds the paving exactly (floats round-trip)"
    );
    let s2 = settings(0.1);
    let resumed = pave_resume(&problem, &s2, cp.paving.clone(), &mut |_| true);
    same_boxes(&full, &resumed);
    tampered_checkpoints_are_refused(&path, &inputs, &s, &cp.paving);
    std::fs::remove_dir_all(dir).ok();
}

/// Issue 12: a checkpoint edited by hand (its digest no longer matches), or
/// written with a pending box dropped, duplicated or moved outside the
/// workspace, or with a proven bit of no constraint, is refused.
fn tampered_checkpoints_are_refused(
    path: &std::path::Path,
    inputs: &serde_json::Value,
    s: &PaveSettings,
    paving: &Paving,
) {
    let text = std::fs::read_to_string(path).unwrap();
    let edited = text.replacen("\"evaluated\":", "\"evaluated\":1", 1);
    std::fs::write(path, edited).unwrap();
    let e = read_checkpoint(path).unwrap_err().to_string();
    assert!(e.contains("modified or damaged"), "{e}");
    let mut dropped = paving.clone();
    dropped.pending.pop_back();
    let mut twice = paving.clone();
    twice.pending.push_back(twice.pending[0].clone());
    let mut moved = paving.clone();
    moved.pending[0].region.0[0] = Interval::new(10.0, 11.0);
    let mut bits = paving.clone();
    bits.pending[0].proven = 0b10;
    for (bad, expected) in [
        (dropped, "covered by no box"),
        (twice, "overlap"),
        (moved, "not inside"),
        (bits, "do not exist"),
    ] {
        write_checkpoint(path, inputs, s, &bad).unwrap();
        let e = read_checkpoint(path).unwrap_err().to_string();
        assert!(e.contains(expected), "{expected}: {e}");
    }
}

#[test]
fn interruption_by_the_progress_callback_keeps_pending_boxes() {
    let robot = read_robot(&example("point_mass/robot.toml")).unwrap();
    let gw = CableLength::new(&robot);
    let problem = Problem::new(vec![&gw]);
    let mut calls = 0;
    let p = pave(&problem, &settings(0.1), region(), &mut |_| {
        calls += 1;
        calls < 3
    });
    assert_eq!(p.status, Status::Interrupted);
    assert!(!p.pending.is_empty());
    let v = p.volumes();
    let sum = v.inside + v.outside + v.undetermined + v.pending;
    assert!(
        (sum - v.total).abs() < 1e-9 * v.total,
        "volumes partition the box: {v:?}"
    );
}

#[test]
fn time_budget_stops_with_status() {
    let robot = read_robot(&example("thesis6/robot.toml")).unwrap();
    let gw = CableLength::new(&robot);
    let problem = Problem::new(vec![&gw]);
    let mut s = PaveSettings::new(vec![1e-4; 6]);
    s.max_time_s = Some(0.2);
    let big = IntervalBox::new(vec![Interval::new(-20.0, 20.0); 6]);
    let t = std::time::Instant::now();
    let p = pave(&problem, &s, big, &mut |_| true);
    assert_eq!(p.status, Status::TimedOut);
    assert!(t.elapsed().as_secs_f64() < 5.0);
}

#[test]
fn refinement_keeps_every_decided_box() {
    let robot = read_robot(&example("point_mass/robot.toml")).unwrap();
    let gw = CableLength::new(&robot);
    let problem = Problem::new(vec![&gw]);
    let coarse = pave(&problem, &settings(0.4), region(), &mut |_| true);
    assert!(!coarse.undetermined.is_empty());
    let refined = pave_resume(
        &problem,
        &settings(0.1),
        refine(coarse.clone()),
        &mut |_| true,
    );
    assert_eq!(refined.status, Status::Complete);
    assert!(
        refined.inside[..coarse.inside.len()] == coarse.inside[..],
        "coarse inside boxes kept as they were"
    );
    assert!(
        refined.outside[..coarse.outside.len()] == coarse.outside[..],
        "coarse outside boxes kept as they were"
    );
    let (vc, vr) = (coarse.volumes(), refined.volumes());
    assert!(vr.undetermined < 0.6 * vc.undetermined, "{vr:?} vs {vc:?}");
    assert!((vr.inside + vr.outside + vr.undetermined - vr.total).abs() < 1e-9 * vr.total);
    // Refining at ε/4 directly from scratch decides the same volume up to the
    // order of bisections: the refined paving is as complete.
    let direct = pave(&problem, &settings(0.1), region(), &mut |_| true);
    assert!((direct.volumes().undetermined - vr.undetermined).abs() <= 0.5 * vc.undetermined);
}

#[test]
fn certify_stops_at_the_first_outside_box() {
    let robot = read_robot(&example("point_mass/robot.toml")).unwrap();
    let gw = CableLength::new(&robot);
    let problem = Problem::new(vec![&gw]);
    let mut s = settings(0.1);
    s.traversal = Traversal::Certify;
    let p = pave(&problem, &s, region(), &mut |_| true);
    assert_eq!(p.status, Status::WitnessFound);
    let w = p.witness.expect("a witness");
    assert_eq!(w.constraint, 0);
    let full = pave(&problem, &settings(0.1), region(), &mut |_| true);
    assert!(
        full.evaluated > p.evaluated,
        "certify does less work than an exhaustive run"
    );
}

/// Issue 13: a paving stopped at several points, its pending boxes split
/// into 1 to 7 parts continued apart and merged back, holds exactly the
/// boxes of one run (in canonical order), the same count of evaluations and
/// the same status.
#[test]
fn split_and_merged_pavings_equal_one_run() {
    let robot = read_robot(&example("point_mass/robot.toml")).unwrap();
    let gw = CableLength::new(&robot);
    let incl = Inclination::new(&robot, Interval::ZERO, Interval::point(1.0));
    let problem = Problem::new(vec![&gw, &incl]);
    let full = pave(&problem, &settings(0.1), region(), &mut |_| true).canonical();
    assert_eq!(full.status, Status::Complete);
    for stop_after in [1, 64, 500, 2000] {
        for parts in [1, 2, 3, 7] {
            let mut s = settings(0.1);
            s.max_boxes = Some(stop_after);
            let mut base = pave(&problem, &s, region(), &mut |_| true);
            let continued: Vec<Paving> = base
                .split(parts)
                .into_iter()
                .map(|p| pave_resume(&problem, &settings(0.1), p, &mut |_| true))
                .collect();
            base.merge(continued);
            let merged = base.canonical();
            same_boxes(&full, &merged);
        }
    }
}

/// The ring `0.9 ≤ x² + y² ≤ 1` in the plane, which only small boxes
/// decide; counts its evaluations.
struct Ring(std::sync::atomic::AtomicU64);

impl funis::solver::Constraint for Ring {
    fn name(&self) -> &str {
        "ring"
    }
    fn evaluate(&self, b: &mut [Interval]) -> funis::solver::Verdict {
        use funis::solver::Verdict;
        self.0.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let r = b[0].sqr() + b[1].sqr();
        if r.lo() >= 0.9 && r.hi() <= 1.0 {
            Verdict::Inside
        } else if r.hi() < 0.9 || r.lo() > 1.0 {
            Verdict::Outside
        } else {
            Verdict::Undetermined
        }
    }
}

/// Inside everywhere.
struct Everywhere;

impl funis::solver::Constraint for Everywhere {
    fn name(&self) -> &str {
        "everywhere"
    }
    fn evaluate(&self, _: &mut [Interval]) -> funis::solver::Verdict {
        funis::solver::Verdict::Inside
    }
}

fn square() -> IntervalBox {
    IntervalBox::new(vec![Interval::new(-2.0, 2.0); 2])
}

#[test]
fn a_proof_sets_the_bits_of_what_it_implies() {
    let ring = Ring(Default::default());
    let problem = Problem::new(vec![&Everywhere, &ring]).with_implications(&[(0, 1)]);
    let paving = pave(
        &problem,
        &PaveSettings::new(vec![0.01; 2]),
        square(),
        &mut |_| true,
    );
    assert_eq!(paving.inside, vec![square()]);
    assert_eq!(ring.0.into_inner(), 0);
    // Without the implication the ring is paved.
    let ring = Ring(Default::default());
    let paving = pave(
        &Problem::new(vec![&Everywhere, &ring]),
        &PaveSettings::new(vec![0.01; 2]),
        square(),
        &mut |_| true,
    );
    assert!(paving.inside.len() > 1 && ring.0.into_inner() > 1);
}

#[test]
fn a_run_stopped_by_its_budget_has_decided_boxes_all_around() {
    // 2 000 of the ~40 000 boxes of the ring: decided boxes in each quadrant.
    let ring = Ring(Default::default());
    let mut s = PaveSettings::new(vec![0.002; 2]);
    s.max_boxes = Some(2_000);
    let paving = pave(&Problem::new(vec![&ring]), &s, square(), &mut |_| true);
    assert_eq!(paving.status, Status::BoxBudgetExhausted);
    let decided: Vec<&IntervalBox> = paving
        .inside
        .iter()
        .chain(paving.outside.iter().map(|o| &o.region))
        .collect();
    for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
        let inside_ring = decided.iter().filter(|b| {
            let (x, y) = (b.0[0].mid() * sx, b.0[1].mid() * sy);
            x > 0.0 && y > 0.0 && paving.inside.contains(b)
        });
        assert!(inside_ring.count() > 10, "quadrant ({sx}, {sy})");
    }
}

/// The ring, decided only in a box's last chance.
struct LastRing(Ring);

impl funis::solver::Constraint for LastRing {
    fn name(&self) -> &str {
        "last ring"
    }
    fn evaluate(&self, _: &mut [Interval]) -> funis::solver::Verdict {
        funis::solver::Verdict::Undetermined
    }
    fn evaluate_last(&self, b: &[Interval]) -> funis::solver::Verdict {
        self.0.evaluate(&mut b.to_vec())
    }
}

#[test]
fn the_last_chance_decides_the_boxes_that_are_not_bisected() {
    use funis::constraints::Conjunction;
    use funis::solver::{evaluate_unsplit, Constraint, Verdict};
    // Every box is bisected down to ε (65 536 of them).
    let eps = 1.0 / 64.0;
    let last = LastRing(Ring(Default::default()));
    let paving = pave(
        &Problem::new(vec![&last]),
        &PaveSettings::new(vec![eps; 2]),
        square(),
        &mut |_| true,
    );
    let at_eps = |b: &IntervalBox| b.0.iter().all(|x| x.width() <= eps * (1.0 + 1e-9));
    assert!(!paving.inside.is_empty() && !paving.outside.is_empty());
    assert!(paving.inside.iter().all(at_eps));
    assert!(paving.outside.iter().all(|o| at_eps(&o.region)));
    // Called once per box at ε, on no larger one.
    let leaves = paving.inside.len() + paving.outside.len() + paving.undetermined.len();
    assert_eq!(last.0 .0.into_inner() as usize, leaves);
    // Through a conjunction, and for a point (grid mode).
    let both = Conjunction::new(vec![Box::new(LastRing(Ring(Default::default())))]);
    let mut on_ring = [Interval::point(0.0), Interval::point(0.97)];
    assert_eq!(both.evaluate(&mut on_ring.clone()), Verdict::Undetermined);
    assert_eq!(evaluate_unsplit(&both, &mut on_ring), Verdict::Inside);
    assert_eq!(
        both.evaluate_last(&[Interval::point(0.0); 2]),
        Verdict::Outside
    );
    assert_eq!(both.evaluate_last(&square().0), Verdict::Undetermined);
}
