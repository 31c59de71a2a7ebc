//! Interval 3-vectors and 3×3 matrices, and squared norms written with each
//! coordinate once.

use super::{down, up, Interval};
use std::ops::{Add, Index, IndexMut, Neg, Sub};

/// A 3-vector of intervals (a box in ℝ³), e.g. a point known to a tolerance.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IVec3(pub [Interval; 3]);

/// A 3×3 matrix of intervals, row-major: `m.0[row][column]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IMat3(pub [[Interval; 3]; 3]);

impl IVec3 {
    /// The largest Euclidean norm of a point of the box, rounded up.
    #[must_use]
    pub fn max_norm(&self) -> f64 {
        IVec3(self.0.map(|x| Interval::point(x.mag())))
            .norm_squared()
            .sqrt()
            .hi()
    }

    /// The smallest box holding both boxes.
    #[must_use]
    pub fn hull(&self, other: &IVec3) -> IVec3 {
        IVec3([0, 1, 2].map(|k| self.0[k].hull(other.0[k])))
    }

    /// The degenerate box of a float point.
    #[must_use]
    pub fn point(p: [f64; 3]) -> IVec3 {
        IVec3(p.map(Interval::point))
    }

    /// Squared Euclidean norm `x² + y² + z²`, each coordinate appearing once
    /// (so the enclosure is the exact range up to rounding).
    #[inline]
    #[must_use]
    pub fn norm_squared(&self) -> Interval {
        self.0[0].sqr() + self.0[1].sqr() + self.0[2].sqr()
    }

    /// Dot product (interval evaluation; coordinates of both vectors appear once).
    #[inline]
    #[must_use]
    pub fn dot(&self, other: &IVec3) -> Interval {
        self.0[0] * other.0[0] + self.0[1] * other.0[1] + self.0[2] * other.0[2]
    }

    /// Whether every coordinate of `p` lies in the box.
    #[must_use]
    pub fn contains(&self, p: [f64; 3]) -> bool {
        (0..3).all(|k| self.0[k].contains(p[k]))
    }

    /// Midpoint of the box.
    #[must_use]
    pub fn mid(&self) -> [f64; 3] {
        self.0.map(Interval::mid)
    }
}

/// Enclosure of `p·n` for two float vectors, a few times cheaper than the
/// interval product of their degenerate boxes: the float evaluation `s` and
/// a bound on its error (Higham, eq. 3.5: `|s − p·n| ≤ γ₃·Σ|pᵢnᵢ|`, `γ₃ =
/// 3u/(1 − 3u)`, `u = 2⁻⁵³`), taken as `2⁻⁵¹·m` with `m` the float sum of the
/// computed `|pᵢnᵢ|` (`4u·m` covers `γ₃` and the roundings of the products
/// and of `m`), plus `2⁻¹⁰⁶⁰` for products that underflow; the bounds are
/// then rounded outward. Where something overflows (or is NaN), the interval
/// product.
#[inline]
#[must_use]
pub fn dot_of_points(p: [f64; 3], n: [f64; 3]) -> Interval {
    const FOUR_U: f64 = 2.0 * f64::EPSILON; // 2⁻⁵¹
    const UNDERFLOW: f64 = f64::MIN_POSITIVE / 274_877_906_944.0; // 2⁻¹⁰²² / 2³⁸ = 2⁻¹⁰⁶⁰, exact
    let t = [p[0] * n[0], p[1] * n[1], p[2] * n[2]];
    let s = (t[0] + t[1]) + t[2];
    let e = ((t[0].abs() + t[1].abs()) + t[2].abs()) * FOUR_U + UNDERFLOW;
    if s.is_finite() && e.is_finite() {
        Interval::from_bounds_unchecked(down(s - e), up(s + e))
    } else {
        IVec3::point(p).dot(&IVec3::point(n))
    }
}

/// Enclosure of `c·x` for a float vector `c` and an interval vector `x` (the
/// preconditioned products `C·[A]` of the statics), in midpoint–radius form:
/// with `x_k ⊆ m_k ± ρ_k` (`ρ_k` the larger distance from the float midpoint
/// to a bound, rounded to nearest: the exact one is at most `(1 + 2u)·ρ_k`),
/// the float `s = Σ c_k·m_k`, `a = Σ |c_k·m_k|` and `r = Σ |c_k|·ρ_k` (each
/// rounded to nearest), every `c·x` lies within `(r + g·a)·(1 + g)` of `s`,
/// `g = 2(n + 2)u` (Higham's `γₙ` for the rounding of `s`, `a` and `r`, and
/// the `ρ_k`'s, with room), plus `2⁻¹⁰⁶⁰` for products that underflow; that
/// radius and the bounds are rounded outward. Where a bound
/// is unbounded or something overflows, the interval dot product.
#[must_use]
pub fn float_dot(c: &[f64], x: &[Interval]) -> Interval {
    if x.iter().any(|v| v.is_empty()) {
        return Interval::EMPTY;
    }
    dot_of_mid_radius(c, x.iter().map(|&xk| mid_radius(xk)), x)
}

/// `x`'s float midpoint and radius as [`float_dot`] takes them.
fn mid_radius(x: Interval) -> (f64, f64) {
    let m = 0.5 * x.lo() + 0.5 * x.hi();
    (m, (x.hi() - m).max(m - x.lo()))
}

/// [`float_dot`] of `c` and the non-empty `x`, whose midpoints and radii
/// are `parts`.
fn dot_of_mid_radius(
    c: &[f64],
    parts: impl Iterator<Item = (f64, f64)>,
    x: &[Interval],
) -> Interval {
    const UNDERFLOW: f64 = f64::MIN_POSITIVE / 274_877_906_944.0; // 2⁻¹⁰⁶⁰, exact
    let (mut s, mut a, mut r) = (0.0, 0.0, 0.0);
    for (&ck, (m, rho)) in c.iter().zip(parts) {
        let p = ck * m;
        s += p;
        a += p.abs();
        r += ck.abs() * rho;
    }
    let g = (2 * (c.len() + 2)) as f64 * (0.5 * f64::EPSILON);
    let radius = up(up(up(r + up(g * a)) * (1.0 + g)) + UNDERFLOW);
    if s.is_finite() && radius.is_finite() {
        Interval::from_bounds_unchecked(down(s - radius), up(s + radius))
    } else {
        interval_dot(c, x)
    }
}

/// One interval vector prepared for several [`float_dot`]s with it (the
/// rows of a preconditioner): its midpoints and radii taken once.
pub struct FloatDots<const N: usize> {
    x: [Interval; N],
    parts: [(f64, f64); N],
    empty: bool,
}

impl<const N: usize> FloatDots<N> {
    /// `x` prepared.
    #[must_use]
    pub fn new(x: &[Interval; N]) -> FloatDots<N> {
        FloatDots {
            x: *x,
            parts: x.map(mid_radius),
            empty: x.iter().any(|v| v.is_empty()),
        }
    }

    /// `float_dot(c, x)`, the same interval.
    #[must_use]
    pub fn dot(&self, c: &[f64; N]) -> Interval {
        if self.empty {
            return Interval::EMPTY;
        }
        dot_of_mid_radius(c, self.parts.iter().copied(), &self.x)
    }
}

/// `c·x` for a float vector `c` and an interval vector `x` in interval
/// arithmetic, term by term (where [`float_dot`]'s bound does not apply, and
/// where each term's enclosure matters, as in a Krawczyk step).
#[must_use]
pub fn interval_dot(c: &[f64], x: &[Interval]) -> Interval {
    c.iter()
        .zip(x)
        .fold(Interval::ZERO, |acc, (&ck, xk)| acc + xk.scale(ck))
}

impl Index<usize> for IVec3 {
    type Output = Interval;
    fn index(&self, k: usize) -> &Interval {
        &self.0[k]
    }
}

impl IndexMut<usize> for IVec3 {
    fn index_mut(&mut self, k: usize) -> &mut Interval {
        &mut self.0[k]
    }
}

impl Add for IVec3 {
    type Output = IVec3;
    fn add(self, rhs: IVec3) -> IVec3 {
        IVec3([
            self.0[0] + rhs.0[0],
            self.0[1] + rhs.0[1],
            self.0[2] + rhs.0[2],
        ])
    }
}

impl Sub for IVec3 {
    type Output = IVec3;
    fn sub(self, rhs: IVec3) -> IVec3 {
        IVec3([
            self.0[0] - rhs.0[0],
            self.0[1] - rhs.0[1],
            self.0[2] - rhs.0[2],
        ])
    }
}

impl Neg for IVec3 {
    type Output = IVec3;
    fn neg(self) -> IVec3 {
        IVec3(self.0.map(|x| -x))
    }
}

impl IMat3 {
    /// `Mᵀ·v` by interval evaluation (e.g. `Rᵀ·v`, world to platform frame).
    #[must_use]
    pub fn mul_vec_transposed(&self, v: &IVec3) -> IVec3 {
        IVec3([0, 1, 2].map(|i| self.0[0][i] * v[0] + self.0[1][i] * v[1] + self.0[2][i] * v[2]))
    }

    /// Matrix–vector product by interval evaluation (each entry of `v`
    /// appears once per row).
    #[inline]
    #[must_use]
    pub fn mul_vec(&self, v: &IVec3) -> IVec3 {
        let r = |i: usize| self.0[i][0] * v.0[0] + self.0[i][1] * v.0[1] + self.0[i][2] * v.0[2];
        IVec3([r(0), r(1), r(2)])
    }

    /// Whether the float matrix `m` (row-major) lies in the interval matrix.
    #[must_use]
    pub fn contains(&self, m: &[[f64; 3]; 3]) -> bool {
        (0..3).all(|i| (0..3).all(|j| self.0[i][j].contains(m[i][j])))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// `a·b` as an unevaluated sum `hi + lo` (error-free products by FMA,
    /// compensated sums): exact to about `u²` of the terms.
    fn double_double_dot(a: [f64; 3], b: [f64; 3]) -> (f64, f64) {
        let two_sum = |x: f64, y: f64| {
            let s = x + y;
            let z = s - x;
            (s, (x - (s - z)) + (y - z))
        };
        let (mut hi, mut lo) = (0.0, 0.0);
        for k in 0..3 {
            let p = a[k] * b[k];
            let e = a[k].mul_add(b[k], -p);
            let (s, err) = two_sum(hi, p);
            hi = s;
            lo += err + e;
        }
        two_sum(hi, lo)
    }

    proptest! {
        /// The float dot product's enclosure holds the (nearly) exact value,
        /// with cancellation, mixed magnitudes and subnormal products.
        #[test]
        fn dot_of_points_encloses_the_exact_value(
            a in prop::array::uniform3(-1e3f64..1e3), b in prop::array::uniform3(-1e3f64..1e3),
            scale in prop::array::uniform3(-320i32..300), cancel in 0.0f64..1.0,
        ) {
            let a = [0, 1, 2].map(|k| a[k] * 2f64.powi(scale[k] / 2));
            let mut b = [0, 1, 2].map(|k| b[k] * 2f64.powi(scale[k] - scale[k] / 2));
            // Near cancellation: the third term nearly undoes the first two.
            if cancel < 0.5 && a[2] != 0.0 {
                b[2] = -(a[0] * b[0] + a[1] * b[1]) / a[2];
            }
            let d = dot_of_points(a, b);
            let (hi, lo) = double_double_dot(a, b);
            prop_assume!(hi.is_finite() && lo.is_finite());
            // lo ≤ hi + lo ≤ hi: compared as exact differences.
            prop_assert!(d.lo() <= hi && (d.lo() < hi || lo >= 0.0), "{d} vs {hi} + {lo}");
            prop_assert!(hi <= d.hi() && (hi < d.hi() || lo <= 0.0), "{d} vs {hi} + {lo}");
            prop_assert!((d.lo() - hi) <= lo && lo <= (d.hi() - hi), "{d} vs {hi} + {lo}");
        }
    }

    /// `c·x` as `hi + lo`, as [`double_double_dot`], for any length.
    fn double_double(c: &[f64], x: &[f64]) -> (f64, f64) {
        let two_sum = |x: f64, y: f64| {
            let s = x + y;
            let z = s - x;
            (s, (x - (s - z)) + (y - z))
        };
        let (mut hi, mut lo) = (0.0, 0.0);
        for (a, b) in c.iter().zip(x) {
            let p = a * b;
            let (s, err) = two_sum(hi, p);
            hi = s;
            lo += err + a.mul_add(*b, -p);
        }
        two_sum(hi, lo)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3000))]
        /// The midpoint–radius enclosure of `c·x` holds the (nearly) exact
        /// `c·p` of points `p` of `x` (its corners and a random point), with
        /// mixed magnitudes, cancellation, point and wide intervals, and
        /// subnormal products.
        #[test]
        fn float_dot_encloses_the_exact_values(
            c in prop::collection::vec(-1e3f64..1e3, 6),
            mid in prop::collection::vec(-1e3f64..1e3, 6),
            width in prop::collection::vec(prop_oneof![Just(0.0), 0.0f64..1e-6, 0.0f64..10.0], 6),
            scale in prop::collection::vec(-320i32..300, 6),
            t in prop::collection::vec(0.0f64..=1.0, 6),
            corner in 0u32..64, cancel in any::<bool>(),
        ) {
            let c: Vec<f64> = (0..6).map(|k| c[k] * 2f64.powi(scale[k] / 2)).collect();
            let mut mid: Vec<f64> = (0..6).map(|k| mid[k] * 2f64.powi(scale[k] - scale[k] / 2)).collect();
            if cancel && c[5] != 0.0 {
                mid[5] = -(0..5).map(|k| c[k] * mid[k]).sum::<f64>() / c[5];
            }
            let x: Vec<Interval> = (0..6)
                .map(|k| {
                    let w = width[k] * mid[k].abs().max(1e-300);
                    Interval::new(mid[k] - w, mid[k] + w)
                })
                .collect();
            let d = float_dot(&c, &x);
            let c6: [f64; 6] = std::array::from_fn(|k| c[k]);
            let x6: [Interval; 6] = std::array::from_fn(|k| x[k]);
            let e = FloatDots::new(&x6).dot(&c6);
            prop_assert!(e.lo().to_bits() == d.lo().to_bits() && e.hi().to_bits() == d.hi().to_bits(), "{e} vs {d}");
            let inner = |k: usize| (x[k].lo() + t[k] * (x[k].hi() - x[k].lo())).clamp(x[k].lo(), x[k].hi());
            let corner_point = |k: usize| if corner >> k & 1 == 1 { x[k].hi() } else { x[k].lo() };
            for p in [(0..6).map(inner).collect::<Vec<f64>>(), (0..6).map(corner_point).collect()] {
                let (hi, lo) = double_double(&c, &p);
                prop_assume!(hi.is_finite() && lo.is_finite());
                prop_assert!(d.lo() <= hi && (d.lo() < hi || lo >= 0.0), "{d} vs {hi} + {lo}");
                prop_assert!(hi <= d.hi() && (hi < d.hi() || lo <= 0.0), "{d} vs {hi} + {lo}");
                prop_assert!((d.lo() - hi) <= lo && lo <= (d.hi() - hi), "{d} vs {hi} + {lo}");
            }
        }
    }

    #[test]
    fn float_dot_of_unbounded_or_overflowing_terms_is_the_interval_dot() {
        let x = [Interval::new(0.0, f64::INFINITY), Interval::ONE];
        assert_eq!(float_dot(&[1.0, 2.0], &x).hi(), f64::INFINITY);
        let d = float_dot(
            &[1e308, 1e308],
            &[Interval::point(10.0), Interval::point(-10.0)],
        );
        assert!(d.lo() == f64::NEG_INFINITY && d.hi() == f64::INFINITY);
        assert!(float_dot(&[1.0], &[Interval::EMPTY]).is_empty());
    }

    #[test]
    fn dot_of_points_overflows_to_the_interval_product() {
        let d = dot_of_points([1e308, 1e308, 0.0], [10.0, -10.0, 1.0]);
        assert!(d.lo() == f64::NEG_INFINITY && d.hi() == f64::INFINITY);
    }

    #[test]
    fn norm_squared_is_tight_around_zero() {
        let v = IVec3([
            Interval::new(-1.0, 1.0),
            Interval::new(2.0, 3.0),
            Interval::ZERO,
        ]);
        let n = v.norm_squared();
        assert!(n.lo() <= 4.0 && n.lo() > 3.99 && n.hi() >= 10.0 && n.hi() < 10.01);
    }
}
