//! The client's side of a distributed run (issue 17): the paver's batches
//! sent to the workers in chunks, and the outcomes they return kept until
//! the paver takes their boxes.
//!
//! A round trip to a cluster costs milliseconds, a box's evaluation tens of
//! microseconds, so the dispatcher keeps the workers busy ahead of the
//! paver: each box it sends is evaluated with its descendants (the boxes
//! the paver takes next in depth-first order), and with every batch it sends
//! the pending boxes the paver takes after it (the next batches in
//! breadth-first order) and the boxes where the outcomes it keeps below
//! them end, without waiting for them. It waits only for the
//! boxes of the batch in hand. An outcome depends on its box alone, so what
//! is kept, sent ahead or answered in which order changes the cost, never
//! the result.

use super::remote::{encode_chunk, Answer};
use crate::solver::{Outcome, PendingBox};
use std::collections::HashMap;

/// How a [`Dispatcher`] reaches the workers (Dask, from Python).
pub trait Transport {
    /// Starts the evaluation of `chunks` (as [`encode_chunk`] writes them) with
    /// `expand` evaluations per box; `urgent` ones are waited for now and go
    /// ahead of those sent for later batches. Returns the submission's
    /// number.
    ///
    /// # Errors
    ///
    /// Why the chunks could not be sent.
    fn submit(&mut self, chunks: Vec<Vec<u8>>, expand: usize, urgent: bool) -> Result<u64, String>;

    /// The answers of a submission, one per chunk in its order (waiting
    /// for them).
    ///
    /// # Errors
    ///
    /// Why they could not be had (a worker error, a lost connection).
    fn wait(&mut self, submission: u64) -> Result<Vec<Vec<u8>>, String>;

    /// The submissions whose answers are all in (whose [`Transport::wait`]
    /// would not wait), without waiting.
    ///
    /// # Errors
    ///
    /// Why the cluster could not say (a lost connection).
    fn finished(&mut self) -> Result<Vec<u64>, String>;

    /// How many chunks to split a submission into (e.g. one per worker).
    ///
    /// # Errors
    ///
    /// Why the cluster could not say (no worker).
    fn chunks(&mut self) -> Result<usize, String>;
}

/// Boxes per chunk sent for later batches.
const AHEAD_CHUNK: usize = 96;

/// A box as a key: the bits of its bounds, its proven constraints and next
/// dimension.
fn key(b: &PendingBox) -> Vec<u64> {
    let mut k = Vec::new();
    key_into(b, &mut k);
    k
}

/// [`key`] written into `k` (cleared first), to look boxes up without
/// allocating.
fn key_into(b: &PendingBox, k: &mut Vec<u64>) {
    k.clear();
    k.extend(
        b.region
            .0
            .iter()
            .flat_map(|x| [x.lo().to_bits(), x.hi().to_bits()]),
    );
    k.extend([b.proven, u64::from(b.next_dim)]);
}

/// Sends the paver's batches to the workers and keeps what they answer
/// ahead (see the module documentation).
pub struct Dispatcher {
    /// Evaluations per box sent (1: no descendant evaluated ahead).
    pub expand: usize,
    /// Outcomes kept at most; beyond, nothing more is sent ahead.
    pub max_kept: usize,
    /// Boxes of later batches kept in flight at most.
    pub ahead: usize,
    kept: HashMap<Vec<u64>, Outcome>,
    in_flight: HashMap<Vec<u64>, u64>,
    /// Per submission in flight, the keys of its chunks' boxes.
    submissions: HashMap<u64, Vec<Vec<Vec<u64>>>>,
    /// Submissions waited for so far (the paver's waits for the cluster; not
    /// those taken when already finished).
    pub round_trips: u64,
    /// Boxes sent to the workers so far.
    pub sent: u64,
    /// Boxes of batches whose outcome was there before the batch.
    pub kept_hits: u64,
}

impl Dispatcher {
    /// A dispatcher expanding each box sent by `expand` evaluations, keeping
    /// at most `max_kept` outcomes and `ahead` boxes of later batches in
    /// flight.
    #[must_use]
    pub fn new(expand: usize, max_kept: usize, ahead: usize) -> Dispatcher {
        Dispatcher {
            expand: expand.max(1),
            max_kept,
            ahead,
            kept: HashMap::new(),
            in_flight: HashMap::new(),
            submissions: HashMap::new(),
            round_trips: 0,
            sent: 0,
            kept_hits: 0,
        }
    }

    /// The outcomes of `batch`, in order. `upcoming` are the pending boxes
    /// in the order the paver would take them after this batch (without the
    /// halves it will add): some are sent ahead.
    ///
    /// # Errors
    ///
    /// The transport's failures, and answers that do not decode or do not
    /// hold one outcome per box sent.
    pub fn evaluate(
        &mut self,
        batch: &[PendingBox],
        upcoming: &mut dyn Iterator<Item = &PendingBox>,
        transport: &mut dyn Transport,
    ) -> Result<Vec<Outcome>, String> {
        // Answers already in are taken now, so that the boxes they hold stop
        // counting as in flight and more are sent ahead: the workers would
        // otherwise run dry while the paver takes batches from what is kept.
        if !self.submissions.is_empty() {
            for s in transport.finished()? {
                if self.submissions.contains_key(&s) {
                    self.receive(s, transport)?;
                }
            }
        }
        let keys: Vec<Vec<u64>> = batch.iter().map(key).collect();
        let mut waits = Vec::new();
        let mut missing = Vec::new();
        for (b, k) in batch.iter().zip(&keys) {
            if self.kept.contains_key(k) {
                self.kept_hits += 1;
            } else if let Some(&s) = self.in_flight.get(k) {
                waits.push(s);
            } else {
                missing.push(b.clone());
            }
        }
        if !missing.is_empty() {
            waits.push(self.submit(missing, true, transport)?);
        }
        if self.kept.len() < self.max_kept && 2 * self.in_flight.len() < self.ahead {
            let later = self.unanswered(upcoming, self.ahead - self.in_flight.len());
            if !later.is_empty() {
                self.submit(later, false, transport)?;
            }
        }
        waits.sort_unstable();
        waits.dedup();
        for s in waits {
            self.receive(s, transport)?;
            self.round_trips += 1;
        }
        keys.iter()
            .enumerate()
            .map(|(i, k)| {
                self.kept
                    .remove(k)
                    .ok_or_else(|| format!("no outcome came back for box {i} of a batch"))
            })
            .collect()
    }

    /// Up to `room` boxes the paver will take soon whose outcomes are
    /// neither kept nor in flight: among the `upcoming` boxes and, below the
    /// kept ones, the halves the kept outcomes bisect into (the boxes their
    /// workers' expansion stopped at), nearest first.
    fn unanswered(
        &self,
        upcoming: &mut dyn Iterator<Item = &PendingBox>,
        room: usize,
    ) -> Vec<PendingBox> {
        let mut found = Vec::new();
        let mut visits = 8 * room;
        let mut k = Vec::new();
        let mut level: Vec<&PendingBox> = upcoming.take(room).collect();
        while !level.is_empty() && found.len() < room && visits > 0 {
            let mut next = Vec::new();
            for b in level {
                visits = visits.saturating_sub(1);
                key_into(b, &mut k);
                if let Some(o) = self.kept.get(k.as_slice()) {
                    next.extend(o.halves().into_iter().flatten());
                } else if !self.in_flight.contains_key(k.as_slice()) {
                    found.push(b.clone());
                    if found.len() == room {
                        break;
                    }
                }
            }
            level = next;
        }
        found
    }

    fn submit(
        &mut self,
        boxes: Vec<PendingBox>,
        urgent: bool,
        transport: &mut dyn Transport,
    ) -> Result<u64, String> {
        // The boxes the paver waits for in one chunk per worker; those of
        // later batches in small chunks, so that a worker busy with one
        // soon takes the next urgent one (Dask runs tasks whole).
        let workers = transport.chunks()?;
        let n = if urgent {
            workers
        } else {
            workers.max(boxes.len().div_ceil(AHEAD_CHUNK))
        }
        .clamp(1, boxes.len());
        let len = boxes.len();
        let mut rest = boxes.into_iter();
        let chunks: Vec<Vec<PendingBox>> = (0..n)
            .map(|k| {
                rest.by_ref()
                    .take(len * (k + 1) / n - len * k / n)
                    .collect()
            })
            .collect();
        let texts = chunks.iter().map(|c| encode_chunk(c)).collect();
        let submission = transport.submit(texts, self.expand, urgent)?;
        let keys: Vec<Vec<Vec<u64>>> = chunks.iter().map(|c| c.iter().map(key).collect()).collect();
        for k in keys.iter().flatten() {
            self.in_flight.insert(k.clone(), submission);
        }
        self.sent += len as u64;
        self.submissions.insert(submission, keys);
        Ok(submission)
    }

    fn receive(&mut self, submission: u64, transport: &mut dyn Transport) -> Result<(), String> {
        let chunks = self
            .submissions
            .remove(&submission)
            .ok_or_else(|| format!("submission {submission} is not in flight"))?;
        let answers = transport.wait(submission)?;
        if answers.len() != chunks.len() {
            return Err(format!(
                "{} answers for {} chunks",
                answers.len(),
                chunks.len()
            ));
        }
        for (chunk, text) in chunks.into_iter().zip(answers) {
            let answer: Answer = rmp_serde::from_slice(&text)
                .map_err(|e| format!("a worker's answer does not decode: {e}"))?;
            if answer.outcomes.len() != chunk.len() {
                return Err(format!(
                    "a worker answered {} outcomes for {} boxes",
                    answer.outcomes.len(),
                    chunk.len()
                ));
            }
            for (k, o) in chunk.into_iter().zip(answer.outcomes) {
                self.in_flight.remove(&k);
                self.kept.insert(k, o);
            }
            for (b, o) in answer.descendants {
                self.kept.entry(key(&b)).or_insert(o);
            }
        }
        Ok(())
    }
}
