//! The analysis process v1 (thesis 5.6, fig. 5.1; SPEC 6.2): bisect the
//! task's box, decide every constraint on every box (inheriting what is
//! proven), and conclude valid / invalid / undetermined — or not
//! certifiable, when the boxes left open hold a proven counterexample robot
//! (`counterexample.rs`). It computes and stores nothing: the caller
//! (`crate::job`) writes checkpoints and results.

use super::{
    candidate_stride, conclude, diagnose, find_counterexample, inside_margins, Analysis,
    AnalysisError, AnalysisVerdict, PreparedTask, Task,
};
use crate::interval::IntervalBox;
use crate::robot::{MAX_POSITION, POSE_DIM, POSE_NAMES};
use crate::solver::{
    pave_resume_with, Failure, LeafStore, PaveSettings, Paving, PendingBox, Progress,
    RemoteEvaluator, Status,
};

/// Why no paving can measure `region`, if so: a side with an infinite
/// bound, a position beyond ±[`MAX_POSITION`] m or an angle beyond ±2π (one
/// turn: wider ranges repeat the same orientations, and bisecting them never
/// ends), or widths whose product (the volume every count is a share of)
/// overflows the floats.
pub(crate) fn workspace_problem(region: &IntervalBox) -> Option<String> {
    for (k, x) in region.0.iter().enumerate() {
        let name = POSE_NAMES.get(k).copied().unwrap_or("an extra coordinate");
        if !x.lo().is_finite() || !x.hi().is_finite() {
            return Some(format!("{name} is unbounded: give finite bounds (m, rad)"));
        }
        if k < 3 && x.mag() > MAX_POSITION {
            return Some(format!("{name} reaches beyond ±{MAX_POSITION:e} m"));
        }
        if (3..POSE_DIM).contains(&k) && x.mag() > 2.0 * std::f64::consts::PI + 1e-9 {
            return Some(format!(
                "{name} reaches beyond ±360° (one turn: a wider range repeats the same orientations)"
            ));
        }
    }
    let widths = region.0.iter().map(|x| x.width()).filter(|w| *w > 0.0);
    (!widths.product::<f64>().is_finite())
        .then(|| "its volume overflows the floats: give the task's bounds, not ±1e300".to_string())
}

/// Decides `task` with `settings` (ε one per dimension of its box), from
/// scratch or continuing `start` (a paving of the same task: the caller
/// checks that it is).
///
/// # Errors
///
/// [`AnalysisError`] for a mesh that no longer reads, a box without the
/// pose's dimensions, ε of the wrong length or not positive, or a workspace
/// that no paving can measure ([`workspace_problem`]).
pub fn analyze(
    task: &Task,
    settings: &PaveSettings,
    start: Option<Paving>,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<Analysis, AnalysisError> {
    analyze_with(task, settings, start, progress, None, None)
}

/// [`analyze`], with the paving's batches evaluated by `remote` if given
/// (workers of a cluster, `remote.rs`): the same paving and verdict as a
/// local run. The counterexample search, the margins and the diagnosis run
/// here. With a `store`, the decided boxes leave memory when it says so
/// (`crate::solver::LeafStore`): the verdict, counts, volumes, witness and
/// counterexample are those of the same run in memory (the search reads
/// the stored undetermined boxes back, one part at a time); the margins of
/// the inside boxes and the diagnosis, which need every box at once, are
/// not computed if any box was stored.
///
/// # Errors
///
/// Those of [`analyze`], [`AnalysisError::Remote`] if the workers failed,
/// with the paving so far, and [`AnalysisError::Stored`] if the store
/// failed.
pub fn analyze_with(
    task: &Task,
    settings: &PaveSettings,
    start: Option<Paving>,
    progress: &mut dyn FnMut(&Progress) -> bool,
    remote: Option<&mut RemoteEvaluator<'_>>,
    mut store: Option<&mut (dyn LeafStore + '_)>,
) -> Result<Analysis, AnalysisError> {
    let prepared = PreparedTask::new(task)?;
    if let Some(reason) = workspace_problem(&task.region) {
        return Err(AnalysisError::Workspace { reason });
    }
    if settings.eps.len() != task.region.dim()
        || settings.eps.iter().any(|e| !e.is_finite() || *e <= 0.0)
    {
        return Err(AnalysisError::Eps {
            found: settings.eps.clone(),
            dim: task.region.dim(),
        });
    }
    let problem = prepared.problem();
    let paving =
        start.unwrap_or_else(|| Paving::start(task.region.clone(), problem.names().to_vec()));
    let design = task.design_clashes()?;
    let (paving, failure) = pave_resume_with(
        &problem,
        settings,
        paving,
        progress,
        remote,
        store.as_deref_mut(),
    );
    match failure {
        Some(Failure::Remote(reason)) => {
            return Err(AnalysisError::Remote {
                reason,
                paving: Box::new(paving),
            })
        }
        Some(Failure::Store(reason)) => return Err(AnalysisError::Stored { reason }),
        None => {}
    }
    let mut analysis = conclude(paving, design);
    let constraints = prepared.constraints();
    let in_memory = analysis.paving.stored.is_empty();
    if settings.margins && in_memory && analysis.paving.status != Status::Interrupted {
        analysis.margins = inside_margins(&constraints, &analysis.paving);
    }
    analysis.culprit = analysis
        .witness
        .as_ref()
        .and_then(|w| constraints[w.constraint].culprit(&w.region.0));
    // Not proven either way for every robot: look for one that fails (not
    // after a request to stop: the search may take seconds).
    if analysis.verdict == AnalysisVerdict::Undetermined
        && analysis.paving.status != Status::Interrupted
    {
        let store = store.as_deref().map(|s| s as &dyn LeafStore);
        let searched = searched_boxes(&analysis.paving, store, settings.counterexamples)?;
        let open: Vec<&IntervalBox> = searched.iter().collect();
        analysis.counterexample = find_counterexample(task, &open, settings.counterexamples)?;
        if analysis.counterexample.is_some() {
            analysis.verdict = AnalysisVerdict::NotCertifiable;
        }
    }
    if in_memory && analysis.paving.status != Status::Interrupted {
        analysis.diagnosis = diagnose(task, &analysis.paving);
    }
    Ok(analysis)
}

/// The open boxes (undetermined, then pending) of a paving that the
/// counterexample search with `candidates` candidates looks in: those it
/// would take of them all ([`candidate_stride`]), the stored ones read back
/// one part at a time. Given these alone, the search is the same.
fn searched_boxes(
    paving: &Paving,
    store: Option<&dyn LeafStore>,
    candidates: u32,
) -> Result<Vec<IntervalBox>, AnalysisError> {
    let n = paving.counts().undetermined as usize + paving.pending.len();
    let Some(stride) = candidate_stride(n, candidates) else {
        return Ok(Vec::new());
    };
    let mut k = 0usize;
    let mut chosen = Vec::new();
    let mut take = |b: &PendingBox| {
        if k % stride == 0 {
            chosen.push(b.region.clone());
        }
        k += 1;
    };
    paving
        .for_each_undetermined(store, &mut take)
        .map_err(|reason| AnalysisError::Stored { reason })?;
    paving.pending.iter().for_each(take);
    Ok(chosen)
}
