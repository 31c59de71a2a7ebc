//! Proven counterexamples (issue 14, item 2): a robot within the tolerances
//! and a pose of the workspace at which a constraint is proven violated —
//! the fourth answer of an analysis, *not certifiable*: some robot built
//! within the tolerances fails, so the tolerances or the task must change.
//!
//! Candidates are decided by intervals: the nominal robot, robots at
//! corners of the parameter box (each uncertain parameter at one of its
//! bounds, where failures concentrate) and a few drawn inside it, at the
//! centre and at points of boxes the analysis left undetermined. (No local
//! descent on a margin yet: the constraints do not report one.) A candidate is a
//! counterexample only when the constraint, evaluated in interval arithmetic
//! on the degenerate box of the pose with every parameter of the candidate a
//! point, returns outside: a proof for that robot and pose, rounding
//! included. The search is deterministic (a fixed sequence of candidates,
//! the first success in that order), so its answer does not depend on the
//! number of threads.

use super::{AnalysisError, Task};
use crate::interval::{IVec3, Interval, IntervalBox};
use crate::robot::Robot;
use crate::solver::Verdict;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// A robot within the tolerances and a pose at which a constraint fails.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Counterexample {
    /// The robot: every uncertain parameter of the task's robot a point of
    /// its interval (the limits, requirements rather than tolerances, kept).
    pub robot: Robot,
    /// The point of the task's box (the pose first, m and rad).
    pub pose: Vec<f64>,
    /// Index of the constraint it violates.
    pub constraint: usize,
    /// Which part of the constraint fails there, if the constraint says.
    pub culprit: Option<String>,
}

/// Candidates (robot and pose) per box searched.
const PER_BOX: usize = 16;

/// splitmix64: the candidates' fixed pseudo-random sequence.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A float of `x` chosen by `code`: the midpoint (`None`), a bound, or a
/// point inside.
fn pick(x: Interval, code: Option<u64>) -> Interval {
    let v = match code {
        None => x.mid(),
        Some(c) if c & 1 == 0 => {
            if c & 2 == 0 {
                x.lo()
            } else {
                x.hi()
            }
        }
        Some(c) => {
            let f = (c >> 11) as f64 / (1u64 << 53) as f64;
            (x.lo() + f * (x.hi() - x.lo())).clamp(x.lo(), x.hi())
        }
    };
    Interval::point(if v.is_finite() { v } else { x.mid() })
}

/// The candidate robot `k` of the sequence `seed`: `k = 0` the nominal one,
/// every fourth inside the parameter box, the others at its corners (on
/// thesis6 with its tolerances, 9 % of corner robots fail SEW at a pose
/// where 0.5 % of the robots drawn inside do).
fn candidate_robot(robot: &Robot, seed: u64, k: u64) -> Robot {
    let mut state = mix(seed ^ mix(k));
    let mut next = || {
        state = mix(state);
        match k {
            0 => None,
            k if k % 4 == 0 => Some(state | 1),
            _ => Some(state & !1),
        }
    };
    let mut r = robot.clone();
    let mut vec3 = |v: &IVec3| IVec3(v.0.map(|x| pick(x, next())));
    for c in &mut r.cables {
        c.exit_point = vec3(&c.exit_point);
        c.platform_point = vec3(&c.platform_point);
    }
    r.platform.centre_of_mass = vec3(&r.platform.centre_of_mass);
    r.gravity = vec3(&r.gravity);
    r.platform.mass = pick(r.platform.mass, next());
    for c in &mut r.cables {
        for x in [&mut c.linear_mass, &mut c.axial_stiffness, &mut c.diameter] {
            *x = x.map(|v| pick(v, next()));
        }
    }
    r
}

/// A point of `region` for candidate `k`: its centre for `k < 8`, else a
/// point drawn in it.
fn candidate_pose(region: &IntervalBox, seed: u64, k: u64) -> Vec<f64> {
    let mut state = mix(seed.wrapping_add(0x5EED) ^ mix(k));
    region
        .0
        .iter()
        .map(|x| {
            if k < 8 {
                x.mid()
            } else {
                state = mix(state);
                pick(*x, Some(state | 1)).lo()
            }
        })
        .collect()
}

/// Which of `n` boxes the search with `candidates` candidates looks in:
/// every `stride`-th from the first (none if `None`). A caller that holds
/// the boxes elsewhere gives [`find_counterexample`] those alone, and the
/// search is the same.
#[must_use]
pub fn candidate_stride(n: usize, candidates: u32) -> Option<usize> {
    let per_box = PER_BOX.min(candidates as usize);
    if n == 0 || per_box == 0 {
        return None;
    }
    let wanted = (candidates as usize / per_box).max(1);
    Some(n.div_ceil(wanted).max(1))
}

/// The first counterexample of the search (module documentation) among
/// `candidates` candidates over `boxes` (16 per box, the boxes spread over
/// those given), if any.
///
/// # Errors
///
/// [`AnalysisError::Mesh`] if a mesh of a constraint no longer reads.
pub fn find_counterexample(
    task: &Task,
    boxes: &[&IntervalBox],
    candidates: u32,
) -> Result<Option<Counterexample>, AnalysisError> {
    let Some(stride) = candidate_stride(boxes.len(), candidates) else {
        return Ok(None);
    };
    let per_box = PER_BOX.min(candidates as usize);
    let chosen: Vec<(usize, &IntervalBox)> =
        boxes.iter().copied().step_by(stride).enumerate().collect();
    let candidates: Vec<(u64, u64, &IntervalBox)> = chosen
        .iter()
        .flat_map(|&(b, region)| (0..per_box as u64).map(move |k| (b as u64, k, region)))
        .collect();
    candidates
        .par_iter()
        .map(
            |&(b, k, region)| -> Result<Option<Counterexample>, AnalysisError> {
                let robot = candidate_robot(&task.robot, 0xF0E1 ^ b, k);
                let pose = candidate_pose(region, b, k);
                let point = Task {
                    robot: robot.clone(),
                    region: region.clone(),
                    constraints: task.constraints.clone(),
                };
                for (index, constraint) in point.build()?.iter().enumerate() {
                    let mut at: Vec<Interval> = pose.iter().map(|&x| Interval::point(x)).collect();
                    if constraint.evaluate(&mut at) == Verdict::Outside {
                        let at: Vec<Interval> = pose.iter().map(|&x| Interval::point(x)).collect();
                        return Ok(Some(Counterexample {
                            culprit: constraint.culprit(&at),
                            robot,
                            pose,
                            constraint: index,
                        }));
                    }
                }
                Ok(None)
            },
        )
        .find_map_first(|r| match r {
            Ok(None) => None,
            other => Some(other),
        })
        .transpose()
        .map(Option::flatten)
}
