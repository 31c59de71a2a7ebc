//! The floating-point LP solvers, behind one call: the dense simplex of
//! [`super::dense_lp`] first, minilp where it fails numerically, guarded
//! against minilp's panics.
//!
//! minilp's simplex may panic when it refactorises a basis it finds singular
//! (`unwrap` on `SingularMatrix`, minilp issue #6, open; 0.2.2 is its last
//! release). Its maintained fork, microlp, returns an error there, but on
//! IPAnema 2's WCW paving 0.7 was × 2–3 slower and less decisive (its
//! tolerances and presolve change which optimum the guidance gets) and 0.5
//! no faster, so minilp stays as the fallback. The LPs of funis only guide
//! (their answers are checked in interval arithmetic before anything is
//! decided), so a failed solve is "no answer", like an infeasible one:
//! [`solve`] catches the panic, and the panic hook, wrapped once, stays
//! silent for panics raised inside minilp (every other panic is reported as
//! before).

use super::dense_lp::{Failure, Problem, Solution};
use minilp::ComparisonOp;
use std::panic::{self, AssertUnwindSafe};
use std::sync::Once;

static QUIET_HOOK: Once = Once::new();

/// Whether a panic was raised in minilp's sources.
fn raised_in_minilp(info: &panic::PanicHookInfo<'_>) -> bool {
    info.location()
        .is_some_and(|l| l.file().contains("minilp-"))
}

/// The solution of `lp`, or `None` if it is infeasible, unbounded or both
/// solvers failed.
pub(crate) fn solve(lp: &Problem) -> Option<Solution> {
    solve_or_say(lp).ok()
}

/// The solution of `lp`, or why there is none.
pub(crate) fn solve_or_say(lp: &Problem) -> Result<Solution, String> {
    match lp.solve() {
        Ok(s) => Ok(s),
        Err(Failure::Infeasible) => Err("infeasible".into()),
        Err(Failure::Unbounded) => Err("unbounded".into()),
        Err(Failure::Numerical) => solve_with_minilp(lp),
    }
}

/// `lp` solved by minilp, its panics caught.
pub(super) fn solve_with_minilp(lp: &Problem) -> Result<Solution, String> {
    QUIET_HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if !raised_in_minilp(info) {
                previous(info);
            }
        }));
    });
    let mut q = minilp::Problem::new(lp.direction);
    let vars: Vec<_> = lp
        .objective
        .iter()
        .zip(&lp.bounds)
        .map(|(&c, &b)| q.add_var(c, b))
        .collect();
    for (terms, l, u) in &lp.rows {
        let row: Vec<_> = terms.iter().map(|&(j, a)| (vars[j], a)).collect();
        if l == u {
            q.add_constraint(row.as_slice(), ComparisonOp::Eq, *l);
            continue;
        }
        if l.is_finite() {
            q.add_constraint(row.as_slice(), ComparisonOp::Ge, *l);
        }
        if u.is_finite() {
            q.add_constraint(row.as_slice(), ComparisonOp::Le, *u);
        }
    }
    match panic::catch_unwind(AssertUnwindSafe(|| q.solve())) {
        Ok(Ok(s)) => Ok(Solution::new(vars.iter().map(|v| s[*v]).collect())),
        Ok(Err(e)) => Err(e.to_string()),
        Err(_) => Err("the simplex found its basis singular".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use minilp::OptimizationDirection;

    #[test]
    fn solves_a_small_lp_with_either_solver() {
        let mut lp = Problem::new(OptimizationDirection::Maximize);
        let x = lp.add_var(1.0, (0.0, 2.0));
        let y = lp.add_var(1.0, (0.0, 2.0));
        lp.add_constraint([(x, 1.0), (y, 1.0)], ComparisonOp::Le, 3.0);
        for s in [solve(&lp).unwrap(), solve_with_minilp(&lp).unwrap()] {
            assert!((s[x] + s[y] - 3.0).abs() < 1e-9);
        }
        lp.add_constraint([(x, 1.0)], ComparisonOp::Ge, 5.0);
        assert!(solve(&lp).is_none() && solve_with_minilp(&lp).is_err());
    }
}
