//! Issue 19 item 6: structure-aware fuzzing of the readers. Robot and job
//! TOML documents are generated from the keys the readers know, each value
//! either a plausible one or a hostile one (NaN, ±∞, 1e308, wrong types and
//! lengths, negative widths); STL files are valid meshes mutated byte by byte,
//! truncated or given a wrong facet count. Every input must give a result or a
//! clean error: a panic fails the test (and the readers have no loop that
//! depends on a value, so a hang cannot come from them). Documents that parse
//! are run through a short analysis too, where the values meet the arithmetic.
//!
//! `FUNIS_FUZZ_SCALE` multiplies the case counts (default 1: about 10⁵ inputs
//! in well under a minute of release build).

mod common;

use common::example;
use funis::collision::{Mesh, Placement};
use funis::io::{parse_robot, Document};
use funis::job::parse_job;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use std::path::Path;
use std::sync::atomic::{AtomicU32, Ordering};

fn cases(n: u32) -> Config {
    let scale = std::env::var("FUNIS_FUZZ_SCALE")
        .ok()
        .and_then(|s| s.parse::<u32>().ok())
        .unwrap_or(1);
    Config {
        cases: n.saturating_mul(scale),
        failure_persistence: None,
        ..Config::default()
    }
}

/// A hostile or odd TOML value of any type.
fn hostile() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("-1e308".to_string()),
        Just("5e-324".to_string()),
        Just("-0.0".to_string()),
        Just("0".to_string()),
        Just("-1".to_string()),
        Just("9223372036854775807".to_string()),
        Just("true".to_string()),
        Just("\"\"".to_string()),
        Just("\"1 ± -1\"".to_string()),
        Just("\"nan ± 1\"".to_string()),
        Just("\"1e308 ± 1e308\"".to_string()),
        Just("\"segment\"".to_string()),
        Just("{}".to_string()),
        (-1e6f64..1e6).prop_map(|x| format!("{x:?}")),
        "[a-z±+ .0-9-]{0,8}".prop_map(|s| format!("{s:?}")),
    ];
    leaf.prop_recursive(2, 8, 4, |inner| {
        prop::collection::vec(inner, 0..5).prop_map(|v| format!("[{}]", v.join(", ")))
    })
}

/// A plausible value for `key`, or (one time in four) a hostile one.
fn value_for(key: &'static str) -> BoxedStrategy<String> {
    let good: BoxedStrategy<String> = match key {
        "exit_point" | "platform_point" | "centre_of_mass" | "position_point" => {
            prop::array::uniform3(-10.0f64..10.0)
                .prop_map(|p| format!("[{:?}, {:?}, {:?}]", p[0], p[1], p[2]))
                .boxed()
        }
        "position" | "orientation" | "orientation_deg" | "wrench" => {
            let n = if key == "wrench" { 6 } else { 3 };
            prop::collection::vec((-3.0f64..3.0, 0.0f64..2.0), n..=n)
                .prop_map(|v| {
                    let items: Vec<_> = v
                        .iter()
                        .map(|(a, w)| format!("[{a:?}, {:?}]", a + w))
                        .collect();
                    format!("[{}]", items.join(", "))
                })
                .boxed()
        }
        "cable_model" => prop_oneof![
            Just("\"segment\""),
            Just("\"elastic\""),
            Just("\"catenary\"")
        ]
        .prop_map(String::from)
        .boxed(),
        "length_unit" => prop_oneof![Just("\"m\""), Just("\"mm\""), Just("\"cm\"")]
            .prop_map(String::from)
            .boxed(),
        "kind" => prop_oneof![Just("\"cable_length\""), Just("\"wfw\""), Just("\"nope\"")]
            .prop_map(String::from)
            .boxed(),
        "platform_mesh" | "obstacle_mesh" => prop_oneof![
            Just(format!(
                "{:?}",
                example("obstacle/platform.stl").display().to_string()
            )),
            Just(format!(
                "{:?}",
                example("obstacle/pillar.stl").display().to_string()
            )),
            Just("\"missing.stl\"".to_string()),
        ]
        .boxed(),
        "bisection" => prop_oneof![Just("\"largest-first\""), Just("\"smear\""), Just("\"x\"")]
            .prop_map(String::from)
            .boxed(),
        "traversal" => prop_oneof![Just("\"certify\""), Just("\"exhaustive\"")]
            .prop_map(String::from)
            .boxed(),
        "name" | "dir" => "[a-z]{1,6}".prop_map(|s| format!("{s:?}")).boxed(),
        "max_boxes" | "batch_size" | "counterexamples" => "[0-9]{1,3}".boxed(),
        "gravity" => (9.0f64..10.0).prop_map(|g| format!("{g:?}")).boxed(),
        "exit_point_tolerance" | "platform_point_tolerance" | "profile_error" | "cable_radius" => {
            (0.0f64..0.05).prop_map(|x| format!("{x:?}")).boxed()
        }
        "max_deg" | "min_deg" | "eps_orientation_deg" => {
            (0.5f64..60.0).prop_map(|x| format!("{x:?}")).boxed()
        }
        "obstacle_translation" => prop::array::uniform3(-5.0f64..5.0)
            .prop_map(|p| format!("[{:?}, {:?}, {:?}]", p[0], p[1], p[2]))
            .boxed(),
        _ => prop_oneof![
            (0.0f64..1e4).prop_map(|x| format!("{x:?}")),
            (0.0f64..10.0, 0.0f64..1.0).prop_map(|(x, t)| format!("\"{x:?} ± {t:?}\"")),
        ]
        .boxed(),
    };
    prop_oneof![40 => good, 1 => hostile()].boxed()
}

/// A TOML table body: the `required` keys (each dropped now and then), some
/// of the `optional` ones, and now and then a misspelt one.
fn table(
    required: &'static [&'static str],
    optional: &'static [&'static str],
) -> BoxedStrategy<String> {
    let entry = |k: &'static str, p: f64| {
        prop::option::weighted(p, value_for(k).prop_map(move |v| format!("{k} = {v}"))).boxed()
    };
    let entries: Vec<BoxedStrategy<Option<String>>> = required
        .iter()
        .map(|&k| entry(k, 0.98))
        .chain(optional.iter().map(|&k| entry(k, 0.4)))
        .collect();
    (entries, prop::option::weighted(0.02, hostile()))
        .prop_map(|(lines, extra)| {
            let mut lines: Vec<String> = lines.into_iter().flatten().collect();
            if let Some(v) = extra {
                lines.push(format!("unknwon_key = {v}"));
            }
            lines.join("\n")
        })
        .boxed()
}

/// The optional keys of a cable (the reader's list, without the required ones).
fn optional_cable_keys() -> &'static [&'static str] {
    static KEYS: std::sync::OnceLock<Vec<&'static str>> = std::sync::OnceLock::new();
    KEYS.get_or_init(|| {
        funis::io::CABLE_KEYS
            .iter()
            .copied()
            .filter(|k| !["exit_point", "platform_point", "length_max"].contains(k))
            .collect()
    })
}

fn robot_document() -> impl Strategy<Value = String> {
    (
        table(&[], &["name", "gravity", "cable_model", "length_unit"]),
        prop::option::weighted(0.98, table(&["mass"], &["centre_of_mass"])),
        prop::option::weighted(0.5, table(&["length_max"], optional_cable_keys())),
        prop::collection::vec(
            table(
                &["exit_point", "platform_point", "length_max"],
                optional_cable_keys(),
            ),
            1..9,
        ),
    )
        .prop_map(|(root, platform, defaults, cables)| {
            let mut text = format!("{root}\n");
            if let Some(p) = platform {
                text += &format!("[platform]\n{p}\n");
            }
            if let Some(d) = defaults {
                text += &format!("[cable_defaults]\n{d}\n");
            }
            for c in cables {
                text += &format!("[[cable]]\n{c}\n");
            }
            text
        })
}

/// A `[[constraint]]` table: one kind and the keys it takes.
fn constraint() -> BoxedStrategy<String> {
    let kind =
        |k: &'static str, required: &'static [&'static str], optional: &'static [&'static str]| {
            table(required, optional).prop_map(move |t| format!("kind = \"{k}\"\n{t}"))
        };
    prop_oneof![
        kind("cable_length", &[], &[]),
        kind("inclination", &["max_deg"], &["min_deg"]),
        kind("sew", &[], &[]),
        kind("wcw", &[], &[]),
        kind("secw", &[], &[]),
        kind("wfw", &[], &["wrench"]),
        kind("cable_cable", &[], &["cable_radius"]),
        kind(
            "platform_obstacle",
            &["platform_mesh", "obstacle_mesh", "profile_error"],
            &["obstacle_translation"]
        ),
        kind(
            "cable_obstacle",
            &["obstacle_mesh", "profile_error"],
            &["obstacle_translation", "cable_radius"]
        ),
        table(&["kind"], &["max_deg", "wrench", "cable_radius"]),
    ]
    .boxed()
}

fn job_document() -> impl Strategy<Value = String> {
    let robot = format!(
        "robot = {:?}",
        example("point_mass/robot.toml").display().to_string()
    );
    (
        table(&[], &["name", "cable_model"]),
        prop::option::weighted(
            0.98,
            table(&["position"], &["orientation", "orientation_deg"]),
        ),
        prop::collection::vec(constraint(), 1..3),
        prop::option::weighted(
            0.7,
            table(
                &[],
                &[
                    "eps_position",
                    "eps_orientation_deg",
                    "bisection",
                    "traversal",
                    "max_boxes",
                    "max_time_s",
                    "batch_size",
                    "counterexamples",
                ],
            ),
        ),
        prop::option::weighted(0.5, table(&["dir"], &[])),
    )
        .prop_map(move |(root, ws, constraints, solver, output)| {
            let mut text = format!("{robot}\n{root}\n");
            if let Some(w) = ws {
                text += &format!("[workspace]\n{w}\n");
            }
            for c in constraints {
                text += &format!("[[constraint]]\n{c}\n");
            }
            if let Some(s) = solver {
                text += &format!("[solver]\n{s}\n");
            }
            if let Some(o) = output {
                text += &format!("[output]\n{o}\n");
            }
            text
        })
}

/// Runs `parse` on `n` documents of `documents` and checks that enough of
/// them parse for the fuzzing to reach past the first key (1 % at least).
fn fuzz_reader<T, E>(
    what: &str,
    n: u32,
    documents: impl Strategy<Value = String>,
    parse: impl Fn(&Document) -> Result<T, E>,
) {
    let parsed = AtomicU32::new(0);
    let mut runner = TestRunner::new(cases(n));
    runner
        .run(&documents, |text| {
            if parse(&Document::from_text(Path::new("fuzz.toml"), &text)).is_ok() {
                parsed.fetch_add(1, Ordering::Relaxed);
            }
            Ok(())
        })
        .unwrap();
    let (parsed, cases) = (parsed.load(Ordering::Relaxed), runner.config().cases);
    eprintln!("{what} read: {parsed} of {cases}");
    assert!(
        parsed * 100 > cases,
        "too few valid {what}: the fuzzing is shallow"
    );
}

#[test]
fn robot_files_give_a_robot_or_an_error() {
    fuzz_reader("robots", 40_000, robot_document(), parse_robot);
}

#[test]
fn job_files_give_a_job_or_an_error() {
    fuzz_reader("jobs", 40_000, job_document(), parse_job);
}

/// The jobs that parse, analysed for a few boxes: the values reach the
/// constraints' arithmetic, the meshes and the counterexample search.
#[test]
fn jobs_that_parse_analyse_or_fail_cleanly() {
    let mut runner = TestRunner::new(cases(600));
    runner
        .run(&job_document(), |text| {
            if let Ok(mut job) = parse_job(&Document::from_text(Path::new("fuzz.toml"), &text)) {
                job.checkpoint = None;
                job.settings.max_boxes = Some(12);
                job.settings.max_time_s = Some(5.0);
                job.settings.counterexamples = job.settings.counterexamples.min(4);
                let _ = job.run(None, false, &mut |_| true);
            }
            Ok(())
        })
        .unwrap();
}

/// A closed binary STL box, the seed of the mutations.
fn box_stl() -> Vec<u8> {
    let (v, t) = funis::collision::box_mesh([0.0; 3], [1.0, 2.0, 0.5]);
    let mut bytes = vec![0u8; 80];
    bytes.extend((t.len() as u32).to_le_bytes());
    for f in &t {
        bytes.extend([0u8; 12]);
        for &i in f {
            for c in v[i as usize] {
                bytes.extend((c as f32).to_le_bytes());
            }
        }
        bytes.extend([0u8; 2]);
    }
    bytes
}

#[test]
fn stl_files_give_a_mesh_or_an_error() {
    let seed = box_stl();
    let n = seed.len();
    let special = prop_oneof![
        Just(f32::NAN),
        Just(f32::INFINITY),
        Just(f32::MAX),
        Just(0.0f32),
        Just(-0.0f32),
        Just(1e-40f32),
        any::<f32>(),
    ];
    let mutation = (
        prop::collection::vec((0..n, any::<u8>()), 0..6),
        prop::collection::vec((0..n / 4, special), 0..4),
        prop::option::weighted(0.2, 0..n + 8),
        prop::option::weighted(0.1, any::<u32>()),
        prop::bool::weighted(0.1),
    );
    let mut runner = TestRunner::new(cases(20_000));
    runner
        .run(&mutation, |(bytes, floats, cut, count, ascii)| {
            let mut stl = seed.clone();
            for (i, b) in bytes {
                stl[i] = b;
            }
            for (k, x) in floats {
                let at = (84 + 4 * k).min(n - 4);
                stl[at..at + 4].copy_from_slice(&x.to_le_bytes());
            }
            if let Some(c) = count {
                stl[80..84].copy_from_slice(&c.to_le_bytes());
            }
            if let Some(c) = cut {
                stl.truncate(c);
            }
            if ascii {
                stl = format!(
                    "solid x\nfacet normal 0 0 0\nouter loop\nvertex {} 0 0\nendloop\nendfacet\n",
                    stl.len()
                )
                .into_bytes();
            }
            let _ = Mesh::from_stl_bytes(Path::new("fuzz.stl"), &stl, Placement::default(), 0.001);
            Ok(())
        })
        .unwrap();
}

/// The robots that parse, analysed for a few boxes of a pose box around 1 m
/// below their exit points' centre, for every statics constraint: the values
/// (stiffnesses, masses, tolerances, units) reach the arithmetic.
#[test]
fn robots_that_parse_analyse_or_fail_cleanly() {
    use funis::constraints::ConstraintSpec;
    use funis::interval::IntervalBox;
    use funis::job::Job;
    use funis::solver::PaveSettings;
    let specs: Vec<ConstraintSpec> = ["cable_length", "sew", "wcw", "wfw"]
        .iter()
        .map(|k| ConstraintSpec::from_pairs(k, &[], Path::new(".")).unwrap())
        .collect();
    let mut runner = TestRunner::new(cases(2000));
    runner
        .run(&robot_document(), |text| {
            let Ok(robot) = parse_robot(&Document::from_text(Path::new("fuzz.toml"), &text)) else {
                return Ok(());
            };
            let region = IntervalBox::from_bounds(
                &[-0.1, -0.1, -1.1, -0.05, -0.05, -0.05],
                &[0.1, 0.1, -0.9, 0.05, 0.05, 0.05],
            )
            .unwrap();
            let mut settings = PaveSettings::new(vec![0.05, 0.05, 0.05, 0.02, 0.02, 0.02]);
            settings.max_boxes = Some(8);
            settings.counterexamples = 2;
            let job = Job::for_region(robot, specs.clone(), region, settings);
            let _ = job.run(None, false, &mut |_| true);
            Ok(())
        })
        .unwrap();
}
