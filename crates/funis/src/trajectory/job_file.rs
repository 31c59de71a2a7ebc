//! Trajectory job files (TOML, `docs/FORMAT.md`): an analysis job's robot,
//! constraints, solver and output tables, with a `[trajectory]` table in
//! place of `[workspace]`: waypoints (in the file or a CSV file), their
//! interpolation, the tracking error and the time ε.

use super::{Interpolation, Path, Pose, TrajectoryJob, TrajectoryTask};
use crate::interval::Interval;
use crate::io::{decimal_enclosure, degree, Document, FileError, Table, Value};
use crate::job::{parse_job_with, Job, JobKind};
use crate::solver::Traversal;
use std::path::Path as FilePath;

/// Time intervals the span is cut into by default (ε = span / this).
const DEFAULT_STEPS: f64 = 512.0;

/// The columns of a trajectory CSV file, in order.
pub const CSV_COLUMNS: [&str; 7] = ["t", "x", "y", "z", "roll", "pitch", "yaw"];

/// Reads and validates a trajectory job file, the robot file it names and
/// its CSV file of waypoints if it has one.
///
/// # Errors
///
/// [`FileError`] naming the file, line and key of what is wrong.
pub fn read_trajectory_job(path: &FilePath) -> Result<TrajectoryJob, FileError> {
    parse_trajectory_job(&Document::read(path)?)
}

/// Validates the trajectory job described by `doc`.
///
/// # Errors
///
/// [`FileError`] naming the line and key of what is wrong.
pub fn parse_trajectory_job(doc: &Document) -> Result<TrajectoryJob, FileError> {
    let Job {
        name,
        robot_file,
        task,
        mut settings,
        output_dir,
        ..
    } = parse_job_with(doc, JobKind::Trajectory)?;
    doc.with_root(|root| {
        let solver = root.get("solver");
        let solver = solver.as_ref().map(|v| v.as_table()).transpose()?;
        if let Some(t) = &solver {
            for key in ["eps_position", "eps_orientation", "eps_orientation_deg", "bisection", "measure"] {
                if let Some(v) = t.get(key) {
                    return Err(v.error(
                        "a trajectory is cut in time only: give its time resolution as [trajectory] eps_time (s)",
                    ));
                }
            }
        }
        if solver.as_ref().and_then(|t| t.get("traversal")).is_none() {
            settings.traversal = Traversal::Exhaustive;
        }
        let value = root.required(
            "trajectory",
            "a [trajectory] table with waypoints (or file) and tracking_error",
        )?;
        let t = value.as_table()?;
        t.deny_unknown(&[
            "waypoints",
            "file",
            "interpolation",
            "angle_unit",
            "tracking_position",
            "tracking_orientation",
            "eps_time",
        ])?;
        let scale = match t.get("angle_unit") {
            None => degree(),
            Some(v) => match v.as_str()? {
                "deg" => degree(),
                "rad" => Interval::ONE,
                other => return Err(v.error(format!("expected \"deg\" or \"rad\", found \"{other}\""))),
            },
        };
        let interpolation = match t.get("interpolation") {
            None => Interpolation::Cubic,
            Some(v) => Interpolation::from_name(v.as_str()?).map_err(|e| v.error(e.to_string()))?,
        };
        let base = doc.path().parent().unwrap_or(FilePath::new("."));
        let (times, poses, place) = match (t.get("waypoints"), t.get("file")) {
            (Some(_), Some(v)) => {
                return Err(v.error("give either `waypoints` or `file` (a CSV file), not both"))
            }
            (Some(v), None) => {
                let (times, poses) = waypoints_of_toml(&v, scale)?;
                (times, poses, v)
            }
            (None, Some(v)) => {
                let file = base.join(v.as_str()?);
                let (times, poses) = read_waypoints_csv(&file, scale)?;
                (times, poses, v)
            }
            (None, None) => {
                return Err(t.error(
                    "missing key `waypoints` ([[t, x, y, z, roll, pitch, yaw], …]) or `file` (a CSV file of these columns)",
                ))
            }
        };
        let path = Path::new(interpolation, times, poses).map_err(|e| place.error(e.to_string()))?;
        let position = half_widths(&t, "tracking_position", Interval::ONE)?;
        let orientation = half_widths(&t, "tracking_orientation", scale)?;
        let tracking_error = [
            position[0],
            position[1],
            position[2],
            orientation[0],
            orientation[1],
            orientation[2],
        ];
        let span = path.span();
        let eps_time = match t.get("eps_time") {
            None => span.width() / DEFAULT_STEPS,
            Some(v) => {
                let e = v.as_f64()?;
                if !(e > 0.0 && e.is_finite()) {
                    return Err(v.error(format!("eps_time must be a positive number of seconds, found {e}")));
                }
                e
            }
        };
        settings.eps = vec![eps_time];
        Ok(TrajectoryJob {
            name,
            robot_file,
            task: TrajectoryTask {
                robot: task.robot,
                path,
                tracking_error,
                constraints: task.constraints,
            },
            settings,
            output_dir,
        })
    })
}

/// A tracking error's half-widths from `key` (a number for the three axes,
/// or three numbers; required: 0 is a choice, with its consequence), times
/// `scale` (for angles), each the upper bound of its enclosure.
fn half_widths(t: &Table<'_>, key: &str, scale: Interval) -> Result<[f64; 3], FileError> {
    let v = t.required(
        key,
        "the half-width of the box of poses around each commanded one (one number or three; 0 for none, \
         and then no robot can be proven to fail: no float pose is known to be the commanded one)",
    )?;
    let read = |item: &Value<'_>| -> Result<f64, FileError> {
        let x = item.as_number()?;
        if x.lo() < 0.0 {
            return Err(item.error("a tracking error is a half-width: it must be ≥ 0"));
        }
        Ok((x * scale).hi())
    };
    if v.as_array().is_ok() {
        v.as_three("x, y, z or roll, pitch, yaw", read)
    } else {
        Ok([read(&v)?; 3])
    }
}

/// Waypoints from a TOML array of rows `[t, x, y, z, roll, pitch, yaw]`.
fn waypoints_of_toml(
    v: &Value<'_>,
    scale: Interval,
) -> Result<(Vec<Interval>, Vec<Pose>), FileError> {
    let mut times = Vec::new();
    let mut poses = Vec::new();
    for row in v.as_array()? {
        let items = row.as_array()?;
        if items.len() != CSV_COLUMNS.len() {
            return Err(row.error(format!(
                "a waypoint is [t, x, y, z, roll, pitch, yaw] (s, m, angles), found {} numbers",
                items.len()
            )));
        }
        let numbers = items
            .iter()
            .map(Value::as_number)
            .collect::<Result<Vec<_>, _>>()?;
        times.push(numbers[0]);
        poses.push(pose_of(&numbers[1..], scale));
    }
    Ok((times, poses))
}

fn pose_of(numbers: &[Interval], scale: Interval) -> Pose {
    std::array::from_fn(|j| {
        if j < 3 {
            numbers[j]
        } else {
            numbers[j] * scale
        }
    })
}

/// Waypoints from a CSV file: a header naming the columns
/// [`CSV_COLUMNS`] in order, then one row of numbers per waypoint (`#`
/// starts a comment line).
///
/// # Errors
///
/// [`FileError`] naming the file and line of what is wrong.
pub fn read_waypoints_csv(
    file: &FilePath,
    scale: Interval,
) -> Result<(Vec<Interval>, Vec<Pose>), FileError> {
    let invalid = |line: u64, message: String| FileError::Invalid {
        file: file.into(),
        line: line as usize,
        key: "trajectory.file".into(),
        message,
    };
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_path(file)
        .map_err(|e| match e.into_kind() {
            csv::ErrorKind::Io(source) => FileError::Io {
                file: file.into(),
                source,
            },
            other => invalid(1, format!("{other:?}")),
        })?;
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| invalid(1, e.to_string()))?
        .iter()
        .map(str::to_lowercase)
        .collect();
    if header != CSV_COLUMNS {
        return Err(invalid(
            1,
            format!(
                "the header must name the columns {} (s, m, angles), found {}",
                CSV_COLUMNS.join(","),
                header.join(",")
            ),
        ));
    }
    let mut times = Vec::new();
    let mut poses = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(1, csv::Position::line);
            invalid(line, e.to_string())
        })?;
        let line = record.position().map_or(1, csv::Position::line);
        let numbers = record
            .iter()
            .map(|text| {
                decimal_enclosure(text)
                    .ok_or_else(|| invalid(line, format!("`{text}` is not a finite number")))
            })
            .collect::<Result<Vec<_>, _>>()?;
        times.push(numbers[0]);
        poses.push(pose_of(&numbers[1..], scale));
    }
    Ok((times, poses))
}
