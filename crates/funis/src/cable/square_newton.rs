//! Tight enclosures of a configuration of six taut cables over a pose box
//! (issue 14, item 1): the parametric Krawczyk operator on the platform's
//! equilibrium, after the LP enclosures of `weak_configurations`.
//!
//! With six taut cables the inverse geometrico-static problem is square. In
//! the unknowns of the module `weak_configurations` (`T* = H/D` and the
//! vertical share `s = F_z − T*·Δz` of each cable) the equilibrium reads
//!
//! ```text
//! F(T*, p) = Σ_i T*_i·c_i(p) + s_i(T*_i, p)·n_i(p) + w(p) + w_applied = 0
//! ```
//!
//! (`c_i` the star column, `n_i = [−z; −q_i × z]`, `p` the pose and every
//! parameter), where each cable's `s_i` — and its unstretched length — is
//! fixed by its catenary through A and B for the given `H = T*·D`: two
//! equations `x_B(H, V, L0) = D`, `z_B(H, V, L0) = Δz` in `u = (s, L0)`,
//! `V = T*·Δz + s`.
//!
//! * **One cable** ([`solve_cable`]): the Krawczyk operator
//!   `K(U) = û − C·g(û) + (I − C·∂g/∂u(U))·(U − û)` contracts the box `U`
//!   of `(s, L0)` (every solution in U stays in `K(U) ∩ U`) for every `T*`
//!   of an interval and every chord, weight and stiffness of the box;
//!   `K(U) ⊂ int U` proves the solution unique, so that `s_i(T*, p)` is a
//!   function, whose derivative `∂s/∂T* = −[(∂g/∂u)⁻¹·∂g/∂T*]_s` is enclosed
//!   over the box. `g(û)` is enclosed by [`CatenaryBox::end_point`] (its
//!   monotonicity test); the derivatives are integrals over the cable of
//!   functions of `V(q)`, enclosed by the cable's length times the range of
//!   the integrand (no cancellation): with `T(q)² = H² + V(q)²`, `k = 1/EA`,
//!   `∂x/∂H = k·L0 + ∫V²/T³`, `∂x/∂V = ∂z/∂H = −H·∫V/T³`,
//!   `∂z/∂V = k·L0 + H²·∫1/T³`, `∂x/∂L0 = H·(k + 1/T_A)`,
//!   `∂z/∂L0 = V_A·(k + 1/T_A)`.
//! * **The platform**: the same operator on `F` in the six `T*`, from the
//!   float solution at the box's centre, with `F(T̂, p)` enclosed by the
//!   centred form of `crate::statics` (the vertical shares `ŝ_i` are point
//!   weights at the attachment points, so the platform's weight and theirs
//!   form one weight of mass `M + Σŝ_i/g` at their barycentre) and the
//!   Jacobian `c_i + (∂s_i/∂T*_i)·n_i` enclosed over the box. Every
//!   equilibrium of the configuration in the LP box `X` lies in `K(X) ∩ X`,
//!   so the box contracts to about the true range of the tensions, where
//!   the LPs, which take every entry of the columns as independent, lose
//!   the correlations of the pose (×7–13 on thesis6's boxes).
//!
//! The contracted `T*`, then `(s, L0)` per cable, give `H = T*·D`,
//! `F_z = T*·Δz + s`, the tension at B and the sag ([`max_sag`], where the
//! tangent turns by at most π/2 so that the distance to the chord's line is
//! the distance to the segment);
//! each is intersected with the LP model's enclosure. Where a step cannot be
//! proven (a cable's solution not proven unique, a singular Jacobian, an
//! empty intersection) the LP enclosures stay as they are.

use super::box_system::{BoxCable, BoxSystem};
use super::enclosure::CatenaryBox;
use super::inverse_geometrico_static;
use super::weak_configurations::{enclose_cable, CableEnclosure, CableRole};
use crate::interval::{interval_dot, IVec3, Interval};
use crate::robot::Robot;
use crate::statics::{centred_residual, enclose_solutions_hbr, IMatrix, WeightTerm};
use nalgebra::{Matrix2, Matrix6};

/// Krawczyk steps of the platform's system before giving up on further
/// contraction.
const STEPS: usize = 12;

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
fn catenaries(c: &BoxCable, t: Interval, s: Interval, l0: Interval) -> Option<CatenaryBox> {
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
    let offset: Vec<Interval> = (0..n).map(|j| x[j] - Interval::point(centre[j])).collect();
    (0..n)
        .map(|i| {
            // Row i of I − C·J, times the offset.
            let spread = (0..n).fold(Interval::ZERO, |acc, j| {
                let cj = (0..n).fold(Interval::ZERO, |s, k| s + jacobian[k][j].scale(c[i][k]));
                let e = if i == j { Interval::ONE - cj } else { -cj };
                acc + e * offset[j]
            });
            Interval::point(centre[i]) - cg[i] + spread
        })
        .collect()
}

/// The solutions `(s, L0)` of one cable (module documentation).
#[derive(Clone, Copy, Debug)]
struct CableSolution {
    s: Interval,
    l0: Interval,
    /// `∂s/∂T*` over the box.
    ds_dt: Interval,
}

/// Every solution `(s, L0)` in `start` of cable `c`'s catenary equations
/// for every `T* ∈ t` and parameter of the box, proven unique, or `None`.
fn solve_cable(c: &BoxCable, t: Interval, start: [Interval; 2]) -> Option<CableSolution> {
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
    // The float solution at the centre (Newton, midpoints), the centre of
    // the operator.
    let mut u = start.map(Interval::mid);
    for _ in 0..20 {
        let j = jacobian(u.map(Interval::point)).map(|r| r.map(Interval::mid));
        let step = residual(u, &inverse2(j)?)?.map(Interval::mid);
        u = [u[0] - step[0], u[1] - step[1]];
        if step[0].abs() <= 1e-13 * (1.0 + u[0].abs()) && step[1].abs() <= 1e-13 * u[1].abs() {
            break;
        }
    }
    let mut x = start.to_vec();
    // A regular Jacobian over the (convex) start box makes g injective
    // there: g(u₁) − g(u₂) = J̃·(u₁ − u₂) with J̃ in it (its determinant,
    // each entry once, is enclosed exactly).
    let j0 = jacobian(start);
    let mut unique = !(j0[0][0] * j0[1][1] - j0[0][1] * j0[1][0]).contains(0.0);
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
        unique |= (0..2).all(|i| k[i].interior(x[i]));
        let next: Vec<Interval> = (0..2).map(|i| k[i].intersect(x[i])).collect();
        if next.iter().any(|v| v.is_empty()) {
            return None;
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
    Some(CableSolution {
        s: x[0],
        l0: x[1],
        ds_dt: -((dz[2] * gt[0] - dx[2] * gt[1]) / det),
    })
}

/// Pieces of a `T*` interval solved apart by [`solve_pieces`].
const PIECES: usize = 8;

/// [`solve_cable`] over `PIECES` equal pieces of `t`, joined: narrower
/// pieces contract where the whole interval would not.
fn solve_pieces(c: &BoxCable, t: Interval, start: [Interval; 2]) -> Option<CableSolution> {
    let step = t.width() / PIECES as f64;
    let mut out: Option<CableSolution> = None;
    for k in 0..PIECES {
        let lo = if k == 0 {
            t.lo()
        } else {
            t.lo() + step * k as f64
        };
        let hi = if k + 1 == PIECES {
            t.hi()
        } else {
            t.lo() + step * (k + 1) as f64
        };
        let piece = solve_cable(c, Interval::new(lo, hi.max(lo)), start)?;
        out = Some(match out {
            None => piece,
            Some(o) => CableSolution {
                s: o.s.hull(piece.s),
                l0: o.l0.hull(piece.l0),
                ds_dt: o.ds_dt.hull(piece.ds_dt),
            },
        });
    }
    out
}

/// `robot` with the vertical shares `s` (N) as point weights at the
/// attachment points, merged into the platform's weight.
fn with_shares(robot: &Robot, s: &[f64]) -> Robot {
    let g = -robot.gravity[2];
    let masses: Vec<Interval> = s.iter().map(|&x| Interval::point(x) / g).collect();
    let p = &robot.platform;
    let total = masses.iter().fold(p.mass, |acc, &m| acc + m);
    let mut moment = IVec3(p.centre_of_mass.0.map(|x| x * p.mass));
    for (c, &m) in robot.cables.iter().zip(&masses) {
        for k in 0..3 {
            moment[k] += c.platform_point[k] * m;
        }
    }
    let mut out = robot.clone();
    out.platform.mass = total;
    out.platform.centre_of_mass = IVec3(moment.0.map(|x| x / total));
    out
}

/// Tightens the enclosures of a configuration of six taut cables over the
/// box (module documentation), in place.
pub(crate) fn tighten(
    robot: &Robot,
    region: &[Interval],
    applied: &[Interval; 6],
    system: &BoxSystem,
    cables: &mut [CableEnclosure],
) {
    let m = cables.len();
    let gravity_down = robot.gravity[0] == Interval::ZERO
        && robot.gravity[1] == Interval::ZERO
        && robot.gravity[2].hi() < 0.0;
    if m != 6
        || !gravity_down
        || cables.iter().any(|e| e.role != CableRole::Taut)
        || system
            .cables
            .iter()
            .any(|c| c.stiffness.is_none() || c.weight_per_length.lo() <= 0.0)
    {
        return;
    }
    let Some(t) =
        initial(system, cables).and_then(|x| contract(robot, region, applied, system, cables, x))
    else {
        return;
    };
    for (i, e) in cables.iter_mut().enumerate() {
        let c = &system.cables[i];
        let Some(sol) = start(c, e, t[i]).and_then(|u| solve_cable(c, t[i], u)) else {
            continue;
        };
        let Some(set) = catenaries(c, t[i], sol.s, sol.l0) else {
            continue;
        };
        let (tb, _) = set.end_tensions();
        let v_a = set.vertical - c.weight_per_length * sol.l0;
        let turn = (set.vertical / set.horizontal).atan() - (v_a / set.horizontal).atan();
        let sag = (turn.hi() <= std::f64::consts::FRAC_PI_2).then(|| max_sag(c, t[i], sol.s));
        let merged = CableEnclosure {
            tension_per_span: e.tension_per_span.intersect(t[i]),
            horizontal_force: e.horizontal_force.intersect(set.horizontal),
            vertical_force: e.vertical_force.intersect(set.vertical),
            end_tension: e.end_tension.intersect(tb),
            unstretched_length: e.unstretched_length.intersect(sol.l0),
            max_sag: sag.map_or(e.max_sag, |x| e.max_sag.intersect(x)),
            ..e.clone()
        };
        let fields = [
            merged.tension_per_span,
            merged.horizontal_force,
            merged.vertical_force,
            merged.end_tension,
            merged.unstretched_length,
            merged.max_sag,
        ];
        if fields.iter().all(|f| !f.is_empty()) {
            *e = merged;
        }
    }
}

/// The box of `(s, L0)` every equilibrium of the configuration holds:
/// `s ∈ [0, w·L0]` and the LP model's lengths.
fn start(c: &BoxCable, e: &CableEnclosure, t: Interval) -> Option<[Interval; 2]> {
    // The LP model's bounds of the length for the T* of `t` (the tangent's
    // turn, hence the longest arc, shrinks with T*'s range).
    let share = c.weight_range();
    let (bounds, _, _) = enclose_cable(c, CableRole::Taut, t, share, share);
    let l0 = e.unstretched_length.intersect(bounds.unstretched_length);
    (!l0.is_empty() && l0.lo() > 0.0)
        .then(|| [Interval::new(0.0, (c.weight_per_length * l0).hi()), l0])
}

/// The LP model's `T*`, or where it left them unbounded (no `tension_max`),
/// every solution of the star columns' interval system with each share
/// anywhere in `[0, w·length_max]` (Hansen–Bliek–Rohn), within them.
fn initial(system: &BoxSystem, cables: &[CableEnclosure]) -> Option<Vec<Interval>> {
    let lp: Vec<Interval> = cables.iter().map(|e| e.tension_per_span).collect();
    if lp.iter().all(|x| x.is_bounded()) {
        return Some(lp);
    }
    let m = cables.len();
    let mut rhs = system.rhs.clone();
    for (i, c) in system.cables.iter().enumerate() {
        for (r, b) in rhs.iter_mut().enumerate() {
            *b -= system.columns[m + i][r] * c.weight_range();
        }
    }
    let columns: Vec<&[Interval]> = system.columns[..m].iter().map(|c| &c[..]).collect();
    let solutions = enclose_solutions_hbr(&IMatrix::from_columns(6, &columns), &rhs)?;
    let x: Vec<Interval> = lp
        .iter()
        .zip(&solutions)
        .map(|(a, b)| a.intersect(*b))
        .collect();
    x.iter()
        .all(|v| !v.is_empty() && v.is_bounded())
        .then_some(x)
}

/// The contracted box of the six `T*` (module documentation), or `None`.
fn contract(
    robot: &Robot,
    region: &[Interval],
    applied: &[Interval; 6],
    system: &BoxSystem,
    cables: &[CableEnclosure],
    mut x: Vec<Interval>,
) -> Option<Vec<Interval>> {
    let m = cables.len();
    let centre: Vec<f64> = region[..6].iter().map(|x| x.mid()).collect();
    let pose: [f64; 6] = std::array::from_fn(|k| centre[k]);
    let wrench: [f64; 6] = std::array::from_fn(|k| applied[k].mid());
    let nominal = inverse_geometrico_static(robot, pose, wrench).ok()?;
    let t_hat: Vec<f64> = (0..m)
        .map(|i| {
            let h = nominal.cables[i].catenary.force.horizontal;
            (h / system.cables[i].span.mid()).clamp(x[i].lo(), x[i].hi())
        })
        .collect();
    let starts: Vec<[Interval; 2]> = (0..m)
        .map(|i| start(&system.cables[i], &cables[i], x[i]))
        .collect::<Option<_>>()?;
    let (columns, shares) = system.columns.split_at(m);
    // C: the inverse of the star columns' midpoints (the shares' terms are
    // small beside them).
    let mid = Matrix6::from_fn(|r, j| columns[j][r].mid());
    let inv = mid.try_inverse()?;
    let c: Vec<Vec<f64>> = (0..6)
        .map(|r| (0..6).map(|j| inv[(r, j)]).collect())
        .collect();
    let rows: [[f64; 6]; 6] = std::array::from_fn(|r| std::array::from_fn(|j| c[r][j]));
    // C·Σ_i (S_i − ŝ_i)·n_i for the shares' enclosures S_i.
    let spread = |s: &[Interval], s_hat: &[f64]| -> Vec<Interval> {
        let rest: Vec<Interval> = (0..6)
            .map(|r| {
                (0..m).fold(Interval::ZERO, |acc, i| {
                    acc + (s[i] - Interval::point(s_hat[i])) * shares[i][r]
                })
            })
            .collect();
        (0..6).map(|r| interval_dot(&c[r], &rest)).collect()
    };
    for _ in 0..STEPS {
        let centre: Vec<f64> = (0..m)
            .map(|i| t_hat[i].clamp(x[i].lo(), x[i].hi()))
            .collect();
        let at_centre: Vec<CableSolution> = (0..m)
            .map(|i| solve_cable(&system.cables[i], Interval::point(centre[i]), starts[i]))
            .collect::<Option<_>>()?;
        let over_box: Vec<Option<CableSolution>> = (0..m)
            .map(|i| solve_pieces(&system.cables[i], x[i], starts[i]))
            .collect();
        let s_hat: Vec<f64> = at_centre.iter().map(|sol| sol.s.mid()).collect();
        let centred = centred_residual(
            &with_shares(robot, &s_hat),
            region,
            &centre,
            &[],
            WeightTerm::Weight,
            applied,
            &rows,
        );
        // Linear in T* with each share anywhere in its enclosure over the
        // box (`[0, w·L0]` where the cable's solve failed): J = [c_i].
        let shares_over: Vec<Interval> = (0..m)
            .map(|i| over_box[i].map_or(starts[i][0], |o| o.s.hull(at_centre[i].s)))
            .collect();
        // C·F(T̂) with the shares `s` in place of the point weights ŝ.
        let residual = |s: &[Interval]| -> Vec<Interval> {
            spread(s, &s_hat)
                .iter()
                .zip(&centred)
                .map(|(a, b)| *a + *b)
                .collect()
        };
        let g_linear = residual(&shares_over);
        let linear: Vec<Vec<Interval>> = (0..6)
            .map(|r| (0..m).map(|i| columns[i][r]).collect())
            .collect();
        let mut k = krawczyk(&centre, &c, &g_linear, &linear, &x);
        // With each share a function of its T* (unique solutions):
        // J = [c_i + ∂s_i/∂T*·n_i].
        if over_box.iter().all(Option::is_some) {
            let at: Vec<Interval> = at_centre.iter().map(|o| o.s).collect();
            let g = residual(&at);
            let jacobian: Vec<Vec<Interval>> = (0..6)
                .map(|r| {
                    (0..m)
                        .map(|i| {
                            columns[i][r]
                                + over_box[i].map_or(Interval::ZERO, |o| o.ds_dt) * shares[i][r]
                        })
                        .collect()
                })
                .collect();
            let full = krawczyk(&centre, &c, &g, &jacobian, &x);
            k = k.iter().zip(&full).map(|(a, b)| a.intersect(*b)).collect();
        }
        let next: Vec<Interval> = (0..m).map(|i| k[i].intersect(x[i])).collect();
        if next.iter().any(|v| v.is_empty()) {
            return None;
        }
        let shrink = (0..m).all(|i| next[i].width() > 0.99 * x[i].width());
        x = next;
        if shrink {
            break;
        }
    }
    Some(x)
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
