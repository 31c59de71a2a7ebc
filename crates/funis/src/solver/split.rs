//! Pavings split into parts and merged back (issue 13): what a distributed
//! run needs. Every box's fate is a function of the box alone (its bounds,
//! the constraints it already satisfies, the next bisection dimension) and
//! of the settings, so the pending boxes of a paving may be continued in any
//! grouping: the merged result holds exactly the boxes of one run. Only the
//! order of its lists and, in a certify run, which outside box was found
//! first depend on the grouping — [`Paving::canonical`] removes that.

use super::{OutsideBox, Paving, PendingBox, Status, StoredLeaves};
use crate::interval::IntervalBox;
use std::cmp::Ordering;

/// A total order on boxes: by their bounds, dimension after dimension.
fn by_bounds(a: &IntervalBox, b: &IntervalBox) -> Ordering {
    a.0.iter()
        .zip(&b.0)
        .map(|(x, y)| x.lo().total_cmp(&y.lo()).then(x.hi().total_cmp(&y.hi())))
        .find(|o| o.is_ne())
        .unwrap_or(Ordering::Equal)
}

impl Paving {
    /// Takes the pending boxes off this paving and deals them into `parts`
    /// pavings (at least one) of the same box and constraints, each with no
    /// decided box yet: continue each (`pave_resume`), then
    /// [`Paving::merge`] them back into this one.
    pub fn split(&mut self, parts: usize) -> Vec<Paving> {
        let parts = parts.max(1);
        let pending = Vec::from(std::mem::take(&mut self.pending));
        let chunk = pending.len().div_ceil(parts).max(1);
        let mut out: Vec<Paving> = pending
            .chunks(chunk)
            .map(|boxes| self.part(boxes.to_vec()))
            .collect();
        while out.len() < parts {
            out.push(self.part(Vec::new()));
        }
        out
    }

    fn part(&self, pending: Vec<PendingBox>) -> Paving {
        Paving {
            initial: self.initial.clone(),
            constraint_names: self.constraint_names.clone(),
            inside: Vec::new(),
            outside: Vec::new(),
            undetermined: Vec::new(),
            stored: StoredLeaves::default(),
            pending: pending.into(),
            witness: None,
            status: Status::Interrupted,
            evaluated: 0,
            elapsed_s: 0.0,
        }
    }

    /// Adds the boxes of `parts` (continued from [`Paving::split`]) to this
    /// paving: their decided and pending boxes, evaluations and time; the
    /// status is complete only if every part is, a witness the first in
    /// [`Paving::canonical`] order.
    pub fn merge(&mut self, parts: Vec<Paving>) {
        let mut statuses = Vec::new();
        for p in parts {
            self.inside.extend(p.inside);
            self.outside.extend(p.outside);
            self.undetermined.extend(p.undetermined);
            self.pending.extend(p.pending);
            self.evaluated += p.evaluated;
            self.elapsed_s += p.elapsed_s;
            if let Some(w) = p.witness {
                let better = self
                    .witness
                    .as_ref()
                    .is_none_or(|v| by_bounds(&w.region, &v.region).is_lt());
                if better {
                    self.witness = Some(w);
                }
            }
            statuses.push(p.status);
        }
        self.status = if self.witness.is_some() {
            Status::WitnessFound
        } else {
            statuses
                .into_iter()
                .find(|s| *s != Status::Complete)
                .unwrap_or(Status::Complete)
        };
    }

    /// The paving with every list in one order (by bounds), so that two
    /// runs over the same boxes compare equal whatever their grouping.
    #[must_use]
    pub fn canonical(mut self) -> Paving {
        self.inside.sort_by(by_bounds);
        let outside = |a: &OutsideBox, b: &OutsideBox| by_bounds(&a.region, &b.region);
        self.outside.sort_by(outside);
        let open = |a: &PendingBox, b: &PendingBox| by_bounds(&a.region, &b.region);
        self.undetermined.sort_by(open);
        self.pending.make_contiguous().sort_by(open);
        self
    }
}
