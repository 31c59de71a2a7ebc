//! Interval 3-vectors and 3×3 matrices, and squared norms written with each
//! coordinate once.

use super::Interval;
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
