//! Criterion benches of the point-wise elastic catenary: one forward
//! evaluation (end point from the force) and one inverse solve (force from
//! the chord and the unstretched length), over 1 000 seeded cables from
//! taut to very slack; and the catenary SEW over CoGiRo's pose boxes (its
//! existence proof, and the LP of its outside test where that fails). Run
//! with `cargo bench -p funis --bench catenary` (or `make bench`).

use criterion::{criterion_group, criterion_main, Criterion};
use funis::cable::{solve_end_force, CableProperties, Catenary};
use funis::constraints::CatenaryWorkspace;
use funis::interval::Interval;
use funis::io::read_robot;
use funis::robot::CableModel;
use funis::solver::{Constraint, Verdict};
use std::hint::black_box;
use std::path::PathBuf;

/// 1 000 cables: chords of 2–40 m at −60° to +30°, lengths from 0.999 to
/// 1.5 times the chord, steel-like properties.
fn cases() -> Vec<(CableProperties, [f64; 2], f64)> {
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..1000)
        .map(|_| {
            let c = 2.0 + 38.0 * next();
            let angle = (-60.0 + 90.0 * next()).to_radians();
            let slack = 0.999 + 0.501 * next();
            let props = CableProperties {
                weight_per_length: 0.064 * 9.81,
                axial_stiffness: 1.0e5 + 2.0e6 * next(),
            };
            (props, [c * angle.cos(), c * angle.sin()], slack * c)
        })
        .collect()
}

fn catenary(c: &mut Criterion) {
    let cases = cases();
    let solved: Vec<Catenary> = cases
        .iter()
        .map(|&(p, chord, l0)| solve_end_force(p, chord, l0).unwrap().0)
        .collect();
    c.bench_function("catenary/forward_1000", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for s in &solved {
                let e = black_box(s).end_point();
                acc += e[0] + e[1];
            }
            acc
        });
    });
    c.bench_function("catenary/inverse_1000", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for &(p, chord, l0) in &cases {
                let (s, _) = solve_end_force(black_box(p), black_box(chord), l0).unwrap();
                acc += s.force.horizontal;
            }
            acc
        });
    });
}

/// The catenary SEW (`examples/cogiro/sew_catenary.toml`'s constraint) on
/// the 16 boxes of 1 m × 0.625 m × 0.5 m × 1°³ that tile x ∈ [−2, 2], y ∈
/// [−1.25, 0], z ∈ [1, 2] m: boxes of the size its paving decides
/// (about half proven inside, the others left for their halves).
fn catenary_sew(c: &mut Criterion) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/cogiro/robot.toml");
    let mut robot = read_robot(&path).expect("example robot");
    robot.cable_model = CableModel::Catenary;
    let sew = CatenaryWorkspace::static_equilibrium(&robot);
    let angle = 0.5f64.to_radians();
    let boxes: Vec<Vec<Interval>> = (0..16)
        .map(|k| {
            let (x, y, z) = (
                -2.0 + f64::from(k % 4),
                -1.25 + 0.625 * f64::from(k / 4 % 2),
                1.0 + 0.5 * f64::from(k / 8),
            );
            let mut region = vec![
                Interval::new(x, x + 1.0),
                Interval::new(y, y + 0.625),
                Interval::new(z, z + 0.5),
            ];
            region.extend([Interval::new(-angle, angle); 3]);
            region
        })
        .collect();
    c.bench_function("catenary_sew/cogiro_boxes_16", |b| {
        b.iter(|| {
            boxes
                .iter()
                .filter(|r| sew.evaluate(&mut black_box((*r).clone())) == Verdict::Inside)
                .count()
        });
    });
}

criterion_group!(benches, catenary, catenary_sew);
criterion_main!(benches);
