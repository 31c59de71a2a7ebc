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
//! closest points of the centre chord and each edge, then (where the chord
//! keeps beyond the radius from the edges) the direction between the
//! closest points of the hull and the facet (found in floats by GJK: any
//! float axis is valid, the projections are enclosed in interval
//! arithmetic, so K is proven clear of a facet down to rounding of its true
//! distance). K, a solid, then meets no point of the surface, so it lies
//! wholly outside or wholly inside the mesh's solid, which one point decides
//! (exact winding number) — a whole shell inside K would put its surface in
//! K. A point set every cable of the box holds, inside the solid beyond the
//! margin, proves a collision: `[B]`, `[A]`, or the enclosure of
//! `a + λ·(b − a)` for a `λ` between two crossings of the mesh by the centre
//! segment.

use super::segments::{cross, parameter, vector};
use super::Mesh;
use crate::interval::{dot_of_points, IVec3, Interval};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::details::{
    closest_points_segment_segment_with_locations_nD,
    closest_points_support_map_support_map_with_params,
};
use parry3d_f64::query::gjk::{GJKResult, VoronoiSimplex};
use parry3d_f64::shape::{SupportMap, Triangle};

/// A convex set given by the hull of two boxes thickened by a radius.
struct Sheath {
    a: IVec3,
    b: IVec3,
    radius: f64,
}

impl Sheath {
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

    /// The sheath's projection on `n`, computed once for the many sets
    /// tested along it: within its boxes' extents grown by `r·‖n‖` (its
    /// support function), `‖n‖` enclosed.
    fn axis(&self, n: [f64; 3]) -> Axis {
        let norm = if UNIT.contains(&n) {
            Interval::ONE
        } else {
            IVec3::point(n).norm_squared().sqrt()
        };
        let thickness = Interval::point(self.radius) * norm;
        let (a, b) = (self.a.extent(n), self.b.extent(n));
        Axis {
            n,
            floor: (Interval::point(a.0.min(b.0)) - thickness).lo(),
            support: (Interval::point(a.1.max(b.1)) + thickness).hi(),
            norm,
        }
    }

    /// The axes x, y, z, d × x, d × y, d × z (the faces of a box and of the
    /// hull's sides, `d` the chord at the box's centre), shared by every
    /// tree node and facet a query tests.
    fn fixed_axes(&self) -> [Axis; 6] {
        let d = self.direction();
        std::array::from_fn(|k| self.axis(fixed_direction(d, k)))
    }

    /// A lower bound of the distance from the sheath to the hull of the
    /// float points `points`, proven by their projections on `n` (negative
    /// or −∞ when `n` does not separate them).
    fn gap<P: Extent + ?Sized>(&self, points: &P, n: [f64; 3]) -> f64 {
        gap_along(&self.axis(n), points)
    }

    /// Whether the float points `points` all lie strictly beyond the sheath
    /// along one of `axes`.
    fn separated_from<P: Extent + ?Sized>(&self, points: &P, axes: &[[f64; 3]]) -> bool {
        axes.iter().any(|&n| self.gap(points, n) > 0.0)
    }

    /// The same along axes whose projections are computed.
    fn separated_along<P: Extent + ?Sized>(points: &P, axes: &[Axis]) -> bool {
        axes.iter().any(|axis| gap_along(axis, points) > 0.0)
    }

    /// The axes of the module documentation that depend on a triangle: its
    /// normal, `d × e_k` and `x × e_k`, `y × e_k`, `z × e_k` (with the
    /// [`Sheath::fixed_axes`], all but the closest points' direction).
    fn facet_axes(&self, t: [[f64; 3]; 3]) -> [[f64; 3]; 13] {
        let sub = |p: [f64; 3], q: [f64; 3]| [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
        let edges = [sub(t[1], t[0]), sub(t[2], t[1]), sub(t[0], t[2])];
        let d = self.direction();
        // No allocation: the 13 axes in a fixed array.
        let mut axes = [[0.0; 3]; 13];
        axes[0] = cross(edges[0], edges[1]);
        for (j, e) in edges.iter().enumerate() {
            axes[1 + 4 * j] = cross(d, *e);
            for (k, u) in UNIT.iter().enumerate() {
                axes[2 + 4 * j + k] = cross(*u, *e);
            }
        }
        axes
    }

    /// Whether the triangle is separated from the sheath (SAT over the axes
    /// of the module documentation; `fixed` the [`Sheath::fixed_axes`]).
    fn separated_from_facet(&self, t: [[f64; 3]; 3], fixed: &[Axis; 6]) -> bool {
        let axes = self.facet_axes(t);
        if self.separated_from(&t, &axes[..1])
            || Self::separated_along(&t, fixed)
            || self.separated_from(&t, &axes[1..])
        {
            return true;
        }
        let chord = self.chord_directions(t);
        self.separated_from(&t, &chord)
            || (self.may_separate(&chord) && self.separated_from(&t, &[self.closest_direction(t)]))
    }

    /// A lower bound of the distance from the sheath to the triangle: the
    /// best of the axes of [`Sheath::separated_from_facet`].
    fn facet_clearance(&self, t: [[f64; 3]; 3], fixed: &[Axis; 6]) -> f64 {
        let chord = self.chord_directions(t);
        let best = self
            .facet_axes(t)
            .iter()
            .chain(&chord)
            .fold(f64::NEG_INFINITY, |best, &n| best.max(self.gap(&t, n)));
        let best = fixed
            .iter()
            .fold(best, |best, axis| best.max(gap_along(axis, &t)));
        if self.may_separate(&chord) {
            best.max(self.gap(&t, self.closest_direction(t)))
        } else {
            best
        }
    }

    /// For each edge of the triangle, the vector from it to the centre
    /// chord between their closest points (in floats, by parry): cheap
    /// separating directions where the nearest features are an edge and the
    /// chord (e.g. a cable parallel to an edge, where every cross product
    /// vanishes), tried before GJK's.
    fn chord_directions(&self, t: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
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

    /// Whether the centre chord keeps farther than the radius from every
    /// edge (the lengths of `chord`, [`Sheath::chord_directions`]): where it
    /// does not, the chord, and so the sheath, reaches the triangle, and no
    /// axis can separate them (GJK is not tried: it is the costly step).
    fn may_separate(&self, chord: &[[f64; 3]; 3]) -> bool {
        chord
            .iter()
            .all(|v| v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > self.radius * self.radius)
    }

    /// The direction from the triangle to the sheath's core `hull([A] ∪
    /// [B])` between their closest points, found in floats by GJK (parry):
    /// the separating direction where the nearest features are not faces —
    /// an edge of the triangle and a side of the hull, whose direction
    /// differs from the centre chord's by the boxes' widths (over a 10 m
    /// cable, 1 mm of width turns the chord's cross products enough to lose
    /// about that much clearance). Any float direction is valid: the caller
    /// verifies it in interval arithmetic.
    fn closest_direction(&self, t: [[f64; 3]; 3]) -> [f64; 3] {
        self.closest_direction_to(&Triangle::new(vector(t[0]), vector(t[1]), vector(t[2])))
    }

    /// The direction from the convex `shape` to the sheath's core between
    /// their closest points (GJK in floats), `[0; 3]` where GJK finds them
    /// meeting.
    fn closest_direction_to(&self, shape: &impl SupportMap) -> [f64; 3] {
        let core = Hull {
            a: [0, 1, 2].map(|k| (self.a[k].lo(), self.a[k].hi())),
            b: [0, 1, 2].map(|k| (self.b[k].lo(), self.b[k].hi())),
        };
        match closest_points_support_map_support_map_with_params(
            &Pose::IDENTITY,
            &core,
            shape,
            f64::MAX,
            &mut VoronoiSimplex::new(),
            None,
        ) {
            GJKResult::ClosestPoints(on_core, on_shape, _) => {
                let n = on_core - on_shape;
                [n.x, n.y, n.z]
            }
            _ => [0.0; 3],
        }
    }

    /// GJK's direction from a float box to the sheath's core.
    fn box_direction(&self, b: &Aabb) -> [f64; 3] {
        let corners = [0, 1, 2].map(|k| (b.mins[k], b.maxs[k]));
        self.closest_direction_to(&Hull {
            a: corners,
            b: corners,
        })
    }

    /// Whether the float box is separated from the sheath along one of
    /// `axes` (of [`Sheath::fixed_axes`]), then GJK's direction: a node it
    /// separates prunes all its facets at once, where each facet would need
    /// GJK of its own.
    fn separated_from_box(&self, b: &Aabb, axes: &[Axis]) -> bool {
        let boxed = float_box(b);
        Self::separated_along(&boxed, axes) || self.separated_from(&boxed, &[self.box_direction(b)])
    }

    /// A lower bound (≥ 0) of the distance from the sheath to the float box
    /// (`fixed` the [`Sheath::fixed_axes`]).
    fn box_clearance(&self, b: &Aabb, fixed: &[Axis; 6]) -> f64 {
        let boxed = float_box(b);
        fixed.iter().fold(
            self.gap(&boxed, self.box_direction(b)).max(0.0),
            |best, axis| best.max(gap_along(axis, &boxed)),
        )
    }

    /// The facets of `mesh` whose grown boxes the tree cannot separate from
    /// the sheath (each tree node is tested as a box, so a long, thin sheath
    /// does not keep every facet of its bounding box).
    /// (`fixed` the [`Sheath::fixed_axes`]; the box test covers x, y, z).
    fn near_facets<'a>(
        &'a self,
        mesh: &'a Mesh,
        fixed: &'a FixedAxes,
    ) -> impl Iterator<Item = usize> + 'a {
        let bounds = self.aabb();
        mesh.tree()
            .leaves(move |node| {
                let b = node.aabb();
                (0..3).all(|i| b.mins[i] <= bounds.maxs[i] && bounds.mins[i] <= b.maxs[i])
                    && !self.separated_from_box(&b, &self.fixed(fixed)[3..])
            })
            .map(|k| k as usize)
    }

    /// The [`Sheath::fixed_axes`], computed the first time a node or facet
    /// needs them (a far mesh never does).
    fn fixed<'a>(&self, cell: &'a FixedAxes) -> &'a [Axis; 6] {
        cell.get_or_init(|| self.fixed_axes())
    }

    /// Whether no grown facet of `mesh` meets the sheath.
    fn clear_of_surface(&self, mesh: &Mesh) -> bool {
        let fixed = FixedAxes::new();
        let clear = self
            .near_facets(mesh, &fixed)
            .all(|k| self.separated_from_facet(mesh.facet(k), self.fixed(&fixed)));
        clear
    }

    /// A lower bound of the distance from the sheath to the surface of
    /// `mesh` (+∞ for an empty mesh), by a best-first descent of its tree:
    /// a node whose box is proven farther than the nearest facet found so
    /// far holds no nearer facet.
    fn clearance(&self, mesh: &Mesh) -> f64 {
        let fixed = self.fixed_axes();
        mesh.tree()
            .find_best(
                f64::INFINITY,
                |node, _| self.box_clearance(&node.aabb(), &fixed),
                |k, _| Some(self.facet_clearance(mesh.facet(k as usize), &fixed)),
            )
            .map_or(f64::INFINITY, |(_, c)| c)
    }
}

/// A direction `n` with the sheath's projections on it, `floor ≤ n·x ≤
/// support` over the sheath, and `‖n‖` enclosed ([`Sheath::axis`]).
struct Axis {
    n: [f64; 3],
    floor: f64,
    support: f64,
    norm: Interval,
}

/// The `k`-th of the [`Sheath::fixed_axes`] for the chord `d`.
fn fixed_direction(d: [f64; 3], k: usize) -> [f64; 3] {
    if k < 3 {
        UNIT[k]
    } else {
        cross(d, UNIT[k - 3])
    }
}

/// The [`Sheath::fixed_axes`] once computed.
type FixedAxes = std::cell::OnceCell<[Axis; 6]>;

/// A lower bound of the distance between the sheath of `axis` and the hull
/// of `points`, proven by their projections on the axis (negative or −∞
/// when it does not separate them).
fn gap_along<P: Extent + ?Sized>(axis: &Axis, points: &P) -> f64 {
    if axis.n == [0.0; 3] {
        return f64::NEG_INFINITY;
    }
    let (lo, hi) = points.extent(axis.n);
    let beyond = Interval::point(lo) - Interval::point(axis.support);
    let before = Interval::point(axis.floor) - Interval::point(hi);
    let gap = Interval::point(beyond.lo().max(before.lo()));
    if gap.lo() > 0.0 {
        (gap / axis.norm).lo()
    } else {
        gap.lo()
    }
}

/// A float box as intervals (an invalid one, as parry marks empty nodes,
/// as the whole space: nothing is then separated from it).
fn float_box(b: &Aabb) -> IVec3 {
    IVec3([0, 1, 2].map(|i| Interval::try_new(b.mins[i], b.maxs[i]).unwrap_or(Interval::ENTIRE)))
}

/// The coordinate axes.
const UNIT: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// Sets whose projections on a float direction are bounded: `(lo, hi)` with
/// `lo ≤ n·x ≤ hi` for every point `x` of the set, rounding included.
trait Extent {
    fn extent(&self, n: [f64; 3]) -> (f64, f64);
}

/// The hull of float points: their projections' range.
impl<const N: usize> Extent for [[f64; 3]; N] {
    fn extent(&self, n: [f64; 3]) -> (f64, f64) {
        self.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                let x = dot_of_points(*p, n);
                (lo.min(x.lo()), hi.max(x.hi()))
            })
    }
}

/// A box: its corners on each side of `n` (two dot products, where its
/// eight corners would take eight).
impl Extent for IVec3 {
    fn extent(&self, n: [f64; 3]) -> (f64, f64) {
        let low = [0, 1, 2].map(|k| {
            if n[k] >= 0.0 {
                self[k].lo()
            } else {
                self[k].hi()
            }
        });
        let high = [0, 1, 2].map(|k| {
            if n[k] >= 0.0 {
                self[k].hi()
            } else {
                self[k].lo()
            }
        });
        if low.iter().chain(&high).all(|x| x.is_finite()) {
            (dot_of_points(low, n).lo(), dot_of_points(high, n).hi())
        } else {
            let x = self.dot(&IVec3::point(n));
            (x.lo(), x.hi())
        }
    }
}

/// The hull of two float boxes (their `(lo, hi)` per axis), for GJK.
struct Hull {
    a: [(f64, f64); 3],
    b: [(f64, f64); 3],
}

impl SupportMap for Hull {
    fn local_support_point(&self, dir: Vector) -> Vector {
        let corner = |b: &[(f64, f64); 3]| {
            let d = [dir.x, dir.y, dir.z];
            vector([0, 1, 2].map(|k| if d[k] >= 0.0 { b[k].1 } else { b[k].0 }))
        };
        let (p, q) = (corner(&self.a), corner(&self.b));
        if p.dot(dir) >= q.dot(dir) {
            p
        } else {
            q
        }
    }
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

/// A lower bound (m, ≥ 0) of how far every cable from `[A]` to `[B]` of
/// radius `radius` stays beyond the margin of `mesh`'s surface: the
/// clearance of a cable proven free.
pub(crate) fn clearance(a: &IVec3, b: &IVec3, radius: f64, mesh: &Mesh) -> f64 {
    Sheath {
        a: *a,
        b: *b,
        radius: radius + mesh.margin,
    }
    .clearance(mesh)
    .max(0.0)
}

/// Whether every point within `reach` (m) of the box `v` lies outside the
/// bounding box of `mesh` (its tree's root, whose leaves are grown by the
/// margin): then no such point is on the obstacle's surface or inside it (a
/// closed mesh's inside lies within its vertices' box). One test per axis:
/// how far obstacles are decided at once.
pub(crate) fn beyond_bounds(v: &IVec3, reach: f64, mesh: &Mesh) -> bool {
    let root = mesh.tree().root_aabb();
    (0..3).any(|i| {
        let grown = v[i] + Interval::new(-reach, reach);
        grown.hi() < root.mins[i] || grown.lo() > root.maxs[i]
    })
}

/// Whether the sheath of radius `radius` (m) plus the mesh's margin around
/// the segments from `a` to `b` is separated from the bounding box of
/// `mesh` (its tree's root) along one of the box's faces or the sheath's
/// sides ([`Sheath::fixed_axes`]; no GJK): then the cable is clear of the
/// surface and outside the obstacle, as for [`beyond_bounds`], which it
/// refines where a diagonal cable's box holds the obstacle's.
pub(crate) fn beyond_root(a: &IVec3, b: &IVec3, radius: f64, mesh: &Mesh) -> bool {
    let sheath = Sheath {
        a: *a,
        b: *b,
        radius: radius + mesh.margin,
    };
    let (root, d) = (float_box(&mesh.tree().root_aabb()), sheath.direction());
    (0..6).any(|k| gap_along(&sheath.axis(fixed_direction(d, k)), &root) > 0.0)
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
    let fixed = FixedAxes::new();
    let vertex_inside = core
        .near_facets(mesh, &fixed)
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
    let fixed = FixedAxes::new();
    let mut hits: Vec<f64> = centre
        .near_facets(mesh, &fixed)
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
    if radius.is_some_and(|r| beyond_bounds(&a.hull(b), r, mesh)) {
        return CableVerdict::Free;
    }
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

    /// The far test grows the mesh's box by its margin and the reach, on
    /// every side, and never passes a box that meets it.
    #[test]
    fn beyond_bounds_grows_the_bounding_box_by_margin_and_reach() {
        let m = cube();
        for (side, sign) in [(0, 1.0), (1, -1.0), (2, 1.0)] {
            let at = |d: f64| {
                let mut p = [0.5; 3];
                p[side] = 0.5 + sign * (0.5 + d);
                IVec3::point(p)
            };
            assert!(beyond_bounds(&at(0.1 + 0.001 + 1e-6), 0.1, &m));
            assert!(!beyond_bounds(&at(0.1 + 0.001 - 1e-6), 0.1, &m));
        }
        assert!(!beyond_bounds(&IVec3::point([0.5; 3]), 0.0, &m));
        let across = IVec3([
            Interval::new(-5.0, 5.0),
            Interval::point(0.5),
            Interval::point(0.5),
        ]);
        assert!(!beyond_bounds(&across, 0.0, &m));
    }

    /// A diagonal cable whose box holds the cube's but which passes beside
    /// it is decided at the root; one through it, or grazing it within the
    /// radius and margin, is not.
    #[test]
    fn beyond_root_separates_a_diagonal_cable_passing_beside_the_cube() {
        let m = cube();
        // y = x + 1.5, 0.35 m from the cube's corner (0, 1).
        let (a, b) = (
            IVec3::point([-2.0, -0.5, 0.5]),
            IVec3::point([1.0, 2.5, 0.5]),
        );
        assert!(!beyond_bounds(&a.hull(&b), 0.01, &m));
        assert!(beyond_root(&a, &b, 0.01, &m));
        // Through the cube's centre, and 0.5 mm beside its edge x = 0, y = 1
        // (y = x + 1 + 0.5 mm·√2) with 1 mm of radius.
        let through = IVec3::point([-1.5, -1.5, 0.5]);
        assert!(!beyond_root(
            &through,
            &IVec3::point([2.5, 2.5, 0.5]),
            0.0,
            &m
        ));
        let off = 0.0005 * std::f64::consts::SQRT_2;
        let (c, d) = (
            IVec3::point([-2.0, -1.0 + off, 0.5]),
            IVec3::point([1.0, 2.0 + off, 0.5]),
        );
        assert!(!beyond_root(&c, &d, 0.001, &m));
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

    /// The distance from `p` to the unit cube, in floats.
    fn cube_distance(p: [f64; 3]) -> f64 {
        let d = p.map(|x| (-x).max(x - 1.0).max(0.0));
        (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
    }

    fn unit(v: [f64; 3]) -> [f64; 3] {
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|x| x / n)
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(600))]
        /// Cables with tolerance boxes of different sizes (the hull's sides
        /// are then not parallel to the centre chord) along a plane that
        /// separates them from the cube by `gap` (by construction: each box
        /// touches the plane, whose normal points out of the cube at its
        /// support point): proven free whenever the gap exceeds the radius
        /// and the margin by 0.1 mm — tightness, which the chord's cross
        /// products missed by the boxes' widths — and, when proven free,
        /// every sampled segment of the boxes is clear of the cube by them and
        /// by the clearance reported, which is at least what the plane leaves.
        /// The projections on a direction: a box's extent holds `n·x` at
        /// its sampled points and corners, and a sheath's axis holds that of
        /// its sampled points (a point of the segment between points of its
        /// boxes, moved by up to its radius in any direction).
        #[test]
        fn projections_hold_sampled_points(
            lo_a in proptest::array::uniform3(-50.0f64..50.0),
            lo_b in proptest::array::uniform3(-50.0f64..50.0),
            widths in proptest::array::uniform6(0.0f64..2.0),
            radius in 0.0f64..0.1,
            n in proptest::array::uniform3(-3.0f64..3.0),
            draws in proptest::collection::vec(proptest::array::uniform7(0.0f64..1.0), 30),
            shift in proptest::collection::vec(proptest::array::uniform3(-1.0f64..1.0), 30),
            unit_axis in 0usize..4,
        ) {
            let n = if unit_axis < 3 { UNIT[unit_axis] } else { n };
            let boxed = |lo: [f64; 3], w: &[f64]| IVec3(std::array::from_fn(|k| Interval::new(lo[k], lo[k] + w[k])));
            let sheath = Sheath { a: boxed(lo_a, &widths[..3]), b: boxed(lo_b, &widths[3..]), radius };
            let (lo, hi) = sheath.a.extent(n);
            let axis = sheath.axis(n);
            let pick = |x: Interval, f: f64| x.lo() + f * (x.hi() - x.lo());
            // n·x in floats, and a bound of its rounding error.
            let exact = |x: [f64; 3]| x.iter().zip(&n).fold(0.0, |acc, (a, b)| a.mul_add(*b, acc));
            let slack = |x: [f64; 3]| 1e-12 * (1.0 + x.iter().zip(&n).map(|(a, b)| (a * b).abs()).sum::<f64>());
            let (mut lowest, mut highest) = (f64::INFINITY, f64::NEG_INFINITY);
            for k in 0..8 {
                let corner = [0, 1, 2].map(|i| if k >> i & 1 == 1 { sheath.a[i].hi() } else { sheath.a[i].lo() });
                let (v, e) = (exact(corner), slack(corner));
                proptest::prop_assert!(lo <= v + e && v - e <= hi, "corner {corner:?}: {v} not in [{lo}, {hi}]");
                (lowest, highest) = (lowest.min(v - e), highest.max(v + e));
            }
            // Tight: the extent is the corners' range, up to rounding.
            proptest::prop_assert!(lo >= lowest && hi <= highest, "[{lo}, {hi}] wider than the corners' [{lowest}, {highest}]");
            for (f, dir) in draws.iter().zip(&shift) {
                let (p, q) = ([0, 1, 2].map(|k| pick(sheath.a[k], f[k])), [0, 1, 2].map(|k| pick(sheath.b[k], f[3 + k])));
                let (v, e) = (exact(p), slack(p));
                proptest::prop_assert!(lo <= v + e && v - e <= hi, "point {p:?}: {v} not in [{lo}, {hi}]");
                let norm = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
                let x: [f64; 3] = std::array::from_fn(|k| p[k] + f[6] * (q[k] - p[k]) + 0.999 * radius * dir[k] / norm.max(1.0));
                let (v, e) = (exact(x), slack(x));
                proptest::prop_assert!(axis.floor <= v + e && v - e <= axis.support,
                    "sheath point {x:?}: {v} not in [{}, {}]", axis.floor, axis.support);
            }
        }

        #[test]
        fn sheaths_along_a_separating_plane(
            normal in proptest::array::uniform3(-1.0f64..1.0),
            along in proptest::array::uniform3(-1.0f64..1.0),
            gap in -0.005f64..0.012,
            reach in (0.5f64..10.0, 0.5f64..10.0),
            half_a in proptest::array::uniform3(0.0f64..0.02),
            half_b in proptest::array::uniform3(0.0f64..0.01),
            draws in proptest::collection::vec(proptest::array::uniform7(0.0f64..1.0), 40),
        ) {
            proptest::prop_assume!(normal.iter().map(|x| x * x).sum::<f64>() > 0.01);
            let n = unit(normal);
            let u = cross(n, along);
            proptest::prop_assume!(u.iter().map(|x| x * x).sum::<f64>() > 0.01);
            let u = unit(u);
            let c = cube();
            let (radius, margin) = (0.002, c.margin);
            // The cube's support point along n, moved out by the gap.
            let touch = n.map(|x| if x >= 0.0 { 1.0 } else { 0.0 });
            let on_plane: [f64; 3] = std::array::from_fn(|k| touch[k] + gap * n[k]);
            let place = |half: [f64; 3], t: f64| {
                let lift: f64 = (0..3).map(|k| n[k].abs() * half[k]).sum();
                IVec3(std::array::from_fn(|k| {
                    let centre = on_plane[k] + t * u[k] + lift * n[k];
                    Interval::new(centre - half[k], centre + half[k])
                }))
            };
            let (a, b) = (place(half_a, -reach.0), place(half_b, reach.1));
            let verdict = cable_verdict(&c, &a, &b, Some(radius), true, true);
            let free = matches!(verdict, CableVerdict::Free);
            if gap > radius + margin + 1e-4 {
                proptest::prop_assert!(free, "gap {gap}: {}", if matches!(verdict, CableVerdict::Colliding) { "colliding" } else { "undetermined" });
            }
            if free {
                // The clearance: at least what the plane leaves, and held by every segment.
                let room = clearance(&a, &b, radius, &c);
                proptest::prop_assert!(room >= gap - radius - margin - 1e-4, "clearance {room} below gap {gap}");
                let pick = |x: Interval, f: f64| x.lo() + f * (x.hi() - x.lo());
                for f in &draws {
                    let (p, q) = ([0, 1, 2].map(|k| pick(a[k], f[k])), [0, 1, 2].map(|k| pick(b[k], f[3 + k])));
                    // The segment's points nearest the plane lie about its touching point.
                    let touching = reach.0 / (reach.0 + reach.1);
                    for s in [0.0, f[6], touching, 1.0] {
                        let x = [0, 1, 2].map(|k| p[k] + s * (q[k] - p[k]));
                        proptest::prop_assert!(cube_distance(x) > radius + margin + room - 1e-12, "free but {x:?} is within reach");
                    }
                }
            }
        }
    }
}
