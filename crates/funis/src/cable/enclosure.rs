//! Interval enclosures of the elastic catenary (SPEC 4.1, issue 4 item 3):
//! the end point B, the tensions, the profile and the maximal sag over boxes
//! of the force at B, the unstretched length, the weight per length and the
//! axial stiffness.
//!
//! The end point is enclosed by the monotonicity test: over the box, the
//! signs of its partial derivatives are proven in interval arithmetic
//!
//! | derivative | sign |
//! |---|---|
//! | `∂x_B/∂H`, `∂z_B/∂V` | > 0 (the flexibility is positive definite) |
//! | `∂x_B/∂V = ∂z_B/∂H` | `−sign(V(0) + V)` |
//! | `∂x_B/∂EA` | < 0; `∂z_B/∂EA`: `−sign(V(0) + V)` |
//! | `∂x_B/∂L0` | > 0; `∂z_B/∂L0`: `sign(V(0))` (at fixed force at B) |
//! | `∂z_B/∂w` | < 0; `∂x_B/∂w`: > 0 if `V(0) ≥ 0`, < 0 if `V ≤ 0` |
//!
//! (`V(0) = V − w·L0`), and each bound is the natural interval extension of
//! the cancellation-free forms of [`super::Catenary::point`] with every
//! monotone variable fixed at the endpoint that gives that bound. With every
//! sign decided the result is the exact range up to rounding; otherwise the
//! undecided variables keep their intervals (still an enclosure).

use crate::interval::Interval;

/// A set of catenaries: every parameter an interval (SI units, the
/// conventions of [`super::Catenary`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CatenaryBox {
    /// H (N), the horizontal force on the cable at B.
    pub horizontal: Interval,
    /// V (N), the vertical force on the cable at B.
    pub vertical: Interval,
    /// L0 (m).
    pub unstretched_length: Interval,
    /// w = μ0·g (N/m).
    pub weight_per_length: Interval,
    /// EA (N).
    pub axial_stiffness: Interval,
}

/// `asinh(q)/q` over an interval: even and decreasing in |q|, so its range
/// is taken at the smallest and largest |q| (each evaluated in intervals).
fn asinhc(q: Interval) -> Interval {
    let at = |x: f64| {
        if x == 0.0 {
            Interval::ONE
        } else {
            let p = Interval::point(x);
            p.asinh() / p
        }
    };
    let (small, large) = (q.mig(), q.mag());
    if !large.is_finite() {
        return Interval::new(0.0, 1.0);
    }
    at(large).hull(at(small))
}

impl CatenaryBox {
    /// `V(p)` over the box for `p ∈ [0, L0]` given as `p = L0 − back`.
    fn vertical_tension_back(&self, back: Interval) -> Interval {
        self.vertical - self.weight_per_length * back
    }

    /// `T` at B and at A over the box (N).
    #[must_use]
    pub fn end_tensions(&self) -> (Interval, Interval) {
        let h2 = self.horizontal.sqr();
        let v0 = self.vertical_tension_back(self.unstretched_length);
        ((h2 + self.vertical.sqr()).sqrt(), (h2 + v0.sqr()).sqrt())
    }

    /// The natural extension of the end point's cancellation-free forms.
    fn end_point_natural(&self) -> [Interval; 2] {
        let (h, vb, l, w) = (
            self.horizontal,
            self.vertical,
            self.unstretched_length,
            self.weight_per_length,
        );
        let c = self.axial_stiffness.recip();
        let v0 = vb - w * l;
        let (tb, t0) = self.end_tensions();
        let z = l * (v0 + vb) * Interval::point(0.5) * (c + Interval::point(2.0) / (t0 + tb));
        let same_sign = (v0.lo() > 0.0 && vb.lo() > 0.0) || (v0.hi() < 0.0 && vb.hi() < 0.0);
        let geometric = if same_sign {
            let r = l * (vb + v0) / (vb * t0 + v0 * tb);
            h * r * asinhc(w * r)
        } else if h.lo() > 0.0 && w.lo() > 0.0 {
            h / w * ((vb / h).asinh() - (v0 / h).asinh())
        } else {
            // Unbounded horizontal reach: H·L0/T ≤ L0 per unit of the
            // geometric part, so x_B − H·L0/EA ∈ [0, L0].
            Interval::new(0.0, l.hi())
        };
        [h * l * c + geometric, z]
    }

    /// An enclosure of the end point `[x_B, z_B]` (m) over the box (see the
    /// module documentation).
    #[must_use]
    pub fn end_point(&self) -> [Interval; 2] {
        let (vb, l, w) = (
            self.vertical,
            self.unstretched_length,
            self.weight_per_length,
        );
        let v0 = vb - w * l;
        let sign = |x: Interval| -> i8 {
            if x.lo() >= 0.0 {
                1
            } else if x.hi() <= 0.0 {
                -1
            } else {
                0
            }
        };
        let mid_sign = sign(v0 + vb);
        // Signs of ∂/∂(H, V, L0, w, EA) for x and z.
        let dx = [1, -mid_sign, 1, sign_w_for_x(sign(v0), sign(vb)), -1];
        let dz = [-mid_sign, 1, sign(v0), -1, -mid_sign];
        let bound = |signs: [i8; 5], upper: bool, k: usize| -> f64 {
            let pick = |x: Interval, s: i8| -> Interval {
                match (s, upper) {
                    (0, _) => x,
                    (1, true) | (-1, false) => Interval::point(x.hi()),
                    _ => Interval::point(x.lo()),
                }
            };
            let b = CatenaryBox {
                horizontal: pick(self.horizontal, signs[0]),
                vertical: pick(self.vertical, signs[1]),
                unstretched_length: pick(self.unstretched_length, signs[2]),
                weight_per_length: pick(self.weight_per_length, signs[3]),
                axial_stiffness: pick(self.axial_stiffness, signs[4]),
            };
            let e = b.end_point_natural()[k];
            if upper {
                e.hi()
            } else {
                e.lo()
            }
        };
        let natural = self.end_point_natural();
        [(dx, 0), (dz, 1)].map(|(signs, k)| {
            // Each bound is also within the natural extension of the box.
            let lo = bound(signs, false, k).max(natural[k].lo());
            let hi = bound(signs, true, k).min(natural[k].hi());
            Interval::new(lo, hi)
        })
    }
}

impl CatenaryBox {
    /// An enclosure of the profile point at the unstretched abscissa
    /// `p = s·L0` for every `s ∈ fraction` (clamped to `[0, 1]`): the end
    /// point of the section `[0, p]`, whose force at its end is
    /// `(H, V − w·L0·(1 − s))`.
    #[must_use]
    pub fn point_at(&self, fraction: Interval) -> [Interval; 2] {
        let s = fraction.intersect(Interval::new(0.0, 1.0));
        let section = CatenaryBox {
            vertical: self.vertical
                - self.weight_per_length * self.unstretched_length * (Interval::ONE - s),
            unstretched_length: self.unstretched_length * s,
            ..*self
        };
        section.end_point()
    }

    /// `n` boxes `[x, z]` (m) that together contain every cable of the
    /// set: the points of the abscissa slices `[k/n, (k+1)/n]`.
    #[must_use]
    pub fn profile(&self, n: usize) -> Vec<[Interval; 2]> {
        (0..n)
            .map(|k| {
                let lo = k as f64 / n as f64;
                let hi = (k + 1) as f64 / n as f64;
                self.point_at(Interval::new(lo, hi))
            })
            .collect()
    }

    /// An enclosure of the maximal sag `MS_[0,1]` (m, eq. 3.11; the largest
    /// distance between the cable and its chord) over the box, for cables
    /// going away from A (`x_B > 0`): the sag of eq. 3.7 evaluated at every
    /// abscissa of the enclosure of `s_ms` (eq. 3.10), intersected with
    /// `[0, (C/2)·tan(Δφ/2)]`, `Δφ = atan(V/H) − atan(V(0)/H)` the tangent's
    /// turn (the cable is a convex arc within the triangle of its chord and
    /// end tangents). `None` for a box where `x_B > 0` or `H > 0` is not
    /// proven.
    #[must_use]
    pub fn max_sag(&self) -> Option<Interval> {
        let [xb, zb] = self.end_point();
        let h = self.horizontal;
        if xb.lo() <= 0.0 || h.lo() <= 0.0 {
            return None;
        }
        let pc0 = self.weight_per_length * self.unstretched_length;
        let v0 = self.vertical - pc0;
        let chord = (xb.sqr() + zb.sqr()).sqrt();
        let turn = (self.vertical / h).atan() - (v0 / h).atan();
        let half = turn
            .scale(0.5)
            .intersect(Interval::new(0.0, std::f64::consts::FRAC_PI_2));
        let triangle = if half.hi() < std::f64::consts::FRAC_PI_2 {
            (chord.scale(0.5) * Interval::point(half.hi()).tan()).hi()
        } else {
            f64::INFINITY
        };
        let bound = Interval::new(0.0, triangle);
        if pc0.lo() <= 0.0 {
            return Some(bound);
        }
        // Eq. 3.10 clamped to the cable, bound by bound.
        let s_ms = zb * h / (xb * pc0) - v0 / pc0;
        let s_ms = Interval::new(s_ms.lo().clamp(0.0, 1.0), s_ms.hi().clamp(0.0, 1.0));
        let [px, pz] = self.point_at(s_ms);
        let sag = (zb * px - xb * pz) / chord;
        let out = sag.intersect(bound);
        Some(if out.is_empty() { bound } else { out })
    }
}

/// The sign of `∂x_B/∂w`: `∫ H·V(p)·(L0 − p)/T³ dp`, of the sign of V(p)
/// where V(p) keeps one sign over the cable.
fn sign_w_for_x(v0: i8, vb: i8) -> i8 {
    if v0 == 1 {
        1
    } else if vb == -1 {
        -1
    } else {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::{CableProperties, Catenary, EndForce};
    use proptest::prelude::*;

    fn pick(x: Interval, f: f64) -> f64 {
        (x.lo() + f * (x.hi() - x.lo())).clamp(x.lo(), x.hi())
    }

    fn around(c: f64, rel: f64) -> Interval {
        Interval::new(c - rel * c.abs(), c + rel * c.abs())
    }

    /// The box of relative half-width `rel` around `(H, V, L0, w, EA)` and
    /// the catenary at the fractions `f[0..5]` of its sides.
    fn box_and_sample(centre: [f64; 5], rel: f64, f: &[f64]) -> (CatenaryBox, Catenary) {
        let [h, v, l0, w, ea] = centre.map(|x| around(x, rel));
        let b = CatenaryBox {
            horizontal: h,
            vertical: v,
            unstretched_length: l0,
            weight_per_length: w,
            axial_stiffness: ea,
        };
        let c = Catenary {
            properties: CableProperties {
                weight_per_length: pick(w, f[3]),
                axial_stiffness: pick(ea, f[4]),
            },
            unstretched_length: pick(l0, f[2]),
            force: EndForce {
                horizontal: pick(h, f[0]),
                vertical: pick(v, f[1]),
            },
        };
        (b, c)
    }

    proptest! {
        /// Sampled catenaries of a box have their end point and tensions in
        /// the enclosures; small boxes are enclosed tightly.
        #[test]
        fn enclosures_contain_sampled_catenaries(h in 0.5f64..2000.0, v in -2000.0f64..2000.0, l0 in 1.0f64..40.0,
                                                w in 0.01f64..5.0, log_ea in 3.0f64..8.0, rel in 0.0f64..0.05,
                                                f in prop::array::uniform5(0.0f64..=1.0)) {
            let (b, c) = box_and_sample([h, v, l0, w, 10f64.powf(log_ea)], rel, &f);
            let e = b.end_point();
            let (tb, t0) = b.end_tensions();
            let p = c.end_point();
            for k in 0..2 {
                let slack = 1e-12 * (1.0 + p[k].abs());
                prop_assert!(e[k].lo() - slack <= p[k] && p[k] <= e[k].hi() + slack, "{k}: {p:?} not in {e:?}");
            }
            let l = c.unstretched_length;
            prop_assert!(tb.contains(c.tension(l)) || (tb.lo() - c.tension(l)).abs() < 1e-12 * tb.hi());
            prop_assert!(t0.contains(c.tension(0.0)) || (t0.lo() - c.tension(0.0)).abs() < 1e-12 * t0.hi());
        }
    }

    proptest! {
        /// Sampled catenaries of a box have their profile points and their
        /// maximal sag (eq. 3.11, itself tested against the profile) in the
        /// enclosures.
        #[test]
        fn profile_and_sag_enclosures_contain_sampled_catenaries(h in 5.0f64..2000.0, v in -2000.0f64..2000.0,
                                                                l0 in 1.0f64..40.0, w in 0.01f64..5.0,
                                                                log_ea in 3.0f64..8.0, rel in 0.0f64..0.05,
                                                                f in prop::array::uniform6(0.0f64..=1.0)) {
            let (b, c) = box_and_sample([h, v, l0, w, 10f64.powf(log_ea)], rel, &f);
            let profile = b.profile(8);
            let s = f[5];
            let slice = ((s * 8.0) as usize).min(7);
            let p = c.point(s * c.unstretched_length);
            for k in 0..2 {
                let slack = 1e-12 * (1.0 + p[k].abs() + c.unstretched_length);
                prop_assert!(profile[slice][k].lo() - slack <= p[k] && p[k] <= profile[slice][k].hi() + slack,
                             "{k}: {p:?} not in {:?}", profile[slice]);
            }
            if let Some(ms) = b.max_sag() {
                let sag = c.max_sag(0.0, 1.0);
                let slack = 1e-10 * (1.0 + c.unstretched_length);
                prop_assert!(ms.lo() - slack <= sag && sag <= ms.hi() + slack, "{sag} not in {ms:?}");
            }
        }
    }

    #[test]
    fn monotone_boxes_are_enclosed_at_their_corners() {
        // Every sign decided (V(0) > 0: a stay cable): the range is spanned
        // by corner catenaries, to rounding.
        let b = CatenaryBox {
            horizontal: Interval::new(100.0, 110.0),
            vertical: Interval::new(200.0, 210.0),
            unstretched_length: Interval::new(10.0, 10.5),
            weight_per_length: Interval::new(0.6, 0.7),
            axial_stiffness: Interval::new(1e5, 2e5),
        };
        let e = b.end_point();
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for corner in 0..32u32 {
            let at = |x: Interval, bit: u32| {
                if corner & (1 << bit) != 0 {
                    x.hi()
                } else {
                    x.lo()
                }
            };
            let c = Catenary {
                properties: CableProperties {
                    weight_per_length: at(b.weight_per_length, 3),
                    axial_stiffness: at(b.axial_stiffness, 4),
                },
                unstretched_length: at(b.unstretched_length, 2),
                force: EndForce {
                    horizontal: at(b.horizontal, 0),
                    vertical: at(b.vertical, 1),
                },
            };
            let p = c.end_point();
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        for k in 0..2 {
            assert!(
                (e[k].lo() - lo[k]).abs() < 1e-9 && (e[k].hi() - hi[k]).abs() < 1e-9,
                "{k}: {:?} vs [{}, {}]",
                e[k],
                lo[k],
                hi[k]
            );
        }
    }
}
