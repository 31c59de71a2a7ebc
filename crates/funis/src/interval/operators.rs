//! The arithmetic operators of intervals: each bound computed by the
//! correctly rounded IEEE-754 operation and moved one float outward (the
//! argument of `arithmetic.rs`); products and quotients with unbounded or
//! zero bounds case by case.

use super::arithmetic::{down, up};
use super::Interval;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

impl Neg for Interval {
    type Output = Interval;
    /// Exact: `[−hi, −lo]`.
    #[inline(always)]
    fn neg(self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

impl Add for Interval {
    type Output = Interval;
    /// `[lo₁ + lo₂, hi₁ + hi₂]`, each bound rounded to nearest then one ulp
    /// outward.
    #[inline(always)]
    fn add(self, rhs: Interval) -> Interval {
        if self.is_empty() || rhs.is_empty() {
            return Interval::EMPTY;
        }
        Interval {
            lo: down(self.lo + rhs.lo),
            hi: up(self.hi + rhs.hi),
        }
    }
}

impl Sub for Interval {
    type Output = Interval;
    /// `[lo₁ − hi₂, hi₁ − lo₂]`, rounded outward.
    #[inline(always)]
    fn sub(self, rhs: Interval) -> Interval {
        if self.is_empty() || rhs.is_empty() {
            return Interval::EMPTY;
        }
        Interval {
            lo: down(self.lo - rhs.hi),
            hi: up(self.hi - rhs.lo),
        }
    }
}

impl Mul for Interval {
    type Output = Interval;
    /// The product by the sign cases of the bounds (bounded intervals) or the
    /// hull of the four bound products with `0 × ∞ = 0` (unbounded ones),
    /// rounded outward; a product with an exactly zero factor is not widened.
    #[inline(always)]
    fn mul(self, rhs: Interval) -> Interval {
        if self.is_empty() || rhs.is_empty() {
            return Interval::EMPTY;
        }
        let (a, b, c, d) = (self.lo, self.hi, rhs.lo, rhs.hi);
        if !(a.is_finite() && b.is_finite() && c.is_finite() && d.is_finite()) {
            return mul_unbounded(a, b, c, d);
        }
        let (lo, hi) = if a >= 0.0 {
            if c >= 0.0 {
                (prod_down(a, c).max(0.0), prod_up(b, d))
            } else if d <= 0.0 {
                (prod_down(b, c), prod_up(a, d).min(0.0))
            } else {
                (prod_down(b, c), prod_up(b, d))
            }
        } else if b <= 0.0 {
            if c >= 0.0 {
                (prod_down(a, d), prod_up(b, c).min(0.0))
            } else if d <= 0.0 {
                (prod_down(b, d).max(0.0), prod_up(a, c))
            } else {
                (prod_down(a, d), prod_up(a, c))
            }
        } else if c >= 0.0 {
            (prod_down(a, d), prod_up(b, d))
        } else if d <= 0.0 {
            (prod_down(b, c), prod_up(a, c))
        } else {
            (
                prod_down(a, d).min(prod_down(b, c)),
                prod_up(a, c).max(prod_up(b, d)),
            )
        };
        Interval { lo, hi }
    }
}

impl Interval {
    /// `self × k` for a float `k`: the same bounds as `self ×
    /// Interval::point(k)`, with one sign test instead of the product's nine
    /// cases where everything is finite (the preconditioned products of the
    /// statics tests are mostly these).
    #[inline(always)]
    #[must_use]
    pub fn scale(self, k: f64) -> Interval {
        if self.is_empty() || !(k.is_finite() && self.lo.is_finite() && self.hi.is_finite()) {
            return self * Interval::point(k);
        }
        // A bound of known sign is not rounded past zero (as in the product).
        let (lo, hi) = if k >= 0.0 {
            (prod_down(self.lo, k), prod_up(self.hi, k))
        } else {
            (prod_down(self.hi, k), prod_up(self.lo, k))
        };
        let (nonnegative, nonpositive) = if k >= 0.0 {
            (self.lo >= 0.0, self.hi <= 0.0)
        } else {
            (self.hi <= 0.0, self.lo >= 0.0)
        };
        Interval {
            lo: if nonnegative { lo.max(0.0) } else { lo },
            hi: if nonpositive { hi.min(0.0) } else { hi },
        }
    }
}

/// Lower bound of the product of two finite bounds (exact when it is 0 by a
/// zero factor).
#[inline(always)]
fn prod_down(x: f64, y: f64) -> f64 {
    let p = x * y;
    if p == 0.0 && (x == 0.0 || y == 0.0) {
        0.0
    } else {
        down(p)
    }
}

/// Upper bound of the product of two finite bounds (exact when it is 0 by a
/// zero factor).
#[inline(always)]
fn prod_up(x: f64, y: f64) -> f64 {
    let p = x * y;
    if p == 0.0 && (x == 0.0 || y == 0.0) {
        0.0
    } else {
        up(p)
    }
}

/// The product when a bound is infinite: hull of the four corner products
/// with `0 × ±∞ = 0`.
#[cold]
fn mul_unbounded(a: f64, b: f64, c: f64, d: f64) -> Interval {
    let corners = [(a, c), (a, d), (b, c), (b, d)];
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for (x, y) in corners {
        let exact_zero = x == 0.0 || y == 0.0;
        let p = if exact_zero { 0.0 } else { x * y };
        lo = lo.min(if exact_zero { p } else { down(p) });
        hi = hi.max(if exact_zero { p } else { up(p) });
    }
    Interval { lo, hi }
}

impl Div for Interval {
    type Output = Interval;
    /// Hull of `{x / y : x ∈ self, y ∈ rhs, y ≠ 0}`, rounded outward. Division
    /// by an interval with 0 in its interior gives the entire line; by `[0, 0]`
    /// the empty set.
    #[inline]
    fn div(self, rhs: Interval) -> Interval {
        if self.is_empty() || rhs.is_empty() || (rhs.lo == 0.0 && rhs.hi == 0.0) {
            return Interval::EMPTY;
        }
        let (a, b, c, d) = (self.lo, self.hi, rhs.lo, rhs.hi);
        if c < 0.0 && d > 0.0 {
            return Interval::ENTIRE;
        }
        if c == 0.0 || d == 0.0 {
            // One-sided divisor [0, d] or [c, 0]: the quotient is a half-line.
            if a == 0.0 && b == 0.0 {
                return Interval::ZERO;
            }
            if a < 0.0 && b > 0.0 {
                return Interval::ENTIRE;
            }
            let positive_divisor = c == 0.0;
            let nonneg_numerator = a >= 0.0;
            return match (positive_divisor, nonneg_numerator) {
                (true, true) => Interval {
                    lo: down(a / d).max(0.0),
                    hi: f64::INFINITY,
                },
                (true, false) => Interval {
                    lo: f64::NEG_INFINITY,
                    hi: up(b / d).min(0.0),
                },
                (false, true) => Interval {
                    lo: f64::NEG_INFINITY,
                    hi: up(a / c).min(0.0),
                },
                (false, false) => Interval {
                    lo: down(b / c).max(0.0),
                    hi: f64::INFINITY,
                },
            };
        }
        // 0 ∉ rhs: the four corner quotients bound the range; ∞/∞ corners are
        // NaN and ignored by min/max (the adjacent corners bound those limits).
        let q1 = a / c;
        let q2 = a / d;
        let q3 = b / c;
        let q4 = b / d;
        Interval {
            lo: down(q1.min(q2).min(q3.min(q4))),
            hi: up(q1.max(q2).max(q3.max(q4))),
        }
    }
}

impl AddAssign for Interval {
    #[inline(always)]
    fn add_assign(&mut self, rhs: Interval) {
        *self = *self + rhs;
    }
}

impl SubAssign for Interval {
    #[inline(always)]
    fn sub_assign(&mut self, rhs: Interval) {
        *self = *self - rhs;
    }
}

impl MulAssign for Interval {
    #[inline(always)]
    fn mul_assign(&mut self, rhs: Interval) {
        *self = *self * rhs;
    }
}

impl From<f64> for Interval {
    /// The degenerate interval of an exactly known float.
    fn from(x: f64) -> Interval {
        Interval::point(x)
    }
}
