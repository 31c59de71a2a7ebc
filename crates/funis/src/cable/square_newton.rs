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
//! * **One cable** (module `cable_krawczyk`): for every `T*` of an interval,
//!   every `(s, L0)` solving the cable's equations, proven unique, and
//!   `∂s/∂T*` over the box.
//! * **The platform**: the same operator on `F` in the six `T*`, from the
//!   float solution at the box's centre, with `F(T̂, p)` enclosed by the
//!   centred form of `crate::statics` (the vertical shares `ŝ_i` are point
//!   weights at the attachment points, so the platform's weight and theirs
//!   form one weight of mass `M + Σŝ_i/g` at their barycentre) and the
//!   Jacobian `C·c_i + (∂s_i/∂T*_i)·C·n_i` enclosed over the box, `C·c_i`
//!   by its mean-value form (`crate::statics::centred_columns`), the term
//!   in `∂s/∂T*` only where every `T*` of the box has its cable solution
//!   (else each share anywhere in its enclosure, `J = C·c_i`). Every
//!   equilibrium of the configuration in the LP box `X` lies in `K(X) ∩ X`,
//!   so the box contracts to about the true range of the tensions, where
//!   the LPs, which take every entry of the columns as independent, lose
//!   the correlations of the pose (×7–13 on thesis6's boxes).
//!
//! The contracted `T*`, then `(s, L0)` per cable, give `H = T*·D`,
//! `F_z = T*·Δz + s`, the tension at B and the sag (joined over pieces of
//! `T*`, where the tangent turns by at most π/2 so that the distance to the
//! chord's line is the distance to the segment: module `cable_krawczyk`);
//! each is intersected with the LP model's enclosure. Where a step cannot be
//! proven (a cable's solution not proven unique, a singular Jacobian, an
//! empty intersection) the LP enclosures stay as they are, and [`tighten`]
//! says so (the model over the box may then halve it: module `box_model`).

use super::box_system::{shares_residual, BoxCable, BoxSystem};
use super::cable_krawczyk::{
    by_pieces, catenaries, end_tension_and_sag, krawczyk_preconditioned, solve_pieces, solved,
    CableSolution,
};
use super::inverse_geometrico_static;
use super::weak_configurations::{enclose_cable, CableEnclosure, CableRole};
use crate::interval::{interval_dot, Interval};
use crate::robot::Robot;
use crate::statics::{centred_columns, enclose_solutions_hbr, times_rows, BoxFrame, IMatrix};
use nalgebra::Matrix6;

/// Krawczyk steps of the platform's system before giving up on further
/// contraction.
const STEPS: usize = 12;

/// Whether [`tighten`] applies: six taut cables, elastic and heavy, under
/// gravity along −z.
pub(crate) fn applies(robot: &Robot, system: &BoxSystem, cables: &[CableEnclosure]) -> bool {
    let gravity_down = robot.gravity[0] == Interval::ZERO
        && robot.gravity[1] == Interval::ZERO
        && robot.gravity[2].hi() < 0.0;
    cables.len() == 6
        && gravity_down
        && cables.iter().all(|e| e.role == CableRole::Taut)
        && system
            .cables
            .iter()
            .all(|c| c.stiffness.is_some() && c.weight_per_length.lo() > 0.0)
}

/// Tightens the enclosures of a configuration of six taut cables over the
/// box (module documentation), in place; whether every cable's were (the
/// platform's operator and each cable's solve proven).
pub(crate) fn tighten(
    robot: &Robot,
    region: &[Interval],
    applied: &[Interval; 6],
    system: &BoxSystem,
    cables: &mut [CableEnclosure],
) -> bool {
    if !applies(robot, system, cables) {
        return false;
    }
    let Some(t) =
        initial(system, cables).and_then(|x| contract(robot, region, applied, system, cables, x))
    else {
        return false;
    };
    let mut every = true;
    for (i, e) in cables.iter_mut().enumerate() {
        let c = &system.cables[i];
        let Some(sol) = start(c, e, t[i]).and_then(|u| solved(c, t[i], u)) else {
            every = false;
            continue;
        };
        let Some(set) = catenaries(c, t[i], sol.s, sol.l0) else {
            every = false;
            continue;
        };
        let whole = end_tension_and_sag(c, t[i], sol.s, &set, sol.l0);
        let (tb, sag) = by_pieces(c, t[i], [sol.s, sol.l0]).unwrap_or(whole);
        every &= sag.is_some();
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
        } else {
            every = false;
        }
    }
    every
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
    let mut starts: Vec<[Interval; 2]> = (0..m)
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
    // C·c_i by its mean-value form (the pose moves a column's entries
    // together: `crate::statics::centred_columns`), C·n_i naturally.
    let naive: Vec<[Interval; 6]> = (0..m).map(|i| times_rows(&rows, &columns[i])).collect();
    let indices: Vec<usize> = (0..m).collect();
    let frame = BoxFrame::new(region);
    let star = centred_columns(robot, &frame, &rows, &naive, &indices);
    let share_columns: Vec<[Interval; 6]> = (0..m).map(|i| times_rows(&rows, &shares[i])).collect();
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
        // Each cable over its T*, which shrinks to what its equations allow;
        // its solutions are the next steps' start (every solution for a T*
        // of the narrower box lies in them).
        let over_box: Vec<Option<CableSolution>> = (0..m)
            .map(|i| {
                let (allowed, sol) = solve_pieces(&system.cables[i], x[i], starts[i])?;
                x[i] = x[i].intersect(allowed);
                starts[i] = [sol.s, sol.l0];
                Some(sol)
            })
            .collect();
        let centre: Vec<f64> = (0..m)
            .map(|i| t_hat[i].clamp(x[i].lo(), x[i].hi()))
            .collect();
        let at_centre: Vec<CableSolution> = (0..m)
            .map(|i| solved(&system.cables[i], Interval::point(centre[i]), starts[i]))
            .collect::<Option<_>>()?;
        let s_hat: Vec<f64> = at_centre.iter().map(|sol| sol.s.mid()).collect();
        let centred = shares_residual(&frame, robot, &s_hat, &centre, applied, &rows);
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
            .map(|r| (0..m).map(|i| star[i][r]).collect())
            .collect();
        let mut k = krawczyk_preconditioned(&centre, &g_linear, &linear, &x);
        // With each share a function of its T* (unique solutions):
        // J = [c_i + ∂s_i/∂T*·n_i].
        if over_box.iter().all(|o| o.is_some_and(|o| o.exists)) {
            let at: Vec<Interval> = at_centre.iter().map(|o| o.s).collect();
            let g = residual(&at);
            let jacobian: Vec<Vec<Interval>> = (0..6)
                .map(|r| {
                    (0..m)
                        .map(|i| {
                            star[i][r]
                                + over_box[i].map_or(Interval::ZERO, |o| o.ds_dt)
                                    * share_columns[i][r]
                        })
                        .collect()
                })
                .collect();
            let full = krawczyk_preconditioned(&centre, &g, &jacobian, &x);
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
