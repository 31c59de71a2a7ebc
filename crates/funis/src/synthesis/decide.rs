//! What becomes of one design box (thesis 5.7): its analysis over the
//! workspace, from the pose boxes its parent left open, and at its minimal
//! widths in the last step, the analysis of its parts. A pure function of
//! the box, the task and the settings, so that it may run on this machine's
//! threads or on a worker of a cluster (`remote.rs`) with the same outcome.

use super::variables::{design_robot, DesignVariable};
use super::SynthesisError;
use crate::analysis::Task;
use crate::collision::{Contact, DesignClash};
use crate::constraints::implications;
use crate::interval::IntervalBox;
use crate::solver::{pave_resume, PaveSettings, Paving, PendingBox, Problem, Status};
use serde::{Deserialize, Serialize};

/// What a synthesis decides: a robot whose parameters the variables set, a
/// workspace, constraints.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SynthesisTask {
    /// The robot (its other parameters, and the tolerances kept about the
    /// design values), the workspace (a pose box) and the constraints.
    pub task: Task,
    /// The design variables.
    pub variables: Vec<DesignVariable>,
}

/// A design box still to decide, with the pose boxes its analysis starts
/// from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignBox {
    /// The design box (one interval per variable).
    pub region: IntervalBox,
    /// The pose boxes not proven inside for an ancestor (with the
    /// constraints proven on them).
    pub open: Vec<PendingBox>,
}

/// A design box every robot of which fails: at a pose box, or a design
/// check (an exit-point box proven inside an obstacle or the workspace, an
/// obstacle proven to meet the workspace).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rejection {
    /// The design box.
    pub region: IntervalBox,
    /// The constraint violated (for a design check, the one holding the
    /// obstacle, if any).
    pub constraint: Option<usize>,
    /// The pose box where every robot of the design box violates it (none
    /// for a design check).
    pub pose: Option<IntervalBox>,
    /// The design check proven to meet, if that is what rejects it.
    pub clash: Option<DesignClash>,
}

/// What becomes of a design box.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Outcome {
    /// Every robot of it is valid over the workspace.
    Solution,
    /// Every robot of it fails.
    Rejected(Rejection),
    /// Undecided: the pose boxes left open (where its halves start from).
    Open(Vec<PendingBox>),
    /// The time budget ran out during its analysis.
    Unfinished,
}

/// The analysis of one design box: its outcome and the pose boxes
/// evaluated; with `parts`, an open box is then analysed in parts
/// ([`parts_hold`]).
pub(super) fn decide(
    problem: &SynthesisTask,
    pose: &PaveSettings,
    inherit: bool,
    d: &DesignBox,
    parts: Option<u32>,
) -> Result<(Outcome, u64), SynthesisError> {
    let task = Task {
        robot: design_robot(&problem.task.robot, &problem.variables, &d.region.0),
        region: problem.task.region.clone(),
        constraints: problem.task.constraints.clone(),
    };
    // The design checks of the analysis (thesis 4.2.5): one proven to meet
    // rejects the box, one not proven apart keeps it from being a solution.
    let clashes = task.design_clashes()?;
    if let Some(c) = clashes.iter().find(|c| c.contact == Contact::Meets) {
        let r = Rejection {
            region: d.region.clone(),
            constraint: c.constraint,
            pose: None,
            clash: Some(c.clone()),
        };
        return Ok((Outcome::Rejected(r), 0));
    }
    let built = task.build()?;
    let pave_problem = Problem::new(built.iter().map(|b| b.as_ref()).collect())
        .with_implications(&implications(&task.constraints, &task.robot));
    let mut paving = Paving::start(task.region.clone(), pave_problem.names().to_vec());
    if inherit {
        paving.pending = d.open.iter().cloned().collect();
    }
    let paving = pave_resume(&pave_problem, pose, paving, &mut |_| true);
    let evaluated = paving.evaluated;
    let outcome = match (paving.status, paving.witness) {
        (Status::TimedOut, _) => Outcome::Unfinished,
        (Status::WitnessFound, Some(w)) => Outcome::Rejected(Rejection {
            region: d.region.clone(),
            constraint: Some(w.constraint),
            pose: Some(w.region),
            clash: None,
        }),
        _ if paving.undetermined.is_empty() && paving.pending.is_empty() && clashes.is_empty() => {
            Outcome::Solution
        }
        _ => Outcome::Open(paving.undetermined),
    };
    match (outcome, parts) {
        (Outcome::Open(open), Some(splits)) => {
            let (holds, more) = parts_hold(problem, pose, inherit, &d.region, &open, splits)?;
            let outcome = match holds {
                None => Outcome::Unfinished,
                Some(true) => Outcome::Solution,
                Some(false) => Outcome::Open(open),
            };
            Ok((outcome, evaluated + more))
        }
        (outcome, _) => Ok((outcome, evaluated)),
    }
}

/// Whether every part of `region` (bisected `splits` times, each half
/// along its widest dimension relative to the variables' minimal widths,
/// its analysis starting from `open`) is proven a solution, stopping at the
/// first part that is not (`None`: the time budget ran out first); and the
/// pose boxes evaluated.
fn parts_hold(
    problem: &SynthesisTask,
    pose: &PaveSettings,
    inherit: bool,
    region: &IntervalBox,
    open: &[PendingBox],
    splits: u32,
) -> Result<(Option<bool>, u64), SynthesisError> {
    let widths: Vec<f64> = problem.variables.iter().map(|v| v.min_width).collect();
    let dim = widest(region, &widths, |width, _| width > 0.0);
    let Some(dim) = dim.filter(|_| splits > 0) else {
        return Ok((Some(false), 0));
    };
    let (a, b) = region.bisect(dim);
    let mut evaluated = 0;
    for half in [a, b] {
        let part = DesignBox {
            region: half,
            open: open.to_vec(),
        };
        let (outcome, n) = decide(problem, pose, inherit, &part, Some(splits - 1))?;
        evaluated += n;
        match outcome {
            Outcome::Solution => {}
            Outcome::Unfinished => return Ok((None, evaluated)),
            _ => return Ok((Some(false), evaluated)),
        }
    }
    Ok((Some(true), evaluated))
}

/// The widest dimension of `region` relative to `eps` among those `keep`
/// accepts (given the width and the threshold).
pub(super) fn widest(
    region: &IntervalBox,
    eps: &[f64],
    keep: impl Fn(f64, f64) -> bool,
) -> Option<usize> {
    region
        .0
        .iter()
        .zip(eps)
        .enumerate()
        .filter(|(_, (x, e))| keep(x.width(), **e))
        .max_by(|(_, (a, ea)), (_, (b, eb))| (a.width() / **ea).total_cmp(&(b.width() / **eb)))
        .map(|(k, _)| k)
}
