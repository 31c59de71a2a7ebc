//! The elastic catenary, point-wise (Irvine; thesis 3.2.1, eq. 3.4–3.6;
//! SPEC 4.1).
//!
//! One cable in its vertical plane: A (the exit point) at the origin, the
//! horizontal axis x toward B (so `x_B ≥ 0`), z up. `p ∈ [0, L0]` is the
//! unstretched arc length from A, `w = μ0·g` the weight per unstretched
//! length (N/m), `EA` the axial stiffness (N). The force applied *on the
//! cable at B by the platform* is `(H, V)`, H ≥ 0; the vertical tension
//! component along the cable is `V(p) = V − w·(L0 − p)`, the tension
//! `T(p) = √(H² + V(p)²)`, and
//!
//! ```text
//! x(p) = H·p/EA + (H/w)·[asinh(V(p)/H) − asinh(V(0)/H)]
//! z(p) = (V(0)·p + w·p²/2)/EA + (1/w)·[T(p) − T(0)]
//! ```
//!
//! These forms lose every digit when `w·p` is small against the tension
//! (light or taut cables) and are undefined for `w = 0`. They are evaluated
//! here in equivalent forms without cancellation:
//!
//! ```text
//! z(p) = p·(V(0) + V(p))/2 · (1/EA + 2/(T(0) + T(p)))
//! x(p) = H·p/EA + H·r·asinh(w·r)/(w·r),  r = p·(V(p) + V(0)) / (V(p)·T(0) + V(0)·T(p))
//! ```
//!
//! (the second when `V(0)` and `V(p)` have the same sign, by
//! `asinh a − asinh b = asinh(a√(1+b²) − b√(1+a²))`), which tend to the
//! elastic segment as `w → 0`. The flexibility `∂(x_B, z_B)/∂(H, V)` is
//! analytic, in the same spirit; its inverse is the cable's stiffness in its
//! plane.
//!
//! The solvers are in the module `solve`.

/// Mechanical properties of one cable (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CableProperties {
    /// Weight per unstretched length `w = μ0·g` (N/m); 0 for a massless cable.
    pub weight_per_length: f64,
    /// Axial stiffness `E·S0` (N); `f64::INFINITY` for an inextensible cable.
    pub axial_stiffness: f64,
}

impl CableProperties {
    pub(crate) fn compliance(&self) -> f64 {
        1.0 / self.axial_stiffness
    }

    pub(crate) fn check(&self) -> Result<(), super::CableError> {
        let w = self.weight_per_length;
        let ea = self.axial_stiffness;
        let valid = (0.0..f64::INFINITY).contains(&w) && ea > 0.0 && !ea.is_nan();
        if !valid {
            return Err(super::CableError::InvalidArgument(format!(
                "cable properties: weight per length must be finite and ≥ 0 N/m and axial stiffness > 0 N, found {w} and {ea}"
            )));
        }
        Ok(())
    }
}

/// The force (N) applied on the cable at B by the platform, in the cable's
/// plane: `horizontal` (≥ 0, away from A) and `vertical` (up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndForce {
    /// H (N).
    pub horizontal: f64,
    /// V (N).
    pub vertical: f64,
}

/// A cable in equilibrium: its properties, unstretched length (m) and the
/// force at B.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Catenary {
    /// Weight and stiffness.
    pub properties: CableProperties,
    /// `L0` (m).
    pub unstretched_length: f64,
    /// The force on the cable at B.
    pub force: EndForce,
}

/// `asinh(q)/q`, 1 at 0 (series near 0, where the quotient loses digits).
fn asinhc(q: f64) -> f64 {
    if q.abs() < 1e-4 {
        let q2 = q * q;
        1.0 - q2 / 6.0 + 3.0 * q2 * q2 / 40.0
    } else {
        q.asinh() / q
    }
}

/// Gauss–Legendre nodes and weights on [0, 1] (4 points, weights sum to 1).
const GAUSS4: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_9, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

impl Catenary {
    /// The cable of unstretched length `l0` (m) with the force `(H, V)` (N)
    /// at B.
    #[must_use]
    pub fn with_force(
        properties: CableProperties,
        l0: f64,
        horizontal: f64,
        vertical: f64,
    ) -> Catenary {
        Catenary {
            properties,
            unstretched_length: l0,
            force: EndForce {
                horizontal,
                vertical,
            },
        }
    }

    fn h(&self) -> f64 {
        self.force.horizontal
    }

    fn w(&self) -> f64 {
        self.properties.weight_per_length
    }

    /// `V(p)` (N): the vertical component of the tension at arc length `p`.
    #[must_use]
    pub fn vertical_tension(&self, p: f64) -> f64 {
        self.force.vertical - self.w() * (self.unstretched_length - p)
    }

    /// `T(p)` (N): the tension at arc length `p`.
    #[must_use]
    pub fn tension(&self, p: f64) -> f64 {
        self.h().hypot(self.vertical_tension(p))
    }

    /// The force on the cable at A by the frame (N): `(−H, −V(0))`.
    #[must_use]
    pub fn force_at_a(&self) -> EndForce {
        EndForce {
            horizontal: -self.h(),
            vertical: -self.vertical_tension(0.0),
        }
    }

    /// The point at arc length `p ∈ [0, L0]`: `[x, z]` (m) in the cable's
    /// plane (forms without cancellation, see the module documentation).
    #[must_use]
    pub fn point(&self, p: f64) -> [f64; 2] {
        let (h, w) = (self.h(), self.w());
        let c = self.properties.compliance();
        let (v0, vp) = (self.vertical_tension(0.0), self.vertical_tension(p));
        let (t0, tp) = (h.hypot(v0), h.hypot(vp));
        let z = p * 0.5 * (v0 + vp) * (c + 2.0 / (t0 + tp));
        let x_geometric = if h == 0.0 {
            0.0
        } else if v0 * vp > 0.0 || w == 0.0 {
            let r = if w == 0.0 {
                p / t0
            } else {
                p * (vp + v0) / (vp * t0 + v0 * tp)
            };
            h * r * asinhc(w * r)
        } else {
            (h / w) * ((vp / h).asinh() - (v0 / h).asinh())
        };
        [h * p * c + x_geometric, z]
    }

    /// The end point B: `[x_B, z_B]` (m).
    #[must_use]
    pub fn end_point(&self) -> [f64; 2] {
        self.point(self.unstretched_length)
    }

    /// `n ≥ 2` points of the profile at equal steps of arc length, A first.
    #[must_use]
    pub fn profile(&self, n: usize) -> Vec<[f64; 2]> {
        let n = n.max(2);
        (0..n)
            .map(|k| self.point(self.unstretched_length * k as f64 / (n - 1) as f64))
            .collect()
    }

    /// The flexibility `[[∂x_B/∂H, ∂x_B/∂V], [∂z_B/∂H, ∂z_B/∂V]]` (m/N),
    /// symmetric; its inverse is the cable's stiffness at B in its plane.
    #[must_use]
    pub fn flexibility(&self) -> [[f64; 2]; 2] {
        let (h, w, l) = (self.h(), self.w(), self.unstretched_length);
        let c = self.properties.compliance();
        let (v0, vb) = (self.vertical_tension(0.0), self.force.vertical);
        let (t0, tb) = (h.hypot(v0), h.hypot(vb));
        let cross = -h * l * (vb + v0) / (tb * t0 * (tb + t0));
        // (1/w)·∫ f'(V) dV over [V(0), V_B] = L · mean of f' (f' = V²/T³ for
        // ∂x/∂H, H²/T³ for ∂z/∂V): by quadrature when w·L is small against
        // the tension (the closed forms cancel there), in closed form else.
        let short = w * l <= 0.1 * t0.min(tb);
        let mean = |f: &dyn Fn(f64) -> f64| -> f64 {
            GAUSS4
                .iter()
                .map(|&(s, weight)| weight * f(v0 + s * (vb - v0)))
                .sum()
        };
        let (dx_dh, dz_dv) = if short {
            (
                l * c + l * mean(&|v| v * v / h.hypot(v).powi(3)),
                l * c + l * mean(&|v| h * h / h.hypot(v).powi(3)),
            )
        } else {
            let f = |v: f64| (v / h).asinh() - v / h.hypot(v);
            (l * c + (f(vb) - f(v0)) / w, l * c + (vb / tb - v0 / t0) / w)
        };
        [[dx_dh, cross], [cross, dz_dv]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The profile by integrating the tangent (eq. 3.5) with the composite
    /// Simpson rule: the direct model the closed forms are checked against.
    fn integrated(c: &Catenary, p: f64) -> [f64; 2] {
        let n = 2000;
        let step = p / n as f64;
        let mut sum = [0.0; 2];
        for k in 0..=n {
            let s = k as f64 * step;
            let weight = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let v = c.vertical_tension(s);
            let t = c.force.horizontal.hypot(v);
            let k_ea = c.properties.compliance();
            sum[0] += weight * (c.force.horizontal * k_ea + c.force.horizontal / t);
            sum[1] += weight * (v * k_ea + v / t);
        }
        [sum[0] * step / 3.0, sum[1] * step / 3.0]
    }

    fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
        (a[0] - b[0]).hypot(a[1] - b[1])
    }

    proptest! {
        /// The closed forms agree with the integrated tangent.
        #[test]
        fn closed_form_matches_the_integrated_tangent(h in 1.0f64..2000.0, v in -500.0f64..2000.0, l0 in 1.0f64..40.0,
                                                      w in 0.0f64..5.0, log_ea in 3.0f64..7.0, f in 0.0f64..=1.0) {
            let c = Catenary { properties: CableProperties { weight_per_length: w, axial_stiffness: 10f64.powf(log_ea) },
                               unstretched_length: l0, force: EndForce { horizontal: h, vertical: v } };
            let p = f * l0;
            let (a, b) = (c.point(p), integrated(&c, p));
            prop_assert!(distance(a, b) <= 1e-8 * (1.0 + l0), "{a:?} vs {b:?}");
        }

        /// Solving for the force recovers the force that made the chord.

        /// The analytic flexibility matches central finite differences.
        #[test]
        fn flexibility_matches_finite_differences(h in 1.0f64..2000.0, v in -500.0f64..2000.0, l0 in 1.0f64..40.0,
                                                  w in 0.0f64..5.0, log_ea in 3.0f64..8.0) {
            let props = CableProperties { weight_per_length: w, axial_stiffness: 10f64.powf(log_ea) };
            let c = Catenary { properties: props, unstretched_length: l0, force: EndForce { horizontal: h, vertical: v } };
            let f = c.flexibility();
            let d = 1e-5 * (h.hypot(v) + 1.0);
            let at = |dh: f64, dv: f64| Catenary { force: EndForce { horizontal: h + dh, vertical: v + dv }, ..c }.end_point();
            for (j, (dh, dv)) in [(d, 0.0), (0.0, d)].into_iter().enumerate() {
                let (p, m) = (at(dh, dv), at(-dh, -dv));
                for i in 0..2 {
                    let fd = (p[i] - m[i]) / (2.0 * d);
                    prop_assert!((fd - f[i][j]).abs() <= 1e-5 * (f[i][j].abs() + l0 / (h.hypot(v) + 1.0)),
                                 "∂{i}/∂{j}: {} vs {fd}", f[i][j]);
                }
            }
        }
    }
}
