//! Design-intrinsic interference (thesis 4.2.5, SPEC 5.1): collisions no
//! control can avoid, checked once per job before the paving — an obstacle
//! in the required workspace, an exit point in an obstacle, an exit point in
//! the required workspace. The required workspace is the box of positions of
//! the platform's reference point Q; the exit points are their (uncertain)
//! boxes.
//!
//! Each check says **apart** (proven, for every value of the robot's
//! parameters), **meets** (proven: a point of the workspace inside the
//! obstacle; an exit-point box wholly inside the obstacle or the workspace,
//! so every robot of the tolerances collides) or **undetermined**. The
//! design is proven free of them only when every check is apart.

use super::sheath::{box_inside, box_meets};
use super::Mesh;
use crate::interval::IVec3;
use crate::robot::Robot;

/// The kinds of design checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum DesignCheck {
    /// An obstacle against the required workspace.
    #[serde(rename = "obstacle/workspace")]
    ObstacleWorkspace,
    /// An obstacle against an exit-point box.
    #[serde(rename = "obstacle/exit_point")]
    ObstacleExitPoint,
    /// The required workspace against an exit-point box.
    #[serde(rename = "workspace/exit_point")]
    WorkspaceExitPoint,
}

/// What a design check proved.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Contact {
    /// Proven apart.
    Apart,
    /// Proven to meet.
    Meets,
    /// Neither.
    Undetermined,
}

/// A design check that is not proven apart.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DesignClash {
    /// Which check.
    pub kind: DesignCheck,
    /// The cable whose exit-point box is concerned (0-based), if any.
    pub cable: Option<usize>,
    /// The job constraint holding the obstacle (0-based), if any.
    pub constraint: Option<usize>,
    /// Meets or undetermined.
    pub contact: Contact,
}

fn contact(meets: Option<bool>) -> Contact {
    match meets {
        Some(false) => Contact::Apart,
        Some(true) => Contact::Meets,
        None => Contact::Undetermined,
    }
}

/// The design checks of `robot` for the required positions `positions` (m)
/// and the obstacles `(constraint index, mesh)`: those not proven apart.
#[must_use]
pub fn design_clashes(
    robot: &Robot,
    positions: &IVec3,
    obstacles: &[(usize, &Mesh)],
) -> Vec<DesignClash> {
    let mut out = Vec::new();
    let mut report = |kind, cable, constraint, c| {
        if c != Contact::Apart {
            out.push(DesignClash {
                kind,
                cable,
                constraint,
                contact: c,
            });
        }
    };
    for &(k, mesh) in obstacles {
        report(
            DesignCheck::ObstacleWorkspace,
            None,
            Some(k),
            contact(box_meets(positions, mesh)),
        );
        for (i, cable) in robot.cables.iter().enumerate() {
            // Every robot of the tolerances collides only if the whole box is
            // inside; a proven shared point alone is not enough.
            let c = match box_meets(&cable.exit_point, mesh) {
                Some(false) => Contact::Apart,
                _ if box_inside(&cable.exit_point, mesh) => Contact::Meets,
                _ => Contact::Undetermined,
            };
            report(DesignCheck::ObstacleExitPoint, Some(i), Some(k), c);
        }
    }
    for (i, cable) in robot.cables.iter().enumerate() {
        let a = &cable.exit_point;
        let c = if (0..3).any(|k| a[k].disjoint(positions[k])) {
            Contact::Apart
        } else if (0..3).all(|k| a[k].subset(positions[k])) {
            Contact::Meets
        } else {
            Contact::Undetermined
        };
        report(DesignCheck::WorkspaceExitPoint, Some(i), None, c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::{box_mesh, join_shells, Placement};
    use crate::interval::Interval;

    fn robot() -> Robot {
        let text = r#"
[platform]
mass = 1.0
[cable_defaults]
platform_point = [0.0, 0.0, 0.0]
length_min = 0.1
length_max = 9.0
exit_point_tolerance = 0.01
[[cable]]
exit_point = [0.0, 0.0, 3.0]
[[cable]]
exit_point = [4.0, 0.0, 3.0]
"#;
        crate::io::parse_robot(&crate::io::Document::from_text(
            std::path::Path::new("t.toml"),
            text,
        ))
        .unwrap()
    }

    fn cube(centre: [f64; 3], half: f64) -> Mesh {
        let (v, t) = box_mesh(centre.map(|c| c - half), centre.map(|c| c + half));
        Mesh::new("cube", v, t, Placement::default(), 0.001).unwrap()
    }

    /// Issue 12: an exit point and the workspace inside the overlap of two
    /// shells of an obstacle (ray parity counted them outside both), and a
    /// shell in the workspace listed after a far one.
    #[test]
    fn every_shell_of_an_obstacle_counts() {
        let r = robot();
        let parts = [
            ([3.5, -0.5, 2.5], [4.2, 0.5, 3.5]),
            ([3.8, -0.5, 2.5], [4.5, 0.5, 3.5]),
            ([20.0; 3], [21.0; 3]),
            ([1.9, -0.1, 0.9], [2.1, 0.1, 1.1]),
        ];
        let (v, t) = join_shells(parts.iter().map(|&(lo, hi)| box_mesh(lo, hi)));
        let mesh = Mesh::new("shells", v, t, Placement::default(), 0.001).unwrap();
        let w = positions([3.9, -0.1, 2.6], [4.1, 0.1, 2.7]);
        let found: Vec<_> = design_clashes(&r, &w, &[(0, &mesh)])
            .iter()
            .map(|c| (c.kind, c.cable, c.contact))
            .collect();
        assert!(found.contains(&(DesignCheck::ObstacleWorkspace, None, Contact::Meets)));
        assert!(found.contains(&(DesignCheck::ObstacleExitPoint, Some(1), Contact::Meets)));
        let w = positions([1.0, -1.0, 0.5], [3.0, 1.0, 2.0]);
        let found = design_clashes(&r, &w, &[(0, &mesh)]);
        assert_eq!(found[0].kind, DesignCheck::ObstacleWorkspace);
        assert_eq!(found[0].contact, Contact::Meets);
    }

    fn positions(lo: [f64; 3], hi: [f64; 3]) -> IVec3 {
        IVec3([0, 1, 2].map(|k| Interval::new(lo[k], hi[k])))
    }

    #[test]
    fn checks_by_kind() {
        let r = robot();
        let w = positions([1.0, -1.0, 0.5], [3.0, 1.0, 2.0]);
        assert!(design_clashes(&r, &w, &[]).is_empty());
        // A cube in the workspace, one around cable 2's exit point, one far.
        let inside = cube([2.0, 0.0, 1.0], 0.2);
        let around = cube([4.0, 0.0, 3.0], 0.5);
        let far = cube([10.0, 0.0, 1.0], 0.5);
        let clashes = design_clashes(&r, &w, &[(0, &inside), (1, &around), (2, &far)]);
        let found: Vec<_> = clashes
            .iter()
            .map(|c| (c.kind, c.cable, c.constraint, c.contact))
            .collect();
        assert_eq!(
            found,
            vec![
                (
                    DesignCheck::ObstacleWorkspace,
                    None,
                    Some(0),
                    Contact::Meets
                ),
                (
                    DesignCheck::ObstacleExitPoint,
                    Some(1),
                    Some(1),
                    Contact::Meets
                ),
            ]
        );
        // A workspace reaching part of an exit-point box (undetermined), then
        // the whole box (meets).
        let partly = positions([-1.0, -1.0, 0.5], [0.0, 1.0, 3.0]);
        assert_eq!(
            design_clashes(&r, &partly, &[])[0].contact,
            Contact::Undetermined
        );
        let whole = positions([-1.0, -1.0, 0.5], [1.0, 1.0, 3.5]);
        assert_eq!(design_clashes(&r, &whole, &[])[0].contact, Contact::Meets);
        // A cube straddling the workspace's face: a vertex inside, meets.
        let straddle = cube([3.0, 0.0, 1.0], 0.2);
        assert_eq!(
            design_clashes(&r, &w, &[(0, &straddle)])[0].contact,
            Contact::Meets
        );
    }
}
