//! Blame (thesis 5.7.2): how much of the design space each constraint
//! removes, so that a user with few solutions or none knows which
//! requirement to relax.
//!
//! The incremental indicator: the solutions of constraint 1 alone are
//! searched in the whole design space, those of constraint `i` in the
//! solutions of constraints 1 to `i − 1` only (their boxes satisfy the
//! earlier constraints over the whole workspace, so only constraint `i` is
//! analysed on them); constraint `i` is blamed for the solution volume it
//! removes. Its flaw (the thesis's): of two constraints that exclude each
//! other, the later one is blamed.
//!
//! The concurrent approach (thesis 5.7.2, its first): each constraint's
//! solutions searched alone in the whole design space, so that constraints
//! that exclude each other show as two large solution sets whose
//! intersection (the job's synthesis) is small. Slower: every search starts
//! from the whole space.

use super::decide::SynthesisTask;
use super::search::{synthesize_resume, Synthesis, SynthesisProgress, SynthesisSettings};
use super::variables::design_space;
use super::SynthesisError;
use serde::{Deserialize, Serialize};

/// What one constraint removes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BlameEntry {
    /// Index of the constraint in the job.
    pub constraint: usize,
    /// Its kind.
    pub name: String,
    /// Solution volume of this and the earlier constraints.
    pub solution_volume: f64,
    /// Undetermined volume left by this constraint's search.
    pub undetermined_volume: f64,
    /// Solution volume removed by this constraint: the earlier
    /// constraints' solution volume (the design space's for the first)
    /// minus this one's.
    pub removed_volume: f64,
}

/// How the blame is computed (module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BlameMode {
    /// Constraint `i` searched in the solutions of the earlier ones.
    Incremental,
    /// Every constraint searched alone in the whole design space.
    Concurrent,
}

/// The blame of every constraint of `problem`, in their order (module
/// documentation): for `Concurrent`, each entry's removed volume is the
/// design space's minus that constraint's own solution volume. `progress`
/// sees each constraint's search.
///
/// # Errors
///
/// [`SynthesisError`] as [`synthesize_resume`].
pub fn blame(
    problem: &SynthesisTask,
    settings: &SynthesisSettings,
    mode: BlameMode,
    progress: &mut dyn FnMut(&SynthesisProgress) -> bool,
) -> Result<Vec<BlameEntry>, SynthesisError> {
    let space = design_space(&problem.variables);
    let mut roots = vec![space.clone()];
    // The earlier constraints' solution volume: none yet, the design space's.
    let mut before = None;
    let mut out = Vec::new();
    for (index, constraint) in problem.task.constraints.iter().enumerate() {
        let mut one = problem.clone();
        one.task.constraints = vec![constraint.clone()];
        if mode == BlameMode::Concurrent {
            roots = vec![space.clone()];
        }
        let state = Synthesis::start(space.clone(), roots, &problem.task.region);
        let result = synthesize_resume(&one, settings, state, progress)?;
        let v = result.volumes();
        out.push(BlameEntry {
            constraint: index,
            name: constraint.name().to_string(),
            solution_volume: v.solution,
            undetermined_volume: v.undetermined,
            removed_volume: before.unwrap_or(v.total) - v.solution,
        });
        if mode == BlameMode::Incremental {
            before = Some(v.solution);
        }
        roots = result.solutions;
    }
    Ok(out)
}
