//! The floating-point LPs that guide the statics tests (`minilp`), and the
//! interval checks that verify their answers before anything is decided.
//!
//! An LP answer is only ever a candidate: an interior solution `T̂` becomes a
//! proof through [`verify_interior_within`] (the Jansson approach: a square
//! interval system on six pivoted columns, the others fixed at `T̂_N`,
//! enclosed by [`enclose_solutions`] or [`enclose_solutions_hbr`] and checked
//! against the limits); a Farkas vector becomes a proof when its inequalities
//! hold in interval arithmetic over the box (checked by the callers, whose
//! inequalities differ).

use super::dense_lp::{Problem, Variable};
use super::{
    affine_multiplier, centred_columns, enclose_solutions, BoxFrame, IMatrix, PreparedMatrix,
    WeightTerm,
};
use crate::interval::Interval;
use crate::robot::Robot;
use minilp::{ComparisonOp, OptimizationDirection};
use nalgebra::DMatrix;

/// The rows `W·T = b` over the variables `vars`.
fn add_equalities(lp: &mut Problem, vars: &[Variable], w: &DMatrix<f64>, b: &[f64]) {
    for (r, &rhs) in b.iter().enumerate() {
        let row: Vec<_> = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (*v, w[(r, i)]))
            .collect();
        lp.add_constraint(row.as_slice(), ComparisonOp::Eq, rhs);
    }
}

/// An interior solution `T̂` of `W·T = b, 0 ≤ T ≤ upper` (maximising its
/// smallest entry, capped at `cap`), if one with all entries positive exists.
pub(crate) fn interior_solution(
    w: &DMatrix<f64>,
    b: &[f64],
    cap: f64,
    upper: f64,
) -> Option<Vec<f64>> {
    let m = w.ncols();
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let t = lp.add_var(1.0, (0.0, cap));
    let vars: Vec<_> = (0..m).map(|_| lp.add_var(0.0, (0.0, upper))).collect();
    add_equalities(&mut lp, &vars, w, b);
    for v in &vars {
        lp.add_constraint([(*v, 1.0), (t, -1.0)], ComparisonOp::Ge, 0.0);
    }
    let s = super::guarded_lp::solve(&lp)?;
    (s[t] > 0.0).then(|| vars.iter().map(|v| s[*v]).collect())
}

/// A Farkas vector `y ∈ [−1, 1]ⁿ` (`n` the rows of `W`) with `Wᵀy > 0` and (if `with_rhs`)
/// `b·y < 0`, with the largest margin μ in every inequality (columns and `b`
/// scaled to unit ∞-norm, which changes no sign), so that the interval check
/// over a box has room to succeed; `None` if the float LP finds no positive
/// margin.
pub(crate) fn farkas_vector(w: &DMatrix<f64>, b: &[f64], with_rhs: bool) -> Option<Vec<f64>> {
    farkas_vector_over(&[(w, b)], with_rhs)
}

/// One Farkas vector for several systems `(W, b)` (the same columns at
/// several poses of a box, e.g. its centre and corners: where a box's
/// columns turn, the vector of its centre alone may fail at its corners
/// although one vector holds for all of them), with the largest margin over
/// all of them.
pub(crate) fn farkas_vector_over(
    systems: &[(&DMatrix<f64>, &[f64])],
    with_rhs: bool,
) -> Option<Vec<f64>> {
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let mu = lp.add_var(1.0, (f64::NEG_INFINITY, 1.0));
    let rows = systems.first().map_or(0, |(w, _)| w.nrows());
    let ys: Vec<_> = (0..rows).map(|_| lp.add_var(0.0, (-1.0, 1.0))).collect();
    for (w, b) in systems {
        for i in 0..w.ncols() {
            let norm = w.column(i).amax().max(f64::MIN_POSITIVE);
            let mut row: Vec<_> = ys
                .iter()
                .enumerate()
                .map(|(k, y)| (*y, w[(k, i)] / norm))
                .collect();
            row.push((mu, -1.0));
            lp.add_constraint(row.as_slice(), ComparisonOp::Ge, 0.0);
        }
        if with_rhs {
            let b_norm = b.iter().fold(f64::MIN_POSITIVE, |a, x| a.max(x.abs()));
            let mut row: Vec<_> = ys.iter().zip(*b).map(|(y, bk)| (*y, bk / b_norm)).collect();
            row.push((mu, 1.0));
            lp.add_constraint(row.as_slice(), ComparisonOp::Le, 0.0);
        }
    }
    let s = super::guarded_lp::solve(&lp)?;
    (s[mu] > 1e-9).then(|| ys.iter().map(|y| s[*y]).collect())
}

/// `T̂` with `W·T̂ = b` whose smallest distance to the limits, `s` with
/// `lo_i + s·per_unit_i ≤ T̂_i ≤ hi_i − s·per_unit_i`, is the largest up to
/// `cap` (a margin in the unit that `per_unit` converts from, e.g. newtons
/// with `per_unit_i = 1/ρ_i` for star tensions), if one with `s > 0` exists.
pub(crate) fn widest_margin_solution(
    w: &DMatrix<f64>,
    b: &[f64],
    limits: &[(f64, f64)],
    per_unit: &[f64],
    cap: f64,
) -> Option<Vec<f64>> {
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let s = lp.add_var(1.0, (0.0, cap));
    let vars: Vec<_> = limits
        .iter()
        .map(|&(lo, hi)| lp.add_var(0.0, (lo, hi)))
        .collect();
    add_equalities(&mut lp, &vars, w, b);
    for ((v, &(lo, hi)), &k) in vars.iter().zip(limits).zip(per_unit) {
        lp.add_constraint([(*v, 1.0), (s, -k)], ComparisonOp::Ge, lo);
        if hi.is_finite() {
            lp.add_constraint([(*v, 1.0), (s, k)], ComparisonOp::Le, hi);
        }
    }
    let sol = super::guarded_lp::solve(&lp)?;
    (sol[s] > 0.0).then(|| vars.iter().map(|v| sol[*v]).collect())
}

/// `T̂` with `W·T̂ = b` and the largest margin `s > 0` inside the limits.
pub(crate) fn centred_solution(
    w: &DMatrix<f64>,
    b: &[f64],
    limits: &[(f64, f64)],
) -> Option<Vec<f64>> {
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let scale = limits
        .iter()
        .map(|l| {
            if l.1.is_finite() {
                l.1 - l.0
            } else {
                1.0 + l.0
            }
        })
        .fold(f64::INFINITY, f64::min);
    let s = lp.add_var(1.0, (0.0, scale.max(0.0)));
    let vars: Vec<_> = limits
        .iter()
        .map(|&(lo, hi)| lp.add_var(0.0, (lo, hi)))
        .collect();
    add_equalities(&mut lp, &vars, w, b);
    for (v, &(lo, hi)) in vars.iter().zip(limits) {
        lp.add_constraint([(*v, 1.0), (s, -1.0)], ComparisonOp::Ge, lo);
        if hi.is_finite() {
            lp.add_constraint([(*v, 1.0), (s, 1.0)], ComparisonOp::Le, hi);
        }
    }
    let sol = super::guarded_lp::solve(&lp)?;
    (sol[s] > 0.0).then(|| vars.iter().map(|v| sol[*v]).collect())
}

/// One Newton step `x = x_c + P·(b − A·x_c)` towards `A·x = b` from `x_c`
/// (`P` a pseudo-inverse of a nearby matrix), if it lies strictly within the
/// limits: a float guide for a system near one `x_c` solves.
pub(crate) fn newton_guess(
    x_c: &[f64],
    p: &DMatrix<f64>,
    a: &DMatrix<f64>,
    b: &[f64],
    limits: &[(f64, f64)],
) -> Option<Vec<f64>> {
    let r: Vec<f64> = (0..b.len())
        .map(|k| b[k] - (0..x_c.len()).map(|i| a[(k, i)] * x_c[i]).sum::<f64>())
        .collect();
    let x: Vec<f64> = (0..x_c.len())
        .map(|i| x_c[i] + (0..r.len()).map(|k| p[(i, k)] * r[k]).sum::<f64>())
        .collect();
    x.iter()
        .zip(limits)
        .all(|(x, l)| l.0 < *x && *x < l.1)
        .then_some(x)
}

/// `y ∈ [−1, 1]⁶` maximising `y·b − Σ max(lo_i·z_i, hi_i·z_i)` with `z = Wᵀy`,
/// if the maximum is positive: then no `lo ≤ T ≤ hi` has `W·T = b` (the
/// bounded-variable Farkas lemma). An infinite `hi_i` makes the term finite
/// only for `z_i ≤ 0`, which is then required; a second LP then keeps half
/// the gap and maximises the margin μ of `z_i ≤ −μ·‖c_i‖∞`, so that the
/// interval check of `z_i ≤ 0` over a box has room to succeed.
pub(crate) fn bounded_farkas(
    w: &DMatrix<f64>,
    b: &[f64],
    limits: &[(f64, f64)],
) -> Option<Vec<f64>> {
    // (y, gap) of the LP maximising the gap (`min_gap` None) or the margin
    // with the gap at least `min_gap`.
    let solve = |min_gap: Option<f64>| -> Option<(Vec<f64>, f64)> {
        let mut lp = Problem::new(OptimizationDirection::Maximize);
        let gap_weight = if min_gap.is_some() { 0.0 } else { 1.0 };
        let ys: Vec<_> = b
            .iter()
            .map(|&bk| lp.add_var(gap_weight * bk, (-1.0, 1.0)))
            .collect();
        let mu = lp.add_var(1.0 - gap_weight, (0.0, 1.0));
        let mut us = Vec::new();
        for (i, &(lo, hi)) in limits.iter().enumerate() {
            let u = lp.add_var(-gap_weight, (f64::NEG_INFINITY, f64::INFINITY));
            us.push(u);
            if !hi.is_finite() {
                let mut row: Vec<_> = ys
                    .iter()
                    .enumerate()
                    .map(|(k, y)| (*y, w[(k, i)]))
                    .collect();
                row.push((mu, w.column(i).amax()));
                lp.add_constraint(row.as_slice(), ComparisonOp::Le, 0.0);
            }
            for bound in [lo, hi].into_iter().filter(|x| x.is_finite()) {
                let mut row: Vec<_> = ys
                    .iter()
                    .enumerate()
                    .map(|(k, y)| (*y, -bound * w[(k, i)]))
                    .collect();
                row.push((u, 1.0));
                lp.add_constraint(row.as_slice(), ComparisonOp::Ge, 0.0);
            }
        }
        if let Some(g) = min_gap {
            let mut row: Vec<_> = ys.iter().zip(b).map(|(y, &bk)| (*y, bk)).collect();
            row.extend(us.iter().map(|u| (*u, -1.0)));
            lp.add_constraint(row.as_slice(), ComparisonOp::Ge, g);
        }
        let sol = super::guarded_lp::solve(&lp)?;
        let gap = ys.iter().zip(b).map(|(y, bk)| sol[*y] * bk).sum::<f64>()
            - us.iter().map(|u| sol[*u]).sum::<f64>();
        Some((ys.iter().map(|y| sol[*y]).collect(), gap))
    };
    let (y, gap) = solve(None)?;
    if gap <= 1e-9 {
        return None;
    }
    if limits.iter().all(|l| l.1.is_finite()) {
        return Some(y);
    }
    Some(solve(Some(0.5 * gap)).map_or(y, |(y, _)| y))
}

/// The Jansson-style check of an interior solution over the whole box: for
/// every matrix and right-hand side of the enclosures, the solution with the
/// non-basic entries fixed at `T̂_N` has positive basic entries.
pub(crate) fn verify_interior(
    columns: &[[Interval; 6]],
    rhs: &[Interval],
    mid: &DMatrix<f64>,
    t_hat: &[f64],
) -> bool {
    let positive = vec![(0.0, f64::INFINITY); columns.len()];
    verify_interior_within(columns, rhs, mid, t_hat, &positive)
}

/// The same check with the basic entries required strictly within
/// `limits[i] = (lo, hi)` (the non-basic `T̂_N` must already be within them).
pub(crate) fn verify_interior_within(
    columns: &[[Interval; 6]],
    rhs: &[Interval],
    mid: &DMatrix<f64>,
    t_hat: &[f64],
    limits: &[(f64, f64)],
) -> bool {
    let order = pivoted_columns(mid);
    if order[6..]
        .iter()
        .any(|&i| !(limits[i].0 <= t_hat[i] && t_hat[i] <= limits[i].1))
    {
        return false;
    }
    let within = |t: &[Interval]| {
        order[..6]
            .iter()
            .all(|&i| t[i].lo() > limits[i].0 && t[i].hi() < limits[i].1)
    };
    tensions_for_basis(columns, rhs, &order, t_hat, within).is_some_and(|t| within(&t))
}

/// The Jansson-style enclosure of tensions over the whole box: `[T]` with the
/// non-basic entries (those after the first six of a pivoted QR of `mid`)
/// fixed at `T̂_N` and the basic ones enclosing, for every matrix and
/// right-hand side of the enclosures, the solution of `[W_B]·T_B = [b] −
/// [W_N]·T̂_N`. The cheap enclosure first, the Hansen–Bliek–Rohn one
/// (intersected with it) only when `decides` does not accept the cheap one;
/// `None` if some `W_B` of the box may be singular.
pub(crate) fn interior_tensions(
    columns: &[[Interval; 6]],
    rhs: &[Interval],
    mid: &DMatrix<f64>,
    t_hat: &[f64],
    decides: impl Fn(&[Interval]) -> bool,
) -> Option<Vec<Interval>> {
    tensions_for_basis(columns, rhs, &pivoted_columns(mid), t_hat, decides)
}

/// [`interior_tensions`] with the columns' `order` (basic ones first) given.
fn tensions_for_basis(
    columns: &[[Interval; 6]],
    rhs: &[Interval],
    order: &[usize],
    t_hat: &[f64],
    decides: impl Fn(&[Interval]) -> bool,
) -> Option<Vec<Interval>> {
    let (basic, nonbasic) = order.split_at(6);
    let a_b: Vec<&[Interval]> = basic.iter().map(|&i| &columns[i][..]).collect();
    let a_b = IMatrix::from_columns(6, &a_b);
    let mut b = rhs.to_vec();
    for &i in nonbasic {
        let t = Interval::point(t_hat[i]);
        for k in 0..6 {
            b[k] -= columns[i][k] * t;
        }
    }
    let tensions = |x: &[Interval]| {
        let mut t: Vec<Interval> = t_hat.iter().map(|&v| Interval::point(v)).collect();
        for (xi, &i) in x.iter().zip(basic) {
            t[i] = *xi;
        }
        t
    };
    enclose_deciding(&a_b, &b, tensions, decides)
}

/// The solutions of `[A]·x = [b]`, mapped to tensions by `tensions`: from the
/// cheap enclosure if `decides` accepts them, else from the Hansen–Bliek–Rohn
/// one intersected with it; `None` if some `A` of the box may be singular.
fn enclose_deciding(
    a: &IMatrix,
    b: &[Interval],
    tensions: impl Fn(&[Interval]) -> Vec<Interval>,
    decides: impl Fn(&[Interval]) -> bool,
) -> Option<Vec<Interval>> {
    let a = PreparedMatrix::new(a)?;
    let cheap = a.solutions(b);
    if let Some(t) = cheap.as_deref().map(&tensions) {
        if decides(&t) {
            return Some(t);
        }
    }
    let x = match (cheap, a.solutions_hbr(b)) {
        (Some(x), Some(y)) => x.iter().zip(&y).map(|(u, v)| u.intersect(*v)).collect(),
        (Some(x), None) | (None, Some(x)) => x,
        (None, None) => return None,
    };
    Some(tensions(&x))
}

/// What a residual is made of, for [`centred_tensions`]: the robot and pose
/// box, the weight term and the applied wrench box (`r = W·T + weight + w`,
/// i.e. `rhs = −weight − w`).
pub(crate) struct ResidualOf<'a> {
    pub robot: &'a Robot,
    pub region: &'a [Interval],
    pub weight: WeightTerm,
    pub applied: [Interval; 6],
}

/// The centred enclosure of tensions over the whole box: for every pose and
/// parameter value `x` (and applied wrench `w`), `T = T̂ + d` with `d_N = 0`
/// and `W_B(x)·d_B = −r(x)` balances the platform, `r(x) = W(x)·T̂ − b(x)`
/// the residual. With the float `C ≈ mid(W_B)⁻¹`, `[C·r]` is the mean-value
/// enclosure of [`BoxFrame::centred_residual`] intersected with `C` times the natural
/// `Σ_i T̂_i·[c_i] − [b]`, and `[d_B]` encloses the solutions of
/// `(C·[W_B])·d_B = −[C·r]`. Returns `[T]` (one entry per column, `T̂_N` as
/// points), or `None` if some `W_B` of the box may be singular; the tighter
/// enclosure is computed only if `decides` does not accept the cheap one. With six
/// columns the solution is unique, so `[T]` encloses every solution: a
/// component outside the limits then proves that none exists.
pub(crate) fn centred_tensions(
    of: &ResidualOf<'_>,
    columns: &[[Interval; 6]],
    rhs: &[Interval],
    mid: &DMatrix<f64>,
    t_hat: &[f64],
    decides: impl Fn(&[Interval]) -> bool,
) -> Option<Vec<Interval>> {
    sloped_tensions(
        of,
        columns,
        rhs,
        &pivoted_columns(mid),
        mid,
        t_hat,
        &[],
        decides,
    )
}

/// [`centred_tensions`] with the non-basic tensions affine in the pose,
/// `T(x) = T̂ + slopes·(x − x̂)` (one row of `slopes` per cable's column,
/// those of the basic ones normally zero; `order` the basis, basic columns
/// first), so that they follow the kernel of `W` across the box instead of
/// one value for all of it: for every `x`, `T_B(x) = T̂_B + slopes_B·(x − x̂)
/// + d_B(x)` with `W_B(x)·d_B = −r(x)`, `r(x) = W(x)·T(x) − b(x)` enclosed by
/// the mean-value form with the slopes' derivatives ([`BoxFrame::centred_residual`]).
/// The returned `[T_N]` are `T̂_N + slopes_N·(X − x̂)`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn sloped_tensions(
    of: &ResidualOf<'_>,
    columns: &[[Interval; 6]],
    rhs: &[Interval],
    order: &[usize],
    mid: &DMatrix<f64>,
    t_hat: &[f64],
    slopes: &[[f64; 6]],
    decides: impl Fn(&[Interval]) -> bool,
) -> Option<Vec<Interval>> {
    let basic = &order[..6];
    let over_box: Vec<Interval> = t_hat
        .iter()
        .enumerate()
        .map(|(i, &t)| {
            let slope = slopes.get(i).filter(|_| i < of.robot.n_cables());
            slope.map_or(Interval::point(t), |s| affine_multiplier(t, s, of.region))
        })
        .collect();
    let inverse = DMatrix::from_fn(6, 6, |k, j| mid[(k, basic[j])]).try_inverse()?;
    let c: [[f64; 6]; 6] = std::array::from_fn(|k| std::array::from_fn(|j| inverse[(k, j)]));
    let times_c = |v: &[Interval]| -> [Interval; 6] {
        std::array::from_fn(|k| {
            c[k].iter()
                .zip(v)
                .fold(Interval::ZERO, |acc, (&ck, &x)| acc + x.scale(ck))
        })
    };
    let natural: Vec<Interval> = (0..6)
        .map(|k| {
            columns
                .iter()
                .zip(&over_box)
                .fold(-rhs[k], |acc, (col, &t)| acc + col[k] * t)
        })
        .collect();
    let frame = BoxFrame::new(of.region);
    let centred = frame.centred_residual(of.robot, t_hat, slopes, of.weight, &of.applied, &c);
    let mut minus_r = [Interval::ZERO; 6];
    for (out, (a, b)) in minus_r
        .iter_mut()
        .zip(times_c(&natural).iter().zip(&centred))
    {
        let r = a.intersect(*b);
        if r.is_empty() {
            return None;
        }
        *out = -r;
    }
    let tensions = |d: &[Interval]| {
        let mut t = over_box.clone();
        for (di, &i) in d.iter().zip(basic) {
            t[i] += *di;
        }
        t
    };
    // `C` times the natural columns first (cheap), then, if that does not
    // decide, their mean-value forms ([`centred_columns`]), which hold every
    // `C·W_B(x)` of the box as well.
    let naive: Vec<[Interval; 6]> = basic.iter().map(|&i| times_c(&columns[i])).collect();
    let a_b: Vec<&[Interval]> = naive.iter().map(|col| &col[..]).collect();
    if let Some(t) = enclose_solutions(&IMatrix::from_columns(6, &a_b), &minus_r) {
        let t = tensions(&t);
        if decides(&t) {
            return Some(t);
        }
    }
    let centred = centred_columns(of.robot, &frame, &c, &naive, basic);
    let a_b: Vec<&[Interval]> = centred.iter().map(|col| &col[..]).collect();
    enclose_deciding(&IMatrix::from_columns(6, &a_b), &minus_r, tensions, decides)
}

/// Whether every entry of `t` lies strictly within its `limits`.
pub(crate) fn strictly_within(t: &[Interval], limits: &[(f64, f64)]) -> bool {
    t.iter()
        .zip(limits)
        .all(|(x, &(lo, hi))| x.lo() > lo && x.hi() < hi)
}

/// Whether some entry of `t` lies wholly outside its `limits`.
pub(crate) fn some_outside(t: &[Interval], limits: &[(f64, f64)]) -> bool {
    t.iter()
        .zip(limits)
        .any(|(x, &(lo, hi))| x.hi() < lo || x.lo() > hi)
}

/// The centred check ([`centred_tensions`]): `T̂_N` within `limits` and
/// every `T` of the box strictly within them.
pub(crate) fn verify_centred_within(
    of: &ResidualOf<'_>,
    columns: &[[Interval; 6]],
    rhs: &[Interval],
    mid: &DMatrix<f64>,
    t_hat: &[f64],
    limits: &[(f64, f64)],
) -> bool {
    let within = |t: &[Interval]| strictly_within(t, limits);
    centred_tensions(of, columns, rhs, mid, t_hat, within).is_some_and(|t| within(&t))
}

/// The float solution of the square system `mid·T = b` (six columns).
pub(crate) fn square_solution(mid: &DMatrix<f64>, b: &[f64]) -> Option<Vec<f64>> {
    let x = mid
        .clone()
        .lu()
        .solve(&nalgebra::DVector::from_column_slice(b))?;
    Some(x.iter().copied().collect())
}

/// The columns of `mid` in the order of a column-pivoted QR: the first six
/// are well conditioned (the basis of the Jansson-style checks).
pub(crate) fn pivoted_columns(mid: &DMatrix<f64>) -> Vec<usize> {
    let qr = mid.clone().col_piv_qr();
    let mut index_row = DMatrix::from_fn(1, mid.ncols(), |_, j| j as f64);
    qr.p().permute_columns(&mut index_row);
    index_row.iter().map(|&j| j as usize).collect()
}

/// A rigorous lower bound of `min c·x` over `{G·x ≤ h, lo ≤ x ≤ hi}`
/// (Neumaier & Shcherbina 2004): for any `y ≥ 0`, every feasible `x` has
/// `c·x ≥ Σ_j inf(r_j·[lo_j, hi_j]) − y·h` with `r = c + Gᵀy`. The float LP
/// only proposes `y` (the dual solution, capped at `1e6` on rows scaled to
/// unit ∞-norm, so that an empty set gives a large finite bound); the bound is
/// evaluated in interval arithmetic, so it holds whatever `y` is. A bound
/// above `max c·x` over the box proves the set empty. `−∞` when no `y` is
/// found (an infinite `hi_j` needs `r_j ≥ 0`). `lo` must be finite.
pub(crate) fn verified_lower_bound(
    g: &DMatrix<f64>,
    h: &[f64],
    limits: &[(f64, f64)],
    c: &[f64],
) -> f64 {
    const CAP: f64 = 1e6;
    let scale: Vec<f64> = (0..g.nrows())
        .map(|k| 1.0 / g.row(k).amax().max(h[k].abs()).max(f64::MIN_POSITIVE))
        .collect();
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let ys: Vec<_> = (0..g.nrows())
        .map(|k| lp.add_var(-h[k] * scale[k], (0.0, CAP)))
        .collect();
    for (j, &(lo, hi)) in limits.iter().enumerate() {
        let v = lp.add_var(1.0, (f64::NEG_INFINITY, f64::INFINITY));
        // v ≤ r_j·bound, i.e. v − bound·Σ_k G_kj·y_k ≤ bound·c_j.
        for bound in [lo, hi].into_iter().filter(|b| b.is_finite()) {
            let mut row: Vec<_> = ys
                .iter()
                .enumerate()
                .map(|(k, y)| (*y, -bound * g[(k, j)] * scale[k]))
                .collect();
            row.push((v, 1.0));
            lp.add_constraint(row.as_slice(), ComparisonOp::Le, bound * c[j]);
        }
        if !hi.is_finite() {
            let row: Vec<_> = ys
                .iter()
                .enumerate()
                .map(|(k, y)| (*y, g[(k, j)] * scale[k]))
                .collect();
            lp.add_constraint(row.as_slice(), ComparisonOp::Ge, -c[j]);
        }
    }
    let Some(sol) = super::guarded_lp::solve(&lp) else {
        return f64::NEG_INFINITY;
    };
    // Any y ≥ 0 gives a valid bound: the rounded products need no care.
    let y: Vec<Interval> = ys
        .iter()
        .zip(&scale)
        .map(|(v, s)| Interval::point((sol[*v] * s).max(0.0)))
        .collect();
    let mut bound = Interval::ZERO;
    for (k, yk) in y.iter().enumerate() {
        bound -= *yk * Interval::point(h[k]);
    }
    for (j, &(lo, hi)) in limits.iter().enumerate() {
        let r = y
            .iter()
            .enumerate()
            .fold(Interval::point(c[j]), |acc, (k, yk)| {
                acc + *yk * Interval::point(g[(k, j)])
            });
        let term = if hi.is_finite() {
            r * Interval::new(lo, hi)
        } else if r.lo() >= 0.0 {
            r * Interval::point(lo)
        } else {
            return f64::NEG_INFINITY;
        };
        bound += Interval::new(term.lo(), term.lo());
    }
    bound.lo()
}

/// Whether the float matrix `w` (6 × m) has rank 6 and a positive kernel
/// vector, by SVD and LP (a plain float check, for tests and grids; it
/// decides nothing about boxes).
#[must_use]
pub fn is_wrench_closure_f64(w: &DMatrix<f64>) -> bool {
    let Some(sv) = super::bounded_svd(w.clone()).map(|s| s.singular_values) else {
        return false;
    };
    let rank_ok = sv.iter().fold(f64::INFINITY, |a, &x| a.min(x)) > 1e-9 * sv.max();
    rank_ok
        && w.ncols() > 6
        && interior_solution(w, &[0.0; 6], 1.0, 1.0).is_some_and(|t| t.iter().all(|&x| x > 1e-9))
}
