//! Jobs (issue 13): a task with its files, output folder and paver settings
//! — job files, checkpoints and the run that writes them. The analysis
//! below knows nothing of files.

mod box_parts;
mod checkpoint;
mod job_file;
mod resume;

pub use box_parts::{
    decode_part, encode_part, parts_dir, PartStore, DEFAULT_BOXES_IN_MEMORY, PARTS_DIR,
};
pub use checkpoint::{
    read_checkpoint, read_digested, write_atomically, write_checkpoint, write_digested, Checkpoint,
    CheckpointError,
};
pub use job_file::{parse_job, read_job};
pub(crate) use job_file::{parse_job_with, JobKind};
pub(crate) use resume::first_difference;
pub use resume::{resumed_paving, DEFAULT_CHECKPOINT_EVERY_S};

use crate::analysis::{analyze_with, Analysis, AnalysisError, Task};
use crate::constraints::ConstraintSpec;
use crate::interval::IntervalBox;
use crate::robot::Robot;
use crate::solver::{LeafStore, PaveSettings, Paving, Progress, RemoteEvaluator, Traversal};
use resume::Checkpointer;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Settings of a job to replace ([`Job::with_settings`]); `None` keeps the
/// job's.
#[derive(Clone, Debug, Default)]
pub struct SettingsChange {
    /// ε of the position dimensions (m).
    pub eps_position: Option<f64>,
    /// ε of the orientation dimensions (rad).
    pub eps_orientation: Option<f64>,
    /// The box budget of a run.
    pub max_boxes: Option<u64>,
    /// The time budget of a run (s).
    pub max_time_s: Option<f64>,
    /// Certify or exhaustive.
    pub traversal: Option<Traversal>,
    /// Candidates of the counterexample search.
    pub counterexamples: Option<u32>,
    /// Whether to bound the margins of the inside boxes.
    pub margins: Option<bool>,
    /// The output folder (and the checkpoint in it).
    pub output_dir: Option<PathBuf>,
    /// Decided boxes held in memory before they are written to a part.
    pub boxes_in_memory: Option<u64>,
}

/// An analysis job: a task, where it came from, its settings and outputs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Job {
    /// A name for reports.
    pub name: String,
    /// Where the robot was read from.
    pub robot_file: PathBuf,
    /// The robot, the required workspace (a pose box `[x, y, z, roll,
    /// pitch, yaw]`, m and rad) and the constraints.
    pub task: Task,
    /// Paver settings (ε, bisection, traversal, budgets).
    pub settings: PaveSettings,
    /// Folder for results and checkpoints.
    pub output_dir: PathBuf,
    /// Where to write checkpoints during the run (atomically), if anywhere.
    pub checkpoint: Option<PathBuf>,
    /// Seconds between checkpoints.
    pub checkpoint_every_s: f64,
    /// Decided boxes held in memory: beyond, they are written to Parquet
    /// parts in the output folder (`box_parts.rs`), if the job has a
    /// checkpoint file.
    #[serde(default = "default_boxes_in_memory")]
    pub boxes_in_memory: u64,
}

fn default_boxes_in_memory() -> u64 {
    DEFAULT_BOXES_IN_MEMORY
}

/// Errors of a job's run.
#[derive(Debug, thiserror::Error)]
pub enum JobError {
    /// The analysis could not run.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// A checkpoint could not be read or written.
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
    /// A checkpoint does not belong to this job.
    #[error("the checkpoint does not match this job: {0}")]
    Mismatch(String),
}

impl Job {
    /// A job paving `region` for `robot` (no file, results in memory).
    #[must_use]
    pub fn for_region(
        robot: Robot,
        constraints: Vec<ConstraintSpec>,
        region: IntervalBox,
        settings: PaveSettings,
    ) -> Job {
        Job {
            name: robot.name.clone(),
            robot_file: PathBuf::new(),
            task: Task {
                robot,
                region,
                constraints,
            },
            settings,
            output_dir: PathBuf::from("."),
            checkpoint: None,
            checkpoint_every_s: DEFAULT_CHECKPOINT_EVERY_S,
            boxes_in_memory: DEFAULT_BOXES_IN_MEMORY,
        }
    }

    /// A copy with the settings of `change` replaced (the checkpoint follows
    /// the output folder).
    #[must_use]
    pub fn with_settings(&self, change: SettingsChange) -> Job {
        let mut job = self.clone();
        if let Some(e) = change.eps_position {
            job.settings.eps[..3].fill(e);
        }
        if let Some(e) = change.eps_orientation {
            job.settings.eps[3..6].fill(e);
        }
        let s = &mut job.settings;
        s.max_boxes = change.max_boxes.or(s.max_boxes);
        s.max_time_s = change.max_time_s.or(s.max_time_s);
        s.traversal = change.traversal.unwrap_or(s.traversal);
        s.counterexamples = change.counterexamples.unwrap_or(s.counterexamples);
        s.margins = change.margins.unwrap_or(s.margins);
        job.boxes_in_memory = change.boxes_in_memory.unwrap_or(job.boxes_in_memory);
        if let Some(dir) = change.output_dir {
            job.checkpoint = Some(dir.join("checkpoint.json"));
            job.output_dir = dir;
        }
        job
    }

    /// Runs the job's analysis from scratch, or continues `resume` (a
    /// checkpoint of the same job, checked by [`resumed_paving`]; with
    /// `refine`, its undetermined boxes are bisected further at the job's ε,
    /// which may be smaller than the checkpoint's). Checkpoints are written
    /// to the job's checkpoint file during the run and at its end.
    ///
    /// # Errors
    ///
    /// [`JobError`]: the analysis's errors, a checkpoint that does not match
    /// or cannot be written.
    pub fn run(
        &self,
        resume: Option<Checkpoint>,
        refine: bool,
        progress: &mut dyn FnMut(&Progress) -> bool,
    ) -> Result<Analysis, JobError> {
        self.run_with(resume, refine, progress, None)
    }

    /// [`Job::run`], with the paving's batches evaluated by `remote` if
    /// given (`crate::analysis::analyze_with`). If the workers fail, the
    /// paving so far is checkpointed before the error is returned: a run
    /// resumed from it loses nothing.
    ///
    /// A job with a checkpoint file keeps at most `boxes_in_memory` decided
    /// boxes in memory: beyond, they go to Parquet parts in its output
    /// folder ([`PartStore`]), and once a paving has parts, all its decided
    /// boxes do by the end of the run.
    ///
    /// # Errors
    ///
    /// Those of [`Job::run`], [`AnalysisError::Remote`], and
    /// [`JobError::Mismatch`] for a refinement of a paving with parts.
    pub fn run_with(
        &self,
        resume: Option<Checkpoint>,
        refine: bool,
        progress: &mut dyn FnMut(&Progress) -> bool,
        remote: Option<&mut RemoteEvaluator<'_>>,
    ) -> Result<Analysis, JobError> {
        if refine && resume.as_ref().is_some_and(|c| !c.paving.stored.is_empty()) {
            return Err(JobError::Mismatch(format!(
                "the checkpoint's boxes are stored in parts ({}), which a refinement cannot \
                 reopen: run the job again at the smaller ε",
                parts_dir(&self.output_dir).display()
            )));
        }
        let start = resume
            .map(|checkpoint| resumed_paving(self, checkpoint, refine))
            .transpose()?;
        let mut store = self.checkpoint.as_ref().map(|_| {
            PartStore::new(
                parts_dir(&self.output_dir),
                self.task.region.dim(),
                self.boxes_in_memory,
                self.checkpoint_every_s,
            )
        });
        if let Some(store) = &store {
            let empty = Paving::start(self.task.region.clone(), Vec::new());
            store
                .adopt(start.as_ref().unwrap_or(&empty))
                .map_err(|reason| AnalysisError::Stored { reason })?;
        }
        let mut checkpointer = Checkpointer::new(self);
        let mut failure = None;
        let run = analyze_with(
            &self.task,
            &self.settings,
            start,
            &mut |p| {
                if let Err(e) = checkpointer.maybe_save(p.paving) {
                    failure = Some(e);
                    return false;
                }
                progress(p)
            },
            remote,
            store.as_mut().map(|s| s as &mut dyn LeafStore),
        );
        if let Err(AnalysisError::Remote { paving, .. }) = &run {
            checkpointer.save(paving)?;
        }
        let mut analysis = run?;
        if let Some(e) = failure {
            return Err(e.into());
        }
        if let Some(store) = store
            .as_mut()
            .filter(|_| !analysis.paving.stored.is_empty())
        {
            let paving = &mut analysis.paving;
            paving
                .store_leaves(store)
                .and_then(|()| store.settle(paving, true))
                .map_err(|reason| AnalysisError::Stored { reason })?;
        }
        checkpointer.save(&analysis.paving)?;
        analysis.writing_s = checkpointer.writing_s + store.map_or(0.0, |s| s.waited_s());
        Ok(analysis)
    }
}
