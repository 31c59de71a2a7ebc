//! Allowed cable inclinations (thesis 5.2.5, eq. 5.8).
//!
//! The inclination of cable i is the angle θ_i ∈ [0, π] between the chord
//! from the platform point B_i to the exit point A_i and the upward vertical
//! +z. The constraint is `θ_min ≤ θ_i ≤ θ_max` for every cable, evaluated on
//! `cos θ_i = (A_i − B_i)·z / ‖A_i − B_i‖`.

use crate::interval::{IVec3, Interval, RotationBox};
use crate::robot::Robot;
use crate::robot::{chord_offset, orientation, position};
use crate::solver::{Constraint, Verdict};

/// Inclination limits over pose boxes, with every tolerance of A_i and B_i.
pub struct Inclination {
    cables: Vec<(IVec3, IVec3)>,
    /// cos θ_max (lower limit of the cosine).
    cos_max: Interval,
    /// cos θ_min (upper limit of the cosine).
    cos_min: Interval,
}

impl Inclination {
    /// Inclinations limited to `[min, max]` (rad, within `[0, π]`; intervals
    /// allowed for uncertain limits).
    #[must_use]
    pub fn new(robot: &Robot, min: Interval, max: Interval) -> Inclination {
        let cables = robot
            .cables
            .iter()
            .map(|c| (c.exit_point, c.platform_point))
            .collect();
        Inclination {
            cables,
            cos_max: max.cos(),
            cos_min: min.cos(),
        }
    }

    /// Enclosure of `cos θ` over the box for one cable.
    fn cosine(
        region: &[Interval],
        rotations: &RotationBox,
        exit_point: &IVec3,
        platform_point: &IVec3,
    ) -> Interval {
        let c = position(region) + chord_offset(rotations, exit_point, platform_point);
        // u = (A − B)·z = −c_z, h² = c_x² + c_y²; f(u, h²) = u / √(u² + h²) is
        // increasing in u and has the sign of −u in h², so its extrema over
        // the box of (u, h²) are at the corners chosen below.
        let u = -c[2];
        let h2 = c[0].sqr() + c[1].sqr();
        if u.contains(0.0) && h2.lo() <= 0.0 {
            return Interval::new(-1.0, 1.0);
        }
        let f = |u0: f64, h0: f64| {
            let u = Interval::point(u0);
            u / (u.sqr() + Interval::point(h0)).sqrt()
        };
        let lo = f(u.lo(), if u.lo() >= 0.0 { h2.hi() } else { h2.lo() }).lo();
        let hi = f(u.hi(), if u.hi() >= 0.0 { h2.lo() } else { h2.hi() }).hi();
        Interval::new(lo.max(-1.0), hi.min(1.0))
    }
}

impl Constraint for Inclination {
    fn name(&self) -> &str {
        "inclination"
    }

    fn cost(&self) -> u32 {
        2
    }

    fn evaluate(&self, region: &mut [Interval]) -> Verdict {
        let rotations = orientation(region);
        let mut all_inside = true;
        for (a, b) in &self.cables {
            let cos = Self::cosine(region, &rotations, a, b);
            if cos.hi() < self.cos_max.lo() || cos.lo() > self.cos_min.hi() {
                return Verdict::Outside;
            }
            all_inside &= cos.lo() >= self.cos_max.hi() && cos.hi() <= self.cos_min.lo();
        }
        if all_inside {
            Verdict::Inside
        } else {
            Verdict::Undetermined
        }
    }

    fn functions(&self, region: &[Interval], out: &mut Vec<Interval>) {
        let rotations = orientation(region);
        out.extend(
            self.cables
                .iter()
                .map(|(a, b)| Self::cosine(region, &rotations, a, b)),
        );
    }
}
