//! The branch-and-prune paver (thesis Algo. 2.1 and 2.2, SPEC 2.2–2.5).
//!
//! Boxes are processed in batches of a fixed size; the boxes of a batch are
//! evaluated in parallel with rayon and their outcomes applied in batch
//! order. Because the batch size does not depend on the number of threads,
//! the paving, the witness and every count are the same with one thread or
//! many.
//!
//! The order is breadth first (the oldest, largest pending boxes first) while
//! fewer than [`FRONTIER`] boxes are pending, depth first (the newest first)
//! beyond: a run stopped by a budget has then decided boxes spread over the
//! whole workspace, not one corner of it, and memory stays bounded by the
//! frontier plus the depth of the tree. The next batch is a function of the
//! pending boxes alone, so a resumed run processes the batches of an
//! uninterrupted one, and a complete paving holds the same boxes in any
//! order.
//!
//! The paver computes; it stores nothing. Its caller sees the paving after
//! every batch ([`Progress::paving`]) and writes checkpoints if it wants
//! to (the job layer does, `workspace::analysis`).

use super::{
    bisection::{choose_dimension, is_small},
    shaving::shave,
    Bisection, Constraint, Measure, OutsideBox, Paving, PendingBox, Status, UnknownName, Verdict,
};
use crate::interval::IntervalBox;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Pending boxes below which the paver goes breadth first (see the module
/// documentation): 16 384 boxes, a few megabytes in memory and checkpoints.
pub const FRONTIER: usize = 16_384;

/// Goal of the traversal (thesis 2.1.6).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Traversal {
    /// Stop at the first outside box, which is returned as the witness
    /// ("fail-first", to certify that the whole box satisfies the
    /// constraints).
    Certify,
    /// Decide the whole box.
    #[default]
    Exhaustive,
}

impl Traversal {
    /// The traversal named `certify` or `exhaustive`.
    ///
    /// # Errors
    ///
    /// [`UnknownName`] for another name.
    pub fn from_name(name: &str) -> Result<Traversal, UnknownName> {
        match name {
            "certify" => Ok(Traversal::Certify),
            "exhaustive" => Ok(Traversal::Exhaustive),
            other => Err(UnknownName {
                what: "traversal",
                name: other.into(),
                known: "certify or exhaustive",
            }),
        }
    }
}

/// Settings of a paver run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PaveSettings {
    /// Threshold per dimension (same units as the box: m, rad).
    pub eps: Vec<f64>,
    /// Stopping measure.
    pub measure: Measure,
    /// Bisection rule.
    pub bisection: Bisection,
    /// Traversal goal.
    pub traversal: Traversal,
    /// 3B shaving with this many slices per side (0: off).
    pub shaving_slices: u32,
    /// Stop once this many boxes have been evaluated in this run (a resumed
    /// run gets the budget afresh; checked between batches, so up to
    /// `batch_size − 1` more may be).
    pub max_boxes: Option<u64>,
    /// Stop after this wall time in this run (s; a resumed run gets it afresh).
    pub max_time_s: Option<f64>,
    /// Boxes evaluated in parallel per step; fixed so that results do not
    /// depend on the number of threads.
    pub batch_size: usize,
    /// Candidates (robot and pose) an analysis left undetermined tries as
    /// counterexamples (`crate::analysis::find_counterexample`; 0: none).
    #[serde(default = "default_counterexamples")]
    pub counterexamples: u32,
    /// Whether an analysis bounds the margins of its inside boxes
    /// (`crate::analysis::inside_margins`: about one more evaluation of each
    /// statics and length constraint per inside box).
    #[serde(default = "default_margins")]
    pub margins: bool,
}

/// Margins by default: yes.
fn default_margins() -> bool {
    true
}

/// Candidates of the counterexample search by default: 256 (a few
/// milliseconds with segment cables, tenths of a second with catenary ones).
fn default_counterexamples() -> u32 {
    256
}

impl PaveSettings {
    /// Default settings for a box of the given thresholds.
    #[must_use]
    pub fn new(eps: Vec<f64>) -> PaveSettings {
        PaveSettings {
            eps,
            measure: Measure::Normal,
            bisection: Bisection::LargestFirst,
            traversal: Traversal::Exhaustive,
            shaving_slices: 0,
            max_boxes: None,
            max_time_s: None,
            batch_size: 256,
            counterexamples: default_counterexamples(),
            margins: default_margins(),
        }
    }
}

impl PaveSettings {
    /// Default settings for thresholds `eps` with the bisection rule and
    /// traversal named (as in job files) and budgets.
    ///
    /// # Errors
    ///
    /// [`UnknownName`] for a name that names no rule or traversal.
    pub fn named(
        eps: Vec<f64>,
        bisection: &str,
        traversal: &str,
        max_boxes: Option<u64>,
        max_time_s: Option<f64>,
    ) -> Result<PaveSettings, UnknownName> {
        let mut s = PaveSettings::new(eps);
        s.bisection = Bisection::from_name(bisection)?;
        s.traversal = Traversal::from_name(traversal)?;
        s.max_boxes = max_boxes;
        s.max_time_s = max_time_s;
        Ok(s)
    }
}

/// What a progress callback sees after every batch.
#[derive(Clone, Copy, Debug)]
pub struct Progress<'a> {
    /// Boxes evaluated so far.
    pub evaluated: u64,
    /// Fraction of the initial volume decided or below ε (0 to 1).
    pub fraction_done: f64,
    /// Inside, outside and undetermined boxes so far.
    pub inside: u64,
    /// Outside boxes so far.
    pub outside: u64,
    /// Undetermined boxes so far.
    pub undetermined: u64,
    /// The paving as it stands (e.g. to write a checkpoint of it).
    pub paving: &'a Paving,
}

/// A problem for the paver: the conjunction of constraints, cheapest first.
pub struct Problem<'a> {
    constraints: Vec<(usize, &'a dyn Constraint)>,
    names: Vec<String>,
    /// Per constraint (index order), the bits its proof of inside sets.
    proves: Vec<u64>,
}

impl<'a> Problem<'a> {
    /// The conjunction of `constraints` (at most 64); indices in pavings refer
    /// to this order, evaluation follows increasing [`Constraint::cost`].
    ///
    /// # Panics
    ///
    /// If more than 64 constraints are given.
    #[must_use]
    pub fn new(constraints: Vec<&'a dyn Constraint>) -> Problem<'a> {
        assert!(constraints.len() <= 64, "at most 64 constraints");
        let names = constraints.iter().map(|c| c.name().to_owned()).collect();
        let mut ordered: Vec<(usize, &dyn Constraint)> =
            constraints.into_iter().enumerate().collect();
        ordered.sort_by_key(|(i, c)| (c.cost(), *i));
        let proves = (0..ordered.len()).map(|i| 1 << i).collect();
        Problem {
            constraints: ordered,
            names,
            proves,
        }
    }

    /// The same problem where constraint `i` proven inside a box proves
    /// constraint `j` inside it too, for every `(i, j)` of `pairs` (indices as
    /// given to [`Problem::new`]; `crate::constraints::implications` gives
    /// them): `j` is then not evaluated on that box or its children.
    ///
    /// # Panics
    ///
    /// If an index is out of range.
    #[must_use]
    pub fn with_implications(mut self, pairs: &[(usize, usize)]) -> Problem<'a> {
        for &(i, j) in pairs {
            assert!(j < self.proves.len(), "constraint {j} out of range");
            self.proves[i] |= 1 << j;
        }
        self
    }

    /// Constraint names in index order.
    #[must_use]
    pub fn names(&self) -> &[String] {
        &self.names
    }

    fn all_proven(&self) -> u64 {
        if self.constraints.len() == 64 {
            u64::MAX
        } else {
            (1u64 << self.constraints.len()) - 1
        }
    }
}

/// What became of one box: its decided part, and the parts its constraints
/// removed as outside, with the volume they settle (computed with the box,
/// in parallel, not when the batch is applied).
struct Outcome {
    kind: Kind,
    removed: Vec<OutsideBox>,
    settled: f64,
}

/// The decided part of a box, or its two halves.
enum Kind {
    Inside(IntervalBox),
    Outside(OutsideBox),
    Undetermined(PendingBox),
    Split(PendingBox, PendingBox),
}

fn process(
    problem: &Problem<'_>,
    settings: &PaveSettings,
    active: &[bool],
    item: PendingBox,
) -> Outcome {
    let mut removed = Vec::new();
    let kind = decide(problem, settings, item, &mut removed);
    let volume = |b: &IntervalBox| b.volume_in(active);
    let settled = removed.iter().map(|r| volume(&r.region)).sum::<f64>()
        + match &kind {
            Kind::Inside(b) => volume(b),
            Kind::Outside(b) => volume(&b.region),
            Kind::Undetermined(b) => volume(&b.region),
            Kind::Split(..) => 0.0,
        };
    Outcome {
        kind,
        removed,
        settled,
    }
}

fn decide(
    problem: &Problem<'_>,
    settings: &PaveSettings,
    item: PendingBox,
    removed: &mut Vec<OutsideBox>,
) -> Kind {
    let PendingBox {
        mut region,
        mut proven,
        next_dim,
    } = item;
    for &(index, constraint) in &problem.constraints {
        if proven & (1 << index) != 0 {
            continue;
        }
        let before = region.clone();
        match constraint.evaluate(&mut region.0) {
            Verdict::Outside => {
                return Kind::Outside(OutsideBox {
                    region: before,
                    constraint: index,
                });
            }
            Verdict::Inside => proven |= problem.proves[index],
            Verdict::Undetermined if settings.shaving_slices > 0 => {
                shave(
                    constraint,
                    &mut region,
                    &settings.eps,
                    settings.shaving_slices,
                );
            }
            Verdict::Undetermined => {}
        }
        // What the constraint contracted or shaved away is proven outside it.
        if region != before {
            removed.extend(before.difference(&region).into_iter().map(|r| OutsideBox {
                region: r,
                constraint: index,
            }));
        }
    }
    if proven == problem.all_proven() {
        return Kind::Inside(region);
    }
    // Only the smear rule looks at the constraints still open.
    let open: Vec<&dyn Constraint> = if settings.bisection == Bisection::Smear {
        problem
            .constraints
            .iter()
            .filter(|(i, _)| proven & (1 << i) == 0)
            .map(|(_, c)| *c)
            .collect()
    } else {
        Vec::new()
    };
    let dim = if is_small(&region, &settings.eps, settings.measure) {
        None
    } else {
        choose_dimension(settings.bisection, &region, &settings.eps, next_dim, &open)
    };
    let Some(dim) = dim else {
        // The box is not bisected: the last chance of each constraint still
        // open, cheapest first.
        for &(index, constraint) in &problem.constraints {
            if proven & (1 << index) != 0 {
                continue;
            }
            match constraint.evaluate_last(&region.0) {
                Verdict::Outside => {
                    return Kind::Outside(OutsideBox {
                        region,
                        constraint: index,
                    });
                }
                Verdict::Inside => proven |= problem.proves[index],
                Verdict::Undetermined => {}
            }
        }
        if proven == problem.all_proven() {
            return Kind::Inside(region);
        }
        return Kind::Undetermined(PendingBox {
            region,
            proven,
            next_dim,
        });
    };
    let (a, b) = region.bisect(dim);
    let next_dim = ((dim + 1) % region.dim()) as u32;
    Kind::Split(
        PendingBox {
            region: a,
            proven,
            next_dim,
        },
        PendingBox {
            region: b,
            proven,
            next_dim,
        },
    )
}

/// Runs (or resumes) a paving until it is complete, a witness is found, or a
/// budget runs out. `progress` is called after every batch on the calling
/// thread; returning `false` stops the run with [`Status::Interrupted`].
///
/// The paving is returned in every case, with the unprocessed boxes in
/// `pending` so that [`pave_resume`] can continue it.
pub fn pave_resume(
    problem: &Problem<'_>,
    settings: &PaveSettings,
    mut paving: Paving,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Paving {
    let start = Instant::now();
    let elapsed_before = paving.elapsed_s;
    let active = paving.active_dimensions();
    let volumes = paving.volumes();
    let total = volumes.total;
    let mut settled_volume = volumes.inside + volumes.outside + volumes.undetermined;
    let batch_size = settings.batch_size.max(1);
    let evaluated_before = paving.evaluated;
    paving.status = Status::Complete;
    while !paving.pending.is_empty() {
        if settings
            .max_boxes
            .is_some_and(|m| paving.evaluated - evaluated_before >= m)
        {
            paving.status = Status::BoxBudgetExhausted;
            break;
        }
        if settings
            .max_time_s
            .is_some_and(|t| start.elapsed().as_secs_f64() >= t)
        {
            paving.status = Status::TimedOut;
            break;
        }
        // Whole batches only, so that a run stopped by a budget and resumed
        // processes exactly the batches of an uninterrupted run.
        let take = batch_size.min(paving.pending.len());
        let breadth_first = paving.pending.len() < FRONTIER;
        // The batch in processing order: the front of the queue, or the top
        // of the stack (the end of the vector) downwards. Its boxes move into
        // the parallel evaluation (they are dropped there, not here).
        let len = paving.pending.len();
        let outcomes: Vec<Outcome> = if breadth_first {
            paving
                .pending
                .par_drain(..take)
                .map(|item| process(problem, settings, &active, item))
                .collect()
        } else {
            paving
                .pending
                .par_drain(len - take..)
                .rev()
                .map(|item| process(problem, settings, &active, item))
                .collect()
        };
        paving.evaluated += take as u64;
        let mut children = Vec::new();
        let mut witness = None;
        for Outcome {
            kind,
            removed,
            settled,
        } in outcomes
        {
            settled_volume += settled;
            match kind {
                Kind::Inside(region) => paving.inside.push(region),
                Kind::Outside(b) => {
                    witness = witness.or_else(|| Some(b.clone()));
                    paving.outside.push(b);
                }
                Kind::Undetermined(b) => paving.undetermined.push(b),
                Kind::Split(a, b) => children.push((a, b)),
            }
            for r in removed {
                witness = witness.or_else(|| Some(r.clone()));
                paving.outside.push(r);
            }
        }
        if breadth_first {
            // At the back of the queue, in batch order.
            for (a, b) in children {
                paving.pending.push_back(a);
                paving.pending.push_back(b);
            }
        } else {
            // The first box of the batch must be processed next, so its
            // children go on top of the stack (pushed last).
            for (a, b) in children.into_iter().rev() {
                paving.pending.push_back(b);
                paving.pending.push_back(a);
            }
        }
        paving.elapsed_s = elapsed_before + start.elapsed().as_secs_f64();
        if settings.traversal == Traversal::Certify && witness.is_some() {
            paving.witness = witness;
            paving.status = Status::WitnessFound;
            break;
        }
        let report = Progress {
            evaluated: paving.evaluated,
            fraction_done: if total > 0.0 {
                (settled_volume / total).min(1.0)
            } else {
                0.0
            },
            inside: paving.inside.len() as u64,
            outside: paving.outside.len() as u64,
            undetermined: paving.undetermined.len() as u64,
            paving: &paving,
        };
        if !progress(&report) {
            paving.status = Status::Interrupted;
            break;
        }
    }
    paving.elapsed_s = elapsed_before + start.elapsed().as_secs_f64();
    paving
}

/// Paves `initial` from scratch; see [`pave_resume`].
///
/// # Example
///
/// ```
/// use funis::interval::{Interval, IntervalBox};
/// use funis::solver::{pave, Constraint, PaveSettings, Problem, Verdict, Status};
/// /// The disc x² + y² ≤ 1.
/// struct Disc;
/// impl Constraint for Disc {
///     fn name(&self) -> &str { "disc" }
///     fn evaluate(&self, b: &mut [Interval]) -> Verdict {
///         let r = b[0].sqr() + b[1].sqr();
///         if r.hi() <= 1.0 { Verdict::Inside } else if r.lo() > 1.0 { Verdict::Outside } else { Verdict::Undetermined }
///     }
/// }
/// let square = IntervalBox::new(vec![Interval::new(-2.0, 2.0); 2]);
/// let paving = pave(&Problem::new(vec![&Disc]), &PaveSettings::new(vec![0.05, 0.05]), square, &mut |_| true);
/// let v = paving.volumes();
/// assert_eq!(paving.status, Status::Complete);
/// assert!(v.inside < std::f64::consts::PI && v.inside + v.undetermined > std::f64::consts::PI);
/// ```
pub fn pave(
    problem: &Problem<'_>,
    settings: &PaveSettings,
    initial: IntervalBox,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Paving {
    let paving = Paving::start(initial, problem.names().to_vec());
    pave_resume(problem, settings, paving, progress)
}

/// Prepares a finished paving for refinement at a smaller ε (SPEC 2.4): its
/// undetermined boxes become pending again; inside and outside boxes are kept
/// and never re-evaluated.
#[must_use]
pub fn refine(mut paving: Paving) -> Paving {
    let boxes = std::mem::take(&mut paving.undetermined);
    paving.pending.extend(boxes);
    paving
}
