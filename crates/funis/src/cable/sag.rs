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
//!
//! MS is a distance to the chord's *line*. A slack cable whose tangent at an
//! end points back behind that end (a cable that first dips below A before
//! rising to B above it) comes farther from the *segment* AB than that:
//! [`Catenary::max_distance_to_chord`] gives the distance to the segment,
//! the one a clearance is read from (issue 12).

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
    /// and its chord (≥ 0: rounding may leave a massless cable's at −ε).
    #[must_use]
    pub fn max_sag(&self, u: f64, v: f64) -> f64 {
        let (a, b) = (self.at(u), self.at(v));
        let sign = if b[0] - a[0] >= 0.0 { 1.0 } else { -1.0 };
        (sign * self.sag(u, v, self.max_sag_abscissa(u, v))).max(0.0)
    }
}

impl Catenary {
    /// The largest distance (m) between the cable and its chord *segment*
    /// AB: [`Catenary::max_sag`] of the whole cable where every point
    /// projects onto the segment (the tangents at both ends point forward
    /// along the chord: the projection then grows monotonically, the tangent
    /// turning by less than π), else the maximum over the cable of the
    /// distance to the segment, by 32 samples and a golden-section refinement
    /// (floats: a report, not a bound).
    #[must_use]
    pub fn max_distance_to_chord(&self) -> f64 {
        let b = self.end_point();
        let h = self.force.horizontal;
        let forward = |v: f64| h * b[0] + v * b[1] >= 0.0;
        if forward(self.vertical_tension(0.0)) && forward(self.force.vertical) {
            return self.max_sag(0.0, 1.0);
        }
        let length2 = b[0] * b[0] + b[1] * b[1];
        let distance = |s: f64| {
            let p = self.at(s);
            let t = if length2 > 0.0 {
                ((p[0] * b[0] + p[1] * b[1]) / length2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (p[0] - t * b[0]).hypot(p[1] - t * b[1])
        };
        // 32 samples, then golden sections on the two steps around the best
        // (one evaluation per step, to 1e-9 of the length).
        const SAMPLES: usize = 32;
        let step = 1.0 / SAMPLES as f64;
        let (best, mut top) = (0..=SAMPLES)
            .map(|k| (k as f64 * step, distance(k as f64 * step)))
            .fold(
                (0.0, f64::NEG_INFINITY),
                |b, c| if c.1 > b.1 { c } else { b },
            );
        let ratio = 0.5 * (5f64.sqrt() - 1.0);
        let (mut lo, mut hi) = ((best - step).max(0.0), (best + step).min(1.0));
        let (mut m1, mut m2) = (hi - ratio * (hi - lo), lo + ratio * (hi - lo));
        let (mut f1, mut f2) = (distance(m1), distance(m2));
        while hi - lo > 1e-9 {
            if f1 < f2 {
                (lo, m1, f1) = (m1, m2, f2);
                m2 = lo + ratio * (hi - lo);
                f2 = distance(m2);
            } else {
                (hi, m2, f2) = (m2, m1, f1);
                m1 = hi - ratio * (hi - lo);
                f1 = distance(m1);
            }
        }
        top = top.max(f1).max(f2);
        top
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

    /// Issue 12: a slack cable under a nearly vertical chord dips 0.24 m
    /// below A, where its distance to the chord's line is 8 mm; the
    /// distance to the segment says so, and equals MS for a taut cable.
    #[test]
    fn a_cable_dipping_below_its_end_is_far_from_its_segment() {
        let props = CableProperties {
            weight_per_length: 1.0,
            axial_stiffness: 1e6,
        };
        let (c, _) = solve_end_force(props, [0.01, 10.0], 10.5).unwrap();
        assert!((c.max_sag(0.0, 1.0) - 0.008).abs() < 5e-4);
        // The direct model: 10⁵ points and their distance to the segment.
        let b = c.end_point();
        let brute = (0..=100_000)
            .map(|k| {
                let p = c.point(c.unstretched_length * f64::from(k) / 1e5);
                let t = ((p[0] * b[0] + p[1] * b[1]) / (b[0] * b[0] + b[1] * b[1])).clamp(0.0, 1.0);
                (p[0] - t * b[0]).hypot(p[1] - t * b[1])
            })
            .fold(0.0f64, f64::max);
        let d = c.max_distance_to_chord();
        assert!(d >= brute && d < brute + 1e-5, "{d} vs {brute}");
        assert!(d > 0.2, "{d}");
        let (taut, _) = solve_end_force(props, [10.0, -3.0], 10.5).unwrap();
        assert_eq!(taut.max_distance_to_chord(), taut.max_sag(0.0, 1.0));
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
