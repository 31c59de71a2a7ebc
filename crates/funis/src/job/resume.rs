//! What a job's checkpoint must match before a run resumes from it (issue
//! 12, item 6), and the writing of checkpoints during a run.
//!
//! A job's *inputs* are everything its paving depends on: the resolved robot,
//! the required workspace, every constraint with its parameters (meshes by
//! the SHA-256 of their files, their placement and profile error — not by
//! their path, so that a job moved or run from another folder still
//! resumes), ε and the settings that change which boxes are made (measure,
//! bisection, shaving, batch size). Budgets, the traversal goal and the
//! output folder are not inputs: a run may resume with more time, or
//! exhaustively after a certify run. A refinement (`refine`) may change ε
//! and nothing else.

use super::{write_checkpoint, Checkpoint, CheckpointError, Job, JobError};
use crate::solver::Paving;
use serde_json::{json, Value};
use std::time::Instant;

/// Seconds between checkpoints by default.
pub const DEFAULT_CHECKPOINT_EVERY_S: f64 = 30.0;

impl Job {
    /// The job's inputs (module documentation), as JSON.
    ///
    /// # Panics
    ///
    /// Never: the robot, the workspace and the constraints serialise.
    #[must_use]
    pub fn inputs(&self) -> Value {
        let mut constraints = serde_json::to_value(&self.task.constraints).unwrap_or(Value::Null);
        forget_files(&mut constraints);
        let s = &self.settings;
        json!({
            "robot": self.task.robot,
            "workspace": self.task.region,
            "constraints": constraints,
            "eps": s.eps,
            "measure": s.measure,
            "bisection": s.bisection,
            "shaving_slices": s.shaving_slices,
            "batch_size": s.batch_size,
        })
    }
}

/// Removes every `"file"` key (mesh paths; their contents are in `"sha256"`).
fn forget_files(v: &mut Value) {
    match v {
        Value::Object(map) => {
            map.remove("file");
            map.values_mut().for_each(forget_files);
        }
        Value::Array(items) => items.iter_mut().for_each(forget_files),
        _ => {}
    }
}

/// The first place where `a` and `b` differ, as `path: a vs b`.
pub(crate) fn first_difference(path: &str, a: &Value, b: &Value) -> Option<String> {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let mut keys: Vec<&String> = x.keys().chain(y.keys()).collect();
            keys.sort();
            keys.dedup();
            keys.into_iter().find_map(|k| {
                let (u, v) = (
                    x.get(k).unwrap_or(&Value::Null),
                    y.get(k).unwrap_or(&Value::Null),
                );
                first_difference(&join(path, k), u, v)
            })
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .find_map(|(i, (u, v))| first_difference(&format!("{path}[{i}]"), u, v)),
        _ if a == b => None,
        _ => Some(format!(
            "{path}: {} in the checkpoint, {} now",
            short(a),
            short(b)
        )),
    }
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

fn short(v: &Value) -> String {
    let text = v.to_string();
    if text.chars().count() > 80 {
        format!("{}…", text.chars().take(80).collect::<String>())
    } else {
        text
    }
}

/// The paving to continue from `checkpoint` for `job` (its undetermined
/// boxes re-opened with `refine`), if the checkpoint's inputs are the
/// job's (all but ε with `refine`).
///
/// # Errors
///
/// [`JobError::Mismatch`] naming the first input that differs.
pub fn resumed_paving(job: &Job, checkpoint: Checkpoint, refine: bool) -> Result<Paving, JobError> {
    let (mut then, mut now) = (checkpoint.inputs, job.inputs());
    if refine {
        for v in [&mut then, &mut now] {
            if let Value::Object(map) = v {
                map.remove("eps");
            }
        }
    }
    if let Some(difference) = first_difference("", &then, &now) {
        let hint = if difference.starts_with("eps") {
            "refine with --refine-eps to change ε, or run without --resume to start over"
        } else {
            "run without --resume to start over"
        };
        return Err(JobError::Mismatch(format!("{difference} ({hint})")));
    }
    Ok(if refine {
        crate::solver::refine(checkpoint.paving)
    } else {
        checkpoint.paving
    })
}

/// Writes a job's checkpoints during a run: at most every
/// `checkpoint_every_s`, and never more than a tenth of the time in
/// writing (large pavings make large files). A paving with parts waits,
/// once that time has passed, for its next part (the parts store writes
/// one at least that often): its checkpoint then holds only the pending
/// boxes and the list of parts, and a run resumed from it redoes at most
/// the boxes decided since (the parts written after it are removed).
pub(super) struct Checkpointer<'a> {
    job: &'a Job,
    inputs: Value,
    last: Instant,
    last_write_s: f64,
    parts: usize,
    /// Seconds spent writing checkpoints so far.
    pub(super) writing_s: f64,
}

impl<'a> Checkpointer<'a> {
    pub(super) fn new(job: &'a Job) -> Checkpointer<'a> {
        Checkpointer {
            job,
            inputs: job.inputs(),
            last: Instant::now(),
            last_write_s: 0.0,
            parts: 0,
            writing_s: 0.0,
        }
    }

    /// Writes a checkpoint of `paving` if it is time to.
    pub(super) fn maybe_save(&mut self, paving: &Paving) -> Result<(), CheckpointError> {
        let parts = paving.stored.parts.len();
        let every = self.job.checkpoint_every_s.max(10.0 * self.last_write_s);
        // With parts: once every part is written, and a new one is listed or
        // no decided box waits in memory (a run that only bisects for a while).
        let listed = paving.stored.settled() && (parts != self.parts || paving.leaves_held() == 0);
        if self.last.elapsed().as_secs_f64() >= every && (parts == 0 || listed) {
            self.save(paving)?;
        }
        Ok(())
    }

    /// Writes a checkpoint of `paving` now (if the job has a checkpoint file).
    pub(super) fn save(&mut self, paving: &Paving) -> Result<(), CheckpointError> {
        if let Some(path) = &self.job.checkpoint {
            let t = Instant::now();
            write_checkpoint(path, &self.inputs, &self.job.settings, paving)?;
            self.last_write_s = t.elapsed().as_secs_f64();
            self.writing_s += self.last_write_s;
            self.last = Instant::now();
            self.parts = paving.stored.parts.len();
        }
        Ok(())
    }
}
