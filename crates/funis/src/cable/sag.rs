//! Sag of a cable section (thesis 3.2.2, eq. 3.7–3.11; SPEC 4.2).
//!
//! For the section `[u, v]` (normalised abscissae `s = p/L0`, `0 ≤ u < v ≤
//! 1`) with end points `A_u`, `B_v` and chord `(x_uv, z_uv) = B_v − A_u`, the
//! sag at `s` is the signed distance of `P(s)` to the chord (eq. 3.7):
//!
//! ```text
//! sag(s) = (z_uv·(x(s) − x(u)) − x_uv·(z(s) − z(u))) / √(x_uv² + z_uv²)
//! ```
//!
//! The cable's tangent is parallel to `(H, V(s))` (elasticity scales both
//! components alike), so the sag is extreme where `V(s)/H = z_uv/x_uv`
//! (eq. 3.9–3.10):
//!
//! ```text
//! s_ms = z_uv·H / (x_uv·P_c0) − V(0)/P_c0,   P_c0 = w·L0,
//! ```
//!
//! clamped to `[u, v]`, and the maximum sag is `MS_[u,v] = sg(x_uv)·sag(s_ms)`
//! (eq. 3.11). (The thesis writes `ΔF_z(0)` for `V(0)`.)

use super::Catenary;

impl Catenary {
    fn at(&self, s: f64) -> [f64; 2] {
        self.point(s * self.unstretched_length)
    }

    /// `sag(s)` of the section `[u, v]` (m, eq. 3.7): positive on the side
    /// the chord's normal `(z_uv, −x_uv)` points to (below the chord for a
    /// section going away from A).
    #[must_use]
    pub fn sag(&self, u: f64, v: f64, s: f64) -> f64 {
        let (a, b, p) = (self.at(u), self.at(v), self.at(s));
        let (xuv, zuv) = (b[0] - a[0], b[1] - a[1]);
        (zuv * (p[0] - a[0]) - xuv * (p[1] - a[1])) / xuv.hypot(zuv)
    }

    /// The abscissa `s_ms ∈ [u, v]` of the maximum sag of the section
    /// (eq. 3.10, clamped); the section's middle for a massless cable (whose
    /// sag is 0 everywhere).
    #[must_use]
    pub fn max_sag_abscissa(&self, u: f64, v: f64) -> f64 {
        let (a, b) = (self.at(u), self.at(v));
        let (xuv, zuv) = (b[0] - a[0], b[1] - a[1]);
        let pc0 = self.properties.weight_per_length * self.unstretched_length;
        if pc0 == 0.0 || xuv == 0.0 {
            return 0.5 * (u + v);
        }
        let s = zuv * self.force.horizontal / (xuv * pc0) - self.vertical_tension(0.0) / pc0;
        s.clamp(u, v)
    }

    /// `MS_[u,v]` (m, eq. 3.11): the largest distance between the section
    /// and its chord.
    #[must_use]
    pub fn max_sag(&self, u: f64, v: f64) -> f64 {
        let (a, b) = (self.at(u), self.at(v));
        let sign = if b[0] - a[0] >= 0.0 { 1.0 } else { -1.0 };
        sign * self.sag(u, v, self.max_sag_abscissa(u, v))
    }
}

#[cfg(test)]
mod tests {
    use crate::cable::{solve_end_force, CableProperties};
    use proptest::prelude::*;

    proptest! {
        /// MS of eq. 3.11 is the maximum of the distance to the chord over a
        /// dense sampling of the profile (the direct model), for whole cables
        /// and sections.
        #[test]
        fn max_sag_is_the_sampled_maximum(xb in 0.5f64..30.0, zb in -30.0f64..30.0, slack in 0.98f64..1.5,
                                         w in 0.01f64..5.0, log_ea in 4.0f64..8.0, u in 0.0f64..0.5, dv in 0.1f64..0.5) {
            let props = CableProperties { weight_per_length: w, axial_stiffness: 10f64.powf(log_ea) };
            let l0 = slack * xb.hypot(zb);
            let Ok((c, _)) = solve_end_force(props, [xb, zb], l0) else { return Ok(()); };
            for (u, v) in [(0.0, 1.0), (u, (u + dv).min(1.0))] {
                let ms = c.max_sag(u, v);
                let sampled = (0..=4000)
                    .map(|k| c.sag(u, v, u + (v - u) * k as f64 / 4000.0).abs())
                    .fold(0.0f64, f64::max);
                // The sampled maximum is below MS and within the sampling step's error of it.
                prop_assert!(sampled <= ms.abs() + 1e-9 * l0, "{sampled} > {ms}");
                prop_assert!(ms.abs() - sampled <= 1e-5 * l0 + 1e-9, "{ms} vs {sampled}");
                prop_assert!(ms >= -1e-12 * l0, "MS must be ≥ 0: {ms}");
            }
        }
    }

    #[test]
    fn a_symmetric_cable_sags_most_in_its_middle() {
        let props = CableProperties {
            weight_per_length: 1.0,
            axial_stiffness: 1e9,
        };
        let (c, _) = solve_end_force(props, [10.0, 0.0], 10.5).unwrap();
        assert!((c.max_sag_abscissa(0.0, 1.0) - 0.5).abs() < 1e-9);
        // The lowest point of a level span is at its middle: −z(L0/2).
        let mid = c.point(0.5 * c.unstretched_length);
        assert!((c.max_sag(0.0, 1.0) + mid[1]).abs() < 1e-9);
    }
}
