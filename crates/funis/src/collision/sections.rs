//! Sagging (catenary) cables in the collision tests (thesis 4.6.2,
//! Algo. 4.9): over a pose box, the inverse model with the weak cable
//! configurations ([`crate::cable::inverse_model_over_box`], the MEGSI)
//! bounds, for every configuration the box may hold, the distance from each
//! cable to its chord segment (`max_sag`). A cable then lies in the cylinder
//! of that radius around its chord — the thesis's first level `E_[0;1]` —
//! and the straight-cable tests apply with each radius grown by it.
//!
//! Where that cylinder is not enough, the cable is tested section by
//! section (thesis Algo. 4.8): for each configuration, every cable of its
//! enclosure (a `CatenaryBox` of its force at B, L0, w and EA) has its
//! section `[u, v]` of unstretched abscissa in the hull of the boxes of its
//! end points (each enclosed from A and from B and intersected) grown by a
//! bound of the section's sag. A section that fails its test is split at
//! its maximal sag's abscissa (eq. 3.10, guessed in floats: any abscissa
//! splits soundly), down to depth 6. The tests:
//! * against an obstacle (Algo. 4.8b), or the platform (in its frame, but
//!   for the cable's first `attachment_clearance` metres from B): no
//!   section meets the surface; they join end to end, so with A outside
//!   they are outside;
//! * against another cable of the same configuration (Algo. 4.8a, the
//!   distance test): every two sections' chords keep farther apart than the
//!   sum of their radii and sags, splitting the section of larger sag, up
//!   to 256 pairs.
//!
//! Only freedom is proven this way (a chord meeting an object does not make
//! the sagging cable meet it); the ends, common to every shape, still prove
//! a collision when inside an object.
//!
//! The model holds the platform's weight alone (no applied wrench) under
//! its assumptions (each L0 ≤ length_max, each tension ≤ tension_max), and
//! the robot is taken as operated within its tension limits: only
//! equilibria with every tension at B of at least its `tension_min` are
//! considered ([`crate::cable::inverse_model_over_box`]; slack and barely
//! taut cables, which may hang metres below their chords, are left out). A box where no
//! configuration is left (no static equilibrium there) is left
//! undetermined. Its cost (an LP per bound, tenths of a second per box)
//! makes these tests suited to small boxes and single poses.

pub(crate) use super::section_tree::Frame;
use super::section_tree::{every_pair, every_section, Section, Sectioned};
use super::segments::segments_apart;
use super::sheath::clear_of_surface;
use super::Mesh;
use crate::cable::CatenaryBox;
use crate::interval::{IVec3, Interval};
use crate::robot::{CableModel, Robot};
use std::f64::consts::FRAC_PI_2;

/// Whether `robot`'s cables sag in the collision tests: the robot itself
/// (for its inverse model) when its cable model is the catenary.
#[must_use]
pub(crate) fn sagging(robot: &Robot) -> Option<Robot> {
    (robot.cable_model == CableModel::Catenary).then(|| robot.clone())
}

/// The cables' shapes over one pose box.
pub(crate) enum Shapes {
    /// Straight: each cable is its chord.
    Straight,
    /// Sagging: each cable within `offsets[i]` (m) of its chord segment,
    /// its tangent turning by at most `turns[i]` (rad) from A to B, and one
    /// of the catenaries `catenaries[i]` (one per configuration; empty when
    /// they cannot be enclosed, e.g. inextensible cables).
    Sagging {
        offsets: Vec<f64>,
        turns: Vec<f64>,
        catenaries: Vec<Vec<CatenaryBox>>,
    },
    /// Sagging, with no bound (no configuration left).
    Unknown,
}

impl Shapes {
    /// The shapes over `region` for a robot whose cables sag (`sagging`,
    /// see [`sagging`]) or not.
    pub(crate) fn over(sagging: Option<&Robot>, region: &[Interval]) -> Shapes {
        match sagging {
            None => Shapes::Straight,
            Some(robot) => shapes(robot, region).unwrap_or(Shapes::Unknown),
        }
    }

    /// The radius (m) of a cylinder around cable i's chord holding cable i
    /// of radius `r`, if known.
    pub(crate) fn radius(&self, i: usize, r: f64) -> Option<f64> {
        match self {
            Shapes::Straight => Some(r),
            Shapes::Sagging { offsets, .. } => {
                Some((Interval::point(r) + Interval::point(offsets[i])).hi())
            }
            Shapes::Unknown => None,
        }
    }

    /// A lower bound of the length of chord along which the first
    /// `clearance` metres of cable i from B project (the cosine of the
    /// largest angle between its tangent and its chord, which is at most its
    /// tangent's whole turn, times `clearance`): the cable beyond them lies
    /// in the cylinder around the rest of its chord. 0 when not known.
    pub(crate) fn chord_clearance(&self, i: usize, clearance: f64) -> f64 {
        match self {
            Shapes::Straight => clearance,
            Shapes::Sagging { turns, .. } if turns[i] <= FRAC_PI_2 => (Interval::point(clearance)
                * Interval::point(turns[i]).cos())
            .lo()
            .max(0.0),
            _ => 0.0,
        }
    }

    /// Whether each cable is its chord (so that a chord meeting an object
    /// proves a collision).
    pub(crate) fn straight(&self) -> bool {
        matches!(self, Shapes::Straight)
    }

    /// Each configuration's cable i from `a` to `b` (world frame), cut into
    /// sections in `frame`; `None` when they cannot be.
    fn sectioned<'a>(
        &'a self,
        i: usize,
        [a, b]: [&'a IVec3; 2],
        frame: Option<Frame<'a>>,
    ) -> Option<impl Iterator<Item = Option<Sectioned<'a>>> + 'a> {
        let Shapes::Sagging { catenaries, .. } = self else {
            return None;
        };
        (!catenaries[i].is_empty()).then(|| {
            catenaries[i]
                .iter()
                .map(move |c| Sectioned::new(c, [a, b], frame))
        })
    }

    /// Whether, for every configuration, cable i (radius `r`, exit point box
    /// `a`, attachment point box `b`, world frame) keeps clear of `mesh`,
    /// outside it, section by section (module documentation), but for its
    /// first `clearance` metres from B, in the mesh's `frame` (the world's
    /// when `None`). `false` when not proven.
    pub(crate) fn sections_clear(
        &self,
        i: usize,
        [a, b]: [&IVec3; 2],
        r: f64,
        mesh: &Mesh,
        frame: Option<Frame>,
        clearance: f64,
    ) -> bool {
        let Some(mut cables) = self.sectioned(i, [a, b], frame) else {
            return false;
        };
        let reach = Interval::point(r) + Interval::point(mesh.margin);
        cables.all(|cable| {
            cable.is_some_and(|cable| {
                let Some(root) = cable.root(clearance) else {
                    return false;
                };
                let clear = |s: &Section| {
                    s.sag.is_finite()
                        && clear_of_surface(
                            &s.start,
                            &s.end,
                            (reach + Interval::point(s.sag)).hi(),
                            mesh,
                        )
                };
                // The sections join end to end and meet no facet: they are
                // all outside when one point of them is (the centre of the
                // box of A that they hold).
                every_section(&cable, root, clear) && mesh.contains(root.start.mid()) == Some(false)
            })
        })
    }

    /// Whether, for every configuration, cables i and j (radii `r`, exit
    /// and attachment point boxes `ends`, world frame) are apart, section
    /// against section (thesis Algo. 4.8a, the distance test: two sections
    /// are apart when their chords keep farther from each other than the
    /// sum of their radii and sags). `false` when not proven.
    pub(crate) fn sections_apart(
        &self,
        (i, j): (usize, usize),
        ends: [[&IVec3; 2]; 2],
        r: [f64; 2],
    ) -> bool {
        let (Some(mut first), Some(mut second)) = (
            self.sectioned(i, ends[0], None),
            self.sectioned(j, ends[1], None),
        ) else {
            return false;
        };
        let reach = Interval::point(r[0]) + Interval::point(r[1]);
        first.all(|ci| {
            let cj = second.next().flatten();
            match (ci, cj) {
                (Some(ci), Some(cj)) => every_pair(&ci, &cj, |s, t| {
                    s.sag.is_finite()
                        && t.sag.is_finite()
                        && segments_apart(
                            &s.start,
                            &s.end,
                            &t.start,
                            &t.end,
                            (reach + Interval::point(s.sag) + Interval::point(t.sag)).hi(),
                        )
                }),
                _ => false,
            }
        })
    }
}

/// Over the pose box and every weak configuration with tensions of at least
/// the cables' `tension_min`: per cable, an upper bound of the distance from
/// the cable to its chord segment, and the catenaries' enclosures; `None`
/// when the model leaves no configuration or cannot be built, or a bound is
/// not finite.
#[must_use]
fn shapes(robot: &Robot, region: &[Interval]) -> Option<Shapes> {
    // No halvings: the paver halves the box itself where this one decides
    // nothing.
    let model =
        crate::cable::inverse_model_over_box(robot, region, &[Interval::ZERO; 6], 0).ok()?;
    if model.configurations.is_empty() {
        return None;
    }
    let m = robot.n_cables();
    let (mut offsets, mut turns, mut catenaries) =
        (vec![0.0; m], vec![0.0; m], vec![Vec::new(); m]);
    let g = -robot.gravity[2];
    for configuration in &model.configurations {
        for (i, (e, c)) in configuration.cables.iter().zip(&robot.cables).enumerate() {
            let sag = e.max_sag.hi();
            // `f64::max` would drop a NaN: a bound that is not finite is no bound.
            if !sag.is_finite() {
                return None;
            }
            offsets[i] = f64::max(offsets[i], sag);
            // Δφ = atan(V_B/H) − atan(V_A/H) ≤ (V_B − V_A)/H = w·L0/H.
            let turn = c.linear_mass.map_or(f64::INFINITY, |mu| {
                (mu * g * e.unstretched_length / e.horizontal_force).hi()
            });
            turns[i] = if e.horizontal_force.lo() > 0.0 && turn >= 0.0 {
                f64::max(turns[i], turn)
            } else {
                f64::INFINITY
            };
            if let (Some(mu), Some(ea)) = (c.linear_mass, c.axial_stiffness) {
                catenaries[i].push(CatenaryBox {
                    horizontal: e.horizontal_force,
                    vertical: e.vertical_force,
                    unstretched_length: e.unstretched_length,
                    weight_per_length: mu * g,
                    axial_stiffness: ea,
                });
            }
        }
    }
    // A cable with a configuration not enclosed is not tested by sections.
    for list in &mut catenaries {
        if list.len() < model.configurations.len() {
            list.clear();
        }
    }
    Some(Shapes::Sagging {
        offsets,
        turns,
        catenaries,
    })
}
