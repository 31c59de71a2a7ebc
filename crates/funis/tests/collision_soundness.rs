//! Interference pavings checked by sampling (issue 5, item 5), with meshes
//! of several shells (issue 12): in boxes declared collision-free, sampled
//! poses are checked by an independent float model (parry's distances to
//! each shell's surface, parry's pseudo-normal containment in each shell,
//! the solid being their union); in boxes declared colliding, every sampled
//! pose collides. Sagging cables are checked in `sagging_soundness.rs`.

mod common;

use common::meshes::{bumpy_sphere, shells_mesh, shifted, Part, Solid};
use common::{complete_paving, paving_sample, to_world, Rng};
use funis::collision::box_mesh;
use funis::constraints::PlatformObstacle;
use funis::interval::{Interval, IntervalBox};
use funis::solver::{Constraint, Verdict};
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::shape::Segment;

/// A segment between two float points.
fn segment(a: [f64; 3], b: [f64; 3]) -> Segment {
    Segment::new(Vector::new(a[0], a[1], a[2]), Vector::new(b[0], b[1], b[2]))
}

/// A bumpy sphere of radius 1 with a box overlapping its surface (listed
/// first) and a 2 cm cube on its own, as one obstacle; a 0.3 m cube
/// platform with a counterweight 1.5 m above it (a separate shell, listed
/// first). The paving meets a platform that swallows the small cube, and a
/// platform inside the sphere while its counterweight is out: each a shell
/// that the first vertex of its mesh misses.
#[test]
fn platform_obstacle_paving_is_sound() {
    let obstacle_parts: Vec<Part> = vec![
        box_mesh([0.85, 0.05, -0.1], [1.3, 0.25, 0.1]),
        bumpy_sphere(1.0, 12),
        box_mesh([-1.46, -0.01, -0.01], [-1.44, 0.01, 0.01]),
    ];
    let platform_parts: Vec<Part> = vec![
        box_mesh([-0.015, -0.015, 1.485], [0.015, 0.015, 1.515]),
        box_mesh([-0.15; 3], [0.15; 3]),
    ];
    let obstacle = shells_mesh("obstacle", &obstacle_parts, 0.002);
    let platform = shells_mesh("platform", &platform_parts, 0.002);
    assert_eq!((obstacle.shells.len(), platform.shells.len()), (3, 2));
    let c = PlatformObstacle::new(platform, obstacle);
    let d = 20f64.to_radians();
    let region = IntervalBox::new(vec![
        Interval::new(-1.6, 1.6),
        Interval::new(-0.2, 0.2),
        Interval::new(-0.2, 0.2),
        Interval::new(-d, d),
        Interval::new(-d, d),
        Interval::new(-d, d),
    ]);
    let paving = complete_paving(&c, region, vec![0.1, 0.1, 0.1, 0.2, 0.2, 0.2]);
    println!("{:?}", paving.counts());
    let exact = Solid::at_rest(&obstacle_parts);
    let mut rng = Rng(51);
    let mut colliding = 0;
    for k in 0..10_000 {
        let (b, p, inside) = paving_sample(&paving, k, &mut rng);
        let placed = Solid::new(&platform_parts, |v| to_world(&p, &[v])[0]);
        let collides = placed.meets(&exact);
        if inside {
            let gap = placed.gap(&exact);
            assert!(
                !collides && gap > 0.003,
                "box {b:?} declared free collides at {p:?} (gap {gap})"
            );
        } else {
            colliding += usize::from(collides);
        }
    }
    assert_eq!(
        colliding, 5_000,
        "every sampled pose of a colliding box collides"
    );
}

/// Cable/obstacle pavings checked by sampling: CoGiRo's cables (radius 2 mm)
/// against a bumpy sphere next to the platform, with a box overlapping it
/// on the platform's side (listed first). In boxes declared free, 10⁴
/// sampled poses have every cable segment farther than its radius plus the
/// margins from each shell (parry's segment–mesh distance) and its ends
/// outside them; in boxes declared colliding, a cable touches or ends inside.
#[test]
fn cable_obstacle_paving_is_sound() {
    use funis::constraints::CableObstacle;
    use funis::io::read_robot;
    use funis::robot::{inverse_kinematics, Geometry};

    let robot = read_robot(&common::example("cogiro/robot.toml")).unwrap();
    let centre = [1.3, 0.0, 2.3];
    let parts: Vec<Part> = vec![
        box_mesh([0.7, -0.15, 2.5], [1.0, 0.15, 2.9]),
        shifted(bumpy_sphere(0.5, 10), centre),
    ];
    let margin = 0.001;
    let obstacle = shells_mesh("sphere and box", &parts, margin);
    let c = CableObstacle::new(&robot, obstacle, None);
    let d = 1f64.to_radians();
    let region = IntervalBox::new(vec![
        Interval::new(-0.6, 1.4),
        Interval::new(-0.6, 0.6),
        Interval::new(1.5, 2.7),
        Interval::new(-d, d),
        Interval::point(0.0),
        Interval::point(0.0),
    ]);
    let paving = complete_paving(&c, region, vec![0.05, 0.05, 0.05, 0.05, 0.05, 0.05]);
    println!("{:?}", paving.counts());
    let exact = Solid::at_rest(&parts);
    let geometry = Geometry::nominal(&robot);
    let id = Pose::identity();
    let mut rng = Rng(52);
    let mut colliding = 0;
    let (mut cleared, mut widest) = (0, 0.0f64);
    for k in 0..10_000 {
        let (b, p, inside) = paving_sample(&paving, k, &mut rng);
        let ik = inverse_kinematics(&geometry, p);
        let mut hits = false;
        let mut closest = f64::INFINITY;
        for (a, bw) in geometry.exit_points.iter().zip(&ik.attachment_points) {
            let gap = exact.surface_distance(&id, &segment(*a, *bw));
            closest = closest.min(gap);
            hits |= gap <= 0.002 || exact.contains(*a) || exact.contains(*bw);
        }
        if inside {
            // The box's guaranteed clearance holds too (issue 14, item 3).
            let clearance = c.margin(&b.0).unwrap();
            assert!(
                !hits && closest > 0.002 + margin + clearance,
                "box {b:?} declared free has a cable within {clearance} m of the obstacle's margin at {p:?} (gap {closest})"
            );
            cleared += usize::from(clearance > 0.0);
            widest = widest.max(clearance);
        } else {
            colliding += usize::from(hits);
        }
    }
    assert_eq!(
        colliding, 5_000,
        "every sampled pose of a colliding box collides"
    );
    println!("clearance > 0 in {cleared} of 5000 free samples, up to {widest} m");
    assert!(cleared > 4_500, "free boxes report a positive clearance");
}

/// The far-obstacle tests (issue 16: decided by bounding boxes, with no
/// rotation): random pose boxes at every orientation (±π on every angle)
/// around a small obstacle, platform and cables; where either constraint says
/// free, sampled poses are checked by the float model as above. Some boxes
/// are decided by the far test, some by the full one, some not at all.
#[test]
fn far_obstacles_are_decided_soundly_at_any_orientation() {
    use funis::constraints::CableObstacle;
    use funis::io::read_robot;
    use funis::robot::{inverse_kinematics, Geometry};

    let obstacle_parts: Vec<Part> = vec![box_mesh([0.9, -0.1, -0.4], [1.1, 0.1, -0.2])];
    // A bar: turned at random, it often reaches most of its half-length.
    let platform_parts: Vec<Part> = vec![box_mesh([-0.3, -0.02, -0.02], [0.3, 0.02, 0.02])];
    let obstacle = shells_mesh("obstacle", &obstacle_parts, 0.002);
    let platform = shells_mesh("platform", &platform_parts, 0.002);
    let robot = read_robot(&common::example("cogiro/robot.toml")).unwrap();
    let platform_c = PlatformObstacle::new(platform, obstacle.clone());
    let cable_c = CableObstacle::new(&robot, obstacle, None);
    let exact = Solid::at_rest(&obstacle_parts);
    let geometry = Geometry::nominal(&robot);
    let id = Pose::identity();
    let mut rng = Rng(53);
    let pi = std::f64::consts::PI;
    let (mut free_platform, mut free_cables) = (0, 0);
    for _ in 0..400 {
        // Positions within a metre of the obstacle, some boxes narrow (the
        // orientation alone decides what the platform reaches), some wide.
        let centre = [
            rng.in_interval(Interval::new(-0.2, 2.2)),
            rng.in_interval(Interval::new(-1.2, 1.2)),
            rng.in_interval(Interval::new(-1.5, 2.5)),
        ];
        let half = if rng.next_f64() < 0.5 {
            0.01
        } else {
            rng.next_f64() * 0.5
        };
        let mut region: Vec<Interval> = centre
            .iter()
            .map(|&c| Interval::new(c - half, c + half))
            .collect();
        region.extend([Interval::new(-pi, pi); 3]);
        let platform_free = platform_c.evaluate(&mut region.clone()) == Verdict::Inside;
        let cables_free = cable_c.evaluate(&mut region.clone()) == Verdict::Inside;
        free_platform += usize::from(platform_free);
        free_cables += usize::from(cables_free);
        for _ in 0..100 {
            let b = IntervalBox::new(region.clone());
            let p: [f64; 6] = std::array::from_fn(|i| rng.in_box(&b)[i]);
            if platform_free {
                let placed = Solid::new(&platform_parts, |v| to_world(&p, &[v])[0]);
                assert!(
                    !placed.meets(&exact) && placed.gap(&exact) > 0.004,
                    "platform at {p:?}"
                );
            }
            if cables_free {
                let ik = inverse_kinematics(&geometry, p);
                for (a, bw) in geometry.exit_points.iter().zip(&ik.attachment_points) {
                    let gap = exact.surface_distance(&id, &segment(*a, *bw));
                    assert!(gap > 0.002 + 0.002 && !exact.contains(*a), "cable at {p:?}");
                }
            }
        }
    }
    println!("free: platform {free_platform}, cables {free_cables} of 400 boxes");
    assert!(
        free_platform > 100 && free_cables > 20,
        "{free_platform}, {free_cables}"
    );
}

/// Two pairs of cables that cross (1–2 in the xz plane, 3–4 in the yz plane)
/// a few centimetres apart, with tolerances on every point.
const CROSSING_ROBOT: &str = r#"
name = "crossing"
[platform]
mass = 1.0
[cable_defaults]
exit_point_tolerance = 0.001
platform_point_tolerance = 0.0005
diameter = 0.01
length_min = 0.1
length_max = 5.0
[[cable]]
exit_point = [-2.0, -0.1, 2.0]
platform_point = [0.3, 0.0, 0.0]
[[cable]]
exit_point = [2.0, 0.1, 2.0]
platform_point = [-0.3, 0.0, 0.0]
[[cable]]
exit_point = [0.1, -2.0, 2.0]
platform_point = [0.0, 0.3, 0.2]
[[cable]]
exit_point = [-0.1, 2.0, 2.0]
platform_point = [0.0, -0.3, 0.2]
"#;

#[test]
fn cable_cable_paving_is_sound() {
    use funis::constraints::CableCable;
    use funis::io::{parse_robot, Document};
    use parry3d_f64::query::details::distance_segment_segment;

    let doc = Document::from_text(std::path::Path::new("crossing.toml"), CROSSING_ROBOT);
    let robot = parse_robot(&doc).unwrap();
    let c = CableCable::new(&robot, None);
    assert_eq!(c.pairs().len(), 6);
    let d = 6f64.to_radians();
    let region = IntervalBox::new(vec![
        Interval::new(-0.2, 0.2),
        Interval::new(-0.2, 0.2),
        Interval::new(0.0, 0.5),
        Interval::point(0.0),
        Interval::point(0.0),
        Interval::new(-d, d),
    ]);
    let paving = complete_paving(&c, region, vec![0.1, 0.1, 0.1, 0.01, 0.01, 0.002]);
    println!("{:?}", paving.counts());
    let id = Pose::identity();
    let mut rng = Rng(53);
    let (mut colliding, mut closest_free) = (0, f64::INFINITY);
    for k in 0..20_000 {
        let (b, p, inside) = paving_sample(&paving, k, &mut rng);
        let sampled = common::sample_robot(&robot, &mut rng);
        let attachments: Vec<[f64; 3]> = sampled.cables.iter().map(|c| c.1).collect();
        let world = to_world(&p, &attachments);
        let cable = |i: usize| segment(sampled.cables[i].0, world[i]);
        let gap = c
            .pairs()
            .iter()
            .map(|&(i, j)| distance_segment_segment(&id, &cable(i), &cable(j)))
            .fold(f64::INFINITY, f64::min);
        if inside {
            assert!(
                gap > 0.01,
                "box {b:?} declared free has two cables {gap} m apart at {p:?}"
            );
            closest_free = closest_free.min(gap);
        } else {
            colliding += usize::from(gap <= 0.01);
        }
    }
    println!("closest pair in free boxes: {closest_free} m");
    assert_eq!(
        colliding, 10_000,
        "every sampled pose of a colliding box collides"
    );
}

/// Four cables leaving the top face of a 0.4 m cube platform (cable 1 and 3
/// along its diagonal), with tolerances on every point.
const CUBE_ROBOT: &str = r#"
name = "cube"
[platform]
mass = 1.0
[cable_defaults]
exit_point_tolerance = 0.005
platform_point_tolerance = 0.001
diameter = 0.004
length_min = 0.1
length_max = 9.0
[[cable]]
exit_point = [-2.0, -2.0, 3.0]
platform_point = [-0.1, -0.1, 0.2]
[[cable]]
exit_point = [2.0, -2.0, 3.0]
platform_point = [0.1, -0.1, 0.2]
[[cable]]
exit_point = [2.0, 2.0, 3.0]
platform_point = [0.1, 0.1, 0.2]
[[cable]]
exit_point = [-2.0, 2.0, 3.0]
platform_point = [-0.1, 0.1, 0.2]
"#;

/// The cube platform with a handle overlapping its top face (a second
/// shell, listed first) between the cables.
#[test]
fn cable_platform_paving_is_sound() {
    use funis::constraints::CablePlatform;
    use funis::interval::rotation_matrix_f64;
    use funis::io::{parse_robot, Document};

    let robot = parse_robot(&Document::from_text(
        std::path::Path::new("cube.toml"),
        CUBE_ROBOT,
    ))
    .unwrap();
    let parts: Vec<Part> = vec![
        box_mesh([-0.05, -0.3, 0.1], [0.05, 0.3, 0.25]),
        box_mesh([-0.2; 3], [0.2; 3]),
    ];
    let margin = 0.001;
    let platform = shells_mesh("cube and handle", &parts, margin);
    let clearance = 0.01;
    let c = CablePlatform::new(&robot, platform, None, clearance);
    let d = 1f64.to_radians();
    let region = IntervalBox::new(vec![
        Interval::new(-0.2, 0.2),
        Interval::new(-0.2, 0.2),
        Interval::new(0.0, 0.5),
        Interval::new(-80.0 * d, 80.0 * d),
        Interval::new(-5.0 * d, 5.0 * d),
        Interval::new(-5.0 * d, 5.0 * d),
    ]);
    let paving = complete_paving(&c, region, vec![0.2, 0.2, 0.25, 0.02, 0.05, 0.05]);
    println!("{:?}", paving.counts());
    let exact = Solid::at_rest(&parts);
    let id = Pose::identity();
    let mut rng = Rng(54);
    let mut colliding = 0;
    for k in 0..20_000 {
        let (b, p, inside) = paving_sample(&paving, k, &mut rng);
        let sampled = common::sample_robot(&robot, &mut rng);
        let r = rotation_matrix_f64([p[3], p[4], p[5]]);
        let mut hits = false;
        let mut closest = f64::INFINITY;
        for (a, b_local, _, _) in &sampled.cables {
            // The exit point in the platform frame, Rᵀ(A − Q), and the
            // first point tested, `clearance` from the attachment point.
            let rel = [0, 1, 2].map(|i| a[i] - p[i]);
            let a_local: [f64; 3] = std::array::from_fn(|j| (0..3).map(|i| r[i][j] * rel[i]).sum());
            let chord = [0, 1, 2].map(|i| a_local[i] - b_local[i]);
            let length = chord.iter().map(|x| x * x).sum::<f64>().sqrt();
            let start = [0, 1, 2].map(|i| b_local[i] + clearance * chord[i] / length);
            let gap = exact.surface_distance(&id, &segment(start, a_local));
            closest = closest.min(gap);
            hits |= gap <= 0.002 || exact.contains(start);
        }
        if inside {
            assert!(
                !hits && closest > 0.002 + margin,
                "box {b:?} declared free has a cable touching the platform at {p:?} (gap {closest})"
            );
        } else {
            colliding += usize::from(hits);
        }
    }
    assert_eq!(
        colliding, 10_000,
        "every sampled pose of a colliding box collides"
    );
}

/// The design checks (thesis 4.2.5) checked by sampling: 1000 random
/// required-workspace boxes around an obstacle of three shells (a bumpy
/// sphere, a box mostly inside it, a 5 cm cube on its own). In every box
/// declared apart from it, 10⁴ sampled points (over all of them) lie
/// outside every shell, farther than the margin from its surface; every box
/// declared to meet it holds a point inside it (the centre inside a shell,
/// or the box crossing a shell's surface).
#[test]
fn design_checks_are_sound() {
    use funis::collision::{design_clashes, Contact, DesignCheck};
    use funis::interval::IVec3;
    use funis::io::{parse_robot, Document};
    use parry3d_f64::shape::Cuboid;

    let robot = parse_robot(&Document::from_text(
        std::path::Path::new("far.toml"),
        "[platform]\nmass = 1.0\n[[cable]]\nexit_point = [9.0, 9.0, 9.0]\nplatform_point = [0.0, 0.0, 0.0]\nlength_min = 0.1\nlength_max = 30.0\n",
    ))
    .unwrap();
    let parts: Vec<Part> = vec![
        box_mesh([-1.5, -0.5, -0.5], [-0.2, 0.5, 0.5]),
        bumpy_sphere(1.0, 12),
        box_mesh([1.3, 1.3, 1.3], [1.35, 1.35, 1.35]),
    ];
    let margin = 0.002;
    let obstacle = shells_mesh("three shells", &parts, margin);
    let exact = Solid::at_rest(&parts);
    let mut rng = Rng(59);
    let (mut apart, mut meets, mut undetermined) = (Vec::new(), 0, 0);
    for _ in 0..1000 {
        let centre: [f64; 3] = std::array::from_fn(|_| -1.6 + 3.2 * rng.next_f64());
        let half: [f64; 3] = std::array::from_fn(|_| 0.01 + 0.2 * rng.next_f64());
        let positions = IVec3(std::array::from_fn(|k| {
            Interval::new(centre[k] - half[k], centre[k] + half[k])
        }));
        let contact = design_clashes(&robot, &positions, &[(0, &obstacle)])
            .iter()
            .find(|c| c.kind == DesignCheck::ObstacleWorkspace)
            .map_or(Contact::Apart, |c| c.contact);
        match contact {
            Contact::Apart => apart.push(positions),
            Contact::Meets => {
                meets += 1;
                let cuboid = Cuboid::new(Vector::new(half[0], half[1], half[2]));
                let at = Pose::translation(centre[0], centre[1], centre[2]);
                let inside = exact.contains(centre) || exact.surface_distance(&at, &cuboid) <= 0.0;
                assert!(
                    inside,
                    "box {positions:?} declared to meet the obstacle holds no point of it"
                );
            }
            Contact::Undetermined => undetermined += 1,
        }
    }
    println!(
        "{} apart, {meets} meet, {undetermined} undetermined",
        apart.len()
    );
    assert!(
        apart.len() > 50 && meets > 50,
        "a mix of verdicts is needed"
    );
    let mut closest = f64::INFINITY;
    for _ in 0..10_000 {
        let b = &apart[rng.index(apart.len())];
        let p: [f64; 3] = std::array::from_fn(|k| rng.in_interval(b[k]));
        let gap = exact.distance_to_point(p);
        closest = closest.min(gap);
        assert!(
            !exact.contains(p) && gap > margin,
            "box {b:?} declared apart: {p:?} is {gap} m from the obstacle"
        );
    }
    println!("closest sampled point of a box declared apart: {closest} m");
}

/// `Mesh::contains` (the exact winding number over the facets its ray's
/// segment meets) against parry's pseudo-normal containment in each shell
/// of a non-convex mesh of four shells — a bumpy sphere, a box overlapping
/// it, a small sphere nested in it (its cavity filled) and a separate box:
/// 10 000 random points, none left undecided, all agreeing.
#[test]
fn containment_agrees_with_parry() {
    let parts: Vec<Part> = vec![
        bumpy_sphere(1.0, 12),
        box_mesh([0.5, -0.2, -0.2], [1.4, 0.2, 0.2]),
        bumpy_sphere(0.3, 6),
        box_mesh([-1.4, -1.4, -1.4], [-1.0, -1.0, -1.0]),
    ];
    let ours = shells_mesh("four shells", &parts, 0.0);
    let exact = Solid::at_rest(&parts);
    let mut rng = Rng(60);
    let mut inside = 0;
    for _ in 0..10_000 {
        let p: [f64; 3] = std::array::from_fn(|_| -1.4 + 2.8 * rng.next_f64());
        let theirs = exact.contains(p);
        assert_eq!(ours.contains(p), Some(theirs), "at {p:?}");
        inside += usize::from(theirs);
    }
    println!("{inside} of 10 000 points inside");
    assert!(inside > 1000 && inside < 9000);
}
