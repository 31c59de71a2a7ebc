//! Job files (TOML): a robot, the required workspace, constraints, solver
//! settings and outputs. See `docs/FORMAT.md`.

use super::robot_file::{cable_model_problem, parse_cable_model, read_robot};
use super::toml_reader::{Document, FileError, Table, Value};
use crate::interval::{Interval, IntervalBox};
use crate::solver::{Bisection, Measure, PaveSettings, Traversal};
use crate::workspace::{ConstraintSpec, Job};
use std::path::{Path, PathBuf};

/// π/180 as an interval.
fn degree() -> Interval {
    Interval::PI / Interval::point(180.0)
}

/// Reads and validates a job file and the robot file it names.
pub fn read_job(path: &Path) -> Result<Job, FileError> {
    let doc = Document::read(path)?;
    parse_job(&doc)
}

/// Validates the job described by `doc` (the robot path is relative to the
/// job file's folder).
pub fn parse_job(doc: &Document) -> Result<Job, FileError> {
    doc.with_root(|root| {
        if let Some(v) = ["platform", "cable", "cable_defaults"]
            .iter()
            .find_map(|k| root.get(k))
        {
            return Err(v.error(
                "this is a robot file (it has [platform] and [[cable]]); a job file is expected here (with robot = \"…\", [workspace] and [[constraint]])",
            ));
        }
        root.deny_unknown(&[
            "name",
            "robot",
            "cable_model",
            "workspace",
            "constraint",
            "solver",
            "output",
        ])?;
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
        let ws_value = root.required(
            "workspace",
            "a [workspace] table with position and orientation boxes",
        )?;
        let workspace = parse_workspace(&ws_value.as_table()?)?;
        let constraints_value = root.required("constraint", "one or more [[constraint]] tables")?;
        let mut constraints = Vec::new();
        for item in constraints_value.as_array()? {
            constraints.push(parse_constraint(&item.as_table()?, base)?);
        }
        if constraints.is_empty() {
            return Err(constraints_value.error("at least one [[constraint]] is needed"));
        }
        let solver_value = root.get("solver");
        let solver = solver_value.as_ref().map(|v| v.as_table()).transpose()?;
        let output_value = root.get("output");
        let output = output_value.as_ref().map(|v| v.as_table()).transpose()?;
        let (settings, output_dir, checkpoint_every_s) =
            parse_settings(solver.as_ref(), output.as_ref(), &name)?;
        Ok(Job {
            name,
            robot_file,
            robot,
            workspace,
            constraints,
            settings,
            checkpoint: Some(output_dir.join("checkpoint.json")),
            checkpoint_every_s,
            output_dir,
        })
    })
}

/// An angle in radians from `key` (rad) or `key_deg` (degrees); exactly one
/// of them may be given.
fn angle(table: &Table<'_>, key: &str) -> Result<Option<Interval>, FileError> {
    let deg_key = format!("{key}_deg");
    match (table.get(key), table.get(&deg_key)) {
        (Some(_), Some(v)) => Err(v.error(format!(
            "give either `{key}` (rad) or `{deg_key}` (degrees), not both"
        ))),
        (Some(v), None) => Ok(Some(v.as_interval()?)),
        (None, Some(v)) => Ok(Some(v.as_interval()? * degree())),
        (None, None) => Ok(None),
    }
}

fn three_intervals(v: &Value<'_>, what: &str) -> Result<[Interval; 3], FileError> {
    let items = v.as_array()?;
    if items.len() != 3 {
        return Err(v.error(format!(
            "expected three intervals for {what}, found {}",
            items.len()
        )));
    }
    Ok([
        items[0].as_interval()?,
        items[1].as_interval()?,
        items[2].as_interval()?,
    ])
}

fn three_floats(v: &Value<'_>, what: &str) -> Result<[f64; 3], FileError> {
    let items = v.as_array()?;
    if items.len() != 3 {
        return Err(v.error(format!(
            "expected three numbers for {what}, found {}",
            items.len()
        )));
    }
    Ok([items[0].as_f64()?, items[1].as_f64()?, items[2].as_f64()?])
}

fn parse_workspace(t: &Table<'_>) -> Result<IntervalBox, FileError> {
    t.deny_unknown(&["position", "orientation", "orientation_deg"])?;
    let p = three_intervals(
        &t.required("position", "[[x_lo, x_hi], [y_lo, y_hi], [z_lo, z_hi]] (m)")?,
        "x, y, z (m)",
    )?;
    let o = match (t.get("orientation"), t.get("orientation_deg")) {
        (Some(_), Some(v)) => {
            return Err(v.error("give either `orientation` (rad) or `orientation_deg`, not both"))
        }
        (Some(v), None) => three_intervals(&v, "roll, pitch, yaw (rad)")?,
        (None, Some(v)) => three_intervals(&v, "roll, pitch, yaw (degrees)")?.map(|a| a * degree()),
        (None, None) => [Interval::ZERO; 3],
    };
    Ok(IntervalBox::new(vec![p[0], p[1], p[2], o[0], o[1], o[2]]))
}

fn parse_constraint(t: &Table<'_>, base: &Path) -> Result<ConstraintSpec, FileError> {
    let kind_value = t.required(
        "kind",
        &format!("one of {}", ConstraintSpec::NAMES.join(", ")),
    )?;
    let kind = kind_value.as_str()?;
    match kind {
        "cable_length" => {
            t.deny_unknown(&["kind"])?;
            Ok(ConstraintSpec::CableLength)
        }
        "sew" => {
            t.deny_unknown(&["kind"])?;
            Ok(ConstraintSpec::Sew)
        }
        "wcw" => {
            t.deny_unknown(&["kind"])?;
            Ok(ConstraintSpec::Wcw)
        }
        "secw" => {
            t.deny_unknown(&["kind"])?;
            Ok(ConstraintSpec::Secw)
        }
        "wfw" => {
            t.deny_unknown(&["kind", "wrench"])?;
            let mut wrench = [Interval::ZERO; 6];
            if let Some(v) = t.get("wrench") {
                let items = v.as_array()?;
                if items.len() != 6 {
                    return Err(v.error(format!(
                        "expected six components [fx, fy, fz, mx, my, mz] (N, N·m), each a number, [lo, hi] or \"v ± t\"; found {}",
                        items.len()
                    )));
                }
                for (w, item) in wrench.iter_mut().zip(&items) {
                    *w = item.as_interval()?;
                }
            }
            Ok(ConstraintSpec::Wfw { wrench })
        }
        "platform_obstacle" | "cable_obstacle" | "cable_platform" => {
            let who_all: &[&str] = match kind {
                "platform_obstacle" => &["platform", "obstacle"],
                "cable_obstacle" => &["obstacle"],
                _ => &["platform"],
            };
            let keys: &[&str] = match kind {
                "platform_obstacle" => &["kind", "profile_error"],
                "cable_obstacle" => &["kind", "profile_error", "cable_radius"],
                _ => &[
                    "kind",
                    "profile_error",
                    "cable_radius",
                    "attachment_clearance",
                ],
            };
            let placement_keys = ["mesh", "scale", "translation", "rotation_deg"];
            let allowed: Vec<String> = who_all
                .iter()
                .flat_map(|who| placement_keys.iter().map(move |k| format!("{who}_{k}")))
                .chain(keys.iter().map(|k| (*k).to_string()))
                .collect();
            t.deny_unknown(&allowed.iter().map(String::as_str).collect::<Vec<_>>())?;
            let profile_error = match t.get("profile_error") {
                Some(v) => v.as_f64()?,
                None => 0.0,
            };
            let source = |who: &str| -> Result<crate::collision::MeshSource, FileError> {
                let file_value = t.required(
                    &format!("{who}_mesh"),
                    "the STL file of the mesh (relative to the job file)",
                )?;
                let file = base.join(file_value.as_str()?);
                let mut placement = crate::collision::Placement::default();
                if let Some(v) = t.get(&format!("{who}_scale")) {
                    placement.scale = v.as_f64()?;
                }
                if let Some(v) = t.get(&format!("{who}_translation")) {
                    placement.translation = three_floats(&v, "x, y, z (m)")?;
                }
                if let Some(v) = t.get(&format!("{who}_rotation_deg")) {
                    placement.rotation =
                        three_floats(&v, "roll, pitch, yaw (degrees)")?.map(f64::to_radians);
                }
                crate::collision::MeshSource::load(file, placement, profile_error)
                    .map_err(|e| file_value.error(e.to_string()))
            };
            if kind == "cable_platform" {
                let clearance = match t.get("attachment_clearance") {
                    Some(v) => positive(&v)?,
                    None => DEFAULT_ATTACHMENT_CLEARANCE,
                };
                return Ok(ConstraintSpec::CablePlatform {
                    platform: source("platform")?,
                    radius: cable_radius(t)?,
                    clearance,
                });
            }
            if kind == "cable_obstacle" {
                return Ok(ConstraintSpec::CableObstacle {
                    obstacle: source("obstacle")?,
                    radius: cable_radius(t)?,
                });
            }
            Ok(ConstraintSpec::PlatformObstacle {
                platform: source("platform")?,
                obstacle: source("obstacle")?,
            })
        }
        "cable_cable" => {
            t.deny_unknown(&["kind", "cable_radius"])?;
            Ok(ConstraintSpec::CableCable {
                radius: cable_radius(t)?,
            })
        }
        "inclination" => {
            t.deny_unknown(&["kind", "min", "min_deg", "max", "max_deg"])?;
            let min = angle(t, "min")?.unwrap_or(Interval::ZERO);
            let max = angle(t, "max")?.ok_or_else(|| t.error("missing key `max_deg` (or `max`, rad): the largest inclination from the vertical"))?;
            if min.lo() < 0.0 || max.hi() > Interval::PI.hi() || min.lo() > max.hi() {
                return Err(t.error(format!(
                    "inclination limits must satisfy 0 ≤ min ≤ max ≤ π rad, found {min} and {max}"
                )));
            }
            Ok(ConstraintSpec::Inclination { min, max })
        }
        other => Err(kind_value.error(format!(
            "unknown constraint \"{other}\"; known: {}",
            ConstraintSpec::NAMES.join(", ")
        ))),
    }
}

fn parse_settings(
    solver: Option<&Table<'_>>,
    output: Option<&Table<'_>>,
    name: &str,
) -> Result<(PaveSettings, PathBuf, f64), FileError> {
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
        ])?;
        if let Some(v) = t.get("eps_position") {
            eps_position = positive(&v)?;
        }
        if let Some(a) = angle(t, "eps_orientation")? {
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
    let mut checkpoint_every_s = crate::workspace::DEFAULT_CHECKPOINT_EVERY_S;
    if let Some(t) = output {
        t.deny_unknown(&["dir", "checkpoint_every_s"])?;
        if let Some(v) = t.get("dir") {
            dir = PathBuf::from(v.as_str()?);
        }
        if let Some(v) = t.get("checkpoint_every_s") {
            checkpoint_every_s = positive(&v)?;
        }
    }
    Ok((s, dir, checkpoint_every_s))
}

/// Length of cable from its attachment point that `cable_platform` does not
/// test by default (m).
const DEFAULT_ATTACHMENT_CLEARANCE: f64 = 0.02;

/// The optional `cable_radius` key (m, ≥ 0).
fn cable_radius(t: &Table<'_>) -> Result<Option<f64>, FileError> {
    let Some(v) = t.get("cable_radius") else {
        return Ok(None);
    };
    let r = v.as_f64()?;
    if r.is_finite() && r >= 0.0 {
        Ok(Some(r))
    } else {
        Err(v.error(format!("expected a cable radius ≥ 0 (m), found {r}")))
    }
}

fn positive(v: &Value<'_>) -> Result<f64, FileError> {
    let x = v.as_f64()?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(v.error(format!("expected a positive number, found {x}")))
    }
}
