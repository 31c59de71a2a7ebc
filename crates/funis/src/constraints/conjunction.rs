//! A conjunction of constraints is a constraint (issue 13): inside where
//! every part is, outside where one part is, contracting with each part in
//! turn (cheapest first).

use crate::interval::Interval;
use crate::solver::{evaluate_unsplit, Constraint, Verdict};

/// Every constraint of `parts` at once.
pub struct Conjunction {
    parts: Vec<Box<dyn Constraint>>,
    name: String,
}

impl Conjunction {
    /// The conjunction of `parts`, evaluated cheapest first.
    #[must_use]
    pub fn new(mut parts: Vec<Box<dyn Constraint>>) -> Conjunction {
        parts.sort_by_key(|c| c.cost());
        let name = parts
            .iter()
            .map(|c| c.name())
            .collect::<Vec<_>>()
            .join(" & ");
        Conjunction { parts, name }
    }
}

impl Constraint for Conjunction {
    fn name(&self) -> &str {
        &self.name
    }

    fn cost(&self) -> u32 {
        self.parts.iter().map(|c| c.cost()).sum()
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        // Lazily: the parts after an outside one are not evaluated.
        Verdict::all(self.parts.iter().map(|c| c.evaluate(region)))
    }

    /// Each part to the end (its `evaluate`, then its last chance), on a
    /// copy of the box: inside only if no part contracted it, since the
    /// slices a part removes are not recorded here.
    fn evaluate_last(&self, region: &[Interval]) -> Verdict {
        let mut copy = region.to_vec();
        match Verdict::all(
            self.parts
                .iter()
                .map(|c| evaluate_unsplit(c.as_ref(), &mut copy)),
        ) {
            Verdict::Inside if copy != region => Verdict::Undetermined,
            verdict => verdict,
        }
    }

    fn culprit(&self, region: &[Interval]) -> Option<String> {
        self.parts.iter().find_map(|c| {
            let verdict = c.evaluate(&mut region.to_vec());
            (verdict != Verdict::Inside)
                .then(|| c.culprit(region).unwrap_or_else(|| c.name().to_string()))
        })
    }
}
