//! Distributed synthesis (issue 17): the analyses of design boxes on the
//! workers of a cluster. The client runs the synthesis (`search.rs`): it
//! picks every batch of design boxes and applies their outcomes in batch
//! order, as it does locally; only the analysis of each box moves
//! ([`decide`] on a worker). The task goes to each worker once
//! ([`synthesis_payload`], JSON with the funis version), each design box
//! as one request (MessagePack, exact floats), answered by its outcome.

use super::decide::{decide, DesignBox, Outcome, SynthesisTask};
use crate::analysis::{same_version, PreparedTask};
use crate::solver::PaveSettings;
use serde::{Deserialize, Serialize};

/// The analysis of one design box, as a worker is asked for it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignRequest {
    /// The design box and the pose boxes its analysis starts from.
    pub design: DesignBox,
    /// The pose settings of the step (with what is left of the budget).
    pub pose: PaveSettings,
    /// Whether to start from `design.open` (inheritance).
    pub inherit: bool,
    /// At its minimal widths in the last step: analysed in parts, split
    /// this many times.
    pub parts: Option<u32>,
}

/// A worker's answer: the outcome and the pose boxes evaluated.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignAnswer {
    /// What becomes of the box.
    pub outcome: Outcome,
    /// Pose boxes evaluated.
    pub evaluated: u64,
}

/// Evaluates design requests elsewhere: one answer per request, in order,
/// or why it could not.
pub type RemoteDesigns<'e> = dyn FnMut(&[DesignRequest]) -> Result<Vec<DesignAnswer>, String> + 'e;

#[derive(Serialize, Deserialize)]
struct Payload {
    funis: String,
    problem: SynthesisTask,
}

/// The payload of `problem`, as sent once to every worker.
///
/// # Panics
///
/// Never: a synthesis task always encodes.
#[must_use]
pub fn synthesis_payload(problem: &SynthesisTask) -> Vec<u8> {
    let payload = Payload {
        funis: env!("CARGO_PKG_VERSION").to_string(),
        problem: problem.clone(),
    };
    serde_json::to_vec(&payload).expect("a synthesis task encodes as JSON")
}

/// A request as a worker reads it (MessagePack).
///
/// # Panics
///
/// Never: a request always encodes.
#[must_use]
pub fn encode_request(request: &DesignRequest) -> Vec<u8> {
    rmp_serde::to_vec(request).expect("a design request encodes")
}

/// A worker's answer read back.
///
/// # Errors
///
/// Bytes that are not an answer.
pub fn decode_answer(bytes: &[u8]) -> Result<DesignAnswer, String> {
    rmp_serde::from_slice(bytes).map_err(|e| format!("a worker's answer does not decode: {e}"))
}

/// A worker's side of a synthesis: the task, its meshes checked once.
pub struct DesignWorker {
    problem: SynthesisTask,
}

impl DesignWorker {
    /// The worker of a payload written by [`synthesis_payload`].
    ///
    /// # Errors
    ///
    /// A payload that does not decode or comes from another version of
    /// funis, or a mesh this worker cannot read (or whose digest differs).
    pub fn new(payload: &[u8]) -> Result<DesignWorker, String> {
        let p: Payload = serde_json::from_slice(payload)
            .map_err(|e| format!("the synthesis sent to a worker does not decode: {e}"))?;
        same_version(&p.funis)?;
        PreparedTask::new(&p.problem.task).map_err(|e| format!("on a worker: {e}"))?;
        Ok(DesignWorker { problem: p.problem })
    }

    /// The answer to a request (as [`encode_request`] writes it), in
    /// MessagePack.
    ///
    /// # Errors
    ///
    /// Bytes that are not a request, or the analysis's errors.
    ///
    /// # Panics
    ///
    /// Never: an answer always encodes.
    pub fn evaluate(&self, request: &[u8]) -> Result<Vec<u8>, String> {
        let r: DesignRequest = rmp_serde::from_slice(request)
            .map_err(|e| format!("a design request does not decode: {e}"))?;
        let (outcome, evaluated) = decide(&self.problem, &r.pose, r.inherit, &r.design, r.parts)
            .map_err(|e| format!("on a worker: {e}"))?;
        let answer = DesignAnswer { outcome, evaluated };
        Ok(rmp_serde::to_vec(&answer).expect("an answer encodes"))
    }
}
