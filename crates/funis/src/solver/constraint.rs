//! The three-valued constraint interface that pavers decide boxes with.

use crate::interval::Interval;

/// The answer of a constraint on a box (SPEC 1, "three-valued answers").
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// The constraint holds at every point of the box, for every value of the
    /// uncertain parameters.
    Inside,
    /// The constraint holds at no point of the box, for no parameter value.
    Outside,
    /// Neither could be proven.
    Undetermined,
}

impl Verdict {
    /// The verdict of a conjunction from its parts': outside if one is,
    /// inside if all are, undetermined otherwise (inside for none).
    #[must_use]
    pub fn all(verdicts: impl IntoIterator<Item = Verdict>) -> Verdict {
        let mut out = Verdict::Inside;
        for v in verdicts {
            match v {
                Verdict::Outside => return Verdict::Outside,
                Verdict::Undetermined => out = Verdict::Undetermined,
                Verdict::Inside => {}
            }
        }
        out
    }
}

/// A name that names none of the options of its kind (a bisection rule, a
/// measure, a traversal, a method).
#[derive(Debug, thiserror::Error)]
#[error("unknown {what} \"{name}\"; use {known}")]
pub struct UnknownName {
    /// What kind of option.
    pub what: &'static str,
    /// The name given.
    pub name: String,
    /// The names known.
    pub known: &'static str,
}

/// The verdict of `constraint` on a box that will not be bisected (a point
/// pose, a box at ε): [`Constraint::evaluate`], then
/// [`Constraint::evaluate_last`] where that decides nothing.
pub fn evaluate_unsplit(constraint: &dyn Constraint, region: &mut [Interval]) -> Verdict {
    match constraint.evaluate(region) {
        Verdict::Undetermined => constraint.evaluate_last(region),
        decided => decided,
    }
}

/// A constraint on the points of a box, decided in interval arithmetic.
///
/// # Contract
///
/// * [`Constraint::evaluate`] returns `Inside` or `Outside` only with a proof
///   in outward-rounded interval arithmetic covering every parameter value.
/// * It may contract `region` (make it smaller, never larger) when the removed
///   points are all certified outside; pavers record the removed slices as
///   outside boxes.
/// * `Outside` is a statement about the region as it was passed in.
pub trait Constraint: Send + Sync {
    /// Short name used in reports and witnesses (e.g. `"cable_length"`).
    fn name(&self) -> &str;

    /// Relative evaluation cost; the analysis evaluates cheap constraints
    /// first.
    fn cost(&self) -> u32 {
        1
    }

    /// Decides (and possibly contracts) `region`.
    fn evaluate(&self, region: &mut [Interval]) -> Verdict;

    /// A costlier test for a box that [`Constraint::evaluate`] left
    /// undetermined and that will not be bisected any further (every width
    /// within its ε, or a point pose): its last chance to be decided. Same
    /// contract as `evaluate`, without contraction. Tests that rarely decide a
    /// box its halves would not belong here: they cost only where nothing else
    /// is left to try. The default decides nothing.
    fn evaluate_last(&self, region: &[Interval]) -> Verdict {
        let _ = region;
        Verdict::Undetermined
    }

    /// Enclosures of the constraint's functions over `region`, appended to
    /// `out` (used by the smear bisection rule, thesis eq. 2.10). The default
    /// provides none.
    fn functions(&self, region: &[Interval], out: &mut Vec<Interval>) {
        let _ = (region, out);
    }

    /// The unit of [`Constraint::margin`] (`"N"`, `"m"`), for constraints
    /// that report one.
    fn margin_unit(&self) -> Option<&'static str> {
        None
    }

    /// A guaranteed lower bound, over `region` (a box on which the constraint
    /// is proven inside), of how far from failing it is, in
    /// [`Constraint::margin_unit`]: for the statics constraints the smallest
    /// distance of the tensions to their limits, for the lengths the smallest
    /// distance to theirs. 0 when no better bound is found. The default
    /// reports none (`None`).
    fn margin(&self, region: &[Interval]) -> Option<f64> {
        let _ = region;
        None
    }

    /// Which part of the constraint fails or is undecided over `region`
    /// (e.g. `"cables 6 and 8"`), for witnesses and single-pose reports. The
    /// default names none.
    fn culprit(&self, region: &[Interval]) -> Option<String> {
        let _ = region;
        None
    }
}
