//! The analysis process v1 (thesis 5.6, fig. 5.1; SPEC 6.2): bisect the
//! required workspace, decide every constraint on every box (inheriting what
//! is proven), and conclude valid / invalid / undetermined.

use super::resume::Checkpointer;
use super::{CableLength, Inclination, POSE_DIM};
use crate::cable::CatenaryWorkspace;
use crate::interval::{Interval, IntervalBox};
use crate::robot::{CableModel, Robot};
use crate::solver::{
    pave_resume, Checkpoint, CheckpointError, Constraint, OutsideBox, PaveSettings, Paving,
    Problem, Progress, Status,
};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// A constraint of a job, with its parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ConstraintSpec {
    /// Geometric workspace GW (eq. 5.7): each cable's `length_min ≤ ‖A_iB_i‖ ≤
    /// length_max`.
    CableLength,
    /// Allowed inclinations (eq. 5.8): the angle between each chord B_i→A_i and
    /// +z within `[min, max]` (rad).
    Inclination {
        /// Smallest allowed angle (rad).
        min: Interval,
        /// Largest allowed angle (rad).
        max: Interval,
    },
    /// Static equilibrium workspace SEW (eq. 5.9–5.10): the platform's weight
    /// held with non-negative tensions (segment cables).
    Sew,
    /// Wrench-closure workspace WCW (eq. 5.3–5.4): the cables can balance
    /// any wrench (segment cables).
    Wcw,
    /// Static-equilibrium-closed workspace SECW (eq. 5.5): the cables and
    /// the platform's weight, as one more cable, can balance any wrench
    /// (segment cables).
    Secw,
    /// Wrench-feasible workspace WFW (eq. 5.6): every wrench of the box
    /// (N, N·m about the platform origin, world frame), plus the platform's
    /// weight, balanced with tensions within the cables' limits (segment
    /// cables; τ ≥ μ0·g·ρ for heavy cables).
    Wfw {
        /// The applied wrench box `[f_x, f_y, f_z, m_x, m_y, m_z]`.
        wrench: [Interval; 6],
    },
    /// No interference between the platform and an obstacle (thesis 4.3),
    /// both given as meshes.
    PlatformObstacle {
        /// The platform mesh, placed in the platform frame.
        platform: crate::collision::MeshSource,
        /// The obstacle mesh, placed in the world frame.
        obstacle: crate::collision::MeshSource,
    },
    /// No interference between the (straight) cables and an obstacle mesh
    /// (thesis 4.4).
    CableObstacle {
        /// The obstacle mesh, placed in the world frame.
        obstacle: crate::collision::MeshSource,
        /// The cables' radius (m); default half each cable's diameter.
        radius: Option<f64>,
    },
    /// No (straight) cable meets the platform's mesh beyond `clearance`
    /// from its attachment point (thesis 4.2).
    CablePlatform {
        /// The platform mesh, placed in the platform frame.
        platform: crate::collision::MeshSource,
        /// The cables' radius (m); default half each cable's diameter.
        radius: Option<f64>,
        /// Length of cable from the attachment point not tested (m).
        clearance: f64,
    },
    /// No two (straight) cables meet (thesis 4.5): the distance between
    /// their chords exceeds the sum of their radii.
    CableCable {
        /// The cables' radius (m); default half each cable's diameter.
        radius: Option<f64>,
    },
}

impl ConstraintSpec {
    /// The constraint names accepted in job files and on the command line.
    pub const NAMES: [&'static str; 10] = [
        "cable_length",
        "inclination",
        "sew",
        "wcw",
        "secw",
        "wfw",
        "platform_obstacle",
        "cable_obstacle",
        "cable_platform",
        "cable_cable",
    ];

    /// The constraint's name, as in job files.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            ConstraintSpec::CableLength => "cable_length",
            ConstraintSpec::Inclination { .. } => "inclination",
            ConstraintSpec::Sew => "sew",
            ConstraintSpec::Wcw => "wcw",
            ConstraintSpec::Secw => "secw",
            ConstraintSpec::Wfw { .. } => "wfw",
            ConstraintSpec::PlatformObstacle { .. } => "platform_obstacle",
            ConstraintSpec::CableObstacle { .. } => "cable_obstacle",
            ConstraintSpec::CablePlatform { .. } => "cable_platform",
            ConstraintSpec::CableCable { .. } => "cable_cable",
        }
    }

    /// Names of the wrench components of `wfw` (N, N·m).
    pub const WRENCH_KEYS: [&'static str; 6] = ["fx", "fy", "fz", "mx", "my", "mz"];

    /// A constraint from its name and numeric parameters (angles in
    /// degrees with the `_deg` suffix, or in radians without it), as given on
    /// the command line: `inclination` takes `max_deg`/`max` and optionally
    /// `min_deg`/`min`.
    pub fn from_name(name: &str, params: &[(String, f64)]) -> Result<ConstraintSpec, crate::Error> {
        let bad = |m: String| crate::Error::InvalidArgument(m);
        let get = |key: &str| -> Result<Option<Interval>, crate::Error> {
            let rad = params.iter().find(|(k, _)| k == key).map(|(_, v)| *v);
            let deg = params
                .iter()
                .find(|(k, _)| *k == format!("{key}_deg"))
                .map(|(_, v)| *v);
            match (rad, deg) {
                (Some(_), Some(_)) => Err(bad(format!("give {key} or {key}_deg, not both"))),
                (Some(r), None) => Ok(Some(Interval::point(r))),
                (None, Some(d)) => Ok(Some(
                    Interval::point(d) * (Interval::PI / Interval::point(180.0)),
                )),
                (None, None) => Ok(None),
            }
        };
        let known: &[&str] = match name {
            "cable_length" | "sew" | "wcw" | "secw" => &[],
            "wfw" => &Self::WRENCH_KEYS,
            "inclination" => &["min", "min_deg", "max", "max_deg"],
            "cable_cable" => &["radius"],
            "platform_obstacle" | "cable_obstacle" | "cable_platform" => {
                return Err(bad(format!(
                    "{name} needs its meshes: give it in a job file ([[constraint]] with {})",
                    match name {
                        "platform_obstacle" => "platform_mesh and obstacle_mesh",
                        "cable_obstacle" => "obstacle_mesh",
                        _ => "platform_mesh",
                    }
                )))
            }
            other => {
                return Err(bad(format!(
                    "unknown constraint \"{other}\"; known: {}",
                    Self::NAMES.join(", ")
                )))
            }
        };
        if let Some((k, _)) = params.iter().find(|(k, _)| !known.contains(&k.as_str())) {
            return Err(bad(format!("constraint {name} has no parameter {k}")));
        }
        match name {
            "cable_length" => Ok(ConstraintSpec::CableLength),
            "sew" => Ok(ConstraintSpec::Sew),
            "wcw" => Ok(ConstraintSpec::Wcw),
            "secw" => Ok(ConstraintSpec::Secw),
            "cable_cable" => {
                let radius = params.iter().find(|(k, _)| k == "radius").map(|(_, v)| *v);
                if radius.is_some_and(|r| !(r.is_finite() && r >= 0.0)) {
                    return Err(bad(format!(
                        "cable_cable: radius must be a length ≥ 0 (m), found {}",
                        radius.unwrap_or_default()
                    )));
                }
                Ok(ConstraintSpec::CableCable { radius })
            }
            "wfw" => {
                // On the command line each component is a half-width: fx=10 means fx ∈ [−10, 10] N.
                let mut wrench = [Interval::ZERO; 6];
                for (k, key) in Self::WRENCH_KEYS.iter().enumerate() {
                    if let Some((_, v)) = params.iter().find(|(p, _)| p == key) {
                        let h = v.abs();
                        wrench[k] = Interval::new(-h, h);
                    }
                }
                Ok(ConstraintSpec::Wfw { wrench })
            }
            _ => {
                let min = get("min")?.unwrap_or(Interval::ZERO);
                let max = get("max")?
                    .ok_or_else(|| bad("inclination needs max_deg (or max, rad)".into()))?;
                if min.lo() < 0.0 || max.hi() > Interval::PI.hi() || min.lo() > max.hi() {
                    return Err(bad(format!("inclination limits must satisfy 0 ≤ min ≤ max ≤ π rad, found {min} and {max}")));
                }
                Ok(ConstraintSpec::Inclination { min, max })
            }
        }
    }

    /// The constraint for `robot`.
    ///
    /// # Errors
    ///
    /// [`AnalysisError::Mesh`] if a mesh of the constraint no longer reads.
    pub fn build(&self, robot: &Robot) -> Result<Box<dyn Constraint>, AnalysisError> {
        Ok(match self {
            ConstraintSpec::CableLength => Box::new(CableLength::new(robot)),
            ConstraintSpec::Inclination { min, max } => {
                Box::new(Inclination::new(robot, *min, *max))
            }
            ConstraintSpec::Sew if robot.cable_model == CableModel::Catenary => {
                Box::new(CatenaryWorkspace::static_equilibrium(robot))
            }
            ConstraintSpec::Sew => Box::new(crate::statics::StaticEquilibrium::new(robot)),
            ConstraintSpec::Wcw => Box::new(crate::statics::WrenchClosure::new(robot)),
            ConstraintSpec::Secw => Box::new(
                crate::statics::WrenchClosure::static_equilibrium_closed(robot),
            ),
            ConstraintSpec::Wfw { wrench } if robot.cable_model == CableModel::Catenary => {
                Box::new(CatenaryWorkspace::wrench_feasible(robot, *wrench))
            }
            ConstraintSpec::Wfw { wrench } => {
                Box::new(crate::statics::WrenchFeasible::new(robot, *wrench))
            }
            ConstraintSpec::PlatformObstacle { platform, obstacle } => Box::new(
                crate::collision::PlatformObstacle::new(platform.mesh()?, obstacle.mesh()?),
            ),
            ConstraintSpec::CableObstacle { obstacle, radius } => Box::new(
                crate::collision::CableObstacle::new(robot, obstacle.mesh()?, *radius),
            ),
            ConstraintSpec::CablePlatform {
                platform,
                radius,
                clearance,
            } => Box::new(crate::collision::CablePlatform::new(
                robot,
                platform.mesh()?,
                *radius,
                *clearance,
            )),
            ConstraintSpec::CableCable { radius } => {
                Box::new(crate::collision::CableCable::new(robot, *radius))
            }
        })
    }
}

/// An analysis job: a robot, a required workspace, constraints and settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Job {
    /// A name for reports.
    pub name: String,
    /// Where the robot was read from.
    pub robot_file: PathBuf,
    /// The robot.
    pub robot: Robot,
    /// The required workspace, a pose box `[x, y, z, roll, pitch, yaw]` (m, rad).
    pub workspace: IntervalBox,
    /// The constraints to prove over the workspace.
    pub constraints: Vec<ConstraintSpec>,
    /// Paver settings (ε, bisection, traversal, budgets).
    pub settings: PaveSettings,
    /// Folder for results and checkpoints.
    pub output_dir: PathBuf,
    /// Where to write checkpoints during the run (atomically), if anywhere.
    pub checkpoint: Option<PathBuf>,
    /// Seconds between checkpoints.
    pub checkpoint_every_s: f64,
}

impl Job {
    /// The design checks (thesis 4.2.5) of the job's robot against its
    /// required positions and the obstacles of its constraints, those not
    /// proven apart.
    ///
    /// # Errors
    ///
    /// [`AnalysisError::Mesh`] if an obstacle mesh no longer reads.
    pub fn design_clashes(&self) -> Result<Vec<crate::collision::DesignClash>, AnalysisError> {
        let meshes = self
            .constraints
            .iter()
            .enumerate()
            .filter_map(|(k, c)| match c {
                ConstraintSpec::PlatformObstacle { obstacle, .. }
                | ConstraintSpec::CableObstacle { obstacle, .. } => Some((k, obstacle)),
                _ => None,
            })
            .map(|(k, o)| Ok((k, o.mesh()?)))
            .collect::<Result<Vec<_>, crate::collision::MeshError>>()?;
        let obstacles: Vec<(usize, &crate::collision::Mesh)> =
            meshes.iter().map(|(k, m)| (*k, m.as_ref())).collect();
        Ok(crate::collision::design_clashes(
            &self.robot,
            &super::position(&self.workspace.0),
            &obstacles,
        ))
    }

    /// A job paving `region` for `robot` (no file, results in memory).
    #[must_use]
    pub fn for_region(
        robot: Robot,
        constraints: Vec<ConstraintSpec>,
        region: IntervalBox,
        settings: PaveSettings,
    ) -> Job {
        Job {
            name: robot.name.clone(),
            robot_file: PathBuf::new(),
            robot,
            workspace: region,
            constraints,
            settings,
            output_dir: PathBuf::from("."),
            checkpoint: None,
            checkpoint_every_s: super::DEFAULT_CHECKPOINT_EVERY_S,
        }
    }

    /// A copy with some settings replaced (ε in m and rad; the checkpoint
    /// follows the output folder).
    #[must_use]
    pub fn with_settings(
        &self,
        eps_position: Option<f64>,
        eps_orientation: Option<f64>,
        max_boxes: Option<u64>,
        max_time_s: Option<f64>,
        traversal: Option<crate::solver::Traversal>,
        output_dir: Option<PathBuf>,
    ) -> Job {
        let mut job = self.clone();
        if let Some(e) = eps_position {
            job.settings.eps[..3].fill(e);
        }
        if let Some(e) = eps_orientation {
            job.settings.eps[3..].fill(e);
        }
        job.settings.max_boxes = max_boxes.or(job.settings.max_boxes);
        job.settings.max_time_s = max_time_s.or(job.settings.max_time_s);
        job.settings.traversal = traversal.unwrap_or(job.settings.traversal);
        if let Some(dir) = output_dir {
            job.checkpoint = Some(dir.join("checkpoint.json"));
            job.output_dir = dir;
        }
        job
    }
}

/// The conclusion of an analysis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AnalysisVerdict {
    /// Every box of the workspace is proven inside every constraint.
    Valid,
    /// Some box is proven outside a constraint (the witness).
    Invalid,
    /// Neither: some boxes are undetermined or were not processed.
    Undetermined,
}

/// The result of an analysis: verdict, witness and the whole paving.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Analysis {
    /// The verdict.
    pub verdict: AnalysisVerdict,
    /// A box of the workspace outside a constraint, if the verdict is invalid.
    pub witness: Option<OutsideBox>,
    /// Which part of the witness's constraint fails there (e.g. `"cables 6
    /// and 8 meet"`), if the constraint says.
    #[serde(default)]
    pub culprit: Option<String>,
    /// The design checks not proven apart (obstacles against the required
    /// workspace and the exit points, exit points in the workspace).
    #[serde(default)]
    pub design: Vec<crate::collision::DesignClash>,
    /// Every box with its status.
    pub paving: Paving,
}

/// What an analysis reports besides its boxes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// The verdict.
    pub verdict: AnalysisVerdict,
    /// The witness box (`[lo, hi]` per dimension) and the constraint it
    /// violates, if invalid.
    pub witness: Option<WitnessSummary>,
    /// Why the run stopped.
    pub status: Status,
    /// Box counts.
    pub counts: crate::solver::Counts,
    /// Volumes (in the workspace's non-degenerate dimensions, m³·rad³ for a
    /// full pose box).
    pub volumes: crate::solver::Volumes,
    /// Wall time (s).
    pub time_s: f64,
    /// Constraint names, in index order.
    pub constraints: Vec<String>,
    /// The design checks not proven apart.
    #[serde(default)]
    pub design: Vec<crate::collision::DesignClash>,
}

/// A witness box and the name of the constraint it violates.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WitnessSummary {
    /// The box.
    pub region: IntervalBox,
    /// The violated constraint's name.
    pub constraint: String,
    /// Which part of it fails (e.g. `"cable 3 meets the obstacle"`).
    pub culprit: Option<String>,
}

impl Analysis {
    /// The summary of the analysis.
    #[must_use]
    pub fn summary(&self) -> Summary {
        Summary {
            verdict: self.verdict,
            witness: self.witness.as_ref().map(|w| WitnessSummary {
                region: w.region.clone(),
                constraint: self.paving.constraint_names[w.constraint].clone(),
                culprit: self.culprit.clone(),
            }),
            status: self.paving.status,
            counts: self.paving.counts(),
            volumes: self.paving.volumes(),
            time_s: self.paving.elapsed_s,
            constraints: self.paving.constraint_names.clone(),
            design: self.design.clone(),
        }
    }
}

/// The verdict a paving and the design checks support: invalid with a
/// witness box or a design check proven to meet, valid when every box is
/// inside and every design check apart.
#[must_use]
pub fn conclude(paving: Paving, design: Vec<crate::collision::DesignClash>) -> Analysis {
    let witness = paving
        .witness
        .clone()
        .or_else(|| paving.outside.first().cloned());
    let verdict = if witness.is_some()
        || design
            .iter()
            .any(|c| c.contact == crate::collision::Contact::Meets)
    {
        AnalysisVerdict::Invalid
    } else if paving.status == Status::Complete
        && paving.undetermined.is_empty()
        && design.is_empty()
    {
        AnalysisVerdict::Valid
    } else {
        AnalysisVerdict::Undetermined
    };
    Analysis {
        verdict,
        witness,
        culprit: None,
        design,
        paving,
    }
}

/// The verdict of the conjunction of `constraints` at each float pose
/// (`[x, y, z, roll, pitch, yaw]`, m and rad), each evaluated on the
/// degenerate box of the pose with every tolerance of the robot: the
/// point-wise, still guaranteed, "grid mode". Poses are evaluated in parallel;
/// the order of the result is the order of `poses`.
///
/// # Errors
///
/// [`AnalysisError`] if a constraint cannot be built (see
/// [`ConstraintSpec::build`]).
pub fn evaluate_poses(
    robot: &Robot,
    constraints: &[ConstraintSpec],
    poses: &[[f64; 6]],
) -> Result<Vec<crate::solver::Verdict>, AnalysisError> {
    use crate::solver::Verdict;
    use rayon::prelude::*;
    let built: Vec<Box<dyn Constraint>> = constraints
        .iter()
        .map(|c| c.build(robot))
        .collect::<Result<_, _>>()?;
    Ok(poses
        .par_iter()
        .map(|pose| {
            let mut all_inside = true;
            for c in &built {
                let mut region: Vec<Interval> = pose.iter().map(|&x| Interval::point(x)).collect();
                match c.evaluate(&mut region) {
                    Verdict::Outside => return Verdict::Outside,
                    Verdict::Inside => {}
                    Verdict::Undetermined => all_inside = false,
                }
            }
            if all_inside {
                Verdict::Inside
            } else {
                Verdict::Undetermined
            }
        })
        .collect())
}

/// Each constraint's verdict at the float pose (m, rad) with every
/// tolerance of the robot, and which part of it fails or is undecided, in
/// the order of `constraints`: a single-pose report (`funis collide`).
///
/// # Errors
///
/// [`AnalysisError`] if a constraint cannot be built.
pub fn explain_pose(
    robot: &Robot,
    constraints: &[ConstraintSpec],
    pose: [f64; 6],
) -> Result<Vec<(crate::solver::Verdict, Option<String>)>, AnalysisError> {
    constraints
        .iter()
        .map(|c| {
            let built = c.build(robot)?;
            let mut region: Vec<Interval> = pose.iter().map(|&x| Interval::point(x)).collect();
            let verdict = built.evaluate(&mut region);
            let culprit = match verdict {
                crate::solver::Verdict::Inside => None,
                _ => built.culprit(&region),
            };
            Ok((verdict, culprit))
        })
        .collect()
}

/// Errors of the analysis process.
#[derive(Debug, thiserror::Error)]
pub enum AnalysisError {
    /// A constraint's mesh does not read.
    #[error(transparent)]
    Mesh(#[from] crate::collision::MeshError),
    /// The workspace does not have the pose dimension.
    #[error(
        "the workspace has {found} dimensions, expected {POSE_DIM} (x, y, z, roll, pitch, yaw)"
    )]
    WorkspaceDimension {
        /// Dimensions found.
        found: usize,
    },
    /// ε has the wrong dimension or a non-positive entry.
    #[error("eps must have {POSE_DIM} positive entries, found {found:?}")]
    Eps {
        /// The ε given.
        found: Vec<f64>,
    },
    /// A checkpoint could not be read or written.
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
    /// A resumed paving does not belong to this job.
    #[error("the checkpoint does not match this job: {0}")]
    Mismatch(String),
}

/// Runs the analysis of `job` from scratch, or continues `resume` (a
/// checkpoint of the same job, checked by [`super::resumed_paving`]; with
/// `refine`, its undetermined boxes are bisected further at the job's ε,
/// which may be smaller than the checkpoint's). Checkpoints are written to
/// the job's checkpoint file during the run and at its end.
pub fn analyze(
    job: &Job,
    resume: Option<Checkpoint>,
    refine: bool,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<Analysis, AnalysisError> {
    if job.workspace.dim() != POSE_DIM {
        return Err(AnalysisError::WorkspaceDimension {
            found: job.workspace.dim(),
        });
    }
    if job.settings.eps.len() != POSE_DIM
        || job.settings.eps.iter().any(|e| !e.is_finite() || *e <= 0.0)
    {
        return Err(AnalysisError::Eps {
            found: job.settings.eps.clone(),
        });
    }
    let built: Vec<Box<dyn Constraint>> = job
        .constraints
        .iter()
        .map(|c| c.build(&job.robot))
        .collect::<Result<_, _>>()?;
    let problem = Problem::new(built.iter().map(|b| b.as_ref()).collect());
    let paving = match resume {
        Some(checkpoint) => super::resumed_paving(job, checkpoint, refine)?,
        None => Paving::start(job.workspace.clone(), problem.names().to_vec()),
    };
    let design = job.design_clashes()?;
    let mut checkpointer = Checkpointer::new(job);
    let mut failure = None;
    let paving = pave_resume(&problem, &job.settings, paving, &mut |p| {
        if let Err(e) = checkpointer.maybe_save(p.paving) {
            failure = Some(e);
            return false;
        }
        progress(p)
    });
    if let Some(e) = failure {
        return Err(e.into());
    }
    checkpointer.save(&paving)?;
    let mut analysis = conclude(paving, design);
    analysis.culprit = analysis
        .witness
        .as_ref()
        .and_then(|w| built[w.constraint].culprit(&w.region.0));
    Ok(analysis)
}
