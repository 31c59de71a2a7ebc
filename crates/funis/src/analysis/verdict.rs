//! The conclusion of an analysis: its verdict, witness and summary.

use super::Counterexample;
use crate::interval::IntervalBox;
use crate::solver::{OutsideBox, Paving, Status};
use serde::{Deserialize, Serialize};

/// The conclusion of an analysis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AnalysisVerdict {
    /// Every box of the workspace is proven inside every constraint.
    Valid,
    /// Some box is proven outside a constraint (the witness).
    Invalid,
    /// Not invalid, but a robot within the tolerances is proven to fail a
    /// constraint at a pose of the workspace (the counterexample): the
    /// tolerances or the task must change.
    NotCertifiable,
    /// None of these: some boxes are undetermined or were not processed.
    Undetermined,
}

/// The result of an analysis: verdict, witness and the whole paving.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Analysis {
    /// The verdict.
    pub verdict: AnalysisVerdict,
    /// A box of the workspace outside a constraint, if the verdict is invalid.
    pub witness: Option<OutsideBox>,
    /// Which part of the witness's constraint fails there (e.g. `"cables 6
    /// and 8 meet"`), if the constraint says.
    #[serde(default)]
    pub culprit: Option<String>,
    /// The design checks not proven apart (obstacles against the required
    /// workspace and the exit points, exit points in the workspace).
    #[serde(default)]
    pub design: Vec<crate::collision::DesignClash>,
    /// A robot within the tolerances and a pose at which a constraint is
    /// proven violated, if the verdict is not certifiable.
    #[serde(default)]
    pub counterexample: Option<Counterexample>,
    /// The margins of the inside boxes, per constraint that reports them.
    #[serde(default)]
    pub margins: Vec<super::ConstraintMargins>,
    /// What left boxes undetermined and what would likely decide them, if
    /// some are.
    #[serde(default)]
    pub diagnosis: Option<super::Diagnosis>,
    /// Seconds of this run spent writing the paving's parts and checkpoints
    /// (set by the job layer).
    #[serde(default)]
    pub writing_s: f64,
    /// Every box with its status.
    pub paving: Paving,
}

/// What an analysis reports besides its boxes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// The verdict.
    pub verdict: AnalysisVerdict,
    /// The witness box (`[lo, hi]` per dimension) and the constraint it
    /// violates, if invalid.
    pub witness: Option<WitnessSummary>,
    /// Why the run stopped.
    pub status: Status,
    /// Box counts.
    pub counts: crate::solver::Counts,
    /// Volumes (in the workspace's non-degenerate dimensions, m³·rad³ for a
    /// full pose box).
    pub volumes: crate::solver::Volumes,
    /// Wall time (s).
    pub time_s: f64,
    /// Constraint names, in index order.
    pub constraints: Vec<String>,
    /// The design checks not proven apart.
    #[serde(default)]
    pub design: Vec<crate::collision::DesignClash>,
    /// The counterexample, if not certifiable.
    pub counterexample: Option<CounterexampleSummary>,
    /// The smallest margin over the inside boxes, per constraint that
    /// reports one and has inside boxes.
    pub margins: Vec<MarginSummary>,
    /// What left boxes undetermined, if some are.
    pub diagnosis: Option<super::Diagnosis>,
    /// The parts holding the decided boxes of a paving too large for
    /// memory, in order (none if they are all in memory).
    pub parts: Vec<crate::solver::StoredPart>,
    /// Seconds of this run spent writing parts and checkpoints.
    pub writing_s: f64,
}

/// A guaranteed lower bound of a constraint's margin over every inside box.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MarginSummary {
    /// The constraint's name.
    pub constraint: String,
    /// Its unit (`"N"` for tensions, `"m"` for lengths).
    pub unit: String,
    /// The bound: the smallest of the inside boxes' bounds.
    pub min: f64,
    /// The largest bound that holds over at least half the inside volume.
    pub median: f64,
}

/// A counterexample and the name of the constraint it violates.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CounterexampleSummary {
    /// The robot (every uncertain parameter a point, `[v, v]`).
    pub robot: crate::robot::Robot,
    /// The pose (m, rad), then any further coordinates of the box.
    pub pose: Vec<f64>,
    /// The violated constraint's name.
    pub constraint: String,
    /// Which part of it fails.
    pub culprit: Option<String>,
}

/// A witness box and the name of the constraint it violates.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WitnessSummary {
    /// The box.
    pub region: IntervalBox,
    /// The violated constraint's name.
    pub constraint: String,
    /// Which part of it fails (e.g. `"cable 3 meets the obstacle"`).
    pub culprit: Option<String>,
}

impl Analysis {
    /// The summary of the analysis.
    #[must_use]
    pub fn summary(&self) -> Summary {
        Summary {
            verdict: self.verdict,
            witness: self.witness.as_ref().map(|w| WitnessSummary {
                region: w.region.clone(),
                constraint: self.paving.constraint_names[w.constraint].clone(),
                culprit: self.culprit.clone(),
            }),
            status: self.paving.status,
            counts: self.paving.counts(),
            volumes: self.paving.volumes(),
            time_s: self.paving.elapsed_s,
            constraints: self.paving.constraint_names.clone(),
            design: self.design.clone(),
            counterexample: self.counterexample.as_ref().map(|c| CounterexampleSummary {
                robot: c.robot.clone(),
                pose: c.pose.clone(),
                constraint: self.paving.constraint_names[c.constraint].clone(),
                culprit: c.culprit.clone(),
            }),
            margins: self
                .margins
                .iter()
                .filter_map(|m| {
                    Some(MarginSummary {
                        constraint: self.paving.constraint_names[m.constraint].clone(),
                        unit: m.unit.clone(),
                        min: m.min()?,
                        median: m.median(&self.paving)?,
                    })
                })
                .collect(),
            diagnosis: self.diagnosis.clone(),
            parts: self.paving.stored.parts.clone(),
            writing_s: self.writing_s,
        }
    }
}

/// The verdict a paving and the design checks support: invalid with a
/// witness box or a design check proven to meet, valid when every box is
/// inside and every design check apart.
#[must_use]
pub fn conclude(paving: Paving, design: Vec<crate::collision::DesignClash>) -> Analysis {
    let witness = paving
        .witness
        .clone()
        .or_else(|| paving.first_outside().cloned());
    let verdict = if witness.is_some()
        || design
            .iter()
            .any(|c| c.contact == crate::collision::Contact::Meets)
    {
        AnalysisVerdict::Invalid
    } else if paving.status == Status::Complete
        && paving.counts().undetermined == 0
        && design.is_empty()
    {
        AnalysisVerdict::Valid
    } else {
        AnalysisVerdict::Undetermined
    };
    Analysis {
        verdict,
        witness,
        culprit: None,
        design,
        counterexample: None,
        margins: Vec::new(),
        diagnosis: None,
        writing_s: 0.0,
        paving,
    }
}
