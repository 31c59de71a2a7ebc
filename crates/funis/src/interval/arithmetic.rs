//! The [`Interval`] type: closed real intervals with outward-rounded arithmetic.
//!
//! # Semantics
//!
//! An `Interval` is a closed, connected set of reals `[lo, hi]` with
//! `-∞ ≤ lo ≤ hi ≤ +∞` (the infinite bounds stand for unbounded sets, as in
//! IEEE 1788's set-based flavour), or the empty set. Bounds are never NaN. The
//! empty set is stored as `lo = +∞, hi = −∞` and every operation maps empty
//! inputs to the empty output. `==` compares the two bounds: two intervals are
//! equal when they are the same set. There are no decorations.
//!
//! # Soundness argument
//!
//! Every operation returns an interval that contains the exact range of the
//! real operation over its arguments (the *containment* property of IEEE 1788).
//! It is obtained in two steps:
//!
//! 1. each bound is computed by a **correctly rounded** primitive in the default
//!    rounding mode (round to nearest, ties to even): IEEE-754 `+ − × ÷ √`,
//!    which Rust guarantees on every target, and CORE-MATH's correctly rounded
//!    elementary functions (`core-math` crate) — never the platform's libm,
//!    whose error bounds are not documented;
//! 2. the rounded value `r` of an exact value `x` satisfies `|x − r| ≤ ulp/2`,
//!    so `x ∈ [next_down(r), next_up(r)]`: the lower bound is moved one float
//!    down and the upper bound one float up ([`down`], [`up`]). Overflow
//!    is covered: a rounded `+∞` upper bound is kept, a rounded `+∞` lower bound
//!    becomes `f64::MAX`, which is below any exact value that rounds to `+∞`.
//!
//! The result of step 2 is at most one ulp wider on each side than the tightest
//! enclosure ("accurate" rather than "tight" in the terms of IEEE 1788), which
//! is the price of not switching the FPU rounding mode: no MXCSR save/restore,
//! no `-C target-cpu` requirement, a few nanoseconds per operation on any
//! x86-64. Bounds of operations that are exact by construction (negation,
//! `min`, `max`, `abs`, hull, intersection) are not widened.
//!
//! Where an extremum of a function lies inside the argument (`sqr`, `cosh`,
//! `sin`, …), the range is computed from the function's monotone pieces; the
//! location test is itself done in interval arithmetic and errs on the side of
//! including the extremum.

use std::fmt;

/// A closed real interval `[lo, hi]` (possibly unbounded) or the empty set.
///
/// See the [module documentation](self) for the semantics and the soundness
/// argument of the arithmetic.
///
/// # Example
///
/// ```
/// use funis::interval::Interval;
/// let x = Interval::new(1.0, 2.0);
/// let y = x * x - x; // dependency effect: [−1, 3], wider than the range [0, 2]
/// assert!(y.contains(0.0) && y.lo() <= -1.0 && y.hi() >= 3.0);
/// assert!(x.sqr().hi() >= 4.0 && x.sqr().lo() <= 1.0);
/// ```
#[derive(Clone, Copy, PartialEq)]
pub struct Interval {
    pub(super) lo: f64,
    pub(super) hi: f64,
}

/// The largest float strictly below `x` (or `x` itself for `−∞`): a sound lower
/// bound for any exact value that rounds to nearest to `x`.
#[inline(always)]
#[must_use]
pub fn down(x: f64) -> f64 {
    x.next_down()
}

/// The smallest float strictly above `x` (or `x` itself for `+∞`): a sound upper
/// bound for any exact value that rounds to nearest to `x`.
#[inline(always)]
#[must_use]
pub fn up(x: f64) -> f64 {
    x.next_up()
}

impl Interval {
    /// The empty set.
    pub const EMPTY: Interval = Interval {
        lo: f64::INFINITY,
        hi: f64::NEG_INFINITY,
    };
    /// The whole real line `[−∞, +∞]`.
    pub const ENTIRE: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };
    /// `[0, 0]`.
    pub const ZERO: Interval = Interval { lo: 0.0, hi: 0.0 };
    /// `[1, 1]`.
    pub const ONE: Interval = Interval { lo: 1.0, hi: 1.0 };
    /// An enclosure of π (the two floats around it).
    pub const PI: Interval = Interval {
        lo: std::f64::consts::PI,
        hi: 3.141_592_653_589_793_6,
    };
    /// An enclosure of π/2.
    pub const HALF_PI: Interval = Interval {
        lo: std::f64::consts::FRAC_PI_2,
        hi: 1.570_796_326_794_896_8,
    };
    /// An enclosure of 2π.
    pub const TWO_PI: Interval = Interval {
        lo: std::f64::consts::TAU,
        hi: 6.283_185_307_179_587,
    };

    /// The interval `[lo, hi]`.
    ///
    /// # Panics
    ///
    /// If a bound is NaN or `lo > hi`; use [`Interval::try_new`] for user input.
    #[inline]
    #[must_use]
    pub fn new(lo: f64, hi: f64) -> Interval {
        Self::try_new(lo, hi).unwrap_or_else(|| panic!("invalid interval [{lo}, {hi}]"))
    }

    /// The interval `[lo, hi]`, or `None` if a bound is NaN, `lo > hi`, or the
    /// set would be empty (`lo = hi = ±∞`).
    #[inline]
    #[must_use]
    pub fn try_new(lo: f64, hi: f64) -> Option<Interval> {
        (lo <= hi && lo < f64::INFINITY && hi > f64::NEG_INFINITY).then_some(Interval { lo, hi })
    }

    /// The degenerate interval `[x, x]` (`x` must be finite).
    #[inline]
    #[must_use]
    pub fn point(x: f64) -> Interval {
        Self::new(x, x)
    }

    /// Builds from bounds known to be ordered, for internal use after rounding.
    #[inline(always)]
    pub(crate) const fn from_bounds_unchecked(lo: f64, hi: f64) -> Interval {
        Interval { lo, hi }
    }

    /// The smallest float interval containing the real number `x` given by its
    /// nearest float `r` when `x` is not known to be exactly representable.
    #[inline]
    #[must_use]
    pub fn around(r: f64) -> Interval {
        Interval {
            lo: down(r),
            hi: up(r),
        }
    }

    /// Lower bound (`+∞` for the empty set).
    #[inline(always)]
    #[must_use]
    pub fn lo(self) -> f64 {
        self.lo
    }

    /// Upper bound (`−∞` for the empty set).
    #[inline(always)]
    #[must_use]
    pub fn hi(self) -> f64 {
        self.hi
    }

    /// Whether this is the empty set.
    #[inline(always)]
    #[must_use]
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn is_empty(self) -> bool {
        // `!(lo <= hi)` is also true for a NaN bound, which never occurs.
        !(self.lo <= self.hi)
    }

    /// Whether the point `x` belongs to the interval.
    #[inline]
    #[must_use]
    pub fn contains(self, x: f64) -> bool {
        self.lo <= x && x <= self.hi
    }

    /// Whether `self ⊆ other` (the empty set is a subset of everything).
    #[inline]
    #[must_use]
    pub fn subset(self, other: Interval) -> bool {
        self.is_empty() || (other.lo <= self.lo && self.hi <= other.hi)
    }

    /// Whether `self` lies in the interior of `other`.
    #[inline]
    #[must_use]
    pub fn interior(self, other: Interval) -> bool {
        self.is_empty() || (other.lo < self.lo && self.hi < other.hi)
    }

    /// Whether the two sets have no common point.
    #[inline]
    #[must_use]
    pub fn disjoint(self, other: Interval) -> bool {
        self.is_empty() || other.is_empty() || self.hi < other.lo || other.hi < self.lo
    }

    /// Whether every bound is finite (false for the empty set).
    #[inline]
    #[must_use]
    pub fn is_bounded(self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }

    /// Width `hi − lo`, rounded up (an upper bound of the exact width); 0 for
    /// the empty set.
    #[inline]
    #[must_use]
    pub fn width(self) -> f64 {
        if self.is_empty() || self.lo == self.hi {
            0.0
        } else {
            up(self.hi - self.lo)
        }
    }

    /// Midpoint, a float inside the interval (finite for bounded intervals;
    /// 0 for the entire line, ±MAX for half-lines).
    #[inline]
    #[must_use]
    pub fn mid(self) -> f64 {
        debug_assert!(!self.is_empty());
        match (self.lo.is_finite(), self.hi.is_finite()) {
            (true, true) => {
                let m = 0.5 * self.lo + 0.5 * self.hi;
                m.clamp(self.lo, self.hi)
            }
            (false, false) => 0.0,
            (false, true) => -f64::MAX,
            (true, false) => f64::MAX,
        }
    }

    /// Magnitude `max |x|` over the interval.
    #[inline]
    #[must_use]
    pub fn mag(self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }

    /// Mignitude `min |x|` over the interval.
    #[inline]
    #[must_use]
    pub fn mig(self) -> f64 {
        if self.lo > 0.0 {
            self.lo
        } else if self.hi < 0.0 {
            -self.hi
        } else {
            0.0
        }
    }

    /// Smallest interval containing both sets.
    #[inline]
    #[must_use]
    pub fn hull(self, other: Interval) -> Interval {
        Interval {
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
        }
    }

    /// Intersection of the two sets (possibly empty).
    #[inline]
    #[must_use]
    pub fn intersect(self, other: Interval) -> Interval {
        let r = Interval {
            lo: self.lo.max(other.lo),
            hi: self.hi.min(other.hi),
        };
        if r.is_empty() {
            Interval::EMPTY
        } else {
            r
        }
    }

    /// The two halves `[lo, m]` and `[m, hi]` around the midpoint.
    #[inline]
    #[must_use]
    pub fn bisect(self) -> (Interval, Interval) {
        let m = self.mid();
        (
            Interval { lo: self.lo, hi: m },
            Interval { lo: m, hi: self.hi },
        )
    }

    /// Pointwise absolute value (exact).
    #[inline]
    #[must_use]
    pub fn abs(self) -> Interval {
        if self.is_empty() || self.lo >= 0.0 {
            self
        } else if self.hi <= 0.0 {
            -self
        } else {
            Interval {
                lo: 0.0,
                hi: (-self.lo).max(self.hi),
            }
        }
    }

    /// Pointwise minimum (exact).
    #[inline]
    #[must_use]
    pub fn min(self, other: Interval) -> Interval {
        if self.is_empty() || other.is_empty() {
            return Interval::EMPTY;
        }
        Interval {
            lo: self.lo.min(other.lo),
            hi: self.hi.min(other.hi),
        }
    }

    /// Pointwise maximum (exact).
    #[inline]
    #[must_use]
    pub fn max(self, other: Interval) -> Interval {
        if self.is_empty() || other.is_empty() {
            return Interval::EMPTY;
        }
        Interval {
            lo: self.lo.max(other.lo),
            hi: self.hi.max(other.hi),
        }
    }

    /// `{x² : x ∈ self}`, tight up to one ulp (not `self * self`, which
    /// over-estimates when 0 is inside).
    #[inline]
    #[must_use]
    pub fn sqr(self) -> Interval {
        if self.is_empty() {
            return self;
        }
        if self.lo >= 0.0 {
            Interval {
                lo: down(self.lo * self.lo).max(0.0),
                hi: up(self.hi * self.hi),
            }
        } else if self.hi <= 0.0 {
            Interval {
                lo: down(self.hi * self.hi).max(0.0),
                hi: up(self.lo * self.lo),
            }
        } else {
            let m = self.lo.abs().max(self.hi);
            Interval {
                lo: 0.0,
                hi: up(m * m),
            }
        }
    }

    /// `{√x : x ∈ self, x ≥ 0}` (empty if `self < 0`).
    #[inline]
    #[must_use]
    pub fn sqrt(self) -> Interval {
        let x = self.intersect(Interval {
            lo: 0.0,
            hi: f64::INFINITY,
        });
        if x.is_empty() {
            return Interval::EMPTY;
        }
        Interval {
            lo: down(x.lo.sqrt()).max(0.0),
            hi: up(x.hi.sqrt()),
        }
    }

    /// `{1/x : x ∈ self, x ≠ 0}`, as the hull (entire line if 0 is interior).
    #[inline]
    #[must_use]
    pub fn recip(self) -> Interval {
        Interval::ONE / self
    }

    /// Fused `self × b + c` evaluated as two rounded operations.
    #[inline]
    #[must_use]
    pub fn mul_add(self, b: Interval, c: Interval) -> Interval {
        self * b + c
    }
}

impl fmt::Debug for Interval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl fmt::Display for Interval {
    /// Bounds printed with Rust's shortest round-trip representation, so the
    /// printed interval parses back to the same floats.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_empty() {
            write!(f, "∅")
        } else {
            write!(f, "[{:?}, {:?}]", self.lo, self.hi)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_enclose_pi() {
        assert!(Interval::PI.lo() < Interval::PI.hi());
        assert_eq!(Interval::PI.hi(), up(std::f64::consts::PI));
        assert_eq!(Interval::HALF_PI.hi(), up(std::f64::consts::FRAC_PI_2));
        assert_eq!(Interval::TWO_PI.hi(), up(std::f64::consts::TAU));
    }

    #[test]
    fn division_cases() {
        let x = Interval::new(1.0, 2.0);
        assert_eq!(x / Interval::new(-1.0, 1.0), Interval::ENTIRE);
        assert!((x / Interval::ZERO).is_empty());
        let h = x / Interval::new(0.0, 4.0);
        assert!(h.hi() == f64::INFINITY && h.lo() <= 0.25 && h.lo() > 0.24);
        let h = -x / Interval::new(0.0, 4.0);
        assert!(h.lo() == f64::NEG_INFINITY && h.hi() >= -0.25);
        let h = x / Interval::new(-4.0, 0.0);
        assert!(h.lo() == f64::NEG_INFINITY && h.hi() >= -0.25 && h.hi() <= 0.0);
        assert_eq!(Interval::ZERO / Interval::new(0.0, 1.0), Interval::ZERO);
        let u = Interval::new(1.0, f64::INFINITY);
        let q = u / u;
        assert!(q.lo() <= 0.0 && q.hi() == f64::INFINITY);
    }

    #[test]
    fn multiplication_with_infinities_and_zero() {
        let z = Interval::ZERO;
        assert!(Interval::ZERO.subset(z * Interval::ENTIRE));
        assert!((z * Interval::ENTIRE).subset(Interval::new(-1e-300, 1e-300)));
        let r = Interval::new(-1.0, 0.0) * Interval::new(1.0, f64::INFINITY);
        assert_eq!(r.lo(), f64::NEG_INFINITY);
        assert!(r.hi() >= 0.0 && r.hi() < 1e-300);
    }

    #[test]
    fn empty_propagates() {
        let e = Interval::EMPTY;
        let x = Interval::new(1.0, 2.0);
        for r in [e + x, x - e, e * x, x / e, e.sqr(), e.sqrt(), e.abs(), -e] {
            assert!(r.is_empty(), "{r}");
        }
        assert!(Interval::new(-2.0, -1.0).sqrt().is_empty());
        assert!(Interval::try_new(2.0, 1.0).is_none());
        assert!(Interval::try_new(f64::NAN, 1.0).is_none());
    }

    #[test]
    fn overflow_is_enclosed() {
        let big = Interval::point(f64::MAX);
        let s = big + big;
        assert_eq!(s.hi(), f64::INFINITY);
        assert!(s.lo() >= f64::MAX * 0.5);
    }
}
