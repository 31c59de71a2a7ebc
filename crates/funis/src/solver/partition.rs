//! Whether the boxes of a paving partition its initial box exactly (issue
//! 12, item 6): a paving read back from a checkpoint is trusted only if no
//! part of the workspace is missing, covered twice or outside it — a dropped
//! pending box would otherwise let a resumed run conclude "valid" over
//! volume nobody examined.
//!
//! Every paving the paver makes is a *guillotine* partition: bisections cut
//! a box in two by a plane, and the slabs a contraction removes
//! ([`crate::interval::IntervalBox::difference`]) are cut off one plane at a
//! time. So the check needs no volume arithmetic (whose rounding could hide
//! a thin gap): it looks for a plane crossing no box, splits there, and
//! recurses, until each part is exactly one box; comparisons of floats are
//! exact. Boxes are kept sorted along every dimension through the splits
//! (stable partitions), so each level costs a linear pass per dimension.

use crate::interval::{Interval, IntervalBox};

/// A part of the initial box and the boxes in it, sorted along every active
/// dimension.
type Node = (IntervalBox, Vec<Vec<u32>>);

/// The boxes' bounds in flat arrays (box-major: each sweep reads them many
/// times) and the active dimensions.
struct Bounds {
    lo: Vec<f64>,
    hi: Vec<f64>,
    dim: usize,
    active: Vec<usize>,
}

impl Bounds {
    fn lo(&self, k: u32, d: usize) -> f64 {
        self.lo[k as usize * self.dim + d]
    }

    fn hi(&self, k: u32, d: usize) -> f64 {
        self.hi[k as usize * self.dim + d]
    }

    /// The node's two halves across its clean cut nearest the middle (in
    /// the first dimension that has one), or nothing when it is one box.
    fn split(&self, (region, lists): Node) -> Result<Option<[Node; 2]>, String> {
        let n = lists.first().map_or(0, Vec::len);
        if n == 0 {
            return Err(format!("no box covers {region:?}"));
        }
        if n == 1 {
            let k = lists[0][0];
            let exact = self
                .active
                .iter()
                .all(|&d| self.lo(k, d) == region.0[d].lo() && self.hi(k, d) == region.0[d].hi());
            return if exact {
                Ok(None)
            } else {
                Err(format!(
                    "part of {region:?} is covered by no box (box {k} is another)"
                ))
            };
        }
        let mut cut = None;
        for (j, &d) in self.active.iter().enumerate() {
            let list = &lists[j];
            let mut reach = f64::NEG_INFINITY;
            let mut best: Option<usize> = None;
            for i in 0..n - 1 {
                reach = reach.max(self.hi(list[i], d));
                let next = self.lo(list[i + 1], d);
                if reach < next {
                    let mut gap = region.clone();
                    gap.0[d] = Interval::new(reach, next);
                    return Err(format!("no box covers the slab {gap:?}"));
                }
                let better = best.is_none_or(|b| (2 * (i + 1)).abs_diff(n) < (2 * b).abs_diff(n));
                if reach == next && better {
                    best = Some(i + 1);
                }
            }
            if let Some(at) = best {
                cut = Some((d, self.lo(list[at], d)));
                break;
            }
        }
        let Some((d, c)) = cut else {
            return Err(format!("boxes overlap in {region:?}"));
        };
        let (mut left, mut right) = (Vec::new(), Vec::new());
        for list in lists {
            let (l, r): (Vec<u32>, Vec<u32>) = list.into_iter().partition(|&k| self.hi(k, d) <= c);
            left.push(l);
            right.push(r);
        }
        let (mut a, mut b) = (region.clone(), region);
        a.0[d] = Interval::new(a.0[d].lo(), c);
        b.0[d] = Interval::new(c, b.0[d].hi());
        Ok(Some([(a, left), (b, right)]))
    }

    /// Checks `node` to its leaves: depth first on a stack, the halves of a
    /// large, balanced split in parallel (so that the recursion stays
    /// shallow whatever the input).
    fn check(&self, node: Node) -> Result<(), String> {
        let mut stack = vec![node];
        while let Some(node) = stack.pop() {
            let Some([a, b]) = self.split(node)? else {
                continue;
            };
            let (na, nb) = (a.1[0].len(), b.1[0].len());
            if na.min(nb) >= PARALLEL.max(na.max(nb) / 8) {
                let (x, y) = rayon::join(|| self.check(a), || self.check(b));
                x?;
                y?;
            } else {
                stack.push(b);
                stack.push(a);
            }
        }
        Ok(())
    }
}

/// Splits with both halves of at least this many boxes are checked in
/// parallel.
const PARALLEL: usize = 20_000;

/// `Ok` when `boxes` (boxes empty or of zero width in an active dimension
/// cover nothing and are skipped) tile `initial` exactly — each inside it,
/// no two overlapping, no gap — else what is wrong, in words.
///
/// # Errors
///
/// The first defect found: a box outside the initial box, or a part of it
/// covered by no box or by overlapping boxes.
pub fn check_partition(initial: &IntervalBox, boxes: &[&IntervalBox]) -> Result<(), String> {
    let dim = initial.dim();
    let active: Vec<usize> = (0..dim).filter(|&d| initial.0[d].width() > 0.0).collect();
    for (k, b) in boxes.iter().enumerate() {
        if b.dim() != dim || !(0..dim).all(|d| b.0[d].subset(initial.0[d])) {
            return Err(format!(
                "box {k} {b:?} is not inside the workspace {initial:?}"
            ));
        }
    }
    let covering: Vec<u32> = (0..boxes.len() as u32)
        .filter(|&k| {
            let b = boxes[k as usize];
            !b.is_empty() && active.iter().all(|&d| b.0[d].width() > 0.0)
        })
        .collect();
    if active.is_empty() {
        return match covering.len() {
            1 => Ok(()),
            0 => Err(format!("no box covers {initial:?}")),
            n => Err(format!("{n} boxes cover the same point {initial:?}")),
        };
    }
    let (lo, hi): (Vec<f64>, Vec<f64>) = boxes
        .iter()
        .flat_map(|b| (0..dim).map(move |d| (b.0[d].lo(), b.0[d].hi())))
        .unzip();
    let bounds = Bounds {
        lo,
        hi,
        dim,
        active,
    };
    let lists: Vec<Vec<u32>> = bounds
        .active
        .iter()
        .map(|&d| {
            let mut v = covering.clone();
            v.sort_unstable_by(|&a, &b| {
                (bounds.lo(a, d).total_cmp(&bounds.lo(b, d)))
                    .then(bounds.hi(a, d).total_cmp(&bounds.hi(b, d)))
                    .then(a.cmp(&b))
            });
            v
        })
        .collect();
    bounds.check((initial.clone(), lists))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::Interval;

    fn b(x: (f64, f64), y: (f64, f64)) -> IntervalBox {
        IntervalBox::new(vec![
            Interval::new(x.0, x.1),
            Interval::new(y.0, y.1),
            Interval::ZERO,
        ])
    }

    #[test]
    fn partitions_and_their_defects() {
        let whole = b((0.0, 4.0), (0.0, 2.0));
        let tiles = [
            b((0.0, 2.0), (0.0, 2.0)),
            b((2.0, 4.0), (0.0, 1.0)),
            b((2.0, 3.0), (1.0, 2.0)),
            b((3.0, 4.0), (1.0, 2.0)),
        ];
        let all: Vec<&IntervalBox> = tiles.iter().collect();
        assert_eq!(check_partition(&whole, &all), Ok(()));
        // A tile missing, a tile twice, a tile moved outside, a gap.
        let missing = check_partition(&whole, &all[..3]).unwrap_err();
        assert!(missing.contains("covered by no box"), "{missing}");
        let twice: Vec<&IntervalBox> = all.iter().copied().chain([all[2]]).collect();
        assert!(check_partition(&whole, &twice)
            .unwrap_err()
            .contains("overlap"));
        let out = b((3.0, 5.0), (1.0, 2.0));
        let moved = [all[0], all[1], all[2], &out];
        assert!(check_partition(&whole, &moved)
            .unwrap_err()
            .contains("not inside"));
        let narrow = b((3.5, 4.0), (1.0, 2.0));
        let gap = [all[0], all[1], all[2], &narrow];
        assert!(check_partition(&whole, &gap)
            .unwrap_err()
            .contains("no box covers"));
        // Zero-width boxes cover nothing and change nothing.
        let flat = b((1.0, 1.0), (0.0, 2.0));
        let with_flat: Vec<&IntervalBox> = all.iter().copied().chain([&flat]).collect();
        assert_eq!(check_partition(&whole, &with_flat), Ok(()));
    }
}
