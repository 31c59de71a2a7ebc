//! The robot model: cables, platform and gravity, every parameter an interval.

use crate::interval::{IVec3, Interval};
use crate::solver::UnknownName;
use serde::{Deserialize, Serialize};

/// How cables are modelled.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CableModel {
    /// Ideal segment: rigid and massless (the model of the geometric
    /// workspace and of the segment statics).
    #[default]
    Segment,
    /// Elastic segment: massless, straight, stretched by its tension (Hooke,
    /// `axial_stiffness`). Its statics are the segment's; its lengths to
    /// command are shorter than the chords.
    Elastic,
    /// Elastic catenary (Irvine): heavy and elastic, sagging under its
    /// weight (`linear_mass`, `axial_stiffness`; inextensible without the
    /// latter). The SEW and WFW constraints then use the inverse model over
    /// pose boxes.
    Catenary,
}

impl CableModel {
    /// The model's name in files and options: `segment`, `elastic`, `catenary`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            CableModel::Segment => "segment",
            CableModel::Elastic => "elastic",
            CableModel::Catenary => "catenary",
        }
    }

    /// The model named `name`.
    ///
    /// # Errors
    ///
    /// [`UnknownName`] for another name.
    pub fn from_name(name: &str) -> Result<CableModel, UnknownName> {
        [
            CableModel::Segment,
            CableModel::Elastic,
            CableModel::Catenary,
        ]
        .into_iter()
        .find(|m| m.name() == name)
        .ok_or_else(|| UnknownName {
            what: "cable model",
            name: name.into(),
            known: "\"segment\", \"elastic\" or \"catenary\"",
        })
    }
}

/// One cable, from its exit point on the base to its attachment point on the
/// platform. Every parameter is an interval (a tolerance or an uncertainty).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cable {
    /// Exit point A_i (cable guide), world frame (m).
    pub exit_point: IVec3,
    /// Attachment point B_i, platform frame (m).
    pub platform_point: IVec3,
    /// Minimal length ρ_min (m).
    pub length_min: Interval,
    /// Maximal length ρ_max (m).
    pub length_max: Interval,
    /// Linear mass μ0 (kg/m), if given.
    pub linear_mass: Option<Interval>,
    /// Axial stiffness E·S0 (N), if given.
    pub axial_stiffness: Option<Interval>,
    /// Diameter (m), if given.
    pub diameter: Option<Interval>,
    /// Breaking load (N), if given.
    pub breaking_load: Option<Interval>,
    /// Minimal tension τ_min (N), if given.
    pub tension_min: Option<Interval>,
    /// Maximal tension τ_max (N), if given.
    pub tension_max: Option<Interval>,
}

/// The mobile platform.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Platform {
    /// Mass (kg).
    pub mass: Interval,
    /// Centre of mass, platform frame (m).
    pub centre_of_mass: IVec3,
}

/// A cable-driven parallel robot with its tolerances.
///
/// Poses are `(x, y, z, roll, pitch, yaw)`: the position of the platform
/// frame's origin Q in the world frame (m) and its orientation (rad, fixed-axis
/// roll–pitch–yaw, see [`crate::interval::rotation_matrix`]). z points up.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Robot {
    /// A name for reports.
    pub name: String,
    /// The cables, in order (cable i joins A_i to B_i).
    pub cables: Vec<Cable>,
    /// The platform.
    pub platform: Platform,
    /// Gravity vector, world frame (m/s²), e.g. `(0, 0, −9.81)`.
    pub gravity: IVec3,
    /// Cable model.
    pub cable_model: CableModel,
}

impl Robot {
    /// Number of cables.
    #[must_use]
    pub fn n_cables(&self) -> usize {
        self.cables.len()
    }
}
