//! One taut cable's catenary equations over a pose box and an interval of
//! `T* = H/D` (module `square_newton`, which solves the platform's
//! equilibrium with them): `x_B(H, V, L0) = D`, `z_B(H, V, L0) = Δz` in
//! `u = (s, L0)`, `H = T*·D`, `V = T*·Δz + s`.
//!
//! The Krawczyk operator `K(U) = û − C·g(û) + (I − C·∂g/∂u(U))·(U − û)`
//! ([`solve_cable`]) contracts the box `U` of `(s, L0)` (every solution in U
//! stays in `K(U) ∩ U`, so an empty one proves there is none) for every
//! `T*` of an interval and every chord, weight and stiffness of the box;
//! `K(U) ⊂ int U` proves that every `T*` has a solution, unique in U, so
//! that `s(T*, p)` is a function, whose derivative
//! `∂s/∂T* = −[(∂g/∂u)⁻¹·∂g/∂T*]_s` is enclosed over the box. `û` is the
//! float solution (Newton on the float catenary, `crate::cable::Catenary`),
//! `g(û)` is enclosed by [`CatenaryBox::end_point`] (its monotonicity test);
//! the derivatives are integrals over the cable of functions of `V(q)`,
//! enclosed by the cable's length times the range of the integrand (no
//! cancellation): with `T(q)² = H² + V(q)²`, `k = 1/EA`,
//! `∂x/∂H = k·L0 + ∫V²/T³`, `∂x/∂V = ∂z/∂H = −H·∫V/T³`,
//! `∂z/∂V = k·L0 + H²·∫1/T³`, `∂x/∂L0 = H·(k + 1/T_A)`,
//! `∂z/∂L0 = V_A·(k + 1/T_A)`. Wide intervals of `T*` are solved in pieces
//! ([`solve_pieces`]), and the tension at B and the sag are joined over
//! pieces ([`by_pieces`]): `s` and `T*` vary together, which one interval
//! of each loses.

use super::box_system::BoxCable;
use super::catenary::{CableProperties, Catenary};
use super::enclosure::CatenaryBox;
use crate::interval::{interval_dot, Interval};
use nalgebra::Matrix2;

/// Krawczyk steps of one cable's system (cheap: a few catenary
/// evaluations each).
const CABLE_STEPS: usize = 40;

/// The partial derivatives of the end point `(x_B, z_B)` in `(H, V, L0)`
/// over a box (module documentation).
fn partials(
    c: &BoxCable,
    h: Interval,
    v: Interval,
    l0: Interval,
) -> ([Interval; 3], [Interval; 3]) {
    let r = Ranges::over(c, h, v, l0);
    let (k, inv_t3) = (r.compliance, r.inv_t3);
    let v_a = v - c.weight_per_length * l0;
    let inv_ta = (h.sqr() + v_a.sqr()).sqrt().recip();
    let cross = -(h * l0 * (r.along * inv_t3));
    (
        [
            k * l0 + l0 * r.along.sqr() * inv_t3,
            cross,
            h * (k + inv_ta),
        ],
        [cross, k * l0 + h.sqr() * l0 * inv_t3, v_a * (k + inv_ta)],
    )
}

/// What the integrals over one cable are bounded by: `k = 1/EA` (0 for an
/// inextensible cable), the range of `V(q)` from B to A, `T² = H² + V²` and
/// `1/T³` over it.
struct Ranges {
    compliance: Interval,
    along: Interval,
    t2: Interval,
    inv_t3: Interval,
}

impl Ranges {
    fn over(c: &BoxCable, h: Interval, v: Interval, l0: Interval) -> Ranges {
        let along = (v - c.weight_per_length * l0).hull(v);
        let t2 = h.sqr() + along.sqr();
        Ranges {
            compliance: compliance(c),
            along,
            t2,
            inv_t3: (t2 * t2.sqrt()).recip(),
        }
    }
}

/// `1/EA` (N⁻¹), 0 for an inextensible cable.
fn compliance(c: &BoxCable) -> Interval {
    c.stiffness.map_or(Interval::ZERO, Interval::recip)
}

/// `∂(x_B, z_B)/∂T*` at fixed `s` (so `H = T*·D`, `V = T*·Δz + s`), in the
/// cancellation-free forms `∂x/∂T* = k·D·L0 + D·∫V·σ/T³` and
/// `∂z/∂T* = k·Δz·L0 − H·D·∫σ/T³`, `σ(q) = V(q) − T*·Δz = s − w·q` (q the
/// unstretched length from B), where `D·∂x/∂H + Δz·∂x/∂V` would cancel.
/// σ changes sign along a taut cable (its mean `s − w·L0/2` is near 0), so
/// each integral is split as `∫σ·f = (s − w·L0/2)·∫f − w·∫(q − L0/2)·f`,
/// the last term within `w²·L0³/12·max|df/dV|` (f's first-order term
/// integrates to 0 about the middle).
fn t_partials(c: &BoxCable, t: Interval, s: Interval, l0: Interval) -> [Interval; 2] {
    let w = c.weight_per_length;
    let (h, v) = (t * c.span, t * c.rise + s);
    let Ranges {
        compliance: k,
        along,
        t2,
        inv_t3,
    } = Ranges::over(c, h, v, l0);
    let inv_t5 = inv_t3 / t2;
    let mean = s - w * l0.scale(0.5);
    let spread = |df_dv: Interval| {
        let m = (w.sqr() * l0 * l0.sqr() / Interval::point(12.0) * df_dv).mag();
        Interval::new(-m, m)
    };
    // f = V/T³ (df/dV = (H² − 2V²)/T⁵) and f = 1/T³ (df/dV = −3V/T⁵).
    let with_v = mean * l0 * (along * inv_t3) + spread((h.sqr() - along.sqr().scale(2.0)) * inv_t5);
    let plain = mean * l0 * inv_t3 + spread(Interval::point(3.0) * along * inv_t5);
    [
        k * c.span * l0 + c.span * with_v,
        k * c.rise * l0 - h * c.span * plain,
    ]
}

/// Slices of the sag's integral in [`max_sag`].
const SAG_SLICES: u32 = 8;

/// The largest distance from the cable to its chord's line: the distance
/// from B along the cable grows at the rate `sin(θ − θ_C)·(1 + T/EA)`, `θ`
/// the tangent's angle, `θ_C` the chord's, and
/// `sin(θ − θ_C) = (V(q)·D − H·Δz)/(T·C) = D·σ(q)/(T·C)` with
/// `σ = s − w·q` (q the unstretched length from B): no cancellation. It is
/// largest where σ vanishes, at `q* = s/w`, so with `q = u·q*`
///
/// `MS = (D/C)·(s²/w)·∫₀¹ (1 − u)·(1/T + k) du`,
///
/// each of [`SAG_SLICES`] slices of u bounded by the exact weight of
/// `1 − u` times the range of `1/T + k` (`V(q) = T*·Δz + s·(1 − u)`).
fn max_sag(c: &BoxCable, t: Interval, s: Interval) -> Interval {
    let k = compliance(c);
    let h = t * c.span;
    let base = t * c.rise;
    let n = f64::from(SAG_SLICES);
    let integral = (0..SAG_SLICES).fold(Interval::ZERO, |acc, j| {
        let (u0, u1) = (f64::from(j) / n, f64::from(j + 1) / n);
        let (lo, hi) = (Interval::point(u0), Interval::point(u1));
        // ∫ (1 − u) du over [u0, u1].
        let weight = (hi - lo) - (hi.sqr() - lo.sqr()).scale(0.5);
        let v = base + s * (Interval::ONE - Interval::new(u0, u1));
        acc + weight * (k + (h.sqr() + v.sqr()).sqrt().recip())
    });
    c.span / c.chord * s.sqr() / c.weight_per_length * integral
}

/// The catenaries of cable `c` with force `(t·D, t·Δz + s)` at B and
/// unstretched length `l0`, over every chord, weight and stiffness of the box.
pub(super) fn catenaries(
    c: &BoxCable,
    t: Interval,
    s: Interval,
    l0: Interval,
) -> Option<CatenaryBox> {
    Some(CatenaryBox {
        horizontal: t * c.span,
        vertical: t * c.rise + s,
        unstretched_length: l0,
        weight_per_length: c.weight_per_length,
        axial_stiffness: c.stiffness?,
    })
}

/// The inverse of a float 2 × 2 matrix, if it has one.
fn inverse2(m: [[f64; 2]; 2]) -> Option<[[f64; 2]; 2]> {
    let inv = Matrix2::new(m[0][0], m[0][1], m[1][0], m[1][1]).try_inverse()?;
    Some([[inv[(0, 0)], inv[(0, 1)]], [inv[(1, 0)], inv[(1, 1)]]])
}

/// One Krawczyk step `K = û − C·g + (I − C·J)·(X − û)` in `n` unknowns,
/// `cg` the enclosure of `C·g(û)` over the box.
fn krawczyk(
    centre: &[f64],
    c: &[Vec<f64>],
    cg: &[Interval],
    jacobian: &[Vec<Interval>],
    x: &[Interval],
) -> Vec<Interval> {
    let n = centre.len();
    let cj: Vec<Vec<Interval>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| (0..n).fold(Interval::ZERO, |s, k| s + jacobian[k][j].scale(c[i][k])))
                .collect()
        })
        .collect();
    krawczyk_preconditioned(centre, cg, &cj, x)
}

/// The Krawczyk operator with `C·J` given: `cj[i][j]` encloses `(C·J)_ij`
/// over the box.
pub(super) fn krawczyk_preconditioned(
    centre: &[f64],
    cg: &[Interval],
    cj: &[Vec<Interval>],
    x: &[Interval],
) -> Vec<Interval> {
    let n = centre.len();
    let offset: Vec<Interval> = (0..n).map(|j| x[j] - Interval::point(centre[j])).collect();
    (0..n)
        .map(|i| {
            // Row i of I − C·J, times the offset.
            let spread = (0..n).fold(Interval::ZERO, |acc, j| {
                let e = if i == j {
                    Interval::ONE - cj[i][j]
                } else {
                    -cj[i][j]
                };
                acc + e * offset[j]
            });
            Interval::point(centre[i]) - cg[i] + spread
        })
        .collect()
}

/// The solutions `(s, L0)` of one cable (module documentation).
#[derive(Clone, Copy, Debug)]
pub(super) struct CableSolution {
    /// The vertical share `s` (N).
    pub(super) s: Interval,
    /// The unstretched length `L0` (m).
    pub(super) l0: Interval,
    /// `∂s/∂T*` over the box.
    pub(super) ds_dt: Interval,
    /// Whether every `T*` of the interval has its solution (proven by a
    /// Krawczyk image in the interior of its box), so that `s` is a
    /// differentiable function of `T*` over all of it (the platform's
    /// operator with `∂s/∂T*` needs it).
    pub(super) exists: bool,
}

/// What [`solve_cable`] proves of an interval of `T*`.
#[derive(Clone, Copy, Debug)]
enum Piece {
    /// No solution in the start box for any `T*` of it.
    Empty,
    /// Every solution, each unique for its `T*`.
    Solved(CableSolution),
}

/// Every solution `(s, L0)` in `start` of cable `c`'s catenary equations
/// for every `T* ∈ t` and parameter of the box, proven unique, or the proof
/// that there is none; `None` where neither is proven.
fn solve_cable(c: &BoxCable, t: Interval, start: [Interval; 2]) -> Option<Piece> {
    // C·g(û) over the box, for a float C (rows): the natural enclosure,
    // intersected with the mean-value form in (T*, D, Δz) about their
    // midpoints, each derivative term multiplied by C before its offset (no
    // wrapping of the correlated rows); the catenary's weight and stiffness
    // stay intervals in both.
    let (t_mid, d_mid, rise_mid) = (
        Interval::point(t.mid()),
        Interval::point(c.span.mid()),
        Interval::point(c.rise.mid()),
    );
    let residual = |u: [f64; 2], pre: &[[f64; 2]; 2]| -> Option<[Interval; 2]> {
        let (s, l0) = (Interval::point(u[0]), Interval::point(u[1]));
        let set = catenaries(c, t, s, l0)?;
        let [x, z] = set.end_point();
        let natural = [x - c.span, z - c.rise];
        let at_mid = CatenaryBox {
            horizontal: t_mid * d_mid,
            vertical: t_mid * rise_mid + s,
            ..set
        }
        .end_point();
        let (dx, dz) = partials(c, t * c.span, t * c.rise + s, l0);
        let terms = [
            ([at_mid[0] - d_mid, at_mid[1] - rise_mid], Interval::ONE),
            (t_partials(c, t, s, l0), t - t_mid),
            ([t * dx[0] - Interval::ONE, t * dz[0]], c.span - d_mid),
            ([t * dx[1], t * dz[1] - Interval::ONE], c.rise - rise_mid),
        ];
        Some([0, 1].map(|k| {
            let row = &pre[k];
            let centred = terms.iter().fold(Interval::ZERO, |acc, (g, off)| {
                acc + interval_dot(row, g) * *off
            });
            let both = interval_dot(row, &natural).intersect(centred);
            if both.is_empty() {
                interval_dot(row, &natural)
            } else {
                both
            }
        }))
    };
    let jacobian = |u: [Interval; 2]| {
        let (dx, dz) = partials(c, t * c.span, t * c.rise + u[0], u[1]);
        [[dx[1], dx[2]], [dz[1], dz[2]]]
    };
    let u = float_solution(c, t, start)?;
    let mut x = start.to_vec();
    // A regular Jacobian over the (convex) start box makes g injective
    // there: g(u₁) − g(u₂) = J̃·(u₁ − u₂) with J̃ in it (its determinant,
    // each entry once, is enclosed exactly).
    let j0 = jacobian(start);
    let mut unique = !(j0[0][0] * j0[1][1] - j0[0][1] * j0[1][0]).contains(0.0);
    let mut exists = false;
    for _ in 0..CABLE_STEPS {
        let centre: Vec<f64> = (0..2).map(|k| u[k].clamp(x[k].lo(), x[k].hi())).collect();
        let j = jacobian([x[0], x[1]]);
        let c_inv = inverse2(j.map(|r| r.map(Interval::mid)))?;
        let k = krawczyk(
            &centre,
            &[c_inv[0].to_vec(), c_inv[1].to_vec()],
            &residual([centre[0], centre[1]], &c_inv)?,
            &[j[0].to_vec(), j[1].to_vec()],
            &x,
        );
        // K(x) ⊂ int x: a solution for every T*, unique in x, hence in the
        // start box (every solution in it stays in x).
        let inside = (0..2).all(|i| k[i].interior(x[i]));
        exists |= inside;
        unique |= inside;
        let next: Vec<Interval> = (0..2).map(|i| k[i].intersect(x[i])).collect();
        if next.iter().any(|v| v.is_empty()) {
            // Every solution in x lies in K(x): there is none.
            return Some(Piece::Empty);
        }
        let shrink = (0..2).all(|i| next[i].width() > 0.99 * x[i].width());
        x = next;
        if unique && shrink {
            break;
        }
    }
    if !unique {
        return None;
    }
    // ∂s/∂T* = −[(∂g/∂u)⁻¹·∂g/∂T*]_s over the box, by Cramer's rule.
    let (h, v) = (t * c.span, t * c.rise + x[0]);
    let (dx, dz) = partials(c, h, v, x[1]);
    let gt = t_partials(c, t, x[0], x[1]);
    let det = dx[1] * dz[2] - dx[2] * dz[1];
    if det.contains(0.0) {
        return None;
    }
    Some(Piece::Solved(CableSolution {
        s: x[0],
        l0: x[1],
        ds_dt: -((dz[2] * gt[0] - dx[2] * gt[1]) / det),
        exists,
    }))
}

/// The float solution `(s, L0)` at the midpoints of `t` and the cable's
/// data (Newton on the float catenary from the centre of `start`): only the
/// centre of the Krawczyk operator, which any point makes sound.
fn float_solution(c: &BoxCable, t: Interval, start: [Interval; 2]) -> Option<[f64; 2]> {
    let properties = CableProperties {
        weight_per_length: c.weight_per_length.mid(),
        axial_stiffness: c.stiffness?.mid(),
    };
    let (k, w) = (properties.compliance(), properties.weight_per_length);
    let (span, rise) = (c.span.mid(), c.rise.mid());
    let h = t.mid() * span;
    let mut u = start.map(Interval::mid);
    for _ in 0..20 {
        let v = t.mid() * rise + u[0];
        let cable = Catenary::with_force(properties, u[1], h, v);
        let [x, z] = cable.end_point();
        let flexibility = cable.flexibility();
        let v_a = v - w * u[1];
        let per_length = k + 1.0 / h.hypot(v_a);
        let j = [
            [flexibility[0][1], h * per_length],
            [flexibility[1][1], v_a * per_length],
        ];
        let inv = inverse2(j)?;
        let (gx, gz) = (x - span, z - rise);
        let step = [
            inv[0][0] * gx + inv[0][1] * gz,
            inv[1][0] * gx + inv[1][1] * gz,
        ];
        u = [u[0] - step[0], u[1] - step[1]];
        if !(u[0].is_finite() && u[1].is_finite()) {
            return None;
        }
        if step[0].abs() <= 1e-13 * (1.0 + u[0].abs()) && step[1].abs() <= 1e-13 * u[1].abs() {
            break;
        }
    }
    Some(u)
}

/// [`solve_cable`] where a solution must exist (a point `T*`).
pub(super) fn solved(c: &BoxCable, t: Interval, start: [Interval; 2]) -> Option<CableSolution> {
    match solve_cable(c, t, start)? {
        Piece::Solved(sol) => Some(sol),
        Piece::Empty => None,
    }
}

/// Pieces of a `T*` interval solved apart by [`solve_pieces`].
const PIECES: usize = 8;

/// [`solve_cable`] over `PIECES` equal pieces of `t`: narrower pieces
/// contract where the whole interval would not. Returns the hull of the
/// pieces with solutions — the `T*` of `t` the cable's equations allow, so
/// that `t` may shrink to it — and their joined solutions, or `None` where
/// a piece is not decided or none has solutions. The joined solutions
/// [`CableSolution::exists`] only if every piece's does and they are
/// contiguous (no piece without solutions between two with).
pub(super) fn solve_pieces(
    c: &BoxCable,
    t: Interval,
    start: [Interval; 2],
) -> Option<(Interval, CableSolution)> {
    let mut joined: Option<(Interval, CableSolution)> = None;
    let mut gap = false;
    for piece in split(t, PIECES) {
        match solve_cable(c, piece, start)? {
            Piece::Solved(sol) => {
                joined = Some(match joined {
                    None => (piece, sol),
                    Some((allowed, o)) => (
                        allowed.hull(piece),
                        CableSolution {
                            s: o.s.hull(sol.s),
                            l0: o.l0.hull(sol.l0),
                            ds_dt: o.ds_dt.hull(sol.ds_dt),
                            exists: o.exists && sol.exists && !gap,
                        },
                    ),
                });
            }
            Piece::Empty => gap = joined.is_some(),
        }
    }
    joined
}

/// `t` cut into `n` equal pieces that cover it.
fn split(t: Interval, n: usize) -> Vec<Interval> {
    let step = t.width() / n as f64;
    (0..n)
        .map(|k| {
            let lo = if k == 0 {
                t.lo()
            } else {
                t.lo() + step * k as f64
            };
            let hi = if k + 1 == n {
                t.hi()
            } else {
                t.lo() + step * (k + 1) as f64
            };
            Interval::new(lo, hi.max(lo))
        })
        .collect()
}

/// The tension at B and, where the tangent turns by at most π/2, the
/// largest distance to the chord ([`max_sag`]) of the catenaries `set`.
pub(super) fn end_tension_and_sag(
    c: &BoxCable,
    t: Interval,
    s: Interval,
    set: &CatenaryBox,
    l0: Interval,
) -> (Interval, Option<Interval>) {
    let (tb, _) = set.end_tensions();
    let v_a = set.vertical - c.weight_per_length * l0;
    let turn = (set.vertical / set.horizontal).atan() - (v_a / set.horizontal).atan();
    let sag = (turn.hi() <= std::f64::consts::FRAC_PI_2).then(|| max_sag(c, t, s));
    (tb, sag)
}

/// [`end_tension_and_sag`] joined over `PIECES` pieces of `t`, each with its
/// own solutions (from `start`, which holds every solution for `t`): `s` and
/// `T*` vary together, which one interval of each loses. `None` where a
/// piece is not decided.
pub(super) fn by_pieces(
    c: &BoxCable,
    t: Interval,
    start: [Interval; 2],
) -> Option<(Interval, Option<Interval>)> {
    let mut joined: Option<(Interval, Option<Interval>)> = None;
    for piece in split(t, PIECES) {
        let Piece::Solved(sol) = solve_cable(c, piece, start)? else {
            continue;
        };
        let set = catenaries(c, piece, sol.s, sol.l0)?;
        let (tb, sag) = end_tension_and_sag(c, piece, sol.s, &set, sol.l0);
        joined = Some(match joined {
            None => (tb, sag),
            Some((a, b)) => (a.hull(tb), b.zip(sag).map(|(x, y)| x.hull(y))),
        });
    }
    joined
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cable::{CableProperties, Catenary, EndForce};
    use proptest::prelude::*;

    fn cable(w: f64, ea: f64) -> BoxCable {
        BoxCable {
            span: Interval::point(10.0),
            rise: Interval::point(-15.0),
            chord: Interval::point(18.0),
            weight_per_length: Interval::point(w),
            stiffness: Some(Interval::point(ea)),
            max_length: 40.0,
            min_tension: 0.0,
            max_tension: f64::INFINITY,
        }
    }

    fn end(w: f64, ea: f64, h: f64, v: f64, l0: f64) -> [f64; 2] {
        Catenary {
            properties: CableProperties {
                weight_per_length: w,
                axial_stiffness: ea,
            },
            unstretched_length: l0,
            force: EndForce {
                horizontal: h,
                vertical: v,
            },
        }
        .end_point()
    }

    proptest! {
        /// The closed forms of the partial derivatives (and of ∂/∂T* at
        /// fixed s), each an enclosure over the cable's range of V(q),
        /// hold the central differences of the direct model
        /// (`Catenary::end_point`).
        #[test]
        fn partials_match_the_direct_model(
            w in 0.1f64..5.0, log_ea in 4.0f64..7.0, h in 5.0f64..500.0,
            v in -800.0f64..800.0, l0 in 1.0f64..40.0, t in 0.5f64..30.0, s in 0.0f64..1.0,
        ) {
            let ea = 10f64.powf(log_ea);
            let c = cable(w, ea);
            let p = Interval::point;
            let (dx, dz) = partials(&c, p(h), p(v), p(l0));
            let rel = 1e-6;
            for (k, step) in [h, v.abs().max(1.0), l0].iter().map(|x| x * rel).enumerate() {
                let shift = |sign: f64| {
                    let mut a = [h, v, l0];
                    a[k] += sign * step;
                    end(w, ea, a[0], a[1], a[2])
                };
                let (up, down) = (shift(1.0), shift(-1.0));
                for (name, d, j) in [("x", dx[k], 0), ("z", dz[k], 1)] {
                    let fd = (up[j] - down[j]) / (2.0 * step);
                    let tol = 1e-5 * (fd.abs() + 1e-3 * l0);
                    prop_assert!(d.lo() - tol <= fd && fd <= d.hi() + tol, "∂{name}/∂{k}: {d:?} against {fd}");
                }
            }
            // ∂/∂T* at fixed s, with H = T*·D and V = T*·Δz + s·w·L0.
            let share = s * w * l0;
            let at = |tt: f64| end(w, ea, tt * 10.0, tt * -15.0 + share, l0);
            let step = t * rel;
            let (up, down) = (at(t + step), at(t - step));
            let dt = t_partials(&c, p(t), p(share), p(l0));
            for j in 0..2 {
                let fd = (up[j] - down[j]) / (2.0 * step);
                let tol = 1e-5 * (fd.abs() + 1e-3 * l0);
                prop_assert!(dt[j].lo() - tol <= fd && fd <= dt[j].hi() + tol, "∂/∂T* {j}: {:?} against {fd}", dt[j]);
            }
        }
    }
}
