//! Distributed analysis (issue 17): what a worker of a cluster needs to
//! evaluate batches of a task's boxes, and the encoding of what goes between
//! the client and its workers.
//!
//! The client is the process that runs the analysis: its paver owns the
//! pending boxes, picks every batch and applies the outcomes in batch order
//! (`crate::solver::pave_resume_with`). It sends each worker the task and
//! the paver settings once ([`worker_payload`]), then the boxes of each
//! batch whose outcomes it does not have yet, in chunks ([`Dispatcher`]);
//! a worker answers with one outcome per box, in order, and those of the
//! descendants it evaluated ahead ([`Worker::evaluate`]). JSON with
//! round-trip floats is exact (every bound keeps its bits), and a worker
//! runs the code the client would, so the outcomes are the client's own;
//! the client still checks that each lies in its box before applying it.

use super::{PreparedTask, Task};
use crate::solver::{evaluate_batch, Outcome, PaveSettings, Paving, PendingBox};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// What a worker is sent once per task: the task (meshes by file and
/// SHA-256: each worker reads them and checks the digest) and the paver
/// settings, with the version of funis that wrote them.
#[derive(Serialize, Deserialize)]
struct WorkerPayload {
    funis: String,
    task: Task,
    settings: PaveSettings,
}

/// The payload of `task` with `settings`, as sent to workers.
///
/// # Panics
///
/// Never: a task and settings always encode.
#[must_use]
pub fn worker_payload(task: &Task, settings: &PaveSettings) -> Vec<u8> {
    let payload = WorkerPayload {
        funis: env!("CARGO_PKG_VERSION").to_string(),
        task: task.clone(),
        settings: settings.clone(),
    };
    serde_json::to_vec(&payload).expect("a task and settings encode as JSON")
}

/// A chunk of boxes as the JSON text a worker reads.
///
/// # Panics
///
/// Never: pending boxes always encode.
#[must_use]
pub fn encode_chunk(boxes: &[PendingBox]) -> Vec<u8> {
    serde_json::to_vec(boxes).expect("pending boxes encode as JSON")
}

/// What a worker answers for a chunk: the outcome of each box, in order,
/// and `(box, outcome)` of descendants it evaluated ahead.
#[derive(Serialize, Deserialize)]
struct Answer {
    outcomes: Vec<Outcome>,
    descendants: Vec<(PendingBox, Outcome)>,
}

/// A worker's side of a task: its constraints built once, to evaluate the
/// batches the client sends.
pub struct Worker {
    prepared: PreparedTask,
    settings: PaveSettings,
    active: Vec<bool>,
}

impl Worker {
    /// The worker of a payload written by [`worker_payload`].
    ///
    /// # Errors
    ///
    /// What is wrong, in words: a payload that does not decode or comes
    /// from another version of funis (the client's and the workers' must be
    /// the same), or the errors of [`PreparedTask::new`] (a mesh this worker
    /// cannot read).
    pub fn new(payload: &[u8]) -> Result<Worker, String> {
        let p: WorkerPayload = serde_json::from_slice(payload)
            .map_err(|e| format!("the task sent to a worker does not decode: {e}"))?;
        if p.funis != env!("CARGO_PKG_VERSION") {
            return Err(format!(
                "the client runs funis {} and this worker funis {}: install the same version on both",
                p.funis,
                env!("CARGO_PKG_VERSION")
            ));
        }
        let prepared = PreparedTask::new(&p.task).map_err(|e| format!("on a worker: {e}"))?;
        Ok(Worker {
            prepared,
            active: Paving::start(p.task.region.clone(), vec![]).active_dimensions(),
            settings: p.settings,
        })
    }

    /// The answer to a chunk of boxes (the JSON text of
    /// [`encode_chunk`]), as JSON text: the outcome of each box, in order,
    /// evaluated in parallel on the current rayon pool. With `expand` > 1,
    /// the halves of bisected boxes are evaluated too, level by level, until
    /// `expand` evaluations per box of the chunk are spent, and returned
    /// with their boxes: the client keeps them for when its paver reaches
    /// those boxes ([`Dispatcher`]; an outcome depends on its box alone).
    ///
    /// # Errors
    ///
    /// A text that is not a chunk of pending boxes.
    ///
    /// # Panics
    ///
    /// Never: an answer always encodes.
    pub fn evaluate(&self, chunk: &[u8], expand: usize) -> Result<Vec<u8>, String> {
        let batch: Vec<PendingBox> = serde_json::from_slice(chunk)
            .map_err(|e| format!("a chunk of boxes does not decode: {e}"))?;
        let problem = self.prepared.problem();
        let mut budget = (expand.max(1) - 1) * batch.len();
        let outcomes = evaluate_batch(&problem, &self.settings, &self.active, batch);
        let mut level: Vec<PendingBox> = halves(&outcomes);
        let mut descendants = Vec::new();
        while budget > 0 && !level.is_empty() {
            level.truncate(budget);
            budget -= level.len();
            let evaluated = evaluate_batch(&problem, &self.settings, &self.active, level.clone());
            let next = halves(&evaluated);
            descendants.extend(level.into_iter().zip(evaluated));
            level = next;
        }
        let answer = Answer {
            outcomes,
            descendants,
        };
        Ok(serde_json::to_vec(&answer).expect("an answer encodes as JSON"))
    }
}

/// The halves of the bisected boxes of `outcomes`, in order.
fn halves(outcomes: &[Outcome]) -> Vec<PendingBox> {
    outcomes
        .iter()
        .filter_map(Outcome::halves)
        .flatten()
        .cloned()
        .collect()
}

/// Sends chunks of boxes with an expansion budget to the workers and
/// returns their answers, in the chunks' order (e.g. Dask, from Python).
pub type SendChunks<'s> = dyn FnMut(Vec<Vec<u8>>, usize) -> Result<Vec<Vec<u8>>, String> + 's;

/// The client's side of a distributed run: it sends the paver's batches to
/// the workers in chunks and keeps the descendants' outcomes they evaluated
/// ahead (at most `max_kept`), so that one round trip to the cluster serves
/// several batches. Keeping changes the cost, never the result.
pub struct Dispatcher {
    /// Evaluations per box sent (1: no descendant evaluated ahead).
    pub expand: usize,
    /// Outcomes kept at most; beyond, chunks are sent without expansion.
    pub max_kept: usize,
    ahead: HashMap<Vec<u8>, Outcome>,
    /// Round trips to the workers so far.
    pub round_trips: u64,
    /// Boxes sent to the workers so far.
    pub sent: u64,
    /// Boxes whose outcome was kept from an earlier answer.
    pub kept_hits: u64,
}

impl Dispatcher {
    /// A dispatcher expanding each box sent by `expand` evaluations.
    #[must_use]
    pub fn new(expand: usize, max_kept: usize) -> Dispatcher {
        Dispatcher {
            expand: expand.max(1),
            max_kept,
            ahead: HashMap::new(),
            round_trips: 0,
            sent: 0,
            kept_hits: 0,
        }
    }

    /// The outcomes of `batch`, in order: those kept, and the others
    /// evaluated by the workers through `send` in `chunks` chunks.
    ///
    /// # Errors
    ///
    /// The failure of `send`, a count of answers other than the chunks', or
    /// an answer that does not decode or holds the wrong number of outcomes.
    pub fn evaluate(
        &mut self,
        batch: &[PendingBox],
        chunks: usize,
        send: &mut SendChunks<'_>,
    ) -> Result<Vec<Outcome>, String> {
        let key = |b: &PendingBox| serde_json::to_vec(b).expect("a pending box encodes as JSON");
        let mut out: Vec<Option<Outcome>> =
            batch.iter().map(|b| self.ahead.remove(&key(b))).collect();
        let missing: Vec<usize> = (0..batch.len()).filter(|&k| out[k].is_none()).collect();
        self.kept_hits += (batch.len() - missing.len()) as u64;
        if !missing.is_empty() {
            let n = chunks.clamp(1, missing.len());
            let parts: Vec<&[usize]> = (0..n)
                .map(|k| &missing[missing.len() * k / n..missing.len() * (k + 1) / n])
                .collect();
            let texts = parts
                .iter()
                .map(|p| encode_chunk(&p.iter().map(|&k| batch[k].clone()).collect::<Vec<_>>()))
                .collect();
            let expand = if self.ahead.len() < self.max_kept {
                self.expand
            } else {
                1
            };
            let answers = send(texts, expand)?;
            if answers.len() != n {
                return Err(format!("{} answers for {n} chunks", answers.len()));
            }
            for (part, text) in parts.iter().zip(answers) {
                let answer: Answer = serde_json::from_slice(&text)
                    .map_err(|e| format!("a worker's answer does not decode: {e}"))?;
                if answer.outcomes.len() != part.len() {
                    return Err(format!(
                        "a worker answered {} outcomes for {} boxes",
                        answer.outcomes.len(),
                        part.len()
                    ));
                }
                for (&k, o) in part.iter().zip(answer.outcomes) {
                    out[k] = Some(o);
                }
                for (b, o) in answer.descendants {
                    self.ahead.insert(key(&b), o);
                }
            }
            self.round_trips += 1;
            self.sent += missing.len() as u64;
        }
        Ok(out.into_iter().flatten().collect())
    }
}
