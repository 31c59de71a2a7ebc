//! Platform/obstacle interference with the real test meshes of issue 5
//! (read in place from the PyPI wheels the Makefile installs with
//! `--no-deps`, never copied here): the dog's skin of `dm-control` 1.0.52
//! as obstacle (Apache-2.0) and the solo12 base of `example-robot-data`
//! 6.0.0 as platform (BSD-3-Clause). `make test` runs it with
//! `FUNIS_TEST_MESHES` set to the virtual environment's site-packages; run
//! it alone with `cargo test -p funis --test collision_real_meshes --
//! --include-ignored` and that variable set.

mod common;

use common::{complete_paving, paving_sample, Rng};
use funis::collision::{Mesh, Placement};
use funis::constraints::PlatformObstacle;
use funis::interval::{Interval, IntervalBox};
use parry3d_f64::math::{Pose, Rotation, Vector};
use parry3d_f64::query::{intersection_test, PointQuery};
use parry3d_f64::shape::{TriMesh, TriMeshFlags};
use std::path::PathBuf;
use std::sync::Arc;

fn site_packages() -> PathBuf {
    PathBuf::from(std::env::var("FUNIS_TEST_MESHES").expect(
        "FUNIS_TEST_MESHES must name the site-packages holding dm_control and cmeel.prefix (make test sets it)",
    ))
}

fn trimesh(m: &Mesh) -> TriMesh {
    let v = m
        .vertices
        .iter()
        .map(|p| Vector::new(p[0], p[1], p[2]))
        .collect();
    TriMesh::with_flags(v, m.triangles.clone(), TriMeshFlags::ORIENTED).unwrap()
}

#[test]
#[ignore = "needs the wheels' meshes: make test runs it"]
fn dog_and_solo12_paving_is_sound() {
    let base = site_packages();
    let dog = Mesh::from_stl(
        &base.join("dm_control/suite/dog_assets/SKINbody.stl"),
        Placement::default(),
        0.001,
    )
    .unwrap();
    let solo = Mesh::from_stl(
        &base.join("cmeel.prefix/share/example-robot-data/robots/solo_description/meshes/stl/solo12/solo_12_base.stl"),
        Placement::default(),
        0.001,
    )
    .unwrap();
    assert_eq!(dog.triangles.len(), 33_900);
    assert_eq!(solo.triangles.len(), 5_472);
    // One shell each: one vertex of each stands for it in the containment
    // check below.
    assert_eq!((dog.shells.len(), solo.shells.len()), (1, 1));
    let root = dog.tree().root_aabb();
    // A slab of poses from inside the dog to beyond its box along x.
    let (y, z) = (
        0.5 * (root.mins[1] + root.maxs[1]),
        0.5 * (root.mins[2] + root.maxs[2]),
    );
    let d = 10f64.to_radians();
    let region = IntervalBox::new(vec![
        Interval::new(root.mins[0] - 0.6, root.maxs[0] + 0.6),
        Interval::new(y - 0.05, y + 0.05),
        Interval::new(z - 0.05, z + 0.05),
        Interval::new(-d, d),
        Interval::new(-d, d),
        Interval::new(-d, d),
    ]);
    let (dog, solo) = (Arc::new(dog), Arc::new(solo));
    let c = PlatformObstacle::new(Arc::clone(&solo), Arc::clone(&dog));
    let paving = complete_paving(&c, region, vec![0.02, 0.05, 0.05, 0.2, 0.2, 0.2]);
    let obstacle = trimesh(&dog);
    let platform = trimesh(&solo);
    let id = Pose::identity();
    let mut rng = Rng(61);
    let mut colliding = 0;
    let n = 10_000;
    for k in 0..n {
        let (b, p, inside) = paving_sample(&paving, k, &mut rng);
        // R = Rz(yaw)·Ry(pitch)·Rx(roll), the fixed-axis convention.
        let rotation = Rotation::from_rotation_z(p[5])
            * Rotation::from_rotation_y(p[4])
            * Rotation::from_rotation_x(p[3]);
        let at = Pose::from_parts(Vector::new(p[0], p[1], p[2]), rotation);
        let touching = intersection_test(&at, &platform, &id, &obstacle)
            .unwrap()
            .intersecting;
        let v = at * platform.vertices()[0];
        let u = dog.vertices[0];
        let contained = obstacle.contains_point(&id, v)
            || platform.contains_point(&at, Vector::new(u[0], u[1], u[2]));
        let collides = touching || contained;
        if inside {
            assert!(!collides, "box {b:?} declared free collides at {p:?}");
        } else {
            colliding += usize::from(collides);
        }
    }
    assert_eq!(
        colliding,
        n / 2,
        "every sampled pose of a colliding box collides"
    );
}
