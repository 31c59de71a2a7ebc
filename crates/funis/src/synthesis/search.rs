//! The synthesis process (thesis 5.7, fig. 5.2; SPEC 6.3): bisect the
//! design box; a design sub-box is a *solution* when the analysis proves
//! every robot of it valid over the whole workspace, *rejected* when a pose
//! box is proven outside a constraint for every robot of it, and bisected
//! otherwise, down to the variables' minimal widths.
//!
//! What is proven for a design box holds for its sub-boxes: a child's
//! analysis starts from its parent's undetermined pose boxes only, with the
//! constraints proven on them kept (the pose boxes proven inside for the
//! parent are not evaluated again). The ε-schedule (5.7.2) runs `steps`
//! steps; step `k` bisects designs down to `min_width·2^(steps−1−k)` and
//! poses down to `ε·2^(steps−1−k)`, and the next step continues from the
//! design boxes left undetermined only. At the last step, the design boxes
//! left undetermined are searched for a counterexample robot (a design point
//! of the box, every tolerance at a point, proven to fail at a pose): such a
//! box, at its minimal widths, can never hold a solution.
//!
//! Design boxes are decided in batches in parallel and their outcomes
//! applied in batch order, each analysis deterministic: results do not
//! depend on the number of threads.

use super::decide::{decide, widest, DesignBox, Outcome, Rejection, SynthesisTask};
use super::remote::{DesignAnswer, DesignRequest, RemoteDesigns};
use super::variables::{design_robot, NodeResult};
use super::SynthesisError;
use crate::analysis::{find_counterexample, Counterexample, Task};
use crate::interval::{Interval, IntervalBox};
use crate::solver::{PaveSettings, PendingBox, Status, Traversal};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Design boxes decided per batch (fixed: the batches, and so a run stopped
/// by its time budget, do not depend on the number of threads).
const BATCH: usize = 8;

/// How a synthesis searches.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SynthesisSettings {
    /// The analyses' settings; `eps` is the pose ε of the last step.
    pub pose: PaveSettings,
    /// Steps of the ε-schedule (≥ 1).
    pub steps: u32,
    /// Whether a design box's analysis starts from its parent's
    /// undetermined pose boxes (`false`: from the whole workspace, to
    /// measure what inheritance saves).
    pub inherit: bool,
    /// The time budget (s). The analyses of a batch get what is left of
    /// it; a batch one of them did not finish is put back whole, so that a
    /// resumed run makes the batches of a run not stopped.
    pub max_time_s: Option<f64>,
    /// At the last step, a design box at its minimal widths left
    /// undetermined is analysed in parts: bisected this many times more
    /// (halves of halves, each along its widest dimension relative to its
    /// minimal width), and a solution if every part is one. The parts are
    /// not solutions of their own (they are narrower than the minimal
    /// widths); they only prove their box.
    pub part_splits: u32,
}

/// A design box at its minimal widths holding a design proven to fail.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NotCertifiable {
    /// The design box.
    pub region: IntervalBox,
    /// The failing design (one value per variable).
    pub design: Vec<f64>,
    /// The robot, the pose and the constraint.
    pub counterexample: Counterexample,
}

/// One step of the ε-schedule.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StepReport {
    /// The design thresholds of the step (one per variable).
    pub design_eps: Vec<f64>,
    /// The pose thresholds.
    pub pose_eps: Vec<f64>,
    /// Design boxes analysed.
    pub analyses: u64,
    /// Pose boxes evaluated over those analyses.
    pub pose_boxes: u64,
    /// Volumes at the end of the step (design units).
    pub solution_volume: f64,
    /// Rejected (and not certifiable) volume.
    pub rejected_volume: f64,
    /// Undetermined volume.
    pub undetermined_volume: f64,
    /// Wall time of the step (s).
    pub elapsed_s: f64,
}

/// The state and result of a synthesis: resumable between batches.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Synthesis {
    /// The design space searched.
    pub initial: IntervalBox,
    /// Solution boxes: every robot of each is valid over the workspace.
    pub solutions: Vec<IntervalBox>,
    /// Rejected boxes, with the pose box and constraint that reject them.
    pub rejected: Vec<Rejection>,
    /// Boxes at their minimal widths with a failing design.
    pub not_certifiable: Vec<NotCertifiable>,
    /// Boxes undetermined at the current step (continued by the next).
    pub undetermined: Vec<DesignBox>,
    /// Boxes of the current step not decided yet (a run stopped early).
    pub pending: Vec<DesignBox>,
    /// The current step (0-based); `steps` once finished.
    pub step: u32,
    /// One report per finished step.
    pub steps: Vec<StepReport>,
    /// Why the run stopped.
    pub status: Status,
    /// Wall time over every resumed run (s).
    pub elapsed_s: f64,
    /// The combinations of nodes of the discrete variables, once decided.
    #[serde(default)]
    pub nodes: Vec<NodeResult>,
}

/// Volumes of a synthesis (over the variables with a range of positive
/// width).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DesignVolumes {
    /// Solutions.
    pub solution: f64,
    /// Rejected and not certifiable.
    pub rejected: f64,
    /// Undetermined and pending.
    pub undetermined: f64,
    /// The design space.
    pub total: f64,
}

impl DesignVolumes {
    /// Solution volume over solution and undetermined volume (thesis 5.7.2):
    /// 1 when every design box not rejected is decided.
    #[must_use]
    pub fn completeness(&self) -> f64 {
        let open = self.solution + self.undetermined;
        if open > 0.0 {
            self.solution / open
        } else {
            1.0
        }
    }
}

impl Synthesis {
    /// A synthesis of `roots` (design boxes, e.g. the design space) over
    /// `workspace`: nothing decided yet.
    #[must_use]
    pub fn start(
        initial: IntervalBox,
        roots: Vec<IntervalBox>,
        workspace: &IntervalBox,
    ) -> Synthesis {
        let open = vec![PendingBox {
            region: workspace.clone(),
            proven: 0,
            next_dim: 0,
        }];
        Synthesis {
            initial,
            solutions: Vec::new(),
            rejected: Vec::new(),
            not_certifiable: Vec::new(),
            undetermined: Vec::new(),
            pending: roots
                .into_iter()
                .map(|region| DesignBox {
                    region,
                    open: open.clone(),
                })
                .collect(),
            step: 0,
            steps: Vec::new(),
            status: Status::Interrupted,
            elapsed_s: 0.0,
            nodes: Vec::new(),
        }
    }

    /// Volumes, in the units of the variables with a range of positive
    /// width.
    #[must_use]
    pub fn volumes(&self) -> DesignVolumes {
        let active: Vec<bool> = self.initial.0.iter().map(|x| x.width() > 0.0).collect();
        let v = |b: &IntervalBox| b.volume_in(&active);
        // `+ 0.0`: an empty sum is −0.0.
        let sum = |boxes: &mut dyn Iterator<Item = &IntervalBox>| boxes.map(v).sum::<f64>() + 0.0;
        DesignVolumes {
            solution: sum(&mut self.solutions.iter()),
            rejected: sum(&mut self
                .rejected
                .iter()
                .map(|r| &r.region)
                .chain(self.not_certifiable.iter().map(|r| &r.region))),
            undetermined: sum(&mut self
                .undetermined
                .iter()
                .chain(&self.pending)
                .map(|d| &d.region)),
            total: v(&self.initial),
        }
    }
}

/// What a progress callback sees after every batch of design boxes.
#[derive(Clone, Copy, Debug)]
pub struct SynthesisProgress<'a> {
    /// Design boxes analysed in this run.
    pub analyses: u64,
    /// The state's volumes.
    pub volumes: DesignVolumes,
    /// The state.
    pub synthesis: &'a Synthesis,
}

impl SynthesisProgress<'_> {
    /// Share of the design volume decided (solutions and rejected).
    #[must_use]
    pub fn fraction_decided(&self) -> f64 {
        let v = &self.volumes;
        if v.total > 0.0 {
            ((v.solution + v.rejected) / v.total).min(1.0)
        } else {
            0.0
        }
    }
}

/// The thresholds of step `k` of `steps`: `last·2^(steps−1−k)`.
fn scaled(last: &[f64], steps: u32, k: u32) -> Vec<f64> {
    let f = f64::powi(2.0, (steps - 1 - k.min(steps - 1)) as i32);
    last.iter().map(|e| e * f).collect()
}

/// The dimension to bisect `region` along: the widest relative to its
/// threshold among those whose halves keep at least the threshold.
fn split_dimension(region: &IntervalBox, eps: &[f64]) -> Option<usize> {
    widest(region, eps, |width, e| width * 0.5 >= e * (1.0 - 1e-9))
}

/// Runs (or resumes) `state` until every step is done or the time budget
/// runs out; `progress` returning `false` stops it (status interrupted).
///
/// # Errors
///
/// [`SynthesisError`] for a mesh that no longer reads or settings the
/// analysis refuses.
pub fn synthesize_resume(
    problem: &SynthesisTask,
    settings: &SynthesisSettings,
    state: Synthesis,
    progress: &mut dyn FnMut(&SynthesisProgress) -> bool,
) -> Result<Synthesis, SynthesisError> {
    synthesize_resume_with(problem, settings, state, progress, None)
}

/// [`synthesize_resume`], with the analyses of each batch of design boxes
/// made by `remote` if given (workers of a cluster: `remote.rs`): the same
/// result, since each outcome is the one this machine would find. Each
/// answer is checked before it is applied (one per box; a rejection names
/// its box).
///
/// # Errors
///
/// Those of [`synthesize_resume`], and [`SynthesisError::Remote`] if the
/// workers failed (the run so far is in the last checkpoint).
pub fn synthesize_resume_with(
    problem: &SynthesisTask,
    settings: &SynthesisSettings,
    mut state: Synthesis,
    progress: &mut dyn FnMut(&SynthesisProgress) -> bool,
    mut remote: Option<&mut RemoteDesigns<'_>>,
) -> Result<Synthesis, SynthesisError> {
    let start = Instant::now();
    let elapsed_before = state.elapsed_s;
    let steps = settings.steps.max(1);
    let min_widths: Vec<f64> = problem.variables.iter().map(|v| v.min_width).collect();
    let mut analyses = 0u64;
    state.status = Status::Complete;
    while state.step < steps {
        let k = state.step;
        let design_eps = scaled(&min_widths, steps, k);
        let mut pose = settings.pose.clone();
        pose.eps = scaled(&settings.pose.eps, steps, k);
        pose.traversal = Traversal::Certify;
        pose.max_boxes = None;
        pose.max_time_s = None;
        let mut report = state.steps.get(k as usize).cloned().unwrap_or_default();
        // A refinement continues the last step at a smaller pose ε.
        report.design_eps.clone_from(&design_eps);
        report.pose_eps.clone_from(&pose.eps);
        let step_start = Instant::now();
        let last = k + 1 == steps;
        while !state.pending.is_empty() {
            if settings
                .max_time_s
                .is_some_and(|t| start.elapsed().as_secs_f64() >= t)
            {
                state.status = Status::TimedOut;
                break;
            }
            let take = BATCH.min(state.pending.len());
            let batch: Vec<DesignBox> = state.pending.drain(..take).collect();
            // The analyses get what is left of the budget.
            let mut budgeted = pose.clone();
            budgeted.max_time_s = settings
                .max_time_s
                .map(|t| (t - start.elapsed().as_secs_f64()).max(1e-3));
            // At its minimal widths in the last step: analysed in parts.
            let parts = |d: &DesignBox| {
                (last && split_dimension(&d.region, &design_eps).is_none())
                    .then_some(settings.part_splits)
            };
            let outcomes = if let Some(remote) = remote.as_deref_mut() {
                let requests: Vec<DesignRequest> = batch
                    .iter()
                    .map(|d| DesignRequest {
                        design: d.clone(),
                        pose: budgeted.clone(),
                        inherit: settings.inherit,
                        parts: parts(d),
                    })
                    .collect();
                checked(remote(&requests), &batch).map_err(SynthesisError::Remote)?
            } else {
                batch
                    .par_iter()
                    .map(|d| decide(problem, &budgeted, settings.inherit, d, parts(d)))
                    .collect::<Result<Vec<_>, _>>()?
            };
            if outcomes
                .iter()
                .any(|(o, _)| matches!(o, Outcome::Unfinished))
            {
                // The whole batch again on resumption: the same batches, and
                // so the same boxes in the same order, as a run not stopped.
                state.pending.splice(0..0, batch);
                state.status = Status::TimedOut;
                break;
            }
            analyses += take as u64;
            report.analyses += take as u64;
            for (d, (outcome, evaluated)) in batch.into_iter().zip(outcomes) {
                report.pose_boxes += evaluated;
                match outcome {
                    Outcome::Solution => state.solutions.push(d.region),
                    Outcome::Rejected(r) => state.rejected.push(r),
                    Outcome::Unfinished => {
                        unreachable!("a batch with an unfinished analysis is put back")
                    }
                    Outcome::Open(open) => match split_dimension(&d.region, &design_eps) {
                        Some(dim) => {
                            let (a, b) = d.region.bisect(dim);
                            state.pending.push(DesignBox {
                                region: a,
                                open: open.clone(),
                            });
                            state.pending.push(DesignBox { region: b, open });
                        }
                        None => state.undetermined.push(DesignBox {
                            region: d.region,
                            open,
                        }),
                    },
                }
            }
            let report_now = SynthesisProgress {
                analyses,
                volumes: state.volumes(),
                synthesis: &state,
            };
            if !progress(&report_now) {
                state.status = Status::Interrupted;
                break;
            }
        }
        if state.status != Status::Complete {
            report.elapsed_s += step_start.elapsed().as_secs_f64();
            store_report(&mut state, k, report);
            break;
        }
        if last {
            certify_last(problem, &pose, &mut state)?;
        }
        report.elapsed_s += step_start.elapsed().as_secs_f64();
        let v = state.volumes();
        report.solution_volume = v.solution;
        report.rejected_volume = v.rejected;
        report.undetermined_volume = v.undetermined;
        store_report(&mut state, k, report);
        state.step += 1;
        if !last {
            state.pending = std::mem::take(&mut state.undetermined);
        }
    }
    state.elapsed_s = elapsed_before + start.elapsed().as_secs_f64();
    Ok(state)
}

/// The outcomes of a remote evaluation of `batch` if they are one per box
/// and each rejection names its box.
fn checked(
    answers: Result<Vec<DesignAnswer>, String>,
    batch: &[DesignBox],
) -> Result<Vec<(Outcome, u64)>, String> {
    let answers = answers?;
    if answers.len() != batch.len() {
        return Err(format!(
            "the workers returned {} answers for {} design boxes",
            answers.len(),
            batch.len()
        ));
    }
    let wrong = |(a, d): (&DesignAnswer, &DesignBox)| matches!(&a.outcome, Outcome::Rejected(r) if r.region != d.region);
    if answers.iter().zip(batch).any(wrong) {
        return Err("a worker's rejection names another design box".into());
    }
    Ok(answers
        .into_iter()
        .map(|a| (a.outcome, a.evaluated))
        .collect())
}

fn store_report(state: &mut Synthesis, k: u32, report: StepReport) {
    if let Some(r) = state.steps.get_mut(k as usize) {
        *r = report;
    } else {
        state.steps.push(report);
    }
}

/// Design points tried for a counterexample in a box: its centre and
/// corners (at most 2⁴ of them).
fn design_candidates(region: &IntervalBox) -> Vec<Vec<f64>> {
    let moving: Vec<usize> = (0..region.dim())
        .filter(|&k| region.0[k].width() > 0.0)
        .take(4)
        .collect();
    let mut out = vec![region.mid()];
    for code in 0..(1u32 << moving.len()) {
        let mut p = region.mid();
        for (bit, &k) in moving.iter().enumerate() {
            p[k] = if code & (1 << bit) == 0 {
                region.0[k].lo()
            } else {
                region.0[k].hi()
            };
        }
        out.push(p);
    }
    out
}

/// At the last step: every undetermined design box holding a proven
/// failing design becomes not certifiable.
fn certify_last(
    problem: &SynthesisTask,
    pose: &PaveSettings,
    state: &mut Synthesis,
) -> Result<(), SynthesisError> {
    if pose.counterexamples == 0 {
        return Ok(());
    }
    let boxes = std::mem::take(&mut state.undetermined);
    let found = boxes
        .par_iter()
        .map(
            |d| -> Result<Option<(Vec<f64>, Counterexample)>, SynthesisError> {
                let open: Vec<&IntervalBox> = d.open.iter().map(|b| &b.region).collect();
                let designs = design_candidates(&d.region);
                // The analysis's budget of candidates, shared by the designs.
                let per_design = (pose.counterexamples / designs.len() as u32).max(1);
                for design in designs {
                    let point: Vec<Interval> = design.iter().map(|&x| Interval::point(x)).collect();
                    let task = Task {
                        robot: design_robot(&problem.task.robot, &problem.variables, &point),
                        region: problem.task.region.clone(),
                        constraints: problem.task.constraints.clone(),
                    };
                    if let Some(c) = find_counterexample(&task, &open, per_design)? {
                        return Ok(Some((design, c)));
                    }
                }
                Ok(None)
            },
        )
        .collect::<Result<Vec<_>, _>>()?;
    for (d, f) in boxes.into_iter().zip(found) {
        match f {
            Some((design, counterexample)) => state.not_certifiable.push(NotCertifiable {
                region: d.region,
                design,
                counterexample,
            }),
            None => state.undetermined.push(d),
        }
    }
    Ok(())
}
