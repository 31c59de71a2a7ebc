//! What a statics constraint proven inside a box proves for the others of the
//! same task (issue 14, item 4), so that the paver sets their bits without
//! evaluating them — a box where one test decides and another's enclosure is
//! too wide is then inside both.
//!
//! For every pose and parameter value `(x, p)` of the box, with the star
//! wrench matrix `W` (one column per cable, `T_i = τ_i / ρ_i`) and the weight
//! column `g = [g; QG × g]` (times the mass `M ≥ 0` where the weight acts):
//!
//! * **WCW ⇒ SECW**: the columns of `W` span ℝ⁶ positively, so the columns of
//!   `[W g]` do too;
//! * **SECW ⇒ SEW**: `W·t + λ·g = 0` with `t > 0, λ > 0` gives the tensions
//!   `τ_i = ρ_i·M·t_i/λ ≥ 0` that hold the weight `M·g`;
//! * **WFW ⇒ SEW** if the applied wrench box holds the zero wrench: its
//!   tensions for the wrench 0 hold the weight alone, and they are ≥ 0;
//! * **WFW ⇒ SECW** if, besides, the wrench box has a non-zero width in each
//!   of its six components and every cable's lower tension limit is positive
//!   for every robot of the tolerances (`tension_min` or the cable's own
//!   weight, `τ ≥ μ0·g·ρ`): the tensions for the wrench 0 are a positive kernel
//!   vector of `[W g]` (the weight's multiplier is 1), and the balanced
//!   wrenches hold a box of ℝ⁶, so `W` has rank 6;
//! * **WFW ⇒ WCW** under the same conditions when the weight is zero (no
//!   gravity, or a massless platform): `g` drops out of the kernel vector.
//!
//! Implications chain (WCW ⇒ SEW through SECW) and hold only when the two
//! constraints use the same statics: SEW and WFW of catenary cables are other
//! tests (`catenary_workspaces.rs`), so they imply nothing here.

use super::ConstraintSpec;
use crate::interval::Interval;
use crate::robot::{CableModel, Robot};

/// The pairs `(i, j)` of `specs` (indices) such that constraint `i` proven
/// inside a box of `robot` proves constraint `j` inside it; closed under
/// chaining.
#[must_use]
pub fn implications(specs: &[ConstraintSpec], robot: &Robot) -> Vec<(usize, usize)> {
    let mut pairs = Vec::new();
    for (i, a) in specs.iter().enumerate() {
        for (j, b) in specs.iter().enumerate() {
            if i != j && a != b && implies(a, b, robot) {
                pairs.push((i, j));
            }
        }
    }
    pairs
}

/// Whether `a` inside proves `b` inside (see the module documentation).
fn implies(a: &ConstraintSpec, b: &ConstraintSpec, robot: &Robot) -> bool {
    use ConstraintSpec::{Secw, Sew, Wcw, Wfw};
    let segment_statics = robot.cable_model != CableModel::Catenary;
    match (a, b) {
        (Wcw, Secw) => true,
        (Wcw | Secw, Sew) => segment_statics,
        (Wfw { wrench }, Sew) => segment_statics && holds_zero(wrench),
        (Wfw { wrench }, Secw) => segment_statics && closes(wrench, robot),
        (Wfw { wrench }, Wcw) => segment_statics && closes(wrench, robot) && weightless(robot),
        _ => false,
    }
}

/// Every component of `wrench` holds 0.
fn holds_zero(wrench: &[Interval; 6]) -> bool {
    wrench.iter().all(|w| w.contains(0.0))
}

/// WFW over `wrench` proves a positive kernel vector and rank 6: the box
/// holds 0, is wide in every component, and every cable's tensions are
/// bounded below by a positive value for every robot.
fn closes(wrench: &[Interval; 6], robot: &Robot) -> bool {
    let g = robot.gravity.norm_squared().sqrt();
    holds_zero(wrench)
        && wrench.iter().all(|w| w.lo() < w.hi())
        && robot.cables.iter().all(|c| {
            let limit = c.tension_min.is_some_and(|t| t.lo() > 0.0);
            let own_weight = c.linear_mass.is_some_and(|mu| (mu * g).lo() > 0.0);
            limit || own_weight
        })
}

/// The platform's weight is zero for every robot of the tolerances.
fn weightless(robot: &Robot) -> bool {
    robot.gravity.0.iter().all(|g| *g == Interval::ZERO) || robot.platform.mass == Interval::ZERO
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::IVec3;

    /// thesis6 with `tension_min` on every cable and gravity `(0, 0, g)`.
    fn robot(tension_min: f64, gravity: f64) -> Robot {
        let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/thesis6/robot.toml");
        let mut robot = crate::io::read_robot(&path).unwrap();
        for c in &mut robot.cables {
            c.tension_min = Some(Interval::point(tension_min));
            c.linear_mass = None;
        }
        robot.gravity = IVec3::point([0.0, 0.0, gravity]);
        robot
    }

    fn wfw(half_width: f64) -> ConstraintSpec {
        ConstraintSpec::Wfw {
            wrench: [Interval::new(-half_width, half_width); 6],
        }
    }

    fn all(w: f64) -> [ConstraintSpec; 4] {
        [
            wfw(w),
            ConstraintSpec::Sew,
            ConstraintSpec::Secw,
            ConstraintSpec::Wcw,
        ]
    }

    #[test]
    fn the_closures_imply_the_weaker_workspaces() {
        let specs = [
            ConstraintSpec::Sew,
            ConstraintSpec::Secw,
            ConstraintSpec::Wcw,
        ];
        let pairs = implications(&specs, &robot(0.0, -9.81));
        assert_eq!(pairs, vec![(1, 0), (2, 0), (2, 1)]);
    }

    #[test]
    fn wfw_implies_according_to_its_wrench_box_and_limits() {
        let with = |w, tmin, g| implications(&all(w), &robot(tmin, g));
        assert_eq!(
            with(1.0, 10.0, -9.81),
            vec![(0, 1), (0, 2), (2, 1), (3, 1), (3, 2)]
        );
        // No positive lower limit: only SEW follows.
        assert_eq!(with(1.0, 0.0, -9.81), vec![(0, 1), (2, 1), (3, 1), (3, 2)]);
        // A flat wrench box (the zero wrench alone): SEW, not the closures.
        assert_eq!(with(0.0, 10.0, -9.81), vec![(0, 1), (2, 1), (3, 1), (3, 2)]);
        // A wrench box without 0: nothing.
        let away = ConstraintSpec::Wfw {
            wrench: [Interval::new(1.0, 2.0); 6],
        };
        let specs = [away, ConstraintSpec::Sew, ConstraintSpec::Secw];
        assert_eq!(implications(&specs, &robot(10.0, -9.81)), vec![(2, 1)]);
        // The cable's own weight is a positive lower limit too.
        let mut heavy = robot(0.0, -9.81);
        for c in &mut heavy.cables {
            c.linear_mass = Some(Interval::point(0.1));
        }
        assert!(implications(&all(1.0), &heavy).contains(&(0, 2)));
        // Without gravity WFW proves WCW as well.
        assert!(with(1.0, 10.0, 0.0).contains(&(0, 3)));
    }

    #[test]
    fn catenary_statics_imply_nothing() {
        let mut r = robot(10.0, -9.81);
        r.cable_model = CableModel::Catenary;
        assert_eq!(implications(&all(1.0), &r), vec![(3, 2)]);
    }
}
