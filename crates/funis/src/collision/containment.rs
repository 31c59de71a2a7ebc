//! Whether a point is inside a mesh's solid: the exact winding number
//! along a segment from it, counting the facets the segment crosses with
//! Shewchuk's orientation predicate (`robust`), over the tree's nodes the
//! segment meets.

use super::Mesh;
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::Vector;

impl Mesh {
    /// Whether the float point `q` is inside the solid (the union of the
    /// shells' solids), by the winding number along a segment from `q` to a
    /// point outside the mesh's box — the signed count of the facets it
    /// crosses, with exact orientation predicates (every shell faces
    /// outward, so it counts the shells holding `q`); `None` if every
    /// segment tried passes through an edge or vertex (degenerate), or `q`
    /// is on the surface.
    #[must_use]
    pub fn contains(&self, q: [f64; 3]) -> Option<bool> {
        let root = self.tree().root_aabb();
        if (0..3).any(|i| q[i] < root.mins[i] || q[i] > root.maxs[i]) {
            return Some(false);
        }
        let reach = (root.maxs - root.mins).length()
            + (Vector::new(q[0], q[1], q[2]) - root.mins).length()
            + 1.0;
        // A few fixed, irrational-looking directions.
        let directions = [
            [0.577_215_7, 0.267_949_2, 0.771_642_9],
            [-0.318_309_3, 0.618_034_1, 0.422_784_7],
            [0.141_421_7, -0.732_050_3, 0.301_029_1],
            [-0.693_147_7, -0.434_294_9, -0.182_321_3],
        ];
        // Tree nodes are kept when the segment meets them grown by this much
        // (far beyond the slab test's rounding), so that no facet it crosses
        // is missed.
        let slack = 1e-9 * reach;
        'direction: for d in directions {
            let far = [0, 1, 2].map(|i| q[i] + reach * d[i]);
            let mut winding = 0i64;
            for k in self
                .tree()
                .leaves(|node| segment_meets_box(q, far, &node.aabb(), slack))
            {
                match segment_crosses(q, far, self.facet(k as usize)) {
                    Some(c) => winding += i64::from(c),
                    None => continue 'direction,
                }
            }
            return Some(winding != 0);
        }
        None
    }
}

/// Whether the segment `[q, f]` meets the box grown by `slack` (the slab
/// test, in floats: `slack` must dominate its rounding).
fn segment_meets_box(q: [f64; 3], f: [f64; 3], b: &Aabb, slack: f64) -> bool {
    let (mut enter, mut leave) = (0.0f64, 1.0f64);
    for i in 0..3 {
        let (lo, hi) = (b.mins[i] - slack, b.maxs[i] + slack);
        let d = f[i] - q[i];
        if d == 0.0 {
            if q[i] < lo || q[i] > hi {
                return false;
            }
            continue;
        }
        let (a, c) = ((lo - q[i]) / d, (hi - q[i]) / d);
        enter = enter.max(a.min(c));
        leave = leave.min(a.max(c));
        if enter > leave {
            return false;
        }
    }
    true
}

fn coord(p: [f64; 3]) -> robust::Coord3D<f64> {
    robust::Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}

/// How the segment `[q, f]` crosses the triangle, exactly: `1` from its
/// back (the inside of an outward facet) to its front, `-1` the other way,
/// `0` not at all; `None` in degenerate cases (an end on the triangle's
/// plane, the segment through an edge or a vertex).
fn segment_crosses(q: [f64; 3], f: [f64; 3], t: [[f64; 3]; 3]) -> Option<i8> {
    let [a, b, c] = t.map(coord);
    let (cq, cf) = (coord(q), coord(f));
    // Shewchuk: positive when the point lies on the side from which a, b, c
    // turn clockwise, i.e. behind the facet.
    let sq = robust::orient3d(a, b, c, cq);
    let sf = robust::orient3d(a, b, c, cf);
    if sq == 0.0 || sf == 0.0 {
        return None;
    }
    if (sq > 0.0) == (sf > 0.0) {
        return Some(0);
    }
    let s1 = robust::orient3d(cq, cf, a, b);
    let s2 = robust::orient3d(cq, cf, b, c);
    let s3 = robust::orient3d(cq, cf, c, a);
    if s1 == 0.0 || s2 == 0.0 || s3 == 0.0 {
        return None;
    }
    let through = (s1 > 0.0) == (s2 > 0.0) && (s2 > 0.0) == (s3 > 0.0);
    Some(match (through, sq > 0.0) {
        (false, _) => 0,
        (true, true) => 1,
        (true, false) => -1,
    })
}
