//! Design variables (issue 15; thesis 5.7), and what is decided of a
//! discrete variable's nodes. Each variable sets robot parameters
//! through affine maps, so that a few variables describe a whole frame
//! (symmetric designs: `x` of cables 1–2 = −a, of cables 5–6 = +a).

use crate::interval::{IVec3, Interval, IntervalBox};
use crate::robot::Robot;
use serde::{Deserialize, Serialize};

/// A per-cable quantity of the robot model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CableQuantity {
    /// A coordinate (0 = x, 1 = y, 2 = z) of the exit point A_i (m).
    ExitPoint(usize),
    /// A coordinate of the attachment point B_i, platform frame (m).
    PlatformPoint(usize),
    /// ρ_min (m).
    LengthMin,
    /// ρ_max (m).
    LengthMax,
    /// τ_min (N).
    TensionMin,
    /// τ_max (N).
    TensionMax,
    /// μ0 (kg/m).
    LinearMass,
    /// E·S0 (N).
    AxialStiffness,
    /// Diameter (m).
    Diameter,
}

/// A parameter of the robot model a design variable may set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Parameter {
    /// A quantity of one cable (index from 0).
    Cable {
        /// The cable (from 0).
        cable: usize,
        /// The quantity.
        quantity: CableQuantity,
    },
    /// The platform's mass (kg).
    PlatformMass,
    /// A coordinate of the platform's centre of mass (m, platform frame).
    CentreOfMass(usize),
}

const AXES: [&str; 3] = ["x", "y", "z"];
const SCALARS: [(&str, CableQuantity); 7] = [
    ("length_min", CableQuantity::LengthMin),
    ("length_max", CableQuantity::LengthMax),
    ("tension_min", CableQuantity::TensionMin),
    ("tension_max", CableQuantity::TensionMax),
    ("linear_mass", CableQuantity::LinearMass),
    ("axial_stiffness", CableQuantity::AxialStiffness),
    ("diameter", CableQuantity::Diameter),
];

/// What a parameter name should look like, for error messages.
pub const PARAMETER_NAMES: &str = "`cable[i].exit_point.x` (y, z), `cable[i].platform_point.x`, \
`cable[i].length_min`, `length_max`, `tension_min`, `tension_max`, `linear_mass`, \
`axial_stiffness`, `diameter` (cables from 1), `platform.mass`, `platform.centre_of_mass.x` (y, z)";

impl Parameter {
    /// The parameter named `name` (`cable[2].exit_point.x`, cables from 1;
    /// `platform.mass`; `platform.centre_of_mass.z`) on a robot of
    /// `n_cables` cables.
    ///
    /// # Errors
    ///
    /// What is wrong with the name, for the caller's message.
    pub fn from_name(name: &str, n_cables: usize) -> Result<Parameter, String> {
        let unknown = || format!("unknown parameter `{name}`: expected {PARAMETER_NAMES}");
        let axis = |s: &str| AXES.iter().position(|a| *a == s);
        if name == "platform.mass" {
            return Ok(Parameter::PlatformMass);
        }
        if let Some(a) = name.strip_prefix("platform.centre_of_mass.") {
            return axis(a).map(Parameter::CentreOfMass).ok_or_else(unknown);
        }
        let rest = name.strip_prefix("cable[").ok_or_else(unknown)?;
        let (index, quantity) = rest.split_once("].").ok_or_else(unknown)?;
        let cable: usize = index.parse().map_err(|_| unknown())?;
        if cable == 0 || cable > n_cables {
            return Err(format!(
                "`{name}`: the robot has cables 1 to {n_cables}, not {cable}"
            ));
        }
        let quantity = match quantity.split_once('.') {
            Some(("exit_point", a)) => CableQuantity::ExitPoint(axis(a).ok_or_else(unknown)?),
            Some(("platform_point", a)) => {
                CableQuantity::PlatformPoint(axis(a).ok_or_else(unknown)?)
            }
            Some(_) => return Err(unknown()),
            None => SCALARS
                .iter()
                .find(|(n, _)| *n == quantity)
                .map(|(_, q)| *q)
                .ok_or_else(unknown)?,
        };
        Ok(Parameter::Cable {
            cable: cable - 1,
            quantity,
        })
    }

    /// The parameter's name, as [`Parameter::from_name`] reads it.
    #[must_use]
    pub fn name(&self) -> String {
        match *self {
            Parameter::PlatformMass => "platform.mass".into(),
            Parameter::CentreOfMass(a) => format!("platform.centre_of_mass.{}", AXES[a]),
            Parameter::Cable { cable, quantity } => {
                let q = match quantity {
                    CableQuantity::ExitPoint(a) => format!("exit_point.{}", AXES[a]),
                    CableQuantity::PlatformPoint(a) => format!("platform_point.{}", AXES[a]),
                    other => SCALARS
                        .iter()
                        .find(|(_, q)| *q == other)
                        .map_or_else(String::new, |(n, _)| (*n).to_string()),
                };
                format!("cable[{}].{q}", cable + 1)
            }
        }
    }

    /// Whether the parameter is a position (which may be negative); every
    /// other parameter must stay ≥ 0 (and E·S0 > 0).
    #[must_use]
    pub fn is_coordinate(&self) -> bool {
        matches!(
            self,
            Parameter::CentreOfMass(_)
                | Parameter::Cable {
                    quantity: CableQuantity::ExitPoint(_) | CableQuantity::PlatformPoint(_),
                    ..
                }
        )
    }

    /// The parameter's value in `robot` (`None` for an optional quantity the
    /// robot does not give).
    #[must_use]
    pub fn get(&self, robot: &Robot) -> Option<Interval> {
        match *self {
            Parameter::PlatformMass => Some(robot.platform.mass),
            Parameter::CentreOfMass(a) => Some(robot.platform.centre_of_mass[a]),
            Parameter::Cable { cable, quantity } => {
                let c = &robot.cables[cable];
                match quantity {
                    CableQuantity::ExitPoint(a) => Some(c.exit_point[a]),
                    CableQuantity::PlatformPoint(a) => Some(c.platform_point[a]),
                    CableQuantity::LengthMin => Some(c.length_min),
                    CableQuantity::LengthMax => Some(c.length_max),
                    CableQuantity::TensionMin => c.tension_min,
                    CableQuantity::TensionMax => c.tension_max,
                    CableQuantity::LinearMass => c.linear_mass,
                    CableQuantity::AxialStiffness => c.axial_stiffness,
                    CableQuantity::Diameter => c.diameter,
                }
            }
        }
    }

    fn set(&self, robot: &mut Robot, value: Interval) {
        let set_axis = |v: &mut IVec3, a: usize| v.0[a] = value;
        match *self {
            Parameter::PlatformMass => robot.platform.mass = value,
            Parameter::CentreOfMass(a) => set_axis(&mut robot.platform.centre_of_mass, a),
            Parameter::Cable { cable, quantity } => {
                let c = &mut robot.cables[cable];
                match quantity {
                    CableQuantity::ExitPoint(a) => set_axis(&mut c.exit_point, a),
                    CableQuantity::PlatformPoint(a) => set_axis(&mut c.platform_point, a),
                    CableQuantity::LengthMin => c.length_min = value,
                    CableQuantity::LengthMax => c.length_max = value,
                    CableQuantity::TensionMin => c.tension_min = Some(value),
                    CableQuantity::TensionMax => c.tension_max = Some(value),
                    CableQuantity::LinearMass => c.linear_mass = Some(value),
                    CableQuantity::AxialStiffness => c.axial_stiffness = Some(value),
                    CableQuantity::Diameter => c.diameter = Some(value),
                }
            }
        }
    }
}

/// One parameter set by a variable: `offset + scale·v`, plus the tolerance
/// the robot file gives that parameter (its interval about its midpoint:
/// a surveyed exit point keeps its survey error around the design value).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Target {
    /// The parameter.
    pub parameter: Parameter,
    /// The factor of the variable.
    pub scale: Interval,
    /// The constant added.
    pub offset: Interval,
}

/// A design variable: a range to search, the smallest width a solution
/// must have (the manufacturing tolerance) and the parameters it sets.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignVariable {
    /// A name for reports.
    pub name: String,
    /// The range searched.
    pub range: Interval,
    /// The width below which a design box is not bisected (in the
    /// variable's unit).
    pub min_width: f64,
    /// The parameters it sets.
    pub targets: Vec<Target>,
    /// A discrete variable's values (thesis 5.7.3: connection nodes), each
    /// known to ±`node_tolerance`; the search runs on the range, their hull.
    /// Empty for a continuous variable.
    #[serde(default)]
    pub nodes: Vec<f64>,
    /// The uncertainty of each node (±, in the variable's unit).
    #[serde(default)]
    pub node_tolerance: f64,
}

impl DesignVariable {
    /// The box of node `k` (its value ± the node tolerance, rounded
    /// outward).
    #[must_use]
    pub fn node_box(&self, k: usize) -> Interval {
        node_box(self.nodes[k], self.node_tolerance)
    }
}

/// What a combination of nodes is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NodeStatus {
    /// Every design of its uncertainty box (with the continuous variables in
    /// `solution`) is valid.
    Valid,
    /// A design of its uncertainty box fails.
    Invalid,
    /// Neither is proven.
    Undetermined,
}

/// One combination of nodes and its status.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NodeResult {
    /// The node's value for each discrete variable, in the variables' order.
    pub values: Vec<f64>,
    /// Its status.
    pub status: NodeStatus,
    /// For a valid node, a solution design box holding its uncertainty box.
    pub solution: Option<IntervalBox>,
}

/// The box of a node: `value ± tolerance`, rounded outward.
#[must_use]
pub fn node_box(value: f64, tolerance: f64) -> Interval {
    let (v, t) = (Interval::point(value), Interval::point(tolerance));
    Interval::new((v - t).lo(), (v + t).hi())
}

/// The box of every variable's range.
#[must_use]
pub fn design_space(variables: &[DesignVariable]) -> IntervalBox {
    IntervalBox::new(variables.iter().map(|v| v.range).collect())
}

/// `base` with every parameter a variable sets replaced by its map over
/// the design box `design` (one interval per variable), widened by the
/// base's tolerance of that parameter. Every robot of the design box (each
/// with every tolerance) is a robot of the result.
#[must_use]
pub fn design_robot(base: &Robot, variables: &[DesignVariable], design: &[Interval]) -> Robot {
    let mut robot = base.clone();
    for (variable, &v) in variables.iter().zip(design) {
        for t in &variable.targets {
            let tolerance = t
                .parameter
                .get(base)
                .map_or(Interval::ZERO, |b| b - Interval::point(b.mid()));
            t.parameter
                .set(&mut robot, t.offset + t.scale * v + tolerance);
        }
    }
    robot
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::read_robot;
    use std::path::Path;

    fn thesis6() -> Robot {
        read_robot(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/thesis6/robot.toml"))
            .unwrap()
    }

    #[test]
    fn names_read_back() {
        for name in [
            "cable[1].exit_point.x",
            "cable[6].platform_point.z",
            "cable[3].tension_max",
            "cable[2].axial_stiffness",
            "platform.mass",
            "platform.centre_of_mass.y",
        ] {
            assert_eq!(Parameter::from_name(name, 6).unwrap().name(), name);
        }
        for bad in [
            "cable[0].length_max",
            "cable[7].length_max",
            "cable[1].exit_point.w",
            "cable[1].colour",
            "platform.volume",
        ] {
            assert!(Parameter::from_name(bad, 6).is_err(), "{bad}");
        }
    }

    #[test]
    fn the_design_robot_holds_every_point_design_with_its_tolerance() {
        let base = thesis6();
        let variable = DesignVariable {
            name: "a".into(),
            range: Interval::new(9.0, 11.0),
            min_width: 0.05,
            targets: vec![
                Target {
                    parameter: Parameter::from_name("cable[1].exit_point.x", 6).unwrap(),
                    scale: Interval::point(-1.0),
                    offset: Interval::ZERO,
                },
                Target {
                    parameter: Parameter::from_name("cable[5].exit_point.x", 6).unwrap(),
                    scale: Interval::point(1.0),
                    offset: Interval::point(0.1),
                },
            ],
            nodes: Vec::new(),
            node_tolerance: 0.0,
        };
        let robot = design_robot(&base, &[variable], &[Interval::new(9.5, 10.0)]);
        let x1 = robot.cables[0].exit_point[0];
        let x5 = robot.cables[4].exit_point[0];
        // ±25 mm of the robot file around the design value.
        for a in [9.5, 9.75, 10.0] {
            for e in [-0.025, 0.0, 0.025] {
                assert!(x1.contains(-a + e), "{x1} ∌ {}", -a + e);
                assert!(x5.contains(a + 0.1 + e), "{x5} ∌ {}", a + 0.1 + e);
            }
        }
        assert!(x1.width() < 0.55 + 1e-9 && x5.width() < 0.55 + 1e-9);
        assert_eq!(robot.cables[1], base.cables[1]);
    }
}
