//! Robot files (TOML, SI units): see `docs/FORMAT.md`.

use super::toml_reader::{Document, FileError, Table, Value};
use crate::interval::{IVec3, Interval};
use crate::robot::{Cable, CableModel, Platform, Robot};
use std::path::Path;

/// Keys a `[[cable]]` table and `[cable_defaults]` may hold.
pub const CABLE_KEYS: [&str; 12] = [
    "exit_point",
    "platform_point",
    "exit_point_tolerance",
    "platform_point_tolerance",
    "length_min",
    "length_max",
    "linear_mass",
    "axial_stiffness",
    "diameter",
    "breaking_load",
    "tension_min",
    "tension_max",
];

/// Reads and validates a robot file.
pub fn read_robot(path: &Path) -> Result<Robot, FileError> {
    parse_robot(&Document::read(path)?)
}

/// Validates the robot described by `doc`.
pub fn parse_robot(doc: &Document) -> Result<Robot, FileError> {
    doc.with_root(|root| {
        // Issue 12: a job file given where a robot file is expected.
        if let Some(v) = ["robot", "workspace", "constraint"]
            .iter()
            .find_map(|k| root.get(k))
        {
            return Err(v.error(
                "this is a job file (it has robot, [workspace] and [[constraint]]); a robot file is expected here (with [platform] and [[cable]]): give the robot file the job names",
            ));
        }
        root.deny_unknown(&[
            "name",
            "gravity",
            "cable_model",
            "length_unit",
            "platform",
            "cable_defaults",
            "cable",
        ])?;
        let name = root.name_or_file_stem()?;
        let per_metre = match root.get("length_unit") {
            None => 1.0,
            Some(v) => match v.as_str()? {
                "m" => 1.0,
                "cm" => 100.0,
                "mm" => 1000.0,
                _ => return Err(v.error("expected \"m\", \"cm\" or \"mm\": the unit of this file's lengths")),
            },
        };
        let gravity = match root.get("gravity") {
            None => IVec3([Interval::ZERO, Interval::ZERO, -Interval::around(9.81)]),
            Some(v) if v.as_array().is_ok() => v.as_ivec3(Interval::ZERO)?,
            Some(v) => {
                let g = v.as_interval_within(0.0, 1e3, "gravity (m/s², along −z)")?;
                IVec3([Interval::ZERO, Interval::ZERO, -g])
            }
        };
        let cable_model_value = root.get("cable_model");
        let cable_model = cable_model_value
            .as_ref()
            .map_or(Ok(CableModel::Segment), parse_cable_model)?;
        let platform_value = root.required(
            "platform",
            "a [platform] table with mass (kg) and centre_of_mass (m)",
        )?;
        let platform_table = platform_value.as_table()?;
        platform_table.deny_unknown(&["mass", "centre_of_mass"])?;
        let platform = Platform {
            mass: platform_table
                .required("mass", "the platform mass (kg)")?
                .as_interval_within(0.0, 1e9, "mass (kg)")?,
            centre_of_mass: match platform_table.get("centre_of_mass") {
                Some(v) => v.as_ivec3(Interval::ZERO)?,
                None => IVec3::point([0.0; 3]),
            },
        };
        let defaults_value = root.get("cable_defaults");
        let defaults = match &defaults_value {
            Some(v) => {
                let t = v.as_table()?;
                t.deny_unknown(&CABLE_KEYS)?;
                Some(t)
            }
            None => None,
        };
        let cables_value = root.required("cable", "one [[cable]] table per cable")?;
        let mut cables = Vec::new();
        for item in cables_value.as_array()? {
            let table = item.as_table()?;
            table.deny_unknown(&CABLE_KEYS)?;
            cables.push(parse_cable(&table, defaults.as_ref())?);
        }
        if cables.is_empty() {
            return Err(cables_value.error("a robot needs at least one [[cable]]"));
        }
        let platform = Platform {
            centre_of_mass: in_metres(platform.centre_of_mass, per_metre),
            ..platform
        };
        let cables = cables.into_iter().map(|c| cable_in_metres(c, per_metre)).collect();
        let robot = Robot {
            name,
            cables,
            platform,
            gravity,
            cable_model,
        };
        if let (Some(v), Some(problem)) = (&cable_model_value, cable_model_problem(&robot)) {
            return Err(v.error(problem));
        }
        Ok(robot)
    })
}

/// `x` given in 1/`per_metre` m (e.g. mm for 1000), in m: divided with
/// outward rounding, so the enclosure holds the value the file wrote. An
/// exact zero stays exact (a point mass's zero platform points and centre of
/// mass are structural, and the statics constraints use that), and so does
/// everything in metres.
fn metres(x: Interval, per_metre: f64) -> Interval {
    if per_metre == 1.0 || x == Interval::ZERO {
        x
    } else {
        x / Interval::point(per_metre)
    }
}

fn in_metres(v: IVec3, per_metre: f64) -> IVec3 {
    IVec3(v.0.map(|x| metres(x, per_metre)))
}

/// A cable read in 1/`per_metre` m, its lengths in m (linear mass, in kg/m, and
/// the forces are not lengths).
fn cable_in_metres(c: Cable, per_metre: f64) -> Cable {
    Cable {
        exit_point: in_metres(c.exit_point, per_metre),
        platform_point: in_metres(c.platform_point, per_metre),
        length_min: metres(c.length_min, per_metre),
        length_max: metres(c.length_max, per_metre),
        diameter: c.diameter.map(|d| metres(d, per_metre)),
        ..c
    }
}

/// A `cable_model` value: `"segment"`, `"elastic"` or `"catenary"`.
pub(crate) fn parse_cable_model(v: &Value<'_>) -> Result<CableModel, FileError> {
    CableModel::from_name(v.as_str()?).map_err(|e| v.error(e.to_string()))
}

/// What the robot lacks for its cable model, if anything: an axial
/// stiffness on every cable for `elastic`, a linear mass and gravity along
/// −z for `catenary`.
pub(crate) fn cable_model_problem(robot: &Robot) -> Option<String> {
    let (key, what) = match robot.cable_model {
        CableModel::Segment => return None,
        CableModel::Elastic => (
            "axial_stiffness",
            "an elastic cable needs its axial stiffness E·S0 (N)",
        ),
        CableModel::Catenary => (
            "linear_mass",
            "a catenary cable needs its linear mass (kg/m)",
        ),
    };
    let missing = robot.cables.iter().position(|c| match robot.cable_model {
        CableModel::Elastic => c.axial_stiffness.is_none(),
        _ => c.linear_mass.is_none(),
    });
    if let Some(i) = missing {
        return Some(format!(
            "cable {} has no `{key}`: {what}; give it in [cable_defaults] or in the cable",
            i + 1
        ));
    }
    let g = robot.gravity;
    let along_z = g[0] == Interval::ZERO && g[1] == Interval::ZERO;
    (robot.cable_model == CableModel::Catenary && !along_z).then(|| {
        "the catenary model needs gravity along −z (give `gravity` as a number)".to_string()
    })
}

fn parse_cable(table: &Table<'_>, defaults: Option<&Table<'_>>) -> Result<Cable, FileError> {
    let lookup = |key: &str| table.get(key).or_else(|| defaults.and_then(|d| d.get(key)));
    let optional = |key: &str, what: &str| -> Result<Option<Interval>, FileError> {
        lookup(key)
            .map(|v| v.as_interval_within(0.0, f64::MAX, what))
            .transpose()
    };
    let tolerance = |key: &str| -> Result<Interval, FileError> {
        Ok(optional(key, "a tolerance (m, ± on each coordinate)")?.unwrap_or(Interval::ZERO))
    };
    let point = |key: &str, tol_key: &str, what: &str| -> Result<IVec3, FileError> {
        let tol = tolerance(tol_key)?;
        match lookup(key) {
            Some(v) => v.as_ivec3(tol),
            None => Err(table.error(format!("missing key `{key}`: expected {what}"))),
        }
    };
    let exit_point = point(
        "exit_point",
        "exit_point_tolerance",
        "the exit point A_i [x, y, z] (m, world frame)",
    )?;
    let platform_point = point(
        "platform_point",
        "platform_point_tolerance",
        "the attachment point B_i [x, y, z] (m, platform frame)",
    )?;
    let length_min = optional("length_min", "a length (m)")?.unwrap_or(Interval::ZERO);
    let length_max = match lookup("length_max") {
        Some(v) => v.as_interval_within(0.0, f64::MAX, "a length (m)")?,
        None => return Err(table.error(
            "missing key `length_max`: the maximal cable length (m), here or in [cable_defaults]",
        )),
    };
    if length_min.lo() > length_max.hi() {
        return Err(table.error(format!(
            "length_min {length_min} exceeds length_max {length_max}"
        )));
    }
    let tension_min = optional("tension_min", "a tension (N)")?;
    let tension_max = optional("tension_max", "a tension (N)")?;
    if let (Some(a), Some(b)) = (tension_min, tension_max) {
        if a.lo() > b.hi() {
            return Err(table.error(format!("tension_min {a} exceeds tension_max {b}")));
        }
    }
    Ok(Cable {
        exit_point,
        platform_point,
        length_min,
        length_max,
        linear_mass: optional("linear_mass", "a linear mass (kg/m)")?,
        axial_stiffness: match lookup("axial_stiffness") {
            Some(v) => {
                let k = v.as_interval_within(0.0, f64::MAX, "an axial stiffness E·S0 (N)")?;
                if k.lo() <= 0.0 {
                    return Err(v.error(format!(
                        "an axial stiffness E·S0 must be > 0 N, found {k} (for an inextensible cable leave the key out)"
                    )));
                }
                Some(k)
            }
            None => None,
        },
        diameter: optional("diameter", "a diameter (m)")?,
        breaking_load: optional("breaking_load", "a breaking load (N)")?,
        tension_min,
        tension_max,
    })
}
