//! Synthesis job files (TOML, `docs/FORMAT.md`): an analysis job's robot,
//! workspace, constraints, solver and output tables, plus `[[variable]]`
//! tables and an optional `[synthesis]` table.

use super::decide::SynthesisTask;
use super::search::SynthesisSettings;
use super::variables::{node_box, DesignVariable, Parameter, Target, PARAMETER_NAMES};
use crate::interval::Interval;
use crate::io::{Document, FileError, Table, Value};
use crate::job::{parse_job_with, Job, JobKind};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Steps of the ε-schedule by default.
const DEFAULT_STEPS: u32 = 3;

/// A synthesis job: what to decide, how, and where its results go.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SynthesisJob {
    /// A name for reports.
    pub name: String,
    /// Where the robot was read from.
    pub robot_file: PathBuf,
    /// The robot, workspace, constraints and design variables.
    pub problem: SynthesisTask,
    /// The search's settings.
    pub settings: SynthesisSettings,
    /// Folder for results and checkpoints.
    pub output_dir: PathBuf,
    /// Seconds between checkpoints.
    pub checkpoint_every_s: f64,
}

/// Reads and validates a synthesis job file and the robot file it names.
///
/// # Errors
///
/// [`FileError`] naming the file, line and key of what is wrong.
pub fn read_synthesis_job(path: &Path) -> Result<SynthesisJob, FileError> {
    parse_synthesis_job(&Document::read(path)?)
}

/// Validates the synthesis job described by `doc`.
///
/// # Errors
///
/// [`FileError`] naming the line and key of what is wrong.
pub fn parse_synthesis_job(doc: &Document) -> Result<SynthesisJob, FileError> {
    let Job {
        name,
        robot_file,
        task,
        settings: pose,
        output_dir,
        checkpoint_every_s,
        ..
    } = parse_job_with(doc, JobKind::Synthesis)?;
    doc.with_root(|root| {
        let n_cables = task.robot.n_cables();
        let list = root.required(
            "variable",
            "one or more [[variable]] tables (name, range, min_width, sets)",
        )?;
        let mut variables: Vec<DesignVariable> = Vec::new();
        let mut set_by: Vec<(Parameter, String)> = Vec::new();
        for item in list.as_array()? {
            let v = parse_variable(&item.as_table()?, n_cables, &task.robot, &mut set_by)?;
            if variables.iter().any(|w| w.name == v.name) {
                return Err(item.error(format!("a second variable named `{}`", v.name)));
            }
            variables.push(v);
        }
        if variables.is_empty() {
            return Err(list.error("at least one [[variable]] is needed"));
        }
        let mut settings = SynthesisSettings {
            pose,
            steps: DEFAULT_STEPS,
            inherit: true,
            max_time_s: None,
            // One halving of each variable by default.
            part_splits: variables.iter().filter(|v| v.range.width() > 0.0).count() as u32,
        };
        if let Some(v) = root.get("synthesis") {
            let t = v.as_table()?;
            t.deny_unknown(&["steps", "inherit", "max_time_s", "part_splits"])?;
            if let Some(s) = t.get("part_splits") {
                settings.part_splits = u32::try_from(s.as_u64()?)
                    .ok()
                    .filter(|n| *n <= 12)
                    .ok_or_else(|| s.error("expected 0 to 12 splits"))?;
            }
            if let Some(s) = t.get("steps") {
                settings.steps = u32::try_from(s.as_u64()?)
                    .ok()
                    .filter(|n| (1..=20).contains(n))
                    .ok_or_else(|| s.error("expected 1 to 20 steps"))?;
            }
            if let Some(s) = t.get("inherit") {
                settings.inherit = s.as_bool()?;
            }
            if let Some(s) = t.get("max_time_s") {
                settings.max_time_s = Some(positive(&s, "number of seconds")?);
            }
        }
        settings.max_time_s = settings.max_time_s.or(settings.pose.max_time_s);
        Ok(SynthesisJob {
            name,
            robot_file,
            problem: SynthesisTask { task, variables },
            settings,
            output_dir,
            checkpoint_every_s,
        })
    })
}

fn parse_variable(
    t: &Table<'_>,
    n_cables: usize,
    robot: &crate::robot::Robot,
    set_by: &mut Vec<(Parameter, String)>,
) -> Result<DesignVariable, FileError> {
    t.deny_unknown(&[
        "name",
        "range",
        "min_width",
        "nodes",
        "node_tolerance",
        "sets",
    ])?;
    let name = t
        .required("name", "the variable's name, e.g. \"a\"")?
        .as_str()?
        .to_string();
    let (range, min_width, nodes, node_tolerance) = match t.get("nodes") {
        Some(v) => parse_nodes(t, &v)?,
        None => {
            let (range, min_width) = parse_range(t)?;
            (range, min_width, Vec::new(), 0.0)
        }
    };
    let sets_value = t.required(
        "sets",
        "the parameters it sets: [{ parameter = \"cable[1].exit_point.x\", scale = -1.0, offset = 0.0 }, …]",
    )?;
    let mut targets = Vec::new();
    for item in sets_value.as_array()? {
        let s = item.as_table()?;
        s.deny_unknown(&["parameter", "scale", "offset"])?;
        let p_value = s.required("parameter", PARAMETER_NAMES)?;
        let parameter =
            Parameter::from_name(p_value.as_str()?, n_cables).map_err(|m| p_value.error(m))?;
        if let Some((_, other)) = set_by.iter().find(|(p, _)| *p == parameter) {
            return Err(p_value.error(format!(
                "`{}` is already set by variable `{other}`: each parameter is set by one variable",
                parameter.name()
            )));
        }
        let number = |key: &str, default: f64| -> Result<Interval, FileError> {
            s.get(key)
                .map_or(Ok(Interval::point(default)), |v| v.as_number())
        };
        let target = Target {
            parameter,
            scale: number("scale", 1.0)?,
            offset: number("offset", 0.0)?,
        };
        let tolerance = parameter
            .get(robot)
            .map_or(Interval::ZERO, |b| b - Interval::point(b.mid()));
        let values = target.offset + target.scale * range + tolerance;
        if !parameter.is_coordinate() && values.lo() < 0.0 {
            return Err(p_value.error(format!(
                "over the range, `{}` takes the values {values}: it must stay ≥ 0",
                parameter.name()
            )));
        }
        set_by.push((parameter, name.clone()));
        targets.push(target);
    }
    if targets.is_empty() {
        return Err(sets_value.error("a variable must set at least one parameter"));
    }
    Ok(DesignVariable {
        name,
        range,
        min_width,
        targets,
        nodes,
        node_tolerance,
    })
}

/// A continuous variable's `range` and `min_width`.
fn parse_range(t: &Table<'_>) -> Result<(Interval, f64), FileError> {
    let range_value = t.required(
        "range",
        "the range searched, [lo, hi] (or `nodes` for a discrete variable)",
    )?;
    let range = range_value.as_interval()?;
    if !range.is_bounded() {
        return Err(range_value.error("the range must be finite"));
    }
    let width_value = t.required(
        "min_width",
        "the smallest width a solution must have (the manufacturing tolerance), in the variable's unit",
    )?;
    let min_width = positive(&width_value, "width")?;
    if range.width() > 0.0 && min_width > range.width() {
        return Err(width_value.error(format!(
            "min_width {min_width} is wider than the range {range}: no box of the range can be a solution"
        )));
    }
    Ok((range, min_width))
}

/// A discrete variable's nodes: the search's range is their hull with
/// their tolerance, its minimal width a node box's.
fn parse_nodes(
    t: &Table<'_>,
    value: &Value<'_>,
) -> Result<(Interval, f64, Vec<f64>, f64), FileError> {
    if let Some(v) = t.get("range").or_else(|| t.get("min_width")) {
        return Err(v.error(
            "a discrete variable has `nodes` and `node_tolerance`, not `range` or `min_width`",
        ));
    }
    let nodes = value
        .as_array()?
        .iter()
        .map(Value::as_f64)
        .collect::<Result<Vec<f64>, _>>()?;
    if nodes.is_empty() || nodes.iter().any(|x| !x.is_finite()) {
        return Err(value.error("expected a list of finite node values"));
    }
    if nodes.windows(2).any(|w| w[0] >= w[1]) {
        return Err(value.error("the nodes must be given in increasing order, each once"));
    }
    let tol_value = t.required(
        "node_tolerance",
        "the uncertainty of each node (±, in the variable's unit), e.g. 0.01",
    )?;
    let tolerance = positive(&tol_value, "tolerance")?;
    let range = node_box(nodes[0], tolerance).hull(node_box(nodes[nodes.len() - 1], tolerance));
    Ok((range, 2.0 * tolerance, nodes, tolerance))
}

/// A positive finite number (`what` it is, for the message).
fn positive(v: &Value<'_>, what: &str) -> Result<f64, FileError> {
    let x = v.as_f64()?;
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(v.error(format!("expected a positive {what}, found {x}")))
    }
}
