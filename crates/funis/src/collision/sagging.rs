//! Sagging (catenary) cables in the collision tests (thesis 4.6.2,
//! Algo. 4.9): over a pose box, the inverse model with the weak cable
//! configurations ([`crate::cable::inverse_model_over_box`], the MEGSI)
//! bounds, for every configuration the box may hold, the distance from each
//! cable to its chord segment (`max_sag`). A cable then lies in the cylinder
//! of that radius around its chord — the thesis's first level `E_[0;1]` —
//! and the straight-cable tests apply with each radius grown by it. Where
//! that cylinder meets an obstacle, the cable is tested section by section
//! (thesis Algo. 4.8b, against obstacles in the world frame): for each
//! configuration, every cable of its enclosure (a `CatenaryBox` of its force
//! at B, L0, w and EA) has its section `[u, v]` of unstretched abscissa in
//! the hull of the boxes of its end points (each enclosed from A and from B
//! and intersected) grown by a bound of the section's sag; a section that
//! meets the obstacle is split in halves (not at the maximal sag's abscissa)
//! down to 1/64 of the cable. The sections join end to end, so, clear of the
//! surface with the exit point outside, they are outside. Only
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

use super::cable_obstacle::clear_of_surface;
use super::Mesh;
use crate::cable::CatenaryBox;
use crate::interval::{IVec3, Interval};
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
    /// Sagging: each cable within `offsets[i]` (m) of its chord segment, and
    /// one of the catenaries `catenaries[i]` (one per configuration; empty
    /// when they cannot be enclosed, e.g. inextensible cables).
    Sagging {
        offsets: Vec<f64>,
        catenaries: Vec<Vec<CatenaryBox>>,
    },
    /// Sagging, with no bound (no configuration left).
    Unknown,
}

impl Shapes {
    /// The shapes over `region` for a robot whose cables sag (`sagging`,
    /// see [`sagging`]) or not.
    pub(super) fn over(sagging: Option<&Robot>, region: &[Interval]) -> Shapes {
        match sagging {
            None => Shapes::Straight,
            Some(robot) => shapes(robot, region).unwrap_or(Shapes::Unknown),
        }
    }

    /// The radius (m) of a cylinder around cable i's chord holding cable i
    /// of radius `r`, if known.
    pub(super) fn radius(&self, i: usize, r: f64) -> Option<f64> {
        match self {
            Shapes::Straight => Some(r),
            Shapes::Sagging { offsets, .. } => {
                Some((Interval::point(r) + Interval::point(offsets[i])).hi())
            }
            Shapes::Unknown => None,
        }
    }

    /// Whether each cable is its chord (so that a chord meeting an object
    /// proves a collision).
    pub(super) fn straight(&self) -> bool {
        matches!(self, Shapes::Straight)
    }

    /// Whether, for every configuration, cable i (radius `r`, exit point box
    /// `a`, attachment point box `b`, world frame) keeps clear of `mesh`,
    /// outside it, section by section (module documentation); `false` when
    /// not proven.
    pub(super) fn sections_clear(
        &self,
        i: usize,
        a: &IVec3,
        b: &IVec3,
        r: f64,
        mesh: &Mesh,
    ) -> bool {
        let Shapes::Sagging { catenaries, .. } = self else {
            return false;
        };
        let span = IVec3([b[0] - a[0], b[1] - a[1], Interval::ZERO]);
        let length = span.norm_squared().sqrt();
        if length.lo() <= 0.0 || catenaries[i].is_empty() {
            return false;
        }
        let towards =
            IVec3([0, 1, 2].map(|k| (span[k] / length).intersect(Interval::new(-1.0, 1.0))));
        catenaries[i]
            .iter()
            .all(|cat| catenary_clear(cat, [a, b], &towards, r + mesh.margin, mesh))
    }
}

/// Sections `[u, v]` of unstretched abscissa fraction are split in halves
/// down to this depth before a cable is left undetermined.
const SECTION_DEPTH: u32 = 6;

/// Whether every cable of `cat` from `a` to `b` (its plane's horizontal
/// direction `towards`) keeps `radius` clear of `mesh`, outside it: each
/// section lies in the hull of its end points' boxes grown by its sag bound
/// `(S/2)·tan(Δφ/2)`, with `Δφ ≤ w·L0·(v − u)/H` the turn of its tangent and
/// `S` its stretched length (valid while `Δφ ≤ π/2`: the triangle of its
/// chord and end tangents then projects into the chord).
fn catenary_clear(
    cat: &CatenaryBox,
    [a, b]: [&IVec3; 2],
    towards: &IVec3,
    radius: f64,
    mesh: &Mesh,
) -> bool {
    let h = cat.horizontal;
    if h.lo() <= 0.0 {
        return false;
    }
    let (t_b, t_a) = cat.end_tensions();
    let stretch = Interval::ONE + t_b.hull(t_a) / cat.axial_stiffness;
    // The point at fraction f, from A (the section [0, f]) and from B (the
    // section [f, 1], whose force at its end is the force at B).
    let point = |f: f64| -> Option<IVec3> {
        let [x, z] = cat.point_at(Interval::point(f));
        let back = CatenaryBox {
            unstretched_length: cat.unstretched_length * (Interval::ONE - Interval::point(f)),
            ..*cat
        };
        let [xb, zb] = back.end_point();
        let from_a = IVec3([a[0] + x * towards[0], a[1] + x * towards[1], a[2] + z]);
        let from_b = IVec3([b[0] - xb * towards[0], b[1] - xb * towards[1], b[2] - zb]);
        let p = IVec3([0, 1, 2].map(|k| from_a[k].intersect(from_b[k])));
        (0..3)
            .all(|k| !p[k].is_empty() && p[k].lo().is_finite() && p[k].hi().is_finite())
            .then_some(p)
    };
    let mut stack = vec![(0.0, 1.0, 0u32)];
    while let Some((u, v, depth)) = stack.pop() {
        let section = cat.unstretched_length * (Interval::point(v) - Interval::point(u));
        let turn = cat.weight_per_length * section / h;
        let clear = turn.hi() <= std::f64::consts::FRAC_PI_2
            && match (point(u), point(v)) {
                (Some(p), Some(q)) => {
                    let sag = (section * stretch).scale(0.5) * turn.scale(0.5).tan();
                    clear_of_surface(&p, &q, (Interval::point(radius) + sag).hi(), mesh)
                }
                _ => false,
            };
        if !clear {
            if depth >= SECTION_DEPTH {
                return false;
            }
            let m = 0.5 * (u + v);
            stack.push((m, v, depth + 1));
            stack.push((u, m, depth + 1));
        }
    }
    // The sections join end to end and meet no facet: they are all outside
    // when one point of them is (the centre of the box of A that they hold).
    point(0.0).is_some_and(|p| mesh.contains(p.mid()) == Some(false))
}

/// Over the pose box and every weak configuration with tensions of at least
/// the cables' `tension_min`: per cable, an upper bound of the distance from
/// the cable to its chord segment, and the catenaries' enclosures; `None`
/// when the model leaves no configuration or cannot be built, or a bound is
/// not finite.
#[must_use]
fn shapes(robot: &Robot, region: &[Interval]) -> Option<Shapes> {
    let model = crate::cable::operated_model_over_box(robot, region, &[Interval::ZERO; 6]).ok()?;
    if model.configurations.is_empty() {
        return None;
    }
    let m = robot.n_cables();
    let (mut offsets, mut catenaries) = (vec![0.0; m], vec![Vec::new(); m]);
    let g = -robot.gravity[2];
    for configuration in &model.configurations {
        for (i, (e, c)) in configuration.cables.iter().zip(&robot.cables).enumerate() {
            let sag = e.max_sag.hi();
            // `f64::max` would drop a NaN: a bound that is not finite is no bound.
            if !sag.is_finite() {
                return None;
            }
            offsets[i] = f64::max(offsets[i], sag);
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
        catenaries,
    })
}
