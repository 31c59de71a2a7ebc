//! Criterion benches: interval operations, the GW constraint on one pose box,
//! and a small GW paving of the thesis's robot. Seeded inputs; run with
//! `cargo bench -p funis --bench geometric_workspace` (or `make bench`).

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use funis::constraints::CableLength;
use funis::interval::{IVec3, Interval, IntervalBox, RotationBox};
use funis::io::read_robot;
use funis::solver::{pave, Constraint, PaveSettings, Problem};
use std::hint::black_box;
use std::path::PathBuf;

fn inputs(n: usize) -> Vec<Interval> {
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    (0..n)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let c = (state >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0;
            Interval::new(c - 0.01, c + 0.01)
        })
        .collect()
}

fn thesis6_region() -> IntervalBox {
    let d = |x: f64| x.to_radians();
    IntervalBox::new(vec![
        Interval::new(-3.0, 3.0),
        Interval::new(-2.0, -0.5),
        Interval::new(-24.0, -18.0),
        Interval::new(d(-1.0), d(16.0)),
        Interval::new(d(-11.0), d(11.0)),
        Interval::new(d(-1.0), d(11.0)),
    ])
}

fn interval_ops(c: &mut Criterion) {
    let xs = inputs(1024);
    let mut g = c.benchmark_group("interval_op");
    g.bench_function("add", |b| {
        b.iter(|| {
            xs.windows(2)
                .fold(Interval::ZERO, |acc, w| acc + black_box(w[0]) + w[1])
        })
    });
    g.bench_function("mul", |b| {
        b.iter(|| {
            xs.windows(2)
                .map(|w| black_box(w[0]) * w[1])
                .fold(Interval::ZERO, |a, x| a.hull(x))
        })
    });
    g.bench_function("sqr", |b| {
        b.iter(|| {
            xs.iter()
                .map(|x| black_box(*x).sqr())
                .fold(Interval::ZERO, |a, x| a.hull(x))
        })
    });
    g.bench_function("sin", |b| {
        b.iter(|| {
            xs.iter()
                .map(|x| black_box(*x).sin())
                .fold(Interval::ZERO, |a, x| a.hull(x))
        })
    });
    g.finish();
}

fn gw_constraint(c: &mut Criterion) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/thesis6/robot.toml");
    let robot = read_robot(&root).expect("example robot");
    let gw = CableLength::new(&robot);
    let mut small = thesis6_region();
    for (k, x) in small.0.iter_mut().enumerate() {
        let w = if k < 3 { 0.025 } else { 0.0175 };
        *x = Interval::new(x.mid() - w, x.mid() + w);
    }
    c.bench_function("gw_evaluate_small_box_6_cables", |b| {
        b.iter_batched(
            || small.0.clone(),
            |mut r| black_box(gw.evaluate(&mut r)),
            BatchSize::SmallInput,
        )
    });
    let angles = [small.0[3], small.0[4], small.0[5]];
    c.bench_function("rotation_box_new", |b| {
        b.iter(|| RotationBox::new(black_box(angles)))
    });
    // The six platform points of the thesis's robot (with their tolerances)
    // rotated over the box: tight (monotonicity) and natural enclosures.
    let points: Vec<_> = robot.cables.iter().map(|c| c.platform_point).collect();
    type Enclosure = fn(&RotationBox, &IVec3) -> IVec3;
    let enclosures: [(&str, Enclosure); 2] = [
        ("rotation_box_rotate_6_points", RotationBox::rotate),
        (
            "rotation_box_rotate_natural_6_points",
            RotationBox::rotate_natural,
        ),
    ];
    for (name, rotate) in enclosures {
        c.bench_function(name, |b| {
            b.iter(|| {
                let r = RotationBox::new(black_box(angles));
                points
                    .iter()
                    .map(|p| rotate(&r, p)[0])
                    .fold(Interval::ZERO, |a, x| a.hull(x))
            })
        });
    }
    let mut robot_crossing = robot.clone();
    for cable in &mut robot_crossing.cables {
        cable.length_min = Interval::point(21.0);
        cable.length_max = Interval::point(27.0);
    }
    let gw_crossing = CableLength::new(&robot_crossing);
    let d = 8f64.to_radians();
    let settings = PaveSettings::new(vec![0.4, 0.4, 0.4, d, d, d]);
    let mut g = c.benchmark_group("paving");
    g.sample_size(10);
    g.bench_function("gw_thesis6_large_eps_0.4m_8deg", |b| {
        b.iter(|| {
            pave(
                &Problem::new(vec![&gw_crossing]),
                &settings,
                thesis6_region(),
                &mut |_| true,
            )
            .evaluated
        })
    });
    g.finish();
}

criterion_group!(benches, interval_ops, gw_constraint);
criterion_main!(benches);
