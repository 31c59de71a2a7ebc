//! Validated triangle meshes (SPEC 5; issue 5 item 1): read from STL
//! (binary or ASCII, `stl_io`), placed (scale, roll–pitch–yaw rotation,
//! translation), checked closed and consistently oriented, split into
//! closed shells each turned outward (module `shells`: the solid is the
//! union of theirs), and indexed by a bounding-volume tree of `parry3d-f64`
//! whose leaves are grown by every margin (profile error, rounding of the
//! placement).
//!
//! The tree is only a pruning device: the guarantees come from interval
//! tests on its nodes' boxes (see [`super::platform_obstacle`]) and from
//! exact predicates (`robust`, Shewchuk's orientation test) for the
//! point-in-volume parity.

use super::shells::{orient_shells, Shell};
use crate::interval::rotation_matrix_f64;
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::Vector;
use parry3d_f64::partitioning::{Bvh, BvhBuildStrategy};
use std::collections::HashMap;
use std::path::Path;

/// Why a mesh is rejected.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file cannot be read or parsed as STL.
    #[error("{file}: cannot read the STL mesh ({message})")]
    Read {
        /// The file.
        file: String,
        /// What went wrong.
        message: String,
    },
    /// The mesh is not a closed, consistently oriented surface, or has
    /// degenerate facets.
    #[error("{file}: {problem}; a closed, consistently oriented surface without degenerate facets is needed (fix the mesh, e.g. with a mesh repair tool)")]
    Invalid {
        /// The file (or a name for procedural meshes).
        file: String,
        /// The first problem found.
        problem: String,
    },
}

/// Where a mesh is placed: `x ↦ translation + R(rotation)·(scale·x)`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Placement {
    /// Uniform scale (e.g. 0.001 for a mesh in mm).
    pub scale: f64,
    /// Roll, pitch, yaw (rad, fixed axes x, y, z).
    pub rotation: [f64; 3],
    /// Translation (m).
    pub translation: [f64; 3],
}

impl Default for Placement {
    fn default() -> Self {
        Placement {
            scale: 1.0,
            rotation: [0.0; 3],
            translation: [0.0; 3],
        }
    }
}

/// A closed, consistently oriented triangle mesh with its tree.
#[derive(Clone, Debug)]
pub struct Mesh {
    /// Vertices (m) after placement, as computed in floats.
    pub vertices: Vec<[f64; 3]>,
    /// Triangles, counter-clockwise seen from outside (each shell of the
    /// file is turned over if it was clockwise).
    pub triangles: Vec<[u32; 3]>,
    /// The closed shells (connected components through edges): the solid
    /// is the union of the solids they bound.
    pub shells: Vec<Shell>,
    /// Margin (m) around every facet: the profile error (the real surface
    /// lies within it of the mesh, on either side) plus a bound on the
    /// placement's rounding.
    pub margin: f64,
    tree: Bvh,
    leaf_boxes: Vec<Aabb>,
}

fn grow(lo: f64, hi: f64, m: f64) -> (f64, f64) {
    ((lo - m).next_down(), (hi + m).next_up())
}

impl Mesh {
    /// Reads an STL file, places it and validates it; `profile_error` (m)
    /// bounds the distance between the real surface and the mesh, on either
    /// side.
    ///
    /// # Errors
    ///
    /// [`MeshError`] naming the file and the first problem.
    pub fn from_stl(
        path: &Path,
        placement: Placement,
        profile_error: f64,
    ) -> Result<Mesh, MeshError> {
        let (bytes, _) = super::mesh_source::read_with_digest(path)?;
        Mesh::from_stl_bytes(path, &bytes, placement, profile_error)
    }

    /// The mesh of the STL contents `bytes` of the file `path` (named in
    /// errors); see [`Mesh::from_stl`].
    ///
    /// # Errors
    ///
    /// [`MeshError`] naming the file and the first problem.
    pub fn from_stl_bytes(
        path: &Path,
        bytes: &[u8],
        placement: Placement,
        profile_error: f64,
    ) -> Result<Mesh, MeshError> {
        let file = path.display().to_string();
        let read = |message: String| MeshError::Read {
            file: file.clone(),
            message,
        };
        let stl =
            stl_io::read_stl(&mut std::io::Cursor::new(bytes)).map_err(|e| read(e.to_string()))?;
        let vertices = stl.vertices.iter().map(|v| v.0.map(f64::from)).collect();
        let triangles = stl
            .faces
            .iter()
            .map(|t| t.vertices.map(|i| i as u32))
            .collect();
        Mesh::new(&file, vertices, triangles, placement, profile_error)
    }

    /// A mesh from vertices and triangles (procedural meshes, tests).
    ///
    /// # Errors
    ///
    /// [`MeshError::Invalid`] if the surface is not closed and consistently
    /// oriented, or has a degenerate facet, a bad index or a flat shell.
    pub fn new(
        name: &str,
        vertices: Vec<[f64; 3]>,
        mut triangles: Vec<[u32; 3]>,
        placement: Placement,
        profile_error: f64,
    ) -> Result<Mesh, MeshError> {
        let invalid = |problem: String| MeshError::Invalid {
            file: name.to_string(),
            problem,
        };
        if triangles.is_empty() {
            return Err(invalid("the mesh has no facets".into()));
        }
        if !(profile_error >= 0.0 && profile_error.is_finite()) {
            return Err(invalid(format!(
                "profile error must be ≥ 0 m, found {profile_error}"
            )));
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        let placed_ok = placement.scale > 0.0
            && placement.scale.is_finite()
            && finite(&placement.rotation)
            && finite(&placement.translation);
        if !placed_ok {
            return Err(invalid(format!(
                "placement must have a finite scale > 0 and finite rotation and translation, found {placement:?}"
            )));
        }
        let n = vertices.len() as u32;
        let r = rotation_matrix_f64(placement.rotation);
        let placed: Vec<[f64; 3]> = vertices
            .iter()
            .map(|v| {
                let s = v.map(|x| x * placement.scale);
                std::array::from_fn(|i| {
                    placement.translation[i] + r[i][0] * s[0] + r[i][1] * s[1] + r[i][2] * s[2]
                })
            })
            .collect();
        // Each placed coordinate is a sum of four terms rounded a few times:
        // 8 ulps of the largest magnitude bounds its error.
        let magnitude = placed
            .iter()
            .flatten()
            .chain(placement.translation.iter())
            .fold(0.0f64, |a, x| a.max(x.abs()));
        let margin = profile_error + 8.0 * f64::EPSILON * (magnitude + 1.0);
        let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
        for (k, t) in triangles.iter().enumerate() {
            if t.iter().any(|&i| i >= n) {
                return Err(invalid(format!(
                    "facet {k} refers to a vertex that does not exist"
                )));
            }
            let [a, b, c] = t.map(|i| vertices[i as usize]);
            let u = [0, 1, 2].map(|i| b[i] - a[i]);
            let v = [0, 1, 2].map(|i| c[i] - a[i]);
            let cross = [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ];
            if cross == [0.0; 3] {
                return Err(invalid(format!("facet {k} is degenerate (zero area)")));
            }
            for e in 0..3 {
                let edge = (t[e], t[(e + 1) % 3]);
                if edges.insert(edge, k).is_some() {
                    return Err(invalid(format!(
                        "edge {edge:?} is used twice in the same direction (facets {} and {k}): the facets are not consistently oriented, or the surface is not manifold",
                        edges[&edge]
                    )));
                }
            }
        }
        if let Some((&(a, b), &k)) = edges
            .iter()
            .find(|(&(a, b), _)| !edges.contains_key(&(b, a)))
        {
            return Err(invalid(format!(
                "edge ({a}, {b}) of facet {k} has no opposite facet: the surface is not closed"
            )));
        }
        let shells = orient_shells(&placed, &mut triangles, &edges).map_err(invalid)?;
        let leaf_boxes: Vec<Aabb> = triangles
            .iter()
            .map(|t| {
                let p = t.map(|i| placed[i as usize]);
                let lo: [f64; 3] = std::array::from_fn(|i| p[0][i].min(p[1][i]).min(p[2][i]));
                let hi: [f64; 3] = std::array::from_fn(|i| p[0][i].max(p[1][i]).max(p[2][i]));
                let g: [(f64, f64); 3] = std::array::from_fn(|i| grow(lo[i], hi[i], margin));
                Aabb::new(
                    Vector::new(g[0].0, g[1].0, g[2].0),
                    Vector::new(g[0].1, g[1].1, g[2].1),
                )
            })
            .collect();
        let tree = Bvh::from_leaves(BvhBuildStrategy::Binned, &leaf_boxes);
        Ok(Mesh {
            vertices: placed,
            triangles,
            shells,
            margin,
            tree,
            leaf_boxes,
        })
    }

    /// The tree over the facets' grown boxes.
    #[must_use]
    pub fn tree(&self) -> &Bvh {
        &self.tree
    }

    /// The grown box of facet `k`.
    #[must_use]
    pub fn facet_box(&self, k: usize) -> &Aabb {
        &self.leaf_boxes[k]
    }

    /// The three vertices of facet `k`.
    #[must_use]
    pub fn facet(&self, k: usize) -> [[f64; 3]; 3] {
        self.triangles[k].map(|i| self.vertices[i as usize])
    }
}

/// A closed box mesh (12 facets, outward orientation), for tests and
/// procedural obstacles.
#[must_use]
pub fn box_mesh(lo: [f64; 3], hi: [f64; 3]) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let v: Vec<[f64; 3]> = (0..8)
        .map(|k| {
            [
                if k & 1 == 0 { lo[0] } else { hi[0] },
                if k & 2 == 0 { lo[1] } else { hi[1] },
                if k & 4 == 0 { lo[2] } else { hi[2] },
            ]
        })
        .collect();
    let t = vec![
        [0, 2, 1],
        [1, 2, 3], // z = lo
        [4, 5, 6],
        [5, 7, 6], // z = hi
        [0, 1, 4],
        [1, 5, 4], // y = lo
        [2, 6, 3],
        [3, 6, 7], // y = hi
        [0, 4, 2],
        [2, 4, 6], // x = lo
        [1, 3, 5],
        [3, 7, 5], // x = hi
    ];
    (v, t)
}

/// One mesh of several shells: the parts' vertices and triangles, each
/// part's indices shifted past the previous parts' vertices (for tests and
/// procedural obstacles).
#[must_use]
pub fn join_shells(
    parts: impl IntoIterator<Item = (Vec<[f64; 3]>, Vec<[u32; 3]>)>,
) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let (mut v, mut t) = (Vec::new(), Vec::new());
    for (pv, pt) in parts {
        let base = v.len() as u32;
        v.extend(pv);
        t.extend(pt.iter().map(|f| f.map(|i| i + base)));
    }
    (v, t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_box_is_valid_and_contains_its_centre() {
        let (v, t) = box_mesh([0.0; 3], [1.0, 2.0, 3.0]);
        let m = Mesh::new("box", v, t, Placement::default(), 0.0).unwrap();
        assert_eq!(m.contains([0.5, 1.0, 1.5]), Some(true));
        assert_eq!(m.contains([1.5, 1.0, 1.5]), Some(false));
        assert_eq!(m.contains([0.5, -0.1, 1.5]), Some(false));
    }

    fn boxes(list: &[([f64; 3], [f64; 3])]) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
        join_shells(list.iter().map(|&(lo, hi)| box_mesh(lo, hi)))
    }

    /// Issue 12: the solid of a mesh of several shells is the union of
    /// theirs, whatever their order, orientation, overlap or nesting.
    #[test]
    fn several_shells_make_a_union() {
        let (v, mut t) = boxes(&[
            ([4.5, -0.5, -0.5], [5.5, 0.5, 0.5]),
            ([-0.1; 3], [0.1; 3]),
            ([0.0, 0.0, 0.0], [0.3, 0.3, 0.3]),
            ([-2.0; 3], [-1.0; 3]),
            ([-1.8; 3], [-1.2; 3]),
        ]);
        // The fourth box clockwise (turned over at load).
        for f in &mut t[36..48] {
            f.swap(0, 1);
        }
        let m = Mesh::new("five boxes", v, t, Placement::default(), 0.0).unwrap();
        assert_eq!(m.shells.len(), 5);
        for (p, inside) in [
            ([5.0, 0.0, 0.0], true),
            ([-0.05, -0.05, -0.05], true),
            // In both overlapping boxes: parity would say outside.
            ([0.05, 0.05, 0.05], true),
            ([0.2, 0.2, 0.2], true),
            ([-1.1, -1.1, -1.1], true),
            // In the nested box: the cavity is filled.
            ([-1.5, -1.5, -1.5], true),
            ([2.0, 0.0, 0.0], false),
            ([0.5, 0.5, 0.5], false),
        ] {
            assert_eq!(m.contains(p), Some(inside), "at {p:?}");
        }
        // A shell turned outward from its first vertex.
        let s = &m.shells[3];
        assert_eq!(m.vertices[s.vertex as usize][0], -2.0);
        // A flat closed shell (two facets back to back) has no volume.
        let flat = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let e = Mesh::new(
            "flat",
            flat,
            vec![[0, 1, 2], [0, 2, 1]],
            Placement::default(),
            0.0,
        )
        .unwrap_err();
        assert!(e.to_string().contains("no volume"), "{e}");
    }

    #[test]
    fn open_flipped_and_degenerate_meshes_are_rejected() {
        let (v, mut t) = box_mesh([0.0; 3], [1.0; 3]);
        let mut open = t.clone();
        open.pop();
        let e = Mesh::new("open", v.clone(), open, Placement::default(), 0.0).unwrap_err();
        assert!(e.to_string().contains("not closed"), "{e}");
        t[0] = [0, 1, 2];
        let e = Mesh::new("flipped", v.clone(), t, Placement::default(), 0.0).unwrap_err();
        assert!(e.to_string().contains("orient"), "{e}");
        let (v2, mut t2) = box_mesh([0.0; 3], [1.0; 3]);
        t2.push([0, 0, 1]);
        let e = Mesh::new("degenerate", v2, t2, Placement::default(), 0.0).unwrap_err();
        assert!(e.to_string().contains("degenerate"), "{e}");
        let flat = Placement {
            scale: 0.0,
            ..Placement::default()
        };
        let e =
            Mesh::new("flat", v.clone(), box_mesh([0.0; 3], [1.0; 3]).1, flat, 0.0).unwrap_err();
        assert!(e.to_string().contains("scale > 0"), "{e}");
        let _ = v;
    }

    #[test]
    fn stl_files_are_read_in_both_formats() {
        let dir = std::env::temp_dir().join(format!("funis-mesh-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (v, t) = box_mesh([0.0; 3], [1.0; 3]);
        let triangles: Vec<stl_io::Triangle> = t
            .iter()
            .map(|f| stl_io::Triangle {
                normal: stl_io::Normal::new([0.0; 3]),
                vertices: f.map(|i| stl_io::Vertex::new(v[i as usize].map(|x| x as f32))),
            })
            .collect();
        let binary = dir.join("box.stl");
        stl_io::write_stl(
            &mut std::fs::File::create(&binary).unwrap(),
            triangles.iter(),
        )
        .unwrap();
        let placement = Placement {
            scale: 2.0,
            rotation: [0.0, 0.0, 0.5],
            translation: [10.0, 0.0, 0.0],
        };
        let m = Mesh::from_stl(&binary, placement, 0.01).unwrap();
        assert_eq!(m.triangles.len(), 12);
        assert_eq!(m.contains([10.5, 1.0, 1.0]), Some(true));
        let ascii = dir.join("box_ascii.stl");
        let mut text = String::from("solid box\n");
        for f in &triangles {
            text += "facet normal 0 0 0\nouter loop\n";
            for p in &f.vertices {
                text += &format!("vertex {} {} {}\n", p.0[0], p.0[1], p.0[2]);
            }
            text += "endloop\nendfacet\n";
        }
        text += "endsolid box\n";
        std::fs::write(&ascii, text).unwrap();
        assert_eq!(
            Mesh::from_stl(&ascii, Placement::default(), 0.0)
                .unwrap()
                .triangles
                .len(),
            12
        );
        let e = Mesh::from_stl(&dir.join("missing.stl"), Placement::default(), 0.0).unwrap_err();
        assert!(e.to_string().contains("missing.stl"));
        std::fs::remove_dir_all(&dir).ok();
    }
}
