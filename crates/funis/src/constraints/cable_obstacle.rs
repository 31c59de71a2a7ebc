//! Cable/obstacle interference over pose boxes (thesis 4.4, SPEC 5.1–5.2):
//! segment cables of known radius against an obstacle mesh, guaranteed.
//!
//! Over a pose box, cable i runs from a point of its exit-point box `[A]`
//! to a point of `[B] = [Q] + R([angles])·[b]` (enclosed by
//! [`crate::interval::RotationBox::rotate`]) with radius r: it lies in the
//! *sheath* `K = hull([A] ∪ [B]) ⊕ ball(r)`, whose support function is
//! `h_K(n) = max(h_[A](n), h_[B](n)) + r·‖n‖` — no hull is built. The box
//! is:
//!
//! * **inside** (no cable meets the obstacle, at every pose and within the
//!   margins) when, for every cable, (1) every obstacle facet whose grown box
//!   meets K's box is separated from K along one of the axes {the facet's
//!   normal, x, y, z, d × x, d × y, d × z, d × e_k, x × e_k, y × e_k,
//!   z × e_k} (the normals of the hull's faces and of the edge pairs; d the chord at the
//!   box's centre, e_k the facet's edges), or, failing them, the direction
//!   between the closest points of the hull and the facet (GJK in floats:
//!   any float axis is valid, the projections are enclosed in interval
//!   arithmetic), with r grown by the
//!   obstacle's margin; (2) the centre of `[A]` is outside the obstacle
//!   (exact ray parity). K, a solid, then meets no point of the surface (the
//!   facets outside its box are outside it), so it lies wholly outside the
//!   obstacle — containment either way is excluded (a whole obstacle inside
//!   K would put its surface in K);
//! * **outside** (a cable meets the obstacle at every pose) when, for some
//!   cable, a point set every segment of the box contains lies inside the
//!   obstacle beyond its margin (it meets no grown facet and its centre is
//!   inside, by exact ray parity): `[B]`, `[A]`, or the enclosure of
//!   `a + λ·(b − a)` for a `λ` between two crossings of the mesh by the
//!   centre segment (a crossing cable); or when (1) holds and the centre of
//!   `[A]` is inside (the whole sheath then is);
//! * **undetermined** otherwise; bisection settles it down to ε.
//!
//! A far obstacle is decided first, cable by cable and with no rotation:
//! `[B]` lies within `‖b‖` of `[Q]` whatever the orientation, and the box of
//! that and `[A]`, grown by the radius and the margin, missing the
//! obstacle's bounding box proves the cable free.
//!
//! The margin of an inside box is the guaranteed clearance: the smallest
//! lower bound, over the cables, of the distance from the sheath to the
//! obstacle's surface beyond the radius and the margin (each facet's best
//! separating axis above, the tree descended best-first).
//!
//! Sagging (catenary) cables: each lies within a bound of its chord
//! (`crate::collision::sections`), the radius grows by it, and only the ends prove a
//! collision.

use super::cables::{all_cables, cable_culprit, cable_radii};
use crate::collision::sections::{sagging, Shapes};
use crate::collision::sheath::{
    beyond_bounds, beyond_root, cable_verdict, clearance, CableVerdict,
};
use crate::collision::Mesh;
use crate::interval::{IVec3, Interval, RotationBox};
use crate::robot::{orientation, position, Robot};
use crate::solver::{Constraint, Verdict};
use std::cell::OnceCell;
use std::sync::Arc;

/// The cable/obstacle constraint (see the module documentation).
pub struct CableObstacle {
    exit_points: Vec<IVec3>,
    platform_points: Vec<IVec3>,
    radii: Vec<f64>,
    /// Each platform point's largest distance to the platform's origin
    /// (m): whatever the orientation, `B` lies within it of `Q`.
    reaches: Vec<f64>,
    obstacle: Arc<Mesh>,
    sagging: Option<Robot>,
}

impl CableObstacle {
    /// The constraint for the cables of `robot` against an obstacle mesh
    /// (world frame). Each cable's radius is `radius` (m) if given, else
    /// half its largest diameter (0 without one).
    #[must_use]
    pub fn new(robot: &Robot, obstacle: Arc<Mesh>, radius: Option<f64>) -> CableObstacle {
        CableObstacle {
            exit_points: robot.cables.iter().map(|c| c.exit_point).collect(),
            platform_points: robot.cables.iter().map(|c| c.platform_point).collect(),
            radii: cable_radii(robot, radius).iter().map(|r| r.hi()).collect(),
            reaches: robot
                .cables
                .iter()
                .map(|c| c.platform_point.max_norm())
                .collect(),
            obstacle,
            sagging: sagging(robot),
        }
    }
}

impl CableObstacle {
    /// Each cable's verdict over `region`, lazily, in order.
    fn cables<'a>(&'a self, region: &[Interval]) -> impl Iterator<Item = CableVerdict> + 'a {
        let angles = [region[3], region[4], region[5]];
        let rotations = OnceCell::new();
        let q = position(region);
        let shapes = Shapes::over(self.sagging.as_ref(), region);
        (0..self.radii.len()).map(move |i| {
            let a = &self.exit_points[i];
            let radius = shapes.radius(i, self.radii[i]);
            // Whatever the orientation: a far obstacle needs no rotation.
            let anywhere = q + IVec3([Interval::new(-self.reaches[i], self.reaches[i]); 3]);
            // The cable's box, else (with the platform's end beyond the
            // obstacle's box: not worth trying otherwise) its sheath.
            if radius.is_some_and(|r| {
                beyond_bounds(&a.hull(&anywhere), r, &self.obstacle)
                    || (beyond_bounds(&anywhere, r, &self.obstacle)
                        && beyond_root(a, &anywhere, r, &self.obstacle))
            }) {
                return CableVerdict::Free;
            }
            let rotations = rotations.get_or_init(|| RotationBox::new(angles));
            let b = q + rotations.rotate(&self.platform_points[i]);
            match cable_verdict(&self.obstacle, a, &b, radius, shapes.straight(), true) {
                // A sagging cable whose cylinder meets the obstacle: by sections.
                CableVerdict::Unknown
                    if shapes.sections_clear(
                        i,
                        [a, &b],
                        self.radii[i],
                        &self.obstacle,
                        None,
                        0.0,
                    ) =>
                {
                    CableVerdict::Free
                }
                v => v,
            }
        })
    }
}

impl Constraint for CableObstacle {
    fn name(&self) -> &str {
        "cable_obstacle"
    }

    fn cost(&self) -> u32 {
        20
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        all_cables(self.cables(region))
    }

    fn margin_unit(&self) -> Option<&'static str> {
        Some("m")
    }

    /// The guaranteed clearance (m) of every cable beyond its radius and the
    /// obstacle's margin over the box: the smallest, over the cables, lower
    /// bound of the distance from its sheath to the obstacle's surface (a
    /// sagging cable's sheath grown by its sag bound; 0 where sections were
    /// needed to prove it free).
    fn margin(&self, region: &[Interval]) -> Option<f64> {
        let rotations = orientation(region);
        let q = position(region);
        let shapes = Shapes::over(self.sagging.as_ref(), region);
        let margin = (0..self.radii.len()).fold(f64::INFINITY, |acc, i| {
            let b = q + rotations.rotate(&self.platform_points[i]);
            let clearance = shapes.radius(i, self.radii[i]).map_or(0.0, |r| {
                clearance(&self.exit_points[i], &b, r, &self.obstacle)
            });
            acc.min(clearance)
        });
        Some(margin)
    }

    fn culprit(&self, region: &[Interval]) -> Option<String> {
        cable_culprit(self.cables(region), "obstacle")
    }
}
