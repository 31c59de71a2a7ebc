//! Settings of a paver run: thresholds, measure, bisection rule, traversal,
//! budgets and the batch size that keeps results independent of threads.

use super::{Bisection, Measure, UnknownName};
use serde::{Deserialize, Serialize};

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
