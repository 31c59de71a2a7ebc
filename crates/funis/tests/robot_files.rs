//! Robot and job files: the bundled examples load, and bad files give errors
//! that name the file, the line, the key and what is expected.

mod common;

use common::example;
use funis::io::{parse_robot, read_robot, Document, FileError};
use funis::job::{parse_job, read_job};
use std::path::Path;

fn robot_error(text: &str) -> String {
    let doc = Document::from_text(Path::new("bad.toml"), text);
    parse_robot(&doc)
        .expect_err("the file is invalid")
        .to_string()
}

const GOOD: &str = r#"
[platform]
mass = 2.0

[[cable]]
exit_point = [0, 0, 3]
platform_point = [0, 0, 0]
length_max = 5
"#;

#[test]
fn examples_load() {
    for r in [
        "thesis6/robot.toml",
        "cogiro/robot.toml",
        "point_mass/robot.toml",
    ] {
        let robot = read_robot(&example(r)).unwrap_or_else(|e| panic!("{r}: {e}"));
        assert!(robot.n_cables() >= 4);
    }
    for j in [
        "thesis6/analysis.toml",
        "thesis6/analysis_small.toml",
        "cogiro/analysis.toml",
        "point_mass/analysis.toml",
    ] {
        read_job(&example(j)).unwrap_or_else(|e| panic!("{j}: {e}"));
    }
}

#[test]
fn tolerances_and_intervals_are_read_soundly() {
    let robot = read_robot(&example("thesis6/robot.toml")).unwrap();
    let a = robot.cables[0].exit_point;
    assert!(a[0].lo() <= -10.025 && a[0].hi() >= -9.975 && a[0].hi() < -9.97);
    let cogiro = read_robot(&example("cogiro/robot.toml")).unwrap();
    let k = cogiro.cables[0].axial_stiffness.unwrap();
    assert!(k.lo() <= 139_486.7 && k.hi() >= 984_612.0);
    let pm = read_robot(&example("point_mass/robot.toml")).unwrap();
    let l = pm.cables[0].length_max;
    assert!(l.lo() <= 4.49 && l.hi() >= 4.51);
    assert_eq!(
        parse_robot(&Document::from_text(Path::new("g.toml"), GOOD))
            .unwrap()
            .cables[0]
            .length_max
            .lo(),
        5.0
    );
}

#[test]
fn errors_name_line_key_and_expectation() {
    let e = robot_error(&GOOD.replace("length_max = 5", "length_max = 5\nlenght_min = 1"));
    assert!(
        e.starts_with("bad.toml:9: `cable[0].lenght_min`: unknown key"),
        "{e}"
    );
    let e = robot_error(&GOOD.replace("length_max = 5", ""));
    assert!(
        e.contains("bad.toml:5: `cable[0]`: missing key `length_max`"),
        "{e}"
    );
    let e = robot_error(&GOOD.replace("exit_point = [0, 0, 3]", "exit_point = [0, 3]"));
    assert!(
        e.contains("bad.toml:6: `cable[0].exit_point`: expected three coordinates"),
        "{e}"
    );
    let e = robot_error(&GOOD.replace("mass = 2.0", "mass = \"2 ± x\""));
    assert!(
        e.contains("bad.toml:3: `platform.mass`") && e.contains("value ± tolerance"),
        "{e}"
    );
    let e = robot_error(&GOOD.replace("mass = 2.0", "mass = [3, 1]"));
    assert!(e.contains("lo > hi"), "{e}");
    let e = robot_error(&GOOD.replace("mass = 2.0", "mass = -1"));
    assert!(e.contains("must lie in"), "{e}");
    let e = robot_error("[platform\nmass = 1");
    assert!(e.starts_with("bad.toml:1: TOML syntax error"), "{e}");
    let e = robot_error(&GOOD.replace("[platform]\nmass = 2.0\n", ""));
    assert!(e.contains("missing key `platform`"), "{e}");
}

#[test]
fn job_errors_name_the_key() {
    let robot = example("point_mass/robot.toml");
    let job = |body: &str| {
        let text = format!("robot = {:?}\n{body}", robot.display().to_string());
        let doc = Document::from_text(Path::new("job.toml"), &text);
        parse_job(&doc)
            .map(|_| ())
            .map_err(|e: FileError| e.to_string())
    };
    let ws = "[workspace]\nposition = [[0, 1], [0, 1], [0, 1]]\n";
    assert!(job(&format!("{ws}[[constraint]]\nkind = \"cable_length\"\n")).is_ok());
    let e = job(&format!("{ws}[[constraint]]\nkind = \"cable_lenght\"\n")).unwrap_err();
    assert!(
        e.contains("job.toml:5: `constraint[0].kind`: unknown constraint"),
        "{e}"
    );
    let e = job(&format!("{ws}[[constraint]]\nkind = \"inclination\"\n")).unwrap_err();
    assert!(e.contains("max_deg"), "{e}");
    let e = job(&format!(
        "{ws}[[constraint]]\nkind = \"cable_length\"\n[solver]\nbisection = \"middle\"\n"
    ))
    .unwrap_err();
    assert!(
        e.contains("job.toml:7: `solver.bisection`") && e.contains("largest-first"),
        "{e}"
    );
    let e =
        job("[workspace]\nposition = [[0, 1], [0, 1]]\n[[constraint]]\nkind = \"cable_length\"\n")
            .unwrap_err();
    assert!(
        e.contains("`workspace.position`: expected three values for x, y, z (m)"),
        "{e}"
    );
    let doc = Document::from_text(Path::new("j.toml"), "robot = \"nowhere.toml\"\n");
    let e = parse_job(&doc).unwrap_err().to_string();
    assert!(
        e.contains("j.toml:1: `robot`: robot file") && e.contains("not found"),
        "{e}"
    );
}

/// Issue 12: a job file where a robot file is expected, and the reverse,
/// are named for what they are.
#[test]
fn a_job_is_not_a_robot_and_a_robot_is_not_a_job() {
    let job = std::fs::read_to_string(example("thesis6/analysis.toml")).unwrap();
    let doc = Document::from_text(Path::new("analysis.toml"), &job);
    let e = parse_robot(&doc).unwrap_err().to_string();
    assert!(
        e.contains("this is a job file") && e.contains("a robot file is expected"),
        "{e}"
    );
    let robot = std::fs::read_to_string(example("thesis6/robot.toml")).unwrap();
    let doc = Document::from_text(Path::new("robot.toml"), &robot);
    let e = parse_job(&doc).unwrap_err().to_string();
    assert!(
        e.contains("this is a robot file") && e.contains("a job file is expected"),
        "{e}"
    );
}

/// Issue 19 item 1: `length_unit = "mm"` reads every length of the file in
/// millimetres; the enclosures hold the values written, in metres, and the
/// forces and the linear mass keep their units.
#[test]
fn lengths_in_millimetres_are_enclosed_in_metres() {
    let mm = r#"
length_unit = "mm"
[platform]
mass = 2.0
centre_of_mass = [0, 0, -100]
[[cable]]
exit_point = [1000.5, 0, 3000]
exit_point_tolerance = 0.5
platform_point = [100, 0, 0]
length_max = 5000
diameter = 4
linear_mass = 0.064
tension_max = 1000
"#;
    let robot = parse_robot(&Document::from_text(Path::new("mm.toml"), mm)).unwrap();
    let c = &robot.cables[0];
    assert!(c.exit_point[0].contains(1.0) && c.exit_point[0].contains(1.001));
    assert!(c.exit_point[0].hi() - c.exit_point[0].lo() < 1.0001e-3);
    assert!(c.exit_point[2].contains(3.0) && c.platform_point[0].contains(0.1));
    assert!(c.length_max.contains(5.0) && c.diameter.unwrap().contains(0.004));
    assert!(robot.platform.centre_of_mass[2].contains(-0.1));
    assert!(c.linear_mass.unwrap().contains(0.064) && c.tension_max.unwrap().contains(1000.0));
    // Exact zeros stay exact (a point mass's structure depends on them).
    assert!(c.platform_point[1] == funis::interval::Interval::ZERO);
    assert!(robot.platform.centre_of_mass[0] == funis::interval::Interval::ZERO);
    let e = robot_error(&mm.replace("\"mm\"", "\"inch\""));
    assert!(e.contains("length_unit") && e.contains("\"mm\""), "{e}");
}

/// Issue 19 item 4: `axial_stiffness = 0` was accepted by `check` and refused
/// later without file or line (or ended in a panic of the box model); a
/// bound without upper limit is not printed as a 309-digit float.
#[test]
fn a_zero_stiffness_and_a_negative_length_are_refused_where_written() {
    let e = robot_error(&GOOD.replace("length_max = 5", "length_max = 5\naxial_stiffness = 0"));
    assert!(
        e.contains("bad.toml:9: `cable[0].axial_stiffness`") && e.contains("> 0 N"),
        "{e}"
    );
    let e = robot_error(&GOOD.replace("length_max = 5", "length_max = -5"));
    assert!(e.contains("must be ≥ 0.0") && e.len() < 160, "{e}");
}
