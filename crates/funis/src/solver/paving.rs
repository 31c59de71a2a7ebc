//! Pavings: the result of a branch-and-prune run (SPEC 1, "paving"), with
//! enough state to resume it (SPEC 2.4).

use super::StoredLeaves;
use crate::interval::IntervalBox;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// Every box was decided or found smaller than ε.
    Complete,
    /// Certify traversal: an outside box was found (the witness).
    WitnessFound,
    /// The box budget ran out; pending boxes remain.
    BoxBudgetExhausted,
    /// The time budget ran out; pending boxes remain.
    TimedOut,
    /// The caller asked to stop (e.g. Ctrl-C); pending boxes remain.
    Interrupted,
}

/// A box still to be processed, with what is already known of it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PendingBox {
    /// The box.
    pub region: IntervalBox,
    /// Bit `k` set: constraint `k` is proven inside on this box (inherited from
    /// an ancestor, not re-evaluated).
    pub proven: u64,
    /// Next dimension for the round-robin bisection rule.
    pub next_dim: u32,
}

/// An outside box and the constraint it violates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OutsideBox {
    /// The box.
    pub region: IntervalBox,
    /// Index of the violated constraint.
    pub constraint: usize,
}

/// Box counts of a paving.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counts {
    /// Boxes proven inside every constraint.
    pub inside: u64,
    /// Boxes proven outside a constraint.
    pub outside: u64,
    /// Boxes below ε left undetermined.
    pub undetermined: u64,
    /// Boxes not processed yet (a run that stopped early).
    pub pending: u64,
    /// Boxes evaluated so far.
    pub evaluated: u64,
}

/// Volumes of a paving, in the units of the box (e.g. m³·rad³).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Volumes {
    /// Total volume of the inside boxes.
    pub inside: f64,
    /// Total volume of the outside boxes.
    pub outside: f64,
    /// Total volume of the undetermined boxes.
    pub undetermined: f64,
    /// Total volume of the pending boxes.
    pub pending: f64,
    /// Volume of the initial box.
    pub total: f64,
}

/// The result of a paver run: inside, outside and undetermined boxes, and the
/// pending ones if it stopped early.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Paving {
    /// The box that was paved.
    pub initial: IntervalBox,
    /// Names of the constraints, in the order of their indices.
    pub constraint_names: Vec<String>,
    /// Boxes proven inside every constraint (those in memory: see `stored`).
    pub inside: Vec<IntervalBox>,
    /// Boxes proven outside a constraint (in memory).
    pub outside: Vec<OutsideBox>,
    /// Boxes smaller than ε that could not be decided (kept for refinement;
    /// in memory).
    pub undetermined: Vec<PendingBox>,
    /// Decided boxes taken out of memory by the caller ([`super::LeafStore`]),
    /// decided before those in memory.
    #[serde(default, skip_serializing_if = "StoredLeaves::is_empty")]
    pub stored: StoredLeaves,
    /// Boxes not processed yet: a queue (processed from the front) while
    /// fewer than the paver's frontier, a stack (from the back) beyond.
    pub pending: VecDeque<PendingBox>,
    /// The first outside box found by a certify run.
    pub witness: Option<OutsideBox>,
    /// Why the run stopped.
    pub status: Status,
    /// Boxes evaluated so far, over every resumed run.
    pub evaluated: u64,
    /// Wall time spent so far, over every resumed run (s).
    pub elapsed_s: f64,
}

impl Paving {
    /// A paving with one pending box: the start of a run.
    #[must_use]
    pub fn start(initial: IntervalBox, constraint_names: Vec<String>) -> Paving {
        let root = PendingBox {
            region: initial.clone(),
            proven: 0,
            next_dim: 0,
        };
        Paving {
            initial,
            constraint_names,
            inside: Vec::new(),
            outside: Vec::new(),
            undetermined: Vec::new(),
            stored: StoredLeaves::default(),
            pending: VecDeque::from([root]),
            witness: None,
            status: Status::Interrupted,
            evaluated: 0,
            elapsed_s: 0.0,
        }
    }

    /// Box counts, stored boxes included.
    #[must_use]
    pub fn counts(&self) -> Counts {
        let (inside, outside, undetermined) = self.stored.counts();
        Counts {
            inside: inside + self.inside.len() as u64,
            outside: outside + self.outside.len() as u64,
            undetermined: undetermined + self.undetermined.len() as u64,
            pending: self.pending.len() as u64,
            evaluated: self.evaluated,
        }
    }

    /// Whether the paving is one the paver could have made: its boxes of
    /// every kind partition the initial box exactly
    /// ([`super::check_partition`]), every constraint index and every
    /// proven bit refers to one of its constraints, and the witness is one
    /// of its outside boxes. With boxes stored out of memory, the partition
    /// cannot be checked exactly without reading them all: the volumes of
    /// every kind must then add up to the initial box's (to 10⁻⁶ of it: a
    /// sum of 10⁸ volumes rounds), and
    /// the stored parts are for the store to check (by their digests).
    ///
    /// # Errors
    ///
    /// The first inconsistency, in words.
    pub fn check_consistency(&self) -> Result<(), String> {
        let n = self.constraint_names.len();
        let mask = if n >= 64 { u64::MAX } else { (1u64 << n) - 1 };
        let open = self.undetermined.iter().chain(&self.pending);
        if let Some(b) = open.clone().find(|b| b.proven & !mask != 0) {
            return Err(format!(
                "box {:?} claims constraints proven that do not exist (bits {:#x}, {n} constraints)",
                b.region, b.proven
            ));
        }
        if let Some(b) = open.clone().find(|b| n > 0 && b.proven == mask) {
            return Err(format!(
                "box {:?} is left open with every constraint proven on it",
                b.region
            ));
        }
        if let Some(b) = self.outside.iter().find(|b| b.constraint >= n) {
            return Err(format!(
                "box {:?} is outside constraint {}, of {n}",
                b.region, b.constraint
            ));
        }
        if let Some(w) = &self.witness {
            if self.stored.is_empty() && !self.outside.contains(w) {
                return Err("the witness is not one of the outside boxes".into());
            }
        }
        if !self.stored.is_empty() {
            let v = self.volumes();
            let sum = v.inside + v.outside + v.undetermined + v.pending;
            if (sum - v.total).abs() > 1e-6 * v.total {
                return Err(format!(
                    "its boxes' volumes add up to {sum}, not to the initial box's {}",
                    v.total
                ));
            }
            return Ok(());
        }
        let boxes: Vec<&IntervalBox> = self
            .inside
            .iter()
            .chain(self.outside.iter().map(|b| &b.region))
            .chain(open.map(|b| &b.region))
            .collect();
        super::check_partition(&self.initial, &boxes)
    }

    /// The dimensions of non-zero width in the initial box: volumes are
    /// measured in these.
    #[must_use]
    pub fn active_dimensions(&self) -> Vec<bool> {
        self.initial.0.iter().map(|x| x.width() > 0.0).collect()
    }

    /// Volumes of each kind of box, in the active dimensions, stored boxes
    /// included.
    #[must_use]
    pub fn volumes(&self) -> Volumes {
        let active = self.active_dimensions();
        let sum = |it: &mut dyn Iterator<Item = &IntervalBox>| {
            it.map(|b| b.volume_in(&active)).fold(0.0, |a, b| a + b)
        };
        let s = &self.stored;
        Volumes {
            inside: s.inside_volume + sum(&mut self.inside.iter()),
            outside: s.outside_volume + sum(&mut self.outside.iter().map(|b| &b.region)),
            undetermined: s.undetermined_volume
                + sum(&mut self.undetermined.iter().map(|b| &b.region)),
            pending: sum(&mut self.pending.iter().map(|b| &b.region)),
            total: self.initial.volume_in(&active),
        }
    }
}

/// Every box of a paving as flat arrays (for NumPy and files): row-major
/// bounds, a status code per box and the violated constraint of outside
/// boxes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BoxTable {
    /// Number of dimensions.
    pub dim: usize,
    /// Lower bounds, `n_boxes × dim`, row-major.
    pub lo: Vec<f64>,
    /// Upper bounds, `n_boxes × dim`, row-major.
    pub hi: Vec<f64>,
    /// [`BoxTable::INSIDE`], [`BoxTable::OUTSIDE`], [`BoxTable::UNDETERMINED`]
    /// or [`BoxTable::PENDING`].
    pub status: Vec<i8>,
    /// Index of the violated constraint for outside boxes, −1 otherwise.
    pub constraint: Vec<i16>,
}

impl BoxTable {
    /// Status code of inside boxes.
    pub const INSIDE: i8 = 1;
    /// Status code of outside boxes.
    pub const OUTSIDE: i8 = 0;
    /// Status code of undetermined boxes.
    pub const UNDETERMINED: i8 = 2;
    /// Status code of pending (unprocessed) boxes.
    pub const PENDING: i8 = 3;

    fn push(&mut self, region: &IntervalBox, status: i8, constraint: i16) {
        self.lo.extend(region.0.iter().map(|x| x.lo()));
        self.hi.extend(region.0.iter().map(|x| x.hi()));
        self.status.push(status);
        self.constraint.push(constraint);
    }
}

impl Paving {
    /// Every box in memory with its status (not those stored out of memory).
    #[must_use]
    pub fn box_table(&self) -> BoxTable {
        let dim = self.initial.dim();
        let n = self.leaves_held() + self.pending.len();
        let mut t = BoxTable {
            dim,
            lo: Vec::with_capacity(n * dim),
            hi: Vec::with_capacity(n * dim),
            status: Vec::with_capacity(n),
            constraint: Vec::with_capacity(n),
        };
        for b in &self.inside {
            t.push(b, BoxTable::INSIDE, -1);
        }
        for b in &self.outside {
            t.push(
                &b.region,
                BoxTable::OUTSIDE,
                i16::try_from(b.constraint).unwrap_or(i16::MAX),
            );
        }
        for b in &self.undetermined {
            t.push(&b.region, BoxTable::UNDETERMINED, -1);
        }
        for b in &self.pending {
            t.push(&b.region, BoxTable::PENDING, -1);
        }
        t
    }
}
