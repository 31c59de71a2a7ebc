//! Criterion benches of the statics constraints in grid mode: IPAnema 2's
//! WCW at 451 poses of CASPR's grid (the plane z = 3 m, every other column and
//! every sixth row), at zero orientation and at CASPR's (xyz-Euler 30°, −30°, 5°,
//! as funis's roll–pitch–yaw 31.54°, −28.36°, −11.38°). One thread: the
//! per-pose cost. Run with `cargo bench -p funis --bench statics`.

use criterion::{criterion_group, criterion_main, Criterion};
use funis::constraints::WrenchClosure;
use funis::interval::Interval;
use funis::io::read_robot;
use funis::solver::{Constraint, Verdict};
use std::hint::black_box;
use std::path::PathBuf;

fn grid(angles_deg: [f64; 3]) -> Vec<[f64; 6]> {
    let a = angles_deg.map(f64::to_radians);
    let mut poses = Vec::new();
    for i in (0..81).step_by(2) {
        for j in (0..61).step_by(6) {
            let (x, y) = (-4.0 + 0.1 * f64::from(i), -3.0 + 0.1 * f64::from(j));
            poses.push([x, y, 3.0, a[0], a[1], a[2]]);
        }
    }
    poses
}

fn wcw_grid(c: &mut Criterion) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/ipanema2/robot.toml");
    let robot = read_robot(&path).expect("example robot");
    let wcw = WrenchClosure::new(&robot);
    for (name, angles) in [
        ("wcw_grid_ipanema2_zero_orientation", [0.0; 3]),
        (
            "wcw_grid_ipanema2_caspr_orientation",
            [31.542, -28.356, -11.375],
        ),
    ] {
        let poses = grid(angles);
        c.bench_function(&format!("{name}_{}", poses.len()), |b| {
            b.iter(|| {
                poses
                    .iter()
                    .filter(|p| {
                        wcw.evaluate(&mut black_box(p.map(Interval::point))) == Verdict::Inside
                    })
                    .count()
            })
        });
    }
}

criterion_group!(benches, wcw_grid);
criterion_main!(benches);
