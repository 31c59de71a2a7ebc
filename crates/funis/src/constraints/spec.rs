//! The constraint registry (issue 13): every constraint kind of job files,
//! the command line and Python, its parameters — read from one parser, with
//! the same keys, units and sound decimal enclosures wherever they come
//! from — and the constraint it builds for a robot.
//!
//! Parameters come as a TOML table: a job file's `[[constraint]]`, or
//! `key = value` pairs from the command line (`--constraint
//! inclination:max_deg=38`) and Python (`("inclination", {"max_deg": 38})`),
//! which [`ConstraintSpec::from_pairs`] writes into one.

use super::{
    CableCable, CableLength, CableObstacle, CablePlatform, CatenaryWorkspace, Inclination,
    PlatformObstacle, StaticEquilibrium, WrenchClosure, WrenchFeasible,
};
use crate::collision::{MeshError, MeshSource, Placement};
use crate::interval::Interval;
use crate::io::{Document, FileError, Table, Value};
use crate::robot::{CableModel, Robot};
use crate::solver::Constraint;
use serde::{Deserialize, Serialize};
use std::path::Path;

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
        platform: MeshSource,
        /// The obstacle mesh, placed in the world frame.
        obstacle: MeshSource,
    },
    /// No interference between the (straight) cables and an obstacle mesh
    /// (thesis 4.4).
    CableObstacle {
        /// The obstacle mesh, placed in the world frame.
        obstacle: MeshSource,
        /// The cables' radius (m); default half each cable's diameter.
        radius: Option<f64>,
    },
    /// No (straight) cable meets the platform's mesh beyond `clearance`
    /// from its attachment point (thesis 4.2).
    CablePlatform {
        /// The platform mesh, placed in the platform frame.
        platform: MeshSource,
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

    /// The constraint `kind` with parameters given as `(key, value)` pairs,
    /// each value in TOML syntax (`38`, `"0 ± 10"`, `[0, 1]`), read by the
    /// same parser as job files; `base` is the folder mesh files are
    /// relative to.
    ///
    /// # Errors
    ///
    /// [`FileError`] naming the key and what is expected.
    pub fn from_pairs(
        kind: &str,
        params: &[(String, String)],
        base: &Path,
    ) -> Result<ConstraintSpec, FileError> {
        let origin = format!("constraint {kind}");
        let invalid = |key: &str, message: String| FileError::Parameter {
            origin: origin.clone(),
            key: key.into(),
            message,
        };
        let mut text = format!("kind = {}\n", toml_string(kind));
        for (key, value) in params {
            let bare = !key.is_empty()
                && key
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
            if !bare {
                return Err(invalid(
                    key,
                    "a parameter name is letters, digits and _".into(),
                ));
            }
            text += &format!("{key} = {value}\n");
        }
        let doc = Document::from_text(Path::new(&origin), &text);
        doc.with_root(|root| ConstraintSpec::from_table(&root, base))
            .map_err(|e| match e {
                FileError::Invalid { key, message, .. } => invalid(&key, message),
                FileError::Syntax { message, .. } => invalid(
                    "value",
                    format!(
                        "not a number, a \"value ± tolerance\" string or a [..] list: {message}"
                    ),
                ),
                other => other,
            })
    }

    /// The constraint of a job file's `[[constraint]]` table (mesh files
    /// relative to `base`).
    ///
    /// # Errors
    ///
    /// [`FileError`] naming the key and what is expected.
    pub fn from_table(t: &Table<'_>, base: &Path) -> Result<ConstraintSpec, FileError> {
        let kind_value = t.required("kind", &format!("one of {}", Self::NAMES.join(", ")))?;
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
                let source = |who: &str| -> Result<MeshSource, FileError> {
                    let file_value = t.required(
                        &format!("{who}_mesh"),
                        "the STL file of the mesh (relative to the job file)",
                    )?;
                    let file = base.join(file_value.as_str()?);
                    let mut placement = Placement::default();
                    if let Some(v) = t.get(&format!("{who}_scale")) {
                        placement.scale = v.as_f64()?;
                    }
                    if let Some(v) = t.get(&format!("{who}_translation")) {
                        placement.translation = v.as_three("x, y, z (m)", Value::as_f64)?;
                    }
                    if let Some(v) = t.get(&format!("{who}_rotation_deg")) {
                        placement.rotation = v
                            .as_three("roll, pitch, yaw (degrees)", Value::as_f64)?
                            .map(f64::to_radians);
                    }
                    MeshSource::load(file, placement, profile_error)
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
                let min = t.angle("min")?.unwrap_or(Interval::ZERO);
                let max = t.angle("max")?.ok_or_else(|| t.error("missing key `max_deg` (or `max`, rad): the largest inclination from the vertical"))?;
                if min.lo() < 0.0 || max.hi() > Interval::PI.hi() || min.lo() > max.hi() {
                    return Err(t.error(format!(
                        "inclination limits must satisfy 0 ≤ min ≤ max ≤ π rad, found {min} and {max}"
                    )));
                }
                Ok(ConstraintSpec::Inclination { min, max })
            }
            other => Err(kind_value.error(format!(
                "unknown constraint \"{other}\"; known: {}",
                Self::NAMES.join(", ")
            ))),
        }
    }

    /// The constraint for `robot`.
    ///
    /// # Errors
    ///
    /// [`MeshError`] if a mesh of the constraint no longer reads.
    pub fn build(&self, robot: &Robot) -> Result<Box<dyn Constraint>, MeshError> {
        Ok(match self {
            ConstraintSpec::CableLength => Box::new(CableLength::new(robot)),
            ConstraintSpec::Inclination { min, max } => {
                Box::new(Inclination::new(robot, *min, *max))
            }
            ConstraintSpec::Sew if robot.cable_model == CableModel::Catenary => {
                Box::new(CatenaryWorkspace::static_equilibrium(robot))
            }
            ConstraintSpec::Sew => Box::new(StaticEquilibrium::new(robot)),
            ConstraintSpec::Wcw => Box::new(WrenchClosure::new(robot)),
            ConstraintSpec::Secw => Box::new(WrenchClosure::static_equilibrium_closed(robot)),
            ConstraintSpec::Wfw { wrench } if robot.cable_model == CableModel::Catenary => {
                Box::new(CatenaryWorkspace::wrench_feasible(robot, *wrench))
            }
            ConstraintSpec::Wfw { wrench } => Box::new(WrenchFeasible::new(robot, *wrench)),
            ConstraintSpec::PlatformObstacle { platform, obstacle } => {
                Box::new(PlatformObstacle::new(platform.mesh()?, obstacle.mesh()?))
            }
            ConstraintSpec::CableObstacle { obstacle, radius } => {
                Box::new(CableObstacle::new(robot, obstacle.mesh()?, *radius))
            }
            ConstraintSpec::CablePlatform {
                platform,
                radius,
                clearance,
            } => Box::new(CablePlatform::new(
                robot,
                platform.mesh()?,
                *radius,
                *clearance,
            )),
            ConstraintSpec::CableCable { radius } => Box::new(CableCable::new(robot, *radius)),
        })
    }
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

/// `s` as a TOML basic string.
fn toml_string(s: &str) -> String {
    let escaped: String = s
        .chars()
        .flat_map(|c| match c {
            '"' => vec!['\\', '"'],
            '\\' => vec!['\\', '\\'],
            c if c.is_control() => format!("\\u{:04x}", c as u32).chars().collect(),
            c => vec![c],
        })
        .collect();
    format!("\"{escaped}\"")
}
