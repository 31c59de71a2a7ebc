//! The floating-point LP solver (`minilp`), guarded against its panics.
//!
//! minilp's simplex may panic when it refactorises a basis it finds singular
//! (`unwrap` on `SingularMatrix`, minilp issue #6, open; 0.2.2 is its last
//! release). Its maintained fork, microlp 0.7, returns an error there, but on
//! IPAnema 2's WCW paving it was × 2–3 slower and less decisive (its
//! tolerances and presolve change which optimum the guidance gets), so
//! minilp stays. The LPs of funis only guide (their answers are checked in
//! interval arithmetic before anything is decided), so a failed solve is
//! "no answer", like an infeasible one: [`solve`] catches the panic, and the
//! panic hook, wrapped once, stays silent for panics raised inside minilp
//! (every other panic is reported as before).

use minilp::{Problem, Solution};
use std::panic::{self, AssertUnwindSafe};
use std::sync::Once;

static QUIET_HOOK: Once = Once::new();

/// Whether a panic was raised in minilp's sources.
fn raised_in_minilp(info: &panic::PanicHookInfo<'_>) -> bool {
    info.location()
        .is_some_and(|l| l.file().contains("minilp-"))
}

/// The solution of `lp`, or `None` if it is infeasible, unbounded or the
/// solver failed (panicked).
pub(crate) fn solve(lp: &Problem) -> Option<Solution> {
    solve_or_say(lp).ok()
}

/// The solution of `lp`, or why there is none (minilp's error, or its
/// failure).
pub(crate) fn solve_or_say(lp: &Problem) -> Result<Solution, String> {
    QUIET_HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if !raised_in_minilp(info) {
                previous(info);
            }
        }));
    });
    match panic::catch_unwind(AssertUnwindSafe(|| lp.solve())) {
        Ok(answer) => answer.map_err(|e| e.to_string()),
        Err(_) => Err("the simplex found its basis singular".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use minilp::{ComparisonOp, OptimizationDirection};

    #[test]
    fn solves_a_small_lp() {
        let mut lp = Problem::new(OptimizationDirection::Maximize);
        let x = lp.add_var(1.0, (0.0, 2.0));
        let y = lp.add_var(1.0, (0.0, 2.0));
        lp.add_constraint([(x, 1.0), (y, 1.0)], ComparisonOp::Le, 3.0);
        let s = solve(&lp).unwrap();
        assert!((s.objective() - 3.0).abs() < 1e-9);
        lp.add_constraint([(x, 1.0)], ComparisonOp::Ge, 5.0);
        assert!(solve(&lp).is_none());
    }
}
