//! Elementary functions of intervals, from CORE-MATH's correctly rounded
//! functions widened by one ulp (see the soundness argument of
//! [`Interval`](super::Interval)).
//!
//! Monotone functions are evaluated at the two bounds. Functions with extrema
//! (`cosh`, `sin`, `cos`, `pow`) are split into monotone pieces; the periodic
//! functions locate their critical points `k·π/2` by the interval quotient
//! `x / [π/2]`, which includes every critical point that may lie in `x` (and
//! possibly one a few ulps outside, which only widens the result).

use super::arithmetic::{down, up, Interval};
use core_math as cm;

/// Lower bound of a correctly rounded function value.
#[inline(always)]
fn lo_of(r: f64) -> f64 {
    down(r)
}

/// Upper bound of a correctly rounded function value.
#[inline(always)]
fn hi_of(r: f64) -> f64 {
    up(r)
}

/// Which extrema of a `π/2`-periodic pattern an interval may contain.
///
/// `q` encloses `x / (π/2)`; `max_residue` (resp. `min_residue`) is the residue
/// modulo 4 of the integers `k` at which the function reaches +1 (resp. −1).
/// Returns `None` when `q` spans a whole period (the result is `[−1, 1]`).
fn extrema_inside(q: Interval, max_residue: i64, min_residue: i64) -> Option<(bool, bool)> {
    if !q.is_bounded() || q.hi() - q.lo() >= 4.0 || q.lo().abs() > 1e15 || q.hi().abs() > 1e15 {
        return None;
    }
    let first = q.lo().ceil() as i64;
    let last = q.hi().floor() as i64;
    let (mut has_max, mut has_min) = (false, false);
    for k in first..=last {
        let r = k.rem_euclid(4);
        has_max |= r == max_residue;
        has_min |= r == min_residue;
    }
    Some((has_max, has_min))
}

/// A `2π`-periodic function with values in `[−1, 1]` over an interval, from
/// `q ⊇ x / (π/2)` and its correctly rounded values `(f(lo), f(hi))` at the two
/// bounds (see [`extrema_inside`] for the residues).
fn periodic(q: Interval, (a, b): (f64, f64), max_residue: i64, min_residue: i64) -> Interval {
    let Some((has_max, has_min)) = extrema_inside(q, max_residue, min_residue) else {
        return Interval::from_bounds_unchecked(-1.0, 1.0);
    };
    let lo = if has_min {
        -1.0
    } else {
        lo_of(a.min(b)).max(-1.0)
    };
    let hi = if has_max {
        1.0
    } else {
        hi_of(a.max(b)).min(1.0)
    };
    Interval::from_bounds_unchecked(lo, hi)
}

impl Interval {
    /// `e^x`, increasing.
    #[must_use]
    pub fn exp(self) -> Interval {
        if self.is_empty() {
            return self;
        }
        Interval::from_bounds_unchecked(
            lo_of(cm::exp(self.lo())).max(0.0),
            hi_of(cm::exp(self.hi())),
        )
    }

    /// Natural logarithm over `self ∩ [0, ∞]` (`ln 0 = −∞`); empty if `self < 0`.
    #[must_use]
    pub fn ln(self) -> Interval {
        let x = self.intersect(Interval::from_bounds_unchecked(0.0, f64::INFINITY));
        if x.is_empty() || x.hi() == 0.0 {
            return Interval::EMPTY;
        }
        Interval::from_bounds_unchecked(lo_of(cm::log(x.lo())), hi_of(cm::log(x.hi())))
    }

    /// `sinh x`, increasing.
    #[must_use]
    pub fn sinh(self) -> Interval {
        if self.is_empty() {
            return self;
        }
        Interval::from_bounds_unchecked(lo_of(cm::sinh(self.lo())), hi_of(cm::sinh(self.hi())))
    }

    /// `cosh x`: decreasing on `x ≤ 0`, increasing on `x ≥ 0`, at least 1.
    #[must_use]
    pub fn cosh(self) -> Interval {
        if self.is_empty() {
            return self;
        }
        let m = self.mig();
        let big = self.mag();
        Interval::from_bounds_unchecked(lo_of(cm::cosh(m)).max(1.0), hi_of(cm::cosh(big)))
    }

    /// `tanh x`, increasing, within `[−1, 1]`.
    #[must_use]
    pub fn tanh(self) -> Interval {
        if self.is_empty() {
            return self;
        }
        Interval::from_bounds_unchecked(
            lo_of(cm::tanh(self.lo())).max(-1.0),
            hi_of(cm::tanh(self.hi())).min(1.0),
        )
    }

    /// `asinh x`, increasing.
    #[must_use]
    pub fn asinh(self) -> Interval {
        if self.is_empty() {
            return self;
        }
        Interval::from_bounds_unchecked(lo_of(cm::asinh(self.lo())), hi_of(cm::asinh(self.hi())))
    }

    /// `acosh x` over `self ∩ [1, ∞]`, increasing, non-negative.
    #[must_use]
    pub fn acosh(self) -> Interval {
        let x = self.intersect(Interval::from_bounds_unchecked(1.0, f64::INFINITY));
        if x.is_empty() {
            return x;
        }
        Interval::from_bounds_unchecked(lo_of(cm::acosh(x.lo())).max(0.0), hi_of(cm::acosh(x.hi())))
    }

    /// `atan x`, increasing, within `[−π/2, π/2]`.
    #[must_use]
    pub fn atan(self) -> Interval {
        if self.is_empty() {
            return self;
        }
        let h = Interval::HALF_PI.hi();
        Interval::from_bounds_unchecked(
            lo_of(cm::atan(self.lo())).max(-h),
            hi_of(cm::atan(self.hi())).min(h),
        )
    }

    /// `asin x` over `self ∩ [−1, 1]`, increasing.
    #[must_use]
    pub fn asin(self) -> Interval {
        let x = self.intersect(Interval::from_bounds_unchecked(-1.0, 1.0));
        if x.is_empty() {
            return x;
        }
        let h = Interval::HALF_PI.hi();
        Interval::from_bounds_unchecked(
            lo_of(cm::asin(x.lo())).max(-h),
            hi_of(cm::asin(x.hi())).min(h),
        )
    }

    /// `acos x` over `self ∩ [−1, 1]`, decreasing, within `[0, π]`.
    #[must_use]
    pub fn acos(self) -> Interval {
        let x = self.intersect(Interval::from_bounds_unchecked(-1.0, 1.0));
        if x.is_empty() {
            return x;
        }
        Interval::from_bounds_unchecked(
            lo_of(cm::acos(x.hi())).max(0.0),
            hi_of(cm::acos(x.lo())).min(Interval::PI.hi()),
        )
    }

    /// `sin x`: maxima at `π/2 + 2kπ`, minima at `−π/2 + 2kπ`.
    #[must_use]
    pub fn sin(self) -> Interval {
        if self.is_empty() {
            return self;
        }
        periodic(
            self / Interval::HALF_PI,
            (cm::sin(self.lo()), cm::sin(self.hi())),
            1,
            3,
        )
    }

    /// `cos x`: maxima at `2kπ`, minima at `π + 2kπ`.
    #[must_use]
    pub fn cos(self) -> Interval {
        if self.is_empty() {
            return self;
        }
        periodic(
            self / Interval::HALF_PI,
            (cm::cos(self.lo()), cm::cos(self.hi())),
            0,
            2,
        )
    }

    /// `sin` and `cos` over the same argument.
    #[must_use]
    pub fn sin_cos(self) -> (Interval, Interval) {
        let (s, c, _) = self.sin_cos_with_ends();
        (s, c)
    }

    /// `sin` and `cos` over `self`, with the correctly rounded `(cos, sin)` at
    /// its lower and its upper bound (each computed once, shared by the
    /// enclosures).
    #[must_use]
    pub fn sin_cos_with_ends(self) -> (Interval, Interval, [(f64, f64); 2]) {
        let ends = [self.lo(), self.hi()].map(|a| (cm::cos(a), cm::sin(a)));
        if self.is_empty() {
            return (self, self, ends);
        }
        let q = self / Interval::HALF_PI;
        let sin = periodic(q, (ends[0].1, ends[1].1), 1, 3);
        let cos = periodic(q, (ends[0].0, ends[1].0), 0, 2);
        (sin, cos, ends)
    }

    /// `tan x`: the entire line if a pole `π/2 + kπ` may lie in `self`, else
    /// increasing.
    #[must_use]
    pub fn tan(self) -> Interval {
        if self.is_empty() {
            return self;
        }
        // Poles are at odd multiples of π/2: residues 1 and 3 modulo 4.
        match extrema_inside(self / Interval::HALF_PI, 1, 3) {
            Some((false, false)) => Interval::from_bounds_unchecked(
                lo_of(cm::tan(self.lo())),
                hi_of(cm::tan(self.hi())),
            ),
            _ => Interval::ENTIRE,
        }
    }

    /// `atan2(y, x)` with `y = self`: the angle of the points `(x, y)` of the
    /// box, in `[−π, π]`. If the box meets the origin or the negative x axis
    /// (where the angle jumps from π to −π) the result is `[−π, π]`; otherwise
    /// the angle is continuous on the box and its extrema are at corners.
    #[must_use]
    pub fn atan2(self, x: Interval) -> Interval {
        let y = self;
        if y.is_empty() || x.is_empty() {
            return Interval::EMPTY;
        }
        let pi_hi = Interval::PI.hi();
        let full = Interval::from_bounds_unchecked(-pi_hi, pi_hi);
        if x.lo() < 0.0 && y.lo() < 0.0 && y.hi() >= 0.0 {
            return full;
        }
        if x.contains(0.0) && y.contains(0.0) {
            return full;
        }
        // `+ 0.0` turns a −0 bound into +0, so that atan2(0, x<0) = π, not −π.
        let (y0, y1, x0, x1) = (y.lo() + 0.0, y.hi() + 0.0, x.lo() + 0.0, x.hi() + 0.0);
        let c = [
            cm::atan2(y0, x0),
            cm::atan2(y0, x1),
            cm::atan2(y1, x0),
            cm::atan2(y1, x1),
        ];
        let lo = c.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Interval::from_bounds_unchecked(lo_of(lo).max(-pi_hi), hi_of(hi).min(pi_hi))
    }

    /// `x^n` for an integer `n` (`x^0 = 1`), from monotone pieces.
    #[must_use]
    pub fn powi(self, n: i32) -> Interval {
        if self.is_empty() {
            return self;
        }
        if n == 0 {
            return Interval::ONE;
        }
        if n == 1 {
            return self;
        }
        if n == 2 {
            return self.sqr();
        }
        if n < 0 {
            if self.lo() == 0.0 && self.hi() == 0.0 {
                return Interval::EMPTY;
            }
            return self.powi(-n).recip_for_power(n);
        }
        let nf = f64::from(n);
        let p = |x: f64| cm::pow(x, nf);
        if n % 2 == 1 {
            Interval::from_bounds_unchecked(lo_of(p(self.lo())), hi_of(p(self.hi())))
        } else {
            let (m, big) = (self.mig(), self.mag());
            Interval::from_bounds_unchecked(lo_of(p(m)).max(0.0), hi_of(p(big)))
        }
    }

    /// `1 / x^|n|` given `x^|n|`; for odd `n` the sign of the base is kept.
    fn recip_for_power(self, n: i32) -> Interval {
        if n % 2 == 0 {
            // x^|n| ≥ 0: the reciprocal of a non-negative interval.
            Interval::ONE / self.intersect(Interval::from_bounds_unchecked(0.0, f64::INFINITY))
        } else {
            Interval::ONE / self
        }
    }

    /// `x^y` for real exponents over `x ∩ [0, ∞]` (IEEE 1788 `pow`: `0^y` is
    /// defined only for `y > 0`). On `x > 0` the function is monotone in each
    /// argument, so its extrema over the box are at corners; at a corner with
    /// base 0 the limits from the defined points are taken: 0 from `y > 0`,
    /// +∞ from `y < 0` (approached by small positive bases).
    #[must_use]
    pub fn pow(self, y: Interval) -> Interval {
        let x = self.intersect(Interval::from_bounds_unchecked(0.0, f64::INFINITY));
        if x.is_empty() || y.is_empty() {
            return Interval::EMPTY;
        }
        if x.hi() == 0.0 {
            return if y.hi() > 0.0 {
                Interval::ZERO
            } else {
                Interval::EMPTY
            };
        }
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        let mut take = |v: f64| {
            lo = lo.min(v);
            hi = hi.max(v);
        };
        for xb in [x.lo(), x.hi()] {
            for yb in [y.lo(), y.hi()] {
                if xb != 0.0 {
                    take(cm::pow(xb, yb));
                    continue;
                }
                if yb > 0.0 || (yb == 0.0 && y.hi() > 0.0) {
                    take(0.0);
                }
                if yb < 0.0 || (yb == 0.0 && y.lo() < 0.0) {
                    take(f64::INFINITY);
                }
            }
        }
        let lo = if lo == 0.0 { 0.0 } else { lo_of(lo).max(0.0) };
        let hi = if hi == f64::INFINITY { hi } else { hi_of(hi) };
        Interval::from_bounds_unchecked(lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sin_cos_extrema() {
        let x = Interval::new(1.0, 2.0); // contains π/2
        assert_eq!(x.sin().hi(), 1.0);
        assert!(x.sin().lo() <= 1f64.sin());
        let y = Interval::new(3.0, 3.5); // contains π
        assert_eq!(y.cos().lo(), -1.0);
        assert!(Interval::new(0.1, 0.2)
            .sin()
            .subset(Interval::new(0.09, 0.2)));
        assert_eq!(Interval::new(-10.0, 10.0).sin(), Interval::new(-1.0, 1.0));
    }

    #[test]
    fn tan_poles() {
        assert_eq!(Interval::new(1.0, 2.0).tan(), Interval::ENTIRE);
        let t = Interval::new(-1.0, 1.0).tan();
        assert!(t.lo() <= -(1f64.tan()) && t.hi() >= 1f64.tan() && t.hi() < 1.6);
    }

    #[test]
    fn atan2_branch_cut() {
        let full = Interval::new(-Interval::PI.hi(), Interval::PI.hi());
        assert_eq!(
            Interval::new(-1.0, 1.0).atan2(Interval::new(-2.0, -1.0)),
            full
        );
        let upper = Interval::new(0.0, 1.0).atan2(Interval::new(-2.0, -1.0));
        assert!(upper.hi() >= std::f64::consts::PI && upper.lo() > 1.5);
        let neg_zero = Interval::new(-0.0, 1.0).atan2(Interval::new(-2.0, -1.0));
        assert!(neg_zero.lo() > 1.5, "{neg_zero}");
    }

    #[test]
    fn powers() {
        let x = Interval::new(-2.0, 3.0);
        let c = x.powi(3);
        assert!(c.lo() <= -8.0 && c.hi() >= 27.0);
        let e = x.powi(4);
        assert!(e.lo() == 0.0 && e.hi() >= 81.0);
        let r = Interval::new(2.0, 4.0).powi(-2);
        assert!(r.lo() <= 1.0 / 16.0 && r.hi() >= 0.25);
        let p = Interval::new(0.0, 0.5).pow(Interval::new(-1.0, 1.0));
        assert!(p.lo() == 0.0 && p.hi() == f64::INFINITY);
        assert!(Interval::ZERO.pow(Interval::new(-1.0, 0.0)).is_empty());
    }
}
