//! What the constraints on every cable share: the radii taken for them, and
//! the verdict and the culprit of one constraint from each cable's.

use crate::collision::sheath::CableVerdict;
use crate::interval::Interval;
use crate::robot::Robot;
use crate::solver::Verdict;

/// Each cable's radius (m), `[smallest, largest]`: `radius` if given, else
/// half its diameter (0 without one).
pub(super) fn cable_radii(robot: &Robot, radius: Option<f64>) -> Vec<Interval> {
    robot
        .cables
        .iter()
        .map(|c| match (radius, c.diameter) {
            (Some(r), _) => Interval::point(r),
            (None, Some(d)) => d * Interval::point(0.5),
            (None, None) => Interval::ZERO,
        })
        .collect()
}

/// The verdict of a constraint on every cable: outside at the first
/// colliding cable, inside when every cable is free.
pub(super) fn all_cables(verdicts: impl Iterator<Item = CableVerdict>) -> Verdict {
    let mut all_free = true;
    for v in verdicts {
        match v {
            CableVerdict::Colliding => return Verdict::Outside,
            CableVerdict::Unknown => all_free = false,
            CableVerdict::Free => {}
        }
    }
    if all_free {
        Verdict::Inside
    } else {
        Verdict::Undetermined
    }
}

/// The first colliding cable, else the first undecided one (1-based in the
/// text), against `what`.
pub(super) fn cable_culprit(
    verdicts: impl Iterator<Item = CableVerdict>,
    what: &str,
) -> Option<String> {
    let mut unknown = None;
    for (i, v) in verdicts.enumerate() {
        match v {
            CableVerdict::Colliding => return Some(format!("cable {} meets the {what}", i + 1)),
            CableVerdict::Unknown => unknown = unknown.or(Some(i)),
            CableVerdict::Free => {}
        }
    }
    unknown.map(|i| format!("cable {} not proven clear of the {what}", i + 1))
}
