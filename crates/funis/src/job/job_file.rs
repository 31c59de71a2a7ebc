//! Job files (TOML): a robot, the required workspace, constraints, solver
//! settings and outputs. See `docs/FORMAT.md`.

use super::Job;
use crate::analysis::{workspace_problem, Task};
use crate::constraints::ConstraintSpec;
use crate::interval::{Interval, IntervalBox};
use crate::io::{
    cable_model_problem, degree, parse_cable_model, read_robot, Document, FileError, Table, Value,
};
use crate::solver::{Bisection, Measure, PaveSettings, Traversal};
use std::path::{Path, PathBuf};

/// Reads and validates a job file and the robot file it names.
pub fn read_job(path: &Path) -> Result<Job, FileError> {
    let doc = Document::read(path)?;
    parse_job(&doc)
}

/// Validates the job described by `doc` (the robot path is relative to the
/// job file's folder).
pub fn parse_job(doc: &Document) -> Result<Job, FileError> {
    parse_job_with(doc, JobKind::Analysis)
}

/// The keys of a synthesis job beyond an analysis job's.
pub(crate) const SYNTHESIS_KEYS: [&str; 2] = ["variable", "synthesis"];

/// The kinds of job files, which share an analysis job's tables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum JobKind {
    /// `[workspace]` and constraints.
    Analysis,
    /// An analysis job's tables and `[[variable]]`, `[synthesis]`.
    Synthesis,
    /// `[trajectory]` instead of `[workspace]`.
    Trajectory,
}

/// [`parse_job`] for a job of `kind`: the keys of a synthesis job or of a
/// trajectory job are accepted (their own parsers read them) when it is
/// one, and refused with a hint otherwise. A trajectory job has no
/// workspace: its task's box is left as the zero pose, for its parser to
/// set.
pub(crate) fn parse_job_with(doc: &Document, kind: JobKind) -> Result<Job, FileError> {
    doc.with_root(|root| {
        if let Some(v) = SYNTHESIS_KEYS
            .iter()
            .find_map(|k| root.get(k))
            .filter(|_| kind != JobKind::Synthesis)
        {
            return Err(v.error(
                "this is a synthesis job (it has [[variable]] or [synthesis]): run it with `funis synthesize`",
            ));
        }
        match (root.get("trajectory"), root.get("workspace")) {
            (Some(v), _) if kind != JobKind::Trajectory => {
                return Err(v.error(
                    "this is a trajectory job (it has [trajectory]): run it with `funis trajectory`",
                ))
            }
            (_, Some(v)) if kind == JobKind::Trajectory => {
                return Err(v.error(
                    "a trajectory job has no [workspace]: the poses are those of its [trajectory] (waypoints and tracking error)",
                ))
            }
            _ => {}
        }
        if let Some(v) = ["platform", "cable", "cable_defaults"]
            .iter()
            .find_map(|k| root.get(k))
        {
            return Err(v.error(
                "this is a robot file (it has [platform] and [[cable]]); a job file is expected here (with robot = \"…\", [workspace] and [[constraint]])",
            ));
        }
        let mut allowed = vec![
            "name",
            "robot",
            "cable_model",
            "workspace",
            "constraint",
            "solver",
            "output",
        ];
        match kind {
            JobKind::Analysis => {}
            JobKind::Synthesis => allowed.extend(SYNTHESIS_KEYS),
            JobKind::Trajectory => allowed.push("trajectory"),
        }
        root.deny_unknown(&allowed)?;
        let robot_value =
            root.required("robot", "the path of the robot file, relative to this file")?;
        let base = doc.path().parent().unwrap_or(Path::new("."));
        let robot_file = base.join(robot_value.as_str()?);
        if !robot_file.is_file() {
            return Err(robot_value.error(format!("robot file {} not found", robot_file.display())));
        }
        let mut robot = read_robot(&robot_file)?;
        if let Some(v) = root.get("cable_model") {
            robot.cable_model = parse_cable_model(&v)?;
            if let Some(problem) = cable_model_problem(&robot) {
                return Err(v.error(format!("{problem} (robot file {})", robot_file.display())));
            }
        }
        let name = root.name_or_file_stem()?;
        let workspace = if kind == JobKind::Trajectory {
            IntervalBox::new(vec![Interval::ZERO; 6])
        } else {
            let ws_value = root.required(
                "workspace",
                "a [workspace] table with position and orientation boxes",
            )?;
            parse_workspace(&ws_value.as_table()?)?
        };
        let constraints_value = root.required("constraint", "one or more [[constraint]] tables")?;
        let mut constraints = Vec::new();
        for item in constraints_value.as_array()? {
            constraints.push(ConstraintSpec::from_table(&item.as_table()?, base)?);
        }
        if constraints.is_empty() {
            return Err(constraints_value.error("at least one [[constraint]] is needed"));
        }
        let solver_value = root.get("solver");
        let solver = solver_value.as_ref().map(|v| v.as_table()).transpose()?;
        let output_value = root.get("output");
        let output = output_value.as_ref().map(|v| v.as_table()).transpose()?;
        let (settings, output_dir, checkpoint_every_s, boxes_in_memory) =
            parse_settings(solver.as_ref(), output.as_ref(), &name)?;
        Ok(Job {
            name,
            robot_file,
            task: Task {
                robot,
                region: workspace,
                constraints,
            },
            settings,
            checkpoint: Some(output_dir.join("checkpoint.json")),
            checkpoint_every_s,
            boxes_in_memory,
            output_dir,
        })
    })
}

fn parse_workspace(t: &Table<'_>) -> Result<IntervalBox, FileError> {
    t.deny_unknown(&["position", "orientation", "orientation_deg"])?;
    let p = t
        .required("position", "[[x_lo, x_hi], [y_lo, y_hi], [z_lo, z_hi]] (m)")?
        .as_three("x, y, z (m)", Value::as_interval)?;
    let o = match (t.get("orientation"), t.get("orientation_deg")) {
        (Some(_), Some(v)) => {
            return Err(v.error("give either `orientation` (rad) or `orientation_deg`, not both"))
        }
        (Some(v), None) => v.as_three("roll, pitch, yaw (rad)", Value::as_interval)?,
        (None, Some(v)) => v
            .as_three("roll, pitch, yaw (degrees)", Value::as_interval)?
            .map(|a| a * degree()),
        (None, None) => [Interval::ZERO; 3],
    };
    let region = IntervalBox::new(vec![p[0], p[1], p[2], o[0], o[1], o[2]]);
    if let Some(reason) = workspace_problem(&region) {
        return Err(t.error(format!("the workspace: {reason}")));
    }
    Ok(region)
}

fn parse_settings(
    solver: Option<&Table<'_>>,
    output: Option<&Table<'_>>,
    name: &str,
) -> Result<(PaveSettings, PathBuf, f64, u64), FileError> {
    let mut eps_position = 0.05;
    let mut eps_orientation = 2.0f64.to_radians();
    let mut s = PaveSettings::new(Vec::new());
    s.traversal = Traversal::Certify;
    if let Some(t) = solver {
        t.deny_unknown(&[
            "eps_position",
            "eps_orientation",
            "eps_orientation_deg",
            "bisection",
            "measure",
            "traversal",
            "shaving_slices",
            "max_boxes",
            "max_time_s",
            "batch_size",
            "counterexamples",
            "margins",
        ])?;
        if let Some(v) = t.get("eps_position") {
            eps_position = positive(&v)?;
        }
        if let Some(a) = t.angle("eps_orientation")? {
            eps_orientation = a.mid();
            if !eps_orientation.is_finite() || eps_orientation <= 0.0 {
                return Err(t.error("eps_orientation must be positive"));
            }
        }
        if let Some(v) = t.get("bisection") {
            s.bisection = Bisection::from_name(v.as_str()?).map_err(|e| v.error(e.to_string()))?;
        }
        if let Some(v) = t.get("measure") {
            s.measure = Measure::from_name(v.as_str()?).map_err(|e| v.error(e.to_string()))?;
        }
        if let Some(v) = t.get("traversal") {
            s.traversal = Traversal::from_name(v.as_str()?).map_err(|e| v.error(e.to_string()))?;
        }
        if let Some(v) = t.get("shaving_slices") {
            s.shaving_slices = u32::try_from(v.as_u64()?).map_err(|_| v.error("too large"))?;
        }
        if let Some(v) = t.get("max_boxes") {
            s.max_boxes = Some(v.as_u64()?);
        }
        if let Some(v) = t.get("max_time_s") {
            s.max_time_s = Some(positive(&v)?);
        }
        if let Some(v) = t.get("batch_size") {
            s.batch_size = usize::try_from(v.as_u64()?)
                .map_err(|_| v.error("too large"))?
                .max(1);
        }
        if let Some(v) = t.get("counterexamples") {
            s.counterexamples = u32::try_from(v.as_u64()?).map_err(|_| v.error("too large"))?;
        }
        if let Some(v) = t.get("margins") {
            s.margins = v.as_bool()?;
        }
    }
    s.eps = vec![
        eps_position,
        eps_position,
        eps_position,
        eps_orientation,
        eps_orientation,
        eps_orientation,
    ];
    let mut dir = PathBuf::from("funis-out").join(name);
    let mut checkpoint_every_s = super::DEFAULT_CHECKPOINT_EVERY_S;
    let mut boxes_in_memory = super::DEFAULT_BOXES_IN_MEMORY;
    if let Some(t) = output {
        t.deny_unknown(&["dir", "checkpoint_every_s", "boxes_in_memory"])?;
        if let Some(v) = t.get("boxes_in_memory") {
            boxes_in_memory = v.as_u64()?;
            if boxes_in_memory == 0 {
                return Err(v.error("boxes_in_memory must be at least 1"));
            }
        }
        if let Some(v) = t.get("dir") {
            dir = PathBuf::from(v.as_str()?);
        }
        if let Some(v) = t.get("checkpoint_every_s") {
            checkpoint_every_s = positive(&v)?;
        }
    }
    Ok((s, dir, checkpoint_every_s, boxes_in_memory))
}

fn positive(v: &Value<'_>) -> Result<f64, FileError> {
    let x = v.as_f64()?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(v.error(format!("expected a positive number, found {x}")))
    }
}
