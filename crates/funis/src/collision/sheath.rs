//! A straight cable over a pose box against a mesh, in the mesh's frame
//! (thesis 4.4, SPEC 5.1–5.2): the query behind the cable/obstacle and
//! cable/platform constraints, the design checks and the sections of
//! sagging cables.
//!
//! Over a pose box a straight cable runs from a point of its exit-point box
//! `[A]` to a point of its attachment-point box `[B]` with radius r: it lies
//! in the *sheath* `K = hull([A] ∪ [B]) ⊕ ball(r)`, whose support function
//! is `h_K(n) = max(h_[A](n), h_[B](n)) + r·‖n‖` — no hull is built. K
//! meets no facet of the mesh when every facet whose grown box meets K's box
//! is separated from K along one of the axes {the facet's normal, x, y, z,
//! d × x, d × y, d × z, d × e_k, x × e_k, y × e_k, z × e_k} (the normals of
//! the hull's faces and of the edge pairs; d the chord at the box's centre,
//! e_k the facet's edges), or, failing them, the directions between the
//! closest points of the centre chord and each edge (found in floats: any
//! float axis is valid, the projections are enclosed in interval
//! arithmetic). K, a solid, then meets no point of the surface, so it lies
//! wholly outside or wholly inside the mesh's solid, which one point decides
//! (exact winding number) — a whole shell inside K would put its surface in
//! K. A point set every cable of the box holds, inside the solid beyond the
//! margin, proves a collision: `[B]`, `[A]`, or the enclosure of
//! `a + λ·(b − a)` for a `λ` between two crossings of the mesh by the centre
//! segment.

use super::segments::{parameter, vector};
use super::Mesh;
use crate::interval::{IVec3, Interval};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::Vector;
use parry3d_f64::query::details::closest_points_segment_segment_with_locations_nD;

/// A convex set given by the hull of two boxes thickened by a radius.
struct Sheath {
    a: IVec3,
    b: IVec3,
    radius: f64,
}

impl Sheath {
    /// Upper bound of `max n·x` over the sheath.
    fn support(&self, n: [f64; 3]) -> f64 {
        let n_i = IVec3::point(n);
        let top = self.a.dot(&n_i).hi().max(self.b.dot(&n_i).hi());
        (Interval::point(top) + Interval::point(self.radius) * n_i.norm_squared().sqrt()).hi()
    }

    /// Lower bound of `min n·x` over the sheath.
    fn floor(&self, n: [f64; 3]) -> f64 {
        -self.support([-n[0], -n[1], -n[2]])
    }

    fn aabb(&self) -> Aabb {
        let lo = [0, 1, 2].map(|k| (self.a[k].lo().min(self.b[k].lo()) - self.radius).next_down());
        let hi = [0, 1, 2].map(|k| (self.a[k].hi().max(self.b[k].hi()) + self.radius).next_up());
        Aabb::new(
            Vector::new(lo[0], lo[1], lo[2]),
            Vector::new(hi[0], hi[1], hi[2]),
        )
    }

    fn direction(&self) -> [f64; 3] {
        [0, 1, 2].map(|k| self.b[k].mid() - self.a[k].mid())
    }

    /// Whether the float points `points` all lie strictly beyond the sheath
    /// along one of `axes`.
    fn separated_from(&self, points: &[[f64; 3]], axes: &[[f64; 3]]) -> bool {
        axes.iter().any(|&n| {
            if n == [0.0; 3] {
                return false;
            }
            let n_i = IVec3::point(n);
            let (lo, hi) = points
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    let x = IVec3::point(*p).dot(&n_i);
                    (lo.min(x.lo()), hi.max(x.hi()))
                });
            lo > self.support(n) || hi < self.floor(n)
        })
    }

    /// Whether the triangle is separated from the sheath (SAT over the axes
    /// of the module documentation).
    fn separated_from_facet(&self, t: [[f64; 3]; 3]) -> bool {
        let sub = |p: [f64; 3], q: [f64; 3]| [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
        let edges = [sub(t[1], t[0]), sub(t[2], t[1]), sub(t[0], t[2])];
        let d = self.direction();
        // No allocation: the 19 axes in a fixed array.
        let mut axes = [[0.0; 3]; 19];
        axes[0] = cross(edges[0], edges[1]);
        for (k, u) in UNIT.iter().enumerate() {
            axes[1 + k] = *u;
            axes[4 + k] = cross(d, *u);
        }
        for (j, e) in edges.iter().enumerate() {
            axes[7 + 4 * j] = cross(d, *e);
            for (k, u) in UNIT.iter().enumerate() {
                axes[8 + 4 * j + k] = cross(*u, *e);
            }
        }
        self.separated_from(&t, &axes) || self.separated_from(&t, &self.closest_directions(t))
    }

    /// For each edge of the triangle, the direction from it to the centre
    /// segment between their closest points (in floats, by parry): the
    /// separating direction of a thin sheath and a triangle where their
    /// nearest features are an edge and the chord, e.g. a cable parallel to
    /// an edge, for which every cross product above vanishes or misses.
    fn closest_directions(&self, t: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
        let (a, b) = (self.a.mid(), self.b.mid());
        std::array::from_fn(|k| {
            let (p, q) = (t[k], t[(k + 1) % 3]);
            let (on_chord, on_edge) = closest_points_segment_segment_with_locations_nD(
                (&vector(a), &vector(b)),
                (&vector(p), &vector(q)),
            );
            let (s, u) = (parameter(on_chord), parameter(on_edge));
            [0, 1, 2].map(|i| (a[i] + s * (b[i] - a[i])) - (p[i] + u * (q[i] - p[i])))
        })
    }

    /// Whether the float box is separated from the sheath along x, y, z,
    /// d × x, d × y or d × z (the faces of the box and of the hull's sides).
    fn separated_from_box(&self, b: &Aabb) -> bool {
        let corners: [[f64; 3]; 8] = std::array::from_fn(|k| {
            [0, 1, 2].map(|i| {
                if k >> i & 1 == 1 {
                    b.maxs[i]
                } else {
                    b.mins[i]
                }
            })
        });
        let d = self.direction();
        let mut axes = [[0.0; 3]; 6];
        for (k, u) in UNIT.iter().enumerate() {
            axes[k] = *u;
            axes[3 + k] = cross(d, *u);
        }
        self.separated_from(&corners, &axes)
    }

    /// The facets of `mesh` whose grown boxes the tree cannot separate from
    /// the sheath (each tree node is tested as a box, so a long, thin sheath
    /// does not keep every facet of its bounding box).
    fn near_facets<'a>(&'a self, mesh: &'a Mesh) -> impl Iterator<Item = usize> + 'a {
        let bounds = self.aabb();
        mesh.tree()
            .leaves(move |node| {
                let b = node.aabb();
                (0..3).all(|i| b.mins[i] <= bounds.maxs[i] && bounds.mins[i] <= b.maxs[i])
                    && !self.separated_from_box(&b)
            })
            .map(|k| k as usize)
    }

    /// Whether no grown facet of `mesh` meets the sheath.
    fn clear_of_surface(&self, mesh: &Mesh) -> bool {
        self.near_facets(mesh)
            .all(|k| self.separated_from_facet(mesh.facet(k)))
    }
}

/// The coordinate axes.
const UNIT: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Whether the hull of the boxes `a` and `b` grown by `radius` meets no
/// facet of `mesh` (margins included by the caller).
pub(crate) fn clear_of_surface(a: &IVec3, b: &IVec3, radius: f64, mesh: &Mesh) -> bool {
    Sheath {
        a: *a,
        b: *b,
        radius,
    }
    .clear_of_surface(mesh)
}

/// Whether the box lies inside the obstacle beyond its margin.
pub(crate) fn box_inside(v: &IVec3, mesh: &Mesh) -> bool {
    let point = Sheath {
        a: *v,
        b: *v,
        radius: mesh.margin,
    };
    point.clear_of_surface(mesh) && mesh.contains(v.mid()) == Some(true)
}

/// Whether the box and the obstacle are proven apart (`Some(false)`), proven
/// to share a point (`Some(true)`: a point of the box inside the obstacle
/// beyond its margin, or a mesh vertex inside the box shrunk by the margin —
/// the real surface lies within the margin of the mesh), or neither.
pub(crate) fn box_meets(v: &IVec3, mesh: &Mesh) -> Option<bool> {
    let whole = Sheath {
        a: *v,
        b: *v,
        radius: mesh.margin,
    };
    if whole.clear_of_surface(mesh) {
        return mesh.contains(v.mid());
    }
    // Points of the box that may lie deep inside: its centre, and the centre
    // of its intersection with the mesh's bounding box.
    let root = mesh.tree().root_aabb();
    let overlap = IVec3([0, 1, 2].map(|k| {
        Interval::try_new(v[k].lo().max(root.mins[k]), v[k].hi().min(root.maxs[k])).unwrap_or(v[k])
    }));
    if [v.mid(), overlap.mid()]
        .iter()
        .any(|p| box_inside(&IVec3::point(*p), mesh))
    {
        return Some(true);
    }
    let m = Interval::point(mesh.margin);
    let shrunk = IVec3([0, 1, 2].map(|k| {
        Interval::try_new(
            (Interval::point(v[k].lo()) + m).hi(),
            (Interval::point(v[k].hi()) - m).lo(),
        )
        .unwrap_or(Interval::EMPTY)
    }));
    if (0..3).any(|k| shrunk[k].is_empty()) {
        return None;
    }
    let core = Sheath {
        a: shrunk,
        b: shrunk,
        radius: 0.0,
    };
    let vertex_inside = core
        .near_facets(mesh)
        .any(|k| mesh.facet(k).iter().any(|p| shrunk.contains(*p)));
    vertex_inside.then_some(true)
}

/// Whether every segment from `[A]` to `[B]` passes through the obstacle:
/// at the middle `λ` between two consecutive crossings of the mesh by the
/// centre segment (found in floats: a guess), the enclosure of
/// `a + λ·(b − a)` over the boxes lies inside the obstacle beyond its
/// margin ([`box_inside`], which decides).
fn crosses(a: &IVec3, b: &IVec3, mesh: &Mesh) -> bool {
    let (p, q) = (a.mid(), b.mid());
    let centre = Sheath {
        a: IVec3::point(p),
        b: IVec3::point(q),
        radius: 0.0,
    };
    let mut hits: Vec<f64> = centre
        .near_facets(mesh)
        .filter_map(|k| segment_triangle(p, q, mesh.facet(k)))
        .collect();
    hits.sort_by(f64::total_cmp);
    hits.windows(2).any(|w| {
        let lambda = Interval::point(0.5 * (w[0] + w[1]));
        let point = IVec3([0, 1, 2].map(|k| a[k] + lambda * (b[k] - a[k])));
        box_inside(&point, mesh)
    })
}

/// The parameter `λ ∈ [0, 1]` where the segment `p → q` meets the triangle,
/// in floats (Möller–Trumbore), if it does.
fn segment_triangle(p: [f64; 3], q: [f64; 3], t: [[f64; 3]; 3]) -> Option<f64> {
    let sub = |u: [f64; 3], v: [f64; 3]| [u[0] - v[0], u[1] - v[1], u[2] - v[2]];
    let dot = |u: [f64; 3], v: [f64; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let d = sub(q, p);
    let (e1, e2) = (sub(t[1], t[0]), sub(t[2], t[0]));
    let h = cross(d, e2);
    let det = dot(e1, h);
    if det.abs() < f64::MIN_POSITIVE {
        return None;
    }
    let s = sub(p, t[0]);
    let u = dot(s, h) / det;
    let w = cross(s, e1);
    let v = dot(d, w) / det;
    let lambda = dot(e2, w) / det;
    ((0.0..=1.0).contains(&u) && v >= 0.0 && u + v <= 1.0 && (0.0..=1.0).contains(&lambda))
        .then_some(lambda)
}

/// What one cable's sheath does over the box.
pub(crate) enum CableVerdict {
    Free,
    Colliding,
    Unknown,
}

/// The verdict of every segment from `[A]` to `[B]` thickened by `radius`
/// against `mesh` (module documentation), in the mesh's frame; with
/// `straight` false the cable is only known to lie within `radius` of the
/// segment, so that the segment crossing the mesh proves nothing. `[A]`
/// holds a point of the cable; `[B]` does when `b_on_cable`.
pub(crate) fn cable_verdict(
    mesh: &Mesh,
    a: &IVec3,
    b: &IVec3,
    radius: Option<f64>,
    straight: bool,
    b_on_cable: bool,
) -> CableVerdict {
    if (b_on_cable && box_inside(b, mesh)) || box_inside(a, mesh) {
        return CableVerdict::Colliding;
    }
    let Some(radius) = radius else {
        return CableVerdict::Unknown;
    };
    let sheath = Sheath {
        a: *a,
        b: *b,
        radius: radius + mesh.margin,
    };
    if !sheath.clear_of_surface(mesh) {
        return if straight && crosses(a, b, mesh) {
            CableVerdict::Colliding
        } else {
            CableVerdict::Unknown
        };
    }
    // K meets no point of the surface (the facets outside its box are
    // outside it): it is wholly inside or wholly outside the obstacle.
    match mesh.contains(a.mid()) {
        Some(true) => CableVerdict::Colliding,
        Some(false) => CableVerdict::Free,
        None => CableVerdict::Unknown,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::{box_mesh, join_shells, Placement};

    /// Issue 12: a cable inside the overlap of two shells of the obstacle
    /// (ray parity counted it outside both), and inside a second shell
    /// listed after a far one: colliding.
    #[test]
    fn cables_inside_any_shell_collide() {
        let parts = [
            ([9.0; 3], [10.0; 3]),
            ([0.0; 3], [1.0; 3]),
            ([0.5, 0.0, 0.0], [1.5, 1.0, 1.0]),
        ];
        let (v, t) = join_shells(parts.iter().map(|&(lo, hi)| box_mesh(lo, hi)));
        let m = Mesh::new("three boxes", v, t, Placement::default(), 0.001).unwrap();
        for (a, b) in [
            ([0.7, 0.5, 0.3], [0.8, 0.5, 0.7]),
            ([0.2, 0.5, 0.3], [0.3, 0.5, 0.7]),
            ([1.2, 0.5, 0.3], [1.3, 0.5, 0.7]),
        ] {
            let v = cable_verdict(
                &m,
                &IVec3::point(a),
                &IVec3::point(b),
                Some(0.002),
                true,
                true,
            );
            assert!(matches!(v, CableVerdict::Colliding), "{a:?}–{b:?}");
        }
        assert!(free(&m, [2.0, 0.5, 0.3], [2.5, 0.5, 0.7], 0.002));
    }

    /// The unit cube, 1 mm margin.
    fn cube() -> Mesh {
        let (v, t) = box_mesh([0.0; 3], [1.0; 3]);
        Mesh::new("cube", v, t, Placement::default(), 0.001).unwrap()
    }

    fn free(mesh: &Mesh, a: [f64; 3], b: [f64; 3], radius: f64) -> bool {
        let v = cable_verdict(
            mesh,
            &IVec3::point(a),
            &IVec3::point(b),
            Some(radius),
            true,
            true,
        );
        matches!(v, CableVerdict::Free)
    }

    /// Cables grazing the cube's edge x = y = 1 at a distance δ, along it
    /// and across it, and lying on a face: free only when δ exceeds the
    /// radius (2 mm) plus the margin (1 mm).
    #[test]
    fn cables_grazing_an_edge() {
        let c = cube();
        let s = std::f64::consts::FRAC_1_SQRT_2;
        for (delta, expected) in [(0.0035, true), (0.0025, false), (0.0, false)] {
            let o = 1.0 + delta * s;
            // Along the edge.
            assert_eq!(
                free(&c, [o, o, -1.0], [o, o, 2.0], 0.002),
                expected,
                "along, δ = {delta}"
            );
            // Across it, in the plane z = 0.5.
            let (a, b) = ([o - 1.0, o + 1.0, 0.5], [o + 1.0, o - 1.0, 0.5]);
            assert_eq!(free(&c, a, b, 0.002), expected, "across, δ = {delta}");
        }
        // On the face z = 1, and through the cube: never free; through it,
        // proven colliding.
        assert!(!free(&c, [-1.0, 0.5, 1.0], [2.0, 0.5, 1.0], 0.002));
        let through = cable_verdict(
            &c,
            &IVec3::point([-1.0, 0.5, 0.5]),
            &IVec3::point([2.0, 0.5, 0.5]),
            Some(0.002),
            true,
            true,
        );
        assert!(matches!(through, CableVerdict::Colliding));
    }
}
