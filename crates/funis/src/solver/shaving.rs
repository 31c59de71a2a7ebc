//! 3B consistency / shaving (thesis eq. 2.11–2.12).

use super::{Constraint, Verdict};
use crate::interval::{Interval, IntervalBox};

/// Shaves `region` with `constraint`: slices of width `width_d / slices` (at
/// least ε_d) at each end of each dimension are evaluated, and removed while
/// the constraint proves them outside. `region` shrinks in place; every point
/// removed is proven outside the constraint.
pub fn shave(constraint: &dyn Constraint, region: &mut IntervalBox, eps: &[f64], slices: u32) {
    for (d, &eps_d) in eps.iter().enumerate().take(region.dim()) {
        for upper in [false, true] {
            loop {
                let side = region.0[d];
                let nu = (side.width() / f64::from(slices)).max(eps_d);
                if nu >= side.width() || !side.is_bounded() {
                    break;
                }
                let slice = if upper {
                    Interval::new((side.hi() - nu).max(side.lo()), side.hi())
                } else {
                    Interval::new(side.lo(), (side.lo() + nu).min(side.hi()))
                };
                let mut probe = region.clone();
                probe.0[d] = slice;
                let mut scratch = probe.0.clone();
                if constraint.evaluate(&mut scratch) != Verdict::Outside {
                    break;
                }
                region.0[d] = if upper {
                    Interval::new(side.lo(), slice.lo())
                } else {
                    Interval::new(slice.hi(), side.hi())
                };
            }
        }
    }
}
