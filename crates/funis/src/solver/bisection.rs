//! Choice of the bisection direction (thesis 2.1.7) and stopping measures
//! (def. 2.1, 2.2).

use super::Constraint;
use super::UnknownName;
use crate::interval::{Interval, IntervalBox};
use serde::{Deserialize, Serialize};

/// Rule choosing the dimension to bisect. Widths are compared after dividing
/// by each dimension's ε, so metres and radians are comparable; a dimension
/// already narrower than its ε is never bisected.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Bisection {
    /// Each dimension in turn.
    RoundRobin,
    /// The widest dimension (rule A, eq. 2.8).
    #[default]
    LargestFirst,
    /// The smear rule in its derivative-free form (eq. 2.10): the dimension `i`
    /// maximising `width_i/ε_i × Σ_k diam G_k(S_i) / diam G_k(B)`, where `S_i`
    /// is the segment of the box through its centre along `i`.
    Smear,
}

/// When a box is small enough to stop bisecting it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Measure {
    /// Normal measure (def. 2.1): stop when every dimension is within its ε.
    #[default]
    Normal,
    /// Minimal measure (def. 2.2): stop when some dimension of non-zero width is
    /// within its ε.
    Minimal,
}

impl Bisection {
    /// The rule named `round-robin`, `largest-first` or `smear`.
    ///
    /// # Errors
    ///
    /// [`UnknownName`] for another name.
    pub fn from_name(name: &str) -> Result<Bisection, UnknownName> {
        match name {
            "round-robin" => Ok(Bisection::RoundRobin),
            "largest-first" => Ok(Bisection::LargestFirst),
            "smear" => Ok(Bisection::Smear),
            other => Err(UnknownName {
                what: "bisection",
                name: other.into(),
                known: "round-robin, largest-first or smear",
            }),
        }
    }
}

impl Measure {
    /// The measure named `normal` or `minimal`.
    ///
    /// # Errors
    ///
    /// [`UnknownName`] for another name.
    pub fn from_name(name: &str) -> Result<Measure, UnknownName> {
        match name {
            "normal" => Ok(Measure::Normal),
            "minimal" => Ok(Measure::Minimal),
            other => Err(UnknownName {
                what: "measure",
                name: other.into(),
                known: "normal or minimal",
            }),
        }
    }
}

/// Relative slack of the comparisons with ε: a width that exceeds ε only by
/// rounding (a region of width 0.2 given as "0.5 ± 0.1" is enclosed outward,
/// so its halves are a hair wider than 0.1) counts as within it; without it,
/// one more bisection level would multiply the boxes by 2ⁿ.
const EPS_SLACK: f64 = 1.0 + 1e-9;

/// Whether `width` is within `eps` (up to rounding, [`EPS_SLACK`]).
fn within(width: f64, eps: f64) -> bool {
    width <= eps * EPS_SLACK
}

/// Whether `region` is small enough to stop (each width compared with its ε).
#[must_use]
pub fn is_small(region: &IntervalBox, eps: &[f64], measure: Measure) -> bool {
    match measure {
        Measure::Normal => region.normal_measure(eps) <= EPS_SLACK,
        Measure::Minimal => region
            .0
            .iter()
            .zip(eps)
            .filter(|(x, _)| x.width() > 0.0)
            .any(|(x, e)| within(x.width(), *e)),
    }
}

/// The dimension to bisect, or `None` if every dimension is within its ε.
pub fn choose_dimension(
    rule: Bisection,
    region: &IntervalBox,
    eps: &[f64],
    next_dim: u32,
    constraints: &[&dyn Constraint],
) -> Option<usize> {
    let n = region.dim();
    let splittable = |d: usize| !within(region.0[d].width(), eps[d]);
    let widest = || {
        (0..n).filter(|&d| splittable(d)).max_by(|&a, &b| {
            (region.0[a].width() / eps[a]).total_cmp(&(region.0[b].width() / eps[b]))
        })
    };
    match rule {
        Bisection::LargestFirst => widest(),
        Bisection::RoundRobin => (0..n)
            .map(|k| (next_dim as usize + k) % n)
            .find(|&d| splittable(d)),
        Bisection::Smear => smear(region, eps, constraints).or_else(widest),
    }
}

fn smear(region: &IntervalBox, eps: &[f64], constraints: &[&dyn Constraint]) -> Option<usize> {
    let mut whole = Vec::new();
    for c in constraints {
        c.functions(&region.0, &mut whole);
    }
    if whole.is_empty() {
        return None;
    }
    let mid = region.mid();
    let mut best: Option<(usize, f64)> = None;
    let mut segment_values = Vec::with_capacity(whole.len());
    for d in (0..region.dim()).filter(|&d| !within(region.0[d].width(), eps[d])) {
        let segment: Vec<Interval> = (0..region.dim())
            .map(|k| {
                if k == d {
                    region.0[k]
                } else {
                    Interval::point(mid[k])
                }
            })
            .collect();
        segment_values.clear();
        for c in constraints {
            c.functions(&segment, &mut segment_values);
        }
        let spread: f64 = segment_values
            .iter()
            .zip(&whole)
            .map(|(s, w)| {
                if w.width() > 0.0 && w.width().is_finite() {
                    s.width() / w.width()
                } else {
                    0.0
                }
            })
            .sum();
        let score = region.0[d].width() / eps[d] * spread;
        if best.is_none_or(|(_, s)| score > s) {
            best = Some((d, score));
        }
    }
    best.filter(|(_, s)| *s > 0.0).map(|(d, _)| d)
}
