//! Cable/platform interference over pose boxes (thesis 4.2, SPEC 5.1–5.2):
//! straight cables of known radius against the platform's own mesh,
//! guaranteed, in the platform frame.
//!
//! Over a pose box, cable i runs from its attachment point `b` (a box,
//! platform frame) to `[A^P] = Rᵀ([A] − [Q])`, enclosed with the natural
//! enclosure of the rotation matrices. A cable always touches the platform
//! where it is attached: the first `clearance` metres of it from `b` (the
//! attachment hardware) are not tested — the thesis's sheath likewise leaves
//! out the attachment point's box. The rest of the cable starts in
//! `[C] = b + clearance·[û]`, `û` the unit vector from b to `A^P`, and is
//! decided exactly as a cable against an obstacle
//! ([`super::CableObstacle`]): **inside** when the sheath from `[C]` to
//! `[A^P]`, thickened by the radius and the platform's margin, meets no
//! facet and `[A^P]`'s centre is outside the platform; **outside** (the
//! cable crosses the platform at every pose) when a point every cable of
//! the box holds lies inside the platform beyond its margin; otherwise
//! undetermined. Sagging (catenary) cables as in [`super::CableObstacle`]:
//! the cylinder around the chord grown by the sag starts `clearance·cos θ`
//! along the chord from b, θ ≤ π/2 the largest turn of the cable's tangent
//! (its first `clearance` metres project within that), then the sections
//! (`crate::collision::sections`) are tested in the platform frame.

use super::cables::{all_cables, cable_culprit, cable_radii};
use crate::collision::sections::{sagging, Frame, Shapes};
use crate::collision::sheath::{cable_verdict, CableVerdict};
use crate::collision::Mesh;
use crate::interval::{IVec3, Interval};
use crate::robot::{orientation, position, Robot};
use crate::solver::{Constraint, Verdict};
use std::sync::Arc;

/// The cable/platform constraint (see the module documentation).
pub struct CablePlatform {
    exit_points: Vec<IVec3>,
    platform_points: Vec<IVec3>,
    radii: Vec<f64>,
    platform: Arc<Mesh>,
    clearance: f64,
    sagging: Option<Robot>,
}

impl CablePlatform {
    /// The constraint for the cables of `robot` against its platform mesh
    /// (platform frame). Radii as in [`super::CableObstacle::new`]; the
    /// first `clearance` metres (> 0) of each cable from its attachment
    /// point are not tested.
    #[must_use]
    pub fn new(
        robot: &Robot,
        platform: Arc<Mesh>,
        radius: Option<f64>,
        clearance: f64,
    ) -> CablePlatform {
        CablePlatform {
            exit_points: robot.cables.iter().map(|c| c.exit_point).collect(),
            platform_points: robot.cables.iter().map(|c| c.platform_point).collect(),
            radii: cable_radii(robot, radius).iter().map(|r| r.hi()).collect(),
            platform,
            clearance,
            sagging: sagging(robot),
        }
    }
}

impl CablePlatform {
    /// Each cable's verdict over `region`, lazily, in order.
    fn cables<'a>(&'a self, region: &[Interval]) -> impl Iterator<Item = CableVerdict> + 'a {
        let orientations = orientation(region);
        let rotations = orientations.natural_matrix();
        let q = position(region);
        let shapes = Shapes::over(self.sagging.as_ref(), region);
        (0..self.radii.len()).map(move |i| {
            let b = &self.platform_points[i];
            let a_local = rotations.mul_vec_transposed(&(self.exit_points[i] - q));
            let chord = a_local - *b;
            let length = chord.norm_squared().sqrt();
            // The cable beyond its first `clearance` metres lies in the
            // cylinder around its chord from this far along it.
            let along = shapes.chord_clearance(i, self.clearance);
            if length.lo() <= along {
                return CableVerdict::Unknown;
            }
            let start = IVec3([0, 1, 2].map(|k| {
                b[k] + Interval::point(along)
                    * (chord[k] / length).intersect(Interval::new(-1.0, 1.0))
            }));
            let radius = shapes.radius(i, self.radii[i]);
            // The start is a point of the cable only when it is its chord.
            let straight = shapes.straight();
            match cable_verdict(&self.platform, &a_local, &start, radius, straight, straight) {
                // A sagging cable whose cylinder meets the platform: by
                // sections, in the world frame, each tested in the
                // platform's.
                CableVerdict::Unknown if !straight => {
                    let b_world = q + orientations.rotate(b);
                    let (a, r) = (&self.exit_points[i], self.radii[i]);
                    let frame = Frame {
                        rotations: &rotations,
                        ends: [&a_local, b],
                    };
                    if shapes.sections_clear(
                        i,
                        [a, &b_world],
                        r,
                        &self.platform,
                        Some(frame),
                        self.clearance,
                    ) {
                        CableVerdict::Free
                    } else {
                        CableVerdict::Unknown
                    }
                }
                v => v,
            }
        })
    }
}

impl Constraint for CablePlatform {
    fn name(&self) -> &str {
        "cable_platform"
    }

    fn cost(&self) -> u32 {
        20
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        all_cables(self.cables(region))
    }

    fn culprit(&self, region: &[Interval]) -> Option<String> {
        cable_culprit(self.cables(region), "platform")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::{box_mesh, join_shells, Placement};

    fn verdict(exit_point: [f64; 3], radius: f64, shells: &[([f64; 3], [f64; 3])]) -> Verdict {
        let text = format!(
            "[platform]\nmass = 1.0\n[[cable]]\nexit_point = {exit_point:?}\nplatform_point = [0.3, 0.0, 0.0]\nlength_max = 9.0\n"
        );
        let robot = crate::io::parse_robot(&crate::io::Document::from_text(
            std::path::Path::new("t.toml"),
            &text,
        ))
        .unwrap();
        let (v, t) = join_shells(shells.iter().map(|&(lo, hi)| box_mesh(lo, hi)));
        let mesh = Arc::new(Mesh::new("shells", v, t, Placement::default(), 0.001).unwrap());
        let c = CablePlatform::new(&robot, mesh, Some(radius), 0.01);
        c.evaluate(&mut [Interval::ZERO; 6])
    }

    /// Issue 12: a cable inside the overlap of two shells of the platform
    /// (ray parity counted it outside both) collides; a shell swallowed by
    /// a thick cable is met.
    #[test]
    fn every_shell_of_the_platform_counts() {
        let overlapping = [([-1.0; 3], [1.0; 3]), ([0.0, -1.0, -1.0], [2.0, 1.0, 1.0])];
        assert_eq!(
            verdict([0.7, 0.0, 0.0], 0.002, &overlapping),
            Verdict::Outside
        );
        let small = [
            ([-0.1; 3], [0.2, 0.1, 0.1]),
            ([2.0, -0.005, -0.005], [2.01, 0.005, 0.005]),
        ];
        assert_ne!(verdict([4.0, 0.0, 0.0], 0.05, &small), Verdict::Inside);
        assert_eq!(verdict([4.0, 0.0, 0.5], 0.05, &small), Verdict::Inside);
    }
}
