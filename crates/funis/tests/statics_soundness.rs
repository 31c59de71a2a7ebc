//! SEW pavings checked by sampling (issue 3, item 7): poses and parameter
//! values drawn from the tolerance boxes; in inside boxes a plain float LP
//! finds non-negative tensions, in outside boxes it does not. Zero exceptions.

mod common;

use common::{complete_paving, example, paving_sample, point_robot, Rng};
use funis::constraints::StaticEquilibrium;
use funis::interval::{IVec3, Interval, IntervalBox};
use funis::io::read_robot;
use funis::robot::Robot;
use funis::statics::{tension_distribution, TensionMethod};

/// One robot drawn from the tolerance boxes, with tensions only bounded below
/// by 0 (SEW).
fn sample(robot: &Robot, rng: &mut Rng) -> Robot {
    let mut r = point_robot(robot, rng);
    for c in &mut r.cables {
        c.tension_min = Some(Interval::ZERO);
        c.tension_max = None;
    }
    r
}

/// The SEW paving of `robot` over `region`, sampled; at the points of inside
/// boxes the weight is also held with every tension at least the box's
/// margin (`funis::analysis::inside_margins`, less 1e-9 relative slack for
/// the float LP).
fn check(robot: &Robot, region: IntervalBox, eps: Vec<f64>, seed: u64) {
    let sew = StaticEquilibrium::new(robot);
    let paving = complete_paving(&sew, region, eps);
    let margins = funis::analysis::inside_margins(&[&sew], &paving);
    let margins = &margins[0].inside;
    assert!(margins.iter().any(|&m| m > 0.0));
    let mut rng = Rng(seed);
    for k in 0..10_000 {
        let mut r = sample(robot, &mut rng);
        let (region, pose, expected) = paving_sample(&paving, k, &mut rng);
        if expected {
            let index = paving.inside.iter().position(|b| b == region).unwrap();
            let margin = margins[index] * (1.0 - 1e-9) - 1e-9;
            for c in &mut r.cables {
                c.tension_min = Some(Interval::point(margin.max(0.0)));
            }
        }
        let d = tension_distribution(&r, pose, [0.0; 6], TensionMethod::LpSum);
        assert_eq!(
            d.feasible, expected,
            "box {region:?} at pose {pose:?}: {d:?}"
        );
    }
}

/// CoGiRo with tolerances on the measured geometry: ±5 mm on exit points,
/// ±2 mm on platform points, ±1 kg on the mass.
fn cogiro_with_tolerances() -> Robot {
    let mut robot = read_robot(&example("cogiro/robot.toml")).unwrap();
    for c in &mut robot.cables {
        c.exit_point = IVec3(
            c.exit_point
                .0
                .map(|x| Interval::new(x.lo() - 0.005, x.hi() + 0.005)),
        );
        c.platform_point = IVec3(
            c.platform_point
                .0
                .map(|x| Interval::new(x.lo() - 0.002, x.hi() + 0.002)),
        );
    }
    robot.platform.mass = Interval::new(90.0, 92.0);
    robot
}

/// CoGiRo's region: its frame and ±0.5° about each axis.
fn cogiro_region() -> IntervalBox {
    let d = 0.5f64.to_radians();
    IntervalBox::new(vec![
        Interval::new(-6.0, 6.0),
        Interval::new(-4.0, 4.0),
        Interval::new(1.0, 8.0),
        Interval::new(-d, d),
        Interval::new(-d, d),
        Interval::new(-d, d),
    ])
}

#[test]
fn sew_paving_of_cogiro_is_sound() {
    let robot = cogiro_with_tolerances();
    check(
        &robot,
        cogiro_region(),
        vec![0.25, 0.25, 0.25, 0.02, 0.02, 0.02],
        21,
    );
}

#[test]
fn secw_paving_of_cogiro_is_sound() {
    use funis::constraints::WrenchClosure;
    use funis::robot::Geometry;
    use funis::statics::{is_wrench_closure_f64, nominal_weight_wrench, wrench_matrix};
    let robot = cogiro_with_tolerances();
    let secw = WrenchClosure::static_equilibrium_closed(&robot);
    let paving = complete_paving(
        &secw,
        cogiro_region(),
        vec![0.25, 0.25, 0.25, 0.02, 0.02, 0.02],
    );
    let mut rng = Rng(23);
    for k in 0..10_000 {
        let r = sample(&robot, &mut rng);
        let (b, pose, expected) = paving_sample(&paving, k, &mut rng);
        let w = wrench_matrix(&Geometry::nominal(&r), pose);
        let m = w.ncols();
        let mut augmented = w.insert_column(m, 0.0);
        augmented.set_column(m, &nominal_weight_wrench(&r, pose));
        assert_eq!(
            is_wrench_closure_f64(&augmented),
            expected,
            "box {b:?} at {pose:?}"
        );
    }
}

#[test]
fn wcw_paving_of_ipanema2_is_sound() {
    use funis::constraints::WrenchClosure;
    use funis::robot::Geometry;
    use funis::statics::{is_wrench_closure_f64, wrench_matrix};
    let robot = read_robot(&example("ipanema2/robot.toml")).unwrap();
    let region = common::position_box((-4.0, 4.0), (-3.0, 3.0), (2.0, 4.0));
    let wcw = WrenchClosure::new(&robot);
    let paving = complete_paving(&wcw, region, vec![0.25, 0.25, 0.25, 1.0, 1.0, 1.0]);
    let g = Geometry::nominal(&robot);
    let mut rng = Rng(31);
    for k in 0..10_000 {
        let (b, p, expected) = paving_sample(&paving, k, &mut rng);
        let w = wrench_matrix(&g, p);
        assert_eq!(is_wrench_closure_f64(&w), expected, "box {b:?} at {p:?}");
    }
}

#[test]
fn wcw_paving_of_ipanema2_with_tolerances_and_turns_is_sound() {
    // The sloped check (issue 14): multipliers affine in the pose, proven
    // over boxes of x, y and yaw (three moving coordinates, the most it
    // fits) and every tolerance; sampled with robots drawn from the
    // tolerances.
    use funis::constraints::WrenchClosure;
    use funis::robot::Geometry;
    use funis::statics::{is_wrench_closure_f64, wrench_matrix};
    let mut robot = read_robot(&example("ipanema2/robot.toml")).unwrap();
    let widen = |v: &IVec3, r: f64| IVec3(v.0.map(|x| Interval::new(x.lo() - r, x.hi() + r)));
    for c in &mut robot.cables {
        c.exit_point = widen(&c.exit_point, 0.005);
        c.platform_point = widen(&c.platform_point, 0.002);
    }
    let mut region = common::position_box((1.0, 4.0), (-1.5, 2.5), (3.5, 3.5));
    region.0[5] = Interval::new(-0.05, 0.05);
    let wcw = WrenchClosure::new(&robot);
    let paving = complete_paving(&wcw, region, vec![0.1, 0.1, 1.0, 1.0, 1.0, 0.0125]);
    let mut rng = Rng(37);
    for k in 0..10_000 {
        let r = point_robot(&robot, &mut rng);
        let (b, p, expected) = paving_sample(&paving, k, &mut rng);
        let w = wrench_matrix(&Geometry::nominal(&r), p);
        assert_eq!(is_wrench_closure_f64(&w), expected, "box {b:?} at {p:?}");
    }
}

/// Whether tensions within the limits balance every vertex of the box
/// `±half` (per component) at `pose`, by plain float LPs.
fn balances_every_vertex(robot: &Robot, pose: [f64; 6], half: [f64; 6]) -> bool {
    (0..64u32).all(|signs| {
        let w = std::array::from_fn(|k| {
            if signs & (1 << k) != 0 {
                half[k]
            } else {
                -half[k]
            }
        });
        tension_distribution(robot, pose, w, TensionMethod::LpSum).feasible
    })
}

#[test]
fn wfw_paving_of_ipanema2_with_a_full_wrench_box_is_sound() {
    // Every component uncertain: 64 vertices, decided by Rohn's vertex
    // systems. Each sample needs 64 LPs.
    use funis::constraints::WrenchFeasible;
    let robot = read_robot(&example("ipanema2/robot.toml")).unwrap();
    let half = [10.0, 10.0, 10.0, 1.0, 1.0, 1.0];
    let wrench = half.map(|h| Interval::new(-h, h));
    let wfw = WrenchFeasible::new(&robot, wrench);
    // A slab across the border of the WFW (x from the centre to the frame).
    let region = common::position_box((0.0, 4.0), (-1.0, 1.0), (2.75, 3.25));
    let paving = complete_paving(&wfw, region, vec![0.25, 0.25, 0.25, 1.0, 1.0, 1.0]);
    // Inside, with the limits moved in by the box's margin (less 1e-9
    // relative slack for the float LPs).
    let margins = funis::analysis::inside_margins(&[&wfw], &paving);
    let margins = &margins[0].inside;
    assert!(margins.iter().filter(|&&m| m > 1.0).count() * 2 > margins.len());
    let mut rng = Rng(43);
    for k in 0..10_000 {
        let (b, pose, expected) = paving_sample(&paving, k, &mut rng);
        let mut r = robot.clone();
        if expected {
            let index = paving.inside.iter().position(|x| x == b).unwrap();
            let m = Interval::point(margins[index] * (1.0 - 1e-9));
            for c in &mut r.cables {
                c.tension_min = Some(c.tension_min.unwrap_or(Interval::ZERO) + m);
                c.tension_max = c.tension_max.map(|t| t - m);
            }
        }
        assert_eq!(
            balances_every_vertex(&r, pose, half),
            expected,
            "box {b:?} at pose {pose:?}"
        );
    }
}

#[test]
fn wfw_last_chance_of_cogiro_holds_at_sampled_points() {
    // ε-boxes of CoGiRo's wfw job at the frame's low corner, where Rohn's
    // systems for the whole wrench box leave them undetermined and the
    // vertices one by one, with tensions affine in the pose for some, prove
    // them (`evaluate_last`). Every wrench vertex is balanced at points
    // drawn in them, for robots drawn within the tolerances.
    use funis::constraints::WrenchFeasible;
    use funis::solver::{Constraint, Verdict};
    let robot = cogiro_with_tolerances();
    let half = [50.0, 50.0, 50.0, 10.0, 10.0, 10.0];
    let wfw = WrenchFeasible::new(&robot, half.map(|h| Interval::new(-h, h)));
    let turn = 0.5f64.to_radians();
    let mut rng = Rng(47);
    let mut proven = 0;
    for k in 0..8 {
        let y = -2.5 + f64::from(k) * 0.078125;
        let mut region = common::position_box((-4.0, -3.9375), (y, y + 0.078125), (1.0, 1.0625));
        for r in &mut region.0[3..] {
            *r = Interval::new(-turn, turn);
        }
        if wfw.evaluate(&mut region.0.clone()) != Verdict::Undetermined
            || wfw.evaluate_last(&region.0) != Verdict::Inside
        {
            continue;
        }
        proven += 1;
        for _ in 0..20 {
            let r = point_robot(&robot, &mut rng);
            let p = rng.in_box(&region);
            let pose = std::array::from_fn(|i| p[i]);
            assert!(
                balances_every_vertex(&r, pose, half),
                "box {region:?} at {pose:?}"
            );
        }
    }
    assert!(proven > 0);
}

#[test]
fn wfw_paving_of_ipanema2_is_sound() {
    use funis::constraints::WrenchFeasible;
    let robot = read_robot(&example("ipanema2/robot.toml")).unwrap();
    // Only f_z ∈ [−20, 20] N and m_x ∈ [−2, 2] N·m: four vertices.
    let mut wrench = [Interval::ZERO; 6];
    wrench[2] = Interval::new(-20.0, 20.0);
    wrench[3] = Interval::new(-2.0, 2.0);
    let wfw = WrenchFeasible::new(&robot, wrench);
    let region = common::position_box((-4.0, 4.0), (-3.0, 3.0), (2.5, 3.5));
    let paving = complete_paving(&wfw, region, vec![0.25, 0.25, 0.25, 1.0, 1.0, 1.0]);
    let vertices: Vec<[f64; 6]> = [(-20.0, -2.0), (-20.0, 2.0), (20.0, -2.0), (20.0, 2.0)]
        .iter()
        .map(|&(fz, mx)| [0.0, 0.0, fz, mx, 0.0, 0.0])
        .collect();
    let mut rng = Rng(41);
    for k in 0..10_000 {
        let (b, pose, expected) = paving_sample(&paving, k, &mut rng);
        let feasible = vertices
            .iter()
            .all(|v| tension_distribution(&robot, pose, *v, TensionMethod::LpSum).feasible);
        assert_eq!(feasible, expected, "box {b:?} at pose {pose:?}");
    }
}

/// The unique tensions τ (N) of a six-cable point robot at a float pose
/// under its weight and an applied wrench, by a plain float solve of the
/// unit wrench matrix (None if singular).
fn six_cable_tensions(robot: &Robot, pose: [f64; 6], applied: [f64; 6]) -> Option<Vec<f64>> {
    use nalgebra::{Matrix6, Vector6};
    let r = funis::interval::rotation_matrix_f64([pose[3], pose[4], pose[5]]);
    let rot =
        |v: [f64; 3]| -> [f64; 3] { std::array::from_fn(|i| (0..3).map(|j| r[i][j] * v[j]).sum()) };
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let mut w = Matrix6::zeros();
    for (i, c) in robot.cables.iter().enumerate() {
        let qb = rot(c.platform_point.mid());
        let a = c.exit_point.mid();
        let d: [f64; 3] = std::array::from_fn(|k| a[k] - pose[k] - qb[k]);
        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let u = d.map(|x| x / n);
        let m = cross(qb, u);
        for k in 0..3 {
            w[(k, i)] = u[k];
            w[(k + 3, i)] = m[k];
        }
    }
    let g = robot.gravity.mid();
    let f = g.map(|x| robot.platform.mass.mid() * x);
    let m = cross(rot(robot.platform.centre_of_mass.mid()), f);
    let b = -Vector6::from_fn(|k, _| [f[0], f[1], f[2], m[0], m[1], m[2]][k] + applied[k]);
    w.lu().solve(&b).map(|t| t.iter().copied().collect())
}

/// Six-cable SEW and WFW (the unique tensions, decided both ways by their
/// centred enclosure): every box the constraint decides, drawn at random
/// across the border of thesis6's workspaces (half-widths from 0.1 mm to
/// 5 cm and 0.003° to 1.5°), holds its verdict at poses and robots drawn in
/// it (half of them at vertices), by the plain float solve above with the
/// cable-weight bound τ ≥ μ0·g·ρ for WFW. On inside boxes the tensions also
/// keep the constraint's margin ([`funis::solver::Constraint::margin`]).
#[test]
fn six_cable_statics_decisions_hold_at_sampled_points() {
    use funis::constraints::WrenchFeasible;
    use funis::solver::{Constraint, Verdict};
    let wrench_half = [5.0, 5.0, 0.0, 0.0, 0.0, 0.0];
    let mut decided = [[0usize; 2]; 2];
    let mut margins: [Vec<f64>; 2] = Default::default();
    for (file, seed) in [
        ("thesis6/robot_surveyed.toml", 51),
        ("thesis6/robot.toml", 52),
    ] {
        let robot = read_robot(&example(file)).unwrap();
        let sew = StaticEquilibrium::new(&robot);
        let wfw = WrenchFeasible::new(&robot, wrench_half.map(|h| Interval::new(-h, h)));
        let mut rng = Rng(seed);
        for _ in 0..3_000 {
            let scale = 10f64.powf(-3.0 * rng.next_f64());
            let centre = [
                -1.0 + 3.5 * rng.next_f64(),
                -1.0 + 2.5 * rng.next_f64(),
                -19.6 + 0.4 * rng.next_f64(),
                (13.0 + 3.0 * rng.next_f64()).to_radians(),
                (-5.0 + 2.0 * rng.next_f64()).to_radians(),
                (-0.5 + 2.0 * rng.next_f64()).to_radians(),
            ];
            let half: [f64; 6] =
                std::array::from_fn(|k| scale * if k < 3 { 0.05 } else { 1.5f64.to_radians() });
            let region: Vec<Interval> = (0..6)
                .map(|k| Interval::new(centre[k] - half[k], centre[k] + half[k]))
                .collect();
            for (index, constraint) in [&sew as &dyn Constraint, &wfw].into_iter().enumerate() {
                let verdict = constraint.evaluate(&mut region.clone());
                if verdict == Verdict::Undetermined {
                    continue;
                }
                let inside = verdict == Verdict::Inside;
                decided[index][usize::from(inside)] += 1;
                // Inside: every tension is at least this far from its lower
                // limit (no upper limits here; checked with 1e-9 relative
                // slack for the float solve).
                let margin = if inside {
                    let m = constraint.margin(&region).unwrap();
                    assert!(m >= 0.0);
                    margins[index].push(m);
                    m
                } else {
                    0.0
                };
                for s in 0..8 {
                    let r = point_robot(&robot, &mut rng);
                    let pose: [f64; 6] = std::array::from_fn(|k| {
                        if s % 2 == 0 {
                            if rng.next_f64() < 0.5 {
                                region[k].lo()
                            } else {
                                region[k].hi()
                            }
                        } else {
                            rng.in_interval(region[k])
                        }
                    });
                    let g = r.gravity.mid();
                    let g = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
                    let holds_for = |applied: [f64; 6], with_weight_bound: bool| {
                        let Some(tau) = six_cable_tensions(&r, pose, applied) else {
                            return false;
                        };
                        tau.iter().zip(&r.cables).all(|(t, c)| {
                            let qb =
                                funis::interval::rotation_matrix_f64([pose[3], pose[4], pose[5]]);
                            let b = c.platform_point.mid();
                            let a = c.exit_point.mid();
                            let rho = (0..3)
                                .map(|i| {
                                    let x = a[i]
                                        - pose[i]
                                        - (0..3).map(|j| qb[i][j] * b[j]).sum::<f64>();
                                    x * x
                                })
                                .sum::<f64>()
                                .sqrt();
                            let bound = if with_weight_bound {
                                c.linear_mass.map_or(0.0, |m| m.mid() * g * rho)
                            } else {
                                0.0
                            };
                            if inside {
                                *t >= bound + margin - 1e-9 * t.abs().max(1.0)
                            } else {
                                *t >= bound
                            }
                        })
                    };
                    let holds = if index == 0 {
                        holds_for([0.0; 6], false)
                    } else {
                        [(-5.0, -5.0), (-5.0, 5.0), (5.0, -5.0), (5.0, 5.0)]
                            .iter()
                            .all(|&(fx, fy)| holds_for([fx, fy, 0.0, 0.0, 0.0, 0.0], true))
                    };
                    assert_eq!(
                        holds, inside,
                        "{file}, constraint {index}, box {region:?}, pose {pose:?}"
                    );
                }
            }
        }
    }
    // Both verdicts of both constraints were exercised, and most inside
    // boxes have a positive margin.
    assert!(
        decided.iter().flatten().all(|&n| n >= 20),
        "decided (outside, inside) per constraint: {decided:?}"
    );
    for m in &margins {
        let positive = m.iter().filter(|&&x| x > 0.0).count();
        assert!(
            2 * positive > m.len(),
            "{positive} of {} margins positive",
            m.len()
        );
    }
}

/// A constraint evaluated before all others (cost 0), to test what its
/// proofs imply for the others without their own evaluation.
struct First<'a>(&'a dyn funis::solver::Constraint);

impl funis::solver::Constraint for First<'_> {
    fn name(&self) -> &str {
        self.0.name()
    }
    fn cost(&self) -> u32 {
        0
    }
    fn evaluate(&self, region: &mut [Interval]) -> funis::solver::Verdict {
        self.0.evaluate(region)
    }
}

#[test]
fn what_wfw_implies_holds_at_sampled_points() {
    // CoGiRo (100 N ≤ τ) with tolerances, ±50 N and ±10 N·m: WFW inside
    // proves SEW and SECW (constraints::implications), which are then not
    // evaluated where WFW decides first. Both checked at sampled robots and
    // poses of every inside box by plain float models.
    use funis::constraints::{implications, ConstraintSpec, WrenchClosure, WrenchFeasible};
    use funis::robot::Geometry;
    use funis::solver::{pave, PaveSettings, Problem};
    use funis::statics::{is_wrench_closure_f64, nominal_weight_wrench, wrench_matrix};
    let robot = cogiro_with_tolerances();
    let wrench = [50.0, 50.0, 50.0, 10.0, 10.0, 10.0].map(|h| Interval::new(-h, h));
    let specs = [
        ConstraintSpec::Wfw { wrench },
        ConstraintSpec::Sew,
        ConstraintSpec::Secw,
    ];
    let pairs = implications(&specs, &robot);
    assert_eq!(pairs, vec![(0, 1), (0, 2), (2, 1)]);
    let wfw = WrenchFeasible::new(&robot, wrench);
    let first = First(&wfw);
    let sew = StaticEquilibrium::new(&robot);
    let secw = WrenchClosure::static_equilibrium_closed(&robot);
    let problem = Problem::new(vec![&first, &sew, &secw]).with_implications(&pairs);
    let d = 0.5f64.to_radians();
    let region = IntervalBox::new(
        [
            (-3.0, 3.0),
            (-2.0, 2.0),
            (1.0, 3.0),
            (-d, d),
            (-d, d),
            (-d, d),
        ]
        .map(|(lo, hi)| Interval::new(lo, hi))
        .to_vec(),
    );
    let settings = PaveSettings::new(vec![0.5, 0.5, 0.5, 0.02, 0.02, 0.02]);
    let paving = pave(&problem, &settings, region, &mut |_| true);
    assert!(!paving.inside.is_empty());
    let mut rng = Rng(47);
    for _ in 0..2_000 {
        let r = sample(&robot, &mut rng);
        let b = &paving.inside[rng.index(paving.inside.len())];
        let p = rng.in_box(b);
        let pose: [f64; 6] = std::array::from_fn(|i| p[i]);
        let sew_holds = tension_distribution(&r, pose, [0.0; 6], TensionMethod::LpSum).feasible;
        let w = wrench_matrix(&Geometry::nominal(&r), pose);
        let m = w.ncols();
        let mut augmented = w.insert_column(m, 0.0);
        augmented.set_column(m, &nominal_weight_wrench(&r, pose));
        assert!(sew_holds, "SEW fails in {b:?} at {pose:?}");
        assert!(
            is_wrench_closure_f64(&augmented),
            "SECW fails in {b:?} at {pose:?}"
        );
    }
}

#[test]
fn sew_paving_of_a_point_mass_is_sound() {
    // Four cables on a point mass (±2 mm on the exit points): decided by
    // its force rows (the moment rows freed by fictitious columns), checked
    // by a plain float LP of the full wrench matrix.
    let robot = read_robot(&example("point_mass/robot.toml")).unwrap();
    let region = common::position_box((-1.0, 5.0), (-1.0, 4.0), (0.0, 4.0));
    check(&robot, region, vec![0.2, 0.2, 0.2, 1.0, 1.0, 1.0], 53);
}
