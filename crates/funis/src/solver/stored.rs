//! Decided boxes kept out of memory (issue 17): a paving of 10⁸ boxes does
//! not fit in memory, so the caller may take its decided boxes (its
//! *leaves*) out between batches and write them somewhere ([`LeafStore`]:
//! the job layer writes Parquet files). The paving keeps, for each part
//! written, its name, size and digest, and the counts and volumes of every
//! kind, so that its counts, volumes and verdict are those of the whole
//! paving. The solver knows nothing of files.

use super::{OutsideBox, Paving, PendingBox};
use crate::interval::IntervalBox;
use serde::{Deserialize, Serialize};

/// Decided boxes of a paving, in the order the paver decided them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Leaves {
    /// Boxes proven inside every constraint.
    pub inside: Vec<IntervalBox>,
    /// Boxes proven outside a constraint.
    pub outside: Vec<OutsideBox>,
    /// Boxes below ε left undetermined, with what is proven on them.
    pub undetermined: Vec<PendingBox>,
}

impl Leaves {
    /// How many boxes.
    #[must_use]
    pub fn len(&self) -> usize {
        self.inside.len() + self.outside.len() + self.undetermined.len()
    }

    /// Whether there is none.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// One part of a paving's leaves, written by a [`LeafStore`].
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct StoredPart {
    /// Its name for the store (a file name).
    pub name: String,
    /// Inside, outside and undetermined boxes in it.
    pub inside: u64,
    /// Outside boxes in it.
    pub outside: u64,
    /// Undetermined boxes in it.
    pub undetermined: u64,
    /// SHA-256 (hex) of what the store wrote, checked when it is read back.
    pub sha256: String,
}

/// The leaves a paving no longer holds: its parts in order, and their
/// totals.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StoredLeaves {
    /// The parts, in the order they were written (their boxes come before
    /// the paving's leaves in memory).
    pub parts: Vec<StoredPart>,
    /// Volume of their inside boxes.
    pub inside_volume: f64,
    /// Volume of their outside boxes.
    pub outside_volume: f64,
    /// Volume of their undetermined boxes.
    pub undetermined_volume: f64,
    /// Their first outside box (the witness of an exhaustive run).
    pub first_outside: Option<OutsideBox>,
}

impl StoredLeaves {
    /// Inside, outside and undetermined boxes over every part.
    #[must_use]
    pub fn counts(&self) -> (u64, u64, u64) {
        self.parts.iter().fold((0, 0, 0), |(i, o, u), p| {
            (i + p.inside, o + p.outside, u + p.undetermined)
        })
    }

    /// Whether no box was taken out.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.parts.is_empty()
    }

    /// Whether every part's digest is known (a checkpoint may list them).
    #[must_use]
    pub fn settled(&self) -> bool {
        self.parts.iter().all(|p| !p.sha256.is_empty())
    }
}

/// Where a paving's leaves go when it must not keep them all in memory.
/// After every batch the paver asks [`LeafStore::due`]; if so, it hands its
/// leaves to [`LeafStore::store`] and keeps the part's record. A store may
/// write in the background: a record's `sha256` is then empty until
/// [`LeafStore::settle`] fills it in (a paving with such a record is not
/// to be checkpointed yet). What is stored can be read back, part by part,
/// in order, once settled.
pub trait LeafStore {
    /// Whether the leaves in memory should be stored now.
    fn due(&mut self, paving: &Paving) -> bool;

    /// Takes `leaves` as the part following those of `paving`, and returns
    /// its record (its digest possibly still to come).
    ///
    /// # Errors
    ///
    /// Why it could not. The leaves are then lost: the run stops, and the
    /// paving is not to be checkpointed (resume from the last checkpoint).
    fn store(&mut self, paving: &Paving, leaves: Leaves) -> Result<StoredPart, String>;

    /// Fills in the digests of the parts of `paving` written since the last
    /// call: those finished, or with `wait`, all of them.
    ///
    /// # Errors
    ///
    /// Why a part could not be written (the run then stops; the paving is
    /// not to be checkpointed).
    fn settle(&mut self, paving: &mut Paving, wait: bool) -> Result<(), String>;

    /// Reads a settled part back.
    ///
    /// # Errors
    ///
    /// Why it could not: a missing or damaged part, or one whose digest
    /// does not match its record.
    fn read(&self, part: &StoredPart) -> Result<Leaves, String>;
}

impl Paving {
    /// Moves the paving's leaves to `store` if it says it is time, after
    /// filling in the digests of the parts already written.
    ///
    /// # Errors
    ///
    /// The store's (see [`LeafStore::store`]).
    pub fn store_leaves_if_due(&mut self, store: &mut dyn LeafStore) -> Result<(), String> {
        store.settle(self, false)?;
        if !store.due(self) {
            return Ok(());
        }
        self.store_leaves(store)
    }

    /// Moves the paving's leaves to `store` (nothing if it holds none),
    /// once the part written before is settled.
    ///
    /// # Errors
    ///
    /// The store's (see [`LeafStore::store`]).
    pub fn store_leaves(&mut self, store: &mut dyn LeafStore) -> Result<(), String> {
        if self.leaves_held() == 0 {
            return Ok(());
        }
        store.settle(self, true)?;
        // Once every leaf is stored, the stored totals are the paving's.
        let totals = self.volumes();
        let first_outside = self.first_outside().cloned();
        let leaves = Leaves {
            inside: std::mem::take(&mut self.inside),
            outside: std::mem::take(&mut self.outside),
            undetermined: std::mem::take(&mut self.undetermined),
        };
        let part = store.store(self, leaves)?;
        let s = &mut self.stored;
        s.inside_volume = totals.inside;
        s.outside_volume = totals.outside;
        s.undetermined_volume = totals.undetermined;
        s.first_outside = first_outside;
        s.parts.push(part);
        Ok(())
    }

    /// Decided boxes held in memory (not yet stored).
    #[must_use]
    pub fn leaves_held(&self) -> usize {
        self.inside.len() + self.outside.len() + self.undetermined.len()
    }

    /// The paving's first outside box, stored or in memory.
    #[must_use]
    pub fn first_outside(&self) -> Option<&OutsideBox> {
        self.stored
            .first_outside
            .as_ref()
            .or_else(|| self.outside.first())
    }

    /// Calls `f` on every undetermined box, in order: those of the stored
    /// parts (read back from `store` one part at a time), then those in
    /// memory.
    ///
    /// # Errors
    ///
    /// The store's, if a part cannot be read back (or there is no store
    /// while parts exist).
    pub fn for_each_undetermined(
        &self,
        store: Option<&dyn LeafStore>,
        f: &mut dyn FnMut(&PendingBox),
    ) -> Result<(), String> {
        if !self.stored.is_empty() {
            let store =
                store.ok_or("the paving's boxes are stored in files that are not at hand")?;
            for part in &self.stored.parts {
                store.read(part)?.undetermined.iter().for_each(&mut *f);
            }
        }
        self.undetermined.iter().for_each(f);
        Ok(())
    }
}
