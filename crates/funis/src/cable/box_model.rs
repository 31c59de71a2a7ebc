//! The inverse geometrico-static model over a pose box (module
//! `weak_configurations`): every weak cable configuration the box may hold,
//! each with its enclosures from the LPs, those of six taut cables then
//! contracted by the parametric Krawczyk step (module `square_newton`).
//!
//! Where that step is not proven over the whole box (on thesis6 as designed,
//! boxes wider than about 1 cm × 0.1°: the cables' solves fail near the taut
//! limit of the wide first enclosure of `T*`), the box is halved, one pose coordinate
//! after the other (the angles first: they move the moment columns most),
//! up to `halvings` times, and the configuration's model is the hull of its
//! sub-boxes' models — every pose of the box lies in one of them, so every
//! equilibrium of the box lies in the hull — intersected with the whole
//! box's.

use super::box_system::{BoxCable, BoxSystem};
use super::square_newton;
use super::weak_configurations::{
    proven_empty, refine, CableEnclosure, CableRole, WeakConfiguration, PASSES,
};
use super::CableError;
use crate::interval::Interval;
use crate::robot::Robot;

/// The inverse geometrico-static model over a pose box.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct BoxInverseModel {
    /// Each cable's role over all equilibria of the box.
    pub roles: Vec<CableRole>,
    /// The configurations not proven impossible.
    pub configurations: Vec<WeakConfiguration>,
    /// How many candidate configurations were proven impossible.
    pub excluded: usize,
    /// The limits the robot does not give and the enclosures left unbounded
    /// for want of them.
    pub notes: Vec<String>,
}

/// The weak cable configurations possible over the pose box `region` under
/// the platform's weight and the applied wrench `applied` (N, N·m about Q,
/// world frame; an interval each), with enclosures for each (see the module
/// documentation), for the robot operated within every limit it gives:
/// `length_max`, `tension_min` (so that slack and barely taut cables are
/// left out where it is above their weight) and `tension_max` (or
/// `breaking_load`). Where a limit is missing, [`BoxInverseModel::notes`]
/// says which enclosures it leaves unbounded. A configuration of six taut
/// cables whose contraction is not proven over the box is modelled over
/// halves of it, up to `halvings` times (module documentation; at most
/// `2^halvings` sub-boxes, [`HALVINGS`] a default).
///
/// # Errors
///
/// [`CableError::InvalidArgument`] for gravity not along −z or a region that is
/// not a 6-dimensional pose box.
pub fn inverse_model_over_box(
    robot: &Robot,
    region: &[Interval],
    applied: &[Interval; 6],
    halvings: usize,
) -> Result<BoxInverseModel, CableError> {
    box_model(robot, region, applied, halvings)
}

/// A default of `halvings` for [`inverse_model_over_box`]: one halving of
/// each pose coordinate (64 sub-boxes at most). On thesis6's 2 cm × 0.2° box
/// (as designed) it brings the enclosures, per cable, to L0 × 1.3–2.5, T_B
/// × 1.4–1.8 and sag × 1.9–4.5 the sampled ranges (the whole box alone: L0
/// up to × 1100, a T_B unbounded).
pub const HALVINGS: usize = 6;

/// The pose coordinates in the order they are halved.
const HALVING_ORDER: [usize; 6] = [3, 4, 5, 0, 1, 2];

/// What a missing limit leaves unbounded, per cable (1-based in the text):
/// the cables without `tension_max` (nor `breaking_load`) whose tension the
/// equilibrium alone does not bound in some configuration.
fn missing_limits(cables: &[BoxCable], configurations: &[WeakConfiguration]) -> Vec<String> {
    (0..cables.len())
        .filter(|&i| {
            cables[i].max_tension.is_infinite()
                && configurations.iter().any(|c| {
                    let e = &c.cables[i];
                    !(e.end_tension.hi().is_finite() && e.unstretched_length.lo() > 0.0)
                })
        })
        .map(|i| {
            format!(
                "cable {}: no tension_max (nor breaking_load), and the equilibrium alone does not bound its tension: its tension and forces are unbounded above and its unstretched length is not bounded away from 0; give a tension_max to bound them",
                i + 1
            )
        })
        .collect()
}

fn box_model(
    robot: &Robot,
    region: &[Interval],
    applied: &[Interval; 6],
    halvings: usize,
) -> Result<BoxInverseModel, CableError> {
    let system = BoxSystem::new(robot, region, applied)?;
    let (cables, polytope) = (&system.cables, &system.polytope);
    let m = cables.len();
    let roles_open: Vec<CableRole> = vec![CableRole::Undetermined; m];
    let Some(open) = refine(polytope, cables, &roles_open, true, PASSES) else {
        return Ok(BoxInverseModel {
            roles: roles_open,
            configurations: Vec::new(),
            excluded: 1,
            notes: Vec::new(),
        });
    };
    let roles: Vec<CableRole> = cables
        .iter()
        .zip(&open)
        .map(|(c, e)| {
            if e.tension_per_span.lo() > c.weight_per_length.hi() {
                CableRole::Taut
            } else if e.tension_per_span.hi() <= c.weight_per_length.lo() {
                CableRole::Slack
            } else {
                CableRole::Undetermined
            }
        })
        .collect();
    let open_roles: Vec<usize> = (0..m)
        .filter(|&i| roles[i] == CableRole::Undetermined)
        .collect();
    let mut configurations = Vec::new();
    let mut excluded = 0;
    for combination in 0..(1u64 << open_roles.len()) {
        let mut chosen = roles.clone();
        for (bit, &i) in open_roles.iter().enumerate() {
            chosen[i] = if combination >> bit & 1 == 1 {
                CableRole::Taut
            } else {
                CableRole::Slack
            };
        }
        // One LP first: most impossible candidates end there.
        if proven_empty(polytope, cables, &chosen, true) {
            excluded += 1;
            continue;
        }
        match refine(polytope, cables, &chosen, true, PASSES) {
            Some(mut cables) => {
                let whole = square_newton::tighten(robot, region, applied, &system, &mut cables);
                if !whole && halvings > 0 && square_newton::applies(robot, &system, &cables) {
                    match over_halves(robot, region, applied, &chosen, 0, halvings)? {
                        Some(hull) => intersect(&mut cables, &hull),
                        None => {
                            excluded += 1;
                            continue;
                        }
                    }
                }
                configurations.push(WeakConfiguration { cables });
            }
            None => excluded += 1,
        }
    }
    Ok(BoxInverseModel {
        notes: missing_limits(cables, &configurations),
        roles,
        configurations,
        excluded,
    })
}

/// The configuration `roles`'s enclosures over the two halves of `region`
/// along `HALVING_ORDER[depth]`, each tightened and, where that is not
/// proven, halved again up to `halvings` in all, joined; `None` where no
/// half holds an equilibrium of the configuration.
fn over_halves(
    robot: &Robot,
    region: &[Interval],
    applied: &[Interval; 6],
    roles: &[CableRole],
    depth: usize,
    halvings: usize,
) -> Result<Option<Vec<CableEnclosure>>, CableError> {
    let k = HALVING_ORDER[depth % HALVING_ORDER.len()];
    let x = region[k];
    let middle = x.lo() + 0.5 * (x.hi() - x.lo());
    let mut hull: Option<Vec<CableEnclosure>> = None;
    for half in [Interval::new(x.lo(), middle), Interval::new(middle, x.hi())] {
        let mut sub = region.to_vec();
        sub[k] = half;
        let system = BoxSystem::new(robot, &sub, applied)?;
        if proven_empty(&system.polytope, &system.cables, roles, true) {
            continue;
        }
        let Some(mut cables) = refine(&system.polytope, &system.cables, roles, true, PASSES) else {
            continue;
        };
        let proven = square_newton::tighten(robot, &sub, applied, &system, &mut cables);
        if !proven && depth + 1 < halvings {
            match over_halves(robot, &sub, applied, roles, depth + 1, halvings)? {
                Some(inner) => intersect(&mut cables, &inner),
                None => continue,
            }
        }
        hull = Some(match hull {
            None => cables,
            Some(mut h) => {
                for (a, b) in h.iter_mut().zip(&cables) {
                    join(a, b);
                }
                h
            }
        });
    }
    Ok(hull)
}

/// The interval fields of one cable's enclosure (all but its role).
fn fields(e: &mut CableEnclosure) -> [&mut Interval; 7] {
    [
        &mut e.chord_length,
        &mut e.tension_per_span,
        &mut e.horizontal_force,
        &mut e.vertical_force,
        &mut e.end_tension,
        &mut e.unstretched_length,
        &mut e.max_sag,
    ]
}

/// `a` becomes the hull of `a` and `b` (the same cable over two sub-boxes).
fn join(a: &mut CableEnclosure, b: &CableEnclosure) {
    let mut b = b.clone();
    for (x, y) in fields(a).into_iter().zip(fields(&mut b)) {
        *x = x.hull(*y);
    }
}

/// `cables` within `hull` (two enclosures of the same equilibria), where
/// their intersection is not empty (it cannot be, but rounding of either is
/// no reason to lose both).
fn intersect(cables: &mut [CableEnclosure], hull: &[CableEnclosure]) {
    for (a, b) in cables.iter_mut().zip(hull) {
        let mut b = b.clone();
        let mut both = a.clone();
        for (x, y) in fields(&mut both).into_iter().zip(fields(&mut b)) {
            *x = x.intersect(*y);
        }
        if fields(&mut both).iter().all(|x| !x.is_empty()) {
            *a = both;
        }
    }
}
