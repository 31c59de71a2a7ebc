//! Slenderness of a sagging cable and the chord-to-length bounds (thesis
//! 3.4.4, eq. 3.29–3.32; SPEC 4.6).
//!
//! With the force at B of magnitude F at the attack angle α (from the
//! upward vertical), `β = P_c0/F`, `η = EA/F`, `γ = EA/P_c0` and the chord
//! slope `r = z_B/x_B`, the maximum sag of the whole cable is (eq. 3.29)
//!
//! ```text
//! MS = L0/(β·√(1+r²)) · [ (cos α − r·sin α)²/(2η)
//!                          + r·sin α·(asinh r − asinh(cot α)) + 1 − √(1+r²)·sin α ]
//! ```
//!
//! and the slenderness `Sl = C/MS` (eq. 3.30, C the chord length). The sag
//! of a level span (`r = 0`, where `cos α = β/2`) is
//! `L0·(1/(8γ) + 1/β − ½·√(4/β² − 1))`; the thesis bounds every sag at the
//! same tension by it, which gives the chord error `C/L0 ≤ Sl·(…)` and the
//! shortest length to command (eq. 3.31; eq. 3.32 drops `1/(8γ)`).
//!
//! The tests check eq. 3.29 against the solved catenary (it holds), and the
//! bound on sampled cables: **with β from the tension at B, as the thesis
//! states it, the bound is false for stay cables** (B above A, where B
//! carries the larger tension; a counter-example is in the tests); with β
//! from the *smaller* of the two end tensions it held on every sampled
//! cable where it applies (β ≤ 2; 2·10⁴ cases). [`shortest_length_ratio`]
//! uses that form.

/// `MS/L0` by eq. 3.29.
#[must_use]
pub fn max_sag_ratio(beta: f64, eta: f64, r: f64, alpha: f64) -> f64 {
    let (s, c) = alpha.sin_cos();
    let root = r.hypot(1.0);
    let bracket =
        (c - r * s).powi(2) / (2.0 * eta) + r * s * (r.asinh() - (c / s).asinh()) + 1.0 - root * s;
    bracket / (beta * root)
}

/// `MS|_{r=0}/L0 = 1/(8γ) + 1/β − ½·√(4/β² − 1)`: the sag of a level span
/// at the tension `F = P_c0/β` (`β ≤ 2`), computed without cancellation.
#[must_use]
pub fn level_span_sag_ratio(beta: f64, gamma: f64) -> f64 {
    // 1/β − ½√(4/β² − 1) = (1/β)(1 − √(1 − β²/4)) = (β/4)/(1 + √(1 − β²/4)).
    1.0 / (8.0 * gamma) + 0.25 * beta / (1.0 + (1.0 - 0.25 * beta * beta).sqrt())
}

/// The lower bound of `L0/C` of eq. 3.31, `1/(Sl·MS|_{r=0}/L0)`, for a cable
/// of slenderness `slenderness` whose *smaller* end tension is `P_c0/beta`
/// (`beta ≤ 2`, see the module documentation) and `γ = EA/P_c0`.
#[must_use]
pub fn shortest_length_ratio(slenderness: f64, beta: f64, gamma: f64) -> f64 {
    1.0 / (slenderness * level_span_sag_ratio(beta, gamma))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::{solve_end_force, CableProperties};
    use proptest::prelude::*;

    proptest! {
        /// Eq. 3.29 equals the maximum sag of the solved catenary, and the
        /// level-span sag at the same tension bounds it (eq. 3.31).
        #[test]
        fn closed_forms_match_the_solved_catenary(xb in 0.5f64..30.0, zb in -30.0f64..30.0, slack in 0.999f64..1.3,
                                                  w in 0.05f64..5.0, log_ea in 4.0f64..8.0) {
            let props = CableProperties { weight_per_length: w, axial_stiffness: 10f64.powf(log_ea) };
            let l0 = slack * xb.hypot(zb);
            let Ok((c, _)) = solve_end_force(props, [xb, zb], l0) else { return Ok(()); };
            let f = c.tension(l0);
            let alpha = (c.force.vertical / f).clamp(-1.0, 1.0).acos();
            let pc0 = w * l0;
            let (beta, eta, gamma) = (pc0 / f, props.axial_stiffness / f, props.axial_stiffness / pc0);
            let ms = c.max_sag(0.0, 1.0);
            let closed = l0 * max_sag_ratio(beta, eta, zb / xb, alpha);
            prop_assert!((closed - ms).abs() <= 1e-6 * (ms + 1e-3 * l0), "{closed} vs {ms}");
            let beta_min = pc0 / c.tension(0.0).min(f);
            if beta_min <= 2.0 {
                let chord = xb.hypot(zb);
                let ratio = shortest_length_ratio(chord / ms, beta_min, gamma);
                prop_assert!(l0 / chord >= ratio * (1.0 - 1e-9), "L0/C = {} < bound {ratio}", l0 / chord);
            }
        }
    }

    #[test]
    fn the_bound_with_the_tension_at_b_fails_for_a_stay_cable() {
        // Found by the property test above when it used the tension at B.
        let props = CableProperties {
            weight_per_length: 0.05,
            axial_stiffness: 1e4,
        };
        let (xb, zb): (f64, f64) = (6.160_578_375_905_318, 2.602_121_476_448_293);
        let l0 = 1.149_253_004_159_194_6 * xb.hypot(zb);
        let (c, _) = solve_end_force(props, [xb, zb], l0).unwrap();
        let pc0 = 0.05 * l0;
        let at_b = l0 * level_span_sag_ratio(pc0 / c.tension(l0), 1e4 / pc0);
        let ms = c.max_sag(0.0, 1.0);
        assert!(ms > at_b, "{ms} vs {at_b}");
        // The corrected form does not apply here: the smaller end tension is
        // below half the cable's weight (β > 2).
        assert!(pc0 / c.tension(0.0).min(c.tension(l0)) > 2.0);
    }

    #[test]
    fn level_span_sag_matches_the_solved_catenary() {
        let props = CableProperties {
            weight_per_length: 1.5,
            axial_stiffness: 2e5,
        };
        let (c, _) = solve_end_force(props, [20.0, 0.0], 20.4).unwrap();
        let f = c.tension(20.4);
        let (beta, gamma) = (1.5 * 20.4 / f, 2e5 / (1.5 * 20.4));
        let expected = 20.4 * level_span_sag_ratio(beta, gamma);
        assert!((c.max_sag(0.0, 1.0) - expected).abs() < 1e-9 * 20.4);
    }
}
