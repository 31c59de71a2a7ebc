//! Distributed analysis (issue 17): what a worker of a cluster needs to
//! evaluate batches of a task's boxes, and the encoding of what goes between
//! the client and its workers.
//!
//! The client is the process that runs the analysis: its paver owns the
//! pending boxes, picks every batch and applies the outcomes in batch order
//! (`crate::solver::pave_resume_with`). It sends each worker the task and
//! the paver settings once ([`worker_payload`]), then the boxes of each
//! batch whose outcomes it does not have yet, in chunks (`dispatcher.rs`);
//! a worker answers with one outcome per box, in order, and those of the
//! descendants it evaluated ahead ([`Worker::evaluate`]). The payload is
//! JSON with round-trip floats, the chunks and answers MessagePack (binary
//! floats): both exact (every bound keeps its bits), and a worker
//! runs the code the client would, so the outcomes are the client's own;
//! the client still checks that each lies in its box before applying it.

use super::{PreparedTask, Task};
use crate::solver::{evaluate_batch, Outcome, PaveSettings, Paving, PendingBox};
use serde::{Deserialize, Serialize};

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

/// Whether a client that runs funis `client` may use this worker: the
/// same version only (each side runs the code the other would).
///
/// # Errors
///
/// The two versions, in words.
pub fn same_version(client: &str) -> Result<(), String> {
    if client == env!("CARGO_PKG_VERSION") {
        return Ok(());
    }
    Err(format!(
        "the client runs funis {client} and this worker funis {}: install the same version on both",
        env!("CARGO_PKG_VERSION")
    ))
}

/// A chunk of boxes as a worker reads it (MessagePack).
///
/// # Panics
///
/// Never: pending boxes always encode.
#[must_use]
pub fn encode_chunk(boxes: &[PendingBox]) -> Vec<u8> {
    rmp_serde::to_vec(boxes).expect("pending boxes encode")
}

/// What a worker answers for a chunk: the outcome of each box, in order,
/// and `(box, outcome)` of descendants it evaluated ahead.
#[derive(Serialize, Deserialize)]
pub(super) struct Answer {
    pub(super) outcomes: Vec<Outcome>,
    pub(super) descendants: Vec<(PendingBox, Outcome)>,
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
        same_version(&p.funis)?;
        let prepared = PreparedTask::new(&p.task).map_err(|e| format!("on a worker: {e}"))?;
        Ok(Worker {
            prepared,
            active: Paving::start(p.task.region.clone(), vec![]).active_dimensions(),
            settings: p.settings,
        })
    }

    /// The answer to a chunk of boxes (as [`encode_chunk`] writes it), in
    /// MessagePack: the outcome of each box, in order,
    /// evaluated in parallel on the current rayon pool. With `expand` > 1,
    /// the halves of bisected boxes are evaluated too, level by level, until
    /// `expand` evaluations per box of the chunk are spent, and returned
    /// with their boxes: the client keeps them for when its paver reaches
    /// those boxes (`dispatcher.rs`; an outcome depends on its box alone).
    ///
    /// # Errors
    ///
    /// Bytes that are not a chunk of pending boxes.
    ///
    /// # Panics
    ///
    /// Never: an answer always encodes.
    pub fn evaluate(&self, chunk: &[u8], expand: usize) -> Result<Vec<u8>, String> {
        let batch: Vec<PendingBox> = rmp_serde::from_slice(chunk)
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
        Ok(rmp_serde::to_vec(&answer).expect("an answer encodes"))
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
