//! Meshes of the interference tests, and an independent float model of
//! solids of several shells (issue 12): parry's `TriMesh` per shell, built
//! from the parts the test assembled rather than from funis's own shell
//! detection, a point being inside the solid when it is inside any shell.

use funis::collision::{join_shells, Mesh, Placement};
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::{distance, PointQuery};
use parry3d_f64::shape::{Shape, TriMesh, TriMeshFlags};
use std::sync::Arc;

/// A closed surface: vertices and outward triangles.
pub type Part = (Vec<[f64; 3]>, Vec<[u32; 3]>);

/// A closed, non-convex "bumpy sphere" (UV sphere of radius modulated by the
/// angles), consistently oriented outward.
pub fn bumpy_sphere(radius: f64, n: usize) -> Part {
    let rings = n;
    let segments = 2 * n;
    let r = |theta: f64, phi: f64| radius * (1.0 + 0.25 * (3.0 * phi).sin() * theta.sin());
    let mut v = vec![[0.0, 0.0, radius]];
    for i in 1..rings {
        let theta = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segments {
            let phi = 2.0 * std::f64::consts::PI * j as f64 / segments as f64;
            let rr = r(theta, phi);
            v.push([
                rr * theta.sin() * phi.cos(),
                rr * theta.sin() * phi.sin(),
                rr * theta.cos(),
            ]);
        }
    }
    v.push([0.0, 0.0, -radius]);
    let last = (v.len() - 1) as u32;
    let at = |i: usize, j: usize| (1 + (i - 1) * segments + j % segments) as u32;
    let mut t = Vec::new();
    for j in 0..segments {
        t.push([0, at(1, j), at(1, j + 1)]);
        t.push([last, at(rings - 1, j + 1), at(rings - 1, j)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segments {
            t.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            t.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    (v, t)
}

/// The part moved by `offset` (m).
pub fn shifted((v, t): Part, offset: [f64; 3]) -> Part {
    let v = v
        .iter()
        .map(|p| [0, 1, 2].map(|k| p[k] + offset[k]))
        .collect();
    (v, t)
}

/// A validated mesh, unplaced, with `margin` (m).
pub fn mesh(name: &str, v: &[[f64; 3]], t: &[[u32; 3]], margin: f64) -> Arc<Mesh> {
    Arc::new(Mesh::new(name, v.to_vec(), t.to_vec(), Placement::default(), margin).unwrap())
}

/// The parts as one funis mesh of several shells (in this order), with
/// `margin` (m).
pub fn shells_mesh(name: &str, parts: &[Part], margin: f64) -> Arc<Mesh> {
    let (v, t) = join_shells(parts.iter().cloned());
    mesh(name, &v, &t, margin)
}

/// The independent model: one parry mesh per part.
pub struct Solid {
    shells: Vec<TriMesh>,
}

impl Solid {
    /// The solid of the parts, each mapped by `place` (e.g. to the world at
    /// a pose).
    pub fn new(parts: &[Part], place: impl Fn([f64; 3]) -> [f64; 3]) -> Solid {
        let shells = parts
            .iter()
            .map(|(v, t)| {
                let v = v
                    .iter()
                    .map(|p| {
                        let w = place(*p);
                        Vector::new(w[0], w[1], w[2])
                    })
                    .collect();
                TriMesh::with_flags(v, t.clone(), TriMeshFlags::ORIENTED).unwrap()
            })
            .collect();
        Solid { shells }
    }

    /// The solid of the parts where they are.
    pub fn at_rest(parts: &[Part]) -> Solid {
        Solid::new(parts, |p| p)
    }

    /// Whether `p` is inside some shell.
    pub fn contains(&self, p: [f64; 3]) -> bool {
        let p = Vector::new(p[0], p[1], p[2]);
        self.shells
            .iter()
            .any(|s| s.contains_point(&Pose::identity(), p))
    }

    /// The distance from `p` to the solid (0 inside).
    pub fn distance_to_point(&self, p: [f64; 3]) -> f64 {
        let p = Vector::new(p[0], p[1], p[2]);
        self.shells
            .iter()
            .map(|s| s.distance_to_point(&Pose::identity(), p, true))
            .fold(f64::INFINITY, f64::min)
    }

    /// The smallest distance between a shape (placed at `at`) and the
    /// shells' surfaces.
    pub fn surface_distance(&self, at: &Pose, shape: &dyn Shape) -> f64 {
        let id = Pose::identity();
        self.shells
            .iter()
            .map(|s| distance(at, shape, &id, s).unwrap().distance)
            .fold(f64::INFINITY, f64::min)
    }

    /// Whether the two solids meet: their surfaces touch, or a vertex of a
    /// shell of one is inside the other (one per shell suffices when the
    /// surfaces are apart).
    pub fn meets(&self, other: &Solid) -> bool {
        let vertex_in = |a: &Solid, b: &Solid| {
            a.shells.iter().any(|s| {
                let v = s.vertices()[0];
                b.contains([v.x, v.y, v.z])
            })
        };
        self.gap(other) <= 0.0 || vertex_in(self, other) || vertex_in(other, self)
    }

    /// The smallest distance between the shells' surfaces of the two.
    pub fn gap(&self, other: &Solid) -> f64 {
        other
            .shells
            .iter()
            .map(|s| self.surface_distance(&Pose::identity(), s))
            .fold(f64::INFINITY, f64::min)
    }
}
