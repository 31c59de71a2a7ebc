//! The inverse geometrico-static model over a pose box (module
//! `weak_configurations`): every weak cable configuration the box may hold,
//! each with its enclosures from the LPs, those of six taut cables then
//! contracted by the parametric Krawczyk step (module `square_newton`).

use super::box_system::{BoxCable, BoxSystem};
use super::square_newton;
use super::weak_configurations::{proven_empty, refine, CableRole, WeakConfiguration, PASSES};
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
/// says which enclosures it leaves unbounded.
///
/// # Errors
///
/// [`CableError::InvalidArgument`] for gravity not along −z or a region that is
/// not a 6-dimensional pose box.
pub fn inverse_model_over_box(
    robot: &Robot,
    region: &[Interval],
    applied: &[Interval; 6],
) -> Result<BoxInverseModel, CableError> {
    box_model(robot, region, applied)
}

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
                square_newton::tighten(robot, region, applied, &system, &mut cables);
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
