//! A synthesis job's run: checkpoints written atomically during it (every
//! `checkpoint_every_s`, with a digest), and resumption from one only if
//! its inputs are the job's (robot, workspace, constraints with meshes by
//! digest, pose ε and the settings that shape boxes, the variables, the
//! steps, inheritance, the counterexample search). Budgets and the output
//! folder are not inputs: a run may resume with more time.

use super::nodes::decide_nodes;
use super::remote::RemoteDesigns;
use super::search::{synthesize_resume_with, Synthesis, SynthesisProgress};
use super::variables::design_space;
use super::{SynthesisError, SynthesisJob};
use crate::job::{first_difference, read_digested, write_digested, Job};
use crate::solver::Status;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::path::PathBuf;
use std::time::Instant;

const FORMAT: &str = "funis-synthesis-checkpoint-1";

#[derive(Serialize, Deserialize)]
struct Body {
    inputs: Value,
    state: Synthesis,
}

impl SynthesisJob {
    /// Where the run writes its checkpoint.
    #[must_use]
    pub fn checkpoint(&self) -> PathBuf {
        self.output_dir.join("synthesis_checkpoint.json")
    }

    /// What the result depends on (module documentation), as JSON.
    #[must_use]
    pub fn inputs(&self) -> Value {
        let task = &self.problem.task;
        let analysis = Job::for_region(
            task.robot.clone(),
            task.constraints.clone(),
            task.region.clone(),
            self.settings.pose.clone(),
        );
        json!({
            "analysis": analysis.inputs(),
            "variables": self.problem.variables,
            "steps": self.settings.steps,
            "inherit": self.settings.inherit,
            "part_splits": self.settings.part_splits,
            "counterexamples": self.settings.pose.counterexamples,
        })
    }

    /// The state saved in the job's checkpoint, if its inputs are the job's
    /// (all but the pose ε with `refine`) and its design boxes partition the
    /// design space; with `refine`, its undetermined design boxes re-opened
    /// in its last step, to be analysed at the job's pose ε.
    ///
    /// # Errors
    ///
    /// [`SynthesisError::Checkpoint`] for a file that does not read or whose
    /// digest fails, [`SynthesisError::Mismatch`] naming the first input
    /// that differs.
    pub fn read_checkpoint(&self, refine: bool) -> Result<Synthesis, SynthesisError> {
        let path = self.checkpoint();
        let body: Body = read_digested(&path, FORMAT)?;
        let (mut then, mut now) = (body.inputs, self.inputs());
        if refine {
            for v in [&mut then, &mut now] {
                if let Some(Value::Object(a)) = v.get_mut("analysis") {
                    a.remove("eps");
                }
            }
        }
        if let Some(d) = first_difference("", &then, &now) {
            let hint = if d.starts_with("analysis.eps") {
                "refine with --refine-eps to change the pose ε, or run without --resume to start over"
            } else {
                "run without --resume to start over"
            };
            return Err(SynthesisError::Mismatch(format!("{d} ({hint})")));
        }
        let s = &body.state;
        let boxes: Vec<_> = s
            .solutions
            .iter()
            .chain(s.rejected.iter().map(|r| &r.region))
            .chain(s.not_certifiable.iter().map(|r| &r.region))
            .chain(s.undetermined.iter().chain(&s.pending).map(|d| &d.region))
            .collect();
        crate::solver::check_partition(&s.initial, &boxes).map_err(|message| {
            SynthesisError::Checkpoint(crate::job::CheckpointError::Format { path, message })
        })?;
        let mut state = body.state;
        if refine {
            let last = self.settings.steps.max(1) - 1;
            state.step = state.step.min(last);
            let open = std::mem::take(&mut state.undetermined);
            state.pending.extend(open);
            state.nodes.clear();
        }
        Ok(state)
    }

    /// Runs the synthesis from scratch or continues `resume` (read by
    /// [`SynthesisJob::read_checkpoint`]), writing checkpoints during the
    /// run and at its end.
    ///
    /// # Errors
    ///
    /// [`SynthesisError`]: the analyses' errors, a checkpoint that cannot be
    /// written.
    pub fn run(
        &self,
        resume: Option<Synthesis>,
        progress: &mut dyn FnMut(&SynthesisProgress) -> bool,
    ) -> Result<Synthesis, SynthesisError> {
        self.run_with(resume, progress, None)
    }

    /// [`SynthesisJob::run`], with the analyses of the design boxes made
    /// by `remote` if given (workers of a cluster; the same result).
    ///
    /// # Errors
    ///
    /// Those of [`SynthesisJob::run`], and [`SynthesisError::Remote`].
    pub fn run_with(
        &self,
        resume: Option<Synthesis>,
        progress: &mut dyn FnMut(&SynthesisProgress) -> bool,
        remote: Option<&mut RemoteDesigns<'_>>,
    ) -> Result<Synthesis, SynthesisError> {
        let space = design_space(&self.problem.variables);
        let state = resume.unwrap_or_else(|| {
            Synthesis::start(space.clone(), vec![space], &self.problem.task.region)
        });
        let inputs = self.inputs();
        let path = self.checkpoint();
        let mut last = Instant::now();
        let mut failure = None;
        let mut checkpointed = |p: &SynthesisProgress| {
            if last.elapsed().as_secs_f64() >= self.checkpoint_every_s {
                if let Err(e) = save(&path, &inputs, p.synthesis) {
                    failure = Some(e);
                    return false;
                }
                last = Instant::now();
            }
            progress(p)
        };
        let result = synthesize_resume_with(
            &self.problem,
            &self.settings,
            state,
            &mut checkpointed,
            remote,
        )?;
        if let Some(e) = failure {
            return Err(e);
        }
        let mut result = result;
        if result.status == Status::Complete && result.nodes.is_empty() {
            result.nodes = decide_nodes(&self.problem, &self.settings, &result)?;
        }
        save(&path, &inputs, &result)?;
        Ok(result)
    }
}

fn save(path: &std::path::Path, inputs: &Value, state: &Synthesis) -> Result<(), SynthesisError> {
    #[derive(Serialize)]
    struct BodyRef<'a> {
        inputs: &'a Value,
        state: &'a Synthesis,
    }
    Ok(write_digested(path, FORMAT, &BodyRef { inputs, state })?)
}
