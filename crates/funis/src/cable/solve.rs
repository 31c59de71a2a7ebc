//! The elastic catenary's point-wise solvers (thesis 3.2.1; SPEC 4.1).
//!
//! Solvers: [`solve_end_force`] (chord and `L0` → force) by damped Newton on
//! `(H, V)` with a nested-bisection fallback (z_B increases with V at
//! fixed H, and x_B with H along `z_B = const`: the flexibility is symmetric
//! positive definite), [`solve_length_for_horizontal_force`] and
//! [`solve_length_for_tension`] (chord and a force → `L0`) by bracketed 1-D
//! root finding on `L0` over the first solver. Every answer is checked
//! against the chord before it is returned; non-convergence is an error.

use super::{CableError, CableProperties, Catenary};

/// How a solve went.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveReport {
    /// Newton iterations (0 if the fallback was needed from the start).
    pub iterations: u32,
    /// Whether the bracketing fallback produced the answer.
    pub fallback: bool,
    /// Final distance between the computed end point and the chord (m).
    pub residual: f64,
}

impl SolveReport {
    /// The report of an answer found by the bracketing fallback alone.
    fn from_fallback(residual: f64) -> SolveReport {
        SolveReport {
            iterations: 0,
            fallback: true,
            residual,
        }
    }
}

fn tolerance(chord: [f64; 2], l0: f64) -> f64 {
    1e-10 * (chord[0].hypot(chord[1]) + l0)
}

fn check_inputs(properties: &CableProperties, chord: [f64; 2], l0: f64) -> Result<(), CableError> {
    properties.check()?;
    if !(chord[0] >= 0.0 && chord[0].is_finite() && chord[1].is_finite()) {
        return Err(CableError::InvalidArgument(format!(
            "chord: expected finite x_B ≥ 0 m (horizontal, away from A) and z_B (m), found {chord:?}"
        )));
    }
    if !(l0 > 0.0 && l0.is_finite()) {
        return Err(CableError::InvalidArgument(format!(
            "unstretched length must be finite and > 0 m, found {l0}"
        )));
    }
    Ok(())
}

/// The force at B that gives the cable of unstretched length `l0` (m) the
/// chord `chord = [x_B, z_B]` (m, `x_B ≥ 0`), and how the solve went.
///
/// # Errors
///
/// [`CableError::InvalidArgument`] for invalid inputs, and
/// [`CableError::NoConvergence`] when no equilibrium exists (an inextensible
/// cable shorter than its chord, a slack massless cable, whose shape is
/// undetermined, a vertical chord with a slack cable) or the solvers fail.
///
/// # Example
///
/// ```
/// use funis::cable::{solve_end_force, CableProperties};
/// let steel = CableProperties { weight_per_length: 0.064 * 9.81, axial_stiffness: 1.0e6 };
/// let (c, _) = solve_end_force(steel, [10.0, -5.0], 11.5).unwrap();
/// let b = c.end_point();
/// assert!((b[0] - 10.0).abs() < 1e-9 && (b[1] + 5.0).abs() < 1e-9);
/// ```
pub fn solve_end_force(
    properties: CableProperties,
    chord: [f64; 2],
    l0: f64,
) -> Result<(Catenary, SolveReport), CableError> {
    check_inputs(&properties, chord, l0)?;
    let [xb, zb] = chord;
    let (w, ea) = (properties.weight_per_length, properties.axial_stiffness);
    let c = xb.hypot(zb);
    let fail = |why: String| Err(CableError::NoConvergence(why));
    if c >= l0 && ea.is_infinite() {
        return fail(format!(
            "an inextensible cable of length {l0} m cannot span a chord of {c} m"
        ));
    }
    if w == 0.0 {
        // The elastic segment: tension along the chord.
        if c <= l0 {
            return fail(format!(
                "a massless cable of length {l0} m over a chord of {c} m is slack: no tension, its shape is undetermined"
            ));
        }
        let t = ea * (c / l0 - 1.0);
        let cat = Catenary::with_force(properties, l0, t * xb / c, t * zb / c);
        let residual = distance(cat.end_point(), chord);
        return Ok((
            cat,
            SolveReport {
                iterations: 0,
                fallback: false,
                residual,
            },
        ));
    }
    if xb == 0.0 {
        return solve_vertical(properties, zb, l0);
    }
    let make = |h: f64, v: f64| Catenary::with_force(properties, l0, h, v);
    let tol = tolerance(chord, l0);
    let (h0, v0) = initial_guess(properties, chord, l0);
    let (mut h, mut v) = (h0, v0);
    let mut cat = make(h, v);
    let mut r = residual_vector(&cat, chord);
    let mut norm = r[0].hypot(r[1]);
    // Newton runs until the force itself has converged, not only until the
    // closure is within the tolerance, which is comparable to the stretch of
    // stiff or near-taut cables (issue 12): once within it, full steps go on
    // while they shrink quadratically, and stop when they no longer do (the
    // rounding floor of the end point) or change the force by less than
    // 1e-13 of it.
    let mut iterations = 0;
    let mut previous_step = f64::INFINITY;
    while iterations < 60 {
        iterations += 1;
        let [[a, b], [cc, d]] = cat.flexibility();
        let det = a * d - b * cc;
        if !(det.is_finite() && det != 0.0) {
            break;
        }
        let dh = -(d * r[0] - b * r[1]) / det;
        let dv = -(-cc * r[0] + a * r[1]) / det;
        let size = dh.abs().max(dv.abs());
        let polishing = norm <= tol;
        if polishing && (size <= 1e-13 * h.hypot(v) || size >= 0.5 * previous_step) {
            break;
        }
        previous_step = size;
        // Damping: H may shrink by at most a factor 10 per step (it stays
        // positive), then backtracking on the residual — but for the full
        // steps of the polish, whose residuals are rounding noise.
        let mut step = if h + dh < 0.1 * h { 0.9 * h / -dh } else { 1.0 };
        let mut improved = false;
        for _ in 0..if polishing { 1 } else { 40 } {
            let trial = make(h + step * dh, v + step * dv);
            let rt = residual_vector(&trial, chord);
            let nt = rt[0].hypot(rt[1]);
            if nt.is_finite() && (nt < norm || (polishing && nt <= tol)) {
                h += step * dh;
                v += step * dv;
                cat = trial;
                r = rt;
                norm = nt;
                improved = true;
                break;
            }
            step *= 0.5;
        }
        if !improved {
            break;
        }
    }
    if norm <= tol {
        return Ok((
            cat,
            SolveReport {
                iterations,
                fallback: false,
                residual: norm,
            },
        ));
    }
    nested_bisection(properties, chord, l0)
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn residual_vector(cat: &Catenary, chord: [f64; 2]) -> [f64; 2] {
    let e = cat.end_point();
    [e[0] - chord[0], e[1] - chord[1]]
}

/// A starting force: the elastic segment plus half the weight for taut
/// cables, Peyrot & Goulois's catenary estimate for slack ones.
fn initial_guess(properties: CableProperties, chord: [f64; 2], l0: f64) -> (f64, f64) {
    let [xb, zb] = chord;
    let w = properties.weight_per_length;
    let c = xb.hypot(zb);
    let stretch_tension = properties.axial_stiffness * (c / l0 - 1.0);
    if stretch_tension.is_finite() && stretch_tension > 0.5 * w * l0 {
        return (
            (stretch_tension * xb / c).max(1e-6 * w * l0),
            stretch_tension * zb / c + 0.5 * w * l0,
        );
    }
    let lambda = if l0 * l0 > c * c {
        (3.0 * ((l0 * l0 - zb * zb) / (xb * xb) - 1.0))
            .sqrt()
            .min(1e6)
    } else {
        0.2
    };
    let lambda = lambda.max(1e-3);
    (w * xb / (2.0 * lambda), 0.5 * w * (zb / lambda.tanh() + l0))
}

/// Bracketed bisection on `f` increasing from `lo` to `hi` (f(lo) < 0 <
/// f(hi)), to the last float.
fn bisect(f: &dyn Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// An interval `[lo, hi]` around `start` with `f(lo) < 0 ≤ f(hi)` for an
/// increasing `f`, by doubling steps of at least `scale`.
fn bracket(f: &dyn Fn(f64) -> f64, start: f64, scale: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (start - scale, start + scale);
    for _ in 0..200 {
        let (a, b) = (f(lo), f(hi));
        if a < 0.0 && b >= 0.0 {
            return Some((lo, hi));
        }
        let width = hi - lo;
        if a >= 0.0 {
            lo -= width;
        }
        if b < 0.0 {
            hi += width;
        }
    }
    None
}

/// The fallback: V from `z_B = z(H, V)` by bisection (z increases with V),
/// then ln H from `x_B = x(H, V(H))` by bisection (x increases with H along
/// the first solution).
fn nested_bisection(
    properties: CableProperties,
    chord: [f64; 2],
    l0: f64,
) -> Result<(Catenary, SolveReport), CableError> {
    let w = properties.weight_per_length;
    let scale = w * l0 + 1.0;
    let make = |h: f64, v: f64| Catenary::with_force(properties, l0, h, v);
    let v_of = |h: f64| -> Option<f64> {
        let f = |v: f64| make(h, v).end_point()[1] - chord[1];
        let (lo, hi) = bracket(&f, 0.5 * w * l0, scale)?;
        Some(bisect(&f, lo, hi))
    };
    let g = |u: f64| -> f64 {
        let h = u.exp();
        v_of(h).map_or(f64::NAN, |v| make(h, v).end_point()[0] - chord[0])
    };
    let no = || {
        CableError::NoConvergence(format!(
            "no equilibrium found for a cable of length {l0} m over the chord {chord:?} m"
        ))
    };
    let start = (scale).ln();
    let (lo, hi) = bracket(&|u| g(u), start, 4.0).ok_or_else(no)?;
    let u = bisect(&|u| g(u), lo, hi);
    let h = u.exp();
    let v = v_of(h).ok_or_else(no)?;
    let cat = make(h, v);
    let residual = distance(cat.end_point(), chord);
    if residual > 1e3 * tolerance(chord, l0) || !residual.is_finite() {
        return Err(no());
    }
    Ok((cat, SolveReport::from_fallback(residual)))
}

/// A vertical chord: H = 0 and `z_B = z(0, V)`, solved for V; the cable
/// must stay taut over its whole length (`V(p)` of one sign).
fn solve_vertical(
    properties: CableProperties,
    zb: f64,
    l0: f64,
) -> Result<(Catenary, SolveReport), CableError> {
    let w = properties.weight_per_length;
    let make = |v: f64| Catenary::with_force(properties, l0, 0.0, v);
    let no = || {
        CableError::NoConvergence(format!(
            "a vertical cable of length {l0} m over a vertical chord of {zb} m is slack (it would fold on itself)"
        ))
    };
    let f = |v: f64| make(v).end_point()[1] - zb;
    let (lo, hi) = bracket(&f, 0.5 * w * l0, w * l0 + 1.0).ok_or_else(no)?;
    let cat = make(bisect(&f, lo, hi));
    let (vb, v0) = (cat.force.vertical, cat.vertical_tension(0.0));
    let residual = (cat.end_point()[1] - zb).abs();
    if vb * v0 < 0.0 || residual > 1e3 * tolerance([0.0, zb], l0) {
        return Err(no());
    }
    Ok((cat, SolveReport::from_fallback(residual)))
}

/// Bracketed root finding on `L0` of `f(L0) = target`, `f` decreasing on
/// the branch searched (`l_lo` where it is above the target, doubling `l_hi`
/// until it is below).
fn root_of_length(
    f: &dyn Fn(f64) -> Result<f64, CableError>,
    target: f64,
    l_lo: f64,
    what: &str,
) -> Result<f64, CableError> {
    let g = |l: f64| f(l).map(|v| v - target);
    let mut lo = l_lo;
    let mut hi = 2.0 * l_lo;
    let mut found = false;
    for _ in 0..60 {
        if g(hi)? <= 0.0 {
            found = true;
            break;
        }
        lo = hi;
        hi *= 2.0;
    }
    if !found || g(lo)? < 0.0 {
        return Err(CableError::NoConvergence(format!(
            "no unstretched length gives {what} = {target} N over this chord"
        )));
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if g(mid)? > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// The shortest length at which the solver is asked: just above the chord
/// for inextensible cables, a tenth of it otherwise.
fn shortest_length(properties: CableProperties, chord: [f64; 2]) -> f64 {
    let c = chord[0].hypot(chord[1]);
    if properties.axial_stiffness.is_infinite() {
        c * (1.0 + 1e-12)
    } else {
        0.1 * c
    }
}

/// The unstretched length `L0` (m) at which the cable spans `chord` with
/// the horizontal force `horizontal` (N, > 0), and that equilibrium. H
/// decreases as L0 grows, so the solution is unique.
///
/// # Errors
///
/// As [`solve_end_force`], and [`CableError::NoConvergence`] if no length gives
/// that force.
pub fn solve_length_for_horizontal_force(
    properties: CableProperties,
    chord: [f64; 2],
    horizontal: f64,
) -> Result<Catenary, CableError> {
    check_inputs(&properties, chord, 1.0)?;
    let h_of = |l: f64| solve_end_force(properties, chord, l).map(|(c, _)| c.force.horizontal);
    let l = root_of_length(
        &h_of,
        horizontal,
        shortest_length(properties, chord),
        "a horizontal force",
    )?;
    Ok(solve_end_force(properties, chord, l)?.0)
}

/// The unstretched length `L0` (m) at which the tension at B is `tension`
/// (N), on the taut branch: the tension at B first decreases as `L0` grows,
/// then grows again as a very slack cable carries more of its own weight;
/// the shorter solution is returned.
///
/// # Errors
///
/// As [`solve_end_force`], and [`CableError::NoConvergence`] if no length on the
/// taut branch gives that tension.
pub fn solve_length_for_tension(
    properties: CableProperties,
    chord: [f64; 2],
    tension: f64,
) -> Result<Catenary, CableError> {
    check_inputs(&properties, chord, 1.0)?;
    let t_of = |l: f64| solve_end_force(properties, chord, l).map(|(c, _)| c.tension(l));
    // The taut branch ends where the tension at B is smallest: search it by
    // golden sections between the chord and ten times it.
    let c = chord[0].hypot(chord[1]);
    let (mut a, mut b) = (
        shortest_length(properties, chord).max(c * (1.0 + 1e-9)),
        10.0 * c,
    );
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..80 {
        let (m1, m2) = (b - phi * (b - a), a + phi * (b - a));
        if t_of(m1)? < t_of(m2)? {
            b = m2;
        } else {
            a = m1;
        }
    }
    let l_min_tension = 0.5 * (a + b);
    let l_lo = shortest_length(properties, chord);
    let g = |l: f64| -> Result<f64, CableError> {
        if l >= l_min_tension {
            Ok(f64::NEG_INFINITY)
        } else {
            t_of(l)
        }
    };
    let l = root_of_length(&g, tension, l_lo, "a tension at B")?;
    Ok(solve_end_force(properties, chord, l.min(l_min_tension))?.0)
}

/// What the length to command must give at B: a horizontal force or a
/// tension (N).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ForceAtB {
    /// The horizontal force H.
    Horizontal(f64),
    /// The tension.
    Tension(f64),
}

impl ForceAtB {
    /// Exactly one of `horizontal` and `tension` (N).
    ///
    /// # Errors
    ///
    /// [`CableError::InvalidArgument`] for none or both.
    pub fn one_of(horizontal: Option<f64>, tension: Option<f64>) -> Result<ForceAtB, CableError> {
        match (horizontal, tension) {
            (Some(h), None) => Ok(ForceAtB::Horizontal(h)),
            (None, Some(t)) => Ok(ForceAtB::Tension(t)),
            _ => Err(CableError::InvalidArgument(
                "give exactly one of horizontal_force and tension (N)".into(),
            )),
        }
    }
}

/// The unstretched length at which the cable spans `chord` with `force`
/// at B, and that equilibrium ([`solve_length_for_horizontal_force`] or
/// [`solve_length_for_tension`]).
///
/// # Errors
///
/// As those.
pub fn solve_length(
    properties: CableProperties,
    chord: [f64; 2],
    force: ForceAtB,
) -> Result<Catenary, CableError> {
    match force {
        ForceAtB::Horizontal(h) => solve_length_for_horizontal_force(properties, chord, h),
        ForceAtB::Tension(t) => solve_length_for_tension(properties, chord, t),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::EndForce;
    use proptest::prelude::*;

    const STEEL: CableProperties = CableProperties {
        weight_per_length: 0.064 * 9.81,
        axial_stiffness: 100.0e9 * 1.2566e-5, // E = 100 GPa, 4 mm diameter
    };

    proptest! {
        #[test]
        fn solve_end_force_inverts_the_forward_model(h in 0.01f64..3000.0, v in -300.0f64..3000.0, l0 in 0.5f64..60.0,
                                                    w in 0.0f64..5.0, log_ea in 3.0f64..8.0) {
            let props = CableProperties { weight_per_length: w, axial_stiffness: 10f64.powf(log_ea) };
            let c = Catenary { properties: props, unstretched_length: l0, force: EndForce { horizontal: h, vertical: v } };
            let chord = c.end_point();
            prop_assume!(chord[0] > 1e-9 * l0);
            let (s, report) = solve_end_force(props, chord, l0).unwrap();
            prop_assert!(report.residual <= tolerance(chord, l0) * 1e3);
            // Forces agree up to the conditioning of the problem: compare
            // end points of the recovered state instead of raw forces when
            // the cable is nearly inextensible and taut.
            prop_assert!(distance(s.end_point(), chord) <= 1e-7 * (1.0 + l0));
            let scale = h.hypot(v) + w * l0;
            prop_assert!((s.force.horizontal - h).abs() <= 1e-4 * scale && (s.force.vertical - v).abs() <= 1e-4 * scale,
                         "{:?} vs ({h}, {v}) {report:?}", s.force);
        }

    }

    #[test]
    fn the_massless_limit_is_the_elastic_segment() {
        let props = CableProperties {
            weight_per_length: 1e-12,
            ..STEEL
        };
        let chord = [6.0, -8.0];
        let (heavy, _) = solve_end_force(props, chord, 9.99).unwrap();
        let (segment, _) = solve_end_force(
            CableProperties {
                weight_per_length: 0.0,
                ..STEEL
            },
            chord,
            9.99,
        )
        .unwrap();
        let t = STEEL.axial_stiffness * (10.0 / 9.99 - 1.0);
        assert!((segment.force.horizontal - t * 0.6).abs() < 1e-9 * t);
        assert!((heavy.force.horizontal - segment.force.horizontal).abs() < 1e-6 * t);
        assert!((heavy.force.vertical - segment.force.vertical).abs() < 1e-6 * t);
    }

    #[test]
    fn hard_geometries_converge() {
        // (chord, L0): near-vertical taut and slack, very slack, stretched
        // (shorter than the chord), stay (B above A), long and flat.
        let cases = [
            ([1e-4, -20.0], 20.0),
            ([1e-3, -20.0], 20.5),
            ([0.05, 15.0], 15.0),
            ([10.0, -2.0], 30.0),
            ([10.0, 0.0], 9.999),
            ([10.0, 5.0], 11.18),
            ([100.0, -1.0], 100.5),
            ([3.0, -1.0], 200.0),
        ];
        for (chord, l0) in cases {
            let (c, report) = solve_end_force(STEEL, chord, l0)
                .unwrap_or_else(|e| panic!("{chord:?}, {l0}: {e}"));
            assert!(
                report.residual <= 1e-9 * (l0 + 1.0),
                "{chord:?}, {l0}: {report:?}"
            );
            assert!(c.force.horizontal >= 0.0);
        }
    }

    #[test]
    fn impossible_cables_are_reported() {
        let rigid = CableProperties {
            axial_stiffness: f64::INFINITY,
            ..STEEL
        };
        assert!(matches!(
            solve_end_force(rigid, [3.0, -4.0], 4.9),
            Err(CableError::NoConvergence(_))
        ));
        let massless = CableProperties {
            weight_per_length: 0.0,
            ..STEEL
        };
        assert!(matches!(
            solve_end_force(massless, [3.0, -4.0], 5.5),
            Err(CableError::NoConvergence(_))
        ));
        assert!(matches!(
            solve_end_force(STEEL, [0.0, -4.0], 5.5),
            Err(CableError::NoConvergence(_))
        ));
        assert!(matches!(
            solve_end_force(STEEL, [-1.0, -4.0], 5.5),
            Err(CableError::InvalidArgument(_))
        ));
        // A vertical taut cable is fine: V carries the weight below B.
        let (c, _) = solve_end_force(STEEL, [0.0, -4.0], 3.9999).unwrap();
        assert_eq!(c.force.horizontal, 0.0);
    }

    #[test]
    fn lengths_for_a_force_reproduce_the_force() {
        let chord = [12.0, -9.0];
        let c = solve_length_for_horizontal_force(STEEL, chord, 250.0).unwrap();
        assert!((c.force.horizontal - 250.0).abs() < 1e-6 * 250.0);
        assert!(distance(c.end_point(), chord) < 1e-8);
        let c = solve_length_for_tension(STEEL, chord, 400.0).unwrap();
        assert!((c.tension(c.unstretched_length) - 400.0).abs() < 1e-6 * 400.0);
        // The taut branch: a slightly shorter cable is tenser.
        let (shorter, _) = solve_end_force(STEEL, chord, c.unstretched_length * 0.999).unwrap();
        assert!(shorter.tension(shorter.unstretched_length) > 400.0);
    }
}
