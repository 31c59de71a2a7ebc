//! Decided boxes stored in Parquet parts (issue 17, item 1): a job that
//! holds only a few boxes in memory gives the analysis of the same job in
//! memory — the same boxes in the same order, verdict, counts, volumes,
//! witness and counterexample — resumes from its checkpoint with nothing
//! lost or counted twice, and refuses parts that are not the ones it wrote.

mod common;

use common::example;
use funis::analysis::Analysis;
use funis::interval::{Interval, IntervalBox};
use funis::job::{
    decode_part, encode_part, parts_dir, read_checkpoint, read_job, Job, PartStore, SettingsChange,
};
use funis::solver::{LeafStore, Leaves, OutsideBox, PendingBox, Status};
use std::path::{Path, PathBuf};

fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("funis-parts-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn job(path: &str, dir: &Path, boxes_in_memory: u64) -> Job {
    read_job(&example(path))
        .unwrap()
        .with_settings(SettingsChange {
            output_dir: Some(dir.to_path_buf()),
            boxes_in_memory: Some(boxes_in_memory),
            ..SettingsChange::default()
        })
}

/// Every decided box of `analysis`, read back from its parts, then those in
/// memory, by kind.
fn all_leaves(job: &Job, analysis: &Analysis) -> Leaves {
    let store = PartStore::new(parts_dir(&job.output_dir), job.task.region.dim(), 1, 1.0);
    let mut all = Leaves::default();
    for part in &analysis.paving.stored.parts {
        let l = store.read(part).unwrap();
        all.inside.extend(l.inside);
        all.outside.extend(l.outside);
        all.undetermined.extend(l.undetermined);
    }
    let p = &analysis.paving;
    all.inside.extend(p.inside.iter().cloned());
    all.outside.extend(p.outside.iter().cloned());
    all.undetermined.extend(p.undetermined.iter().cloned());
    all
}

fn assert_same(a: &Analysis, b: &Analysis, leaves_a: &Leaves, leaves_b: &Leaves) {
    assert_eq!(a.verdict, b.verdict);
    assert_eq!(a.witness, b.witness);
    assert_eq!(a.counterexample, b.counterexample);
    assert_eq!(a.paving.counts(), b.paving.counts());
    let (va, vb) = (a.paving.volumes(), b.paving.volumes());
    for (x, y) in [
        (va.inside, vb.inside),
        (va.outside, vb.outside),
        (va.undetermined, vb.undetermined),
    ] {
        assert!((x - y).abs() <= 1e-12 * va.total, "{x} vs {y}");
    }
    assert_eq!(leaves_a, leaves_b);
}

#[test]
fn a_paving_in_parts_is_the_paving_in_memory() {
    // Not certifiable: outside, inside and undetermined boxes, and a
    // counterexample searched among undetermined boxes read back.
    for path in ["thesis6/sew_tolerances.toml", "cogiro/secw.toml"] {
        let (d1, d2) = (folder("memory"), folder("parts"));
        let in_memory = job(path, &d1, u64::MAX);
        let in_parts = job(path, &d2, 20);
        let a = in_memory.run(None, false, &mut |_| true).unwrap();
        let b = in_parts.run(None, false, &mut |_| true).unwrap();
        assert!(a.paving.stored.is_empty());
        assert!(
            b.paving.stored.parts.len() >= 2,
            "{path}: {} parts",
            b.paving.stored.parts.len()
        );
        assert!(b.paving.inside.is_empty() && b.paving.outside.is_empty());
        assert!(b.margins.is_empty() && b.diagnosis.is_none());
        assert_same(
            &a,
            &b,
            &all_leaves(&in_memory, &a),
            &all_leaves(&in_parts, &b),
        );
        // The checkpoint lists the parts and holds no decided box.
        let cp = read_checkpoint(&d2.join("checkpoint.json")).unwrap();
        assert_eq!(cp.paving.stored, b.paving.stored);
        assert!(cp.paving.inside.is_empty() && cp.paving.undetermined.is_empty());
        for d in [d1, d2] {
            std::fs::remove_dir_all(d).unwrap();
        }
    }
}

#[test]
fn a_run_in_parts_stopped_and_resumed_is_the_uninterrupted_run() {
    let path = "thesis6/sew_tolerances.toml";
    let (d1, d2) = (folder("whole"), folder("resumed"));
    let whole = job(path, &d1, 100);
    let a = whole.run(None, false, &mut |_| true).unwrap();
    let mut stopped = job(path, &d2, 100);
    stopped.settings.max_boxes = Some(5_000);
    let first = stopped.run(None, false, &mut |_| true).unwrap();
    assert_eq!(first.paving.status, Status::BoxBudgetExhausted);
    assert!(!first.paving.stored.is_empty());
    // A part written after the checkpoint (a run killed before its next
    // one) is not the checkpoint's: it is removed, and written again.
    let stale = parts_dir(&d2).join("part-000999.parquet");
    std::fs::write(&stale, b"stale").unwrap();
    let resumed = job(path, &d2, 100);
    let cp = read_checkpoint(&d2.join("checkpoint.json")).unwrap();
    let b = resumed.run(Some(cp), false, &mut |_| true).unwrap();
    assert!(!stale.exists());
    assert_eq!(b.paving.status, Status::Complete);
    assert_same(&a, &b, &all_leaves(&whole, &a), &all_leaves(&resumed, &b));
    // A part changed after the checkpoint is refused on resume.
    let cp = read_checkpoint(&d2.join("checkpoint.json")).unwrap();
    let part = parts_dir(&d2).join(&cp.paving.stored.parts[0].name);
    let mut bytes = std::fs::read(&part).unwrap();
    let k = bytes.len() / 2;
    bytes[k] ^= 1;
    std::fs::write(&part, bytes).unwrap();
    let e = resumed
        .run(Some(cp), false, &mut |_| true)
        .unwrap_err()
        .to_string();
    assert!(e.contains("digest"), "{e}");
    // A paving in parts is not refined (its undetermined boxes are on disk).
    let cp = read_checkpoint(&d2.join("checkpoint.json")).unwrap();
    let e = resumed
        .run(Some(cp), true, &mut |_| true)
        .unwrap_err()
        .to_string();
    assert!(e.contains("refinement"), "{e}");
    for d in [d1, d2] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

#[test]
fn parts_round_trip_every_bound_exactly() {
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 20.0 - 10.0
    };
    let mut region = || {
        IntervalBox(
            (0..7)
                .map(|_| {
                    let (a, b) = (next(), next());
                    Interval::new(a.min(b), a.max(b))
                })
                .collect(),
        )
    };
    let leaves = Leaves {
        inside: (0..50).map(|_| region()).collect(),
        outside: (0..40)
            .map(|k| OutsideBox {
                region: region(),
                constraint: k % 5,
            })
            .collect(),
        undetermined: (0..30)
            .map(|k| PendingBox {
                region: region(),
                proven: u64::MAX >> k,
                next_dim: k as u32 % 7,
            })
            .collect(),
    };
    let bytes = encode_part(&leaves, 7).unwrap();
    assert_eq!(decode_part(bytes.clone(), 7).unwrap(), leaves);
    assert!(decode_part(bytes, 6).is_err());
    assert!(decode_part(b"not parquet".to_vec(), 7).is_err());
}
