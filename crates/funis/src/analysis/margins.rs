//! Margins of the inside boxes (issue 14, item 3): for each constraint that
//! reports one ([`Constraint::margin`]: tensions in N, lengths in m), a
//! guaranteed lower bound per inside box, and the smallest over them — how
//! robust a valid verdict is.

use crate::solver::{Constraint, Paving};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// One constraint's margins over the inside boxes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ConstraintMargins {
    /// The constraint's index.
    pub constraint: usize,
    /// The unit of the margins (`"N"`, `"m"`).
    pub unit: String,
    /// A guaranteed lower bound per inside box, in the paving's order.
    pub inside: Vec<f64>,
}

impl ConstraintMargins {
    /// The smallest margin over the inside boxes (a bound that holds over all
    /// of them), if there are any.
    #[must_use]
    pub fn min(&self) -> Option<f64> {
        self.inside.iter().copied().reduce(f64::min)
    }

    /// The largest margin that holds over at least half the inside volume
    /// (`paving`'s inside boxes, of which these are the margins), if there
    /// is any.
    #[must_use]
    pub fn median(&self, paving: &Paving) -> Option<f64> {
        let active = paving.active_dimensions();
        let mut pairs: Vec<(f64, f64)> = self
            .inside
            .iter()
            .zip(&paving.inside)
            .map(|(&m, b)| (m, b.volume_in(&active)))
            .collect();
        pairs.sort_by(|a, b| b.0.total_cmp(&a.0));
        let total: f64 = pairs.iter().map(|p| p.1).sum();
        let mut covered = 0.0;
        pairs.into_iter().find_map(|(m, v)| {
            covered += v;
            (covered >= 0.5 * total).then_some(m)
        })
    }
}

/// The margins of every constraint of `constraints` that reports them, over
/// the inside boxes of `paving` (in parallel; the values do not depend on the
/// number of threads).
#[must_use]
pub fn inside_margins(constraints: &[&dyn Constraint], paving: &Paving) -> Vec<ConstraintMargins> {
    constraints
        .iter()
        .enumerate()
        .filter_map(|(k, c)| {
            let unit = c.margin_unit()?;
            let inside = paving
                .inside
                .par_iter()
                .map(|b| c.margin(&b.0).unwrap_or(0.0))
                .collect();
            Some(ConstraintMargins {
                constraint: k,
                unit: unit.to_owned(),
                inside,
            })
        })
        .collect()
}
