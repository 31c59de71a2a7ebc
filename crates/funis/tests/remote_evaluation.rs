//! Issue 17 item 2: an analysis whose batches are evaluated by workers
//! (the payload and the boxes encoded as they are sent to a cluster, split
//! into chunks of random sizes answered in a random order, descendants
//! evaluated ahead by random budgets and used when the paver reaches them)
//! gives the paving,
//! verdict and witness of a local run; outcomes that do not belong to their
//! boxes stop the run with the paving intact.

mod common;

use common::{example, Rng};
use funis::analysis::{
    analyze, analyze_with, worker_payload, Analysis, AnalysisError, Dispatcher, Worker,
};
use funis::job::read_job;
use funis::solver::{Outcome, PaveSettings, PendingBox, Traversal};

/// Evaluates a batch as a cluster would: the dispatcher's chunks (a random
/// number of them) evaluated by a worker built from the payload, in a
/// random order.
fn cluster(
    payload: &[u8],
    rng: &mut Rng,
    dispatcher: &mut Dispatcher,
    batch: &[PendingBox],
) -> Result<Vec<Outcome>, String> {
    let worker = Worker::new(payload)?;
    let chunks = 1 + rng.index(5);
    let mut order_rng = Rng(rng.0 ^ 0x9e37);
    rng.next_f64();
    dispatcher.evaluate(batch, chunks, &mut |texts, expand| {
        let mut order: Vec<usize> = (0..texts.len()).collect();
        for k in (1..order.len()).rev() {
            order.swap(k, order_rng.index(k + 1));
        }
        let mut answers = vec![Vec::new(); texts.len()];
        for k in order {
            answers[k] = worker.evaluate(&texts[k], expand)?;
        }
        Ok(answers)
    })
}

fn settings_of(job: &str, traversal: Traversal) -> (funis::analysis::Task, PaveSettings) {
    let job = read_job(&example(job)).unwrap();
    let mut settings = job.settings;
    settings.traversal = traversal;
    settings.counterexamples = 16;
    settings.batch_size = 64;
    (job.task, settings)
}

fn same(a: &Analysis, b: &Analysis) {
    assert_eq!(a.verdict, b.verdict);
    assert_eq!(a.paving.inside, b.paving.inside);
    assert_eq!(a.paving.outside, b.paving.outside);
    assert_eq!(a.paving.undetermined, b.paving.undetermined);
    assert_eq!(a.paving.pending, b.paving.pending);
    assert_eq!(a.paving.witness, b.paving.witness);
    assert_eq!(a.paving.evaluated, b.paving.evaluated);
    assert_eq!(a.counterexample.is_some(), b.counterexample.is_some());
}

#[test]
fn workers_give_the_local_paving() {
    for (job, traversal) in [
        ("thesis6/sew.toml", Traversal::Exhaustive),
        ("obstacle/cables.toml", Traversal::Exhaustive),
        ("ipanema2/wcw.toml", Traversal::Certify),
        ("cogiro/wfw.toml", Traversal::Exhaustive),
    ] {
        let (mut task, mut settings) = settings_of(job, traversal);
        if job.starts_with("cogiro") {
            settings.max_boxes = Some(300);
        }
        if job.starts_with("obstacle") {
            // As the job file says: to x = 1 m, cable 6 crosses the pillar.
            task.region.0[0] = funis::interval::Interval::new(-3.0, 1.0);
            settings.eps = vec![0.4, 0.4, 0.4, 0.04, 0.04, 0.04];
        }
        let local = analyze(&task, &settings, None, &mut |_| true).unwrap();
        let payload = worker_payload(&task, &settings);
        for expand in [1, 3, 8] {
            let (mut rng, mut dispatcher) = (Rng(17), Dispatcher::new(expand, 1000));
            let mut remote = |b: &[PendingBox]| cluster(&payload, &mut rng, &mut dispatcher, b);
            let distributed =
                analyze_with(&task, &settings, None, &mut |_| true, Some(&mut remote)).unwrap();
            same(&local, &distributed);
            let kept = dispatcher.kept_hits;
            assert_eq!(expand == 1, kept == 0, "{job}: {kept} outcomes kept ahead");
        }
        assert!(local.paving.evaluated >= 3, "{job}: more than one batch");
    }
}

#[test]
fn outcomes_of_other_boxes_stop_the_run_with_the_paving_intact() {
    let (task, settings) = settings_of("thesis6/sew.toml", Traversal::Exhaustive);
    let payload = worker_payload(&task, &settings);
    let (mut rng, mut dispatcher) = (Rng(3), Dispatcher::new(1, 0));
    let (mut calls, mut before) = (0, 0);
    // The fourth batch's outcomes come back in the wrong order.
    let mut remote = |b: &[PendingBox]| {
        calls += 1;
        let mut outcomes = cluster(&payload, &mut rng, &mut dispatcher, b)?;
        if calls == 4 {
            outcomes.reverse();
        } else {
            before += b.len() as u64;
        }
        Ok(outcomes)
    };
    let Err(AnalysisError::Remote { reason, paving }) =
        analyze_with(&task, &settings, None, &mut |_| true, Some(&mut remote))
    else {
        panic!("mismatched outcomes must stop the run");
    };
    assert!(reason.contains("does not lie in its box"), "{reason}");
    assert_eq!(paving.evaluated, before);
    paving.check_consistency().unwrap();
    let boxes: Vec<_> = paving
        .inside
        .iter()
        .chain(paving.outside.iter().map(|b| &b.region))
        .chain(paving.undetermined.iter().map(|b| &b.region))
        .chain(paving.pending.iter().map(|b| &b.region))
        .collect();
    funis::solver::check_partition(&paving.initial, &boxes).unwrap();

    let failing = |_: &[PendingBox]| Err::<Vec<Outcome>, _>("connection lost".to_string());
    let mut failing = failing;
    let Err(AnalysisError::Remote { reason, .. }) =
        analyze_with(&task, &settings, None, &mut |_| true, Some(&mut failing))
    else {
        panic!("a failed evaluation must stop the run");
    };
    assert_eq!(reason, "connection lost");
}

#[test]
fn a_worker_refuses_a_payload_it_cannot_read() {
    let err = Worker::new(b"{\"funis\": \"0.0.0\"}").err().unwrap();
    assert!(err.contains("does not decode"), "{err}");
    let (task, settings) = settings_of("thesis6/sew.toml", Traversal::Exhaustive);
    let text = String::from_utf8(worker_payload(&task, &settings)).unwrap();
    let other = text.replacen(
        &format!("\"funis\":\"{}\"", env!("CARGO_PKG_VERSION")),
        "\"funis\":\"0.0.0\"",
        1,
    );
    let err = Worker::new(other.as_bytes()).err().unwrap();
    assert!(err.contains("same version"), "{err}");
}
