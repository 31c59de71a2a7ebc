//! The closed shells of a mesh (issue 12, item 1): its connected components
//! through shared edges, each oriented outward by the sign of its volume,
//! proven in interval arithmetic.
//!
//! A mesh may hold several shells (an assembly exported as one STL, a part
//! with a separate cover). Its solid is the **union** of the solids its
//! shells bound: a shell inside another adds nothing (a cavity is filled),
//! and overlapping shells count once. With every shell turned outward, a
//! point is inside the union exactly when its winding number (the signed
//! count of the crossings of a ray) is non-zero, which
//! [`super::Mesh::contains`] computes.
//!
//! Nothing may stand for a whole mesh but what stands for each of its
//! shells: a containment argument ("its surface is clear of the other
//! mesh, so one point decides") holds per shell, and each shell's
//! representative vertex is listed here.

use crate::interval::Interval;
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::Vector;
use std::collections::HashMap;

/// One closed shell of a mesh.
#[derive(Clone, Debug)]
pub struct Shell {
    /// A vertex of the shell (index into the mesh's vertices).
    pub vertex: u32,
    /// The box of its vertices (placed, not grown by the margin).
    pub aabb: Aabb,
}

/// The shells of the closed, consistently oriented surface `triangles`
/// (edge pairs already checked) over the placed `vertices`; the triangles
/// of each shell whose volume is negative are turned over, so that every
/// shell faces outward.
///
/// # Errors
///
/// A message naming the shell (by one of its facets) when the sign of its
/// volume cannot be proven (a flat shell).
pub fn orient_shells(
    vertices: &[[f64; 3]],
    triangles: &mut [[u32; 3]],
    edges: &HashMap<(u32, u32), usize>,
) -> Result<Vec<Shell>, String> {
    let n = triangles.len();
    let mut shell_of = vec![usize::MAX; n];
    let mut shells = Vec::new();
    let mut stack = Vec::new();
    for first in 0..n {
        if shell_of[first] != usize::MAX {
            continue;
        }
        let id = shells.len();
        shell_of[first] = id;
        stack.push(first);
        let mut members = Vec::new();
        while let Some(k) = stack.pop() {
            members.push(k);
            let t = triangles[k];
            for e in 0..3 {
                // The facet across each edge (it exists: the surface is closed).
                let across = edges[&(t[(e + 1) % 3], t[e])];
                if shell_of[across] == usize::MAX {
                    shell_of[across] = id;
                    stack.push(across);
                }
            }
        }
        let origin = vertices[triangles[first][0] as usize].map(Interval::point);
        let mut volume = Interval::ZERO;
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for &k in &members {
            let [a, b, c] = triangles[k].map(|i| {
                let p = vertices[i as usize];
                for d in 0..3 {
                    lo[d] = lo[d].min(p[d]);
                    hi[d] = hi[d].max(p[d]);
                }
                [0, 1, 2].map(|d| Interval::point(p[d]) - origin[d])
            });
            // a · (b × c), six times the signed volume of the tetrahedron
            // (origin, a, b, c).
            volume = volume
                + a[0] * (b[1] * c[2] - b[2] * c[1])
                + a[1] * (b[2] * c[0] - b[0] * c[2])
                + a[2] * (b[0] * c[1] - b[1] * c[0]);
        }
        if volume.contains(0.0) {
            return Err(format!(
                "the shell of facet {first} ({} facets) encloses no volume whose sign can be proven (a flat shell): remove it or give it a thickness",
                members.len()
            ));
        }
        if volume.hi() < 0.0 {
            for &k in &members {
                triangles[k].swap(1, 2);
            }
        }
        shells.push(Shell {
            vertex: triangles[first][0],
            aabb: Aabb::new(
                Vector::new(lo[0], lo[1], lo[2]),
                Vector::new(hi[0], hi[1], hi[2]),
            ),
        });
    }
    Ok(shells)
}
