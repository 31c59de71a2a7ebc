//! Sagging (catenary) cables against obstacles, the platform and each
//! other, checked by sampling exact elastic-catenary equilibria (the
//! point-wise solver) drawn in the pose boxes declared free.

mod common;

use common::meshes::mesh;
use common::Rng;
use funis::collision::{box_mesh, Mesh, Placement};
use funis::interval::Interval;
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::{TriMesh, TriMeshFlags};
use std::sync::Arc;

/// The pose box of half-widths `half` (m, rad) around `centre`.
fn pose_box(centre: [f64; 6], [position, angle]: [f64; 2]) -> Vec<Interval> {
    (0..6)
        .map(|k| {
            let h = if k < 3 { position } else { angle };
            Interval::new(centre[k] - h, centre[k] + h)
        })
        .collect()
}

/// The boxes declared free (inside) among `boxes`.
fn free_boxes(boxes: &[(Vec<Interval>, funis::solver::Verdict)]) -> Vec<&Vec<Interval>> {
    boxes
        .iter()
        .filter(|(_, v)| *v == funis::solver::Verdict::Inside)
        .map(|(r, _)| r)
        .collect()
}

/// The distance from `p` to the solid `mesh` (0 inside): `Ok` when above
/// `min`, else `Err`.
fn clear_of(mesh: &TriMesh, p: [f64; 3], min: f64) -> Result<f64, f64> {
    let gap = mesh.distance_to_point(&Pose::identity(), Vector::new(p[0], p[1], p[2]), true);
    if gap > min {
        Ok(gap)
    } else {
        Err(gap)
    }
}

/// Exact elastic-catenary equilibria drawn in the boxes `free` (a box,
/// then a pose and the robot's parameters in it; the point-wise solver),
/// kept when operated within the robot's limits (L0 ≤ length_max, tensions
/// at B within [tension_min, tension_max]: the guarantee's assumptions),
/// until `n` are handed to `check` with the box, the pose and each cable's
/// profile of `points` points, A first, in the world frame. Returns how
/// many draws were skipped.
fn operated_equilibria(
    robot: &funis::robot::Robot,
    free: &[&Vec<Interval>],
    (seed, n, points): (u64, usize, usize),
    mut check: impl FnMut(&[Interval], [f64; 6], &[Vec<[f64; 3]>]),
) -> usize {
    use funis::cable::inverse_geometrico_static;
    let mut rng = Rng(seed);
    let (mut checked, mut skipped) = (0, 0);
    while checked < n {
        let region = free[rng.index(free.len())];
        let r = common::point_robot(robot, &mut rng);
        let pose: [f64; 6] = std::array::from_fn(|k| rng.in_interval(region[k]));
        let Ok(state) = inverse_geometrico_static(&r, pose, [0.0; 6]) else {
            skipped += 1;
            continue;
        };
        if !common::within_limits(&state, &r) {
            skipped += 1;
            continue;
        }
        checked += 1;
        check(region, pose, &state.profiles(&r, points));
    }
    skipped
}

/// Sagging (catenary) cables of CoGiRo against the pillar of
/// `examples/obstacle` (thesis 4.6.2): in each pose box declared free, exact
/// elastic-catenary equilibria (the point-wise solver, at poses and
/// parameter values drawn in the box, operated within the tension limits)
/// have every profile point clear of the pillar by more than the cable's
/// radius and the profile error.
#[test]
fn sagging_cable_obstacle_is_sound() {
    use funis::constraints::CableObstacle;
    use funis::io::read_robot;
    use funis::robot::CableModel;
    use funis::solver::{Constraint, Verdict};

    let mut robot = read_robot(&common::example("cogiro/robot.toml")).unwrap();
    robot.cable_model = CableModel::Catenary;
    let margin = 0.005;
    let placement = Placement {
        scale: 1.0,
        rotation: [0.0; 3],
        translation: [2.5, 0.0, 0.0],
    };
    let pillar = Arc::new(
        Mesh::from_stl(&common::example("obstacle/pillar.stl"), placement, margin).unwrap(),
    );
    let c = CableObstacle::new(&robot, Arc::clone(&pillar), None);
    // The pillar of pillar.stl (0.5 m × 0.5 m × 4 m) where the job places it.
    let (v, t) = box_mesh([2.25, -0.25, 0.0], [2.75, 0.25, 4.0]);
    let exact = TriMesh::with_flags(
        v.iter().map(|p| Vector::new(p[0], p[1], p[2])).collect(),
        t,
        TriMeshFlags::ORIENTED,
    )
    .unwrap();
    let d = 0.5f64.to_radians();
    let mut boxes = Vec::new();
    for x in [-2.5, -1.5, -0.5, 0.5, 1.5] {
        for y in [-0.8, 0.0, 0.8] {
            for z in [1.2, 1.8] {
                let region = pose_box([x, y, z, 0.0, 0.0, 0.0], [0.02, d]);
                let verdict = c.evaluate(&mut region.clone());
                boxes.push((region, verdict));
            }
        }
    }
    let free = free_boxes(&boxes);
    println!(
        "{} boxes: {} free, {} colliding, {} undetermined",
        boxes.len(),
        free.len(),
        boxes.iter().filter(|(_, v)| *v == Verdict::Outside).count(),
        boxes
            .iter()
            .filter(|(_, v)| *v == Verdict::Undetermined)
            .count()
    );
    assert!(
        free.len() >= 10 && free.len() < boxes.len(),
        "a mix of verdicts is needed"
    );
    let mut closest = f64::INFINITY;
    let skipped = operated_equilibria(
        &robot,
        &free,
        (55, 10_000, 400),
        |region, pose, profiles| {
            for &p in profiles.iter().flatten() {
                let gap = clear_of(&exact, p, 0.002 + margin);
                assert!(gap.is_ok(), "box {region:?} declared free: cable at {p:?} {gap:?} m from the pillar (pose {pose:?})");
                closest = closest.min(gap.unwrap());
            }
        },
    );
    println!("10000 equilibria checked ({skipped} skipped), closest profile point {closest} m");
}

/// An obstacle 1 cm under the middle of a CoGiRo cable's chord: clear of
/// the straight cable, not of the sagging one (its sag there is several
/// centimetres), which must not be declared free.
#[test]
fn sagging_cable_is_not_its_chord() {
    use funis::constraints::CableObstacle;
    use funis::io::read_robot;
    use funis::robot::{inverse_kinematics, CableModel, Geometry};
    use funis::solver::{Constraint, Verdict};

    let straight = read_robot(&common::example("cogiro/robot.toml")).unwrap();
    let pose = [0.0, 0.0, 2.0, 0.0, 0.0, 0.0];
    let ik = inverse_kinematics(&Geometry::nominal(&straight), pose);
    let a = straight.cables[0].exit_point.mid();
    let b = ik.attachment_points[0];
    let mid: [f64; 3] = std::array::from_fn(|k| 0.5 * (a[k] + b[k]));
    let top = mid[2] - 0.01;
    // 1 cm across: the chord (slope ≈ 0.37) drops 2 mm over it.
    let (v, t) = box_mesh(
        [mid[0] - 0.005, mid[1] - 0.005, top - 0.1],
        [mid[0] + 0.005, mid[1] + 0.005, top],
    );
    let cube = mesh("cube", &v, &t, 0.001);
    let region = || -> Vec<Interval> { pose.iter().map(|&x| Interval::point(x)).collect() };
    let c = CableObstacle::new(&straight, Arc::clone(&cube), None);
    assert_eq!(c.evaluate(&mut region()), Verdict::Inside);
    let mut sagging = straight.clone();
    sagging.cable_model = CableModel::Catenary;
    let c = CableObstacle::new(&sagging, cube, None);
    assert_ne!(c.evaluate(&mut region()), Verdict::Inside);
}

/// thesis6 as designed (no tolerances, a single axial stiffness, tensions
/// up to 2 kN), its cables sagging (catenary).
fn thesis6_as_designed() -> funis::robot::Robot {
    use funis::interval::IVec3;
    use funis::robot::CableModel;
    let mut robot = funis::io::read_robot(&common::example("thesis6/robot.toml")).unwrap();
    robot.cable_model = CableModel::Catenary;
    for c in &mut robot.cables {
        c.exit_point = IVec3(c.exit_point.0.map(|x| Interval::point(x.mid())));
        c.platform_point = IVec3(c.platform_point.0.map(|x| Interval::point(x.mid())));
        c.axial_stiffness = c.axial_stiffness.map(|k| Interval::point(k.mid()));
        c.tension_max = Some(Interval::point(2000.0));
    }
    robot
}

/// thesis6 as designed (one weak configuration): 1 cm cubes along a cable, 1–10 cm from its chord on the
/// side it sags to. Every cube declared clear is clear of the exact
/// equilibrium's cable by more than its radius and the margin; and the
/// sections (thesis Algo. 4.8b) prove cubes clear inside the cylinder of the
/// cable's largest sag, which alone cannot.
#[test]
fn sagging_cable_sections_are_sound_and_useful() {
    use funis::cable::inverse_geometrico_static;
    use funis::constraints::CableObstacle;
    use funis::robot::{inverse_kinematics, Geometry};
    use funis::solver::{Constraint, Verdict};

    let robot = thesis6_as_designed();
    let pose = [-1.128, 0.046, -21.998, 0.011, 0.126, -0.003];
    let ik = inverse_kinematics(&Geometry::nominal(&robot), pose);
    let a = robot.cables[0].exit_point.mid();
    let b = ik.attachment_points[0];
    let d: [f64; 3] = std::array::from_fn(|k| b[k] - a[k]);
    let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let unit = d.map(|x| x / norm(d));
    // The side the cable sags to: −z, less its component along the chord.
    let down = [
        unit[2] * unit[0],
        unit[2] * unit[1],
        unit[2] * unit[2] - 1.0,
    ];
    let n = down.map(|x| x / norm(down));
    let state = inverse_geometrico_static(&robot, pose, [0.0; 6]).unwrap();
    let e = state.cables[0].horizontal_direction;
    let profile = state.cables[0].catenary.profile(4000);
    let sag = state.cables[0].catenary.max_sag(0.0, 1.0);
    let (mut clear, mut by_sections) = (0, 0);
    for t in [0.03, 0.1, 0.3, 0.5, 0.7, 0.9, 0.97] {
        for offset in [0.01, 0.02, 0.03, 0.045, 0.06, 0.08, 0.1] {
            let centre: [f64; 3] = std::array::from_fn(|k| a[k] + t * d[k] + offset * n[k]);
            let (v, tri) = box_mesh(centre.map(|x| x - 0.005), centre.map(|x| x + 0.005));
            let cube = mesh("cube", &v, &tri, 0.001);
            let c = CableObstacle::new(&robot, cube, None);
            let mut region: Vec<Interval> = pose.iter().map(|&x| Interval::point(x)).collect();
            if c.evaluate(&mut region) != Verdict::Inside {
                continue;
            }
            let exact = TriMesh::with_flags(
                v.iter().map(|p| Vector::new(p[0], p[1], p[2])).collect(),
                tri,
                TriMeshFlags::ORIENTED,
            )
            .unwrap();
            let closest = profile
                .iter()
                .map(|[x, z]| {
                    let p = Vector::new(a[0] + x * e[0], a[1] + x * e[1], a[2] + z);
                    exact.distance_to_point(&Pose::identity(), p, true)
                })
                .fold(f64::INFINITY, f64::min);
            assert!(
                closest > 0.002 + 0.001,
                "cube at t = {t}, {offset} m from the chord declared clear; the cable passes {closest} m from it"
            );
            clear += 1;
            by_sections += usize::from(offset + 0.005 < sag);
        }
    }
    println!(
        "largest sag {sag} m: {clear} of 49 cubes proven clear, {by_sections} inside its cylinder"
    );
    assert!(
        by_sections >= 5,
        "the sections should prove cubes inside the cylinder clear"
    );
}

/// The smallest distance between two polylines (parry's segment distance,
/// pruned by the bounding boxes of runs of 16 segments).
fn polyline_distance(p: &[[f64; 3]], q: &[[f64; 3]]) -> f64 {
    use parry3d_f64::query::details::distance_segment_segment;
    use parry3d_f64::shape::Segment;
    let runs = |v: &[[f64; 3]]| -> Vec<(usize, [f64; 3], [f64; 3])> {
        (0..v.len() - 1)
            .step_by(16)
            .map(|k| {
                let end = (k + 16).min(v.len() - 1);
                let (mut lo, mut hi) = (v[k], v[k]);
                for x in &v[k..=end] {
                    for d in 0..3 {
                        lo[d] = lo[d].min(x[d]);
                        hi[d] = hi[d].max(x[d]);
                    }
                }
                (k, lo, hi)
            })
            .collect()
    };
    let (rp, rq) = (runs(p), runs(q));
    let segment = |v: &[[f64; 3]], k: usize| {
        Segment::new(
            Vector::new(v[k][0], v[k][1], v[k][2]),
            Vector::new(v[k + 1][0], v[k + 1][1], v[k + 1][2]),
        )
    };
    // The runs' pairs, closest bounding boxes first.
    let mut pairs: Vec<(f64, usize, usize)> = rp
        .iter()
        .flat_map(|&(i, lo_i, hi_i)| {
            rq.iter().map(move |&(j, lo_j, hi_j)| {
                let gap = (0..3)
                    .map(|d| (lo_i[d] - hi_j[d]).max(lo_j[d] - hi_i[d]).max(0.0))
                    .fold(0.0f64, |s, g| s + g * g)
                    .sqrt();
                (gap, i, j)
            })
        })
        .collect();
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
    let id = Pose::identity();
    let mut best = f64::INFINITY;
    for (gap, i, j) in pairs {
        if gap >= best {
            break;
        }
        for a in i..(i + 16).min(p.len() - 1) {
            for b in j..(j + 16).min(q.len() - 1) {
                best = best.min(distance_segment_segment(
                    &id,
                    &segment(p, a),
                    &segment(q, b),
                ));
            }
        }
    }
    best
}

/// CoGiRo's cables sagging (catenary) while it turns about the vertical
/// (the region of `examples/cogiro/cable_cable.toml`): in each pose box
/// declared free, exact elastic-catenary equilibria (drawn in the box,
/// operated within the tension limits) keep every two tested cables
/// farther apart than the sum of their radii.
#[test]
fn sagging_cable_cable_is_sound() {
    use funis::constraints::CableCable;
    use funis::io::read_robot;
    use funis::robot::CableModel;
    use funis::solver::Constraint;

    let mut robot = read_robot(&common::example("cogiro/robot.toml")).unwrap();
    robot.cable_model = CableModel::Catenary;
    let c = CableCable::new(&robot, None);
    let d = 0.25f64.to_radians();
    let mut boxes = Vec::new();
    for yaw in [-30.0f64, -27.0, -24.0, -20.0, -10.0, 0.0] {
        for pitch in [-10.0f64, 0.0] {
            let centre = [0.5, -0.5, 2.8, 0.0, pitch.to_radians(), yaw.to_radians()];
            let region = pose_box(centre, [0.01, d]);
            let verdict = c.evaluate(&mut region.clone());
            println!(
                "yaw {yaw} pitch {pitch}: {verdict:?} {:?}",
                c.culprit(&region)
            );
            boxes.push((region, verdict));
        }
    }
    let free = free_boxes(&boxes);
    // The first-level cylinders alone (no sections) prove 4 of them.
    assert!(
        free.len() >= 8 && free.len() < boxes.len(),
        "the sections should prove more boxes free, and not all"
    );
    let mut closest = f64::INFINITY;
    let skipped = operated_equilibria(&robot, &free, (57, 10_000, 400), |_, pose, profiles| {
        for &(i, j) in c.pairs() {
            let gap = polyline_distance(&profiles[i], &profiles[j]);
            closest = closest.min(gap);
            assert!(
                gap > 0.004 - 1e-5,
                "cables {} and {} {gap} m apart at {pose:?}, in a box declared free",
                i + 1,
                j + 1
            );
        }
    });
    println!("10000 equilibria checked ({skipped} skipped), closest pair {closest} m");
}

/// thesis6 as designed, its cables sagging (one weak configuration,
/// tensions up to 2 kN), against its own 1 m cube platform (cables 3 and 4
/// leave its bottom edges and rise along its sides): in each pose box
/// declared free, the exact equilibria (drawn in the box) have every point
/// of every cable beyond its first `clearance` metres from B clear of the
/// cube by more than its radius and the margin.
#[test]
fn sagging_cable_platform_is_sound() {
    use funis::constraints::CablePlatform;
    use funis::interval::rotation_matrix_f64;
    use funis::solver::{Constraint, Verdict};

    let robot = thesis6_as_designed();
    let (v, t) = box_mesh([-0.5, -0.5, -1.0], [0.5, 0.5, 0.0]);
    let margin = 0.001;
    let cube = mesh("cube", &v, &t, margin);
    let clearance = 0.02;
    let c = CablePlatform::new(&robot, cube, None, clearance);
    let d = 0.05f64.to_radians();
    let mut boxes = Vec::new();
    for x in [-0.05, 0.0, 0.05] {
        for roll in [-0.5f64, 0.0, 0.5] {
            let centre = [
                -1.128 + x,
                0.046,
                -21.998,
                0.011 + roll.to_radians(),
                0.126,
                -0.003,
            ];
            let region = pose_box(centre, [0.002, d]);
            let verdict = c.evaluate(&mut region.clone());
            println!("x {x} roll {roll}: {verdict:?} {:?}", c.culprit(&region));
            boxes.push((region, verdict));
        }
    }
    let free = free_boxes(&boxes);
    // The first-level cylinders alone (no sections) prove none of them.
    assert_eq!(
        free.len(),
        boxes.len(),
        "the sections should prove every box free"
    );
    let cube_mesh = TriMesh::with_flags(
        v.iter().map(|p| Vector::new(p[0], p[1], p[2])).collect(),
        t,
        TriMeshFlags::ORIENTED,
    )
    .unwrap();
    let mut closest = f64::INFINITY;
    let skipped = operated_equilibria(
        &robot,
        &free,
        (58, 10_000, 2000),
        |region, pose, profiles| {
            let r = rotation_matrix_f64([pose[3], pose[4], pose[5]]);
            for world in profiles {
                // In the platform frame: Rᵀ(P − Q).
                let profile: Vec<[f64; 3]> = world
                    .iter()
                    .map(|p| {
                        let rel = [p[0] - pose[0], p[1] - pose[1], p[2] - pose[2]];
                        std::array::from_fn(|j| (0..3).map(|i| r[i][j] * rel[i]).sum())
                    })
                    .collect();
                // Arc length from B, along the polyline (which is shorter).
                let mut arc = 0.0;
                for k in (0..profile.len() - 1).rev() {
                    let (p, q) = (profile[k], profile[k + 1]);
                    arc += (0..3).map(|i| (p[i] - q[i]).powi(2)).sum::<f64>().sqrt();
                    if arc <= clearance {
                        continue;
                    }
                    let gap = clear_of(&cube_mesh, p, 0.002 + margin);
                    assert!(gap.is_ok(), "box {region:?} declared free: cable at {p:?} (platform frame) {gap:?} m from the platform (pose {pose:?})");
                    closest = closest.min(gap.unwrap());
                }
            }
        },
    );
    println!("10000 equilibria checked ({skipped} skipped), closest profile point {closest} m");
    // A platform 0.1 m wider along y: cables 3 and 4 leave its bottom face
    // and rise through it.
    let (v, t) = box_mesh([-0.5, -0.6, -1.0], [0.5, 0.6, 0.0]);
    let wide = CablePlatform::new(&robot, mesh("wide", &v, &t, margin), None, clearance);
    for (region, _) in &boxes {
        assert_ne!(wide.evaluate(&mut region.clone()), Verdict::Inside);
    }
}
