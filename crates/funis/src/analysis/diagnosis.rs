//! Help with "undetermined": which constraint left the most volume
//! undecided, at what box size, and what would most likely decide it.
//!
//! Undetermined boxes are at ε, and a constraint leaves one open for one of
//! three reasons, told apart at the boxes' centres (point-wise, as grid mode
//! decides a pose):
//!
//! * the box is too wide — its centre is proven with every tolerance, so a
//!   smaller ε would decide its parts;
//! * the tolerances are too wide — the centre is not proven for every robot
//!   within them, but it is for the nominal robot (every parameter at its
//!   midpoint) or with the tolerances shrunk (by ½, ¼, … around the
//!   midpoints: the largest factor that proves the centre says by how much);
//! * the constraint is borderline — even the nominal robot is not proven at
//!   the centre.
//!
//! This is advice, not a proof: nothing here decides a box. At most 32
//! centres are tried, for about 2 s (a catenary constraint's point-wise test
//! may take a second): on a slow constraint the number tried may vary from
//! run to run, the boxes never do.

use super::Task;
use crate::interval::{IVec3, Interval};
use crate::robot::Robot;
use crate::solver::{evaluate_unsplit, Paving, Verdict};
use serde::{Deserialize, Serialize};

/// Undetermined boxes whose centres are tried (spread over the list).
const SAMPLES: usize = 32;

/// Wall time after which no further centre is tried (s): a catenary
/// constraint's point-wise test may take a second, and this is advice.
const BUDGET_S: f64 = 2.0;

/// The tolerance factors tried, largest first (0: the nominal robot).
const FACTORS: [f64; 7] = [0.5, 0.25, 0.125, 0.0625, 0.03125, 0.015625, 0.0];

/// What left an analysis undetermined (module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Diagnosis {
    /// Per constraint, in index order: the volume of the undetermined boxes
    /// it is not proven on (in the workspace's units, as the volumes).
    pub undecided_volume: Vec<(String, f64)>,
    /// The constraint with the most undecided volume, the one diagnosed.
    pub constraint: String,
    /// Median width of its undetermined boxes per dimension (m, rad).
    pub box_widths: Vec<f64>,
    /// Box centres tried.
    pub sampled: usize,
    /// Centres proven with every tolerance: a smaller ε would decide.
    pub proven_at_centre: usize,
    /// Centres proven only with narrower tolerances.
    pub proven_with_narrower_tolerances: usize,
    /// Median of the largest tolerance factor that proves those centres.
    pub tolerance_factor: Option<f64>,
    /// Centres where the nominal robot is not proven either.
    pub nominal_not_proven: usize,
    /// The likely remedy, in words.
    pub advice: String,
}

/// `x` shrunk around its midpoint to `factor` of its radius (within `x`).
fn shrink(x: Interval, factor: f64) -> Interval {
    if x.lo() == x.hi() || !x.lo().is_finite() || !x.hi().is_finite() {
        return x;
    }
    let (mid, radius) = (x.mid(), 0.5 * (x.hi() - x.lo()) * factor);
    let lo = (mid - radius).max(x.lo());
    Interval::new(lo, (mid + radius).min(x.hi()).max(lo))
}

/// `robot` with every uncertain parameter shrunk to `factor` of its
/// tolerance around its midpoint (0: the nominal robot).
#[must_use]
pub fn with_tolerances_scaled(robot: &Robot, factor: f64) -> Robot {
    let vec3 = |v: &IVec3| IVec3(v.0.map(|x| shrink(x, factor)));
    let mut r = robot.clone();
    r.gravity = vec3(&r.gravity);
    r.platform.mass = shrink(r.platform.mass, factor);
    r.platform.centre_of_mass = vec3(&r.platform.centre_of_mass);
    for c in &mut r.cables {
        c.exit_point = vec3(&c.exit_point);
        c.platform_point = vec3(&c.platform_point);
        c.length_min = shrink(c.length_min, factor);
        c.length_max = shrink(c.length_max, factor);
        for x in [
            &mut c.linear_mass,
            &mut c.axial_stiffness,
            &mut c.diameter,
            &mut c.breaking_load,
            &mut c.tension_min,
            &mut c.tension_max,
        ] {
            *x = x.map(|v| shrink(v, factor));
        }
    }
    r
}

fn median(mut values: Vec<f64>) -> Option<f64> {
    values.sort_by(f64::total_cmp);
    values.get(values.len() / 2).copied()
}

/// The diagnosis of `paving`'s undetermined boxes for `task`, if it has any
/// (module documentation). A constraint that no longer builds (a mesh that
/// no longer reads) gives none.
#[must_use]
pub fn diagnose(task: &Task, paving: &Paving) -> Option<Diagnosis> {
    let names = &paving.constraint_names;
    let active: Vec<bool> = paving.initial.0.iter().map(|x| x.width() > 0.0).collect();
    let unproven = |k: usize| {
        paving
            .undetermined
            .iter()
            .filter(move |b| b.proven & (1u64 << k) == 0)
    };
    let undecided: Vec<f64> = (0..names.len())
        .map(|k| unproven(k).map(|b| b.region.volume_in(&active)).sum())
        .collect();
    let (k, _) = undecided
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    let open: Vec<_> = unproven(k).collect();
    if open.is_empty() {
        return None;
    }
    let spec = &task.constraints[k];
    let full = spec.build(&task.robot).ok()?;
    let box_widths = (0..open[0].region.dim())
        .map(|d| median(open.iter().map(|b| b.region.0[d].width()).collect()).unwrap_or(0.0))
        .collect();
    let step = open.len().div_ceil(SAMPLES).max(1);
    let (mut at_centre, mut narrower, mut borderline, mut factors) = (0, 0, 0, Vec::new());
    let proven = |robot: &Robot, centre: &[Interval]| {
        spec.build(robot)
            .ok()
            .is_some_and(|c| evaluate_unsplit(c.as_ref(), &mut centre.to_vec()) == Verdict::Inside)
    };
    let start = std::time::Instant::now();
    let mut n = 0;
    for b in open.iter().step_by(step) {
        if n > 0 && start.elapsed().as_secs_f64() > BUDGET_S {
            break;
        }
        n += 1;
        let centre: Vec<Interval> = b
            .region
            .0
            .iter()
            .map(|x| Interval::point(x.mid()))
            .collect();
        if evaluate_unsplit(full.as_ref(), &mut centre.clone()) == Verdict::Inside {
            at_centre += 1;
        } else if let Some(f) = FACTORS
            .iter()
            .find(|&&f| proven(&with_tolerances_scaled(&task.robot, f), &centre))
        {
            narrower += 1;
            factors.push(*f);
        } else {
            borderline += 1;
        }
    }
    let name = &names[k];
    let factor = median(factors);
    let advice = if at_centre >= narrower && at_centre >= borderline {
        format!(
            "{name}: at {at_centre} of {n} sampled undetermined boxes the centre is proven with every \
             tolerance: the boxes are too wide, a smaller ε would decide most of them (analyze \
             --refine-eps with half the ε)"
        )
    } else if narrower >= borderline {
        let by = match factor {
            Some(f) if f > 0.0 => format!("tolerances shrunk to {f} of theirs prove half of them"),
            _ => "only the nominal robot is proven at half of them".to_string(),
        };
        format!(
            "{name}: at {narrower} of {n} sampled undetermined boxes the centre is proven only with \
             narrower tolerances ({by}): narrow the tolerances, or look for a failing robot \
             (--counterexamples)"
        )
    } else {
        format!(
            "{name}: at {borderline} of {n} sampled undetermined boxes even the nominal robot is not \
             proven at the centre: the constraint is borderline (or violated) there; shrink the \
             workspace or change the design"
        )
    };
    Some(Diagnosis {
        undecided_volume: names.iter().cloned().zip(undecided).collect(),
        constraint: name.clone(),
        box_widths,
        sampled: n,
        proven_at_centre: at_centre,
        proven_with_narrower_tolerances: narrower,
        tolerance_factor: factor,
        nominal_not_proven: borderline,
        advice,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::read_robot;

    #[test]
    fn scaled_tolerances_stay_within_the_robot_and_shrink_to_the_midpoints() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/thesis6/robot.toml");
        let robot = read_robot(&path).unwrap();
        let same = with_tolerances_scaled(&robot, 1.0);
        let nominal = with_tolerances_scaled(&robot, 0.0);
        let quarter = with_tolerances_scaled(&robot, 0.25);
        for ((c, n), q) in robot
            .cables
            .iter()
            .zip(&nominal.cables)
            .zip(&quarter.cables)
        {
            for k in 0..3 {
                let (x, p, h) = (c.exit_point[k], n.exit_point[k], q.exit_point[k]);
                assert!(
                    x.lo() <= h.lo() && h.hi() <= x.hi() && p.lo() == p.hi() && h.contains(p.lo())
                );
                assert!(
                    (h.width() - 0.25 * x.width()).abs() <= 1e-12 * x.width().max(1.0),
                    "{x} {h}"
                );
            }
        }
        assert_eq!(same.cables[0].exit_point[0], robot.cables[0].exit_point[0]);
    }
}
