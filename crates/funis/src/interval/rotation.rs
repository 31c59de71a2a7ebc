//! Rotation matrices over boxes of roll–pitch–yaw angles, enclosed tightly.
//!
//! # Angle convention (the one used everywhere in funis)
//!
//! The orientation of the platform is given by roll φ, pitch θ and yaw ψ, in
//! radians, as rotations about the **fixed** axes x, then y, then z:
//! `R = Rz(ψ)·Ry(θ)·Rx(φ)`, and `R` maps platform-frame coordinates to world
//! coordinates (`world_from_platform`).
//!
//! # Enclosure
//!
//! Every entry of `R`, and every coordinate of a rotated vector `R·v`, is a sum
//! of products in which each angle contributes a factor `cos`, `sin` or 1. Its
//! partial derivative with respect to an angle is the same expression with that
//! angle's `(cos, sin, 1)` replaced by `(−sin, cos, 0)`, so it is enclosed by
//! the same code. Where a partial derivative has a constant sign over the box, the
//! function is monotone in that variable and its minimum (maximum) lies on one
//! face: the variable is pinned to that bound (the classical monotonicity
//! test). The result is intersected with the natural interval evaluation. When
//! all partial derivatives have a constant sign the enclosure is the exact range
//! up to rounding.

use super::{IMat3, IVec3, Interval};
use std::cell::OnceCell;

/// `(cos, sin, 1)` of the three angles, as intervals; the third factor, of the
/// terms in which the angle does not appear, is `true` for 1 and `false` for 0
/// (in a derivative with respect to that angle).
type Trig = [(Interval, Interval, bool); 3];

/// Cosine and sine of an angle box and of its two end points.
#[derive(Clone, Copy)]
struct AngleTrig {
    whole: (Interval, Interval, bool),
    at_lo: (Interval, Interval, bool),
    at_hi: (Interval, Interval, bool),
}

/// `(cos, sin, 1)` from the correctly rounded cosine and sine of a float
/// angle: one ulp either way, within `[−1, 1]`.
fn point_trig((c, s): (f64, f64)) -> (Interval, Interval, bool) {
    let clamp =
        |r: f64| Interval::from_bounds_unchecked(r.next_down().max(-1.0), r.next_up().min(1.0));
    (clamp(c), clamp(s), true)
}

impl AngleTrig {
    fn new(a: Interval) -> AngleTrig {
        let (sin, cos, [at_lo, at_hi]) = a.sin_cos_with_ends();
        AngleTrig {
            whole: (cos, sin, true),
            at_lo: point_trig(at_lo),
            at_hi: point_trig(at_hi),
        }
    }
}

/// Row `i` of `R` from `(cos, sin, 1)` of roll, pitch, yaw, by natural
/// interval evaluation.
#[inline]
fn rotation_row(t: &Trig, i: usize) -> [Interval; 3] {
    let (cf, sf, f1) = t[0];
    let (ct, st, t1) = t[1];
    let (cp, sp, p1) = t[2];
    // A term without a factor of an angle vanishes in the derivative with
    // respect to that angle.
    let keep = |present: bool, x: Interval| if present { x } else { Interval::ZERO };
    match i {
        0 => [
            keep(f1, cp * ct),
            cp * st * sf - keep(t1, sp * cf),
            cp * st * cf + keep(t1, sp * sf),
        ],
        1 => [
            keep(f1, sp * ct),
            sp * st * sf + keep(t1, cp * cf),
            sp * st * cf - keep(t1, cp * sf),
        ],
        _ => [keep(f1 && p1, -st), keep(p1, ct * sf), keep(p1, ct * cf)],
    }
}

/// `R` from `(cos, sin, 1)` of roll, pitch, yaw by natural interval evaluation.
#[cfg(test)]
fn rotation_from_trig(t: &Trig) -> [[Interval; 3]; 3] {
    [rotation_row(t, 0), rotation_row(t, 1), rotation_row(t, 2)]
}

/// Replaces angle `k`'s `(cos, sin, 1)` by its derivative `(−sin, cos, 0)`.
#[inline]
fn differentiate(mut t: Trig, k: usize) -> Trig {
    let (c, s, _) = t[k];
    t[k] = (-s, c, false);
    t
}

/// Sign of an interval: `Some(true)` if ≥ 0, `Some(false)` if ≤ 0.
#[inline]
fn sign(d: Interval) -> Option<bool> {
    if d.lo() >= 0.0 {
        Some(true)
    } else if d.hi() <= 0.0 {
        Some(false)
    } else {
        None
    }
}

/// How many times [`RotationBox::matrix`] may bisect an angle on which an
/// entry is not monotone. [`RotationBox::rotate`], used in the pavers' hot
/// loops, does not bisect: there, bisecting the pose box recovers the same
/// tightness for less work (measured on the thesis6 GW paving: same paving
/// within 0.3 % of undetermined volume, 5× less time).
const SPLIT_DEPTH: u32 = 2;

/// Angles narrower than this (rad) are not bisected by the enclosure.
const MIN_SPLIT_WIDTH: f64 = 1e-9;

/// A row of `R` times `w`.
#[inline]
fn dot(row: &[Interval; 3], w: &IVec3) -> Interval {
    row[0] * w[0] + row[1] * w[1] + row[2] * w[2]
}

/// Enclosure of coordinate `i` of `R·v` over the angle box, by the
/// monotonicity test; angles on which it is not monotone are bisected up to
/// `depth` times. `natural` is the box's natural enclosure of `R·v`.
fn rotated_coordinate(
    rb: &RotationBox,
    v: &IVec3,
    natural: &IVec3,
    i: usize,
    depth: u32,
) -> Interval {
    if rb.fixed {
        // Point angles: the coordinate is linear in `v` with (rounded) point
        // coefficients, each `v_j` once, so the natural enclosure is its
        // range up to rounding; the monotonicity test would only repeat it.
        return natural[i];
    }
    let derivative_rows = rb.derivative_rows();
    // The yaw derivative of `R·v` is `e_z × R·v`: its natural enclosure is
    // that of `R·v`'s other coordinates (see `derivative_rows`), and the
    // third coordinate does not depend on yaw.
    let yaw = match i {
        0 => sign(-natural[1]),
        1 => sign(natural[0]),
        _ => Some(true),
    };
    let angle_signs = [
        sign(dot(&derivative_rows[0][i], v)),
        sign(dot(&derivative_rows[1][i], v)),
        yaw,
    ];
    if depth > 0 {
        let split = (0..3)
            .filter(|&k| angle_signs[k].is_none() && rb.angles[k].width() > MIN_SPLIT_WIDTH)
            .max_by(|&a, &b| rb.angles[a].width().total_cmp(&rb.angles[b].width()));
        if let Some(k) = split {
            let (left, right) = rb.halves(k);
            let hull = rotated_coordinate(left, v, &left.rotate_natural(v), i, depth - 1).hull(
                rotated_coordinate(right, v, &right.rotate_natural(v), i, depth - 1),
            );
            return natural[i].intersect(hull);
        }
    }
    let whole: Trig = rb.trig.map(|a| a.whole);
    let coord_signs = [0, 1, 2].map(|j| sign(rb.rows[i][j]));
    let bound = |minimise: bool| -> Interval {
        let mut t = whole;
        for k in 0..3 {
            if let Some(increasing) = angle_signs[k] {
                t[k] = if increasing == minimise {
                    rb.trig[k].at_lo
                } else {
                    rb.trig[k].at_hi
                };
            }
        }
        let mut w = *v;
        for j in 0..3 {
            if let Some(increasing) = coord_signs[j] {
                let x = if increasing == minimise {
                    v[j].lo()
                } else {
                    v[j].hi()
                };
                w[j] = Interval::from_bounds_unchecked(x, x);
            }
        }
        dot(&rotation_row(&t, i), &w)
    };
    natural[i].intersect(Interval::from_bounds_unchecked(
        bound(true).lo(),
        bound(false).hi(),
    ))
}

/// The rotations of a box of roll–pitch–yaw angles, with the sines, cosines,
/// the natural enclosure of `R` and of its partial derivatives computed once,
/// to enclose many rotated vectors of the same box. The halves of the box
/// (used where a coordinate is not monotone in an angle) are computed on first
/// use and shared by every vector.
#[derive(Clone)]
pub struct RotationBox {
    angles: [Interval; 3],
    trig: [AngleTrig; 3],
    rows: [[Interval; 3]; 3],
    /// Those of the partial derivatives, on first use.
    derivative_rows: OnceCell<[[[Interval; 3]; 3]; 3]>,
    /// Every angle a point.
    fixed: bool,
    halves: [OnceCell<Box<(RotationBox, RotationBox)>>; 3],
}

impl RotationBox {
    /// The rotations of the angle box `[roll, pitch, yaw]` (rad).
    #[must_use]
    pub fn new(angles: [Interval; 3]) -> RotationBox {
        RotationBox::from_trig(angles, angles.map(AngleTrig::new))
    }

    fn from_trig(angles: [Interval; 3], trig: [AngleTrig; 3]) -> RotationBox {
        let whole: Trig = trig.map(|a| a.whole);
        let rows = [0, 1, 2].map(|i| rotation_row(&whole, i));
        RotationBox {
            angles,
            trig,
            rows,
            derivative_rows: OnceCell::new(),
            fixed: angles.iter().all(|a| a.width() == 0.0),
            halves: Default::default(),
        }
    }

    /// The natural enclosures of the rows of `∂R/∂angle_k` (`[k][row]`).
    /// Those of roll and yaw are made of `R`'s: `∂R/∂φ = R·[e_x]×` has rows
    /// `(0, R_i2, −R_i1)` and `∂R/∂ψ = [e_z]×·R` rows `(−R_1, R_0, 0)`, and
    /// their natural evaluations are exactly those entries' (interval
    /// negation, sums and the sign cases of products are symmetric; tested
    /// against the direct evaluation), so only pitch's are evaluated.
    fn derivative_rows(&self) -> &[[[Interval; 3]; 3]; 3] {
        self.derivative_rows.get_or_init(|| {
            let r = &self.rows;
            let pitch = differentiate(self.trig.map(|a| a.whole), 1);
            [
                r.map(|row| [Interval::ZERO, row[2], -row[1]]),
                [0, 1, 2].map(|i| rotation_row(&pitch, i)),
                [r[1].map(|x| -x), r[0], [Interval::ZERO; 3]],
            ]
        })
    }

    /// The two halves of the box bisected along angle `k`.
    fn halves(&self, k: usize) -> (&RotationBox, &RotationBox) {
        let pair = self.halves[k].get_or_init(|| {
            let (left, right) = self.angles[k].bisect();
            let half = |x: Interval| {
                let mut angles = self.angles;
                let mut trig = self.trig;
                angles[k] = x;
                trig[k] = AngleTrig::new(x);
                RotationBox::from_trig(angles, trig)
            };
            Box::new((half(left), half(right)))
        });
        (&pair.0, &pair.1)
    }

    /// Tight enclosure of `{R·v : R in the box, v in the box v}`, coordinate by
    /// coordinate (monotonicity in the three angles and the three coordinates
    /// of `v`). Used for platform points `R·QB` over pose boxes.
    #[must_use]
    pub fn rotate(&self, v: &IVec3) -> IVec3 {
        let natural = self.rotate_natural(v);
        IVec3([0, 1, 2].map(|i| rotated_coordinate(self, v, &natural, i, 0)))
    }

    /// Natural enclosure of `{R·v}`: the rows of the whole box's sines and
    /// cosines times `v`. Cheap, and wider than [`RotationBox::rotate`], which
    /// it contains.
    #[must_use]
    pub fn rotate_natural(&self, v: &IVec3) -> IVec3 {
        IVec3([0, 1, 2].map(|i| dot(&self.rows[i], v)))
    }

    /// Natural enclosure of `(∂R/∂angle_k)·v` over the box (`k` = 0 roll, 1
    /// pitch, 2 yaw): the derivative of a rotated vector, for centred forms.
    #[must_use]
    pub fn derivative_rotate(&self, k: usize, v: &IVec3) -> IVec3 {
        let rows = &self.derivative_rows()[k];
        IVec3([0, 1, 2].map(|i| dot(&rows[i], v)))
    }

    /// The natural enclosure of the rotation matrices, entry by entry (from
    /// the sines and cosines of the whole box: cheap, wider than
    /// [`RotationBox::matrix`]).
    #[must_use]
    pub fn natural_matrix(&self) -> IMat3 {
        IMat3(
            self.rows
                .map(|row| row.map(|x| x.intersect(Interval::new(-1.0, 1.0)))),
        )
    }

    /// Tight enclosure of the rotation matrices, entry by entry.
    #[must_use]
    pub fn matrix(&self) -> IMat3 {
        let mut out = [[Interval::ZERO; 3]; 3];
        for j in 0..3 {
            let mut e = IVec3::point([0.0; 3]);
            e[j] = Interval::ONE;
            let natural = self.rotate_natural(&e);
            let column = [0, 1, 2].map(|i| rotated_coordinate(self, &e, &natural, i, SPLIT_DEPTH));
            for i in 0..3 {
                out[i][j] = column[i].intersect(Interval::new(-1.0, 1.0));
            }
        }
        IMat3(out)
    }
}

/// Tight enclosure of `{R(φ, θ, ψ) : (φ, θ, ψ) ∈ angles}` (roll, pitch, yaw in
/// rad), entry by entry; see [`RotationBox`].
///
/// # Example
///
/// ```
/// use funis::interval::{rotation_matrix, Interval};
/// let r = rotation_matrix(&[Interval::ZERO, Interval::ZERO, Interval::new(0.0, 0.1)]);
/// assert!(r.0[0][0].lo() >= 0.1f64.cos() - 1e-15 && r.0[0][0].hi() >= 1.0);
/// ```
#[must_use]
pub fn rotation_matrix(angles: &[Interval; 3]) -> IMat3 {
    RotationBox::new(*angles).matrix()
}

/// Tight enclosure of `{R(φ, θ, ψ)·v}` over an angle box and a box of `v`;
/// see [`RotationBox::rotate`].
#[must_use]
pub fn rotate_box(angles: &[Interval; 3], v: &IVec3) -> IVec3 {
    RotationBox::new(*angles).rotate(v)
}

/// The rotation matrix of float angles (roll, pitch, yaw in rad), for
/// point-wise computations.
#[must_use]
pub fn rotation_matrix_f64(angles: [f64; 3]) -> [[f64; 3]; 3] {
    let (sf, cf) = angles[0].sin_cos();
    let (st, ct) = angles[1].sin_cos();
    let (sp, cp) = angles[2].sin_cos();
    [
        [cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf],
        [sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf],
        [-st, ct * sf, ct * cf],
    ]
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn angle_box() -> impl Strategy<Value = [(f64, f64); 3]> {
        let one = (-4.0f64..4.0, 0.0f64..0.6).prop_map(|(c, w)| (c - w, c + w));
        [one.clone(), one.clone(), one]
    }

    fn lerp(lo: f64, hi: f64, t: f64) -> f64 {
        (lo + t * (hi - lo)).clamp(lo, hi)
    }

    proptest! {
        /// The derivative rows taken from `R`'s rows are the direct natural
        /// evaluation of the derivatives, bound for bound.
        #[test]
        fn derivative_rows_are_the_direct_evaluation(
            b in angle_box(), v in prop::array::uniform3((-2.0f64..2.0, 0.0f64..0.1)),
        ) {
            let rb = RotationBox::new(b.map(|(lo, hi)| Interval::new(lo, hi)));
            let whole: Trig = rb.trig.map(|a| a.whole);
            let direct = [0, 1, 2].map(|k| {
                let d = differentiate(whole, k);
                [0, 1, 2].map(|i| rotation_row(&d, i))
            });
            let bounds = |x: &Interval| (x.lo().to_bits(), x.hi().to_bits());
            for k in 0..3 { for i in 0..3 { for j in 0..3 {
                let (a, d) = (rb.derivative_rows()[k][i][j], direct[k][i][j]);
                // (0 and −0 are the same bound.)
                prop_assert!(bounds(&a) == bounds(&d) || (a.lo() == d.lo() && a.hi() == d.hi()),
                    "∂R/∂{k} [{i}][{j}]: {a} vs {d}");
            }}}
            // The yaw derivatives of R·v are the natural R·v's other
            // coordinates, as `rotated_coordinate` takes them.
            let v = IVec3(v.map(|(c, w)| Interval::new(c - w, c + w)));
            let natural = rb.rotate_natural(&v);
            let (d0, d1) = (dot(&direct[2][0], &v), dot(&direct[2][1], &v));
            prop_assert!(d0.lo() == -natural[1].hi() && d0.hi() == -natural[1].lo());
            prop_assert!(d1.lo() == natural[0].lo() && d1.hi() == natural[0].hi());
        }

        #[test]
        fn rotation_encloses_points(b in angle_box(), t in prop::array::uniform3(0.0f64..=1.0)) {
            let angles = b.map(|(lo, hi)| Interval::new(lo, hi));
            let r = rotation_matrix(&angles);
            let p = [0, 1, 2].map(|k| lerp(b[k].0, b[k].1, t[k]));
            // Point values from correctly rounded trig, enclosed tightly.
            let exact = rotation_from_trig(&p.map(|a| point_trig((core_math::cos(a), core_math::sin(a)))));
            for i in 0..3 { for j in 0..3 {
                prop_assert!(!exact[i][j].disjoint(r.0[i][j]), "R[{i}][{j}] {} vs {}", exact[i][j], r.0[i][j]);
                // The float evaluation is within a few ulps of the real value.
                let v = rotation_matrix_f64(p)[i][j];
                prop_assert!(r.0[i][j].lo() - 1e-14 <= v && v <= r.0[i][j].hi() + 1e-14);
            }}
        }

        #[test]
        fn natural_matrix_and_its_transpose_enclose_points(
            b in angle_box(), t in prop::array::uniform3(0.0f64..=1.0),
            v in prop::array::uniform3((-2.0f64..2.0, 0.0f64..0.1)), s in prop::array::uniform3(0.0f64..=1.0),
        ) {
            let angles = b.map(|(lo, hi)| Interval::new(lo, hi));
            let m = RotationBox::new(angles).natural_matrix();
            let p = [0, 1, 2].map(|k| lerp(b[k].0, b[k].1, t[k]));
            let exact = rotation_from_trig(&p.map(|a| point_trig((core_math::cos(a), core_math::sin(a)))));
            for i in 0..3 { for j in 0..3 {
                prop_assert!(!exact[i][j].disjoint(m.0[i][j]), "R[{i}][{j}] {} vs {}", exact[i][j], m.0[i][j]);
            }}
            // Rᵀ·v at a point of the box of v lies in the enclosure.
            let vb = IVec3(v.map(|(c, w)| Interval::new(c - w, c + w)));
            let q = [0, 1, 2].map(|k| lerp(vb[k].lo(), vb[k].hi(), s[k]));
            let back = m.mul_vec_transposed(&vb);
            for j in 0..3 {
                let x = (0..3).fold(Interval::ZERO, |acc, i| acc + exact[i][j] * Interval::point(q[i]));
                prop_assert!(!x.disjoint(back[j]), "coordinate {j}: {} vs {}", x, back[j]);
            }
        }

        #[test]
        fn rotate_box_encloses_points(b in angle_box(), t in prop::array::uniform3(0.0f64..=1.0),
                                      v in prop::array::uniform3((-2.0f64..2.0, 0.0f64..0.1)),
                                      s in prop::array::uniform3(0.0f64..=1.0)) {
            let angles = b.map(|(lo, hi)| Interval::new(lo, hi));
            let vb = IVec3(v.map(|(c, w)| Interval::new(c - w, c + w)));
            let out = rotate_box(&angles, &vb);
            let p = [0, 1, 2].map(|k| lerp(b[k].0, b[k].1, t[k]));
            let q = [0, 1, 2].map(|k| lerp(vb[k].lo(), vb[k].hi(), s[k]));
            let exact = IMat3(rotation_from_trig(&p.map(|a| point_trig((core_math::cos(a), core_math::sin(a)))))).mul_vec(&IVec3::point(q));
            for i in 0..3 {
                prop_assert!(!exact[i].disjoint(out[i]), "coordinate {i}: {} vs {}", exact[i], out[i]);
            }
        }
    }

    /// Sum over the entries of `width(enclosure) / width(sampled hull)` − 1,
    /// the largest relative over-estimation.
    fn overestimation(lo: [f64; 3], w: f64) -> f64 {
        let angles = lo.map(|a| Interval::new(a, a + w));
        let tight = rotation_matrix(&angles);
        let n = 16;
        let mut sampled = [[Interval::EMPTY; 3]; 3];
        for a in 0..=n {
            for b in 0..=n {
                for c in 0..=n {
                    let p = [a, b, c].map(|k| k as f64 / n as f64);
                    let m =
                        rotation_matrix_f64([lo[0] + w * p[0], lo[1] + w * p[1], lo[2] + w * p[2]]);
                    for i in 0..3 {
                        for j in 0..3 {
                            sampled[i][j] = sampled[i][j].hull(Interval::point(m[i][j]));
                        }
                    }
                }
            }
        }
        let mut worst = 0.0f64;
        for i in 0..3 {
            for j in 0..3 {
                worst = worst.max(tight.0[i][j].width() / (sampled[i][j].width() + 1e-12) - 1.0);
            }
        }
        worst
    }

    #[test]
    fn enclosure_is_close_to_the_sampled_range() {
        // 5.7° boxes: within 8 % of the sampled range; 2° boxes: within 1 %.
        assert!(overestimation([0.1, 0.3, 0.5], 0.1) < 0.08);
        assert!(overestimation([0.1, 0.3, 0.5], 0.035) < 0.01);
        assert!(overestimation([-0.2, 0.05, 1.2], 0.035) < 0.01);
    }
}
