//! Slack cables (thesis 3.4.5; SPEC 4.7): the extreme height of the
//! catenary (eq. 3.33–3.34), the longest cable that keeps a clearance (the
//! purpose of eq. 3.35) and the Ahmadi-Kashani & Bell approximation of an
//! inextensible slack cable's forces (eq. 3.39–3.41).
//!
//! * The cable's height is extreme where the vertical tension vanishes:
//!   `s_zmax = 1 − V/P_c0` (eq. 3.33, normalised abscissa; inside the cable
//!   only when `V(0) < 0 < V`, i.e. when the cable dips below both ends or
//!   rises above them), and there (eq. 3.34, checked against the profile)
//!   `z = L0·(sin α/β − √(1/β² − 2·cos α/β + 1) − (cos α − β)²/(2·η·β))`.
//! * For an inextensible cable, `r1 = √(L0² − z_B²)/x_B` and
//!   `δ = w·x_B/(2H)` satisfy `sinh δ/δ = r1` exactly; eq. 3.40 approximates
//!   δ from r1 ([`akb_delta`]). Measured against the exact root (tests):
//!   error ≤ 0.35 % for r1 ≤ 1.5, ≤ 1 % for r1 ≤ 2, up to 4 % around the
//!   branch switch r1 = 3.67, ≤ 0.7 % for r1 ≥ 10; the second branch is
//!   undefined beyond r1 = e^7.909 ≈ 2718 (a negative base to the power
//!   2.46), not 4.5·10⁵ as transcribed. The
//!   vertical force at B then follows exactly as
//!   `V = H·sinh(atanh(z_B/L0) + δ)` ([`akb_end_force`]). As transcribed,
//!   eq. 3.41 adds a dimensionless μ to a force and is not used.
//!
//! * The maximal length of a slack cable (eq. 3.35): as transcribed it
//!   reduces to `ρ_max = −L0` (its `z_max` of `c_−` makes the product
//!   `(cot²α + 1)·cot α·z_max/2` exactly `−L0`), so it is not used. What it
//!   is for — the longest cable whose lowest point stays at a given depth
//!   below A (e.g. above the floor) — is [`longest_slack_length`], solved on
//!   the inextensible catenary and checked against the solved profile.
//! * The slack cables' weight wrench (eq. 3.36–3.38) is
//!   [`super::slack_weight_wrench`]: eq. 3.38 with the vertical component
//!   that eq. 3.36 leaves out.

use super::EndForce;

/// The extreme height of the cable and its normalised abscissa (eq.
/// 3.33–3.34), from `β = P_c0/F`, `η = EA/F`, α and L0; `None` when the
/// vertical tension keeps one sign along the cable (the extreme is an end).
#[must_use]
pub fn extreme_height(beta: f64, eta: f64, alpha: f64, l0: f64) -> Option<(f64, f64)> {
    let (s, c) = alpha.sin_cos();
    // V/P_c0 = cos α / β.
    let abscissa = 1.0 - c / beta;
    if !(0.0..=1.0).contains(&abscissa) {
        return None;
    }
    let inv = 1.0 / beta;
    let z = l0
        * (s * inv
            - (inv * inv - 2.0 * c * inv + 1.0).sqrt()
            - (c - beta).powi(2) / (2.0 * eta * beta));
    Some((abscissa, z))
}

/// δ of eq. 3.40 as a function of `r1` (Ahmadi-Kashani & Bell 1988), for
/// `1 ≤ r1 ≤ e^7.909` (`None` outside; accuracy in the module
/// documentation).
#[must_use]
pub fn akb_delta(r1: f64) -> Option<f64> {
    let l = r1.ln();
    if !(r1 >= 1.0 && l <= 7.909) {
        return None;
    }
    Some(if r1 <= 3.67 {
        ((120.0 * r1 - 20.0).sqrt() - 10.0).max(0.0).sqrt()
    } else {
        2.337 + 1.095 * l - 0.00473 * (7.909 - l).powf(2.46)
    })
}

/// The force at B of an inextensible slack cable of length `l0` over the
/// chord `[x_B, z_B]` with weight per length `w`, from a given δ (the AK&B
/// approximation [`akb_delta`] or the exact root of `sinh δ/δ = r1`).
#[must_use]
pub fn akb_end_force(chord: [f64; 2], l0: f64, w: f64, delta: f64) -> EndForce {
    let [xb, zb] = chord;
    let h = w * xb / (2.0 * delta);
    EndForce {
        horizontal: h,
        vertical: h * ((zb / l0).atanh() + delta).sinh(),
    }
}

/// The longest inextensible cable over the chord `[x_B, z_B]` (m, x_B > 0)
/// whose lowest point is `depth` (m) below A, with `depth > max(0, −z_B)`
/// (the lowest point inside the span); `None` otherwise. The vertex is at
/// `(x_v, −depth)` and, with `a = H/w`, `x_B = a·(acosh(1 + d/a) + acosh(1 +
/// e/a))` (`d = depth`, `e = z_B + depth`), increasing in `a` from 0 to ∞:
/// `a` by bisection, then `L0 = √(d² + 2ad) + √(e² + 2ae)`. Independent of
/// the weight per length; an elastic cable of that length hangs lower.
#[must_use]
pub fn longest_slack_length(chord: [f64; 2], depth: f64) -> Option<f64> {
    let [xb, zb] = chord;
    let (d, e) = (depth, zb + depth);
    if !(xb > 0.0 && d > 0.0 && e > 0.0 && xb.is_finite() && d.is_finite() && e.is_finite()) {
        return None;
    }
    let span = |a: f64| a * (acosh_1p(d / a) + acosh_1p(e / a));
    let (mut lo, mut hi) = (1e-300_f64, 1.0_f64);
    while span(hi) < xb {
        hi *= 2.0;
        if !hi.is_finite() {
            return None;
        }
    }
    for _ in 0..2000 {
        let mid = if hi / lo > 4.0 {
            (lo * hi).sqrt()
        } else {
            0.5 * (lo + hi)
        };
        if mid <= lo || mid >= hi {
            break;
        }
        if span(mid) < xb {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let a = 0.5 * (lo + hi);
    Some((d * d + 2.0 * a * d).sqrt() + (e * e + 2.0 * a * e).sqrt())
}

/// `acosh(1 + q)` for `q ≥ 0` without cancellation near 0:
/// `ln(1 + q + √(q·(q + 2)))`.
fn acosh_1p(q: f64) -> f64 {
    (q + (q * (q + 2.0)).sqrt()).ln_1p()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::{solve_end_force, CableProperties};
    use proptest::prelude::*;

    /// The exact δ: the root of `sinh δ/δ = r1` by bisection.
    fn exact_delta(r1: f64) -> f64 {
        let (mut lo, mut hi): (f64, f64) = (1e-12, 50.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid.sinh() / mid < r1 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    proptest! {
        /// The longest cable keeping the clearance hangs exactly at that
        /// depth: the solved inextensible catenary's lowest point (where
        /// V(p) = 0) is `depth` below A, and a longer cable hangs lower.
        #[test]
        fn longest_slack_length_reaches_the_depth(xb in 1.0f64..30.0, zb in -10.0f64..10.0, extra in 0.05f64..20.0,
                                                 w in 0.1f64..5.0) {
            let depth = (-zb).max(0.0) + extra;
            let l0 = longest_slack_length([xb, zb], depth).unwrap();
            let props = CableProperties { weight_per_length: w, axial_stiffness: f64::INFINITY };
            for (length, deeper) in [(l0, false), (1.01 * l0, true)] {
                let (c, _) = solve_end_force(props, [xb, zb], length).unwrap();
                let vertex = length - c.force.vertical / w;
                prop_assert!((0.0..=length).contains(&vertex));
                let lowest = c.point(vertex)[1];
                if deeper {
                    prop_assert!(lowest < -depth);
                } else {
                    prop_assert!((lowest + depth).abs() <= 1e-8 * (1.0 + depth + l0), "{lowest} vs {}", -depth);
                }
            }
        }

        /// Eq. 3.33–3.34 give the extreme height of the solved profile.
        #[test]
        fn extreme_height_matches_the_profile(xb in 0.5f64..20.0, zb in -20.0f64..20.0, slack in 1.01f64..2.0,
                                            w in 0.1f64..5.0, log_ea in 4.0f64..8.0) {
            let props = CableProperties { weight_per_length: w, axial_stiffness: 10f64.powf(log_ea) };
            let l0 = slack * xb.hypot(zb);
            let Ok((c, _)) = solve_end_force(props, [xb, zb], l0) else { return Ok(()); };
            let f = c.tension(l0);
            let alpha = (c.force.vertical / f).clamp(-1.0, 1.0).acos();
            let (beta, eta) = (w * l0 / f, props.axial_stiffness / f);
            if let Some((s, z)) = extreme_height(beta, eta, alpha, l0) {
                let at = c.point(s * l0)[1];
                prop_assert!((z - at).abs() <= 1e-8 * (1.0 + l0), "{z} vs {at}");
                // It is the lowest point of the sampled profile (up to one
                // sampling step times the largest slope |dz/dp| ≤ 1 + T/EA).
                let lowest = c.profile(2001).iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
                let step = l0 / 2000.0 * (1.0 + f.max(c.tension(0.0)) / props.axial_stiffness);
                prop_assert!(z <= lowest + 1e-9 * l0 && lowest - z <= step, "{z} vs sampled {lowest}");
            } else {
                prop_assert!(c.vertical_tension(0.0) * c.force.vertical >= -1e-9 * f * f);
            }
        }

        /// The exact δ reproduces the inextensible solver's forces; the
        /// AK&B δ approximates it within 1 %.
        #[test]
        fn akb_forces_of_inextensible_slack_cables(xb in 0.5f64..20.0, zb in -20.0f64..20.0, slack in 1.01f64..4.0, w in 0.1f64..5.0) {
            let props = CableProperties { weight_per_length: w, axial_stiffness: f64::INFINITY };
            let l0 = slack * xb.hypot(zb);
            let (c, _) = solve_end_force(props, [xb, zb], l0).unwrap();
            let r1 = (l0 * l0 - zb * zb).sqrt() / xb;
            let delta = exact_delta(r1);
            let exact = akb_end_force([xb, zb], l0, w, delta);
            let scale = c.tension(l0);
            prop_assert!((exact.horizontal - c.force.horizontal).abs() <= 1e-7 * scale);
            prop_assert!((exact.vertical - c.force.vertical).abs() <= 1e-7 * scale);
            if let Some(approx) = akb_delta(r1) {
                let bound = if r1 <= 1.5 { 0.0035 } else if r1 <= 2.0 { 0.01 } else if r1 < 10.0 { 0.045 } else { 0.007 };
                prop_assert!((approx - delta).abs() <= bound * delta, "δ ≈ {approx} vs {delta} at r1 = {r1}");
            } else {
                prop_assert!(r1 > 7.909f64.exp());
            }
        }
    }
}
