//! What becomes of one box of a paving: each constraint still open is
//! evaluated on it (inheriting what is proven on its ancestors), and the box
//! is decided, left undetermined below ε, or bisected. The outcome is a pure
//! function of the box and the problem, so a batch may be evaluated on any
//! thread or machine ([`evaluate_batch`]) and applied in batch order by the
//! paver (`pave.rs`).

use super::{
    bisection::{choose_dimension, is_small},
    shaving::shave,
    Bisection, Constraint, OutsideBox, PaveSettings, PendingBox, Verdict,
};
use crate::interval::IntervalBox;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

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
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    pub(super) kind: Kind,
    pub(super) removed: Vec<OutsideBox>,
    pub(super) settled: f64,
}

impl Outcome {
    /// The two halves of a bisected box, still pending.
    #[must_use]
    pub fn halves(&self) -> Option<[&PendingBox; 2]> {
        match &self.kind {
            Kind::Split(a, b) => Some([a, b]),
            _ => None,
        }
    }

    /// Whether every box of the outcome lies in `item`'s: what the paver
    /// checks of outcomes computed elsewhere (another process or machine)
    /// before it applies them, so that an outcome paired with the wrong box
    /// cannot be stored as that box's.
    #[must_use]
    pub fn lies_in(&self, item: &PendingBox) -> bool {
        let within = |b: &IntervalBox| b.subset(&item.region);
        self.removed.iter().all(|r| within(&r.region))
            && match &self.kind {
                Kind::Inside(b) => within(b),
                Kind::Outside(b) => within(&b.region),
                Kind::Undetermined(b) => within(&b.region),
                Kind::Split(a, b) => within(&a.region) && within(&b.region),
            }
    }
}

/// The decided part of a box, or its two halves.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(super) enum Kind {
    /// Proven inside every constraint (what is left of the box).
    Inside(IntervalBox),
    /// Proven outside a constraint.
    Outside(OutsideBox),
    /// Below ε and not decided, with the constraints proven on it.
    Undetermined(PendingBox),
    /// Bisected: the two halves, still pending.
    Split(PendingBox, PendingBox),
}

/// The outcomes of `batch` in its order, evaluated in parallel on the
/// current rayon pool; `active` are the dimensions volumes are measured in
/// ([`super::Paving::active_dimensions`]).
#[must_use]
pub fn evaluate_batch(
    problem: &Problem<'_>,
    settings: &PaveSettings,
    active: &[bool],
    batch: Vec<PendingBox>,
) -> Vec<Outcome> {
    batch
        .into_par_iter()
        .map(|item| process(problem, settings, active, item))
        .collect()
}

pub(super) fn process(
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
