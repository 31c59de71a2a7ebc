//! Boxes of any dimension: vectors of intervals, the objects that pavers
//! bisect.

use super::Interval;
use serde::{Deserialize, Serialize};

/// Bounds that make no box: lengths that differ, or a side with `lo > hi`
/// or a NaN.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct BoxError(String);

/// A box `[lo₀, hi₀] × … × [lo_{n−1}, hi_{n−1}]` of any dimension.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct IntervalBox(pub Vec<Interval>);

impl IntervalBox {
    /// A box from its sides.
    #[must_use]
    pub fn new(sides: Vec<Interval>) -> IntervalBox {
        IntervalBox(sides)
    }

    /// The box of the given bounds (same lengths, `lo ≤ hi`).
    ///
    /// # Errors
    ///
    /// [`BoxError`] naming the problem.
    pub fn from_bounds(lo: &[f64], hi: &[f64]) -> Result<IntervalBox, BoxError> {
        if lo.len() != hi.len() {
            return Err(BoxError(format!(
                "{} lower bounds for {} upper bounds",
                lo.len(),
                hi.len()
            )));
        }
        lo.iter()
            .zip(hi)
            .enumerate()
            .map(|(d, (&a, &b))| {
                Interval::try_new(a, b)
                    .ok_or_else(|| BoxError(format!("dimension {d}: invalid interval [{a}, {b}]")))
            })
            .collect::<Result<Vec<_>, _>>()
            .map(IntervalBox)
    }

    /// Number of dimensions.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.0.len()
    }

    /// Whether a side is empty (then the box is empty).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.0.iter().any(|x| x.is_empty())
    }

    /// Product of the widths (rounded up; 0 for an empty box).
    #[must_use]
    pub fn volume(&self) -> f64 {
        if self.is_empty() {
            return 0.0;
        }
        self.0.iter().map(|x| x.width()).product()
    }

    /// Product of the widths of the dimensions `active` (those in which a
    /// paving is done: a workspace with a fixed orientation has a 3-D volume).
    #[must_use]
    pub fn volume_in(&self, active: &[bool]) -> f64 {
        if self.is_empty() {
            return 0.0;
        }
        self.0
            .iter()
            .zip(active)
            .filter(|(_, a)| **a)
            .map(|(x, _)| x.width())
            .product()
    }

    /// Normal measure (thesis def. 2.1) with per-dimension scales: the largest
    /// `width_i / scale_i`.
    #[must_use]
    pub fn normal_measure(&self, scale: &[f64]) -> f64 {
        self.0
            .iter()
            .zip(scale)
            .map(|(x, s)| x.width() / s)
            .fold(0.0, f64::max)
    }

    /// Minimal measure (thesis def. 2.2) with per-dimension scales: the
    /// smallest `width_i / scale_i`.
    #[must_use]
    pub fn minimal_measure(&self, scale: &[f64]) -> f64 {
        self.0
            .iter()
            .zip(scale)
            .map(|(x, s)| x.width() / s)
            .fold(f64::INFINITY, f64::min)
    }

    /// The two halves of the box cut at the midpoint of dimension `dim`.
    #[must_use]
    pub fn bisect(&self, dim: usize) -> (IntervalBox, IntervalBox) {
        let (a, b) = self.0[dim].bisect();
        let mut left = self.clone();
        let mut right = self.clone();
        left.0[dim] = a;
        right.0[dim] = b;
        (left, right)
    }

    /// Whether the point lies in the box.
    #[must_use]
    pub fn contains(&self, p: &[f64]) -> bool {
        p.len() == self.dim() && self.0.iter().zip(p).all(|(x, &v)| x.contains(v))
    }

    /// Whether `self ⊆ other`.
    #[must_use]
    pub fn subset(&self, other: &IntervalBox) -> bool {
        self.0.iter().zip(&other.0).all(|(a, b)| a.subset(*b))
    }

    /// Midpoint.
    #[must_use]
    pub fn mid(&self) -> Vec<f64> {
        self.0.iter().map(|x| x.mid()).collect()
    }

    /// The parts of `self` not in `inner` (a sub-box of `self`), as at most
    /// `2·dim` disjoint boxes (up to shared faces). Used to account for the
    /// slices a contractor removes.
    #[must_use]
    pub fn difference(&self, inner: &IntervalBox) -> Vec<IntervalBox> {
        let mut out = Vec::new();
        if inner.is_empty() {
            out.push(self.clone());
            return out;
        }
        let mut rest = self.clone();
        for d in 0..self.dim() {
            let (outer, kept) = (rest.0[d], inner.0[d]);
            if outer.lo() < kept.lo() {
                let mut slab = rest.clone();
                slab.0[d] = Interval::new(outer.lo(), kept.lo());
                out.push(slab);
            }
            if kept.hi() < outer.hi() {
                let mut slab = rest.clone();
                slab.0[d] = Interval::new(kept.hi(), outer.hi());
                out.push(slab);
            }
            rest.0[d] = kept;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn difference_partitions_the_volume() {
        let outer = IntervalBox::new(vec![Interval::new(0.0, 4.0), Interval::new(0.0, 2.0)]);
        let inner = IntervalBox::new(vec![Interval::new(1.0, 2.0), Interval::new(0.5, 2.0)]);
        let parts = outer.difference(&inner);
        let v: f64 = parts.iter().map(IntervalBox::volume).sum::<f64>() + inner.volume();
        assert!((v - outer.volume()).abs() < 1e-9);
        assert_eq!(parts.len(), 3);
    }
}
