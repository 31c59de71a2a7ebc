//! Criterion benches of the platform/obstacle interference test with the
//! real meshes (the dog skin of dm-control as obstacle, 33 900 facets; the
//! solo12 base as platform, 5 472 facets), after the thesis's evaluation
//! (SPEC 5.5): 3 375 pose boxes per case — centre offsets of −1, −0.5, 0,
//! 0.5, 1 m on each axis and −10°, 0°, 10° on each angle — for a small
//! (10 mm, 2°) and a large (0.5 m, 10°) box, the obstacle far (+10 m in x)
//! or near (0.5 m from the platform at the central pose). Needs
//! `FUNIS_TEST_MESHES` (the site-packages holding the wheels; `make bench`
//! sets it). Besides the timings it writes the share of decisive boxes to
//! `target/criterion/collision_decisive.json`. The cable/obstacle test runs
//! on the thesis's 6-cable robot around its U0 with the same offsets.

use criterion::{criterion_group, criterion_main, Criterion};
use funis::collision::{Mesh, Placement};
use funis::constraints::PlatformObstacle;
use funis::interval::Interval;
use funis::solver::{Constraint, Verdict};
use std::hint::black_box;
use std::path::PathBuf;
use std::sync::Arc;

fn boxes(half: [f64; 6]) -> Vec<Vec<Interval>> {
    boxes_around([0.0; 6], half)
}

fn boxes_around(origin: [f64; 6], half: [f64; 6]) -> Vec<Vec<Interval>> {
    let offsets = [-1.0, -0.5, 0.0, 0.5, 1.0];
    let angles = [-10f64.to_radians(), 0.0, 10f64.to_radians()];
    let mut out = Vec::with_capacity(3375);
    for x in offsets {
        for y in offsets {
            for z in offsets {
                for a in angles {
                    for b in angles {
                        for c in angles {
                            let centre: [f64; 6] =
                                std::array::from_fn(|k| origin[k] + [x, y, z, a, b, c][k]);
                            out.push(
                                (0..6)
                                    .map(|k| {
                                        Interval::new(centre[k] - half[k], centre[k] + half[k])
                                    })
                                    .collect(),
                            );
                        }
                    }
                }
            }
        }
    }
    out
}

fn collision(c: &mut Criterion) {
    let Ok(base) = std::env::var("FUNIS_TEST_MESHES") else {
        eprintln!("FUNIS_TEST_MESHES is not set: collision benches skipped (make bench sets it)");
        return;
    };
    let base = PathBuf::from(base);
    let dog_file = base.join("dm_control/suite/dog_assets/SKINbody.stl");
    // Thesis table 4.3: the trees' construction (here reading the STL,
    // validating the mesh and building its tree).
    let solo_file = base.join(
        "cmeel.prefix/share/example-robot-data/robots/solo_description/meshes/stl/solo12/solo_12_base.stl",
    );
    for (name, file) in [("dog", &dog_file), ("solo12", &solo_file)] {
        c.bench_function(&format!("collision/mesh_build_{name}"), |b| {
            b.iter(|| Mesh::from_stl(file, Placement::default(), 0.001).unwrap());
        });
    }
    let solo = Arc::new(Mesh::from_stl(&solo_file, Placement::default(), 0.001).unwrap());
    let probe = Mesh::from_stl(&dog_file, Placement::default(), 0.001).unwrap();
    let root = probe.tree().root_aabb();
    let solo_root = solo.tree().root_aabb();
    // Near: the dog's nearest face 0.5 m beyond the platform's box along x.
    let near_shift = solo_root.maxs[0] + 0.5 - root.mins[0];
    let centre = |axis: usize| -0.5 * (root.mins[axis] + root.maxs[axis]);
    let mut decisive = serde_json::Map::new();
    for (obstacle_name, shift) in [("far", 10.0 - root.mins[0]), ("near", near_shift)] {
        let dog = dog_at(&dog_file, [shift, centre(1), centre(2)]);
        let constraint = PlatformObstacle::new(Arc::clone(&solo), dog);
        for (domain, half) in DOMAINS {
            let key = format!("{domain}_{obstacle_name}");
            let cases = boxes(half);
            let bench = format!("collision/platform_obstacle_{key}_3375");
            run_cases(c, &constraint, &cases, &bench, &key, &mut decisive);
        }
    }
    cable_obstacle(c, &dog_file, &mut decisive);
    cable_cable(c, &mut decisive);
    cable_platform(c, &solo, &mut decisive);
    let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/criterion");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(
        out.join("collision_decisive.json"),
        serde_json::Value::Object(decisive).to_string(),
    )
    .unwrap();
}

/// The dog mesh translated by `translation` (m), 1 mm profile error.
fn dog_at(dog_file: &std::path::Path, translation: [f64; 3]) -> Arc<Mesh> {
    let placement = Placement {
        scale: 1.0,
        rotation: [0.0; 3],
        translation,
    };
    Arc::new(Mesh::from_stl(dog_file, placement, 0.001).unwrap())
}

/// Records the share of decisive boxes of `cases` under `key` and times
/// their evaluation as the bench `bench`.
fn run_cases(
    c: &mut Criterion,
    constraint: &dyn Constraint,
    cases: &[Vec<Interval>],
    bench: &str,
    key: &str,
    decisive: &mut serde_json::Map<String, serde_json::Value>,
) {
    let decided = cases
        .iter()
        .filter(|b| constraint.evaluate(&mut (*b).clone()) != Verdict::Undetermined)
        .count();
    decisive.insert(
        key.to_string(),
        (decided as f64 / cases.len() as f64).into(),
    );
    c.bench_function(bench, |bench| {
        bench.iter(|| {
            let mut n = 0;
            for b in cases {
                n += usize::from(constraint.evaluate(&mut black_box(b.clone())) == Verdict::Inside);
            }
            n
        });
    });
}

/// The thesis's 6-cable robot (its tolerances) at U0 = (0, −1.25, −21 m,
/// 7.5°, 0°, 5°) with the dog as obstacle, far (+10 m in x) or near (its
/// nearest face 0.5 m beyond the platform's attachment points along x):
/// the same 3 375 offsets around U0, small and large boxes.
fn cable_obstacle(
    c: &mut Criterion,
    dog_file: &std::path::Path,
    decisive: &mut serde_json::Map<String, serde_json::Value>,
) {
    use funis::constraints::CableObstacle;
    let (robot, u0) = thesis_robot();
    let probe = Mesh::from_stl(dog_file, Placement::default(), 0.001).unwrap();
    let root = probe.tree().root_aabb();
    let centre = |axis: usize| u0[axis] - 0.5 * (root.mins[axis] + root.maxs[axis]);
    for (obstacle_name, shift) in [
        ("far", 10.0 - root.mins[0]),
        ("near", u0[0] + 1.0 - root.mins[0]),
    ] {
        let dog = dog_at(dog_file, [shift, centre(1), centre(2)]);
        let design = DesignChecks {
            robot: robot.clone(),
            obstacle: Some(Arc::clone(&dog)),
        };
        for (domain, half) in DOMAINS {
            let key = format!("design_{domain}_{obstacle_name}");
            let cases = boxes_around(u0, half);
            run_cases(
                c,
                &design,
                &cases,
                &format!("collision/{key}_3375"),
                &key,
                decisive,
            );
        }
        let constraint = CableObstacle::new(&robot, dog, None);
        for (domain, half) in DOMAINS {
            let key = format!("{domain}_{obstacle_name}");
            let cases = boxes_around(u0, half);
            let bench = format!("collision/cable_obstacle_{key}_3375");
            run_cases(
                c,
                &constraint,
                &cases,
                &bench,
                &format!("cable_{key}"),
                decisive,
            );
        }
    }
}

/// One degree (rad).
const DEG: f64 = std::f64::consts::PI / 180.0;

/// The small and large pose boxes' half-widths (m, rad).
const DOMAINS: [(&str, [f64; 6]); 2] = [
    ("small", [0.005, 0.005, 0.005, DEG, DEG, DEG]),
    ("large", [0.25, 0.25, 0.25, 5.0 * DEG, 5.0 * DEG, 5.0 * DEG]),
];

/// The thesis's 6-cable robot (its tolerances) and its central pose
/// U0 = (0, −1.25, −21 m, 7.5°, 0°, 5°).
fn thesis_robot() -> (funis::robot::Robot, [f64; 6]) {
    let robot = funis::io::read_robot(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/thesis6/robot.toml"),
    )
    .unwrap();
    let u0 = [
        0.0,
        -1.25,
        -21.0,
        7.5f64.to_radians(),
        0.0,
        5f64.to_radians(),
    ];
    (robot, u0)
}

/// The design checks of a pose box's positions (thesis 4.2.5: the exit-point
/// boxes against the positions and, with an obstacle, the obstacle against
/// both), timed like a constraint: inside when every check is apart,
/// outside when one meets.
struct DesignChecks {
    robot: funis::robot::Robot,
    obstacle: Option<Arc<Mesh>>,
}

impl Constraint for DesignChecks {
    fn name(&self) -> &str {
        "design"
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        let positions = funis::robot::position(region);
        let obstacles: Vec<(usize, &Mesh)> =
            self.obstacle.iter().map(|m| (0, m.as_ref())).collect();
        let clashes = funis::collision::design_clashes(&self.robot, &positions, &obstacles);
        if clashes.is_empty() {
            Verdict::Inside
        } else if clashes
            .iter()
            .any(|c| c.contact == funis::collision::Contact::Meets)
        {
            Verdict::Outside
        } else {
            Verdict::Undetermined
        }
    }
}

/// Cable/cable (thesis 4.5) for the 15 pairs of the thesis's robot (4 mm
/// cables) over the same 3 375 offsets around U0, small and large boxes.
fn cable_cable(c: &mut Criterion, decisive: &mut serde_json::Map<String, serde_json::Value>) {
    let (robot, u0) = thesis_robot();
    let exit_points = DesignChecks {
        robot: robot.clone(),
        obstacle: None,
    };
    for (domain, half) in DOMAINS {
        let key = format!("exit_points_{domain}");
        let cases = boxes_around(u0, half);
        run_cases(
            c,
            &exit_points,
            &cases,
            &format!("collision/{key}_3375"),
            &key,
            decisive,
        );
    }
    let constraint = funis::constraints::CableCable::new(&robot, None);
    for (domain, half) in DOMAINS {
        let cases = boxes_around(u0, half);
        decisive.insert(
            format!("contraction_{domain}"),
            contraction_statistics(&constraint, &cases),
        );
        let bench = format!("collision/cable_cable_{domain}_3375");
        run_cases(
            c,
            &constraint,
            &cases,
            &bench,
            &format!("cable_cable_{domain}"),
            decisive,
        );
    }
}

/// Thesis table 4.4: over every pair and case, the share of root squares
/// the 2B contraction empties, and for the others the final widths of λ and
/// `l_j` (as shares of their initial domains): min, mean, standard
/// deviation, max.
fn contraction_statistics(
    constraint: &funis::constraints::CableCable,
    cases: &[Vec<Interval>],
) -> serde_json::Value {
    let all: Vec<Option<[f64; 2]>> = cases
        .iter()
        .flat_map(|b| constraint.root_contractions(b))
        .collect();
    let kept: Vec<[f64; 2]> = all.iter().flatten().copied().collect();
    let stats = |k: usize| {
        let v: Vec<f64> = kept.iter().map(|w| w[k]).collect();
        let n = v.len().max(1) as f64;
        let mean = v.iter().sum::<f64>() / n;
        let std = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
        let min = v.iter().copied().fold(f64::INFINITY, f64::min);
        let max = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        serde_json::json!({ "min": min, "mean": mean, "std": std, "max": max })
    };
    serde_json::json!({
        "empty": (all.len() - kept.len()) as f64 / all.len().max(1) as f64,
        "lambda": stats(0),
        "l_j": stats(1),
    })
}

/// Cable/platform (the thesis's Plf/S_i test) for the 6 cables of the
/// thesis's robot (4 mm) against the solo12 base as platform mesh (1 mm
/// profile error, 2 cm attachment clearance), the same 3 375 offsets.
fn cable_platform(
    c: &mut Criterion,
    solo: &Arc<Mesh>,
    decisive: &mut serde_json::Map<String, serde_json::Value>,
) {
    let (robot, u0) = thesis_robot();
    let constraint = funis::constraints::CablePlatform::new(&robot, Arc::clone(solo), None, 0.02);
    for (domain, half) in DOMAINS {
        let cases = boxes_around(u0, half);
        let bench = format!("collision/cable_platform_{domain}_3375");
        run_cases(
            c,
            &constraint,
            &cases,
            &bench,
            &format!("cable_platform_{domain}"),
            decisive,
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = collision
}
criterion_main!(benches);
