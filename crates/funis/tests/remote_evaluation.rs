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
    analyze, analyze_with, worker_payload, Analysis, AnalysisError, Dispatcher, Transport, Worker,
};
use funis::job::read_job;
use funis::solver::{Outcome, PaveSettings, PendingBox, Traversal};
use std::collections::HashMap;

/// A cluster in this process: a worker built from the payload evaluates
/// each submission when it is waited for, its chunks (a random number of
/// them) in a random order; a random part of the submissions says it is
/// finished whenever asked, so answers are taken early at random points.
struct Cluster {
    worker: Worker,
    rng: Rng,
    submitted: HashMap<u64, (Vec<Vec<u8>>, usize)>,
    next: u64,
}

impl Cluster {
    fn new(payload: &[u8], seed: u64) -> Cluster {
        Cluster {
            worker: Worker::new(payload).unwrap(),
            rng: Rng(seed),
            submitted: HashMap::new(),
            next: 0,
        }
    }
}

impl Transport for Cluster {
    fn submit(&mut self, chunks: Vec<Vec<u8>>, expand: usize, _: bool) -> Result<u64, String> {
        self.next += 1;
        self.submitted.insert(self.next, (chunks, expand));
        Ok(self.next)
    }

    fn wait(&mut self, submission: u64) -> Result<Vec<Vec<u8>>, String> {
        let (chunks, expand) = self.submitted.remove(&submission).unwrap();
        let mut order: Vec<usize> = (0..chunks.len()).collect();
        for k in (1..order.len()).rev() {
            order.swap(k, self.rng.index(k + 1));
        }
        let mut answers = vec![Vec::new(); chunks.len()];
        for k in order {
            answers[k] = self.worker.evaluate(&chunks[k], expand)?;
        }
        Ok(answers)
    }

    fn finished(&mut self) -> Result<Vec<u64>, String> {
        let mut submitted: Vec<u64> = self.submitted.keys().copied().collect();
        submitted.sort_unstable();
        Ok(submitted
            .into_iter()
            .filter(|_| self.rng.index(3) == 0)
            .collect())
    }

    fn chunks(&mut self) -> Result<usize, String> {
        Ok(1 + self.rng.index(5))
    }
}

fn settings_of(job: &str, traversal: Traversal) -> (funis::analysis::Task, PaveSettings) {
    let job = read_job(&example(job)).unwrap();
    let mut settings = job.settings;
    settings.traversal = traversal;
    settings.counterexamples = 16;
    settings.batch_size = 64;
    (job.task, settings)
}

/// The analysis of `task` with its batches evaluated by `remote`.
fn remotely(
    task: &funis::analysis::Task,
    settings: &PaveSettings,
    remote: &mut funis::solver::RemoteEvaluator<'_>,
) -> Result<Analysis, AnalysisError> {
    analyze_with(task, settings, None, &mut |_| true, Some(remote), None)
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
        for (expand, ahead) in [(1, 0), (3, 0), (1, 100), (8, 1000)] {
            let mut cluster = Cluster::new(&payload, 17);
            let mut dispatcher = Dispatcher::new(expand, 100_000, ahead);
            let mut remote = |b: &[PendingBox], upcoming: &mut dyn Iterator<Item = &PendingBox>| {
                dispatcher.evaluate(b, upcoming, &mut cluster)
            };
            let distributed = remotely(&task, &settings, &mut remote).unwrap();
            same(&local, &distributed);
            let kept = dispatcher.kept_hits;
            assert_eq!(expand == 1, kept == 0, "{job}: {kept} outcomes kept");
            // Every box evaluated was sent, or kept from a worker's answer.
            assert!(dispatcher.sent + kept >= distributed.paving.evaluated);
        }
        assert!(local.paving.evaluated >= 3, "{job}: more than one batch");
    }
}

#[test]
fn outcomes_of_other_boxes_stop_the_run_with_the_paving_intact() {
    let (task, settings) = settings_of("thesis6/sew.toml", Traversal::Exhaustive);
    let payload = worker_payload(&task, &settings);
    let mut cluster = Cluster::new(&payload, 3);
    let mut dispatcher = Dispatcher::new(1, 0, 0);
    let (mut calls, mut before) = (0, 0);
    // The fourth batch's outcomes come back in the wrong order.
    let mut remote = |b: &[PendingBox], upcoming: &mut dyn Iterator<Item = &PendingBox>| {
        calls += 1;
        let mut outcomes = dispatcher.evaluate(b, upcoming, &mut cluster)?;
        if calls == 4 {
            outcomes.reverse();
        } else {
            before += b.len() as u64;
        }
        Ok(outcomes)
    };
    let Err(AnalysisError::Remote { reason, paving }) = remotely(&task, &settings, &mut remote)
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

    let failing = |_: &[PendingBox], _: &mut dyn Iterator<Item = &PendingBox>| {
        Err::<Vec<Outcome>, _>("connection lost".to_string())
    };
    let mut failing = failing;
    let Err(AnalysisError::Remote { reason, .. }) = remotely(&task, &settings, &mut failing) else {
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
