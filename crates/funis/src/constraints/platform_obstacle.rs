//! Platform/obstacle interference over pose boxes (thesis 4.3, SPEC 5.1),
//! guaranteed.
//!
//! The platform mesh is given in the platform frame, the obstacle in the
//! world frame, each with its margin (profile error + rounding). On a pose
//! box, a platform-frame point set `S` lies in `[p] + R([angles])·S`,
//! enclosed by [`crate::interval::RotationBox::rotate`]. The box is:
//!
//! * **inside** (collision-free for every pose and within the margins) when
//!   (1) every pair of facets the two trees cannot prune is separated — the
//!   world enclosures of the platform facet's vertices lie strictly beyond
//!   the sum of the margins on one side of the obstacle facet's plane, or the
//!   obstacle facet's vertices, taken into the platform frame, beyond the
//!   platform facet's plane — so the two surfaces never meet; and (2) no
//!   shell of either mesh lies in the other's volume: for each shell of the
//!   platform, the enclosure of one of its vertices over the box touches no
//!   obstacle facet and one of its points is outside the obstacle (exact
//!   winding number), and the same for one vertex of each obstacle shell
//!   against the platform. A shell whose surface meets no surface of the
//!   other mesh is wholly inside or wholly outside its volume, so surfaces
//!   apart and no shell inside means disjoint volumes (parry alone would
//!   miss a platform entirely inside an obstacle, and one vertex for a whole
//!   mesh of several shells would miss a shell swallowed by the other body,
//!   issue 12);
//! * **outside** (colliding at every pose) when the enclosure of a platform
//!   vertex lies entirely inside the obstacle, or that of an obstacle vertex
//!   inside the platform (it touches no facet and one point is inside), or,
//!   where the surfaces may cross, the same holds for the centroid of a facet
//!   met there;
//! * **undetermined** otherwise; the bisection of the box settles it down
//!   to ε.
//!
//! Margins are two-sided: the real surface of each object lies within its
//! margin (profile error + rounding of the placement) of its mesh. Freedom
//! needs the meshes apart by more than the sum of the margins; a collision
//! needs a point of one mesh deeper than that sum inside the other.
//!
//! A far obstacle is decided first, with no rotation: the platform lies
//! within its bounding box's largest distance to the platform frame's origin
//! of `[p]`, whatever the orientation; that box missing the obstacle's
//! bounding box proves the box inside (each mesh's box holds its margin,
//! and the platform's margin is added once more).
//!
//! Pruning uses parry's simultaneous traversal of both trees
//! (`Bvh::leaf_pairs`) with the interval image of each platform node's box
//! tested against the obstacle node's grown box; parry's own (round-to-
//! nearest, surface-only) queries decide nothing.

use crate::collision::sheath::beyond_bounds;
use crate::collision::Mesh;
use crate::interval::{IMat3, IVec3, Interval, RotationBox};
use crate::robot::{orientation, position};
use crate::solver::{Constraint, Verdict};
use parry3d_f64::bounding_volume::Aabb;
use std::sync::Arc;

/// The platform/obstacle constraint (see the module documentation).
pub struct PlatformObstacle {
    platform: Arc<Mesh>,
    obstacle: Arc<Mesh>,
    /// The largest distance from the platform frame's origin to a point of
    /// the platform's bounding box (m).
    reach: f64,
}

impl PlatformObstacle {
    /// The constraint for a platform mesh (platform frame) and an obstacle
    /// mesh (world frame).
    #[must_use]
    pub fn new(platform: Arc<Mesh>, obstacle: Arc<Mesh>) -> PlatformObstacle {
        let reach = ivec(&platform.tree().root_aabb()).max_norm();
        PlatformObstacle {
            platform,
            obstacle,
            reach,
        }
    }
}

fn ivec(b: &Aabb) -> IVec3 {
    IVec3([0, 1, 2].map(|i| Interval::new(b.mins[i], b.maxs[i])))
}

fn aabb(v: &IVec3) -> Aabb {
    Aabb::new(
        parry3d_f64::math::Vector::new(v[0].lo(), v[1].lo(), v[2].lo()),
        parry3d_f64::math::Vector::new(v[0].hi(), v[1].hi(), v[2].hi()),
    )
}

fn grown(v: IVec3, m: f64) -> IVec3 {
    IVec3([0, 1, 2].map(|i| v[i] + Interval::new(-m, m)))
}

/// Whether the interval box `v` and the float box `b` may overlap.
fn overlaps(v: &IVec3, b: &Aabb) -> bool {
    (0..3).all(|i| v[i].lo() <= b.maxs[i] && b.mins[i] <= v[i].hi())
}

fn cross(a: &IVec3, b: &IVec3) -> IVec3 {
    IVec3([
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ])
}

/// Whether every point set in `points` is strictly beyond `margin` from the
/// plane through `a` with normal `(b − a) × (c − a)`, all on the same side.
fn beyond_plane(facet: [[f64; 3]; 3], points: &[IVec3], margin: f64) -> bool {
    let [a, b, c] = facet.map(IVec3::point);
    let n = cross(&(b - a), &(c - a));
    let reach = n.norm_squared().sqrt() * Interval::point(margin);
    let d: Vec<Interval> = points.iter().map(|p| n.dot(&(*p - a))).collect();
    d.iter().all(|x| x.lo() > reach.hi()) || d.iter().all(|x| x.hi() < -reach.hi())
}

/// Whether, along one of the 9 cross products of an edge of the triangle of
/// vertex boxes `world` (their centres) and an edge of `facet` — the
/// edge–edge axes of the separating-axis theorem — the two triangles'
/// projections are apart by more than `margin` (any fixed axis separates
/// soundly: each triangle projects within the hull of its vertices').
fn edge_separated(world: &[IVec3], facet: [[f64; 3]; 3], margin: f64) -> bool {
    let centre: [[f64; 3]; 3] = std::array::from_fn(|k| world[k].mid());
    let obstacle = facet.map(IVec3::point);
    let edge = |v: &[[f64; 3]], k: usize| {
        let (a, b) = (v[k], v[(k + 1) % 3]);
        [b[0] - a[0], b[1] - a[1], b[2] - a[2]]
    };
    (0..3).any(|k| {
        (0..3).any(|l| {
            let (e, f) = (edge(&centre, k), edge(&facet, l));
            let n = IVec3::point([
                e[1] * f[2] - e[2] * f[1],
                e[2] * f[0] - e[0] * f[2],
                e[0] * f[1] - e[1] * f[0],
            ]);
            // A null axis (parallel edges) projects everything to 0: no gap.
            let reach = n.norm_squared().sqrt() * Interval::point(margin);
            let span = |points: &[IVec3]| {
                points
                    .iter()
                    .map(|p| n.dot(p))
                    .reduce(Interval::hull)
                    .unwrap_or(Interval::ZERO)
            };
            let (p, o) = (span(world), span(&obstacle));
            let gap = |lo: f64, hi: f64| (Interval::point(lo) - Interval::point(hi)).lo();
            gap(o.lo(), p.hi()) > reach.hi() || gap(p.lo(), o.hi()) > reach.hi()
        })
    })
}

/// How a pair of facets is separated over a pose box.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Separation {
    ByPlanes,
    ByEdges,
    Near,
}

struct PoseBox {
    rotations: RotationBox,
    /// The rotation matrices' enclosure, computed when first needed (it
    /// costs more than every other step on a far obstacle).
    matrix: std::cell::OnceCell<IMat3>,
    position: IVec3,
}

impl PoseBox {
    fn to_world(&self, v: &IVec3) -> IVec3 {
        self.rotations.rotate(v) + self.position
    }

    fn to_platform(&self, v: &IVec3) -> IVec3 {
        let m = self.matrix.get_or_init(|| self.rotations.matrix());
        m.mul_vec_transposed(&(*v - self.position))
    }
}

impl PlatformObstacle {
    /// Whether platform facet `i` and obstacle facet `j` are separated for
    /// every pose of the box: by their boxes or their planes
    /// ([`Separation::ByPlanes`]), by an edge–edge axis
    /// ([`Separation::ByEdges`]), or not proven ([`Separation::Near`]).
    fn separation(&self, pose: &PoseBox, i: usize, j: usize) -> Separation {
        let margin = self.platform.margin + self.obstacle.margin;
        let platform_facet = self.platform.facet(i);
        let obstacle_facet = self.obstacle.facet(j);
        let world: Vec<IVec3> = platform_facet
            .iter()
            .map(|p| pose.to_world(&IVec3::point(*p)))
            .collect();
        let hull = world
            .iter()
            .skip(1)
            .fold(world[0], |h, v| IVec3([0, 1, 2].map(|k| h[k].hull(v[k]))));
        if !overlaps(
            &grown(hull, self.platform.margin),
            self.obstacle.facet_box(j),
        ) || beyond_plane(obstacle_facet, &world, margin)
        {
            return Separation::ByPlanes;
        }
        let local: Vec<IVec3> = obstacle_facet
            .iter()
            .map(|u| pose.to_platform(&IVec3::point(*u)))
            .collect();
        if beyond_plane(platform_facet, &local, margin) {
            Separation::ByPlanes
        } else if edge_separated(&world, obstacle_facet, margin) {
            Separation::ByEdges
        } else {
            Separation::Near
        }
    }

    /// Whether the point set `set` (in `mesh`'s frame, already grown by the
    /// other mesh's margin) is certainly inside (`Some(true)`) or outside
    /// (`Some(false)`) `mesh`'s volume: it touches no facet of `mesh` and
    /// one of its points has that parity.
    fn side(mesh: &Mesh, set: &IVec3) -> Option<bool> {
        if !overlaps(set, &mesh.tree().root_aabb()) {
            return Some(false);
        }
        let probe = aabb(set);
        let corners: Vec<IVec3> = (0..8)
            .map(|k| {
                IVec3::point([0, 1, 2].map(|i| {
                    if k & (1 << i) != 0 {
                        set[i].hi()
                    } else {
                        set[i].lo()
                    }
                }))
            })
            .collect();
        for k in mesh.tree().intersect_aabb(&probe) {
            // The box is convex: beyond the facet's plane with all its
            // corners means beyond it everywhere.
            if !beyond_plane(mesh.facet(k as usize), &corners, mesh.margin) {
                return None;
            }
        }
        mesh.contains(set.mid())
    }
}

impl Constraint for PlatformObstacle {
    fn name(&self) -> &str {
        "platform_obstacle"
    }

    fn cost(&self) -> u32 {
        40
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        // Far apart whatever the orientation: the platform lies within its
        // reach of Q (no rotation computed).
        let anywhere = position(region) + IVec3([Interval::new(-self.reach, self.reach); 3]);
        if beyond_bounds(&anywhere, self.platform.margin, &self.obstacle) {
            return Verdict::Inside;
        }
        let pose = PoseBox {
            rotations: orientation(region),
            matrix: std::cell::OnceCell::new(),
            position: position(region),
        };
        let margin = self.platform.margin;
        let platform_box = grown(
            pose.to_world(&ivec(&self.platform.tree().root_aabb())),
            margin,
        );
        // Far apart: no facet pair and no containment to examine.
        if !overlaps(&platform_box, &self.obstacle.tree().root_aabb()) {
            return Verdict::Inside;
        }
        // Containment first: it can prove a collision. Each shell of either
        // mesh may lie in the other's volume on its own: one vertex per shell.
        let mut undecided = false;
        for shell in &self.platform.shells {
            let v = pose.to_world(&IVec3::point(self.platform.vertices[shell.vertex as usize]));
            match Self::side(&self.obstacle, &grown(v, margin)) {
                Some(true) => return Verdict::Outside,
                Some(false) => {}
                None => undecided = true,
            }
        }
        let platform_box = aabb(&platform_box);
        for shell in &self.obstacle.shells {
            let u = IVec3::point(self.obstacle.vertices[shell.vertex as usize]);
            // A vertex outside the platform's world enclosure is not inside
            // it (no rotation matrix needed).
            if !overlaps(&grown(u, self.obstacle.margin), &platform_box) {
                continue;
            }
            let local = grown(pose.to_platform(&u), self.obstacle.margin);
            match Self::side(&self.platform, &local) {
                Some(true) => return Verdict::Outside,
                Some(false) => {}
                None => undecided = true,
            }
        }
        if undecided {
            return Verdict::Undetermined;
        }
        let pairs = self
            .platform
            .tree()
            .leaf_pairs(self.obstacle.tree(), |a, b| {
                overlaps(&grown(pose.to_world(&ivec(&a.aabb())), margin), &b.aabb())
            });
        // The surfaces are apart when every pair is separated. Where they
        // may cross, the first 8 pairs that no plane separates (those the
        // edge axes separate included: they are often facets deep in the
        // other volume) are candidates to prove a collision.
        let (mut crossing, mut candidates) = (false, Vec::new());
        for (i, j) in pairs {
            let s = self.separation(&pose, i as usize, j as usize);
            if s == Separation::ByPlanes {
                continue;
            }
            crossing |= s == Separation::Near;
            if candidates.len() < 8 {
                candidates.push((i as usize, j as usize));
            }
            if crossing && candidates.len() >= 8 {
                break;
            }
        }
        if !crossing {
            return Verdict::Inside;
        }
        // A collision is proven if the centroid of a candidate facet lies
        // inside the other volume at every pose.
        let centroid = |f: [[f64; 3]; 3]| -> [f64; 3] {
            std::array::from_fn(|k| (f[0][k] + f[1][k] + f[2][k]) / 3.0)
        };
        for (i, j) in candidates {
            let c = pose.to_world(&IVec3::point(centroid(self.platform.facet(i))));
            if Self::side(&self.obstacle, &grown(c, self.platform.margin)) == Some(true) {
                return Verdict::Outside;
            }
            let c = pose.to_platform(&IVec3::point(centroid(self.obstacle.facet(j))));
            if Self::side(&self.platform, &grown(c, self.obstacle.margin)) == Some(true) {
                return Verdict::Outside;
            }
        }
        Verdict::Undetermined
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::{box_mesh, join_shells, Placement};

    fn cube(lo: [f64; 3], hi: [f64; 3], margin: f64) -> Arc<Mesh> {
        cubes(&[(lo, hi)], margin)
    }

    /// Boxes as the shells of one mesh, in this order.
    fn cubes(list: &[([f64; 3], [f64; 3])], margin: f64) -> Arc<Mesh> {
        let (v, t) = join_shells(list.iter().map(|&(lo, hi)| box_mesh(lo, hi)));
        Arc::new(Mesh::new("cubes", v, t, Placement::default(), margin).unwrap())
    }

    /// Issue 12: a shell of the obstacle swallowed by the platform, and a
    /// shell of the platform inside the obstacle, each listed after a far
    /// shell (the first vertex of the mesh alone proved them free).
    #[test]
    fn every_shell_counts_in_both_roles() {
        let (far, small, unit) = (
            ([4.5, -0.5, -0.5], [5.5, 0.5, 0.5]),
            ([-0.1; 3], [0.1; 3]),
            ([-0.5; 3], [0.5; 3]),
        );
        let pose = region([0.0; 6], 0.01, 2f64.to_radians());
        let swallowed = PlatformObstacle::new(cubes(&[unit], 0.001), cubes(&[far, small], 0.001));
        assert_eq!(swallowed.evaluate(&mut pose.clone()), Verdict::Outside);
        let inside = PlatformObstacle::new(cubes(&[far, small], 0.001), cubes(&[unit], 0.001));
        assert_eq!(inside.evaluate(&mut pose.clone()), Verdict::Outside);
        // Moved 2 m along y, both are free.
        let away = region([0.0, 2.0, 0.0, 0.0, 0.0, 0.0], 0.01, 2f64.to_radians());
        assert_eq!(swallowed.evaluate(&mut away.clone()), Verdict::Inside);
        assert_eq!(inside.evaluate(&mut away.clone()), Verdict::Inside);
    }

    fn region(c: [f64; 6], w: f64, a: f64) -> Vec<Interval> {
        (0..6)
            .map(|k| {
                let h = if k < 3 { w } else { a };
                Interval::new(c[k] - h, c[k] + h)
            })
            .collect()
    }

    /// A tetrahedron with its top edge along x at z = 0 (`up`: mirrored,
    /// its bottom edge along y at z = 0), shifted by `dz`.
    fn wedge(up: bool, dz: f64, margin: f64) -> Arc<Mesh> {
        let v = if up {
            vec![
                [0.0, -1.0, dz],
                [0.0, 1.0, dz],
                [-1.0, 0.0, dz + 1.0],
                [1.0, 0.0, dz + 1.0],
            ]
        } else {
            vec![
                [-1.0, 0.0, dz],
                [1.0, 0.0, dz],
                [0.0, -1.0, dz - 1.0],
                [0.0, 1.0, dz - 1.0],
            ]
        };
        // Outward orientation from the centroid.
        let c: [f64; 3] = std::array::from_fn(|k| v.iter().map(|p| p[k]).sum::<f64>() / 4.0);
        let t = [[0u32, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]].map(|[a, b, d]| {
            let (p, q, r) = (v[a as usize], v[b as usize], v[d as usize]);
            let n = [
                (q[1] - p[1]) * (r[2] - p[2]) - (q[2] - p[2]) * (r[1] - p[1]),
                (q[2] - p[2]) * (r[0] - p[0]) - (q[0] - p[0]) * (r[2] - p[2]),
                (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]),
            ];
            let out: f64 = (0..3).map(|k| n[k] * (p[k] - c[k])).sum();
            if out > 0.0 {
                [a, b, d]
            } else {
                [a, d, b]
            }
        });
        // Both turned alike, so that the facets' bounding boxes overlap.
        let placement = Placement {
            rotation: [0.5, 0.4, 0.3],
            ..Placement::default()
        };
        Arc::new(Mesh::new("wedge", v, t.to_vec(), placement, margin).unwrap())
    }

    /// Two tetrahedra edge to edge, crossed, 1 cm apart: no face plane
    /// separates their nearest facets; the cross product of the two edges
    /// (an edge–edge axis) does. Overlapping by 1 cm, they are not free.
    #[test]
    fn edge_to_edge_tetrahedra() {
        let point = region([0.0; 6], 0.0, 0.0);
        let c = PlatformObstacle::new(wedge(false, 0.0, 0.001), wedge(true, 0.01, 0.001));
        assert_eq!(c.evaluate(&mut point.clone()), Verdict::Inside);
        let c = PlatformObstacle::new(wedge(false, 0.0, 0.001), wedge(true, -0.01, 0.001));
        assert_ne!(c.evaluate(&mut point.clone()), Verdict::Inside);
    }

    #[test]
    fn far_near_inside_and_crossing_platforms() {
        let platform = cube([-0.5; 3], [0.5; 3], 0.001);
        let obstacle = cube([2.0, -1.0, -1.0], [4.0, 1.0, 1.0], 0.001);
        let c = PlatformObstacle::new(platform, obstacle);
        // Far away, with some rotation: free.
        assert_eq!(c.evaluate(&mut region([0.0; 6], 0.1, 0.1)), Verdict::Inside);
        // The platform entirely inside the obstacle: colliding (parry's
        // surface test alone would call it free).
        assert_eq!(
            c.evaluate(&mut region([3.0, 0.0, 0.0, 0.0, 0.0, 0.0], 0.05, 0.05)),
            Verdict::Outside
        );
        // Crossing the obstacle's face x = 2: not free.
        assert_ne!(
            c.evaluate(&mut region([1.8, 0.0, 0.0, 0.0, 0.0, 0.0], 0.05, 0.0)),
            Verdict::Inside
        );
        // Touching within the margins: not free.
        assert_ne!(
            c.evaluate(&mut region([1.4995, 0.0, 0.0, 0.0, 0.0, 0.0], 0.0, 0.0)),
            Verdict::Inside
        );
        // A small obstacle inside the platform: colliding.
        let small = cube([-0.1; 3], [0.1; 3], 0.0);
        let big = cube([-1.0; 3], [1.0; 3], 0.0);
        let c = PlatformObstacle::new(big, small);
        assert_eq!(
            c.evaluate(&mut region([0.0; 6], 0.05, 0.05)),
            Verdict::Outside
        );
    }
}
