//! The inverse geometrico-static model over a pose box (MEGSI, thesis 3.3.4,
//! Algo. 3.1–3.3, SPEC 4.5 and 4.8–4.9): the weak cable configurations (which
//! cables may be taut, the others slack) and, for each, enclosures of the
//! forces, tensions, unstretched lengths to command and sags that contain
//! every equilibrium of the elastic-catenary robot at every pose of the box
//! and every parameter value.
//!
//! # The interval static model with unknown attack angles
//!
//! Cable i hangs in the vertical plane of its chord from A to B (horizontal
//! span `D ≥ 0`, rise `Δz = z_B − z_A`, length `C`). The force the platform
//! applies on the cable at B is `(H, F_z)`, with `H > 0`. Along an elastic
//! catenary `dz/dx = V(p)/H` with `V` increasing from `V(0) = F_z − w·L0` to
//! `V(L0) = F_z`, and the chord's slope `Δz/D` is an average of `dz/dx`:
//! `V(0) ≤ H·Δz/D ≤ F_z`. Hence the exact decomposition of the end force along
//! the chord `u` and the vertical `z` (thesis eq. 3.24, `λ_u`, `λ_v`):
//!
//! ```text
//! F = T*·(B − A) + s·z,   T* = H/D (N/m),   s = F_z − T*·Δz ∈ [0, w·L0]
//! ```
//!
//! where `w·L0` is the cable's weight: the attack angle is unknown, but the
//! force leaves the chord direction by a vertical force at most the cable's
//! weight. This bounds `λ_v` directly, which is tighter than the product of
//! the enclosures `g_v·g_⊥·τ` of eq. 3.27 and does not depend on the tension.
//! The platform's equilibrium is then linear in `x = (T*, s) ≥ 0`:
//!
//! ```text
//! Σ_i T*_i·[A_i − B_i; QB_i × (A_i − Q)] + s_i·[−z; −QB_i × z] = −(w_weight + w_applied)
//! ```
//!
//! with interval columns over the box. Since `x ≥ 0`, the Oettli–Prager
//! theorem turns the set of its solutions for all matrices and right-hand
//! sides of the enclosures into the polytope `A_lo·x ≤ b_hi, A_hi·x ≥ b_lo`;
//! each `T*_i` is bounded over it by float LPs whose bounds are made rigorous
//! by the dual bound of Neumaier & Shcherbina
//! ([`crate::statics::verified_lower_bound`]). A configuration whose polytope
//! is proven empty cannot occur in the box.
//!
//! # Weak cable configurations (Algo. 3.2)
//!
//! A cable is *taut* when `T* = H/D` exceeds its weight per unit length `w`
//! (thesis eq. 3.42: the tension per unit chord length of the segment
//! statics, `T_i > μ0·g`), *slack* otherwise. The enclosures with every role
//! open classify the cables as certainly taut, certainly slack or
//! undetermined over the box; every combination of the undetermined roles is
//! then a candidate configuration, kept unless its polytope is proven empty
//! (first by one LP, then by the refining passes below). The thesis's
//! bisection of the pose box is left to the caller: a smaller box decides
//! more roles.
//!
//! # Enclosures per configuration
//!
//! From `T*` and `s ∈ [0, w·L0]`: `H = T*·D`, `F_z = T*·Δz + s`, the tension
//! at B `√(H² + F_z²)`, and, with the tangent's total turn
//! `Δφ ≤ (tan φ_B − tan φ_A)·max atan' = (w·L0/H)/(1 + mig(V/H)²)`, and the
//! tensions along the cable `T(p) = √(H² + V(p)²)`, `V(p)` from `F_z − w·L0`
//! to `F_z`:
//!
//! * the stretched length `S` of the cable, a convex arc inside the triangle
//!   of its chord and end tangents: `C ≤ S ≤ C/cos(Δφ/2)`, and (any curve of
//!   length S) the cable lies in the ellipse of foci A, B: sag ≤ `√(S² − C²)/2`;
//! * the unstretched length: `S = ∫(1 + T(p)/ES) dp`, so
//!   `C/(1 + T_max/ES) ≤ L0 ≤ S/(1 + T_min/ES)`;
//! * the sag (distance to the chord, eq. 3.7): at most the triangle's height,
//!   `(C/2)·tan(Δφ/2)`.
//!
//! The vertical force is then re-bounded, `s = w·(L0 − p̄)` with `p̄` a
//! weighted mean of the abscissa (see [`enclose_cable`]): `s ∈ [κ, 1 − κ]·w·L0`
//! with `κ → 1/2` for a taut cable, whose tension varies little along it; the
//! LPs are solved again with these bounds, four passes in all.
//!
//! # Assumptions (stated, and checked by the tests on the exact solutions)
//!
//! Gravity along −z (a robot whose `cable_model` is `elastic` has massless
//! cables here); every cable's unstretched length at most its
//! `length_max` (which bounds its weight) and its tension at B within
//! `[tension_min, tension_max]` (`tension_max` or `breaking_load`;
//! unbounded if neither is given, which the model's notes say).
//! Equilibria beyond these limits are not commandable and not enclosed.

use super::box_system::{consistent, BoxCable, BoxSystem, Polytope};
use super::CableError;
use crate::interval::Interval;
use crate::robot::Robot;
use crate::statics::verified_lower_bound;

/// A cable's role over a pose box or in a configuration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CableRole {
    /// `T* = H/D` above the weight per unit length: the cable holds the
    /// platform.
    Taut,
    /// `T*` at most the weight per unit length: the cable mainly hangs.
    Slack,
    /// Either (only over a box, never in a configuration).
    Undetermined,
}

impl CableRole {
    /// `taut`, `slack` or `undetermined`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            CableRole::Taut => "taut",
            CableRole::Slack => "slack",
            CableRole::Undetermined => "undetermined",
        }
    }
}

/// Enclosures for one cable of a configuration, over the box.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CableEnclosure {
    /// Taut or slack.
    pub role: CableRole,
    /// Chord length `‖A_iB_i‖` (m).
    pub chord_length: Interval,
    /// Horizontal force per horizontal span, `T* = H/D` (N/m).
    pub tension_per_span: Interval,
    /// Horizontal force `H` at B (N).
    pub horizontal_force: Interval,
    /// Vertical force `F_z` the platform applies on the cable at B (N, up).
    pub vertical_force: Interval,
    /// Tension at B (N).
    pub end_tension: Interval,
    /// Unstretched length to command `L0` (m).
    pub unstretched_length: Interval,
    /// Largest distance from the cable to its chord segment A_iB_i (m): an
    /// upper bound of the sag, and the radius of a cylinder around the chord
    /// holding the whole cable.
    pub max_sag: Interval,
}

/// A weak cable configuration (CFC) that the box may hold.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct WeakConfiguration {
    /// The cables, in order.
    pub cables: Vec<CableEnclosure>,
}

impl WeakConfiguration {
    /// Whether cable `i` is taut in this configuration.
    #[must_use]
    pub fn is_taut(&self, i: usize) -> bool {
        self.cables[i].role == CableRole::Taut
    }
}

/// Whether no equilibrium with the given roles exists in the box, proven by
/// one verified LP (the dual bound of `min 0` above 0), with `s_i ∈ [0,
/// w·length_max]`: the cheap test of [`refine`]'s first pass.
pub(crate) fn proven_empty(
    polytope: &Polytope,
    cables: &[BoxCable],
    roles: &[CableRole],
    tension_floor: bool,
) -> bool {
    let s: Vec<Interval> = cables.iter().map(BoxCable::weight_range).collect();
    let limits = limits(cables, roles, &s, tension_floor);
    if !consistent(&limits) {
        return true;
    }
    verified_lower_bound(&polytope.g, &polytope.h, &limits, &vec![0.0; limits.len()]) > 0.0
}

/// Passes of [`refine`] in the inverse model: each bounds `s` with the
/// previous pass's lengths and tensions.
pub(super) const PASSES: usize = 4;

/// The enclosures of every cable for the given roles (`Undetermined`: either),
/// or `None` when the LP polytope is proven empty. Each pass re-bounds the
/// vertical forces `s_i` with the previous one's enclosures. With
/// `tension_floor`, only equilibria with tensions at B of at least
/// `tension_min` are considered (`T_B ≤ T*·C + s`).
pub(crate) fn refine(
    polytope: &Polytope,
    cables: &[BoxCable],
    roles: &[CableRole],
    tension_floor: bool,
    passes: usize,
) -> Option<Vec<CableEnclosure>> {
    let mut weights: Vec<Interval> = cables.iter().map(BoxCable::weight_range).collect();
    let mut s = weights.clone();
    let mut out = Vec::new();
    for _ in 0..passes {
        let t = polytope.enclose(&limits(cables, roles, &s, tension_floor))?;
        out.clear();
        for i in 0..cables.len() {
            let (e, s_i, weight) = enclose_cable(&cables[i], roles[i], t[i], s[i], weights[i]);
            s[i] = s[i].intersect(s_i);
            weights[i] = weights[i].intersect(weight);
            if s[i].is_empty() || weights[i].is_empty() {
                return None;
            }
            out.push(e);
        }
    }
    Some(out)
}

/// The wrench (N, N·m about Q, world frame) that the slack cables `slack`
/// (indices) exert on the platform over the pose box: thesis eq. 3.38 with
/// the vertical component that eq. 3.36 leaves out. Each pulls with
/// `T*·(A − B) − s·z`, `T* ∈ [0, w]` (slack) and `s ∈ [0, w·length_max]`
/// (module documentation).
///
/// # Errors
///
/// As [`super::inverse_model_over_box`]; [`CableError::InvalidArgument`] for an index
/// out of range.
pub fn slack_weight_wrench(
    robot: &Robot,
    region: &[Interval],
    slack: &[usize],
) -> Result<[Interval; 6], CableError> {
    let system = BoxSystem::new(robot, region, &[Interval::ZERO; 6])?;
    let m = system.cables.len();
    let mut out = [Interval::ZERO; 6];
    for &i in slack {
        let c = system.cables.get(i).ok_or_else(|| {
            CableError::InvalidArgument(format!("cable index {i} out of range (the robot has {m})"))
        })?;
        let t = Interval::new(0.0, c.weight_per_length.hi());
        let s = c.weight_range();
        for (k, o) in out.iter_mut().enumerate() {
            *o += system.columns[i][k] * t + system.columns[m + i][k] * s;
        }
    }
    Ok(out)
}

/// The LP limits of `x = (T*, s)` for the given roles and ranges of `s`
/// (and tensions at B of at least `tension_min` with `tension_floor`).
fn limits(
    cables: &[BoxCable],
    roles: &[CableRole],
    s: &[Interval],
    tension_floor: bool,
) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = cables
        .iter()
        .zip(roles.iter().zip(s))
        .map(|(c, (role, s))| {
            // t ≤ T_B + s, so T* = t/C ≤ (τ_max + s)/C.
            let hi = if c.max_tension.is_finite() && c.chord.lo() > 0.0 {
                ((Interval::point(c.max_tension) + *s) / Interval::point(c.chord.lo())).hi()
            } else {
                f64::INFINITY
            };
            // T_B ≤ T*·C + s, so T_B ≥ τ_min needs T* ≥ (τ_min − s)/C.
            let floor = if tension_floor && c.min_tension > 0.0 {
                ((Interval::point(c.min_tension) - *s) / c.chord)
                    .lo()
                    .max(0.0)
            } else {
                0.0
            };
            let (lo, hi) = match role {
                CableRole::Taut => (c.weight_per_length.lo(), hi),
                CableRole::Slack => (0.0, c.weight_per_length.hi().min(hi)),
                CableRole::Undetermined => (0.0, hi),
            };
            (lo.max(floor), hi)
        })
        .collect();
    out.extend(s.iter().map(|s| (s.lo(), s.hi())));
    out
}

/// One cable's enclosures from its `T*` and `s` enclosures and the range of
/// its weight `w·L0`; with the new ranges of `s` and of the weight.
///
/// `s = w·(L0 − p̄)` where `p̄` is the mean of the unstretched abscissa `p`
/// weighted by `dx/dp = H·(1/ES + 1/T(p))` (so `H·Δz/D = V(0) + w·p̄`). With
/// weights in `[a, b]` the mean lies within `κ·L0` of either end, `κ =
/// √ρ/(1 + √ρ)`, `ρ = a/b ≥ T_min/T_max` along the cable (the extreme weight
/// functions are two-valued; the bound holds for any ES).
pub(crate) fn enclose_cable(
    c: &BoxCable,
    role: CableRole,
    t: Interval,
    s: Interval,
    weight: Interval,
) -> (CableEnclosure, Interval, Interval) {
    let h = t * c.span;
    let fz = t * c.rise + s;
    let end_tension = (h.sqr() + fz.sqr()).sqrt();
    let chord = c.chord;
    // 1 + T/ES for the tensions T of `range` (1 for an inextensible cable).
    let stretch = |range: Interval| {
        c.stiffness
            .map_or(Interval::ONE, |k| Interval::ONE + range / k)
    };
    // V(p) runs from F_z − w·L0 to F_z: the tensions along the cable.
    let vertical = Interval::new((fz - weight).lo(), fz.hi());
    let along = (h.sqr() + vertical.sqr()).sqrt();
    // Total turn of the tangent: tan φ runs over V/H, a range of width
    // w·L0/H, and atan' = 1/(1 + x²) there, so Δφ ≤ (w·L0/H)/(1 + mig(V/H)²)
    // (rad); cos and tan are monotonic on [0, Δφ/2], so their values at Δφ/2
    // bound them.
    let turn = if h.lo() > 0.0 {
        let slope = (vertical / h).mig();
        (Interval::point(weight.hi())
            / (Interval::point(h.lo()) * (Interval::ONE + Interval::point(slope).sqr())))
        .hi()
    } else {
        f64::INFINITY
    };
    let half_turn = Interval::point(turn.min(std::f64::consts::PI) / 2.0);
    let triangle = turn < std::f64::consts::PI * 0.99;
    let l0_lo = (chord / stretch(along)).lo();
    let l0_hi = if triangle {
        let longest_stretched = chord / half_turn.cos();
        (longest_stretched / stretch(Interval::point(along.lo())))
            .hi()
            .min(c.max_length)
    } else {
        c.max_length
    };
    let l0 = Interval::new(l0_lo.min(l0_hi), l0_hi);
    let stretched = Interval::new(0.0, l0_hi) * stretch(along);
    let ellipse = (stretched.sqr() - chord.sqr())
        .max(Interval::ZERO)
        .sqrt()
        .scale(0.5)
        .hi();
    // The cable lies in the ellipsoid of foci A, B and major axis its
    // stretched length, every point of which is within the semi-minor axis
    // of the segment AB; and in the triangle of its chord and end tangents,
    // of height ≤ (C/2)·tan(Δφ/2), whose points project into AB when both
    // base angles are ≤ π/2 (Δφ ≤ π/2): a bound on the distance to the
    // chord segment, not only to its line (collisions use it).
    let sag_hi = if turn <= std::f64::consts::FRAC_PI_2 {
        (chord.scale(0.5) * half_turn.tan()).hi().min(ellipse)
    } else {
        ellipse
    };
    let new_weight = (c.weight_per_length * l0).intersect(weight);
    let rho = if along.hi().is_finite() && along.lo() > 0.0 {
        (Interval::point(along.lo()) / Interval::point(along.hi())).lo()
    } else {
        0.0
    };
    let root = Interval::point(rho).sqrt();
    let kappa = Interval::point((root / (Interval::ONE + root)).lo());
    let new_s = if new_weight.is_empty() {
        Interval::EMPTY
    } else {
        Interval::new(
            (new_weight * kappa).lo(),
            (new_weight * (Interval::ONE - kappa)).hi(),
        )
    };
    let enclosure = CableEnclosure {
        role,
        chord_length: chord,
        tension_per_span: t,
        horizontal_force: h,
        vertical_force: fz,
        end_tension,
        unstretched_length: l0,
        max_sag: Interval::new(0.0, sag_hi),
    };
    (enclosure, new_s, new_weight)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::{solve_end_force, CableProperties};
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(4000))]

        /// The bounds of `enclose_cable` hold for exact catenaries (from very
        /// slack to stretched, stay and suspended): the end force's
        /// decomposition, the re-bounded `s` and weight, the unstretched
        /// length and the sag (eq. 3.11, itself tested against the profile).
        #[test]
        fn cable_bounds_hold_for_exact_catenaries(span in 0.5f64..30.0, rise in -30.0f64..30.0, slack in 0.995f64..1.5,
                                                  w in 0.01f64..5.0, log_ea in 4.0f64..9.0, inextensible in any::<bool>()) {
            let ea = if inextensible { f64::INFINITY } else { 10f64.powf(log_ea) };
            let props = CableProperties { weight_per_length: w, axial_stiffness: ea };
            let chord = span.hypot(rise);
            let l0 = slack * chord;
            let Ok((cat, _)) = solve_end_force(props, [span, rise], l0) else { return Ok(()); };
            let (h, fz) = (cat.force.horizontal, cat.force.vertical);
            let t_star = h / span;
            let s = fz - t_star * rise;
            let weight = w * l0;
            prop_assert!((-1e-9 * weight..=weight * (1.0 + 1e-9)).contains(&s), "s = {s} for w·L0 = {weight}");
            let cable = BoxCable {
                span: Interval::point(span),
                rise: Interval::point(rise),
                chord: Interval::point(span).sqr().mul_add(Interval::ONE, Interval::point(rise).sqr()).sqrt(),
                weight_per_length: Interval::point(w),
                stiffness: ea.is_finite().then(|| Interval::point(ea)),
                max_length: 2.0 * chord,
                min_tension: 0.0,
                max_tension: f64::INFINITY,
            };
            // Enclosures as tight as the exact values, widened by 1e-12.
            let around = |x: f64| Interval::new(x - 1e-12 * (1.0 + x.abs()), x + 1e-12 * (1.0 + x.abs()));
            let (e, new_s, new_weight) = enclose_cable(&cable, CableRole::Taut, around(t_star),
                                                      around(s).intersect(Interval::new(0.0, weight)), around(weight));
            prop_assert!(new_s.contains(s), "s = {s} outside {new_s:?}");
            prop_assert!(new_weight.contains(weight));
            prop_assert!(e.unstretched_length.contains(l0), "L0 = {l0} outside {:?}", e.unstretched_length);
            prop_assert!(e.end_tension.contains(cat.tension(l0)));
            let sag = cat.max_distance_to_chord();
            prop_assert!(e.max_sag.contains(sag), "sag {sag} outside {:?}", e.max_sag);
        }
    }
}
