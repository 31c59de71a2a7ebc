//! The check of a trajectory (thesis 5.6.3; SPEC 6.2): the paver bisects the
//! path's time span, not space. A time interval T stands for the box of
//! poses the platform may take during it: the enclosure of the commanded
//! path over T ([`Path::enclose`]) widened by the tracking error. Every
//! constraint of an analysis decides that box (through [`AlongPath`]), so
//! a time interval is
//!
//! * inside when every pose within the tracking error of every commanded
//!   pose of T satisfies every constraint, for every robot within the
//!   tolerances (proven);
//! * outside when no pose of the box does (proven): the robot fails at
//!   every time of T, wherever its tracking error puts it;
//! * undetermined otherwise, below the time ε.
//!
//! The verdict is an analysis's over the time span: valid, invalid (a time
//! interval outside a constraint, its witness), not certifiable (a robot
//! within the tolerances proven to fail at a pose within the tracking error
//! of the commanded pose at a time of an undetermined interval) or
//! undetermined; the proven-safe share of the time is the inside measure.

use super::Path;
use crate::analysis::{conclude, find_counterexample, Analysis, AnalysisError, AnalysisVerdict};
use crate::analysis::{PreparedTask, Task};
use crate::constraints::ConstraintSpec;
use crate::interval::{Interval, IntervalBox};
use crate::robot::{Robot, POSE_DIM};
use crate::solver::{
    pave_resume, Constraint, PaveSettings, Paving, Problem, Progress, Status, Verdict,
};
use serde::{Deserialize, Serialize};

/// What a trajectory check decides: a robot, a path with its tracking
/// error, and constraints.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectoryTask {
    /// The robot, every parameter an interval.
    pub robot: Robot,
    /// The commanded path.
    pub path: Path,
    /// The tracking error: half-widths of the box of poses around every
    /// commanded pose the platform may take (x, y, z in m, roll, pitch, yaw
    /// in rad; each ≥ 0).
    pub tracking_error: [f64; POSE_DIM],
    /// The constraints to prove along the path.
    pub constraints: Vec<ConstraintSpec>,
}

impl TrajectoryTask {
    /// The poses the platform may take during `t` (s): the path's enclosure
    /// over `t` widened by the tracking error.
    #[must_use]
    pub fn poses(&self, t: Interval) -> [Interval; POSE_DIM] {
        let mut p = self.path.enclose(t);
        for (x, e) in p.iter_mut().zip(self.tracking_error) {
            *x += Interval::new(-e, e);
        }
        p
    }

    /// The box of every pose the platform may take along the whole path.
    #[must_use]
    pub fn region(&self) -> IntervalBox {
        IntervalBox::new(self.poses(self.path.span()).to_vec())
    }

    /// Poses within the tracking error of the commanded pose at time `t`
    /// (s), whatever the exact point of its enclosure (each side
    /// `[hi − e, lo + e]`, rounded inward), or `None` where that is empty
    /// (a zero error on a coordinate not known to a float).
    fn sure_poses(&self, t: f64) -> Option<IntervalBox> {
        let q = self.path.enclose(Interval::point(t));
        let sides: Option<Vec<Interval>> = q
            .iter()
            .zip(self.tracking_error)
            .map(|(x, e)| {
                let lo = (Interval::point(x.hi()) - Interval::point(e)).hi();
                let hi = (Interval::point(x.lo()) + Interval::point(e)).lo();
                Interval::try_new(lo, hi)
            })
            .collect();
        sides.map(IntervalBox::new)
    }
}

/// A constraint of poses read along a path: its box is a time interval,
/// decided by the constraint on the poses of that interval
/// ([`TrajectoryTask::poses`]). It never contracts the time interval.
struct AlongPath<'a> {
    inner: &'a dyn Constraint,
    task: &'a TrajectoryTask,
}

impl AlongPath<'_> {
    fn poses(&self, region: &[Interval]) -> [Interval; POSE_DIM] {
        self.task.poses(region[0])
    }
}

impl Constraint for AlongPath<'_> {
    fn name(&self) -> &str {
        self.inner.name()
    }

    fn cost(&self) -> u32 {
        self.inner.cost()
    }

    /// The inner constraint's verdict on the poses of the time interval,
    /// but for a contraction: the poses it removes are proven outside, and
    /// the time interval may not be mapped back to what is left, so it is
    /// inside only if nothing was removed, and outside if everything was.
    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        let before = self.poses(region);
        let mut poses = before;
        match self.inner.evaluate(&mut poses) {
            Verdict::Outside => Verdict::Outside,
            _ if poses.iter().any(|x| x.is_empty()) => Verdict::Outside,
            Verdict::Inside if poses != before => Verdict::Undetermined,
            verdict => verdict,
        }
    }

    fn evaluate_last(&self, region: &[Interval]) -> Verdict {
        self.inner.evaluate_last(&self.poses(region))
    }

    fn culprit(&self, region: &[Interval]) -> Option<String> {
        self.inner.culprit(&self.poses(region))
    }
}

/// The result of a trajectory check.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectoryCheck {
    /// The analysis of the time span: its paving is one-dimensional (time,
    /// s), its witness a time interval; a counterexample's `pose` is the
    /// failing pose (m, rad).
    pub analysis: Analysis,
    /// The time at which the counterexample's pose lies within the tracking
    /// error of the commanded pose (s), if there is one.
    pub counterexample_time: Option<f64>,
}

impl TrajectoryCheck {
    /// The share of the time span proven safe (inside every constraint), 0
    /// to 1.
    #[must_use]
    pub fn safe_share(&self) -> f64 {
        let v = self.analysis.paving.volumes();
        if v.total > 0.0 {
            v.inside / v.total
        } else {
            0.0
        }
    }
}

/// Checks `task` with `settings` (ε one entry: the time resolution, s),
/// calling `progress` after every batch (returning `false` stops the run).
///
/// # Errors
///
/// [`AnalysisError::Mesh`] if a mesh no longer reads, [`AnalysisError::Eps`]
/// for an ε that is not one positive number, [`AnalysisError::Workspace`]
/// for a tracking error that is negative or not finite.
pub fn check_trajectory(
    task: &TrajectoryTask,
    settings: &PaveSettings,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<TrajectoryCheck, AnalysisError> {
    if settings.eps.len() != 1 || !(settings.eps[0].is_finite() && settings.eps[0] > 0.0) {
        return Err(AnalysisError::Eps {
            found: settings.eps.clone(),
            dim: 1,
        });
    }
    if task
        .tracking_error
        .iter()
        .any(|e| !(e.is_finite() && *e >= 0.0))
    {
        return Err(AnalysisError::Workspace {
            reason: "the tracking error must be finite and non-negative".to_string(),
        });
    }
    let poses = Task {
        robot: task.robot.clone(),
        region: task.region(),
        constraints: task.constraints.clone(),
    };
    let prepared = PreparedTask::new(&poses)?;
    let along: Vec<AlongPath> = prepared
        .constraints()
        .into_iter()
        .map(|inner| AlongPath { inner, task })
        .collect();
    let problem = Problem::new(along.iter().map(|c| c as &dyn Constraint).collect())
        .with_implications(prepared.implications());
    let span = task.path.span();
    let start = Paving::start(IntervalBox::new(vec![span]), problem.names().to_vec());
    let paving = pave_resume(&problem, settings, start, progress);
    let mut analysis = conclude(paving, Vec::new());
    analysis.culprit = analysis
        .witness
        .as_ref()
        .and_then(|w| along[w.constraint].culprit(&w.region.0));
    let mut counterexample_time = None;
    if analysis.verdict == AnalysisVerdict::Undetermined
        && analysis.paving.status != Status::Interrupted
    {
        let open = analysis
            .paving
            .undetermined
            .iter()
            .chain(&analysis.paving.pending)
            .map(|b| b.region.0[0].mid());
        let candidates: Vec<(f64, IntervalBox)> = open
            .filter_map(|t| Some((t, task.sure_poses(t)?)))
            .collect();
        let boxes: Vec<&IntervalBox> = candidates.iter().map(|(_, b)| b).collect();
        analysis.counterexample = find_counterexample(&poses, &boxes, settings.counterexamples)?;
        if let Some(c) = &analysis.counterexample {
            analysis.verdict = AnalysisVerdict::NotCertifiable;
            counterexample_time = candidates
                .iter()
                .find(|(_, b)| b.contains(&c.pose))
                .map(|(t, _)| *t);
        }
    }
    Ok(TrajectoryCheck {
        analysis,
        counterexample_time,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trajectory::Interpolation;

    /// x ≤ 1: contracts x to it, and is inside for what is left.
    struct AtMostOne;

    impl Constraint for AtMostOne {
        fn name(&self) -> &str {
            "x_at_most_one"
        }

        fn evaluate(&self, region: &mut [Interval]) -> Verdict {
            if region[0].lo() > 1.0 {
                return Verdict::Outside;
            }
            region[0] = region[0].intersect(Interval::new(f64::NEG_INFINITY, 1.0));
            Verdict::Inside
        }
    }

    #[test]
    fn a_contraction_of_the_poses_is_no_proof_for_the_time_interval() {
        let pose = |x: f64| [x, 0.0, 0.0, 0.0, 0.0, 0.0].map(Interval::point);
        let path = Path::new(
            Interpolation::Linear,
            vec![Interval::ZERO, Interval::point(2.0)],
            vec![pose(0.0), pose(2.0)],
        )
        .unwrap();
        let task = TrajectoryTask {
            robot: crate::io::read_robot(
                &std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                    .join("../../examples/point_mass/robot.toml"),
            )
            .unwrap(),
            path,
            tracking_error: [0.1, 0.0, 0.0, 0.0, 0.0, 0.0],
            constraints: Vec::new(),
        };
        let along = AlongPath {
            inner: &AtMostOne,
            task: &task,
        };
        let verdict = |lo: f64, hi: f64| along.evaluate(&mut [Interval::new(lo, hi)]);
        assert_eq!(verdict(0.0, 0.5), Verdict::Inside);
        // Poses up to x = 1.6 (the tracking error included): some fail.
        assert_eq!(verdict(0.5, 1.5), Verdict::Undetermined);
        assert_eq!(verdict(1.2, 2.0), Verdict::Outside);
    }
}
