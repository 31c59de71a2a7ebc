//! The inverse geometrico-static model over pose boxes (issue 4, item 5)
//! checked against the exact point-wise solver: at ≥ 1000 poses and parameter
//! values drawn in each box, the exact elastic-catenary equilibrium's weak
//! cable configuration must be one of the box's, and its forces, tensions,
//! unstretched lengths and sags must lie in that configuration's enclosures,
//! and the slack cables' wrench in its enclosure (eq. 3.38 corrected).

mod common;

use common::{example, point_robot, Rng};
use funis::cable::{
    inverse_geometrico_static, inverse_model_over_box, slack_weight_wrench, BoxInverseModel,
    CableRole, HALVINGS,
};
use funis::interval::{IVec3, Interval};
use funis::io::read_robot;
use funis::robot::{inverse_kinematics, Geometry, Robot};

const SAMPLES: usize = 1000;

/// Per cable, the sampled hulls (min, max) of T_B, L0 and the sag.
type Hulls = Vec<[(f64, f64); 3]>;

/// What the check of one box saw.
#[derive(Debug, Default)]
struct Seen {
    configurations: usize,
    solved: usize,
    beyond_limits: usize,
    no_convergence: usize,
    /// Per configuration: samples, and per cable the sampled hulls of T_B,
    /// L0 and the sag.
    hits: Vec<(usize, Hulls)>,
}

impl Seen {
    /// The over-estimation in the most visited configuration: per cable, the
    /// enclosure's width over the sampled range, for T_B, L0 and the sag.
    fn report(&self, model: &BoxInverseModel) -> String {
        let Some((k, (n, hulls))) = self.hits.iter().enumerate().max_by_key(|(_, h)| h.0) else {
            return String::new();
        };
        let ratios: Vec<String> = hulls
            .iter()
            .zip(&model.configurations[k].cables)
            .map(|(h, e)| {
                format!(
                    "T_B ×{:.1} L0 ×{:.1} sag ×{:.1}",
                    e.end_tension.width() / (h[0].1 - h[0].0),
                    e.unstretched_length.width() / (h[1].1 - h[1].0),
                    e.max_sag.width() / (h[2].1 - h[2].0)
                )
            })
            .collect();
        format!(
            "{} configurations; the most visited ({n} samples): {}",
            self.configurations,
            ratios.join(", ")
        )
    }
}

fn check_box(robot: &Robot, region: [Interval; 6], seed: u64) -> (BoxInverseModel, Seen) {
    let model = inverse_model_over_box(robot, &region, &[Interval::ZERO; 6], HALVINGS).unwrap();
    let empty = vec![[(f64::INFINITY, f64::NEG_INFINITY); 3]; robot.n_cables()];
    let mut seen = Seen {
        configurations: model.configurations.len(),
        hits: vec![(0, empty); model.configurations.len()],
        ..Seen::default()
    };
    let mut rng = Rng(seed);
    let g = -robot.gravity[2].mid();
    while seen.solved < SAMPLES {
        assert!(
            seen.no_convergence + seen.beyond_limits < 2 * SAMPLES,
            "too few exact solutions: {seen:?}"
        );
        let r = point_robot(robot, &mut rng);
        let pose: [f64; 6] = std::array::from_fn(|k| rng.in_interval(region[k]));
        let Ok(state) = inverse_geometrico_static(&r, pose, [0.0; 6]) else {
            seen.no_convergence += 1;
            continue;
        };
        if !common::within_limits(&state, &r) {
            seen.beyond_limits += 1;
            continue;
        }
        seen.solved += 1;
        let ik = inverse_kinematics(&Geometry::nominal(&r), pose);
        let roles: Vec<CableRole> = state.cables.iter().map(|c| c.status).collect();
        let Some(index) = model
            .configurations
            .iter()
            .position(|c| (0..roles.len()).all(|i| c.is_taut(i) == (roles[i] == CableRole::Taut)))
        else {
            panic!("configuration {roles:?} at {pose:?} not among the box's");
        };
        seen.hits[index].0 += 1;
        // The slack cables' wrench lies in its enclosure (eq. 3.38 corrected).
        let slack: Vec<usize> = (0..roles.len())
            .filter(|&i| roles[i] == CableRole::Slack)
            .collect();
        let enclosure = slack_weight_wrench(robot, &region, &slack).unwrap();
        let mut wrench = [0.0; 6];
        for &i in &slack {
            let f = state.cables[i].force_on_platform();
            let qb: [f64; 3] = std::array::from_fn(|k| ik.attachment_points[i][k] - pose[k]);
            let m = [
                qb[1] * f[2] - qb[2] * f[1],
                qb[2] * f[0] - qb[0] * f[2],
                qb[0] * f[1] - qb[1] * f[0],
            ];
            for k in 0..3 {
                wrench[k] += f[k];
                wrench[k + 3] += m[k];
            }
        }
        for k in 0..6 {
            let slack_k = 1e-9 * (1.0 + wrench[k].abs());
            assert!(
                enclosure[k].lo() - slack_k <= wrench[k]
                    && wrench[k] <= enclosure[k].hi() + slack_k,
                "slack wrench {k}: {} outside {:?}",
                wrench[k],
                enclosure[k]
            );
        }
        for (i, (s, e)) in state
            .cables
            .iter()
            .zip(&model.configurations[index].cables)
            .enumerate()
        {
            let cat = &s.catenary;
            let l0 = cat.unstretched_length;
            let hull = &mut seen.hits[index].1[i];
            for (bounds, v) in
                hull.iter_mut()
                    .zip([cat.tension(l0), l0, cat.max_distance_to_chord()])
            {
                *bounds = (bounds.0.min(v), bounds.1.max(v));
            }
            let d = ik.chords[i];
            let span = d[0].hypot(d[1]);
            let chord = (span * span + d[2] * d[2]).sqrt();
            let t_star = cat.force.horizontal / span;
            let w = r.cables[i].linear_mass.unwrap().mid() * g;
            // The decomposition the model rests on.
            let vertical = cat.force.vertical - t_star * d[2];
            assert!(
                (-1e-9..=w * l0 * (1.0 + 1e-9)).contains(&vertical),
                "cable {i}: s = {vertical} outside [0, {}]",
                w * l0
            );
            let checks = [
                ("chord", e.chord_length, chord),
                ("T*", e.tension_per_span, t_star),
                ("H", e.horizontal_force, cat.force.horizontal),
                ("Fz", e.vertical_force, cat.force.vertical),
                ("T_B", e.end_tension, cat.tension(l0)),
                ("L0", e.unstretched_length, l0),
                ("sag", e.max_sag, cat.max_distance_to_chord()),
            ];
            for (name, enclosure, value) in checks {
                assert!(
                    enclosure.contains(value),
                    "cable {i} {name} = {value} outside {enclosure:?} at {pose:?} ({roles:?})"
                );
            }
        }
    }
    (model, seen)
}

fn pose_box(centre: [f64; 6], half: [f64; 6]) -> [Interval; 6] {
    std::array::from_fn(|k| Interval::new(centre[k] - half[k], centre[k] + half[k]))
}

#[test]
fn thesis6_boxes_enclose_the_exact_solutions() {
    let robot = read_robot(&example("thesis6/robot.toml")).unwrap();
    // Two boxes where the segment model's tensions are all above 150 N, one
    // near the home pose where cables 1, 2, 5, 6 carry almost nothing.
    let d = 0.2f64.to_radians();
    let centres = [
        [-1.128, 0.046, -21.998, 0.011, 0.126, -0.003],
        [0.785, -0.144, -19.556, -0.019, -0.085, 0.004],
        [0.0, 0.0, -21.0, 0.02, 0.0, 0.0],
    ];
    check_boxes(&robot, "thesis6", &centres, [0.02, 0.02, 0.02, d, d, d], 1);
}

/// [`check_box`] on boxes of half-widths `half` around each centre.
fn check_boxes(robot: &Robot, name: &str, centres: &[[f64; 6]], half: [f64; 6], seed: u64) {
    for (k, centre) in centres.iter().enumerate() {
        let (model, seen) = check_box(robot, pose_box(*centre, half), seed + k as u64);
        println!("{name} {centre:?}: {}", seen.report(&model));
        assert!(seen.configurations >= 1);
    }
}

/// thesis6 without the tolerances of its exit and attachment points.
fn thesis6_as_designed() -> Robot {
    let mut robot = read_robot(&example("thesis6/robot.toml")).unwrap();
    for c in &mut robot.cables {
        c.exit_point = IVec3(c.exit_point.0.map(|x| Interval::point(x.mid())));
        c.platform_point = IVec3(c.platform_point.0.map(|x| Interval::point(x.mid())));
    }
    robot
}

/// thesis6 as designed (no tolerances, tensions up to 2 kN): what the model
/// gives when only the pose is uncertain.
#[test]
fn thesis6_design_boxes_decide_every_role() {
    let mut robot = thesis6_as_designed();
    for c in &mut robot.cables {
        c.tension_max = Some(Interval::point(2000.0));
    }
    let d = 0.02f64.to_radians();
    let centre = [-1.128, 0.046, -21.998, 0.011, 0.126, -0.003];
    let (model, seen) = check_box(&robot, pose_box(centre, [0.002, 0.002, 0.002, d, d, d]), 7);
    println!("thesis6 design {centre:?}: {}", seen.report(&model));
    assert_eq!(model.roles, vec![CableRole::Taut; 6]);
    assert_eq!(model.configurations.len(), 1);
    // Six taut cables: the parametric Krawczyk step (module square_newton)
    // brings T_B, L0 and the sag within a small factor of the sampled
    // ranges (the LPs alone: T_B × 6–8, sag × 100–400).
    for (h, e) in seen.hits[0].1.iter().zip(&model.configurations[0].cables) {
        let ratio = |x: Interval, (lo, hi): (f64, f64)| x.width() / (hi - lo);
        assert!(
            ratio(e.end_tension, h[0]) < 3.0,
            "T_B: {}",
            seen.report(&model)
        );
        assert!(
            ratio(e.unstretched_length, h[1]) < 3.0,
            "L0: {}",
            seen.report(&model)
        );
        assert!(ratio(e.max_sag, h[2]) < 5.0, "sag: {}", seen.report(&model));
    }
}

/// thesis6 as designed over a box 5× wider (2 cm × 0.2°, at the WFW job's
/// centre), where the parametric Krawczyk step is not proven over the whole
/// box: the model over its halves stays within a small factor of the
/// sampled ranges (the whole box's: L0 up to × 1100, T_B unbounded).
#[test]
fn thesis6_design_wide_box_is_tight_over_its_halves() {
    let mut robot = thesis6_as_designed();
    for c in &mut robot.cables {
        c.axial_stiffness = Some(Interval::point(1.15e6));
    }
    let d = 0.1f64.to_radians();
    let centre = [
        0.5,
        0.45,
        -19.4,
        14.7f64.to_radians(),
        -3.9f64.to_radians(),
        0.5f64.to_radians(),
    ];
    let region = pose_box(centre, [0.01, 0.01, 0.01, d, d, d]);
    let (model, seen) = check_box(&robot, region, 31);
    println!("thesis6 design, 2 cm box: {}", seen.report(&model));
    let whole = inverse_model_over_box(&robot, &region, &[Interval::ZERO; 6], 0).unwrap();
    let taut = |m: &BoxInverseModel| {
        m.configurations
            .iter()
            .position(|c| (0..6).all(|i| c.is_taut(i)))
            .unwrap()
    };
    let (k, k_whole) = (taut(&model), taut(&whole));
    let (_, hulls) = &seen.hits[k];
    // Per cable: T_B, L0 and sag widths over the sampled ranges.
    let ratios = |c: &[funis::cable::CableEnclosure]| -> Vec<[f64; 3]> {
        let ratio = |x: Interval, (lo, hi): (f64, f64)| x.width() / (hi - lo);
        hulls
            .iter()
            .zip(c)
            .map(|(h, e)| {
                [
                    ratio(e.end_tension, h[0]),
                    ratio(e.unstretched_length, h[1]),
                    ratio(e.max_sag, h[2]),
                ]
            })
            .collect()
    };
    let loosest = |r: &[[f64; 3]], j: usize| r.iter().map(|x| x[j]).fold(0.0, f64::max);
    let halved = ratios(&model.configurations[k].cables);
    assert!(
        loosest(&halved, 0) < 3.0 && loosest(&halved, 1) < 3.0 && loosest(&halved, 2) < 8.0,
        "{halved:?}"
    );
    // The whole box alone is much looser: the halves are what the test
    // checks.
    let alone = ratios(&whole.configurations[k_whole].cables);
    assert!(loosest(&alone, 1) > 10.0, "{alone:?}");
}

/// Six taut cables with every tolerance of the thesis's robot (±25 mm exit
/// points, ±12.5 mm attachment points, uncertain stiffness) and tensions up
/// to 2 kN, where the parametric Krawczyk step also contracts: the exact
/// solutions of sampled robots stay in the enclosures.
#[test]
fn thesis6_boxes_with_tolerances_and_tension_limits_enclose_the_exact_solutions() {
    let mut robot = read_robot(&example("thesis6/robot.toml")).unwrap();
    for c in &mut robot.cables {
        c.tension_max = Some(Interval::point(2000.0));
    }
    let d = 0.1f64.to_radians();
    let centres = [
        [0.5, 0.45, -19.4, 0.2566, -0.0681, 0.0087],
        [0.785, -0.144, -19.556, -0.019, -0.085, 0.004],
    ];
    check_boxes(
        &robot,
        "thesis6 ±2000 N",
        &centres,
        [0.01, 0.01, 0.01, d, d, d],
        21,
    );
}

#[test]
fn cogiro_boxes_with_uncertain_stiffness_enclose_the_exact_solutions() {
    let robot = read_robot(&example("cogiro/robot.toml")).unwrap();
    assert!(robot.cables[0].axial_stiffness.unwrap().width() > 8e5);
    let mut robot = robot;
    for c in &mut robot.cables {
        c.exit_point = IVec3(
            c.exit_point
                .0
                .map(|x| Interval::new(x.lo() - 0.005, x.hi() + 0.005)),
        );
    }
    let d = 0.5f64.to_radians();
    let centres = [
        [0.0, 0.0, 2.0, 0.0, 0.0, 0.0],
        [1.5, -1.0, 3.0, 0.0, 0.0, 0.0],
    ];
    check_boxes(&robot, "cogiro", &centres, [0.05, 0.05, 0.05, d, d, d], 11);
}

/// Issue 12, item 4: the model uses every limit the robot gives — a
/// tension_min above the cables' weight leaves no slack cable in CoGiRo's
/// home box — and says which enclosures a missing tension_max leaves
/// unbounded: none where the equilibrium bounds the tensions (thesis6's
/// home box), those of the cables that may go slack without a floor.
#[test]
fn every_limit_is_used_and_missing_ones_are_named() {
    let cogiro = read_robot(&example("cogiro/robot.toml")).unwrap();
    let d = 0.5f64.to_radians();
    let home = pose_box([0.0, 0.0, 2.0, 0.0, 0.0, 0.0], [0.05, 0.05, 0.05, d, d, d]);
    let model = inverse_model_over_box(&cogiro, &home, &[Interval::ZERO; 6], HALVINGS).unwrap();
    assert!(model.notes.is_empty(), "{:?}", model.notes);
    assert_eq!(model.roles, vec![CableRole::Taut; 8]);
    let mut unlimited = cogiro.clone();
    for c in &mut unlimited.cables {
        (c.tension_min, c.tension_max) = (None, None);
    }
    let without =
        inverse_model_over_box(&unlimited, &home, &[Interval::ZERO; 6], HALVINGS).unwrap();
    assert!(without.configurations.len() > model.configurations.len());
    println!("{:?}", without.notes);
    let unbounded = without
        .configurations
        .iter()
        .any(|c| c.cables.iter().any(|e| e.end_tension.hi() == f64::INFINITY));
    assert_eq!(unbounded, !without.notes.is_empty());
    assert!(without.notes.iter().all(|n| n.contains("no tension_max")));
}
