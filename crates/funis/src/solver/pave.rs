//! The branch-and-prune paver (thesis Algo. 2.1 and 2.2, SPEC 2.2–2.5).
//!
//! Boxes are processed in batches of a fixed size; the boxes of a batch are
//! evaluated in parallel with rayon and their outcomes applied in batch
//! order. Because the batch size does not depend on the number of threads,
//! the paving, the witness and every count are the same with one thread or
//! many.
//!
//! The order is breadth first (the oldest, largest pending boxes first) while
//! fewer than [`FRONTIER`] boxes are pending, depth first (the newest first)
//! beyond: a run stopped by a budget has then decided boxes spread over the
//! whole workspace, not one corner of it, and memory stays bounded by the
//! frontier plus the depth of the tree. The next batch is a function of the
//! pending boxes alone, so a resumed run processes the batches of an
//! uninterrupted one, and a complete paving holds the same boxes in any
//! order.
//!
//! A batch is evaluated on this machine's rayon pool, or handed to a
//! [`RemoteEvaluator`] (workers of a cluster): either way the same outcomes
//! are applied in the same order, so a distributed run gives the paving of
//! a local one, whatever the number of workers or the order in which they
//! answer.
//!
//! The paver computes; it stores nothing. Its caller sees the paving after
//! every batch ([`Progress::paving`]) and writes checkpoints if it wants
//! to (the job layer does, `crate::job`), and may give it a [`LeafStore`]
//! that takes the decided boxes out of memory between batches (the job
//! layer writes them to files), so that a paving of any size runs in
//! bounded memory: the pending boxes are bounded by the frontier.

use super::{
    decide::{process, Kind},
    LeafStore, Outcome, PaveSettings, Paving, PendingBox, Problem, Status, Traversal,
};
use crate::interval::IntervalBox;
use rayon::prelude::*;
use std::time::Instant;

/// Pending boxes below which the paver goes breadth first (see the module
/// documentation): 16 384 boxes, a few megabytes in memory and checkpoints.
pub const FRONTIER: usize = 16_384;

/// What a progress callback sees after every batch.
#[derive(Clone, Copy, Debug)]
pub struct Progress<'a> {
    /// Boxes evaluated so far.
    pub evaluated: u64,
    /// Fraction of the initial volume decided or below ε (0 to 1).
    pub fraction_done: f64,
    /// Inside, outside and undetermined boxes so far.
    pub inside: u64,
    /// Outside boxes so far.
    pub outside: u64,
    /// Undetermined boxes so far.
    pub undetermined: u64,
    /// The paving as it stands (e.g. to write a checkpoint of it).
    pub paving: &'a Paving,
}

/// Runs (or resumes) a paving until it is complete, a witness is found, or a
/// budget runs out. `progress` is called after every batch on the calling
/// thread; returning `false` stops the run with [`Status::Interrupted`].
///
/// The paving is returned in every case, with the unprocessed boxes in
/// `pending` so that [`pave_resume`] can continue it.
pub fn pave_resume(
    problem: &Problem<'_>,
    settings: &PaveSettings,
    paving: Paving,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Paving {
    pave_resume_with(problem, settings, paving, progress, None, None).0
}

/// Why a run with a remote evaluator or a leaf store stopped before its
/// end.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Failure {
    /// The remote evaluator failed, or returned outcomes that do not check
    /// (the paving is whole: its batch is pending again).
    Remote(String),
    /// The leaf store could not store the decided boxes (the paving may
    /// have lost some: resume from the last checkpoint).
    Store(String),
}

/// Evaluates a batch of boxes elsewhere (worker processes, other machines):
/// the outcomes of [`super::evaluate_batch`] for the same problem and
/// settings, in the batch's order, or why it could not. The second argument
/// runs over the pending boxes in the order the paver takes them after this
/// batch (before the halves it adds), for an evaluator that works ahead.
pub type RemoteEvaluator<'e> = dyn FnMut(&[PendingBox], &mut dyn Iterator<Item = &PendingBox>) -> Result<Vec<Outcome>, String>
    + 'e;

/// [`pave_resume`], with every batch evaluated by `remote` if given, and
/// the decided boxes moved to `store` when it says so (after a batch,
/// before the progress callback sees the paving; every part is settled
/// before this returns). The outcomes `remote` returns are checked before
/// they are applied (one per box, each lying in its box); if it fails or
/// they do not check, the run stops with [`Status::Interrupted`], the batch
/// pending again (the paving is still an exact partition, resumable). If
/// the store fails, the run stops too, and the paving is not to be
/// checkpointed (see [`Failure::Store`]). Either way the reason is
/// returned.
pub fn pave_resume_with(
    problem: &Problem<'_>,
    settings: &PaveSettings,
    paving: Paving,
    progress: &mut dyn FnMut(&Progress) -> bool,
    remote: Option<&mut RemoteEvaluator<'_>>,
    mut store: Option<&mut (dyn LeafStore + '_)>,
) -> (Paving, Option<Failure>) {
    let (mut paving, failure) = pave_loop(
        problem,
        settings,
        paving,
        progress,
        remote,
        store.as_deref_mut(),
    );
    match store.map(|s| s.settle(&mut paving, true)) {
        Some(Err(reason)) if failure.is_none() => (paving, Some(Failure::Store(reason))),
        _ => (paving, failure),
    }
}

fn pave_loop(
    problem: &Problem<'_>,
    settings: &PaveSettings,
    mut paving: Paving,
    progress: &mut dyn FnMut(&Progress) -> bool,
    mut remote: Option<&mut RemoteEvaluator<'_>>,
    mut store: Option<&mut (dyn LeafStore + '_)>,
) -> (Paving, Option<Failure>) {
    let start = Instant::now();
    let elapsed_before = paving.elapsed_s;
    let active = paving.active_dimensions();
    let volumes = paving.volumes();
    let total = volumes.total;
    let mut settled_volume = volumes.inside + volumes.outside + volumes.undetermined;
    let batch_size = settings.batch_size.max(1);
    let evaluated_before = paving.evaluated;
    paving.status = Status::Complete;
    while !paving.pending.is_empty() {
        if settings
            .max_boxes
            .is_some_and(|m| paving.evaluated - evaluated_before >= m)
        {
            paving.status = Status::BoxBudgetExhausted;
            break;
        }
        if settings
            .max_time_s
            .is_some_and(|t| start.elapsed().as_secs_f64() >= t)
        {
            paving.status = Status::TimedOut;
            break;
        }
        // Whole batches only, so that a run stopped by a budget and resumed
        // processes exactly the batches of an uninterrupted run.
        let take = batch_size.min(paving.pending.len());
        let breadth_first = paving.pending.len() < FRONTIER;
        // The batch in processing order: the front of the queue, or the top
        // of the stack (the end of the vector) downwards. Its boxes move into
        // the parallel evaluation (they are dropped there, not here).
        let len = paving.pending.len();
        let outcomes: Vec<Outcome> = if let Some(remote) = remote.as_deref_mut() {
            let batch: Vec<PendingBox> = if breadth_first {
                paving.pending.drain(..take).collect()
            } else {
                paving.pending.drain(len - take..).rev().collect()
            };
            let evaluated = if breadth_first {
                remote(&batch, &mut paving.pending.iter())
            } else {
                remote(&batch, &mut paving.pending.iter().rev())
            };
            match checked(evaluated, &batch) {
                Ok(outcomes) => outcomes,
                Err(reason) => {
                    put_back(&mut paving, batch, breadth_first);
                    paving.status = Status::Interrupted;
                    paving.elapsed_s = elapsed_before + start.elapsed().as_secs_f64();
                    return (paving, Some(Failure::Remote(reason)));
                }
            }
        } else if breadth_first {
            paving
                .pending
                .par_drain(..take)
                .map(|item| process(problem, settings, &active, item))
                .collect()
        } else {
            paving
                .pending
                .par_drain(len - take..)
                .rev()
                .map(|item| process(problem, settings, &active, item))
                .collect()
        };
        paving.evaluated += take as u64;
        let mut children = Vec::new();
        let mut witness = None;
        for Outcome {
            kind,
            removed,
            settled,
        } in outcomes
        {
            settled_volume += settled;
            match kind {
                Kind::Inside(region) => paving.inside.push(region),
                Kind::Outside(b) => {
                    witness = witness.or_else(|| Some(b.clone()));
                    paving.outside.push(b);
                }
                Kind::Undetermined(b) => paving.undetermined.push(b),
                Kind::Split(a, b) => children.push((a, b)),
            }
            for r in removed {
                witness = witness.or_else(|| Some(r.clone()));
                paving.outside.push(r);
            }
        }
        if breadth_first {
            // At the back of the queue, in batch order.
            for (a, b) in children {
                paving.pending.push_back(a);
                paving.pending.push_back(b);
            }
        } else {
            // The first box of the batch must be processed next, so its
            // children go on top of the stack (pushed last).
            for (a, b) in children.into_iter().rev() {
                paving.pending.push_back(b);
                paving.pending.push_back(a);
            }
        }
        paving.elapsed_s = elapsed_before + start.elapsed().as_secs_f64();
        if settings.traversal == Traversal::Certify && witness.is_some() {
            paving.witness = witness;
            paving.status = Status::WitnessFound;
            break;
        }
        if let Some(store) = store.as_deref_mut() {
            if let Err(reason) = paving.store_leaves_if_due(store) {
                paving.status = Status::Interrupted;
                paving.elapsed_s = elapsed_before + start.elapsed().as_secs_f64();
                return (paving, Some(Failure::Store(reason)));
            }
        }
        let counts = paving.counts();
        let report = Progress {
            evaluated: paving.evaluated,
            fraction_done: if total > 0.0 {
                (settled_volume / total).min(1.0)
            } else {
                0.0
            },
            inside: counts.inside,
            outside: counts.outside,
            undetermined: counts.undetermined,
            paving: &paving,
        };
        if !progress(&report) {
            paving.status = Status::Interrupted;
            break;
        }
    }
    paving.elapsed_s = elapsed_before + start.elapsed().as_secs_f64();
    (paving, None)
}

/// The outcomes of a remote evaluation of `batch` if they are one per box,
/// each lying in its box.
fn checked(
    outcomes: Result<Vec<Outcome>, String>,
    batch: &[PendingBox],
) -> Result<Vec<Outcome>, String> {
    let outcomes = outcomes?;
    if outcomes.len() != batch.len() {
        return Err(format!(
            "the workers returned {} outcomes for a batch of {} boxes",
            outcomes.len(),
            batch.len()
        ));
    }
    match outcomes.iter().zip(batch).position(|(o, b)| !o.lies_in(b)) {
        Some(k) => Err(format!(
            "the workers' outcome {k} of a batch does not lie in its box"
        )),
        None => Ok(outcomes),
    }
}

/// Returns a batch taken by the loop to where it was taken from, in its
/// order.
fn put_back(paving: &mut Paving, batch: Vec<PendingBox>, breadth_first: bool) {
    if breadth_first {
        for b in batch.into_iter().rev() {
            paving.pending.push_front(b);
        }
    } else {
        paving.pending.extend(batch.into_iter().rev());
    }
}

/// Paves `initial` from scratch; see [`pave_resume`].
///
/// # Example
///
/// ```
/// use funis::interval::{Interval, IntervalBox};
/// use funis::solver::{pave, Constraint, PaveSettings, Problem, Verdict, Status};
/// /// The disc x² + y² ≤ 1.
/// struct Disc;
/// impl Constraint for Disc {
///     fn name(&self) -> &str { "disc" }
///     fn evaluate(&self, b: &mut [Interval]) -> Verdict {
///         let r = b[0].sqr() + b[1].sqr();
///         if r.hi() <= 1.0 { Verdict::Inside } else if r.lo() > 1.0 { Verdict::Outside } else { Verdict::Undetermined }
///     }
/// }
/// let square = IntervalBox::new(vec![Interval::new(-2.0, 2.0); 2]);
/// let paving = pave(&Problem::new(vec![&Disc]), &PaveSettings::new(vec![0.05, 0.05]), square, &mut |_| true);
/// let v = paving.volumes();
/// assert_eq!(paving.status, Status::Complete);
/// assert!(v.inside < std::f64::consts::PI && v.inside + v.undetermined > std::f64::consts::PI);
/// ```
pub fn pave(
    problem: &Problem<'_>,
    settings: &PaveSettings,
    initial: IntervalBox,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Paving {
    let paving = Paving::start(initial, problem.names().to_vec());
    pave_resume(problem, settings, paving, progress)
}

/// Prepares a finished paving for refinement at a smaller ε (SPEC 2.4): its
/// undetermined boxes become pending again; inside and outside boxes are kept
/// and never re-evaluated. Only its boxes in memory: the caller refuses to
/// refine a paving with stored boxes.
#[must_use]
pub fn refine(mut paving: Paving) -> Paving {
    let boxes = std::mem::take(&mut paving.undetermined);
    paving.pending.extend(boxes);
    paving
}
