//! Sagging (catenary) cables in the collision tests (thesis 4.6.2,
//! Algo. 4.9): over a pose box, the inverse model with the weak cable
//! configurations ([`crate::cable::inverse_model_over_box`], the MEGSI)
//! bounds, for every configuration the box may hold, the distance from each
//! cable to its chord segment (`max_sag`). A cable then lies in the cylinder
//! of that radius around its chord — the thesis's first level `E_[0;1]` —
//! and the straight-cable tests apply with each radius grown by it. Only
//! freedom is proven this way (a chord meeting an object does not make the
//! sagging cable meet it); the ends, common to every shape, still prove a
//! collision when inside an object.
//!
//! The model holds the platform's weight alone (no applied wrench) under
//! its assumptions (each L0 ≤ length_max, each tension ≤ tension_max), and
//! the robot is taken as operated within its tension limits: only
//! equilibria with every tension at B of at least its `tension_min` are
//! considered ([`crate::cable::operated_model_over_box`]; slack and barely
//! taut cables, which may hang metres below their chords, are left out). A box where no
//! configuration is left (no static equilibrium there) is left
//! undetermined. Its cost (an LP per bound, tenths of a second per box)
//! makes these tests suited to small boxes and single poses.

use crate::interval::Interval;
use crate::robot::{CableModel, Robot};

/// Whether `robot`'s cables sag in the collision tests: the robot itself
/// (for its inverse model) when its cable model is the catenary.
#[must_use]
pub(super) fn sagging(robot: &Robot) -> Option<Robot> {
    (robot.cable_model == CableModel::Catenary).then(|| robot.clone())
}

/// The cables' shapes over one pose box.
pub(super) enum Shapes {
    /// Straight: each cable is its chord.
    Straight,
    /// Sagging: each cable within this distance (m) of its chord segment.
    Sagging(Vec<f64>),
    /// Sagging, with no bound (no configuration left).
    Unknown,
}

impl Shapes {
    /// The shapes over `region` for a robot whose cables sag (`sagging`,
    /// see [`sagging`]) or not.
    pub(super) fn over(sagging: Option<&Robot>, region: &[Interval]) -> Shapes {
        match sagging {
            None => Shapes::Straight,
            Some(robot) => chord_offsets(robot, region).map_or(Shapes::Unknown, Shapes::Sagging),
        }
    }

    /// The radius (m) of a cylinder around cable i's chord holding cable i
    /// of radius `r`, if known.
    pub(super) fn radius(&self, i: usize, r: f64) -> Option<f64> {
        match self {
            Shapes::Straight => Some(r),
            Shapes::Sagging(o) => Some((Interval::point(r) + Interval::point(o[i])).hi()),
            Shapes::Unknown => None,
        }
    }

    /// Whether each cable is its chord (so that a chord meeting an object
    /// proves a collision).
    pub(super) fn straight(&self) -> bool {
        matches!(self, Shapes::Straight)
    }
}

/// Per cable, an upper bound of the distance from the cable to its chord
/// segment over the pose box and every weak configuration with tensions of
/// at least the cables' `tension_min`; `None` when the model leaves none or
/// cannot be built, or a bound is not finite.
#[must_use]
fn chord_offsets(robot: &Robot, region: &[Interval]) -> Option<Vec<f64>> {
    let model = crate::cable::operated_model_over_box(robot, region, &[Interval::ZERO; 6]).ok()?;
    let mut offsets: Option<Vec<f64>> = None;
    for configuration in &model.configurations {
        let o = offsets.get_or_insert_with(|| vec![0.0; robot.n_cables()]);
        for (o, c) in o.iter_mut().zip(&configuration.cables) {
            let sag = c.max_sag.hi();
            // `f64::max` would drop a NaN: a bound that is not finite is no bound.
            if !sag.is_finite() {
                return None;
            }
            *o = o.max(sag);
        }
    }
    offsets
}
