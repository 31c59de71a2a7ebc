//! The attack angle α at B (thesis 3.4.1–3.4.2, eq. 3.22a and 3.23; SPEC
//! 4.3–4.4): the angle between the upward vertical and the force on the
//! cable at B (the cable's tangent there), `cos α = V/F`, `F = √(H² + V²)`.
//!
//! With `β = P_c0/F`, `γ = EA/P_c0`, `η = EA/F = β·γ` and `ζ = z_B/L0`, the
//! vertical chord equation of the elastic catenary, written with F and α
//! only (`T(0)/F = 1 − β·ζ + (cos α − β/2)/γ` squared against
//! `T(0)² = F² − 2·F·P_c0·cos α + P_c0²`), is a quadratic in `cos α` whose
//! relevant root is eq. 3.22a:
//!
//! ```text
//! cos α = η·ζ + β/2 − γ − η·γ + √(γ²·(1 + η)² − 2·γ·η²·ζ)
//! ```
//!
//! (checked here against the solved catenary, see the tests: the transcription
//! is right, but see [`cos_attack_angle`] for its cancellation). It needs the
//! tension at B, not the chord's horizontal part.
//!
//! Enclosures that need neither (eq. 3.23), with z up and α from the upward
//! vertical:
//! * a stay cable (`z_B ≥ 0`): `V ≥ P_c0/2`, so `α ∈ [0, arccos(β/2)]`;
//! * a suspended cable (`z_B ≤ 0`): `V(0) ≤ 0` (A is the cable's highest
//!   point), so `cos α ≤ β` and `α ≥ arccos β` when `β ≤ 1` (a taut cable);
//!   the tangent at B is at least as steep upward as the chord, so `α ≤ π/2 +
//!   atan(|z_B|/x_B)`. The thesis writes `π/2 + atan r` with `r = z_AB/x_AB`,
//!   which is this bound with r counted positive downward.
//!
//! The bounds on the weight-induced tension of 3.4.1 follow: at a level span
//! `V = P_c0/2` exactly, more for a stay cable, less for a suspended one.

/// `cos α` by eq. 3.22a from `β = P_c0/F`, `γ = EA/P_c0` and `ζ = z_B/L0`,
/// evaluated as `γ·K/(√(B² + K) + B)` with `B = a + β·γ`, `a = 1 − β·ζ −
/// β/(2γ)`, `K = 1 + β² − a²` (the same root): as written, eq. 3.22a
/// subtracts terms of size `γ·(1 + η)` and loses every digit for stiff
/// cables (γ ≈ 10⁷ for steel), while this form keeps full precision.
#[must_use]
pub fn cos_attack_angle(beta: f64, gamma: f64, zeta: f64) -> f64 {
    let one_minus_a = beta * zeta + 0.5 * beta / gamma;
    let a = 1.0 - one_minus_a;
    let b = a + beta * gamma;
    let k = beta * beta + one_minus_a * (1.0 + a);
    gamma * k / ((b * b + k).sqrt() + b)
}

/// The enclosure `[lo, hi]` (rad) of α from eq. 3.23 for a cable with
/// `β = P_c0/F` and chord `(x_B, z_B)`, without solving the catenary.
#[must_use]
pub fn attack_angle_bounds(beta: f64, chord: [f64; 2]) -> (f64, f64) {
    let [xb, zb] = chord;
    if zb >= 0.0 {
        (0.0, (0.5 * beta).min(1.0).acos())
    } else {
        let lo = if beta <= 1.0 { beta.acos() } else { 0.0 };
        let hi = if xb > 0.0 {
            std::f64::consts::FRAC_PI_2 + (-zb / xb).atan()
        } else {
            std::f64::consts::PI
        };
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::{solve_end_force, CableProperties};
    use proptest::prelude::*;

    proptest! {
        /// Eq. 3.22a and the enclosures of eq. 3.23 against solved catenaries.
        #[test]
        fn attack_angle_matches_the_solved_catenary(xb in 0.2f64..30.0, zb in -30.0f64..30.0, slack in 0.995f64..1.6,
                                                   w in 0.05f64..5.0, log_ea in 4.0f64..8.0) {
            let props = CableProperties { weight_per_length: w, axial_stiffness: 10f64.powf(log_ea) };
            let l0 = slack * xb.hypot(zb);
            let Ok((c, _)) = solve_end_force(props, [xb, zb], l0) else { return Ok(()); };
            let f = c.tension(l0);
            let cos_alpha = c.force.vertical / f;
            let pc0 = w * l0;
            let (beta, gamma) = (pc0 / f, props.axial_stiffness / pc0);
            let closed = cos_attack_angle(beta, gamma, zb / l0);
            prop_assert!((closed - cos_alpha).abs() <= 1e-8, "{closed} vs {cos_alpha}");
            // Eq. 3.22a as printed agrees, to the precision its cancellation leaves.
            let scale = gamma * (1.0 + beta * gamma);
            prop_assert!((as_printed(beta, gamma, zb / l0) - cos_alpha).abs() <= 1e-13 * scale + 1e-8);
            let alpha = cos_alpha.clamp(-1.0, 1.0).acos();
            let (lo, hi) = attack_angle_bounds(beta, [xb, zb]);
            let slackness = 1e-9;
            prop_assert!(lo - slackness <= alpha && alpha <= hi + slackness, "α = {alpha} not in [{lo}, {hi}]");
            // 3.4.1: the weight-induced vertical force at B against P_c0/2.
            if zb > 1e-6 { prop_assert!(c.force.vertical >= 0.5 * pc0 * (1.0 - 1e-12)); }
            if zb < -1e-6 { prop_assert!(c.force.vertical <= 0.5 * pc0 * (1.0 + 1e-12)); }
        }
    }

    /// Eq. 3.22a literally.
    fn as_printed(beta: f64, gamma: f64, zeta: f64) -> f64 {
        let eta = beta * gamma;
        eta * zeta + 0.5 * beta - gamma - eta * gamma
            + (gamma * gamma * (1.0 + eta) * (1.0 + eta) - 2.0 * gamma * eta * eta * zeta).sqrt()
    }

    #[test]
    fn a_level_span_carries_half_its_weight_at_each_end() {
        let props = CableProperties {
            weight_per_length: 2.0,
            axial_stiffness: 1e6,
        };
        let (c, _) = solve_end_force(props, [20.0, 0.0], 21.0).unwrap();
        assert!((c.force.vertical - 21.0).abs() < 1e-9);
    }
}
